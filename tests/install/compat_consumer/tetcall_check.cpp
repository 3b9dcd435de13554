// Runs the manual's tetcall (tetcall.cxx with main renamed tetcall_main) in the current
// directory against the installed tetmesh::compat and checks what it did: the PLC files it
// saves read back as the bar; its "pq1.414a0.1" call either meshes (once refinement lands) or
// is refused as not implemented, naming -q, writing no mesh; and the same PLC meshed with "pQ"
// through tetgenio fills the bar's volume with its two marked end facets. Exits 1 on a failure.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "tetgen.h"
#include "tetmesh/error.h"

int tetcall_main(int argc, char* argv[]);

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "tetcall_check: FAILED: %s\n", what.c_str());
    ++failures;
  }
}

bool exists(const char* path) { return static_cast<bool>(std::ifstream(path)); }

double volume(const tetgenio& m) {
  double total = 0;
  for (int t = 0; t < m.numberoftetrahedra; ++t) {
    const REAL* p[4];
    for (int k = 0; k < 4; ++k)
      p[k] = &m.pointlist[3 * (m.tetrahedronlist[4 * t + k] - m.firstnumber)];
    REAL u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = p[1][k] - p[0][k];
      v[k] = p[2][k] - p[0][k];
      w[k] = p[3][k] - p[0][k];
    }
    total += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
              u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
  }
  return total;
}

}  // namespace

int main(int argc, char* argv[]) {
  bool meshed = false;
  try {
    tetcall_main(argc, argv);
    meshed = true;
  } catch (const tetmesh::Error& e) {
    const std::string what = e.what();
    check(e.kind() == tetmesh::ErrorKind::NotImplemented && what.find("-q") != std::string::npos,
          "tetcall's tetrahedralize either meshes or refuses -q as not implemented, not: " + what);
    std::printf("tetcall_check: tetcall's \"pq1.414a0.1\" refused: %s\n", what.c_str());
  }
  if (meshed) {
    tetgenio mesh;
    check(mesh.load_tetmesh("barout"), "barout.node/.ele read back");
    check(mesh.numberoftetrahedra > 0 && exists("barout.face"), "tetcall wrote a mesh");
  } else {
    check(!exists("barout.ele"), "a refused call writes no mesh");
  }

  tetgenio plc;
  check(plc.load_poly("barin"), "barin.node/.poly read back");
  check(plc.numberofpoints == 8 && plc.numberoffacets == 6, "barin is the bar: 8 points, 6 facets");
  check(plc.facetmarkerlist != nullptr && plc.facetmarkerlist[0] == -1 &&
            plc.facetmarkerlist[1] == -2,
        "barin keeps the facet markers -1 and -2");

  tetgenio out;
  tetrahedralize("pQ", &plc, &out);
  check(std::fabs(volume(out) - 48.0) < 1e-9, "the -p mesh of the 2 x 2 x 12 bar has volume 48");
  int ends[2] = {0, 0};
  for (int f = 0; f < out.numberoftrifaces; ++f)
    if (out.trifacemarkerlist && out.trifacemarkerlist[f] < 0 && out.trifacemarkerlist[f] >= -2)
      ++ends[-out.trifacemarkerlist[f] - 1];
  check(ends[0] == 2 && ends[1] == 2, "each square end facet is two marked triangles");

  if (failures == 0)
    std::printf("tetcall_check: %d tets, all checks passed\n", out.numberoftetrahedra);
  return failures == 0 ? 0 : 1;
}
