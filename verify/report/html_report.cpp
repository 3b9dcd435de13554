#include "html_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "checks_table.h"
#include "culprit_tets.h"
#include "cut_picture.h"
#include "html_escape.h"
#include "number_text.h"
#include "quality_charts.h"
#include "report_assets.h"
#include "svg_histogram.h"
#include "tet_measures.h"

namespace tetreport {
namespace {

// Worst tets listed in the quality table.
constexpr std::size_t kWorstListed = 10;

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

char axis_name(int axis) { return static_cast<char>('x' + axis); }

std::string verdict_section(const ReportInput& in, bool passed) {
  const std::vector<tetverify::CheckResult>& results = *in.results;
  std::size_t pass = 0, fail = 0, skip = 0, failures = 0;
  for (const tetverify::CheckResult& r : results) {
    if (!r.applicable)
      ++skip;
    else if (r.passed)
      ++pass;
    else
      ++fail;
    failures += r.failures;
  }
  const tetmesh::MeshData& m = *in.mesh;
  std::string files;
  for (const std::string& f : in.files)
    files += (files.empty() ? "" : ", ") + ("<code>" + html_escape(f) + "</code>");
  std::string s = std::string("<header class=\"verdict ") + (passed ? "pass" : "fail") + "\"><h1>" +
                  (passed ? "PASS" : "FAIL") + "</h1><table class=\"facts\">\n";
  s += "<tr><td>mesh</td><td><code>" + html_escape(in.mesh_name) +
       "</code>: " + std::to_string(m.num_points()) + " points, " + std::to_string(m.num_tets()) +
       " tets" +
       (m.num_trifaces() ? ", " + std::to_string(m.num_trifaces()) + " listed faces" : "") +
       ", numbered from " + std::to_string(m.first_number) + "</td></tr>\n";
  s += "<tr><td>files read</td><td>" + files + "</td></tr>\n";
  s += "<tr><td>checked against</td><td>" + html_escape(in.input) + "</td></tr>\n";
  s += "<tr><td>checks</td><td>" + std::to_string(results.size()) +
       " run: " + std::to_string(pass) + " passed, " + std::to_string(fail) + " failed, " +
       std::to_string(skip) + " not applicable; " + std::to_string(failures) +
       " offending items</td></tr>\n";
  s += "<tr><td>time</td><td>reading " + fixed_number(in.read_seconds, 3) + " s, checks " +
       fixed_number(in.check_seconds, 3) + " s; page written " + utc_now() + "</td></tr>\n";
  s += "<tr><td>command</td><td><code>" + html_escape(in.command_line) + "</code></td></tr>\n";
  return s + "</table></header>\n";
}

std::string cut_section(const ReportInput& in, const TetMeasures& m, const Culprits& culprits,
                        const WorstTets& worst) {
  const tetmesh::MeshData& mesh = *in.mesh;
  std::string s = "<h2 id=\"cut\">Cut through the mesh</h2>\n";
  double lo[3], hi[3];
  if (!used_bounding_box(mesh, lo, hi))
    return s + "<p>No tet has existing corners: nothing to draw.</p>\n";

  // The plane: --cut, else through the first culprit (so it shows) or the box centre.
  const double* culprit_corners[4] = {nullptr, nullptr, nullptr, nullptr};
  if (culprits.first >= 0)
    for (int k = 0; k < 4; ++k)
      culprit_corners[k] =
          &mesh.points[3 * static_cast<std::size_t>(
                               mesh.tets[culprits.first * mesh.corners_per_tet + k])];
  const double* const* through = culprits.first >= 0 ? culprit_corners : nullptr;
  CutPlane plane = choose_cut(lo, hi, through);
  std::string why;
  if (in.cut_axis_given) {
    plane.axis = in.cut.axis;
    plane.position = 0.5 * (lo[plane.axis] + hi[plane.axis]);
    if (through)
      plane.position = 0.25 * (through[0][plane.axis] + through[1][plane.axis] +
                               through[2][plane.axis] + through[3][plane.axis]);
    if (in.cut_position_given) plane.position = in.cut.position;
  }
  if (in.cut_position_given)
    why = "as asked (--cut)";
  else if (culprits.first >= 0)
    why = "through the centroid of tet " + std::to_string(culprits.first + mesh.first_number) +
          ", the first culprit of the failed checks";
  else
    why = "through the centre of the mesh's bounding box";
  if (!in.cut_axis_given)
    why += through ? ", normal to the box's thinnest side along which that tet has some extent"
                   : ", normal to the box's thinnest side";

  CutPictureInput pic_in;
  pic_in.mesh = &mesh;
  pic_in.plane = plane;
  std::copy(lo, lo + 3, pic_in.lo);
  std::copy(hi, hi + 3, pic_in.hi);
  pic_in.culprit = &culprits.is_culprit;
  pic_in.worst = &worst.is_worst;
  pic_in.measures = &m;
  pic_in.max_polygons = in.max_polygons;
  const CutPicture pic = draw_cut(pic_in);

  const std::array<int, 2> uv = plane_axes(plane.axis);
  s += "<p>The plane <b>" + std::string(1, axis_name(plane.axis)) + " = " +
       exact_number(plane.position) + "</b> (" + html_escape(why) +
       "). Each tet crossing it is drawn as "
       "the polygon where it meets the plane: horizontal <b>" +
       std::string(1, axis_name(uv[0])) + "</b> from " + short_number(lo[uv[0]]) + " to " +
       short_number(hi[uv[0]]) + ", vertical <b>" + std::string(1, axis_name(uv[1])) +
       "</b> from " + short_number(lo[uv[1]]) + " (bottom) to " + short_number(hi[uv[1]]) +
       "; the dashed frame is the mesh's bounding box. Hover a coloured "
       "section for its tet id and shape.</p>\n";
  s += "<p class=\"legend\"><span class=\"swatch sw-culprit\"></span>culprit of a failed check "
       "(ringed)<span class=\"swatch sw-worst\"></span>worst-shaped " +
       fixed_number(100 * in.worst_fraction, 0) + "% (radius-edge ratio &ge; " +
       short_number(worst.threshold) + ")<span class=\"swatch sw-other\"></span>other tets</p>\n";
  s += "<p>" + std::to_string(pic.crossing) + " tets cross the plane; drawn " +
       std::to_string(pic.drawn) + ": " + std::to_string(pic.culprits_drawn) + " culprits, " +
       std::to_string(pic.worst_drawn) + " worst-shaped";
  if (pic.others_drawn < pic.others)
    s += ", and an even sample of " + std::to_string(pic.others_drawn) + " of the " +
         std::to_string(pic.others) + " others (at most " + std::to_string(in.max_polygons) +
         " sections are drawn, to keep the page small)";
  else
    s += ", and all others";
  if (pic.too_small)
    s += "; " + std::to_string(pic.too_small) +
         " sections smaller than the picture's resolution are left out";
  s += ".</p>\n";

  // Culprits off the plane: say where to cut to see them.
  std::string off;
  std::size_t off_count = 0;
  for (std::size_t t = 0; t < mesh.num_tets(); ++t) {
    if (!culprits.is_culprit[t] || pic.on_plane[t]) continue;
    if (++off_count > 5) continue;
    double c = 0;
    for (int k = 0; k < 4; ++k)
      c +=
          0.25 * mesh.points[3 * static_cast<std::size_t>(mesh.tets[t * mesh.corners_per_tet + k]) +
                             plane.axis];
    off += (off.empty() ? "" : ", ") + std::string("tet ") + std::to_string(t + mesh.first_number) +
           " (<code>--cut " + axis_name(plane.axis) + "=" + exact_number(c) + "</code>)";
  }
  if (off_count)
    s += "<p>" + std::to_string(off_count) + " culprit tets do not cross this plane: " + off +
         (off_count > 5 ? ", ..." : "") + ".</p>\n";
  s += "<p id=\"focus-note\"></p>\n";
  return s + pic.svg;
}

std::string stat_row(const char* name, const std::vector<double>& v,
                     const std::vector<char>& usable) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t t = 0; t < v.size(); ++t)
    if (usable[t] && !std::isnan(v[t])) lo = std::min(lo, v[t]), hi = std::max(hi, v[t]);
  return std::string("<tr><th>") + name + "</th><td>" + short_number(lo) + "</td><td>" +
         short_number(hi) + "</td></tr>\n";
}

std::string quality_section(const ReportInput& in, const TetMeasures& m, const WorstTets& worst) {
  const tetmesh::MeshData& mesh = *in.mesh;
  std::size_t measured = 0;
  for (char u : m.usable) measured += u;
  std::string s = "<h2 id=\"quality\">Tet quality</h2>\n<p>" + std::to_string(measured) +
                  " tets measured in floating point (descriptive only; the checks above are the "
                  "exact ones)";
  if (measured < mesh.num_tets())
    s += "; " + std::to_string(mesh.num_tets() - measured) +
         " tets with corners that are not points left out";
  s += ".</p>\n<div class=\"figure\"><table "
       "class=\"small\"><tr><th></th><th>smallest</th><th>largest</th></tr>\n";
  s += stat_row("radius-edge ratio", m.radius_edge, m.usable);
  s += stat_row("smallest dihedral (deg)", m.min_dihedral, m.usable);
  s += stat_row("largest dihedral (deg)", m.max_dihedral, m.usable);
  s += stat_row("signed volume", m.volume, m.usable);
  s += "</table>\n<table class=\"small\"><tr><th>worst tets</th><th>radius-edge</th><th>dihedral "
       "(deg)</th>"
       "<th>volume</th><th>corners</th></tr>\n";
  for (std::size_t i = 0; i < worst.order.size() && i < kWorstListed; ++i) {
    const std::size_t t = worst.order[i];
    const std::string id = std::to_string(t + mesh.first_number);
    std::string corners;
    for (int k = 0; k < 4; ++k)
      corners += (k ? " " : "") +
                 std::to_string(mesh.tets[t * mesh.corners_per_tet + k] + mesh.first_number);
    s += "<tr><td><a class=\"tet\" href=\"#cut\" data-tet=\"" + id + "\">tet " + id +
         "</a></td><td>" + short_number(m.radius_edge[t]) + "</td><td>" +
         short_number(m.min_dihedral[t]) + " - " + short_number(m.max_dihedral[t]) + "</td><td>" +
         short_number(m.volume[t]) + "</td><td class=\"mono\">" + corners + "</td></tr>\n";
  }
  s += "</table></div>\n<div class=\"charts\">\n";
  s += svg_histogram(radius_edge_histogram(m));
  s += svg_histogram(dihedral_histogram(m));
  s += svg_histogram(volume_histogram(m));
  return s + "</div>\n";
}

}  // namespace

std::string html_report(const ReportInput& in) {
  const tetmesh::MeshData& mesh = *in.mesh;
  const bool passed = tetverify::all_passed(*in.results);
  const TetMeasures measures = measure_tets(mesh);
  const Culprits culprits = culprit_tets(mesh, *in.results);
  const WorstTets worst = worst_tets(measures, in.worst_fraction);

  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>tetcheck " +
      std::string(passed ? "PASS" : "FAIL") + ": " + html_escape(in.mesh_name) +
      "</title>\n<style>" + kReportStyle + "</style>\n</head>\n<body>\n";
  page += verdict_section(in, passed);
  page += "<h2 id=\"checks\">Checks</h2>\n<p>Ids are in the files' numbering (from " +
          std::to_string(mesh.first_number) +
          "); click a tet id to find it in the cut. "
          "docs/verification.md says what each check proves.</p>\n";
  page += checks_table(*in.results, mesh.first_number);
  page += cut_section(in, measures, culprits, worst);
  page += quality_section(in, measures, worst);
  page += "<p class=\"muted\">Written by tetcheck (tetmesh " TETMESH_VERSION ").</p>\n<script>";
  page += kReportScript;
  page += "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace tetreport
