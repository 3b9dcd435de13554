#include "svg_histogram.h"

#include <algorithm>
#include <cmath>

#include "html_escape.h"
#include "number_text.h"

namespace tetreport {
namespace {

// Layout in SVG user units (the page scales the chart to its column width).
constexpr double kWidth = 640, kHeight = 300;
constexpr double kLeft = 58, kRight = 630, kTop = 44, kBottom = 210;

std::string num(double v) { return fixed_number(v, 1); }

}  // namespace

bool wants_log_scale(const Histogram& h) {
  std::size_t hi = 0, lo = 0;
  for (const Histogram::Series& s : h.series)
    for (std::size_t c : s.counts) {
      hi = std::max(hi, c);
      if (c > 0 && (lo == 0 || c < lo)) lo = c;
    }
  return lo > 0 && hi > 100 * lo;
}

std::string svg_histogram(const Histogram& h) {
  const std::size_t bins = h.bin_labels.size();
  const bool log_scale = wants_log_scale(h);
  std::size_t max_count = 1;
  for (const Histogram::Series& s : h.series)
    for (std::size_t c : s.counts) max_count = std::max(max_count, c);
  // Height of a count as a fraction of the plot height.
  auto scale = [&](double c) {
    if (c <= 0) return 0.0;
    return log_scale ? std::log10(1 + c) / std::log10(1 + static_cast<double>(max_count))
                     : c / static_cast<double>(max_count);
  };
  auto y_of = [&](double c) { return kBottom - scale(c) * (kBottom - kTop); };

  std::string svg = "<svg class=\"hist\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) +
                    "\" role=\"img\"><title>" + html_escape(h.title) + "</title>\n";
  svg += "<text class=\"chart-title\" x=\"" + num(kLeft) + "\" y=\"18\">" + html_escape(h.title) +
         (log_scale ? " (log count scale)" : "") + "</text>\n";
  // Count axis: gridlines at powers of ten (log) or quarters (linear).
  std::vector<double> ticks;
  if (log_scale) {
    for (double t = 1; t <= max_count; t *= 10) ticks.push_back(t);
  } else {
    for (int q = 0; q <= 4; ++q) ticks.push_back(std::round(max_count * q / 4.0));
  }
  for (double t : ticks) {
    const std::string y = num(y_of(t));
    svg += "<line class=\"grid\" x1=\"" + num(kLeft) + "\" x2=\"" + num(kRight) + "\" y1=\"" + y +
           "\" y2=\"" + y + "\"/><text class=\"tick\" x=\"" + num(kLeft - 4) + "\" y=\"" + y +
           "\" text-anchor=\"end\" dominant-baseline=\"middle\">" + short_number(t) + "</text>\n";
  }
  const double bin_width = (kRight - kLeft) / std::max<std::size_t>(bins, 1);
  const std::size_t series = std::max<std::size_t>(h.series.size(), 1);
  const double bar_width = bin_width * 0.8 / series;
  for (std::size_t b = 0; b < bins; ++b) {
    const double x0 = kLeft + b * bin_width + bin_width * 0.1;
    const bool alert = b < h.bin_alert.size() && h.bin_alert[b];
    for (std::size_t s = 0; s < h.series.size(); ++s) {
      const Histogram::Series& ser = h.series[s];
      const std::size_t c = b < ser.counts.size() ? ser.counts[b] : 0;
      const double x = x0 + s * bar_width, y = y_of(static_cast<double>(c));
      const std::string tip =
          html_escape(ser.name + ", " + h.bin_labels[b] + ": " + std::to_string(c));
      svg += "<rect class=\"" + (alert && c > 0 ? std::string("bar-alert") : ser.css_class) +
             "\" x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(bar_width) +
             "\" height=\"" + num(kBottom - y) + "\"><title>" + tip + "</title></rect>";
      // The count, written upwards: inside a bar tall enough to hold it, else above it.
      const std::string label = std::to_string(c);
      const bool inside = kBottom - y > 6.0 * label.size() + 8;
      if (c > 0)
        svg += std::string("<text class=\"") + (inside ? "count-in" : "count") +
               "\" transform=\"translate(" + num(x + bar_width / 2 + 3) + "," +
               num(inside ? y + 4 : y - 3) + ") rotate(-90)\"" +
               (inside ? " text-anchor=\"end\"" : "") + ">" + label + "</text>";
      svg += "\n";
    }
    svg += "<text class=\"bin\" transform=\"translate(" + num(x0 + bin_width * 0.4) + "," +
           num(kBottom + 10) + ") rotate(-40)\" text-anchor=\"end\">" +
           html_escape(h.bin_labels[b]) + "</text>\n";
  }
  svg += "<line class=\"axis\" x1=\"" + num(kLeft) + "\" x2=\"" + num(kRight) + "\" y1=\"" +
         num(kBottom) + "\" y2=\"" + num(kBottom) + "\"/>\n";
  svg += "<text class=\"axis-label\" x=\"" + num((kLeft + kRight) / 2) + "\" y=\"" +
         num(kHeight - 6) + "\" text-anchor=\"middle\">" + html_escape(h.x_label) + "</text>\n";
  // Legend for several series, on the line under the title.
  if (h.series.size() > 1) {
    double x = kLeft;
    for (const Histogram::Series& ser : h.series) {
      svg += "<rect class=\"" + ser.css_class + "\" x=\"" + num(x) +
             "\" y=\"25\" width=\"10\" height=\"10\"/>"
             "<text class=\"tick\" x=\"" +
             num(x + 14) + "\" y=\"34\">" + html_escape(ser.name) + "</text>\n";
      x += 14 + 6.0 * ser.name.size() + 20;
    }
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace tetreport
