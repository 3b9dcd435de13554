// Triangulating one simple polygon by ear clipping, in a coordinate projection: the fallback
// for facets that are planar only within -T (each triangle is then exactly planar).
#pragma once

#include <array>
#include <vector>

namespace tetmesh::plc {

// Triangles (vertex ids) covering the polygon (distinct corners, simple in the projection that
// drops axis). Exact orient2d; an ear is a convex corner whose triangle holds no other corner,
// not even on its boundary, so every triangle has positive projected area. O(n^2) per ear
// scan, meant for the few small polygons that need it. Empty when no ear is found (the
// polygon was not simple).
std::vector<std::array<int, 3>> ear_clip(const std::vector<double>& points,
                                         const std::vector<int>& polygon, int axis);

}  // namespace tetmesh::plc
