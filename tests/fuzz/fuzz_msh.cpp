// libFuzzer target: parse_msh must accept or reject any bytes with a tetmesh::Error only.
// Seeds: corpora/gmsh (ascii and binary MSH 2.2 and 4.1), found by tools/fuzz under corpora/.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "tetmesh/error.h"
#include "tetmesh/io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Both ways of taking 10-node tets (the node dropping differs).
  for (auto tet10 : {tetmesh::io::MshTet10::Whole, tetmesh::io::MshTet10::ByCorners}) {
    tetmesh::MeshData m;
    try {
      tetmesh::io::parse_msh(std::string_view(reinterpret_cast<const char*>(data), size),
                             "fuzz.msh", m, tet10);
    } catch (const tetmesh::Error&) {
    }
  }
  return 0;
}
