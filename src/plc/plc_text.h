// Wording shared by the PLC checks' one-line messages (items numbered as in the input file).
#pragma once

#include <string>

namespace tetmesh::plc {

// "facet 5" / "facet 5 polygon 1", numbered from first_number.
std::string facet_name(int facet, int first_number);
std::string polygon_name(int facet, int polygon, int first_number);

// A short number for messages: "3.2e-3", "1e-8" (two significant digits, no padded exponent).
std::string short_number(double x);

}  // namespace tetmesh::plc
