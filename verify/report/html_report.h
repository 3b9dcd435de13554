// tetcheck --html: one self-contained HTML page (inline CSS, inline SVG, one small inline
// script; nothing fetched) with the verdict, a row per check with its first culprits,
// histograms of tet quality and a planar cut through the mesh with the culprits in red.
// See docs/tetcheck-report.md for what the page shows and how to read the cut.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mesh_cut.h"
#include "tetmesh/mesh_data.h"
#include "tetverify/check_result.h"

namespace tetreport {

struct ReportInput {
  const tetmesh::MeshData* mesh = nullptr;  // as checked (0-based)
  const std::vector<tetverify::CheckResult>* results = nullptr;
  std::string mesh_name;           // MESHBASE as given
  std::vector<std::string> files;  // the files that were read
  std::string input;               // what the mesh was checked against, in words
  std::string command_line;
  double read_seconds = 0, check_seconds = 0;
  bool cut_axis_given = false, cut_position_given = false;  // tetcheck --cut
  CutPlane cut;
  std::size_t max_polygons = 40000;  // sections drawn at most (see cut_picture.h)
  double worst_fraction = 0.01;      // share of tets highlighted as worst-shaped
};

// The whole page. Every string that comes from files or the command line is HTML-escaped.
std::string html_report(const ReportInput& in);

}  // namespace tetreport
