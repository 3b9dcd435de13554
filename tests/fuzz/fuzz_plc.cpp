// libFuzzer target for `tetrahedralize("pQS400", plc)`: the constrained Delaunay tetrahedralization
// of small PLCs built from the bytes. Every run must either throw tetmesh::Error of kind Input or
// Infeasible, or return a mesh passing the checks of tests/unit/cdt/plc_properties.h (exact
// self-check, positive tets, volume = enclosed volume when the facets bound one closed surface,
// boundary faces on facets, output faces on their facets' planes and covering their areas).
// With -Y, no output face on the domain's boundary (a face of one tet) may have a Steiner point
// as a corner; with -YY, no face with a facet marker; the one refusal -Y may add is Infeasible
// naming a point that "cannot be kept off the boundary". Anything else aborts, so the fuzzer
// keeps the input.
//
// An input whose first byte is below 0x80 (any text file: .poly or .smesh from tests/data and
// corpora/, which tools/fuzz uses as seeds) is read as .poly text, or as .smesh when it is not a
// valid .poly. Otherwise the low 7 bits of byte 0 choose the mode and options:
//   bit 0     0: a free PLC: 4 to 12 points on a grid, 1 to 16 triangles or quads;
//             1: a closed template surface (tetrahedron, octahedron, cube, twisted prism, two
//                stacked cubes with an internal facet) with its vertices moved on the grid;
//   bit 1     switches "pQAS400" instead of "pQS400"   bit 2  add a volume hole point
//   bit 3     add region points                bit 5  quarter grid (step 1/4) instead of 1/2
//   bit 4     add "Y" to the switches ("YY" together with bit 6)
//   bit 6     add isolated points and segments inside facets (exactly on their planes)
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <map>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "../unit/cdt/plc_properties.h"
#include "plc/nearly_planar.h"
#include "plc/plc.h"
#include "tetmesh/options.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"
#include "tetmesh/tetrahedralize.h"

namespace {

using tetmesh::MeshData;

class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  unsigned next() { return pos_ < size_ ? data_[pos_++] : 0u; }
  bool empty() const { return pos_ >= size_; }
  std::string_view rest() const {
    return {reinterpret_cast<const char*>(data_) + pos_, size_ - pos_};
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

[[noreturn]] void fail(const std::string& what, const MeshData& in) {
  std::fprintf(stderr, "fuzz_plc: %s\n", what.c_str());
  std::fprintf(stderr, "fuzz_plc: input %zu points, %zu facets, %zu holes, %zu regions\n",
               in.num_points(), in.facets.size(), in.num_holes(), in.num_regions());
  for (std::size_t i = 0; i < in.num_points(); ++i)
    std::fprintf(stderr, "  p%zu %.17g %.17g %.17g\n", i, in.points[3 * i], in.points[3 * i + 1],
                 in.points[3 * i + 2]);
  for (std::size_t f = 0; f < in.facets.size(); ++f) {
    std::fprintf(stderr, "  f%zu:", f);
    for (const auto& poly : in.facets[f].polygons) {
      std::fprintf(stderr, " [");
      for (int v : poly) std::fprintf(stderr, " %d", v);
      std::fprintf(stderr, " ]");
    }
    std::fprintf(stderr, "\n");
  }
  std::abort();
}

void add_point(MeshData& m, double x, double y, double z) {
  m.points.push_back(x);
  m.points.push_back(y);
  m.points.push_back(z);
}

void add_facet(MeshData& m, std::vector<int> poly) {
  tetmesh::Facet f;
  f.polygons.push_back(std::move(poly));
  m.facets.push_back(std::move(f));
}

// Free PLC: up to 12 points with coordinates 0..15 grid steps, up to 16 triangles or quads.
void free_plc(Bytes& b, double step, MeshData& m) {
  const int n = 4 + static_cast<int>(b.next() % 9);
  for (int i = 0; i < n; ++i) {
    const double x = (b.next() % 16) * step, y = (b.next() % 16) * step, z = (b.next() % 16) * step;
    add_point(m, x, y, z);
  }
  const int facets = 1 + static_cast<int>(b.next() % 16);
  for (int f = 0; f < facets && !b.empty(); ++f) {
    const int corners = (b.next() % 3 == 0) ? 4 : 3;
    // Distinct corners (repeats are refused up front and teach the fuzzer nothing).
    std::vector<int> left;
    for (int i = 0; i < n; ++i) left.push_back(i);
    std::vector<int> poly;
    for (int c = 0; c < corners; ++c) {
      const std::size_t k = b.next() % left.size();
      poly.push_back(left[k]);
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
    }
    add_facet(m, poly);
  }
}

// Closed template surfaces in grid units (0..16); `internal` lists facets inside the volume.
struct Template {
  std::vector<int> coords;
  std::vector<std::vector<int>> faces;
  std::vector<int> internal;
};

std::vector<Template> templates() {
  std::vector<Template> t;
  t.push_back({{2, 2, 2, 14, 2, 2, 2, 14, 2, 2, 2, 14}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, {}});
  t.push_back({{14, 8, 8, 2, 8, 8, 8, 14, 8, 8, 2, 8, 8, 8, 14, 8, 8, 2},
               {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}},
               {}});
  {
    Template c;
    for (int i = 0; i < 8; ++i) {
      c.coords.push_back(i & 1 ? 14 : 2);
      c.coords.push_back(i & 2 ? 14 : 2);
      c.coords.push_back(i & 4 ? 14 : 2);
    }
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      c.faces.push_back({q[0], q[1], q[2]});
      c.faces.push_back({q[0], q[2], q[3]});
    }
    t.push_back(c);
  }
  // Triangular prism, top turned: the bytes move it into Schönhardt-like twists.
  t.push_back({{14, 8, 2, 5, 13, 2, 5, 3, 2, 12, 13, 14, 2, 8, 14, 12, 3, 14},
               {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}},
               {}});
  {
    // Two cubes stacked in z sharing the quad at z = 8 (an internal facet, two triangles).
    Template s;
    for (int i = 0; i < 12; ++i) {
      s.coords.push_back(i & 1 ? 14 : 2);
      s.coords.push_back(i & 2 ? 14 : 2);
      s.coords.push_back(2 + 6 * (i / 4));
    }
    auto quad = [&](int a, int b, int c, int d) {
      s.faces.push_back({a, b, c});
      s.faces.push_back({a, c, d});
    };
    quad(0, 2, 3, 1);
    quad(8, 9, 11, 10);
    for (int l = 0; l < 2; ++l) {
      const int o = 4 * l;
      quad(o + 0, o + 1, o + 5, o + 4);
      quad(o + 2, o + 6, o + 7, o + 3);
      quad(o + 0, o + 4, o + 6, o + 2);
      quad(o + 1, o + 3, o + 7, o + 5);
    }
    s.internal = {static_cast<int>(s.faces.size()), static_cast<int>(s.faces.size()) + 1};
    quad(4, 5, 7, 6);
    t.push_back(s);
  }
  return t;
}

// Returns the facets that are internal (inside the volume), for the volume computation.
std::vector<int> template_plc(Bytes& b, double step, MeshData& m) {
  static const std::vector<Template> all = templates();
  const Template& t = all[b.next() % all.size()];
  const std::size_t n = t.coords.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    double c[3];
    for (int k = 0; k < 3; ++k) {
      const unsigned r = b.next();
      // Mostly small moves; a high byte is a free jump anywhere on the grid.
      const int d = r >= 240 ? static_cast<int>(r % 17) - t.coords[3 * i + static_cast<std::size_t>(k)]
                             : static_cast<int>(r % 7) - 3;
      c[k] = (t.coords[3 * i + static_cast<std::size_t>(k)] + d) * step;
    }
    add_point(m, c[0], c[1], c[2]);
  }
  for (const auto& f : t.faces) add_facet(m, f);
  return t.internal;
}

// Isolated points and segments inside facets: points (2a + b + c) / 4 of a facet's first three
// corners (exact in binary, so exactly on its plane), or midpoints of its edges.
void add_facet_extras(Bytes& b, MeshData& m) {
  const int count = static_cast<int>(b.next() % 4);
  for (int e = 0; e < count && !m.facets.empty(); ++e) {
    auto& facet = m.facets[b.next() % m.facets.size()];
    const std::vector<int> poly = facet.polygons[0];
    if (poly.size() < 3) continue;
    const auto corner = [&](std::size_t i, int k) {
      return m.points[3 * static_cast<std::size_t>(poly[i % poly.size()]) + static_cast<std::size_t>(k)];
    };
    std::vector<int> added;
    const int kind = static_cast<int>(b.next() % 3);  // 0 point, 1 segment, 2 edge midpoint
    for (int j = 0; j < (kind == 1 ? 2 : 1); ++j) {
      const std::size_t a = b.next();
      double p[3];
      for (int k = 0; k < 3; ++k)
        p[k] = kind == 2 ? (corner(a, k) + corner(a + 1, k)) / 2
                         : (2 * corner(a, k) + corner(a + 1, k) + corner(a + 2, k)) / 4;
      added.push_back(static_cast<int>(m.num_points()));
      add_point(m, p[0], p[1], p[2]);
    }
    facet.polygons.push_back(added);
  }
}

// Output faces with a Steiner point (an output point past the input ones) as a corner: those on
// the domain's boundary (level 1, -Y: a face of one tet) or those with a facet marker (level 2).
std::size_t faces_with_steiner_corners(const MeshData& in, const MeshData& out, int level) {
  std::map<std::array<int, 3>, int> uses;
  for (std::size_t t = 0; t < out.num_tets(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f{};
      std::size_t k = 0;
      for (int c = 0; c < 4; ++c)
        if (c != skip) f[k++] = out.tets[4 * t + static_cast<std::size_t>(c)];
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  const int inputs = static_cast<int>(in.num_points());
  std::size_t found = 0;
  for (std::size_t i = 0; i < out.num_trifaces(); ++i) {
    std::array<int, 3> f{out.trifaces[3 * i], out.trifaces[3 * i + 1], out.trifaces[3 * i + 2]};
    std::sort(f.begin(), f.end());
    const bool protected_face =
        level == 1 ? uses[f] == 1 : i < out.triface_markers.size() && out.triface_markers[i] != 0;
    if (protected_face && f[2] >= inputs) ++found;
  }
  return found;
}

void volume_point(Bytes& b, double step, std::vector<double>& to) {
  for (int k = 0; k < 3; ++k) to.push_back((b.next() % 33) * step / 2);
}

// How often -Y/-YY was asked for, meshed and refused, printed when the fuzzer exits.
struct YTally {
  std::size_t runs = 0, meshed = 0, refused = 0;
  ~YTally() {
    if (runs > 0)
      std::fprintf(stderr, "fuzz_plc: -Y/-YY runs %zu, meshed %zu, refused (cannot be kept off) %zu\n",
                   runs, meshed, refused);
  }
} y_tally;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes b(data, size);
  const unsigned first = size > 0 ? data[0] : 0u;
  const bool text = first < 0x80u;
  const unsigned flags = text ? 0u : b.next() & 0x7fu;
  const double step = (flags & 32u) ? 0.25 : 0.5;
  MeshData in;
  std::vector<int> internal;
  if (text) {
    try {
      tetmesh::io::parse_poly(b.rest(), "fuzz.poly", in);
    } catch (const tetmesh::Error&) {
      in = MeshData();
      try {
        tetmesh::io::parse_smesh(b.rest(), "fuzz.smesh", in);
      } catch (const tetmesh::Error&) {
        return 0;
      }
    }
    // Keep runs short: the fuzzer looks for wrong answers, not for slow big inputs.
    std::size_t corners = 0;
    for (const auto& f : in.facets)
      for (const auto& p : f.polygons) corners += p.size();
    if (in.num_points() > 64 || in.facets.size() > 64 || corners > 512) return 0;
  } else {
    if (flags & 1u) internal = template_plc(b, step, in);
    else free_plc(b, step, in);
    if (flags & 64u) add_facet_extras(b, in);
    if (flags & 4u) volume_point(b, step, in.holes);
    if (flags & 8u) {
      const int count = 1 + static_cast<int>(b.next() % 3);
      for (int r = 0; r < count; ++r) {
        volume_point(b, step, in.regions);
        in.regions.push_back(static_cast<double>(b.next()));
        in.regions.push_back(-1);
      }
    }
  }
  in.facet_markers.clear();
  for (std::size_t f = 0; f < in.facets.size(); ++f) in.facet_markers.push_back(100 + static_cast<int>(f));

  // -S caps recovery so that a PLC needing thousands of Steiner points (conforming recovery on
  // sharp dihedral angles, corpora/regressions/twisted-prism-steiner-blowup) ends in a budget
  // error instead of a libFuzzer timeout; the budget path itself is then fuzzed too.
  const int keep_level = (flags & 16u) ? ((flags & 64u) ? 2 : 1) : 0;
  std::string switches = (flags & 2u) ? "pQAS400" : "pQS400";
  switches += std::string(static_cast<std::size_t>(keep_level), 'Y');
  if (keep_level > 0) ++y_tally.runs;
  MeshData out;
  try {
    out = tetmesh::tetrahedralize(switches, in);
  } catch (const tetmesh::Error& e) {
    if (e.kind() == tetmesh::ErrorKind::Input || e.kind() == tetmesh::ErrorKind::Infeasible) {
      if (keep_level > 0 && std::string_view(e.what()).find("cannot be kept off the boundary") !=
                                std::string_view::npos)
        ++y_tally.refused;
      return 0;
    }
    fail(std::string("Error of kind ") + tetmesh::to_string(e.kind()) + ": " + e.what(), in);
  } catch (const std::exception& e) {
    fail(std::string("unexpected exception: ") + e.what(), in);
  }

  // A facet planar only within -T is meshed as the triangles build_plc cut it into (what -C
  // verifies): its area and the enclosed volume are those of the cut, which on a thin domain
  // can differ from a fan of the polygon by much more than any relative tolerance (a needle
  // quad 7e11 long and 1 wide, v/l^3 ~ 1e-24, its two triangulations half the volume apart:
  // corpora/regressions/needle-quad-nearly-planar.smesh).
  const tetmesh::plc::Plc plc = tetmesh::plc::build_plc(in, tetmesh::parse_switches(switches));
  if (internal.empty() && !tetmesh::plc::cut_facets(plc).empty())
    in = tetmesh::plc::with_cut_facets(in, plc);
  tetmesh::test::Expected expected = tetmesh::test::expected_from_plc(in);
  if (!internal.empty()) {
    MeshData outer = in;
    for (auto it = internal.rbegin(); it != internal.rend(); ++it)
      outer.facets.erase(outer.facets.begin() + *it);
    expected.volume = tetmesh::test::enclosed_volume(outer);
  }
  // Grid inputs: Steiner points are rounded, so compare to a relative 1e-9.
  expected.volume_tolerance = 1e-9;
  expected.area_tolerance = 1e-9;
  // A text seed may have a facet planar only within -T (corpora/plc/nearly-planar-top-with-
  // hole.poly): its faces then lie up to that far (-T is 1e-8 relative) off the facet's plane.
  if (text) expected.plane_tolerance = 1e-8;
  // Areas are only all covered when the facets bound the domain (one closed surface).
  const bool areas = expected.volume.has_value();
  std::vector<std::string> problems = tetmesh::test::check_plc_mesh(in, out, expected, areas);
  if ((flags & 2u) && out.tet_attributes.size() != out.num_tets())
    problems.push_back("-A: " + std::to_string(out.tet_attributes.size()) + " attributes for " +
                       std::to_string(out.num_tets()) + " tets");
  if (keep_level > 0) {
    ++y_tally.meshed;
    const std::size_t bad = faces_with_steiner_corners(in, out, keep_level);
    if (bad > 0)
      problems.push_back(std::string(keep_level == 1 ? "-Y: " : "-YY: ") + std::to_string(bad) +
                         " protected faces with a Steiner corner");
  }
  if (!problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += p + "; ";
    fail(all, in);
  }
  return 0;
}
