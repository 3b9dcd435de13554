// Meshes a unit cube's corners and centre through the installed library and checks the result:
// 12 positive tets filling the cube exactly, 12 hull triangles, a typed error for bad input.
// Exits 1 with a message on the first failed check.
#include <cstdio>
#include <cstring>
#include <string>

#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "consumer: FAILED: %s\n", what);
    ++failures;
  }
}

// Six times the signed volume of tet t (positive for tetmesh's orientation).
double volume6(const tetmesh::MeshData& m, std::size_t t) {
  const double* p[4];
  for (int k = 0; k < 4; ++k) p[k] = &m.points[3 * static_cast<std::size_t>(m.tets[4 * t + k])];
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = p[1][k] - p[0][k];
    v[k] = p[2][k] - p[0][k];
    w[k] = p[3][k] - p[0][k];
  }
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

}  // namespace

int main() {
  check(std::strcmp(TETMESH_VERSION, PACKAGE_VERSION) == 0,
        "the library's TETMESH_VERSION is the CMake package's version");

  tetmesh::MeshData in;
  in.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1, 0.5, 0.5, 0.5};
  const tetmesh::MeshData out = tetmesh::tetrahedralize("Q", in);
  check(out.num_points() == 9, "9 output points");
  check(out.num_tets() == 12, "12 tets (one per hull triangle, each with the centre)");
  check(out.num_trifaces() == 12, "12 hull triangles");
  double total = 0;
  bool positive = true;
  for (std::size_t t = 0; t < out.num_tets(); ++t) {
    const double v = volume6(out, t);
    positive = positive && v > 0;
    total += v;
  }
  check(positive, "every tet is positively oriented");
  check(total == 6.0, "the tets fill the unit cube exactly (6 x volume == 6)");

  tetmesh::MeshData flat;
  flat.points = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  try {
    tetmesh::tetrahedralize("Q", flat);
    check(false, "three points throw tetmesh::Error");
  } catch (const tetmesh::Error& e) {
    check(e.kind() == tetmesh::ErrorKind::Input, "three points are an Input error");
  }

  if (failures == 0) std::printf("consumer: %zu tets, all checks passed\n", out.num_tets());
  return failures == 0 ? 0 : 1;
}
