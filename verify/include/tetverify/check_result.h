// tetverify::CheckResult — what one verification check found, printable as text or JSON.
//
// Every id stored here is 0-based (MeshData's convention); the printers add the numbering of
// the files the mesh came from (`first_number`, 0 or 1) so messages match what users see.
// This header includes no CGAL: the tetmesh CLI links tetverify without compiling CGAL.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace tetverify {

// One offending item: a tet, face, edge or point, with its vertices and their coordinates.
struct Offender {
  std::string kind;                 // "tet", "face", "edge", "point", "input point"
  long long id = -1;                // index of the item in its array (-1: not an array item)
  std::vector<long long> vertices;  // vertex ids of the item (a point lists itself; a face
                                    // failing the Delaunay test adds the two apexes)
  std::vector<double> coordinates;  // 3 per vertex, in the order of `vertices`
  std::string what;                 // why it offends, e.g. "orientation negative"
};

struct CheckResult {
  std::string name;         // stable identifier, e.g. "orientation", "delaunay"
  bool passed = true;       // false when at least one item offends
  bool applicable = true;   // false: the check could not run (see note); passed stays true
  std::string note;         // one-line context: why not applicable, what was compared
  std::vector<std::pair<std::string, long long>> counts;  // e.g. {"tets", 56}, {"flat", 0}
  std::size_t failures = 0;          // offending items found (may exceed offenders.size())
  std::vector<Offender> offenders;   // the first offending items, in mesh order
  double seconds = 0;                // wall time of the check (shared set-up counts once)

  long long count(const std::string& key) const;  // -1 when absent
};

// s as a JSON string literal, quotes included (also used by tetdiff's report).
std::string json_string(const std::string& s);

// "orientation: FAIL (2 of 56 tets) ..." then one indented line per offender.
std::string to_text(const CheckResult& r, int first_number);
std::string to_text(const std::vector<CheckResult>& results, int first_number);
// {"passed": bool, "checks": [ {...}, ... ]} with ids shifted by first_number.
std::string to_json(const std::vector<CheckResult>& results, int first_number);

// True when every applicable result passed.
bool all_passed(const std::vector<CheckResult>& results);
// The result with this name, or nullptr.
const CheckResult* find_check(const std::vector<CheckResult>& results, const std::string& name);

}  // namespace tetverify
