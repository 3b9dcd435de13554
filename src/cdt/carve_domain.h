// Which tets of the recovered tetrahedralization are the domain, and which region each is in.
//
// Tets outside the PLC's outer boundary are reached from the ghost tets, and tets in volume
// holes from each hole point's tet, by flood fill across unmarked faces: both are removed.
// What remains splits into regions, the parts that marked faces separate (the same flood fill);
// a region point gives its region its attribute (later points win, as TetGen's list order).
#pragma once

#include <cstddef>
#include <vector>

#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc/plc.h"

namespace tetmesh::cdt {

struct Domain {
  std::vector<int> region;       // per tet slot: region id, or -1 (removed, ghost or dead)
  std::vector<double> attribute;  // per region id (-A: list attribute or 0; -AA: distinct)
  std::vector<char> has_attribute;  // per region id: a region point gave it one
  std::size_t num_tets = 0;         // tets kept
  std::size_t holes_used = 0;       // hole points that removed something
};

// region_mode: 0 no attributes, 1 (-A), 2 (-AA). Throws Error{Infeasible} when no tet is left,
// naming a boundary edge that only one facet uses (where the surface is open), if any.
Domain carve_domain(const CdtMesh& mesh, const plc::Plc& plc,
                    const std::vector<Subface>& subfaces, int region_mode);

}  // namespace tetmesh::cdt
