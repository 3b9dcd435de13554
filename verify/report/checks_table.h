// The report's table of checks: one row per check with its status, counts, failures, note and
// first offending items (ids in the files' numbering, vertex ids, exact coordinates).
#pragma once

#include <string>
#include <vector>

#include "tetverify/check_result.h"

namespace tetreport {

// `first_number`: the numbering of the mesh files (0 or 1), added to every id shown.
std::string checks_table(const std::vector<tetverify::CheckResult>& results, int first_number);

// "tet 12 [3 4 5 9]: why (x, y, z) ..." as HTML; tet ids become links to the cut.
std::string offender_html(const tetverify::Offender& o, int first_number);

}  // namespace tetreport
