#include "cdt/detect_intersections.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "plc/facet_triangles.h"
#include "plc/intersections.h"
#include "plc/plc.h"

namespace tetmesh::cdt {
namespace {

// The input point (0-based) a PLC vertex stands for: merged duplicates report the first.
int input_point(const plc::Plc& plc, int v) {
  return plc.input_of_vertex[static_cast<std::size_t>(v)];
}

// "(   5,    8,    6)": corners numbered as in the file, in TetGen's -d layout.
std::string corners_text(const plc::Plc& plc, const plc::FacetTriangle& t) {
  char text[64];
  std::snprintf(text, sizeof text, "(%4d, %4d, %4d)", input_point(plc, t.v[0]) + plc.first_number,
                input_point(plc, t.v[1]) + plc.first_number,
                input_point(plc, t.v[2]) + plc.first_number);
  return text;
}

int facet_number(const plc::Plc& plc, const plc::FacetTriangle& t) {
  return plc.facets[static_cast<std::size_t>(t.facet)].input_facet + plc.first_number;
}

// " (bar.poly:14, bar.poly:28)": where the two facets were read, after TetGen's line so that
// its shape still parses; "" when neither is known ("?" for one that is not).
std::string places_text(const plc::Plc& plc, const plc::FacetTriangle& a,
                        const plc::FacetTriangle& b) {
  auto place = [&](const plc::FacetTriangle& t) {
    return plc.sources.place(
        static_cast<std::size_t>(plc.facets[static_cast<std::size_t>(t.facet)].input_facet));
  };
  const std::string pa = place(a), pb = place(b);
  if (pa.empty() && pb.empty()) return "";
  return " (" + (pa.empty() ? "?" : pa) + ", " + (pb.empty() ? "?" : pb) + ")";
}

}  // namespace

MeshData detect_intersections(const Options& options, const MeshData& in, const LogSink& log) {
  const plc::Plc plc = plc::build_plc(in, options);
  const std::vector<plc::FacetTriangle> tris = plc::facet_triangles(plc);
  const std::vector<plc::Intersection> pairs =
      plc::find_intersections(plc.points.data(), plc.num_vertices(), tris);

  if (log) {
    log("Detecting self-intersecting facets...");
    for (const plc::Intersection& p : pairs) {
      const plc::FacetTriangle& a = tris[static_cast<std::size_t>(p.triangle_a)];
      const plc::FacetTriangle& b = tris[static_cast<std::size_t>(p.triangle_b)];
      log("  Facet #" + std::to_string(facet_number(plc, a)) + " intersects facet #" +
          std::to_string(facet_number(plc, b)) + " at triangles:" + places_text(plc, a, b));
      log("    " + corners_text(plc, a) + " and " + corners_text(plc, b));
    }
    log("");
    if (pairs.empty())
      log("No faces are intersecting.");
    else
      log("!! Found " + std::to_string(pairs.size()) + " pairs of faces are intersecting.");
  }

  MeshData out;
  out.first_number = in.first_number;
  out.points = in.points;
  out.num_point_attributes = in.num_point_attributes;
  out.point_attributes = in.point_attributes;
  out.point_markers = in.point_markers;
  // Each intersecting triangle once, in triangle order (facet order, then the facet's own).
  std::vector<int> hit;
  for (const plc::Intersection& p : pairs) {
    hit.push_back(p.triangle_a);
    hit.push_back(p.triangle_b);
  }
  std::sort(hit.begin(), hit.end());
  hit.erase(std::unique(hit.begin(), hit.end()), hit.end());
  for (int t : hit) {
    const plc::FacetTriangle& tri = tris[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) out.trifaces.push_back(input_point(plc, tri.v[k]));
    out.triface_markers.push_back(plc.facets[static_cast<std::size_t>(tri.facet)].marker);
  }
  return out;
}

}  // namespace tetmesh::cdt
