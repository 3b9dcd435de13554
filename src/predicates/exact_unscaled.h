// The exact stages on stack buffers, for the usual case: coordinates that need no scaling
// (exact_evaluation.h; every coordinate within the expansion window).
//
// The general evaluation builds the determinant of determinants.h from Expansion objects (a
// heap fallback, copies, a temporary per operation). These functions run the same formula
// through the same kernels of expansion.h (two_diff for the differences, expansion_scale and
// expansion_sum exactly as Expansion's operators call them, in the same order and with the
// same operands) on fixed-size buffers. So they return the very double the general
// evaluation returns, in a fraction of its instructions; the unit test compares the two bit
// for bit. insphere uses fixed buffers when its coordinate differences are exact in doubles
// (always so for coordinates within a factor of two of each other, Sterbenz); with two-part
// differences (Steiner points, cospherical surface points) fixed buffers would need hundreds of
// kilobytes, so it runs the same kernels on expansions sized at run time in a per-thread arena.
// Each returns false, and leaves `value` alone, when its case does not apply.
#pragma once

namespace tetmesh::predicates {

bool orient2d_exact_unscaled(const double* a, const double* b, const double* c, double& value);
bool orient3d_exact_unscaled(const double* a, const double* b, const double* c, const double* d,
                             double& value);
bool incircle_exact_unscaled(const double* a, const double* b, const double* c, const double* d,
                             double& value);
bool insphere_exact_unscaled(const double* a, const double* b, const double* c, const double* d,
                             const double* e, double& value);

}  // namespace tetmesh::predicates
