// The sections of a gmsh .msh file that tetmesh reads, one function each (msh_format.cpp
// finds them and checks their $End lines). Each starts just after the section's name and,
// in a binary file, after the end of that line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "io/msh_cursor.h"
#include "io/msh_mesh.h"

namespace tetmesh::io {

// --- both versions (msh_physical_names.cpp) ---------------------------------------------------
// $PhysicalNames (text in binary files too): the values of "marker <integer>" (dimension 2) and
// "region <number>" (dimension 3) names; other names are not used.
void read_msh_physical_names(MshCursor& c, MshNamedValues& names);

// --- MSH 2.2 (msh2_sections.cpp) -----------------------------------------------------------
void read_msh2_nodes(MshCursor& c, MshMesh& mesh);
// Markers: an element's first tag (its physical group), or where that is 0 (no physical
// group) its second (its elementary entity), as MSH 4.1 falls back to the entity.
void read_msh2_elements(MshCursor& c, MshMesh& mesh);

// --- MSH 4.1 (msh4_sections.cpp) -----------------------------------------------------------
// First physical tag of each entity that has one, by (dimension, entity tag).
using MshPhysicalTags = std::map<std::pair<int, int>, int>;
void read_msh4_entities(MshCursor& c, MshPhysicalTags& physical);
void read_msh4_nodes(MshCursor& c, MshMesh& mesh);

// A run of facets or tets read from one element block of entity (dim, tag).
struct MshBlock {
  bool tets = false;
  std::size_t begin = 0, end = 0;
  int dim = 0, entity = 0;
};
// Elements get their entity's tag as marker; `blocks` say which, for the physical tags.
void read_msh4_elements(MshCursor& c, MshMesh& mesh, std::vector<MshBlock>& blocks);

}  // namespace tetmesh::io
