// Text and JSON forms of check results. No CGAL here.
#include "tetverify/check_result.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace tetverify {
namespace {

std::string shortest(double x) {
  char buf[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

std::string json_number(double x) { return std::isfinite(x) ? shortest(x) : "null"; }

std::string status(const CheckResult& r) {
  return !r.applicable ? "SKIP" : (r.passed ? "PASS" : "FAIL");
}

}  // namespace

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

long long CheckResult::count(const std::string& key) const {
  for (const auto& [k, v] : counts)
    if (k == key) return v;
  return -1;
}

std::string to_text(const CheckResult& r, int first_number) {
  std::string out = status(r) + "  " + r.name;
  for (const auto& [k, v] : r.counts) out += " " + k + "=" + std::to_string(v);
  if (!r.note.empty()) out += "  (" + r.note + ")";
  out += "\n";
  for (const Offender& o : r.offenders) {
    out += "      " + o.kind;
    if (o.id >= 0) out += " " + std::to_string(o.id + first_number);
    if (!o.vertices.empty() && !(o.vertices.size() == 1 && o.vertices[0] == o.id)) {
      out += " [";
      for (std::size_t i = 0; i < o.vertices.size(); ++i)
        out += (i ? " " : "") + std::to_string(o.vertices[i] + first_number);
      out += "]";
    }
    out += ": " + o.what;
    for (std::size_t i = 0; i + 2 < o.coordinates.size(); i += 3)
      out += " (" + shortest(o.coordinates[i]) + ", " + shortest(o.coordinates[i + 1]) + ", " +
             shortest(o.coordinates[i + 2]) + ")";
    out += "\n";
  }
  if (r.failures > r.offenders.size())
    out += "      ... " + std::to_string(r.failures - r.offenders.size()) + " more\n";
  return out;
}

std::string to_text(const std::vector<CheckResult>& results, int first_number) {
  std::string out;
  for (const CheckResult& r : results) out += to_text(r, first_number);
  return out;
}

std::string to_json(const std::vector<CheckResult>& results, int first_number) {
  std::string out = "{\"passed\": " + std::string(all_passed(results) ? "true" : "false") +
                    ", \"first_number\": " + std::to_string(first_number) + ", \"checks\": [";
  for (std::size_t c = 0; c < results.size(); ++c) {
    const CheckResult& r = results[c];
    out += std::string(c ? "," : "") + "\n  {\"name\": " + json_string(r.name) +
           ", \"status\": " + json_string(status(r)) +
           ", \"passed\": " + (r.passed ? "true" : "false") +
           ", \"applicable\": " + (r.applicable ? "true" : "false") +
           ", \"note\": " + json_string(r.note) + ", \"failures\": " + std::to_string(r.failures) +
           ", \"counts\": {";
    for (std::size_t i = 0; i < r.counts.size(); ++i)
      out += std::string(i ? ", " : "") + json_string(r.counts[i].first) + ": " +
             std::to_string(r.counts[i].second);
    out += "}, \"offenders\": [";
    for (std::size_t i = 0; i < r.offenders.size(); ++i) {
      const Offender& o = r.offenders[i];
      out += std::string(i ? ", " : "") + "{\"kind\": " + json_string(o.kind) + ", \"id\": " +
             (o.id >= 0 ? std::to_string(o.id + first_number) : "null") + ", \"vertices\": [";
      for (std::size_t k = 0; k < o.vertices.size(); ++k)
        out += (k ? ", " : "") + std::to_string(o.vertices[k] + first_number);
      out += "], \"coordinates\": [";
      for (std::size_t k = 0; k + 2 < o.coordinates.size(); k += 3)
        out += std::string(k ? ", " : "") + "[" + json_number(o.coordinates[k]) + ", " +
               json_number(o.coordinates[k + 1]) + ", " + json_number(o.coordinates[k + 2]) + "]";
      out += "], \"what\": " + json_string(o.what) + "}";
    }
    out += "]}";
  }
  return out + "\n]}\n";
}

bool all_passed(const std::vector<CheckResult>& results) {
  for (const CheckResult& r : results)
    if (!r.passed) return false;
  return true;
}

const CheckResult* find_check(const std::vector<CheckResult>& results, const std::string& name) {
  for (const CheckResult& r : results)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace tetverify
