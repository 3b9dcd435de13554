// Parts shared by .poly and .smesh (manual 4.1.2, 4.1.3): the point list of part 1 (or the
// points already loaded when part 1 is empty), the volume holes of part 3 and the optional
// regions of part 4.
#pragma once

#include <string>
#include <vector>

#include "io/node_list.h"
#include "io/text_reader.h"
#include "tetmesh/io.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::io::detail {

// Part 1. With a point count of 0 the points must already be in `m` (read from the .node file
// beside it); the returned list then has first_number -1 and no points.
NodeList read_plc_points(TextReader& r, const MeshData& m);

// Part 1 and the header of part 2, common to .poly and .smesh.
struct PlcHead {
  NodeList points;             // part 1 (first_number -1: the points were already in `m`)
  std::size_t num_points = 0;  // points the facets may refer to
  int first_number = 0;        // numbering of those points
  int num_facets = 0;
  bool has_markers = false;    // facet lines end with a boundary marker
};
PlcHead read_plc_head(TextReader& r, const MeshData& m);

// Part 3: "<#holes>" then "<i> <x> <y> <z>" lines; a file ending before it has no holes.
std::vector<double> read_volume_holes(TextReader& r);

// Part 4 (optional): "<#regions>" then "<i> <x> <y> <z> <attribute> [max volume]". A single
// value after xyz serves as both attribute and volume bound (manual 4.1.2).
std::vector<double> read_regions(TextReader& r);

// "<i> <x> <y> <z>" lines of hole points (facet holes and volume holes).
void read_hole_points(TextReader& r, int count, const std::string& entity,
                      std::vector<double>& holes);

// Reads parts 3 and 4, then stores everything into `m` — only once the whole file parsed, so a
// failed parse changes nothing; `facet_lines` (one per facet) become m.facet_sources. Text after the regions is ignored, as TetGen stops reading
// there (tetgen's own test files keep TetView script lines at the end).
void finish_reading_plc(TextReader& r, MeshData& m, NodeList&& points,
                        std::vector<Facet>&& facets, std::vector<int>&& facet_markers,
                        std::vector<long long>&& facet_lines);

// Reads a .poly/.smesh file, first loading the .node beside it when part 1 is empty.
void read_plc_file(const std::string& path, MeshData& m,
                   void (*parse)(std::string_view, const std::string&, MeshData&));

// Writing: part 1 and the facet-list header (returns whether facet markers are written), then
// the facets (by the caller), then finish_writing_plc: parts 3 and 4, the footer, the file.
bool begin_writing_plc(std::string& out, const MeshData& m, const WriteOptions& w,
                       const std::string& path);
void finish_writing_plc(std::string& out, const MeshData& m, const WriteOptions& w,
                        const std::string& path);

}  // namespace tetmesh::io::detail

namespace tetmesh::io::detail {

// True when the text's first record is a point count of 0 (part 1 lives in a .node file).
bool declares_no_points(std::string_view text);

// `path` with its extension replaced by `extension` (".node").
std::string sibling_path(const std::string& path, const std::string& extension);

}  // namespace tetmesh::io::detail
