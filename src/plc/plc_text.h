// Wording shared by the PLC checks' one-line messages (items numbered as in the input file).
#pragma once

#include <string>

#include "tetmesh/mesh_data.h"

namespace tetmesh::plc {

// "facet 5" / "facet 5 polygon 1", numbered from first_number.
std::string facet_name(int facet, int first_number);
std::string polygon_name(int facet, int polygon, int first_number);

// Where input facet `facet` (0-based) was read, in the readers' style: "bar.poly:23: " to lead a
// message about it, " (bar.poly:23)" to follow its name among others; "" when not known.
std::string facet_lead(const FacetSources& sources, int facet);
std::string facet_place_note(const FacetSources& sources, int facet);

// A short number for messages: "3.2e-3", "1e-8" (two significant digits, no padded exponent).
std::string short_number(double x);

}  // namespace tetmesh::plc
