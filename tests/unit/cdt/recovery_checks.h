// Runs boundary recovery on a PLC and checks what any correct result must satisfy: a valid
// mesh, every subsegment an edge, every subface a marked face, the constrained Delaunay
// property, kept tets positive (exactly). Shared by the recovery and cavity recovery tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

#include "cdt/carve_domain.h"
#include "cdt/cdt_check.h"
#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc/plc.h"
#include "predicates/predicates.h"

namespace tetmesh::cdt::test {

inline double tet_volume(const double* a, const double* b, const double* c, const double* d) {
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = b[k] - a[k];
    v[k] = c[k] - a[k];
    w[k] = d[k] - a[k];
  }
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
}

// The volume a closed PLC of single-polygon facets encloses (each polygon fanned from its
// first corner).
inline double surface_volume(const plc::Plc& p) {
  double v = 0;
  const double o[3] = {0, 0, 0};
  for (const auto& f : p.facets) {
    const auto& poly = f.polygons[0];
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
      v += tet_volume(o, p.point(poly[0]), p.point(poly[i]), p.point(poly[i + 1]));
  }
  return std::fabs(v);
}

struct Recovered {
  double volume = 0;         // of the kept tets
  std::size_t tets = 0;      // kept
  std::size_t steiner = 0;   // mesh points beyond the input's
  RecoveryStats stats;
};

// `cavity`: facets by cavity retriangulation (the default) or the older conforming method.
inline Recovered recover_and_check(const plc::Plc& plc, bool cavity = true) {
  CdtMesh mesh(plc.points);
  Recovery recovery(plc, mesh, -1);
  recovery.set_cavity_recovery(cavity);
  recovery.run();
  EXPECT_EQ(mesh.tets().check(), "");
  for (const auto& chain : recovery.segment_chains())
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
      EXPECT_TRUE(mesh.find_edge(chain[i], chain[i + 1]));
  for (const auto& list : recovery.facet_subfaces())
    for (int id : list) {
      const Subface& sf = recovery.subfaces()[static_cast<std::size_t>(id)];
      const FaceHandle h = mesh.find_face(sf.v[0], sf.v[1], sf.v[2]);
      EXPECT_NE(h, delaunay::kNoFace);
      if (h != delaunay::kNoFace) {
        EXPECT_NE(mesh.face_mark(h), kNoSubface);
      }
    }
  const Domain d = carve_domain(mesh, plc, recovery.subfaces(), 0);
  const CdtCheck cdt = check_constrained_delaunay(mesh, d);
  EXPECT_EQ(cdt.violations, 0u) << cdt.first;
  Recovered r;
  for (std::size_t t = 0; t < d.region.size(); ++t) {
    if (d.region[t] < 0) continue;
    const VertexId* c = mesh.tets().vertices(static_cast<TetId>(t));
    const double* p[4] = {mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), mesh.point(c[3])};
    EXPECT_LT(predicates::orient3d(p[0], p[1], p[2], p[3]), 0);  // positive (tet_mesh.h)
    const double v = tet_volume(p[0], p[1], p[2], p[3]);
    EXPECT_GT(v, 0);
    r.volume += v;
    ++r.tets;
  }
  r.steiner = mesh.num_points() - mesh.num_input_points();
  r.stats = recovery.stats();
  return r;
}

}  // namespace tetmesh::cdt::test
