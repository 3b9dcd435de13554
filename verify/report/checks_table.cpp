#include "checks_table.h"

#include <algorithm>

#include "html_escape.h"
#include "number_text.h"

namespace tetreport {
namespace {

// Offenders shown in the row itself; the rest of the kept ones fold into <details>.
constexpr std::size_t kShownInRow = 3;
// At most this many per check on the page (--max-offenders may keep far more).
constexpr std::size_t kListedInPage = 100;

const char* status_of(const tetverify::CheckResult& r) {
  return !r.applicable ? "SKIP" : (r.passed ? "PASS" : "FAIL");
}

}  // namespace

std::string offender_html(const tetverify::Offender& o, int first_number) {
  std::string s = html_escape(o.kind);
  if (o.id >= 0) {
    const std::string id = std::to_string(o.id + first_number);
    s += o.kind == "tet" ? " <a class=\"tet\" href=\"#cut\" data-tet=\"" + id + "\">" + id + "</a>"
                         : " " + id;
  }
  if (!o.vertices.empty() && !(o.vertices.size() == 1 && o.vertices[0] == o.id)) {
    s += " [";
    for (std::size_t i = 0; i < o.vertices.size(); ++i)
      s += (i ? " " : "") + std::to_string(o.vertices[i] + first_number);
    s += "]";
  }
  if (!o.what.empty()) s += ": " + html_escape(o.what);
  for (std::size_t i = 0; i + 2 < o.coordinates.size(); i += 3)
    s += " (" + exact_number(o.coordinates[i]) + ", " + exact_number(o.coordinates[i + 1]) + ", " +
         exact_number(o.coordinates[i + 2]) + ")";
  return s;
}

std::string checks_table(const std::vector<tetverify::CheckResult>& results, int first_number) {
  std::string s =
      "<table class=\"checks\">\n<tr><th>check</th><th>result</th><th>failures</th>"
      "<th>counts and note</th><th>first culprits</th></tr>\n";
  for (const tetverify::CheckResult& r : results) {
    const std::string status = status_of(r);
    std::string cls = status == "FAIL" ? "fail" : status == "PASS" ? "pass" : "skip";
    s += "<tr class=\"" + cls + "\" id=\"check-" + html_escape(r.name) + "\"><td>" +
         html_escape(r.name) + "</td><td class=\"status\">" + status + "</td><td>" +
         std::to_string(r.failures) + "</td><td class=\"figures\"><div class=\"counts\">";
    for (std::size_t i = 0; i < r.counts.size(); ++i)
      s += (i ? " " : "") + html_escape(r.counts[i].first) + "=" +
           std::to_string(r.counts[i].second);
    s += "</div>";
    if (!r.note.empty()) s += "<div class=\"note\">" + html_escape(r.note) + "</div>";
    s += "</td><td class=\"culprits\">";
    for (std::size_t i = 0; i < r.offenders.size() && i < kShownInRow; ++i)
      s += "<div>" + offender_html(r.offenders[i], first_number) + "</div>";
    const std::size_t listed = std::min(r.offenders.size(), kListedInPage);
    if (listed > kShownInRow) {
      s += "<details><summary>" + std::to_string(listed - kShownInRow) + " more listed</summary>";
      for (std::size_t i = kShownInRow; i < listed; ++i)
        s += "<div>" + offender_html(r.offenders[i], first_number) + "</div>";
      s += "</details>";
    }
    if (r.failures > listed)
      s += "<div class=\"muted\">... " + std::to_string(r.failures - listed) + " more not listed" +
           (listed < r.offenders.size()
                ? " here (the text output has " + std::to_string(r.offenders.size()) + ")"
                : " (--max-offenders)") +
           "</div>";
    s += "</td></tr>\n";
  }
  return s + "</table>\n";
}

}  // namespace tetreport
