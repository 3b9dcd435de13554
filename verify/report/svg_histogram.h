// A bar chart as inline SVG: one group of bars per bin, one bar per series, each bar's count
// written above it and in its tooltip. The count axis turns logarithmic when the counts span
// more than two decades, so a handful of bad tets beside a million good ones stays visible.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tetreport {

struct Histogram {
  std::string title;  // plain text (escaped when drawn)
  std::string x_label;
  std::vector<std::string> bin_labels;  // one per bin, e.g. "1.2-1.4"
  std::vector<char> bin_alert;          // per bin (or empty): 1 draws its bars in the alert colour
  struct Series {
    std::string name;
    std::string css_class;            // fill colour comes from the page's style sheet
    std::vector<std::size_t> counts;  // one per bin
  };
  std::vector<Series> series;
};

std::string svg_histogram(const Histogram& h);

// True when the chart would use a log count axis (max / smallest nonzero count > 100).
bool wants_log_scale(const Histogram& h);

}  // namespace tetreport
