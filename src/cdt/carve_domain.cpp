#include "cdt/carve_domain.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "delaunay/locate.h"
#include "io/c_number.h"
#include "plc/plc_text.h"
#include "predicates/predicates.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using delaunay::face_handle;
using delaunay::tet_of;

constexpr int kUnset = -2;
constexpr int kRemoved = -1;

// Gives `value` to every tet reachable from `seed` across unmarked faces whose region is still
// kUnset.
void flood(const CdtMesh& mesh, TetId seed, int value, std::vector<int>& region) {
  if (region[static_cast<std::size_t>(seed)] != kUnset) return;
  std::vector<TetId> stack{seed};
  region[static_cast<std::size_t>(seed)] = value;
  while (!stack.empty()) {
    const TetId t = stack.back();
    stack.pop_back();
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = face_handle(t, f);
      if (mesh.face_mark(h) != kNoSubface) continue;
      const TetId n = tet_of(mesh.tets().neighbor(h));
      if (region[static_cast<std::size_t>(n)] != kUnset) continue;
      region[static_cast<std::size_t>(n)] = value;
      stack.push_back(n);
    }
  }
}

TetId locate_point(const CdtMesh& mesh, const double* p) {
  std::uint32_t rng = 12345u;
  return delaunay::locate(mesh.tets(), p, mesh.some_real_tet(), rng);
}

// The PLC facet whose subface holds p, or -1. `t` is a tet whose closure holds p; the walk
// visits every tet whose closure holds p, across the faces that hold it (exact orient3d).
int facet_holding(const CdtMesh& mesh, const std::vector<Subface>& subfaces, TetId t,
                  const double* p) {
  const delaunay::TetMesh& tm = mesh.tets();
  if (tm.is_ghost(t)) return -1;  // p is outside the hull
  std::vector<TetId> seen{t}, stack{t};
  while (!stack.empty()) {
    const TetId u = stack.back();
    stack.pop_back();
    const VertexId* c = tm.vertices(u);
    for (int f = 0; f < 4; ++f) {
      const int* k = delaunay::kFaceCorners[f];
      if (predicates::orient3d(mesh.point(c[k[0]]), mesh.point(c[k[1]]), mesh.point(c[k[2]]), p) != 0)
        continue;
      const FaceHandle h = face_handle(u, f);
      const int mark = mesh.face_mark(h);
      if (mark != kNoSubface) return subfaces[static_cast<std::size_t>(mark)].facet;
      const TetId n = tet_of(tm.neighbor(h));
      if (tm.is_ghost(n) || std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
      seen.push_back(n);
      stack.push_back(n);
    }
  }
  return -1;
}

// A hole or region point on a facet does not say which side it means: refuse it, naming both.
TetId locate_off_facets(const CdtMesh& mesh, const plc::Plc& plc,
                        const std::vector<Subface>& subfaces, const double* p, const char* what,
                        std::size_t index) {
  const TetId t = locate_point(mesh, p);
  const int facet = facet_holding(mesh, subfaces, t, p);
  if (facet >= 0)
    throw Error(ErrorKind::Input,
                std::string(what) + " " + std::to_string(index + static_cast<std::size_t>(plc.first_number)) +
                    " (" + io::c_number(p[0], 'f', 6) + ", " + io::c_number(p[1], 'f', 6) + ", " +
                    io::c_number(p[2], 'f', 6) + ") lies on facet " +
                    std::to_string(plc.facets[static_cast<std::size_t>(facet)].input_facet +
                                   plc.first_number) +
                    plc::facet_place_note(plc.sources,
                                          plc.facets[static_cast<std::size_t>(facet)].input_facet) +
                    ", so it does not tell which side it means; move it off the facet");
  return t;
}

// "the PLC encloses no volume": name an edge used by one subface only (an open surface).
[[noreturn]] void throw_no_volume(const CdtMesh& mesh, const plc::Plc& plc,
                                  const std::vector<Subface>& subfaces) {
  std::map<std::pair<VertexId, VertexId>, int> uses;
  for (const Subface& sf : subfaces) {
    if (sf.facet < 0) continue;
    for (int k = 0; k < 3; ++k) {
      VertexId a = sf.v[k], b = sf.v[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      ++uses[{a, b}];
    }
  }
  auto name = [&](VertexId v) {
    if (mesh.kind(v) == PointKind::Input)
      return "point " + std::to_string(plc.input_of_vertex[static_cast<std::size_t>(v)] +
                                       plc.first_number);
    const double* p = mesh.point(v);
    // "%f" as std::to_string(double) printed it, but in the C locale whatever the program's.
    return "Steiner point (" + io::c_number(p[0], 'f', 6) + ", " + io::c_number(p[1], 'f', 6) +
           ", " + io::c_number(p[2], 'f', 6) + ")";
  };
  for (const auto& e : uses) {
    if (e.second != 1) continue;
    throw Error(ErrorKind::Infeasible,
                "the PLC encloses no volume: its surface is open at the edge " +
                    name(e.first.first) + " - " + name(e.first.second) +
                    ", which only one facet uses");
  }
  throw Error(ErrorKind::Infeasible,
              "the PLC encloses no volume: every tetrahedron is outside it or in a hole");
}

}  // namespace

Domain carve_domain(const CdtMesh& mesh, const plc::Plc& plc,
                    const std::vector<Subface>& subfaces, int region_mode) {
  const delaunay::TetMesh& tm = mesh.tets();
  const std::size_t slots = tm.num_slots();
  std::vector<int> region(slots, kUnset);
  for (std::size_t t = 0; t < slots; ++t)
    if (tm.is_dead(static_cast<TetId>(t))) region[t] = kRemoved;
  for (std::size_t t = 0; t < slots; ++t)
    if (region[t] == kUnset && tm.is_ghost(static_cast<TetId>(t)))
      flood(mesh, static_cast<TetId>(t), kRemoved, region);

  Domain d;
  for (std::size_t h = 0; h + 2 < plc.holes.size(); h += 3) {
    const TetId t = locate_off_facets(mesh, plc, subfaces, &plc.holes[h], "hole", h / 3);
    if (region[static_cast<std::size_t>(t)] == kUnset) {
      flood(mesh, t, kRemoved, region);
      ++d.holes_used;
    }
  }
  int regions = 0;
  for (std::size_t t = 0; t < slots; ++t)
    if (region[t] == kUnset) flood(mesh, static_cast<TetId>(t), regions++, region);
  for (std::size_t t = 0; t < slots; ++t)
    if (region[t] >= 0) ++d.num_tets;
  if (d.num_tets == 0) throw_no_volume(mesh, plc, subfaces);

  d.attribute.assign(static_cast<std::size_t>(regions), 0.0);
  d.has_attribute.assign(static_cast<std::size_t>(regions), 0);
  for (std::size_t r = 0; r + 4 < plc.regions.size(); r += 5) {
    const TetId t = locate_off_facets(mesh, plc, subfaces, &plc.regions[r], "region", r / 5);
    const int id = region[static_cast<std::size_t>(t)];
    if (id >= 0) {
      d.attribute[static_cast<std::size_t>(id)] = plc.regions[r + 3];
      d.has_attribute[static_cast<std::size_t>(id)] = 1;
      continue;
    }
    // Outside the domain or in a hole, the point gives its attribute to no region: with -A
    // that is a mistake in the input (tetgen 1.5 crashes on it), so it is refused by name.
    if (region_mode >= 1) {
      const double* p = &plc.regions[r];
      throw Error(ErrorKind::Input,
                  "region point " + std::to_string(r / 5 + static_cast<std::size_t>(plc.first_number)) +
                      " (" + io::c_number(p[0], 'g', 17) + ", " + io::c_number(p[1], 'g', 17) +
                      ", " + io::c_number(p[2], 'g', 17) +
                      ") lies outside the domain or in a hole, so its attribute marks no "
                      "region; move it inside the region it is meant for");
    }
  }
  if (region_mode >= 2) {
    // -AA: regions without a listed attribute get 1, 2, 3, ... skipping listed values.
    std::vector<double> used;
    for (int r = 0; r < regions; ++r)
      if (d.has_attribute[static_cast<std::size_t>(r)]) used.push_back(d.attribute[static_cast<std::size_t>(r)]);
    double next = 1;
    for (int r = 0; r < regions; ++r) {
      if (d.has_attribute[static_cast<std::size_t>(r)]) continue;
      while (std::find(used.begin(), used.end(), next) != used.end()) ++next;
      d.attribute[static_cast<std::size_t>(r)] = next++;
    }
  }
  d.region = std::move(region);
  return d;
}

}  // namespace tetmesh::cdt
