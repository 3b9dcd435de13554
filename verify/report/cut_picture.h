// The cut through the mesh as inline SVG: every tet crossing the plane drawn as its section
// polygon; culprit tets (failed checks) red, the worst-shaped ones orange, the rest grey.
//
// Size: ordinary sections go into one <path> of integer coordinates, and at most
// `max_polygons` sections are drawn in all; beyond that culprits and worst tets are kept and
// the other tets are sampled evenly over tet order (which follows space in meshes from
// tetmesh and tetgen, so the sample is spread over the picture).
// Culprit and worst sections are separate <polygon data-tet="ID"> elements with a tooltip
// (the 2000 worst of the worst; any more share one path).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mesh_cut.h"
#include "tet_measures.h"

namespace tetreport {

struct CutPictureInput {
  const tetmesh::MeshData* mesh = nullptr;
  CutPlane plane;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // the box the picture frames
  const std::vector<char>* culprit = nullptr;   // per tet
  const std::vector<char>* worst = nullptr;     // per tet
  const TetMeasures* measures = nullptr;
  std::size_t max_polygons = 40000;
};

struct CutPicture {
  std::string svg;
  std::size_t crossing = 0;  // tets crossing the plane
  std::size_t drawn = 0;     // sections drawn
  std::size_t culprits_drawn = 0, worst_drawn = 0;
  std::size_t others = 0;        // ordinary sections (neither culprit nor worst, not too small)
  std::size_t others_drawn = 0;  // of which drawn: all, or an even sample within the budget
  std::size_t too_small = 0;     // ordinary sections under one picture unit, left out
  std::vector<char> on_plane;    // per tet: crosses the plane
};

CutPicture draw_cut(const CutPictureInput& in);

}  // namespace tetreport
