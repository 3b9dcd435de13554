#include "cdt/remove_boundary_vertex.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <vector>

#include "cdt/fill_polyhedron.h"
#include "cdt/outline_triangulation.h"
#include "plc/projection.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using delaunay::face_handle;
using delaunay::face_of;
using delaunay::kFaceCorners;
using delaunay::kGhost;
using delaunay::tet_of;
using Tri = std::array<VertexId, 3>;
using Tet = std::array<VertexId, 4>;

// The subfaces of one facet side around p, their outline without p, and that outline
// re-triangulated, oriented to face sector[0] (reversed, they face sector[1]).
struct Fan {
  int facet = -1;
  std::vector<int> subfaces;
  std::vector<VertexId> outline;
  std::vector<Tri> triangles;
  std::vector<std::vector<Tri>> alternatives;  // other triangulations of the outline, oriented
  int sector[2] = {-1, -1};
};

Tri reversed(const Tri& t) { return {t[1], t[0], t[2]}; }

bool has_corner(const Tri& t, VertexId v) { return t[0] == v || t[1] == v || t[2] == v; }

class Remover {
  static constexpr std::size_t kUnlimited = static_cast<std::size_t>(-1);
  static constexpr std::size_t kAlternatives = 16;  // triangulations kept per fan outline
  static constexpr std::size_t kCombinations = 64;  // combinations of them tried

 public:
  Remover(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery, VertexId p, int max_ears)
      : mesh_(mesh), plc_(plc), recovery_(recovery), p_(p), max_ears_(max_ears) {}

  VertexRemoval run() {
    VertexRemoval r;
    mesh_.for_each_tet_around(p_, [&](TetId t) { star_.push_back(t); });
    interior_ = mesh_.kind(p_) == PointKind::InVolume;
    if (interior_) {
      // No facet through it: one sector, re-filled from a corner or not at all.
      if (!find_sectors(r.why)) return r;
      std::vector<Tet> fresh;
      std::vector<std::array<double, 3>> none;
      if (num_sectors_ != 1 || !fill_sector(0, fresh, none, r.why, false)) return r;
      commit(fresh, none);
      r.removed = true;
      return r;
    }
    if (!find_fans(r.why) || !find_sectors(r.why) || !triangulate_fans(r.why)) return r;
    std::vector<Tet> fresh;
    std::vector<std::array<double, 3>> new_points;
    bool filled = fill_all(fresh, new_points, r.why, kUnlimited, &hard_);
    if (!filled || !new_points.empty()) {
      // Another triangulation of the outlines may need no new point (or make one possible):
      // try the combinations of each fan's alternatives, a bounded number of them.
      std::vector<std::size_t> choice(fans_.size(), 0);
      std::vector<std::vector<Tri>> greedy;
      for (const Fan& fan : fans_) greedy.push_back(fan.triangles);
      std::vector<std::vector<Tri>> best = greedy;
      for (std::size_t tried = 0; tried < kCombinations; ++tried) {
        // Next combination (odometer over the fans' alternatives).
        std::size_t f = 0;
        while (f < fans_.size() && ++choice[f] > fans_[f].alternatives.size()) choice[f++] = 0;
        if (f == fans_.size()) break;
        for (std::size_t k = 0; k < fans_.size(); ++k)
          fans_[k].triangles = choice[k] == 0 ? greedy[k] : fans_[k].alternatives[choice[k] - 1];
        std::vector<Tet> try_fresh;
        std::vector<std::array<double, 3>> try_points;
        std::string try_why;
        // Only fewer points than the best so far count: a part that needs a point more, or
        // cannot be filled, ends the combination; the parts that were hard before go first.
        const std::size_t budget = filled ? new_points.size() - 1 : kUnlimited;
        bool hopeless = false;
        for (int h : hard_) {
          std::vector<Tet> scratch;
          std::vector<std::array<double, 3>> scratch_points;
          if (!fill_sector(h, scratch, scratch_points, try_why, budget > 0)) hopeless = true;
          if (hopeless) break;
        }
        if (hopeless || !fill_all(try_fresh, try_points, try_why, budget)) continue;
        if (!filled || try_points.size() < new_points.size()) {
          filled = true;
          fresh = try_fresh;
          new_points = try_points;
          for (std::size_t k = 0; k < fans_.size(); ++k) best[k] = fans_[k].triangles;
          if (new_points.empty()) break;
        }
      }
      for (std::size_t k = 0; k < fans_.size(); ++k) fans_[k].triangles = best[k];
      if (!filled) return r;
    }
    commit(fresh, new_points);
    r.removed = true;
    r.volume_points = new_points.size();
    return r;
  }

 private:
  std::string facet_name(int facet) const {
    return std::to_string(plc_.facets[static_cast<std::size_t>(facet)].input_facet + plc_.first_number);
  }
  int corner_of_p(TetId t) const {
    const VertexId* c = mesh_.tets().vertices(t);
    for (int k = 0; k < 4; ++k)
      if (c[k] == p_) return k;
    throw Error(ErrorKind::Internal, "-Y: a tet of the star does not have the point");
  }
  Tri face(TetId t, int f) const {
    const VertexId* c = mesh_.tets().vertices(t);
    return {c[kFaceCorners[f][0]], c[kFaceCorners[f][1]], c[kFaceCorners[f][2]]};
  }
  double orient(const Tri& f, VertexId apex) const {
    return delaunay::positive_orient(mesh_.point(f[0]), mesh_.point(f[1]), mesh_.point(f[2]),
                                     mesh_.point(apex));
  }
  double orient(const Tri& f, const double* apex) const {
    return delaunay::positive_orient(mesh_.point(f[0]), mesh_.point(f[1]), mesh_.point(f[2]),
                                     apex);
  }

  // The marked faces around p, grouped into fans with their outlines.
  bool find_fans(std::string& why) {
    std::map<int, std::pair<TetId, int>> seen;  // subface -> one (tet, face) holding it
    for (TetId t : star_) {
      const VertexId* c = mesh_.tets().vertices(t);
      for (int f = 0; f < 4; ++f) {
        if (c[f] == p_) continue;
        const int mark = mesh_.face_mark(face_handle(t, f));
        if (mark != kNoSubface) seen.emplace(mark, std::make_pair(t, f));
      }
    }
    occurrence_ = seen;
    std::map<int, std::vector<int>> by_facet;
    for (const auto& s : seen)
      by_facet[recovery_.subfaces()[static_cast<std::size_t>(s.first)].facet].push_back(s.first);
    if (by_facet.empty()) {
      why = "no facet passes through it";
      return false;
    }
    VertexId a = -1, b = -1;
    if (mesh_.kind(p_) == PointKind::OnSegment) {
      const auto& chain = recovery_.segment_chains()[static_cast<std::size_t>(mesh_.owner(p_))];
      auto it = std::find(chain.begin(), chain.end(), p_);
      if (it == chain.end() || it == chain.begin() || it + 1 == chain.end()) {
        why = "it is not inside its segment's chain";
        return false;
      }
      a = *(it - 1);
      b = *(it + 1);
    }
    for (auto& entry : by_facet) {
      // Other corners of each subface, and the subfaces at each outline vertex.
      std::map<VertexId, std::vector<int>> at;
      std::map<int, std::pair<VertexId, VertexId>> ends;
      for (int id : entry.second) {
        const Subface& sf = recovery_.subfaces()[static_cast<std::size_t>(id)];
        VertexId o[2];
        int n = 0;
        for (VertexId v : sf.v)
          if (v != p_ && n < 2) o[n++] = v;
        if (n != 2) {
          why = "a subface around it is degenerate";
          return false;
        }
        ends[id] = {o[0], o[1]};
        at[o[0]].push_back(id);
        at[o[1]].push_back(id);
      }
      std::set<int> used;
      auto next_from = [&](VertexId v) {
        for (int id : at[v])
          if (!used.count(id)) return id;
        return -1;
      };
      auto walk = [&](VertexId start, VertexId stop, std::vector<VertexId>& outline) {
        VertexId cur = start;
        outline.push_back(start);
        for (;;) {
          const int id = next_from(cur);
          if (id < 0) return false;
          used.insert(id);
          const auto e = ends[id];
          cur = e.first == cur ? e.second : e.first;
          if (cur == stop) return true;
          outline.push_back(cur);
        }
      };
      for (;;) {
        Fan fan;
        fan.facet = entry.first;
        if (a >= 0) {
          if (next_from(a) < 0) break;
          if (!walk(a, b, fan.outline)) {
            why = "the subfaces around it do not run from one subsegment to the other";
            return false;
          }
          fan.outline.push_back(b);
        } else {
          int first = -1;
          for (int id : entry.second)
            if (!used.count(id)) first = id;
          if (first < 0) break;
          used.insert(first);
          const auto e = ends[first];
          fan.outline.push_back(e.first);
          if (!walk(e.second, e.first, fan.outline)) {
            why = "the subfaces around it do not close around it";
            return false;
          }
        }
        for (int id : entry.second)
          if (used.count(id) && !std::count(taken_.begin(), taken_.end(), id)) {
            fan.subfaces.push_back(id);
            taken_.push_back(id);
          }
        fans_.push_back(fan);
      }
      if (used.size() != entry.second.size()) {
        why = "the subfaces around it are not fans";
        return false;
      }
    }
    return true;
  }

  // Parts of the star between fans: tets joined across unmarked faces through p.
  bool find_sectors(std::string& why) {
    std::map<TetId, int> sector;
    for (TetId start : star_) {
      if (sector.count(start)) continue;
      const int s = num_sectors_++;
      std::vector<TetId> todo{start};
      sector[start] = s;
      while (!todo.empty()) {
        const TetId t = todo.back();
        todo.pop_back();
        const VertexId* c = mesh_.tets().vertices(t);
        for (int f = 0; f < 4; ++f) {
          if (c[f] == p_ || mesh_.face_mark(face_handle(t, f)) != kNoSubface) continue;
          const TetId n = tet_of(mesh_.tets().neighbor(t, f));
          if (sector.emplace(n, s).second) todo.push_back(n);
        }
      }
    }
    sector_of_ = sector;
    for (Fan& fan : fans_) {
      const auto& o = occurrence_.at(fan.subfaces.front());
      fan.sector[0] = sector.at(o.first);
      fan.sector[1] = sector.at(tet_of(mesh_.tets().neighbor(o.first, o.second)));
      if (fan.sector[0] == fan.sector[1]) {
        why = "facet " + facet_name(fan.facet) + " ends at it (the same part of the volume "
              "lies on both sides)";
        return false;
      }
    }
    return true;
  }

  bool triangulate_fans(std::string& why) {
    // Faces opposite p that lie on a facet (p sat in a sliver there): the fan triangulation
    // takes them first, so that they cancel in sector_boundary() instead of facing a fan
    // triangle that overlaps them.
    std::set<Tri> link;
    for (TetId t : star_) {
      Tri f = face(t, corner_of_p(t));
      std::sort(f.begin(), f.end());
      link.insert(f);
    }
    for (Fan& fan : fans_) {
      const auto& plane = plc_.facets[static_cast<std::size_t>(fan.facet)].plane;
      const int axis = plc::projection_axis(plc_.point(plane[0]), plc_.point(plane[1]),
                                            plc_.point(plane[2]));
      fan.triangles = axis < 0 ? std::vector<Tri>{} : best_ear_triangulation(mesh_, plc_, fan.outline, axis, link);
      if (fan.triangles.empty()) {
        why = "its outline in facet " + facet_name(fan.facet) + " is not simple in the plane";
        return false;
      }
      // Orient them as the fan's subfaces seen from sector[0], comparing projected turns.
      double reference = 0;
      for (int id : fan.subfaces) {
        const auto& o = occurrence_.at(id);
        Tri t = face(o.first, o.second);
        if (sector_of_.at(o.first) != fan.sector[0]) t = reversed(t);
        reference = plc::orient2d_dropped(mesh_.point(t[0]), mesh_.point(t[1]), mesh_.point(t[2]), axis);
        if (reference != 0) break;
      }
      if (reference == 0) {
        why = "its subfaces are flat in the projection";
        return false;
      }
      auto orient_like_fan = [&](std::vector<Tri>& triangles) {
        for (Tri& t : triangles) {
          const double s = plc::orient2d_dropped(mesh_.point(t[0]), mesh_.point(t[1]), mesh_.point(t[2]), axis);
          if ((s > 0) != (reference > 0)) t = reversed(t);
        }
      };
      orient_like_fan(fan.triangles);
      if (fan.outline.size() > 3) {
        fan.alternatives = triangulations(mesh_, plc_, fan.outline, axis, kAlternatives);
        for (auto& a : fan.alternatives) orient_like_fan(a);
      }
    }
    return true;
  }

  // Fills every sector, with at most `budget` new points (each sector adds one at most);
  // `hard`, when given, gets the sectors that needed a new point or could not be filled.
  bool fill_all(std::vector<Tet>& fresh, std::vector<std::array<double, 3>>& new_points,
                std::string& why, std::size_t budget, std::vector<int>* hard = nullptr) {
    for (int s = 0; s < num_sectors_; ++s) {
      const std::size_t before = new_points.size();
      if (!fill_sector(s, fresh, new_points, why, new_points.size() < budget)) {
        if (hard) hard->push_back(s);
        return false;
      }
      if (hard && new_points.size() > before) hard->push_back(s);
    }
    return true;
  }

  // The sector's boundary without p, each face oriented towards the sector's inside.
  std::vector<Tri> sector_boundary(int s, std::vector<TetId>& tets, std::vector<char>& on_fan) const {
    std::vector<Tri> faces;
    for (TetId t : star_) {
      if (sector_of_.at(t) != s) continue;
      tets.push_back(t);
      faces.push_back(face(t, corner_of_p(t)));
    }
    for (const Fan& fan : fans_)
      for (int side = 0; side < 2; ++side)
        if (fan.sector[side] == s)
          for (const Tri& t : fan.triangles) faces.push_back(side == 0 ? t : reversed(t));
    // A new fan triangle may be a face opposite p already: p sat (up to rounding) in the plane
    // of a sliver tet lying on the facet. The sliver's room vanishes with p, so the two copies
    // cancel and the tet across that face gets the fan triangle as its own.
    std::map<Tri, std::size_t> seen;
    std::vector<char> cancelled(faces.size(), 0);
    for (std::size_t i = 0; i < faces.size(); ++i) {
      Tri key = faces[i];
      std::sort(key.begin(), key.end());
      auto [it, fresh] = seen.emplace(key, i);
      if (!fresh && !cancelled[it->second]) {
        cancelled[i] = cancelled[it->second] = 1;
        seen.erase(it);
      }
    }
    std::vector<Tri> kept;
    on_fan.clear();
    for (std::size_t i = 0; i < faces.size(); ++i)
      if (!cancelled[i]) {
        kept.push_back(faces[i]);
        on_fan.push_back(i >= tets.size() ? 1 : 0);
      }
    return kept;
  }

  // fill_sector_once(), remembered: the search over the fans' triangulations (run()) re-fills
  // sectors whose boundary a change of another fan leaves as it was. The answer depends on the
  // sector, its boundary, and the fan triangles that could be faces of it (fill_by_new_point
  // steers by them); the new points' ids are kept relative to the first one it adds.
  bool fill_sector(int s, std::vector<Tet>& fresh, std::vector<std::array<double, 3>>& new_points,
                   std::string& why, bool allow_new) {
    std::vector<TetId> tets;
    std::vector<char> on_fan;
    const std::vector<Tri> faces = sector_boundary(s, tets, on_fan);
    if (faces.empty()) return true;  // only slivers on the facets: they vanish with p
    std::vector<Tri> key{{s, allow_new ? -2 : -3, -2}};
    key.insert(key.end(), faces.begin(), faces.end());
    std::vector<VertexId> corners;
    for (const Tri& f : faces) corners.insert(corners.end(), f.begin(), f.end());
    std::sort(corners.begin(), corners.end());
    auto corner = [&](VertexId v) { return std::binary_search(corners.begin(), corners.end(), v); };
    for (const Fan& fan : fans_)
      for (const Tri& t : fan.triangles)
        if (corner(t[0]) && corner(t[1]) && corner(t[2])) key.push_back(t);
    const VertexId base = static_cast<VertexId>(mesh_.num_points() + new_points.size());
    constexpr VertexId kNew = -1000;  // kNew - k stands for the k-th new point
    auto it = memo_.find(key);
    if (it == memo_.end()) {
      SectorFill m;
      std::vector<std::array<double, 3>> points;
      // Its own new points are numbered from `base` as they would be in new_points.
      for (std::size_t k = 0; k < new_points.size(); ++k) points.push_back(new_points[k]);
      m.ok = fill_sector_once(faces, tets, m.tets, points, m.why, allow_new);
      m.points.assign(points.begin() + static_cast<std::ptrdiff_t>(new_points.size()), points.end());
      for (Tet& t : m.tets)
        for (VertexId& v : t)
          if (v >= base) v = kNew - (v - base);
      it = memo_.emplace(std::move(key), std::move(m)).first;
    }
    const SectorFill& m = it->second;
    if (!m.ok) {
      why = m.why;
      return false;
    }
    for (Tet t : m.tets) {
      for (VertexId& v : t)
        if (v <= kNew) v = base + (kNew - v);
      fresh.push_back(t);
    }
    new_points.insert(new_points.end(), m.points.begin(), m.points.end());
    return true;
  }

  // allow_new: a new point may be added (else only corners and ears).
  bool fill_sector_once(const std::vector<Tri>& faces, const std::vector<TetId>& tets,
                        std::vector<Tet>& fresh, std::vector<std::array<double, 3>>& new_points,
                        std::string& why, bool allow_new) {
    bool ghost = false;
    for (const Tri& f : faces)
      if (has_corner(f, kGhost)) ghost = true;
    if (ghost) return fill_outside_hull(faces, tets, fresh, why);
    // A cone from one of its own corners (the best shaped), else after peeling ears (flat
    // pockets left by nearby interior points): no new point either way.
    if (fill_by_corner_cone(mesh_, faces, fresh)) return true;
    // What is left after 0, 1, 2... ears, kept for the new point below when one may come.
    const bool keep_rests = !interior_ && allow_new;
    std::vector<std::vector<Tri>> rests{faces};
    std::vector<std::vector<Tet>> peeled{{}};
    EarPeeler peeler(mesh_, faces);
    std::vector<Tet> tets_so_far;
    for (int ears = 1; ears <= max_ears_; ++ears) {
      if (!peeler.peel(tets_so_far)) break;
      if (peeler.empty() || peeler.cone(tets_so_far)) {
        fresh.insert(fresh.end(), tets_so_far.begin(), tets_so_far.end());
        return true;
      }
      if (keep_rests) {
        rests.push_back(peeler.faces());
        peeled.push_back(tets_so_far);
      }
    }
    if (interior_) {
      why = "no corner of its star sees the whole star";
      return false;
    }
    if (!allow_new) {
      why = "no corner of one part of its star sees that part's whole boundary";
      return false;
    }
    // A new point that sees the whole sector, else one that sees what is left after ears.
    for (std::size_t k = 0; k < rests.size(); ++k)
      if (fill_by_new_point(rests[k], tets, fresh, new_points)) {
        fresh.insert(fresh.end(), peeled[k].begin(), peeled[k].end());
        return true;
      }
    why = "no point inside one part of its star sees that part's whole boundary";
    return false;
  }

  // A new point q inside the sector (faces: its boundary; tets: its tets around p) that sees
  // every face: its cone is appended to `fresh`, q to `new_points`.
  bool fill_by_new_point(const std::vector<Tri>& faces, const std::vector<TetId>& tets,
                         std::vector<Tet>& fresh, std::vector<std::array<double, 3>>& new_points) const {
    std::vector<VertexId> corners;
    for (const Tri& f : faces)
      for (VertexId v : f) corners.push_back(v);
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    std::vector<Tri> fan_faces;
    for (const Fan& fan : fans_)
      for (const Tri& t : fan.triangles) {
        Tri key = t;
        std::sort(key.begin(), key.end());
        fan_faces.push_back(key);
      }
    // A new point: p moved into the sector. The faces whose planes pass through or near p
    // bound where it can go: the new fan triangles (p was on them, up to rounding) and the
    // faces of slivers that p almost lies on. Directions: the sum of the fans' inward normals,
    // then with the normals of faces ever farther from p added.
    double nearest = 1e300;
    const double* pp = mesh_.point(p_);
    for (VertexId v : corners) {
      const double* w = mesh_.point(v);
      nearest = std::min(nearest, std::sqrt((w[0] - pp[0]) * (w[0] - pp[0]) + (w[1] - pp[1]) * (w[1] - pp[1]) +
                                            (w[2] - pp[2]) * (w[2] - pp[2])));
    }
    std::vector<std::array<double, 3>> directions;
    for (double reach : {-1.0, 1e-9, 1e-3, 1e-1}) {
      double dir[3] = {0, 0, 0};
      for (std::size_t i = 0; i < faces.size(); ++i) {
        double n[3];
        normal(faces[i], n);
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len == 0) continue;
        const double* a = mesh_.point(faces[i][0]);
        const double h = std::fabs((pp[0] - a[0]) * n[0] + (pp[1] - a[1]) * n[1] + (pp[2] - a[2]) * n[2]) / len;
        Tri key = faces[i];
        std::sort(key.begin(), key.end());
        const bool fan_face = std::find(fan_faces.begin(), fan_faces.end(), key) != fan_faces.end();
        if (fan_face || h <= reach * nearest)
          for (int k = 0; k < 3; ++k) dir[k] += n[k] / len;
      }
      const double dlen = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
      if (dlen > 0) directions.push_back({dir[0] / dlen, dir[1] / dlen, dir[2] / dlen});
    }
    // And towards the middle of each face opposite p.
    for (TetId t : tets) {
      const Tri f = face(t, corner_of_p(t));
      double dir[3];
      for (int k = 0; k < 3; ++k)
        dir[k] = (mesh_.point(f[0])[k] + mesh_.point(f[1])[k] + mesh_.point(f[2])[k]) / 3 - pp[k];
      const double dlen = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
      if (dlen > 0) directions.push_back({dir[0] / dlen, dir[1] / dlen, dir[2] / dlen});
    }
    // Along each direction the longest valid step of a halving sequence; of those (and the
    // corners' centroid) the one whose worst tet is best shaped.
    // Most candidates fail, and on the same few faces: the face that failed last is tried
    // first (the answer does not depend on the order).
    std::vector<std::size_t> order(faces.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto valid = [&](const std::array<double, 3>& q) {
      for (std::size_t i = 0; i < order.size(); ++i)
        if (orient(faces[order[i]], q.data()) <= 0) {
          std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(i),
                      order.begin() + static_cast<std::ptrdiff_t>(i) + 1);
          return false;
        }
      return true;
    };
    std::array<double, 3> centroid{0, 0, 0};
    for (VertexId v : corners)
      for (int k = 0; k < 3; ++k) centroid[static_cast<std::size_t>(k)] += mesh_.point(v)[k] / corners.size();
    std::vector<std::array<double, 3>> candidates;
    if (valid(centroid)) candidates.push_back(centroid);
    if (nearest < 1e300)
      for (const auto& d : directions)
        for (double step = 0.5; step > 1e-12; step *= 0.25) {
          const std::array<double, 3> q{pp[0] + step * nearest * d[0], pp[1] + step * nearest * d[1],
                                        pp[2] + step * nearest * d[2]};
          if (!valid(q)) continue;
          candidates.push_back(q);
          break;
        }
    const std::array<double, 3>* chosen = nullptr;
    double chosen_shape = -1;
    const VertexId id = static_cast<VertexId>(mesh_.num_points() + new_points.size());
    for (const auto& q : candidates) {
      double worst = 1e300;
      for (const Tri& f : faces) worst = std::min(worst, shape_with(f, q.data()));
      if (worst > chosen_shape) {
        chosen_shape = worst;
        chosen = &q;
      }
    }
    if (chosen) {
      new_points.push_back(*chosen);
      for (const Tri& f : faces) fresh.push_back({f[0], f[1], f[2], id});
      return true;
    }
    return false;
  }

  // A sector outside the convex hull: its real faces become hull faces (cones from the ghost
  // vertex) when the hull stays locally convex at each of them.
  bool fill_outside_hull(const std::vector<Tri>& faces, const std::vector<TetId>& tets,
                         std::vector<Tet>& fresh, std::string& why) {
    std::vector<VertexId> near;
    for (const Tri& f : faces)
      for (VertexId v : f)
        if (v != kGhost) near.push_back(v);
    for (TetId t : tets) {
      const int ip = corner_of_p(t);
      if (!has_corner(face(t, ip), kGhost)) continue;
      const delaunay::FaceHandle across = mesh_.tets().neighbor(t, ip);
      const VertexId w = mesh_.tets().vertices(tet_of(across))[face_of(across)];
      if (w != kGhost) near.push_back(w);
    }
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    std::vector<Tet> cone;
    for (const Tri& f : faces) {
      if (has_corner(f, kGhost)) continue;
      for (VertexId w : near)
        if (!has_corner(f, w) && orient(f, w) > 0) {
          why = "the convex hull would not stay convex without it";
          return false;
        }
      cone.push_back({f[0], f[1], f[2], kGhost});
    }
    fresh.insert(fresh.end(), cone.begin(), cone.end());
    return true;
  }

  double shape_with(const Tri& f, const double* apex) const {
    const double* q[4] = {mesh_.point(f[0]), mesh_.point(f[1]), mesh_.point(f[2]), apex};
    return tet_shape(q);
  }

  void normal(const Tri& t, double* n) const {
    const double *a = mesh_.point(t[0]), *b = mesh_.point(t[1]), *c = mesh_.point(t[2]);
    double u[3], v[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = b[k] - a[k];
      v[k] = c[k] - a[k];
    }
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
  }

  void commit(const std::vector<Tet>& fresh, const std::vector<std::array<double, 3>>& new_points) {
    for (const auto& q : new_points) mesh_.add_point(q.data(), PointKind::InVolume, -1);
    mesh_.replace_tets(star_, fresh);
    for (const Fan& fan : fans_) {
      const std::vector<int> ids = recovery_.replace_subfaces(fan.facet, fan.subfaces, fan.triangles);
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const Tri& t = fan.triangles[k];
        const delaunay::FaceHandle h = mesh_.find_face(t[0], t[1], t[2]);
        if (h == delaunay::kNoFace)
          throw Error(ErrorKind::Internal, "-Y: a re-triangulated subface is not a mesh face");
        mesh_.set_face_mark(h, ids[k]);
      }
    }
    if (mesh_.kind(p_) == PointKind::OnSegment) recovery_.remove_from_chain(mesh_.owner(p_), p_);
    mesh_.forget_vertex(p_);
  }

  CdtMesh& mesh_;
  const plc::Plc& plc_;
  Recovery& recovery_;
  const VertexId p_;
  const int max_ears_;  // ears peeled off a sector at most
  std::vector<TetId> star_;
  std::map<int, std::pair<TetId, int>> occurrence_;
  std::vector<Fan> fans_;
  std::vector<int> taken_;
  std::map<TetId, int> sector_of_;
  struct SectorFill {
    bool ok = false;
    std::vector<Tet> tets;
    std::vector<std::array<double, 3>> points;
    std::string why;
  };
  std::map<std::vector<Tri>, SectorFill> memo_;
  std::vector<int> hard_;  // sectors the first triangulation of the fans left hard (fill_all)
  int num_sectors_ = 0;
  bool interior_ = false;  // p is an interior Steiner point (remove_interior_vertex)
};

}  // namespace

VertexRemoval remove_boundary_vertex(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                     VertexId p, int max_ears) {
  return Remover(mesh, plc, recovery, p, max_ears).run();
}

VertexRemoval remove_interior_vertex(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                     VertexId p, int max_ears) {
  return Remover(mesh, plc, recovery, p, max_ears).run();
}

}  // namespace tetmesh::cdt
