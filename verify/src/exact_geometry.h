// Exact geometric questions answered by CGAL, behind a CGAL-free interface.
//
// Points are passed as pointers to 3 doubles. Predicates use
// Exact_predicates_inexact_constructions_kernel (filtered, exact sign); measures (volumes,
// radii, lengths) are compared in exact rationals (CGAL::Gmpq) after an interval filter that
// settles the clear cases. Implemented in cgal_predicates.cpp and cgal_measures.cpp.
#pragma once

#include <array>
#include <vector>

namespace tetverify::exact {

// Sign of det(b-a, c-a, d-a): +1 when d is on the positive side of plane (a, b, c).
int orient3d(const double* a, const double* b, const double* c, const double* d);
// For a positive tet (a, b, c, d): +1 when e is strictly inside its circumsphere, 0 on it,
// -1 outside.
int insphere(const double* a, const double* b, const double* c, const double* d, const double* e);

// Exactly collinear (also true when two of the points coincide).
bool collinear(const double* a, const double* b, const double* c);
// a, b, c collinear and b strictly between a and c.
bool strictly_between(const double* a, const double* b, const double* c);

// A triangle with a signed multiplicity; its cone to the origin has volume det(p, q, r) / 6.
struct WeightedTriangle {
  std::array<double, 9> xyz;  // p, q, r
  int weight = 1;
};
// Sign of (sum over `a` of weight * cone volume) - (same over `b`), computed exactly; the
// doubles receive rounded values of both sums for messages.
// `difference`, when given, receives (sum a - sum b) rounded once from the exact value (two
// rounded sums would cancel to noise when they nearly agree).
int compare_cone_volumes(const std::vector<WeightedTriangle>& a,
                         const std::vector<WeightedTriangle>& b, double* volume_a,
                         double* volume_b, double* difference = nullptr);

// Exactly: is p within `bound` of the plane through a, b, c (not collinear)? Compared squared
// and without division (det^2 <= bound^2 |n|^2); `distance` receives the rounded distance.
bool plane_distance_at_most(const double* a, const double* b, const double* c, const double* p,
                            double bound, double* distance);
// Exactly: is p within `bound` of the line through a and b (a != b), and strictly ahead of v
// and strictly before b along it ((p - v).(b - a) > 0 and (b - p).(b - a) > 0)? One step of a
// walk along segment ab that tolerates rounded Steiner points; `distance` receives the rounded
// distance of p from the line.
bool segment_step_within(const double* a, const double* b, const double* v, const double* p,
                         double bound, double* distance);

// Exactly: is circumradius(a, b, c, d) <= q * (shortest edge)? The tet must be non-flat.
// `ratio` receives a rounded radius-edge ratio for messages.
bool radius_edge_at_most(const double* a, const double* b, const double* c, const double* d,
                         double q, double* ratio);
// Exactly: is |volume(a, b, c, d)| <= bound? `volume` receives the rounded volume.
bool volume_at_most(const double* a, const double* b, const double* c, const double* d,
                    double bound, double* volume);

// Exactly: does the closed positive tet (a, b, c, d) contain the centroid of triangle (p, q, r)?
bool tet_contains_centroid(const double* a, const double* b, const double* c, const double* d,
                           const double* p, const double* q, const double* r);

// Exactly: is area(a, b, c) <= bound? `area` receives the rounded area.
bool area_at_most(const double* a, const double* b, const double* c, double bound, double* area);
// Exactly: is |b - a| <= bound? `length` receives the rounded length.
bool length_at_most(const double* a, const double* b, double bound, double* length);

}  // namespace tetverify::exact
