// 3-vectors over any number type (double, CGAL::Interval_nt, CGAL::Gmpq), for the exact
// measures of cgal_measures.cpp and cgal_distances.cpp: differences of input doubles, cross and
// dot products. Header-only and CGAL-free itself; the includer brings the number types.
#pragma once

namespace tetverify::exact {

template <class NT>
struct Vec {
  NT x, y, z;
};
template <class NT>
Vec<NT> sub(const double* p, const double* q) {
  return {NT(p[0]) - NT(q[0]), NT(p[1]) - NT(q[1]), NT(p[2]) - NT(q[2])};
}
template <class NT>
Vec<NT> cross(const Vec<NT>& a, const Vec<NT>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class NT>
NT dot(const Vec<NT>& a, const Vec<NT>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace tetverify::exact
