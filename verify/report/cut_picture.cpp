#include "cut_picture.h"

#include <algorithm>
#include <cmath>

#include "html_escape.h"
#include "number_text.h"

namespace tetreport {
namespace {

// The picture spans at most kExtent units on its longer side: integer coordinates then
// resolve 1/4000 of the mesh, finer than any screen, in 4 digits each.
constexpr double kExtent = 4000;
constexpr double kMargin = 20;
constexpr std::size_t kMaxRings = 200;
// Worst-shaped sections beyond this many share one path with no tooltips (a tooltip costs
// ~150 bytes; a million-tet mesh has a few hundred worst sections on a plane).
constexpr std::size_t kMaxWorstTooltips = 2000;

struct Frame {
  double u0, v1, scale;
  long x(double u) const { return std::lround(kMargin + (u - u0) * scale); }
  long y(double v) const { return std::lround(kMargin + (v1 - v) * scale); }
};

std::string points_of(const CutPolygon& p, const Frame& f, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < p.corners.size(); ++i) {
    if (i) s += sep;
    s += std::to_string(f.x(p.corners[i][0])) + "," + std::to_string(f.y(p.corners[i][1]));
  }
  return s;
}

// All corners in one picture unit: too small to see among ordinary tets.
bool is_dot(const CutPolygon& p, const Frame& f) {
  for (const auto& c : p.corners)
    if (f.x(c[0]) != f.x(p.corners[0][0]) || f.y(c[1]) != f.y(p.corners[0][1])) return false;
  return true;
}

std::string tooltip(const CutPictureInput& in, std::size_t t, const char* what) {
  const TetMeasures& m = *in.measures;
  return html_escape("tet " + std::to_string(t + in.mesh->first_number) + " (" + what +
                     "): radius-edge " + short_number(m.radius_edge[t]) + ", dihedral " +
                     short_number(m.min_dihedral[t]) + "-" + short_number(m.max_dihedral[t]) +
                     " deg, volume " + short_number(m.volume[t]));
}

}  // namespace

CutPicture draw_cut(const CutPictureInput& in) {
  CutPicture out;
  const std::vector<CutPolygon> polys = cut_mesh(*in.mesh, in.plane);
  out.crossing = polys.size();
  out.on_plane.assign(in.mesh->num_tets(), 0);
  for (const CutPolygon& p : polys) out.on_plane[p.tet] = 1;
  const std::array<int, 2> uv = plane_axes(in.plane.axis);
  const double du = in.hi[uv[0]] - in.lo[uv[0]], dv = in.hi[uv[1]] - in.lo[uv[1]];
  const double span = std::max(du, dv);
  Frame f{in.lo[uv[0]], in.hi[uv[1]], span > 0 ? kExtent / span : 1.0};
  const long width = std::lround(2 * kMargin + du * f.scale);
  const long height = std::lround(2 * kMargin + dv * f.scale);

  std::vector<const CutPolygon*> culprits, worst, ordinary;
  for (const CutPolygon& p : polys) {
    if ((*in.culprit)[p.tet])
      culprits.push_back(&p);
    else if ((*in.worst)[p.tet])
      worst.push_back(&p);
    else if (is_dot(p, f))
      ++out.too_small;
    else
      ordinary.push_back(&p);
  }
  // Culprits and worst tets first, each capped at half the budget (the very worst kept);
  // the rest is sampled.
  const std::size_t half = in.max_polygons / 2;
  culprits.resize(std::min(culprits.size(), half));
  const std::vector<double>& ratio = in.measures->radius_edge;
  std::stable_sort(worst.begin(), worst.end(), [&](const CutPolygon* a, const CutPolygon* b) {
    return ratio[a->tet] > ratio[b->tet];
  });
  worst.resize(std::min(worst.size(), half));
  const std::size_t room = in.max_polygons - culprits.size() - worst.size();
  out.others = ordinary.size();
  out.others_drawn = std::min(ordinary.size(), room);

  std::string& svg = out.svg;
  svg = "<svg class=\"cut\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) +
        "\" role=\"img\"><title>cut " + std::string(1, static_cast<char>('x' + in.plane.axis)) +
        " = " + html_escape(exact_number(in.plane.position)) + "</title>\n";
  svg += "<rect class=\"frame\" x=\"" + std::to_string(std::lround(kMargin)) + "\" y=\"" +
         std::to_string(std::lround(kMargin)) + "\" width=\"" +
         std::to_string(std::lround(du * f.scale)) + "\" height=\"" +
         std::to_string(std::lround(dv * f.scale)) + "\"/>\n";
  svg += "<path class=\"cut-other\" d=\"";
  // Sample j of k draws ordinary section floor(j * n / k): evenly spread over tet order.
  for (std::size_t j = 0; j < out.others_drawn; ++j) {
    const std::size_t i = static_cast<std::size_t>(static_cast<unsigned long long>(j) *
                                                   ordinary.size() / out.others_drawn);
    svg += "M" + points_of(*ordinary[i], f, "L") + "Z";
    ++out.drawn;
  }
  svg += "\"/>\n<path class=\"cut-worst-rest\" d=\"";
  for (std::size_t i = kMaxWorstTooltips; i < worst.size(); ++i) {
    svg += "M" + points_of(*worst[i], f, "L") + "Z";
    ++out.drawn;
  }
  svg += "\"/>\n";
  out.worst_drawn = worst.size();
  if (worst.size() > kMaxWorstTooltips) worst.resize(kMaxWorstTooltips);
  auto group = [&](const std::vector<const CutPolygon*>& list, const char* cls, const char* what) {
    svg += std::string("<g class=\"") + cls + "\">\n";
    for (const CutPolygon* p : list)
      svg += "<polygon data-tet=\"" + std::to_string(p->tet + in.mesh->first_number) +
             "\" points=\"" + points_of(*p, f, " ") + "\"><title>" + tooltip(in, p->tet, what) +
             "</title></polygon>\n";
    svg += "</g>\n";
    out.drawn += list.size();
  };
  group(worst, "cut-worst", "worst shape");
  group(culprits, "cut-culprit", "failed check");
  // A ring around each culprit, so a section a few pixels wide is still found at a glance.
  svg += "<g class=\"ring\">";
  for (std::size_t i = 0; i < culprits.size() && i < kMaxRings; ++i) {
    double cu = 0, cv = 0;
    for (const auto& c : culprits[i]->corners) cu += c[0], cv += c[1];
    const double k = 1.0 / culprits[i]->corners.size();
    svg += "<circle cx=\"" + std::to_string(f.x(cu * k)) + "\" cy=\"" +
           std::to_string(f.y(cv * k)) + "\" r=\"" + std::to_string(std::lround(kExtent / 80)) +
           "\"/>";
  }
  svg += "</g>\n";
  out.culprits_drawn = culprits.size();
  svg += "</svg>\n";
  return out;
}

}  // namespace tetreport
