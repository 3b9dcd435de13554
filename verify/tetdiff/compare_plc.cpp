#include "compare_plc.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "io/text_writer.h"

namespace tetdiff {
namespace {

std::string num(double v) { return tetmesh::io::format_double(v); }

bool close(long double x, long double y) {
  return std::fabs(x - y) <= kRelative * std::max(std::fabs(x), std::fabs(y));
}

bool same_volume(const GroupVolume& x, const GroupVolume& y, bool exact) {
  return exact ? x.exact == y.exact : close(x.volume, y.volume);
}

std::string pair_text(long long x, long long y) {
  return std::to_string(x) + "/" + std::to_string(y);
}

// Collects the differing items of one kind; a value both sides have but differently counts
// on both sides.
struct DifferenceBuilder {
  Difference d;
  std::size_t max_items;
  void add(const std::string& item, bool in_a, bool in_b) {
    d.only_a += in_a, d.only_b += in_b;
    if (d.first.size() < max_items) d.first.push_back(item);
  }
  void commit(Comparison& out) {
    if (d.only_a || d.only_b) out.differences.push_back(std::move(d));
  }
};

void compare_regions(const SideMesh& a, const PlcMeasures& ma, const SideMesh& b,
                     const PlcMeasures& mb, bool exact, std::size_t max_items, Comparison& out) {
  const auto& ga = ma.volumes.groups;
  const auto& gb = mb.volumes.groups;
  DifferenceBuilder diff{{"region volumes", 0, 0, {}}, max_items};
  if (ga.empty() != gb.empty()) {
    const std::string& with = ga.empty() ? b.name : a.name;
    diff.add(
        with + "'s tets carry region attributes, " + (ga.empty() ? a.name : b.name) + "'s do not",
        !ga.empty(), !gb.empty());
  }
  // The pool (regions without a region point) sorts after every attribute.
  using Key = std::pair<bool, double>;
  std::map<Key, std::pair<const GroupVolume*, const GroupVolume*>> by_key;
  for (const GroupVolume& g : ga) by_key[{g.pooled, g.key}].first = &g;
  for (const GroupVolume& g : gb) by_key[{g.pooled, g.key}].second = &g;
  auto describe = [](const GroupVolume* g, const std::string& side) {
    return num(g->volume) + " (" + side + ", " + std::to_string(g->tets) + " tets)";
  };
  for (const auto& [key, sides] : by_key) {
    const auto [x, y] = sides;
    if (x && y && same_volume(*x, *y, exact)) continue;
    std::string item = (key.first ? std::string("regions without a region point")
                                  : "region attribute " + num(key.second)) +
                       ": volume ";
    if (x && y)
      item += describe(x, a.name) + " vs " + describe(y, b.name);
    else
      item += describe(x ? x : y, x ? a.name : b.name) + ", none in " + (x ? b.name : a.name);
    diff.add(item, x != nullptr, y != nullptr);
  }
  if (!ga.empty() || !gb.empty())
    out.compared.push_back("region volumes " + pair_text(ga.size(), gb.size()) +
                           (exact ? " exact" : " relative"));
  else
    out.skipped.push_back("region volumes: the tets carry no region attribute (no -A)");
  diff.commit(out);
}

void compare_markers(const SideMesh& a, const PlcMeasures& ma, const SideMesh& b,
                     const PlcMeasures& mb, std::size_t max_items, Comparison& out) {
  if (!ma.have_markers || !mb.have_markers) {
    out.skipped.push_back("boundary markers: a .face without markers (-B, -F or -f)");
    return;
  }
  DifferenceBuilder diff{{"boundary markers", 0, 0, {}}, max_items};
  std::map<int, std::pair<const long double*, const long double*>> by_marker;
  for (const auto& [marker, area] : ma.marker_area) by_marker[marker].first = &area;
  for (const auto& [marker, area] : mb.marker_area) by_marker[marker].second = &area;
  for (const auto& [marker, areas] : by_marker) {
    const auto [x, y] = areas;
    if (x && y && close(*x, *y)) continue;
    std::string item = "marker " + std::to_string(marker) + ": area ";
    if (x && y)
      item += num(static_cast<double>(*x)) + " (" + a.name + ") vs " +
              num(static_cast<double>(*y)) + " (" + b.name + ")";
    else
      item += num(static_cast<double>(x ? *x : *y)) + " in " + (x ? a.name : b.name) +
              ", no face in " + (x ? b.name : a.name);
    diff.add(item, x != nullptr, y != nullptr);
  }
  out.compared.push_back("boundary markers " +
                         pair_text(ma.marker_area.size(), mb.marker_area.size()) + " (.face " +
                         pair_text(ma.marker_faces, mb.marker_faces) + ")");
  diff.commit(out);
}

}  // namespace

Comparison compare_plc_meshes(const SideMesh& a, const PlcMeasures& ma, const SideMesh& b,
                              const PlcMeasures& mb, bool region_attributes, std::size_t max_items) {
  Comparison out;
  // Without Steiner points both meshes fill the same polyhedron with tets on the same exact
  // vertices, so their volumes are equal exactly; rounded Steiner points move it slightly.
  const bool exact = ma.steiner_points == 0 && mb.steiner_points == 0;
  out.compared.push_back("steiner points " + pair_text(ma.steiner_points, mb.steiner_points));
  out.compared.push_back("tets " + pair_text(a.mesh->num_tets(), b.mesh->num_tets()) +
                         " (not compared one by one)");
  const GroupVolume &va = ma.volumes.total, &vb = mb.volumes.total;
  out.compared.push_back(std::string("volume ") + (exact ? "exact" : "relative"));
  if (!same_volume(va, vb, exact))
    out.differences.push_back(
        {"volume",
         1,
         1,
         {"volume " + num(va.volume) + " (" + a.name + ") vs " + num(vb.volume) + " (" + b.name +
          ")" + (exact ? ", compared exactly" : "")}});
  if (region_attributes)
    compare_regions(a, ma, b, mb, exact, max_items, out);
  else
    out.skipped.push_back("region volumes: no -A, so no tet attribute is a region's");
  if (ma.regions >= 0 && mb.regions >= 0) {
    out.compared.push_back("regions " + pair_text(ma.regions, mb.regions));
    if (ma.regions != mb.regions)
      out.differences.push_back({"regions",
                                 1,
                                 1,
                                 {pair_text(ma.regions, mb.regions) +
                                  " regions (tets connected without crossing a .face face)"}});
  } else {
    out.skipped.push_back("regions: a side wrote no .face of facet faces");
  }
  if (ma.holes_filled >= 0 && mb.holes_filled >= 0) {
    out.compared.push_back("holes filled " + pair_text(ma.holes_filled, mb.holes_filled));
    if (ma.holes_filled != mb.holes_filled)
      out.differences.push_back(
          {"holes",
           static_cast<std::size_t>(ma.holes_filled > 0),
           static_cast<std::size_t>(mb.holes_filled > 0),
           {"hole points inside tets: " + pair_text(ma.holes_filled, mb.holes_filled)}});
  }
  compare_markers(a, ma, b, mb, max_items, out);
  return out;
}

}  // namespace tetdiff
