// A middle stage between the floating-point filter and the exact evaluation, for incircle and
// insphere (in the spirit of Shewchuk 1997, section 4.3, and of compensated evaluation, Ogita,
// Rump and Oishi 2005; our own derivation and code, bounds proven in adaptive.cpp).
//
// The filter's expression tree is evaluated once more, each node carrying beside its rounded
// value a floating-point estimate of what that value misses: the coordinate differences their
// exact tails (two_diff), every sum and product its exact rounding error (two_sum, fma) plus
// the first-order propagation of its operands' estimates. Head plus estimate misses the exact
// determinant by at most c u^2 P (P the permanent, u = 2^-53), instead of the filter's 16 u P,
// at a few times the filter's cost; the expansion arithmetic runs only when the determinant is
// that close to 0 (in particular when it is exactly 0).
#pragma once

namespace tetmesh::predicates {

// `permanent`: the filter's permanent of the same points (the sum of the magnitudes of the
// determinant's monomials, evaluated in floating point over the rounded differences; any value
// at least that large keeps the answer exact). Returns true and sets `value`, whose sign is the
// exact determinant's (its magnitude only approximates it), when the stage decides; false
// (value untouched) when the caller must evaluate exactly: the determinant is within the
// bound of 0, or a coordinate lies outside [2^-100, 2^190) in magnitude (and is not 0), where
// the bounds are not proven.
bool incircle_compensated(const double* a, const double* b, const double* c, const double* d,
                          double permanent, double& value);
bool insphere_compensated(const double* a, const double* b, const double* c, const double* d,
                          const double* e, double permanent, double& value);

}  // namespace tetmesh::predicates
