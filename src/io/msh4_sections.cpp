// MSH 4.1 $Entities, $Nodes and $Elements (gmsh reference manual, "MSH file format"). Both
// encodings carry the same values in the same order: ints (dimensions, entity and physical
// tags), size_t (counts, node and element tags) and doubles; binary ones are 4, data-size and
// 8 bytes. Nodes and elements come in blocks, one per entity (and element type).
#include <algorithm>
#include <string>

#include "io/msh_sections.h"

namespace tetmesh::io {
namespace {

// At least this many bytes per value in the file (ascii: a digit and a separator).
std::size_t min_bytes(const MshCursor& c, std::size_t binary_bytes) {
  return c.binary() ? binary_bytes : 2;
}

// Fails when `count` items of `values` values each cannot fit in the rest of the file, before
// anything is sized from the count.
void check_fits(const MshCursor& c, std::uint64_t count, std::uint64_t values, std::size_t bytes,
                std::size_t at, const char* what) {
  std::uint64_t room = c.remaining() / (values * min_bytes(c, bytes));
  if (count > room)
    c.fail_at(
        at, "a block of " + std::to_string(count) + " " + what + " runs past the end of the file");
}

}  // namespace

void read_msh4_entities(MshCursor& c, MshPhysicalTags& physical) {
  std::uint64_t count[4];
  count[0] = c.size("number of points");
  count[1] = c.size("number of curves");
  count[2] = c.size("number of surfaces");
  count[3] = c.size("number of volumes");
  for (int dim = 0; dim < 4; ++dim) {
    for (std::uint64_t i = 0; i < count[dim]; ++i) {
      int tag = c.integer("entity tag");
      c.skip_values(dim == 0 ? 3 : 6, 8, dim == 0 ? "point coordinates" : "bounding box");
      std::uint64_t n = c.size("number of physical tags");
      check_fits(c, n, 1, 4, c.last(), "physical tags");
      for (std::uint64_t p = 0; p < n; ++p) {
        int v = c.integer("physical tag");
        if (p == 0) physical.emplace(std::make_pair(dim, tag), v);
      }
      if (dim > 0) {
        std::uint64_t b = c.size("number of bounding entities");
        check_fits(c, b, 1, 4, c.last(), "bounding entities");
        c.skip_values(b, 4, "bounding entity tag");
      }
    }
  }
}

void read_msh4_nodes(MshCursor& c, MshMesh& mesh) {
  std::uint64_t blocks = c.size("number of node blocks");
  std::size_t header = c.last();
  std::uint64_t declared = c.size("number of nodes");
  c.size("smallest node tag");
  c.size("largest node tag");
  const std::size_t sb = static_cast<std::size_t>(c.size_bytes());
  mesh.reserve_nodes(std::min<std::uint64_t>(declared, c.remaining() / (c.binary() ? sb + 24 : 8)));
  std::uint64_t total = 0;
  std::vector<std::uint64_t> tags;
  std::vector<std::size_t> offsets;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    int dim = c.integer("entity dimension");
    std::size_t at = c.last();
    if (dim < 0 || dim > 3) c.fail("entity dimension " + std::to_string(dim) + " is not 0-3");
    c.integer("entity tag");
    int parametric = c.integer("parametric flag");
    if (parametric != 0 && parametric != 1)
      c.fail("parametric flag " + std::to_string(parametric) + " is not 0 or 1");
    std::uint64_t n = c.size("number of nodes in the block");
    int extra = parametric ? dim : 0;  // u, v, w after x y z
    check_fits(c, n, 1 + 3 + static_cast<std::uint64_t>(extra), 8, at, "nodes");
    tags.clear();
    offsets.clear();
    tags.reserve(n);
    offsets.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      tags.push_back(c.size("node tag"));
      offsets.push_back(c.last());
    }
    for (std::uint64_t i = 0; i < n; ++i) {
      double x = c.real("node x coordinate");
      double y = c.real("node y coordinate");
      double z = c.real("node z coordinate");
      c.skip_values(static_cast<std::uint64_t>(extra), 8, "parametric coordinate");
      mesh.add_node(tags[i], x, y, z, offsets[i]);
    }
    total += n;
  }
  if (total != declared)
    c.fail_at(header, "$Nodes declares " + std::to_string(declared) +
                          " nodes but its blocks hold " + std::to_string(total));
  mesh.finish_nodes();
}

void read_msh4_elements(MshCursor& c, MshMesh& mesh, std::vector<MshBlock>& blocks) {
  std::uint64_t nblocks = c.size("number of element blocks");
  std::size_t header = c.last();
  std::uint64_t declared = c.size("number of elements");
  c.size("smallest element tag");
  c.size("largest element tag");
  const std::size_t sb = static_cast<std::size_t>(c.size_bytes());
  std::uint64_t total = 0;
  std::uint64_t nodes[kMshMaxKeptNodes];
  for (std::uint64_t b = 0; b < nblocks; ++b) {
    int dim = c.integer("entity dimension");
    std::size_t at = c.last();
    int entity = c.integer("entity tag");
    int type = c.integer("element type");
    std::uint64_t n = c.size("number of elements in the block");
    int k = msh_nodes_per_element(type);
    MshKeep keep = msh_keep(type);
    // A type gmsh added after the ones we know, on a point or a curve, is skipped in ascii
    // (one element per line); in a binary file nothing tells its size.
    bool unknown_low_dim = k == 0 && dim >= 0 && dim <= 1;
    if (keep == MshKeep::Refuse && !unknown_low_dim)
      c.fail_at(at, msh_type_name(type) + " " + kMshRefused);
    if (k == 0) {
      if (c.binary())
        c.fail_at(at, "element type " + std::to_string(type) +
                          " is unknown, so its size in a binary file is too");
      // Ascii holds one element per line: step over the block's lines.
      check_fits(c, n, 1, 1, at, "elements");
      c.skip_line();
      for (std::uint64_t i = 0; i < n; ++i) {
        if (c.at_end()) c.fail_at(c.offset(), "file ends inside a block of elements");
        c.skip_line();
      }
    } else if (keep == MshKeep::Skip) {
      check_fits(c, n, 1 + static_cast<std::uint64_t>(k), sb, at, "elements");
      c.skip_values(n * (1 + static_cast<std::uint64_t>(k)), sb, "a skipped element");
    } else {
      check_fits(c, n, 1 + static_cast<std::uint64_t>(k), sb, at, "elements");
      bool tets = keep == MshKeep::Tet4 || keep == MshKeep::Tet10;
      MshBlock block{tets, tets ? mesh.num_tets() : mesh.num_facets(), 0, dim, entity};
      for (std::uint64_t i = 0; i < n; ++i) {
        std::uint64_t tag = c.size("element tag");
        std::size_t start = c.last();
        for (int j = 0; j < k; ++j) nodes[j] = c.size("node tag");
        mesh.add_element(keep, k, tag, nodes, entity, false, start);
      }
      block.end = tets ? mesh.num_tets() : mesh.num_facets();
      blocks.push_back(block);
    }
    total += n;
  }
  if (total != declared)
    c.fail_at(header, "$Elements declares " + std::to_string(declared) +
                          " elements but its blocks hold " + std::to_string(total));
}

}  // namespace tetmesh::io
