#include "switch_map.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "tetmesh/error.h"
#include "tetmesh/options.h"

namespace tetdiff {
namespace {

enum class To { Both, TetmeshOnly, Neither, Refuse };

struct Rule {
  char letter;
  To to;
  const char* why;  // shown in the notes when the switch is not passed on unchanged
};

// Checked against the installed tetgen 1.5.0 (Debian 1.5.0-5) by running it: it keeps 1.4's
// jettison semantics (drops unused points unless -J; -j is "unknown switch"), its -O is a
// mesh-optimisation level, -G is unknown, and -I writes xxx.* instead of xxx.1.*.
constexpr Rule kRules[] = {
    {'p', To::Both, ""},  {'q', To::Both, ""}, {'a', To::Both, ""}, {'A', To::Both, ""},
    {'r', To::Both, ""},  {'i', To::Both, ""}, {'Y', To::Both, ""}, {'M', To::Both, ""},
    {'S', To::Both, ""},  {'T', To::Both, ""}, {'d', To::Both, ""}, {'z', To::Both, ""},
    {'o', To::Both, ""},  {'f', To::Both, ""}, {'e', To::Both, ""}, {'n', To::Both, ""},
    {'g', To::Both, ""},  {'J', To::Both, ""}, {'B', To::Both, ""}, {'F', To::Both, ""},
    {'Q', To::Both, ""},
    {'j', To::TetmeshOnly, "tetgen 1.5.0 does not know -j; it jettisons unused points by default"},
    {'C', To::TetmeshOnly, "tetgen 1.5's own check only prints; tetdiff verifies both outputs"},
    {'O', To::TetmeshOnly, "tetgen 1.5's -O is an optimisation level, not .off output"},
    {'G', To::TetmeshOnly, "tetgen 1.5.0 does not know -G (GiD output)"},
    {'V', To::Neither, "verbosity only; outputs are captured"},
    {'N', To::Refuse, "tetdiff needs the .node output"},
    {'E', To::Refuse, "tetdiff needs the .ele output"},
    {'I', To::Refuse, "output names differ (tetgen 1.5 writes xxx.* and a .node)"},
    {'v', To::Refuse, "prints the version only"},
    {'h', To::Refuse, "prints help only"},
};

const Rule* rule_for(char c) {
  for (const Rule& r : kRules)
    if (r.letter == c) return &r;
  return nullptr;
}

// Length of the number glued to a switch at text[i] ("1.414", "1e-10", "1.2/15"); an 'e' is
// part of it only when an exponent follows, otherwise it is the -e switch.
std::size_t number_length(const std::string& s, std::size_t i) {
  std::size_t j = i;
  auto digit = [&](std::size_t k) { return k < s.size() && std::isdigit(static_cast<unsigned char>(s[k])); };
  while (j < s.size()) {
    if (digit(j) || s[j] == '.' || s[j] == '/') {
      ++j;
    } else if ((s[j] == 'e' || s[j] == 'E') && j > i &&
               (digit(j + 1) || ((s[j + 1] == '-' || s[j + 1] == '+') && digit(j + 2)))) {
      j += 2;
    } else {
      break;
    }
  }
  return j - i;
}

}  // namespace

MappedSwitches map_switches(const std::string& given) {
  std::string ours = !given.empty() && given[0] == '-' ? given.substr(1) : given;
  const tetmesh::Options o = tetmesh::parse_switches(ours);  // Error{Usage}: tetmesh's message
  MappedSwitches m;
  bool quiet = false;
  auto note = [&m](const std::string& n) {  // once per letter: "-CC" notes -C once
    if (std::find(m.notes.begin(), m.notes.end(), n) == m.notes.end()) m.notes.push_back(n);
  };
  for (std::size_t i = 0; i < ours.size();) {
    const Rule* r = rule_for(ours[i]);
    if (!r)
      throw tetmesh::Error(tetmesh::ErrorKind::Usage,
                           std::string("tetdiff has no mapping for switch -") + ours[i]);
    std::size_t n = 1 + number_length(ours, i + 1);
    const std::string token = ours.substr(i, n);
    i += n;
    if (r->letter == 'Q') quiet = true;
    switch (r->to) {
      case To::Both:
        m.tetmesh += token;
        m.tetgen += token;
        break;
      case To::TetmeshOnly:
        m.tetmesh += token;
        note("-" + token + " not passed to tetgen: " + r->why);
        break;
      case To::Neither:
        note("-" + token + " dropped: " + r->why);
        break;
      case To::Refuse:
        throw tetmesh::Error(tetmesh::ErrorKind::Usage,
                             "tetdiff cannot compare runs with -" + token + ": " + r->why);
    }
  }
  // -pM: without M tetgen 1.5 merges nearly coplanar facets and close vertices, so its
  // boundary leaves the input surface and neither volumes nor markers could be compared.
  if (o.plc && !o.no_merge) {
    m.tetgen += 'M';
    note("-M added for tetgen: keeps its boundary on the input surface (no facet merging)");
  }
  if (!quiet) {
    m.tetmesh += 'Q';
    m.tetgen += 'Q';
  }
  return m;
}

}  // namespace tetdiff
