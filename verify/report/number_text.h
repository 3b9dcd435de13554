// Numbers as text for the report: exact (round-trip) for coordinates, short for labels.
#pragma once

#include <string>

namespace tetreport {

std::string exact_number(double v);  // shortest text that reads back as v: "0.1", "1e-300"
std::string short_number(double v);  // 3 significant digits: "0.123", "1.5e+06", "inf"
std::string fixed_number(double v, int decimals);  // "12.5" for (12.5, 1)

}  // namespace tetreport
