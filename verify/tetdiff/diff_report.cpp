#include "diff_report.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "tetverify/check_result.h"

namespace tetdiff {
namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string side_cell(const SideSummary& s) {
  return s.name + " " + fixed(s.seconds, 3) + " s " + fixed(s.peak_kib / 1024.0, 1) + " MiB";
}

std::string count_pair(long long a, long long b) {
  auto one = [](long long v) { return v < 0 ? std::string("-") : std::to_string(v); };
  return one(a) + "/" + one(b);
}

// Indents every line of a (possibly multi-line) text.
void print_indented(std::ostream& out, const std::string& text, const std::string& indent) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out << indent << line << '\n';
}

using tetverify::json_string;

std::string json_list(const std::vector<std::string>& v) {
  std::string o = "[";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + json_string(v[i]);
  return o + "]";
}

std::string json_side(const SideSummary& s) {
  std::ostringstream o;
  o << "{\"process\": " << json_string(s.process) << ", \"exit\": " << s.exit_code
    << ", \"seconds\": " << s.seconds << ", \"peak_kib\": " << s.peak_kib
    << ", \"points\": " << s.points << ", \"tets\": " << s.tets
    << ", \"steiner_points\": " << s.steiner_points
    << ", \"verified\": " << (s.verified ? "true" : "false")
    << ", \"failed_checks\": " << json_list(s.failed_checks)
    << ", \"problems\": " << json_list(s.problems) << "}";
  return o.str();
}

}  // namespace

void print_row(std::ostream& out, const Row& row, bool verbose) {
  out << to_string(row.status) << "  " << row.input << "  " << row.switches << "  tets "
      << count_pair(row.tetmesh.tets, row.tetgen.tets);
  if (row.tetmesh.steiner_points >= 0 || row.tetgen.steiner_points >= 0)
    out << "  steiner " << count_pair(row.tetmesh.steiner_points, row.tetgen.steiner_points);
  out << "  " << side_cell(row.tetmesh) << "  " << side_cell(row.tetgen) << '\n';
  if (!row.input_error.empty()) out << "    input cannot be read: " << row.input_error << '\n';
  for (const SideSummary* s : {&row.tetmesh, &row.tetgen}) {
    if (s->problems.empty()) continue;
    out << "    " << s->name << (s->ran_ok ? " output fails verification:" : ":") << '\n';
    for (const std::string& p : s->problems) print_indented(out, p, "      ");
  }
  for (const Difference& d : row.comparison.differences) {
    out << "    differ on " << d.what << ": " << d.only_a << " only in tetmesh, " << d.only_b
        << " only in tetgen; first:\n";
    for (const std::string& item : d.first) out << "      " << item << '\n';
  }
  if (verbose || row.status != Status::Agree) {
    if (!row.comparison.compared.empty()) {
      out << "    compared:";
      for (const std::string& c : row.comparison.compared) out << " [" << c << "]";
      out << '\n';
    }
    for (const std::string& s : row.comparison.skipped) out << "    not compared: " << s << '\n';
    for (const std::string& n : row.notes) out << "    switch " << n << '\n';
  }
}

void print_summary(std::ostream& out, const std::vector<Row>& rows) {
  std::map<Status, int> counts;
  double seconds_ours = 0, seconds_ref = 0;
  for (const Row& r : rows) {
    ++counts[r.status];
    seconds_ours += r.tetmesh.seconds;
    seconds_ref += r.tetgen.seconds;
  }
  out << "tetdiff: " << rows.size() << " run" << (rows.size() == 1 ? "" : "s") << ":";
  bool first = true;
  for (const auto& [status, n] : counts) {
    out << (first ? " " : ", ") << n << " " << to_string(status);
    first = false;
  }
  out << "; tetmesh " << fixed(seconds_ours, 2) << " s, tetgen " << fixed(seconds_ref, 2) << " s\n";
}

void print_json(std::ostream& out, const std::vector<Row>& rows) {
  out << "{\"rows\": [";
  std::map<std::string, int> counts;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    ++counts[to_string(r.status)];
    out << (i ? ",\n  " : "\n  ") << "{\"input\": " << json_string(r.input)
        << ", \"switches\": " << json_string(r.switches)
        << ", \"input_points\": " << r.input_points << ", \"status\": "
        << json_string(to_string(r.status)) << ", \"input_error\": " << json_string(r.input_error)
        << ", \"tetmesh\": " << json_side(r.tetmesh)
        << ", \"tetgen\": " << json_side(r.tetgen) << ", \"differences\": [";
    for (std::size_t k = 0; k < r.comparison.differences.size(); ++k) {
      const Difference& d = r.comparison.differences[k];
      out << (k ? ", " : "") << "{\"what\": " << json_string(d.what) << ", \"only_tetmesh\": "
          << d.only_a << ", \"only_tetgen\": " << d.only_b << ", \"first\": " << json_list(d.first)
          << "}";
    }
    out << "], \"compared\": " << json_list(r.comparison.compared)
        << ", \"not_compared\": " << json_list(r.comparison.skipped)
        << ", \"switch_notes\": " << json_list(r.notes) << "}";
  }
  out << "\n], \"summary\": {\"runs\": " << rows.size();
  for (const auto& [status, n] : counts) out << ", " << json_string(status) << ": " << n;
  out << "}}\n";
}

}  // namespace tetdiff
