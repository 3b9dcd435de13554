#include "plc/plc_text.h"

#include <cstdlib>

#include "io/c_number.h"

namespace tetmesh::plc {

std::string facet_name(int facet, int first_number) {
  return "facet " + std::to_string(facet + first_number);
}

std::string polygon_name(int facet, int polygon, int first_number) {
  return facet_name(facet, first_number) + " polygon " + std::to_string(polygon + first_number);
}

std::string facet_lead(const FacetSources& sources, int facet) {
  std::string place = facet < 0 ? "" : sources.place(static_cast<std::size_t>(facet));
  return place.empty() ? place : place + ": ";
}

std::string facet_place_note(const FacetSources& sources, int facet) {
  std::string place = facet < 0 ? "" : sources.place(static_cast<std::size_t>(facet));
  return place.empty() ? place : " (" + place + ")";
}

std::string short_number(double x) {
  if (x == 0) return "0";
  std::string text = io::c_number(x, 'e', 1);  // "3.2e-03", "1.0e-08", in any locale
  std::size_t e = text.find('e');
  if (e == std::string::npos) return text;  // inf, nan
  std::string mantissa = text.substr(0, e);
  if (mantissa.size() >= 2 && mantissa.compare(mantissa.size() - 2, 2, ".0") == 0)
    mantissa.resize(mantissa.size() - 2);
  int exponent = std::atoi(text.c_str() + e + 1);
  return mantissa + "e" + std::to_string(exponent);
}

}  // namespace tetmesh::plc
