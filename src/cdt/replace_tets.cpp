// CdtMesh::replace_tets: the one primitive behind every flip.
#include <algorithm>
#include <cstdint>
#include <utility>

#include "cdt/cdt_mesh.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using Triple = std::array<VertexId, 3>;

Triple face_key(const VertexId* corners, int f) {
  Triple t{corners[delaunay::kFaceCorners[f][0]], corners[delaunay::kFaceCorners[f][1]],
           corners[delaunay::kFaceCorners[f][2]]};
  std::sort(t.begin(), t.end());
  return t;
}

constexpr std::size_t kLinearLimit = 16;  // more old tets than this: hash tables
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// Index of the entry with `key` (entries have unique keys), skipping used ones, or kNone.
template <class List>
std::size_t find_linear(const List& list, const Triple& key, const std::vector<char>* used = nullptr) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].key == key && !(used && (*used)[i])) return i;
  return kNone;
}
// The first entry with `key` not used yet, or kNone.
template <class List>
std::size_t find_unused(const List& list, const Triple& key) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (!list[i].used && list[i].key == key) return i;
  return kNone;
}

// Positions of a list's entries by key (open addressing, linear probing; entries of one key
// in the order they were added).
class FaceIndex {
 public:
  explicit FaceIndex(std::size_t entries) {
    if (entries == 0) return;
    std::size_t size = 16;
    while (size < 2 * entries) size *= 2;
    slots_.assign(size, kNone);
    mask_ = size - 1;
  }
  void add(const Triple& key, std::size_t at) {
    std::size_t h = hash(key);
    while (slots_[h] != kNone) h = (h + 1) & mask_;
    slots_[h] = at;
  }
  template <class List>
  std::size_t find(const Triple& key, const List& list) const {
    for (std::size_t h = hash(key); slots_[h] != kNone; h = (h + 1) & mask_)
      if (list[slots_[h]].key == key) return slots_[h];
    return kNone;
  }
  template <class List>
  std::size_t find_unused(const Triple& key, const List& list) const {
    for (std::size_t h = hash(key); slots_[h] != kNone; h = (h + 1) & mask_)
      if (!list[slots_[h]].used && list[slots_[h]].key == key) return slots_[h];
    return kNone;
  }

 private:
  std::size_t hash(const Triple& k) const {
    std::uint64_t x = static_cast<std::uint32_t>(k[0]);
    x = x * 0x9E3779B97F4A7C15ull + static_cast<std::uint32_t>(k[1]);
    x = x * 0x9E3779B97F4A7C15ull + static_cast<std::uint32_t>(k[2]);
    return static_cast<std::size_t>((x * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
  }
  std::vector<std::size_t> slots_;
  std::size_t mask_ = 0;
};

}  // namespace

std::vector<TetId> CdtMesh::replace_tets(const std::vector<TetId>& old,
                                         const std::vector<std::array<VertexId, 4>>& fresh) {
  delaunay::TetMesh& m = *mesh_;
  // A flip touches a handful of tets: faces are matched by linear search in short lists. -Y
  // replaces whole stars (hundreds of tets on torus.STL), where that search is quadratic: there
  // the same lists are searched through hash tables (FaceIndex), with the same matches.
  const bool large = old.size() > kLinearLimit;
  std::vector<TetId> old_sorted;
  if (large) {
    old_sorted = old;
    std::sort(old_sorted.begin(), old_sorted.end());
  }
  auto in_old = [&](TetId n) {
    return large ? std::binary_search(old_sorted.begin(), old_sorted.end(), n)
                 : std::find(old.begin(), old.end(), n) != old.end();
  };
  struct Outer {
    Triple key;
    FaceHandle outside;
    int mark;
  };
  std::vector<Outer> outer;
  outer.reserve(4 * old.size());
  FaceIndex outer_index(large ? 4 * old.size() : 0);
  for (TetId t : old) {
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(t, f);
      const TetId n = delaunay::tet_of(m.neighbor(h));
      if (in_old(n)) continue;
      const Outer o{face_key(m.vertices(t), f), m.neighbor(h), mark_[static_cast<std::size_t>(h)]};
      const std::size_t at = large ? outer_index.find(o.key, outer) : find_linear(outer, o.key);
      if (at == kNone) {
        if (large) outer_index.add(o.key, outer.size());
        outer.push_back(o);
      } else {
        outer[at] = o;
      }
    }
  }
  ++epoch_;
  for (TetId t : old) touch_corners(t);
  for (TetId t : old) m.kill_tet(t);
  std::vector<TetId> ids(fresh.size());
  for (auto& id : ids) id = m.new_tet();
  grow_marks();
  struct Inner {
    Triple key;
    FaceHandle face;
    bool used = false;
  };
  std::vector<Inner> inner;
  inner.reserve(4 * fresh.size());
  FaceIndex inner_index(large ? 4 * fresh.size() : 0);
  std::vector<char> outer_used(outer.size(), 0);
  std::size_t outer_left = outer.size(), inner_left = 0;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    VertexId* c = m.vertices(ids[i]);
    std::copy(fresh[i].begin(), fresh[i].end(), c);
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(ids[i], f);
      const Triple key = face_key(c, f);
      const std::size_t o = large ? outer_index.find(key, outer) : find_linear(outer, key, &outer_used);
      if (o != kNone && !outer_used[o]) {
        m.link(h, outer[o].outside);
        mark_[static_cast<std::size_t>(h)] = outer[o].mark;
        outer_used[o] = 1;
        --outer_left;
        continue;
      }
      mark_[static_cast<std::size_t>(h)] = kNoSubface;
      // A face key comes at most twice from fresh tets that fill a region: the first waits
      // for its partner.
      const std::size_t in = large ? inner_index.find_unused(key, inner) : find_unused(inner, key);
      if (in == kNone) {
        if (large) inner_index.add(key, inner.size());
        inner.push_back({key, h});
        ++inner_left;
      } else {
        m.link(h, inner[in].face);
        inner[in].used = true;
        --inner_left;
      }
    }
  }
  if (outer_left != 0 || inner_left != 0)
    throw Error(ErrorKind::Internal, "CDT flip: the new tets do not fill the old ones' region");
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    for (VertexId w : fresh[i])
      if (w >= 0) vertex_tet_[static_cast<std::size_t>(w)] = ids[i];
    if (!m.is_ghost(ids[i])) last_ = ids[i];
  }
  return ids;
}

}  // namespace tetmesh::cdt
