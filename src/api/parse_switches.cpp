// Parser for TetGen 1.4 switch strings (manual section 3.2).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "tetmesh/error.h"
#include "tetmesh/options.h"

namespace tetmesh {
namespace {

[[noreturn]] void fail(std::string_view switches, std::size_t pos, const std::string& what) {
  throw Error(ErrorKind::Usage, "switch '" + std::string(1, switches[pos]) + "' (position " +
                                    std::to_string(pos + 1) + " of \"" + std::string(switches) +
                                    "\"): " + what);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of the number starting at `pos`, 0 when none starts there. Grammar:
// digits [ '.' digits ] [ (e|E) [+|-] digits ]. The exponent is taken only when digits follow it,
// so "q1.4e" is q=1.4 followed by switch 'e' (TetGen would swallow the 'e').
std::size_t number_length(std::string_view s, std::size_t pos) {
  std::size_t i = pos;
  bool digits = false;
  while (i < s.size() && is_digit(s[i])) ++i, digits = true;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) ++i, digits = true;
  }
  if (!digits) return 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    if (j < s.size() && is_digit(s[j])) {
      while (j < s.size() && is_digit(s[j])) ++j;
      i = j;
    }
  }
  return i - pos;
}

// Reads the optional number glued to switch at `pos`; advances `pos` past it.
bool read_number(std::string_view s, std::size_t& pos, double& value) {
  std::size_t start = pos + 1;
  std::size_t len = number_length(s, start);
  if (len == 0) {
    if (start < s.size() && (s[start] == '-' || s[start] == '+') )
      fail(s, pos, "numbers after switches cannot be signed");
    return false;
  }
  const std::string_view text = s.substr(start, len);
  // from_chars, not strtod: strtod reads "1.5" as 1 under a locale whose decimal point is ','
  // (setlocale is process-wide, so a host program's locale would change our switches).
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range || !std::isfinite(value))
    fail(s, pos, "number " + std::string(text) + " is out of range");
  if (ec != std::errc() || end != text.data() + text.size())
    fail(s, pos, "number " + std::string(text) + " cannot be read");
  pos += len;
  return true;
}

}  // namespace

Options parse_switches(std::string_view switches) {
  Options o;
  o.switches = std::string(switches);
  std::size_t pos = 0;
  if (!switches.empty() && switches[0] == '-') pos = 1;
  bool seen_fixed_a = false, seen_varying_a = false;
  for (; pos < switches.size(); ++pos) {
    const char c = switches[pos];
    const std::size_t at = pos;  // position of the switch letter, for messages
    double v = 0.0;
    switch (c) {
      case '-':  // "-p -q" given as one string: tolerate the separators
      case ' ':
        break;
      case 'p': o.plc = true; break;
      case 'q':
        o.quality = true;
        if (read_number(switches, pos, v)) {
          if (!(v > 0.0)) fail(switches, at, "the radius-edge bound must be positive");
          o.min_ratio = v;
        }
        break;
      case 'a':
        if (read_number(switches, pos, v)) {
          if (seen_fixed_a) fail(switches, at, "a volume bound is given twice");
          if (!(v > 0.0)) fail(switches, at, "the volume bound must be positive");
          seen_fixed_a = true;
          o.fixed_volume = true;
          o.max_volume = v;
        } else {
          if (seen_varying_a) fail(switches, at, "'a' without a number is given twice");
          seen_varying_a = true;
          o.varying_volume = true;
        }
        break;
      case 'A': o.region_attributes = std::min(o.region_attributes + 1, 2); break;
      case 'r': o.refine = true; break;
      case 'i': o.insert_points = true; break;
      case 'Y': o.no_boundary_split = std::min(o.no_boundary_split + 1, 2); break;
      case 'M': o.no_merge = true; break;
      case 'S':
        if (!read_number(switches, pos, v)) fail(switches, at, "expects a number of Steiner points");
        if (v < 0 || v != std::floor(v) || v > 2e9)
          fail(switches, at, "the Steiner point budget must be a whole number");
        o.max_steiner = static_cast<long>(v);
        break;
      case 'T':
        if (!read_number(switches, pos, v)) fail(switches, at, "expects a tolerance, e.g. T1e-10");
        if (!(v > 0.0)) fail(switches, at, "the tolerance must be positive");
        o.tolerance = v;
        break;
      case 'd': o.detect_intersections = true; break;
      case 'z': o.zero_index = true; break;
      case 'j': o.jettison = true; break;
      case 'J': o.jettison = false; break;
      case 'o':
        if (pos + 1 < switches.size() && switches[pos + 1] == '2') {
          o.order = 2;
          ++pos;
        } else {
          fail(switches, at, "expects '2' (o2: second-order elements)");
        }
        break;
      case 'f': o.all_faces = true; break;
      case 'e': o.edges = true; break;
      case 'n': o.neighbors = true; break;
      case 'g': o.medit = true; break;
      case 'G':  // -G Gid, -GG gmsh 4.1: both would be named xxx.1.msh, so one replaces the other
        if (o.gid || o.gmsh) {
          o.gid = false;
          o.gmsh = true;
        } else {
          o.gid = true;
        }
        break;
      case 'k': o.vtk = std::min(o.vtk + 1, 2); break;
      case 'O': o.geomview = true; break;
      case 'B': o.no_boundary_markers = true; break;
      case 'N': o.no_node = true; break;
      case 'E': o.no_ele = true; break;
      case 'F': o.no_face = true; break;
      case 'I': o.no_iteration = true; break;
      case 'C': o.check = std::min(o.check + 1, 2); break;
      case 'Q': o.quiet = true; break;
      case 'V': ++o.verbose; break;
      case 'v': o.version = true; break;
      case 'h': o.help = true; break;
      default:
        if (is_digit(c) || c == '.')
          fail(switches, at, "a number must follow a switch that takes one (q, a, S, T)");
        fail(switches, at, "unknown switch");
    }
  }
  if (o.plc && o.refine)
    throw Error(ErrorKind::Usage, "switches -p and -r cannot be used together (manual 3.2.1)");
  return o;
}

}  // namespace tetmesh
