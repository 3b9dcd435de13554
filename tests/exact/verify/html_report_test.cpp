// tetcheck --html's pieces: escaping, the planar cut, culprit tets, tet measures, histograms
// and the assembled page (the page in a browser: tests/html_report).
#include "html_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "culprit_tets.h"
#include "cut_picture.h"
#include "exact/verify/verify_fixtures.h"
#include "html_escape.h"
#include "mesh_cut.h"
#include "quality_charts.h"
#include "svg_histogram.h"
#include "tet_measures.h"

namespace {

using namespace tetreport;

double polygon_area(const CutPolygon& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.corners.size(); ++i) {
    const auto& u = p.corners[i];
    const auto& v = p.corners[(i + 1) % p.corners.size()];
    a += u[0] * v[1] - v[0] * u[1];
  }
  return a / 2;  // positive: counter-clockwise
}

tetmesh::MeshData unit_tet() {
  tetmesh::MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.tets = {0, 1, 2, 3};
  return m;
}

// n^3 unit cubes, each split into the 6 tets of its Kuhn (path) subdivision.
tetmesh::MeshData kuhn_grid(int n) {
  tetmesh::MeshData m;
  auto id = [&](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.points.insert(m.points.end(), {double(i), double(j), double(k)});
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          m.tets.push_back(id(c[0], c[1], c[2]));
          for (int step : p) {
            ++c[step];
            m.tets.push_back(id(c[0], c[1], c[2]));
          }
        }
  return m;
}

std::size_t occurrences(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(html_report, escapes_markup_quotes_and_control_bytes) {
  EXPECT_EQ(html_escape("<a href=\"x\">&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(html_escape(std::string("a\x01"
                                    "b")),
            "a&#xFFFD;b");
  EXPECT_EQ(html_escape("plain\ttext\n"), "plain\ttext\n");
}

TEST(html_report, cut_of_one_tet_is_its_section) {
  tetmesh::MeshData m = unit_tet();
  std::vector<CutPolygon> z = cut_mesh(m, {2, 0.5});  // triangle (0,0) (0.5,0) (0,0.5) in (x, y)
  ASSERT_EQ(z.size(), 1u);
  EXPECT_EQ(z[0].corners.size(), 3u);
  EXPECT_NEAR(polygon_area(z[0]), 0.125, 1e-15);
  std::vector<CutPolygon> x = cut_mesh(m, {0, 0.25});  // in (y, z): legs 0.75
  ASSERT_EQ(x.size(), 1u);
  EXPECT_NEAR(polygon_area(x[0]), 0.5 * 0.75 * 0.75, 1e-15);
  // A plane through a face or a vertex only touches the tet: no section.
  EXPECT_TRUE(cut_mesh(m, {2, 0}).empty());
  EXPECT_TRUE(cut_mesh(m, {2, 1}).empty());
  EXPECT_TRUE(cut_mesh(m, {1, 2}).empty());
}

TEST(html_report, sections_of_a_mesh_tile_the_section_of_its_domain) {
  tetmesh::MeshData m = verify_test::star_mesh();  // tiles the unit tet
  for (double z : {0.1, 0.3, 0.7}) {
    std::vector<CutPolygon> cut = cut_mesh(m, {2, z});
    double area = 0;
    for (const CutPolygon& p : cut) {
      EXPECT_GE(p.corners.size(), 3u);
      EXPECT_LE(p.corners.size(), 4u);
      area += polygon_area(p);
    }
    EXPECT_NEAR(area, 0.5 * (1 - z) * (1 - z), 1e-14) << "z = " << z;
  }
  // z = 0.3 passes through the centre vertex: the tet below it (0 1 2 4) only touches it.
  EXPECT_EQ(cut_mesh(m, {2, 0.3}).size(), 3u);
}

TEST(html_report, two_corners_on_each_side_give_a_quadrilateral) {
  tetmesh::MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1};
  m.tets = {0, 1, 2, 3};
  std::vector<CutPolygon> cut = cut_mesh(m, {2, 0.5});  // the square [0, 0.5]^2
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_EQ(cut[0].corners.size(), 4u);
  EXPECT_NEAR(polygon_area(cut[0]), 0.25, 1e-15);
}

TEST(html_report, tets_with_missing_corners_are_skipped) {
  tetmesh::MeshData m = unit_tet();
  m.tets = {0, 1, 2, 7};  // corner 7 does not exist
  EXPECT_TRUE(cut_mesh(m, {2, 0.5}).empty());
  TetMeasures t = measure_tets(m);
  EXPECT_FALSE(t.usable[0]);
  double lo[3], hi[3];
  EXPECT_FALSE(used_bounding_box(m, lo, hi));
}

TEST(html_report, a_capped_cut_keeps_the_culprits_and_samples_the_rest) {
  tetmesh::MeshData m = kuhn_grid(20);  // 48000 tets; all 6 of a cube cross z = 10.3
  const TetMeasures measures = measure_tets(m);
  std::vector<char> culprit(m.num_tets(), 0), worst(m.num_tets(), 0);
  const std::size_t target = 6 * (10 * 400 + 7 * 20 + 3) + 4;  // a tet in cube (3, 7, 10)
  culprit[target] = 1;
  CutPictureInput in;
  in.mesh = &m;
  in.plane = {2, 10.3};
  for (int i = 0; i < 3; ++i) in.hi[i] = 20;
  in.culprit = &culprit;
  in.worst = &worst;
  in.measures = &measures;
  in.max_polygons = 500;
  CutPicture pic = draw_cut(in);
  EXPECT_EQ(pic.crossing, 2400u);
  EXPECT_EQ(pic.drawn, 500u);
  EXPECT_EQ(pic.culprits_drawn, 1u);
  EXPECT_EQ(pic.others, 2399u);
  EXPECT_EQ(pic.others_drawn, 499u);  // the rest of the budget
  EXPECT_NE(pic.svg.find("<polygon data-tet=\"" + std::to_string(target) + "\""),
            std::string::npos);
  // Ordinary sections cost ~25 bytes each (integer corners in one path): 40000 of them, the
  // cap, stay near 1 MB.
  EXPECT_LT(pic.svg.size(), 40 * pic.drawn + 4096) << pic.svg.size();

  in.max_polygons = 40000;  // no cap: every section drawn
  pic = draw_cut(in);
  EXPECT_EQ(pic.drawn, 2400u);
  EXPECT_EQ(pic.others_drawn, pic.others);
}

TEST(html_report, parses_cut_planes) {
  CutPlane p;
  bool has = true;
  EXPECT_EQ(parse_cut("x", &p, &has), "");
  EXPECT_EQ(p.axis, 0);
  EXPECT_FALSE(has);
  EXPECT_EQ(parse_cut("z=-1.5e-3", &p, &has), "");
  EXPECT_EQ(p.axis, 2);
  EXPECT_TRUE(has);
  EXPECT_EQ(p.position, -1.5e-3);
  for (const char* bad : {"", "w", "z=", "z=abc", "y0.5", "z=1x", "z=inf"})
    EXPECT_NE(parse_cut(bad, &p, &has), "") << bad;
}

TEST(html_report, default_cut_is_normal_to_the_thinnest_side) {
  const double lo[3] = {0, 0, 0}, hi[3] = {4, 1, 2};
  CutPlane p = choose_cut(lo, hi);
  EXPECT_EQ(p.axis, 1);
  EXPECT_EQ(p.position, 0.5);
  // Through a tet's centroid; a flat tet lying in y = 0.25 is cut normal to z instead.
  const double a[3] = {1, 0, 1}, b[3] = {2, 0.5, 1}, c[3] = {1, 0.5, 2}, d[3] = {2, 0, 2};
  const double* const tet[4] = {a, b, c, d};
  p = choose_cut(lo, hi, tet);
  EXPECT_EQ(p.axis, 1);
  EXPECT_EQ(p.position, 0.25);
  const double e[3] = {1, 0.25, 1}, f[3] = {2, 0.25, 1}, g[3] = {1, 0.25, 2}, h[3] = {2, 0.25, 2};
  const double* const flat[4] = {e, f, g, h};
  p = choose_cut(lo, hi, flat);
  EXPECT_EQ(p.axis, 2);
  EXPECT_EQ(p.position, 1.5);
}

TEST(html_report, culprits_of_tets_faces_and_edges) {
  tetmesh::MeshData m = verify_test::bipyramid_mesh();  // tets 0 (0 1 2 3) and 1 (0 2 1 4)
  tetverify::CheckResult passed;
  passed.name = "fine";
  passed.offenders.push_back({"tet", 0, {}, {}, "ignored: the check passed"});
  tetverify::CheckResult delaunay;
  delaunay.name = "delaunay";
  delaunay.passed = false;
  delaunay.offenders.push_back({"face", -1, {0, 1, 2, 3, 4}, {}, "apex 4 in the sphere"});
  Culprits c = culprit_tets(m, {passed, delaunay});
  EXPECT_EQ(c.count, 2u);  // the face with its two apexes: both tets
  EXPECT_EQ(c.first, 0);

  tetverify::CheckResult edge;
  edge.passed = false;
  edge.offenders.push_back({"edge", -1, {1, 4}, {}, "only in tet 1"});
  edge.offenders.push_back({"tet", 0, {}, {}, "listed second"});
  c = culprit_tets(m, {edge});
  EXPECT_EQ(c.count, 2u);
  EXPECT_EQ(c.first, 1);  // the edge came first

  tetverify::CheckResult broken;
  broken.passed = false;
  broken.offenders.push_back({"tet", 5, {}, {}, "no such tet"});
  broken.offenders.push_back({"point", 9, {9}, {}, "no such point"});
  c = culprit_tets(m, {broken});
  EXPECT_EQ(c.count, 0u);
  EXPECT_EQ(c.first, -1);
}

TEST(html_report, measures_of_a_regular_and_a_flat_tet) {
  tetmesh::MeshData m;
  m.points = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1,   // regular
              0, 0, 0, 1, 0,  0,  0,  1, 0,  1,  1,  0};  // flat
  m.tets = {1, 0, 2, 3, 4, 5, 6, 7};                      // the regular one positive
  TetMeasures t = measure_tets(m);
  EXPECT_NEAR(t.volume[0], 8.0 / 3.0, 1e-12);
  EXPECT_NEAR(t.radius_edge[0], std::sqrt(6.0) / 4, 1e-12);
  EXPECT_NEAR(t.min_dihedral[0], std::acos(1.0 / 3) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(t.max_dihedral[0], std::acos(1.0 / 3) * 180 / M_PI, 1e-9);
  EXPECT_EQ(t.volume[1], 0);
  EXPECT_TRUE(std::isinf(t.radius_edge[1]));
  // The flat tet lands in the alert bins of both histograms.
  EXPECT_EQ(volume_histogram(t).series[0].counts[0], 1u);
  EXPECT_EQ(radius_edge_histogram(t).series[0].counts.back(), 1u);
  WorstTets w = worst_tets(t, 0.01);
  ASSERT_EQ(w.order.size(), 1u);
  EXPECT_EQ(w.order[0], 1u);
}

TEST(html_report, histogram_counts_axis_turns_logarithmic_for_wide_ranges) {
  Histogram h;
  h.bin_labels = {"a", "b"};
  h.series.push_back({"tets", "bar", {1000000, 3}});
  EXPECT_TRUE(wants_log_scale(h));
  EXPECT_NE(svg_histogram(h).find("(log count scale)"), std::string::npos);
  h.series[0].counts = {50, 3};
  EXPECT_FALSE(wants_log_scale(h));
}

TEST(html_report, page_of_a_passing_mesh_with_a_hostile_name) {
  tetmesh::MeshData m = verify_test::star_mesh();
  std::vector<tetverify::CheckResult> r =
      tetverify::verify_mesh(m, nullptr, tetverify::VerifyRequest{});
  ReportInput in;
  in.mesh = &m;
  in.results = &r;
  in.mesh_name = "<script>alert(1)</script>";
  in.files = {"a&b.node"};
  std::string page = html_report(in);
  EXPECT_NE(page.find("<h1>PASS</h1>"), std::string::npos);
  EXPECT_EQ(occurrences(page, "<script>"), 1u);  // the page's own
  EXPECT_NE(page.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(page.find("a&amp;b.node"), std::string::npos);
  EXPECT_EQ(occurrences(page, "<svg class=\"hist\""), 3u);
  EXPECT_EQ(occurrences(page, "<svg class=\"cut\""), 1u);
  EXPECT_EQ(page.find("http"), std::string::npos);
}

}  // namespace
