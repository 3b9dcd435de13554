#include "io/c_number.h"

#include <charconv>

namespace tetmesh::io {

std::string c_number(double value, char conversion, int precision, int width) {
  // The standard defines to_chars with a precision as printf in the "C" locale.
  const std::chars_format format = conversion == 'e'   ? std::chars_format::scientific
                                   : conversion == 'f' ? std::chars_format::fixed
                                                       : std::chars_format::general;
  char buf[400];  // %.6f of 1e308 needs 316
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, format, precision);
  std::string text = ec == std::errc() ? std::string(buf, end) : std::string("?");
  if (static_cast<int>(text.size()) < width) text.insert(0, width - text.size(), ' ');
  return text;
}

}  // namespace tetmesh::io
