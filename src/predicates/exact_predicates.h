// The exact stages of the predicates: the determinant evaluated exactly (see
// exact_evaluation.h), returned as a double with the exact sign. Called by the filtered
// predicates when the filter cannot decide; exposed for tests.
#pragma once

namespace tetmesh::predicates {

double orient2d_exact(const double* a, const double* b, const double* c);
double orient3d_exact(const double* a, const double* b, const double* c, const double* d);
double incircle_exact(const double* a, const double* b, const double* c, const double* d);
double insphere_exact(const double* a, const double* b, const double* c, const double* d,
                      const double* e);

// The general exact evaluation alone (any finite input). The exact stages above first try the
// stack-buffer path of exact_unscaled.h, which returns the same double; tests compare the two.
double orient2d_exact_general(const double* a, const double* b, const double* c);
double orient3d_exact_general(const double* a, const double* b, const double* c, const double* d);
double incircle_exact_general(const double* a, const double* b, const double* c, const double* d);
double insphere_exact_general(const double* a, const double* b, const double* c, const double* d,
                              const double* e);

}  // namespace tetmesh::predicates
