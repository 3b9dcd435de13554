#include "plc/triangle_intersection.h"

#include <algorithm>

#include "plc/projection.h"
#include "predicates/predicates.h"

namespace tetmesh::plc {
namespace {

using predicates::orient2d;
using predicates::orient3d;

int sign(double x) { return (x > 0) - (x < 0); }

// Index of id in ids[3], or -1.
int position_of(int id, const int ids[3]) {
  for (int i = 0; i < 3; ++i)
    if (ids[i] == id) return i;
  return -1;
}

bool in_closed_triangle(const Point2& x, const Point2 t[3]) {
  int s0 = sign(orient2d(t[0].data(), t[1].data(), x.data()));
  int s1 = sign(orient2d(t[1].data(), t[2].data(), x.data()));
  int s2 = sign(orient2d(t[2].data(), t[0].data(), x.data()));
  bool positive = s0 > 0 || s1 > 0 || s2 > 0;
  bool negative = s0 < 0 || s1 < 0 || s2 < 0;
  return !(positive && negative);
}

// Closed segments pr and qs meet (collinear overlaps included).
bool segments_meet(const Point2& p, const Point2& r, const Point2& q, const Point2& s) {
  int o1 = sign(orient2d(p.data(), r.data(), q.data()));
  int o2 = sign(orient2d(p.data(), r.data(), s.data()));
  int o3 = sign(orient2d(q.data(), s.data(), p.data()));
  int o4 = sign(orient2d(q.data(), s.data(), r.data()));
  if (o1 * o2 > 0 || o3 * o4 > 0) return false;
  if (o1 != 0 || o2 != 0 || o3 != 0 || o4 != 0) return true;
  // All four on one line: compare along an axis on which the line is not constant.
  int k = (p[0] != r[0] || q[0] != s[0] || p[0] != q[0]) ? 0 : 1;
  double lo1 = std::min(p[k], r[k]), hi1 = std::max(p[k], r[k]);
  double lo2 = std::min(q[k], s[k]), hi2 = std::max(q[k], s[k]);
  return lo1 <= hi2 && lo2 <= hi1;
}

// x lies in the closed angle of triangle t at corner i, off the corner: a segment leaving
// corner i towards x enters the triangle at once.
bool in_corner_cone(const Point2 t[3], int i, const Point2& x) {
  const Point2& apex = t[i];
  const Point2& b = t[(i + 1) % 3];
  const Point2& c = t[(i + 2) % 3];
  int side_c = sign(orient2d(apex.data(), b.data(), c.data()));
  int side_x = sign(orient2d(apex.data(), b.data(), x.data()));
  int side_b = sign(orient2d(apex.data(), c.data(), b.data()));
  int side_x2 = sign(orient2d(apex.data(), c.data(), x.data()));
  return (side_x == 0 || side_x == side_c) && (side_x2 == 0 || side_x2 == side_b);
}

// Coplanar segment pq against triangle t (all projected): do they share a point other than an
// endpoint that is one of t's corners? p_at / q_at: the corner of t the endpoint is, or -1.
bool segment_meets_triangle_2d(const Point2& p, int p_at, const Point2& q, int q_at,
                               const Point2 t[3]) {
  if (p_at >= 0 && q_at >= 0) return false;  // an edge of t
  if (p_at >= 0) return in_corner_cone(t, p_at, q);
  if (q_at >= 0) return in_corner_cone(t, q_at, p);
  if (in_closed_triangle(p, t) || in_closed_triangle(q, t)) return true;
  for (int i = 0; i < 3; ++i)
    if (segments_meet(p, q, t[i], t[(i + 1) % 3])) return true;
  return false;
}

// Interiors of coplanar projected triangles overlap iff no edge line of either separates them
// (separating axis theorem; for triangles the edge lines are the only candidates).
bool interiors_overlap_2d(const Point2 s[3], const Point2 t[3]) {
  auto separates = [](const Point2 a[3], const Point2 b[3]) {
    for (int i = 0; i < 3; ++i) {
      const Point2& u = a[i];
      const Point2& v = a[(i + 1) % 3];
      int inside = sign(orient2d(u.data(), v.data(), a[(i + 2) % 3].data()));
      bool all_outside = true;
      for (int j = 0; j < 3 && all_outside; ++j)
        all_outside = sign(orient2d(u.data(), v.data(), b[j].data())) * inside <= 0;
      if (all_outside) return true;
    }
    return false;
  };
  return !separates(s, t) && !separates(t, s);
}

// Some edge line of triangle a has all of b strictly on its outer side: the closed triangles
// are disjoint.
bool strictly_separated_2d(const Point2 a[3], const Point2 b[3]) {
  for (int i = 0; i < 3; ++i) {
    const Point2& u = a[i];
    const Point2& v = a[(i + 1) % 3];
    const int inside = sign(orient2d(u.data(), v.data(), a[(i + 2) % 3].data()));
    bool outside = true;
    for (int j = 0; j < 3 && outside; ++j)
      outside = sign(orient2d(u.data(), v.data(), b[j].data())) * inside < 0;
    if (outside) return true;
  }
  return false;
}

enum class EdgeHit { None, Touch, Pierce };

// Edge pq (ids p_id, q_id; orientations op, oq against t's plane) against triangle t.
EdgeHit edge_against_triangle(const double* p, int p_id, double op, const double* q, int q_id,
                              double oq, const double* const t[3], const int t_ids[3], int t_axis) {
  int sp = sign(op), sq = sign(oq);
  if (sp * sq > 0) return EdgeHit::None;
  int p_at = position_of(p_id, t_ids), q_at = position_of(q_id, t_ids);
  Point2 t2[3] = {drop_axis(t[0], t_axis), drop_axis(t[1], t_axis), drop_axis(t[2], t_axis)};
  if (sp == 0 && sq == 0) {
    bool hit =
        segment_meets_triangle_2d(drop_axis(p, t_axis), p_at, drop_axis(q, t_axis), q_at, t2);
    return hit ? EdgeHit::Touch : EdgeHit::None;
  }
  if (sp == 0 || sq == 0) {  // the edge meets the plane at one endpoint only
    const double* x = sp == 0 ? p : q;
    if ((sp == 0 ? p_at : q_at) >= 0) return EdgeHit::None;  // a shared corner
    return in_closed_triangle(drop_axis(x, t_axis), t2) ? EdgeHit::Touch : EdgeHit::None;
  }
  // The edge crosses the plane at an interior point; the line through p, q passes through the
  // closed triangle iff it turns the same way around its three edges.
  int s0 = sign(orient3d(p, q, t[0], t[1]));
  int s1 = sign(orient3d(p, q, t[1], t[2]));
  int s2 = sign(orient3d(p, q, t[2], t[0]));
  bool positive = s0 > 0 || s1 > 0 || s2 > 0;
  bool negative = s0 < 0 || s1 < 0 || s2 < 0;
  if (positive && negative) return EdgeHit::None;
  return (s0 != 0 && s1 != 0 && s2 != 0) ? EdgeHit::Pierce : EdgeHit::Touch;
}

}  // namespace

const char* to_string(TriangleContact contact) {
  switch (contact) {
    case TriangleContact::None:
      return "none";
    case TriangleContact::Touch:
      return "touch";
    case TriangleContact::Cross:
      return "cross";
    case TriangleContact::Overlap:
      return "overlap";
  }
  return "none";
}

// Two closed triangles that are not coplanar meet in a segment (or point) of the line where
// their planes cross; its ends lie on edges of one or the other. So they have a point outside
// their shared vertices/edge in common iff some edge of one meets the other triangle outside
// the edge's shared endpoints. For coplanar triangles the same edge tests, with containment
// counted, decide too. Only identical triangles (three shared corners) escape them.
TriangleContact triangle_contact(const double* const p[3], const int p_ids[3],
                                 const double* const q[3], const int q_ids[3]) {
  int shared = 0;
  for (int i = 0; i < 3; ++i) shared += position_of(p_ids[i], q_ids) >= 0;
  if (shared == 3) return TriangleContact::Overlap;

  double oq[3], op[3];  // q's corners against p's plane, and p's against q's
  // A shared corner is on both planes: 0 without the exact evaluation an exact zero costs.
  // When every unshared corner of one triangle is strictly on one side of the other's plane,
  // that triangle meets the plane only in the shared corners (a common vertex or edge, or
  // nothing): no contact. This also settles most neighbours on a surface at once.
  auto one_side = [](const double o[3], const int ids[3], const int other[3]) {
    int unshared = 0, above = 0, below = 0;
    for (int i = 0; i < 3; ++i) {
      if (position_of(ids[i], other) >= 0) continue;
      ++unshared;
      above += o[i] > 0;
      below += o[i] < 0;
    }
    return unshared > 0 && (above == unshared || below == unshared);
  };
  for (int i = 0; i < 3; ++i)
    oq[i] = position_of(q_ids[i], p_ids) >= 0 ? 0.0 : orient3d(p[0], p[1], p[2], q[i]);
  if (one_side(oq, q_ids, p_ids)) return TriangleContact::None;
  for (int i = 0; i < 3; ++i)
    op[i] = position_of(p_ids[i], q_ids) >= 0 ? 0.0 : orient3d(q[0], q[1], q[2], p[i]);
  if (one_side(op, p_ids, q_ids)) return TriangleContact::None;

  int p_axis = projection_axis(p[0], p[1], p[2]);
  int q_axis = projection_axis(q[0], q[1], q[2]);
  if (p_axis < 0 || q_axis < 0) return TriangleContact::None;  // degenerate: precondition
  bool coplanar = oq[0] == 0 && oq[1] == 0 && oq[2] == 0;
  if (coplanar && shared == 0) {
    // Coplanar neighbours on a flat face whose boxes overlap are mostly apart: an edge line of
    // one with the other strictly outside proves it in a few orient2d calls.
    Point2 s[3], t[3];
    for (int i = 0; i < 3; ++i) {
      s[i] = drop_axis(p[i], p_axis);
      t[i] = drop_axis(q[i], p_axis);
    }
    if (strictly_separated_2d(s, t) || strictly_separated_2d(t, s)) return TriangleContact::None;
  }

  EdgeHit worst = EdgeHit::None;
  auto consider = [&worst](EdgeHit hit) {
    if (hit == EdgeHit::Pierce || (hit == EdgeHit::Touch && worst == EdgeHit::None)) worst = hit;
  };
  for (int i = 0; i < 3 && worst != EdgeHit::Pierce; ++i) {
    int j = (i + 1) % 3;
    consider(edge_against_triangle(p[i], p_ids[i], op[i], p[j], p_ids[j], op[j], q, q_ids, q_axis));
    consider(edge_against_triangle(q[i], q_ids[i], oq[i], q[j], q_ids[j], oq[j], p, p_ids, p_axis));
  }
  if (worst == EdgeHit::None) return TriangleContact::None;
  if (coplanar) {
    Point2 s[3], t[3];
    for (int i = 0; i < 3; ++i) {
      s[i] = drop_axis(p[i], p_axis);
      t[i] = drop_axis(q[i], p_axis);
    }
    return interiors_overlap_2d(s, t) ? TriangleContact::Overlap : TriangleContact::Touch;
  }
  return worst == EdgeHit::Pierce ? TriangleContact::Cross : TriangleContact::Touch;
}

}  // namespace tetmesh::plc
