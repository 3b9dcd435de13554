// MSH 2.2 $Nodes and $Elements (gmsh reference manual, "Legacy formats"). Ascii: one item per
// line, "tag x y z" and "tag type ntags tags... nodes...". Binary: the counts stay text lines;
// then nodes are int tag + 3 doubles, and elements come in runs of one type, each run headed
// by three ints (type, elements in the run, tags per element) and each element being
// 1 + ntags + nodes ints.
#include <algorithm>
#include <string>

#include "io/msh_sections.h"

namespace tetmesh::io {
namespace {

std::uint64_t node_tag(MshCursor& c) {
  int v = c.integer("node tag");
  if (v < 0) c.fail("node tag " + std::to_string(v) + " is negative");
  return static_cast<std::uint64_t>(v);
}

struct Marker {
  int value = 0;
  bool physical = false;  // value is a physical tag
};

// One element's tags (ntags ints) into its marker.
Marker read_tags(MshCursor& c, int ntags) {
  int physical = 0, elementary = 0;
  for (int t = 0; t < ntags; ++t) {
    int v = c.integer("element tag");
    if (t == 0) physical = v;
    if (t == 1) elementary = v;
  }
  return physical != 0 ? Marker{physical, true} : Marker{elementary, false};
}

std::uint64_t element_number(MshCursor& c) {
  int v = c.integer("element number");
  if (v < 0) c.fail("element number " + std::to_string(v) + " is negative");
  return static_cast<std::uint64_t>(v);
}

int checked_tag_count(MshCursor& c, int ntags) {
  if (ntags < 0) c.fail("negative number of tags " + std::to_string(ntags));
  return ntags;
}

}  // namespace

void read_msh2_nodes(MshCursor& c, MshMesh& mesh) {
  std::uint64_t n = c.text_count("number of nodes");
  if (c.binary()) c.end_line("the number of nodes");
  mesh.reserve_nodes(std::min<std::uint64_t>(n, c.remaining() / (c.binary() ? 28 : 8)));
  for (std::uint64_t i = 0; i < n; ++i) {
    std::uint64_t tag = node_tag(c);
    std::size_t at = c.last();
    double x = c.real("node x coordinate");
    double y = c.real("node y coordinate");
    double z = c.real("node z coordinate");
    mesh.add_node(tag, x, y, z, at);
  }
  mesh.finish_nodes();
}

void read_msh2_elements(MshCursor& c, MshMesh& mesh) {
  std::uint64_t n = c.text_count("number of elements");
  std::uint64_t nodes[kMshMaxKeptNodes];
  if (!c.binary()) {
    for (std::uint64_t i = 0; i < n; ++i) {
      std::uint64_t tag = element_number(c);
      std::size_t at = c.last();
      int type = c.integer("element type");
      std::size_t type_at = c.last();
      MshKeep keep = msh_keep(type);
      if (keep == MshKeep::Refuse)
        c.fail_at(type_at, "element " + std::to_string(tag) + ": " + msh_type_name(type) + " " +
                               kMshRefused);
      int ntags = checked_tag_count(c, c.integer("number of tags"));
      Marker marker = read_tags(c, ntags);
      int k = msh_nodes_per_element(type);
      if (keep == MshKeep::Skip) {
        c.skip_values(static_cast<std::uint64_t>(k), 4, "node tag");
      } else {
        for (int j = 0; j < k; ++j) nodes[j] = node_tag(c);
        mesh.add_element(keep, k, tag, nodes, marker.value, marker.physical, at);
      }
    }
    return;
  }

  c.end_line("the number of elements");
  std::uint64_t done = 0;
  while (done < n) {
    int type = c.integer("element type");
    std::size_t at = c.last();
    int run = c.integer("number of elements of the run");
    int ntags = checked_tag_count(c, c.integer("number of tags"));
    if (run <= 0 || static_cast<std::uint64_t>(run) > n - done)
      c.fail_at(at, "a run of " + std::to_string(run) + " elements does not fit the " +
                        std::to_string(n - done) + " elements left of the declared " +
                        std::to_string(n));
    int k = msh_nodes_per_element(type);
    MshKeep keep = msh_keep(type);
    if (keep == MshKeep::Refuse) c.fail_at(at, msh_type_name(type) + " " + kMshRefused);
    std::uint64_t ints = 1 + static_cast<std::uint64_t>(ntags) + static_cast<std::uint64_t>(k);
    if (keep == MshKeep::Skip) {
      c.skip_values(ints * static_cast<std::uint64_t>(run), 4, "a skipped element");
    } else {
      for (int e = 0; e < run; ++e) {
        std::uint64_t tag = element_number(c);
        std::size_t start = c.last();
        Marker marker = read_tags(c, ntags);
        for (int j = 0; j < k; ++j) nodes[j] = node_tag(c);
        mesh.add_element(keep, k, tag, nodes, marker.value, marker.physical, start);
      }
    }
    done += static_cast<std::uint64_t>(run);
  }
}

}  // namespace tetmesh::io
