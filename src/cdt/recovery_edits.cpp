// Recovery's edits after run(): -Y (suppress_steiner.h) replaces the subfaces around a Steiner
// point it removes, and joins the two subsegments at a removed segment point.
#include <algorithm>

#include "cdt/recovery.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {

std::vector<int> Recovery::replace_subfaces(int facet, const std::vector<int>& old,
                                            const std::vector<std::array<VertexId, 3>>& fresh) {
  std::vector<int>& list = facet_subfaces_[static_cast<std::size_t>(facet)];
  for (int id : old) {
    auto it = std::find(list.begin(), list.end(), id);
    if (it == list.end())
      throw Error(ErrorKind::Internal, "-Y: a subface to replace is not on its facet");
    list.erase(it);
    subfaces_[static_cast<std::size_t>(id)].facet = -1;
    subface_marked_[static_cast<std::size_t>(id)] = 0;
  }
  std::vector<int> ids;
  for (const auto& v : fresh) {
    ids.push_back(static_cast<int>(subfaces_.size()));
    list.push_back(ids.back());
    subfaces_.push_back({{v[0], v[1], v[2]}, facet});
    subface_marked_.push_back(1);
    subface_seen_.push_back(mesh_.epoch());
  }
  return ids;
}

void Recovery::remove_from_chain(int segment, VertexId v) {
  std::vector<VertexId>& chain = chains_[static_cast<std::size_t>(segment)];
  auto it = std::find(chain.begin(), chain.end(), v);
  if (it == chain.end() || it == chain.begin() || it + 1 == chain.end())
    throw Error(ErrorKind::Internal, "-Y: the point to remove is not inside its segment's chain");
  // Subsegments i-1 and i (either side of the point) become one, never seen yet.
  auto& seen = chain_seen_[static_cast<std::size_t>(segment)];
  const std::ptrdiff_t i = it - chain.begin();
  seen.erase(seen.begin() + i);
  seen[static_cast<std::size_t>(i - 1)] = -1;
  chain.erase(it);
}

}  // namespace tetmesh::cdt
