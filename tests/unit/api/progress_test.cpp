// The library's ProgressCallback: phases in order, fractions from 0 to 1, and cancellation at
// any report ending the run with Error{Cancelled} without disturbing later runs.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "tetmesh/error.h"
#include "tetmesh/io.h"
#include "tetmesh/tetrahedralize.h"

namespace {

using tetmesh::Error;
using tetmesh::ErrorKind;
using tetmesh::MeshData;

struct Report {
  std::string phase;
  double fraction;
};

MeshData random_points(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MeshData in;
  in.points.resize(3 * n);
  for (double& c : in.points) c = u(rng);
  return in;
}

MeshData bar2() {
  MeshData in;
  tetmesh::io::read_poly(std::string(TETMESH_SOURCE_DIR) + "/tests/data/bar2.poly", in);
  return in;
}

std::vector<Report> run_recorded(const std::string& switches, const MeshData& in, MeshData* out) {
  std::vector<Report> reports;
  MeshData result = tetmesh::tetrahedralize(switches, in, {}, [&](std::string_view p, double f) {
    reports.push_back({std::string(p), f});
    return true;
  });
  if (out) *out = std::move(result);
  return reports;
}

// The phases, each once and in this order, each from 0 up to 1 without going back.
void expect_phases(const std::vector<Report>& reports, const std::vector<std::string>& phases) {
  std::vector<std::string> seen;
  double last = -1;
  for (const Report& r : reports) {
    EXPECT_GE(r.fraction, 0.0);
    EXPECT_LE(r.fraction, 1.0);
    if (seen.empty() || seen.back() != r.phase) {
      if (!seen.empty()) EXPECT_EQ(last, 1.0) << "phase " << seen.back() << " did not end at 1";
      EXPECT_EQ(r.fraction, 0.0) << "phase " << r.phase << " did not start at 0";
      seen.push_back(r.phase);
    } else {
      EXPECT_GE(r.fraction, last) << "phase " << r.phase << " went backwards";
    }
    last = r.fraction;
  }
  EXPECT_EQ(last, 1.0);
  EXPECT_EQ(seen, phases);
}

void expect_same_mesh(const MeshData& a, const MeshData& b) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.trifaces, b.trifaces);
  EXPECT_EQ(a.triface_markers, b.triface_markers);
  EXPECT_EQ(a.tet_attributes, b.tet_attributes);
}

TEST(Progress, PointSetPhasesAndSameMeshAsWithoutCallback) {
  const MeshData in = random_points(3000, 1);
  MeshData with;
  const std::vector<Report> reports = run_recorded("Q", in, &with);
  expect_phases(reports, {"delaunay", "output"});
  // About one report per percent: a hot loop never calls back per point.
  EXPECT_LE(reports.size(), 2u * 105u);
  EXPECT_GE(reports.size(), 50u);
  expect_same_mesh(with, tetmesh::tetrahedralize("Q", in));
}

TEST(Progress, TwoPartInsertionReportsAndCancels) {
  // Above the size where the Delaunay core inserts in two parts (on two threads).
  const MeshData in = random_points(60000, 2);
  MeshData with;
  const std::vector<Report> reports = run_recorded("Q", in, &with);
  expect_phases(reports, {"delaunay", "output"});
  std::size_t delaunay_reports = 0;
  for (const Report& r : reports) delaunay_reports += r.phase == "delaunay" ? 1 : 0;
  EXPECT_GE(delaunay_reports, 50u);

  for (double stop_at : {0.05, 0.5, 0.9}) {
    bool stopped = false;
    try {
      tetmesh::tetrahedralize("Q", in, {}, [&](std::string_view p, double f) {
        stopped = stopped || (p == "delaunay" && f >= stop_at);
        return !stopped;
      });
      ADD_FAILURE() << "not cancelled at " << stop_at;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Cancelled);
      EXPECT_NE(std::string(e.what()).find("delaunay"), std::string::npos) << e.what();
    }
  }
  expect_same_mesh(with, tetmesh::tetrahedralize("Q", in));
}

TEST(Progress, PlcPhases) {
  const std::vector<Report> reports = run_recorded("pAQ", bar2(), nullptr);
  expect_phases(reports, {"plc", "delaunay", "segments", "facets", "regions", "output"});
}

// Cancelling at every single report, in turn: each run ends with Error{Cancelled} naming the
// phase, and a normal run afterwards gives the same mesh as before.
void cancel_at_every_report(const std::string& switches, const MeshData& in) {
  MeshData reference;
  const std::vector<Report> reports = run_recorded(switches, in, &reference);
  ASSERT_FALSE(reports.empty());
  for (std::size_t k = 0; k < reports.size(); ++k) {
    std::size_t calls = 0;
    try {
      tetmesh::tetrahedralize(switches, in, {}, [&](std::string_view, double) {
        return calls++ < k;
      });
      ADD_FAILURE() << "run not cancelled at report " << k;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Cancelled) << e.what();
      EXPECT_NE(std::string(e.what()).find(reports[k].phase), std::string::npos)
          << "report " << k << ": " << e.what();
    }
    EXPECT_EQ(calls, k + 1) << "the run went on calling back after it was cancelled";
  }
  MeshData again;
  run_recorded(switches, in, &again);
  expect_same_mesh(reference, again);
}

TEST(Progress, CancelAtEveryReportOfAPointSet) { cancel_at_every_report("Q", random_points(500, 3)); }

TEST(Progress, CancelAtEveryReportOfAPlc) { cancel_at_every_report("pAQ", bar2()); }

TEST(Progress, QuietDoesNotSilenceTheCallback) {
  // -Q silences the log only; a program may still draw its own progress bar.
  const std::vector<Report> reports = run_recorded("Q", random_points(200, 4), nullptr);
  EXPECT_FALSE(reports.empty());
}

}  // namespace
