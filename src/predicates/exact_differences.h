// A short exact stage for the common degenerate case: every coordinate difference the formula
// takes is exact in doubles (its two_diff tail is zero; always so for coordinates within a
// factor of two of each other, Sterbenz) and the coordinates need no scaling (exact_evaluation.h).
//
// Then each formula of determinants.h, run on Expansion, only ever multiplies an expansion by
// a one-component one, and calls the kernels of expansion.h in a fixed order on expansions of
// known largest size. These functions make the same kernel calls in the same order on stack
// buffers (no Expansion objects, no heap), so they return the very double the general exact
// evaluation returns, in a tenth of its instructions; the unit test compares the two bit for
// bit. Each returns false, and leaves `value` alone, when its case does not apply.
#pragma once

namespace tetmesh::predicates {

bool orient2d_exact_differences(const double* a, const double* b, const double* c, double& value);
bool orient3d_exact_differences(const double* a, const double* b, const double* c, const double* d,
                                double& value);
bool incircle_exact_differences(const double* a, const double* b, const double* c, const double* d,
                                double& value);

}  // namespace tetmesh::predicates
