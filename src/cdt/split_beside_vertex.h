// Where to split a subsegment when its split point rounds onto a vertex.
//
// A vertex v (typically a loose input point) may lie within rounding distance of a segment
// without being on it. Splitting near v then either lands on v or, worse, builds a chain of
// rounded split points on a line through v (the doubles near the segment lie on a few grid
// lines): once v lies exactly inside a subsegment, no split along that subsegment can make it
// an edge. A split point beside v, just off the subsegment's line (on the far side of the
// segment from v where the grid allows), leaves v off both new subsegments, and the mesh can
// have them as edges (the empty spheres through them pass beside v).
#pragma once

#include <array>
#include <vector>

namespace tetmesh::cdt {

using Point3 = std::array<double, 3>;

// Candidates for splitting subsegment p-q of the segment a-b when its split point rounded
// onto the vertex at v: the rounded reflection of v across the line a-b, then v's neighbours
// in the grid of doubles (each coordinate moved by at most one ulp), nearest to that
// reflection first. Left out: v, p, q, points whose projection onto p-q falls outside it, and points c
// for which v lies exactly inside p-c or c-q.
std::vector<Point3> split_points_beside(const double* v, const double* a, const double* b,
                                        const double* p, const double* q);

}  // namespace tetmesh::cdt
