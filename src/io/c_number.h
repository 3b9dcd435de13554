// printf's %g / %e / %f for one double, always as in the "C" locale: a host program that calls
// setlocale(LC_ALL, "de_DE.UTF-8") would make snprintf write "0,5", and setlocale is
// process-wide, so the library never formats or parses numbers through the C locale machinery.
#pragma once

#include <string>

namespace tetmesh::io {

// `conversion` is 'g', 'e' or 'f'; `precision` as in "%.<precision><conversion>"; the result
// is right-aligned in `width` characters (as "%<width>.<precision>g").
std::string c_number(double value, char conversion, int precision, int width = 0);

}  // namespace tetmesh::io
