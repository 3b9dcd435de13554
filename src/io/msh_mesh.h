// MshMesh — what a gmsh .msh reader keeps, gathered section by section and installed into a
// MeshData at the end (both MSH versions share it).
//
// Nodes are numbered 0.. in file order; their gmsh tags (any positive 64-bit numbers, possibly
// sparse) are looked up through a table built once all nodes are read. Triangles and
// quadrangles of any order become one-polygon facets of their corners with a marker,
// tetrahedra tets with one attribute: 10-node ones whole (one kind of tet per file) unless the
// reader takes corners only, the others by their 4 corners. A node that elements use only as
// a higher-order (edge, face, volume) node of an element read by its corners is dropped, so
// that a second-order surface gives a PLC of its corners, without loose points. Problems are
// reported at the byte offset of the element or node (MshCursor turns it into a line or byte
// position).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "io/msh_cursor.h"
#include "io/msh_element_types.h"
#include "tetmesh/io.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::io {

// Values named by $PhysicalNames "marker <integer>" (dimension 2) and "region <number>"
// (dimension 3), by (dimension, physical tag): how tetmesh -GG writes markers and region
// attributes that are not positive whole numbers, which gmsh's tags must be.
using MshNamedValues = std::map<std::pair<int, int>, double>;

class MshMesh {
 public:
  MshMesh(const MshCursor& cursor, MshTet10 tet10) : cursor_(cursor), tet10_(tet10) {}

  // --- nodes ($Nodes) --------------------------------------------------------------------
  bool have_nodes() const { return have_nodes_; }
  void reserve_nodes(std::size_t n);
  void add_node(std::uint64_t tag, double x, double y, double z, std::size_t offset);
  // Builds the tag lookup; fails at the later of two nodes with one tag.
  void finish_nodes();

  // --- elements ($Elements) --------------------------------------------------------------
  // `nodes` holds the element's `num_nodes` node tags in gmsh order, corners first; `kind` is
  // msh_keep of its type (Triangle, Quadrangle, Tet4 or Tet10). `physical`: the marker is a
  // physical tag (not an entity's), which a name may give a value.
  void add_element(MshKeep kind, int num_nodes, std::uint64_t element_tag,
                   const std::uint64_t* nodes, int marker, bool physical, std::size_t offset);
  std::size_t num_facets() const { return facets_.size(); }
  std::size_t num_tets() const { return tet_markers_.size(); }
  // The markers of facets / tets [begin, end), physical tags, for MSH 4.1 where they are
  // known only once the $Entities section (which may come later) is read.
  void set_facet_markers(std::size_t begin, std::size_t end, int marker);
  void set_tet_markers(std::size_t begin, std::size_t end, int marker);

  // Replaces the points, facets and tets of `m` (numbering 1, as gmsh's tags usually are);
  // physical tags with a named value take that value. Nodes used only as higher-order nodes
  // are left out (the others keep their file order).
  void install(MeshData& m, const MshNamedValues& names);

 private:
  int node_index(std::uint64_t tag, std::uint64_t element_tag, std::size_t offset) const;
  // Removes the nodes used only as higher-order nodes, renumbering facets and tets.
  void drop_higher_order_nodes();

  // How each node is used, by node index: kUnused, or only as a dropped higher-order node,
  // or by something kept (a facet or tet corner, a node of a whole 10-node tet).
  enum : char { kUnused, kHigherOrderOnly, kKept };

  const MshCursor& cursor_;
  const MshTet10 tet10_;
  bool have_nodes_ = false;
  std::vector<char> node_use_;
  std::vector<double> points_;
  std::vector<std::uint64_t> tags_;
  std::vector<std::size_t> node_offsets_;
  // Tag lookup: dense (index by tag) when the tags are compact, else sorted (tag, node) pairs.
  std::vector<int> dense_;
  std::vector<std::pair<std::uint64_t, int>> sorted_;

  std::vector<Facet> facets_;
  std::vector<int> facet_markers_;
  std::vector<char> facet_physical_;
  std::vector<long long> facet_offsets_;  // byte offset of each facet's element
  std::vector<int> tets_;
  std::vector<int> tet_markers_;
  std::vector<char> tet_physical_;
  int corners_per_tet_ = 0;
};

}  // namespace tetmesh::io
