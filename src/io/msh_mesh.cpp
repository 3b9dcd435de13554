#include "io/msh_mesh.h"

#include <algorithm>
#include <limits>
#include <string>

#include "tetmesh/error.h"

namespace tetmesh::io {
namespace {

// "triangle", "6-node triangle", "10-node tetrahedron" ...
std::string kind_name(MshKeep kind, int num_nodes) {
  const bool facet = kind == MshKeep::Triangle || kind == MshKeep::Quadrangle;
  const char* shape = kind == MshKeep::Triangle ? "triangle" : facet ? "quadrangle" : "tetrahedron";
  const int corners = kind == MshKeep::Triangle ? 3 : 4;
  return num_nodes == corners ? shape : std::to_string(num_nodes) + "-node " + shape;
}

// gmsh's 10-node tet lists the edge nodes on edges 01 12 02 03 23 13 (checked on gmsh 4.8
// output: node k is the midpoint of those corners); ours follow output/edges.h,
// kSecondOrderEdges: 23 03 01 12 13 02. Slot s of ours takes gmsh node kFromGmsh[s].
constexpr int kFromGmsh[10] = {0, 1, 2, 3, 8, 7, 4, 5, 9, 6};

std::string tag_list(const std::uint64_t* nodes, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? " " : "") + std::to_string(nodes[i]);
  return s;
}

}  // namespace

void MshMesh::reserve_nodes(std::size_t n) {
  points_.reserve(points_.size() + 3 * n);
  tags_.reserve(tags_.size() + n);
  node_offsets_.reserve(node_offsets_.size() + n);
}

void MshMesh::add_node(std::uint64_t tag, double x, double y, double z, std::size_t offset) {
  if (tags_.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max()))
    cursor_.fail_at(offset, "more nodes than tetmesh can index");
  have_nodes_ = true;
  points_.insert(points_.end(), {x, y, z});
  tags_.push_back(tag);
  node_offsets_.push_back(offset);
}

void MshMesh::finish_nodes() {
  have_nodes_ = true;
  std::size_t n = tags_.size();
  std::uint64_t max_tag = 0;
  for (std::uint64_t t : tags_) max_tag = std::max(max_tag, t);
  auto duplicate = [&](std::size_t later, std::size_t first) {
    cursor_.fail_at(node_offsets_[later], "node tag " + std::to_string(tags_[later]) +
                                              " is defined twice (first at " +
                                              cursor_.where(node_offsets_[first]) + ")");
  };
  // The table's size follows the nodes actually read, never a declared count.
  if (max_tag <= 2 * static_cast<std::uint64_t>(n) + 1024) {
    dense_.assign(static_cast<std::size_t>(max_tag) + 1, -1);
    for (std::size_t i = 0; i < n; ++i) {
      int& slot = dense_[static_cast<std::size_t>(tags_[i])];
      if (slot >= 0) duplicate(i, static_cast<std::size_t>(slot));
      slot = static_cast<int>(i);
    }
  } else {
    sorted_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) sorted_.emplace_back(tags_[i], static_cast<int>(i));
    std::sort(sorted_.begin(), sorted_.end());
    for (std::size_t i = 1; i < n; ++i)
      if (sorted_[i].first == sorted_[i - 1].first)
        duplicate(static_cast<std::size_t>(sorted_[i].second),
                  static_cast<std::size_t>(sorted_[i - 1].second));
  }
  std::vector<std::uint64_t>().swap(tags_);
  node_use_.assign(n, kUnused);
}

int MshMesh::node_index(std::uint64_t tag, std::uint64_t element_tag, std::size_t offset) const {
  int index = -1;
  if (!dense_.empty()) {
    if (tag < dense_.size()) index = dense_[static_cast<std::size_t>(tag)];
  } else {
    auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(tag, 0));
    if (it != sorted_.end() && it->first == tag) index = it->second;
  }
  if (index < 0)
    cursor_.fail_at(offset, "element " + std::to_string(element_tag) + " refers to node tag " +
                                std::to_string(tag) + ", which $Nodes does not define");
  return index;
}

void MshMesh::add_element(MshKeep kind, int num_nodes, std::uint64_t element_tag,
                          const std::uint64_t* nodes, int marker, bool physical,
                          std::size_t offset) {
  const bool whole = kind == MshKeep::Tet10 && tet10_ == MshTet10::Whole;
  const int k = whole ? 10 : kind == MshKeep::Triangle ? 3 : 4;  // the nodes kept
  int index[kMshMaxKeptNodes];
  for (int c = 0; c < num_nodes; ++c) index[c] = node_index(nodes[c], element_tag, offset);
  auto fail = [&](const std::string& why) {
    cursor_.fail_at(offset, "element " + std::to_string(element_tag) + " (" +
                                kind_name(kind, num_nodes) + ", nodes " +
                                tag_list(nodes, num_nodes) + ") " + why);
  };
  for (int c = k; c < num_nodes; ++c) {
    char& use = node_use_[static_cast<std::size_t>(index[c])];
    if (use == kUnused) use = kHigherOrderOnly;
  }
  for (int c = 0; c < k; ++c) node_use_[static_cast<std::size_t>(index[c])] = kKept;

  if (kind == MshKeep::Triangle || kind == MshKeep::Quadrangle) {
    // As for the other surface formats: repeated neighbours are dropped ("1 2 3 3" is a
    // triangle), and what is left needs 3 distinct corners.
    std::vector<int> polygon;
    for (int c = 0; c < k; ++c)
      if (polygon.empty() || polygon.back() != index[c]) polygon.push_back(index[c]);
    while (polygon.size() > 1 && polygon.front() == polygon.back()) polygon.pop_back();
    bool enough = polygon.size() >= 3 &&
                  std::any_of(polygon.begin() + 2, polygon.end(),
                              [&](int v) { return v != polygon[0] && v != polygon[1]; });
    if (!enough) fail("has fewer than 3 distinct corners");
    Facet f;
    f.polygons.push_back(std::move(polygon));
    facets_.push_back(std::move(f));
    facet_markers_.push_back(marker);
    facet_physical_.push_back(physical);
    facet_offsets_.push_back(static_cast<long long>(offset));
    return;
  }

  if (k != corners_per_tet_ && corners_per_tet_ != 0)
    fail("is mixed with " + std::to_string(corners_per_tet_) +
         "-node tetrahedra; a mesh holds one kind of tetrahedron");
  corners_per_tet_ = k;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < a; ++b)
      if (index[a] == index[b]) fail("uses node tag " + std::to_string(nodes[a]) + " twice");
  for (int c = 0; c < k; ++c) tets_.push_back(index[k == 10 ? kFromGmsh[c] : c]);
  tet_markers_.push_back(marker);
  tet_physical_.push_back(physical);
}

void MshMesh::set_facet_markers(std::size_t begin, std::size_t end, int marker) {
  std::fill(facet_markers_.begin() + begin, facet_markers_.begin() + end, marker);
  std::fill(facet_physical_.begin() + begin, facet_physical_.begin() + end, 1);
}

void MshMesh::set_tet_markers(std::size_t begin, std::size_t end, int marker) {
  std::fill(tet_markers_.begin() + begin, tet_markers_.begin() + end, marker);
  std::fill(tet_physical_.begin() + begin, tet_physical_.begin() + end, 1);
}

void MshMesh::drop_higher_order_nodes() {
  if (std::find(node_use_.begin(), node_use_.end(), kHigherOrderOnly) == node_use_.end()) return;
  std::vector<int> new_index(node_use_.size(), -1);
  int kept = 0;
  for (std::size_t i = 0; i < node_use_.size(); ++i) {
    if (node_use_[i] == kHigherOrderOnly) continue;
    new_index[i] = kept;
    for (int d = 0; d < 3; ++d)
      points_[3 * static_cast<std::size_t>(kept) + d] = points_[3 * i + d];
    ++kept;
  }
  points_.resize(3 * static_cast<std::size_t>(kept));
  for (Facet& f : facets_)
    for (std::vector<int>& polygon : f.polygons)
      for (int& v : polygon) v = new_index[static_cast<std::size_t>(v)];
  for (int& v : tets_) v = new_index[static_cast<std::size_t>(v)];
}

void MshMesh::install(MeshData& m, const MshNamedValues& names) {
  auto named = [&](int dim, int tag, bool physical, double& value) {
    if (!physical) return;
    auto it = names.find({dim, tag});
    if (it != names.end()) value = it->second;
  };
  for (std::size_t f = 0; f < facet_markers_.size(); ++f) {
    double v = facet_markers_[f];
    named(2, facet_markers_[f], facet_physical_[f], v);
    facet_markers_[f] = static_cast<int>(v);  // "marker" names hold integers only
  }
  drop_higher_order_nodes();
  m.first_number = 1;
  m.points = std::move(points_);
  m.num_point_attributes = 0;
  m.point_attributes.clear();
  m.point_markers.clear();
  m.facets = std::move(facets_);
  m.facet_markers = std::move(facet_markers_);
  m.facet_sources.file = cursor_.name();
  m.facet_sources.bytes = cursor_.binary();
  m.facet_sources.places =
      cursor_.binary() ? std::move(facet_offsets_) : cursor_.lines_of(facet_offsets_);
  m.edges.clear();
  m.edge_markers.clear();
  m.tets = std::move(tets_);
  m.corners_per_tet = corners_per_tet_ == 10 ? 10 : 4;
  m.num_tet_attributes = tet_markers_.empty() ? 0 : 1;
  m.tet_attributes.assign(tet_markers_.begin(), tet_markers_.end());
  for (std::size_t t = 0; t < tet_markers_.size(); ++t)
    named(3, tet_markers_[t], tet_physical_[t], m.tet_attributes[t]);
  m.tet_volumes.clear();
  m.neighbors.clear();
}

}  // namespace tetmesh::io
