#include "delaunay/build_delaunay.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <thread>

#include "delaunay/insert.h"
#include "delaunay/parallel_insert.h"
#include "delaunay/spatial_sort.h"
#include "memory/huge_pages.h"
#include "tetmesh/error.h"

namespace tetmesh::delaunay {
namespace {

bool same_point(const double* a, const double* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// a, b, c on one line: all three coordinate-plane projections are degenerate (exact).
bool collinear(const double* a, const double* b, const double* c) {
  const double ax[2] = {a[0], a[1]}, bx[2] = {b[0], b[1]}, cx[2] = {c[0], c[1]};
  const double ay[2] = {a[1], a[2]}, by[2] = {b[1], b[2]}, cy[2] = {c[1], c[2]};
  const double az[2] = {a[2], a[0]}, bz[2] = {b[2], b[0]}, cz[2] = {c[2], c[0]};
  return predicates::orient2d(ax, bx, cx) == 0 && predicates::orient2d(ay, by, cy) == 0 &&
         predicates::orient2d(az, bz, cz) == 0;
}

std::size_t count_distinct(const double* points, std::size_t n) {
  std::vector<std::array<double, 3>> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  return p.size();
}

Error flat_input(const double* points, std::size_t n, const char* shape) {
  const std::size_t distinct = count_distinct(points, n);
  if (distinct < 4) {
    return Error(ErrorKind::Input, "input points: only " + std::to_string(distinct) +
                                      " distinct point(s) among " + std::to_string(n) +
                                      "; a tetrahedralization needs at least 4");
  }
  return Error(ErrorKind::Input, "input points: all " + std::to_string(n) + " points are " +
                                    shape + "; a tetrahedralization needs 4 points not in a plane");
}

// Moves four points spanning a non-flat tet to the front of `order` (keeping the rest in order).
void pick_first_tet(const double* points, std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  auto pt = [&](std::size_t k) { return points + 3 * static_cast<std::size_t>(order[k]); };
  std::size_t b = 1;
  while (b < n && same_point(pt(0), pt(b))) ++b;
  if (b == n) throw flat_input(points, n, "the same point");
  std::size_t c = b + 1;
  while (c < n && collinear(pt(0), pt(b), pt(c))) ++c;
  if (c >= n) throw flat_input(points, n, "collinear");
  std::size_t d = c + 1;
  while (d < n && predicates::orient3d(pt(0), pt(b), pt(c), pt(d)) == 0) ++d;
  if (d >= n) throw flat_input(points, n, "coplanar");
  const std::uint32_t chosen[3] = {order[b], order[c], order[d]};
  // Remove in decreasing position so earlier positions stay valid, then put them in front.
  order.erase(order.begin() + static_cast<std::ptrdiff_t>(d));
  order.erase(order.begin() + static_cast<std::ptrdiff_t>(c));
  order.erase(order.begin() + static_cast<std::ptrdiff_t>(b));
  order.insert(order.begin() + 1, chosen, chosen + 3);
}

// Glues the tets in `tets` along every pair of faces with the same corners (used for the
// five tets of the starting configuration only).
void glue_all(TetMesh& mesh, const TetId* tets, int count) {
  auto key = [&](TetId t, int f) {
    const VertexId* v = mesh.vertices(t);
    std::array<VertexId, 3> s = {v[kFaceCorners[f][0]], v[kFaceCorners[f][1]], v[kFaceCorners[f][2]]};
    std::sort(s.begin(), s.end());
    return s;
  };
  for (int i = 0; i < count; ++i)
    for (int f = 0; f < 4; ++f)
      for (int j = i + 1; j < count; ++j)
        for (int g = 0; g < 4; ++g)
          if (key(tets[i], f) == key(tets[j], g)) mesh.link(face_handle(tets[i], f), face_handle(tets[j], g));
}

unsigned thread_count(const BuildOptions& options) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return std::min(2u, options.threads ? options.threads : hw);
}

TetId any_live_real_tet(const TetMesh& mesh) {
  for (std::size_t t = 0; t < mesh.num_slots(); ++t) {
    const TetId id = static_cast<TetId>(t);
    if (!mesh.is_dead(id) && !mesh.is_ghost(id)) return id;
  }
  return 0;
}

// Coincident points are met in whichever order the threads reach them. Keep the earliest (in
// insertion order) of each group in the mesh, as the sequential build does, so the result does
// not depend on timing; the coordinates are equal, so the tets stay the same. dup[k] is the
// mesh vertex that vertex k coincides with; sets duplicate_of (by input point) and rewrites
// order so that each kept mesh vertex names its group's earliest point.
void keep_earliest_duplicates(const std::vector<VertexId>& dup, std::vector<std::uint32_t>& order,
                              std::vector<VertexId>& duplicate_of) {
  const std::size_t n = dup.size();
  std::vector<VertexId> earliest;  // per mesh vertex, built on the first duplicate
  for (std::size_t k = 0; k < n; ++k) {
    if (dup[k] < 0) continue;
    if (earliest.empty()) {
      earliest.resize(n);
      for (std::size_t i = 0; i < n; ++i) earliest[i] = static_cast<VertexId>(i);
    }
    VertexId& e = earliest[static_cast<std::size_t>(dup[k])];
    e = std::min(e, static_cast<VertexId>(k));
  }
  if (earliest.empty()) return;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t root = dup[k] >= 0 ? static_cast<std::size_t>(dup[k]) : k;
    const std::size_t e = static_cast<std::size_t>(earliest[root]);
    if (e != k) duplicate_of[order[k]] = static_cast<VertexId>(order[e]);
  }
  for (std::size_t j = 0; j < n; ++j)
    if (static_cast<std::size_t>(earliest[j]) != j) order[j] = order[static_cast<std::size_t>(earliest[j])];
}

// The first tet from vertices 0-3 of `mesh` (its point array in insertion order, the first
// four spanning a non-flat tet) and its four ghosts; returns the real tet.
TetId start_mesh(TetMesh& mesh) {
  VertexId v[4] = {0, 1, 2, 3};
  if (positive_orient(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) < 0)
    std::swap(v[0], v[1]);
  TetId tets[5];
  tets[0] = mesh.new_tet();
  std::copy(v, v + 4, mesh.vertices(tets[0]));
  for (int f = 0; f < 4; ++f) {
    // The ghost tet behind face f: the face reversed (so the ghost is on the far side) + ghost.
    tets[f + 1] = mesh.new_tet();
    VertexId* g = mesh.vertices(tets[f + 1]);
    g[0] = v[kFaceCorners[f][1]];
    g[1] = v[kFaceCorners[f][0]];
    g[2] = v[kFaceCorners[f][2]];
    g[3] = kGhost;
  }
  glue_all(mesh, tets, 5);
  return tets[0];
}

// The one-thread build after start_mesh: vertices 4.. in order, each walk from the last new
// tet. duplicate_of (by input point, when given) gets the points that coincide with a vertex.
void insert_in_order(Inserter& inserter, TetId start, std::size_t n,
                     const std::vector<std::uint32_t>& order, report::Progress& progress,
                     std::vector<VertexId>* duplicate_of) {
  for (std::size_t k = 4; k < n; ++k) {
    progress.step(k);
    const InsertResult ins = inserter.insert(static_cast<VertexId>(k), start);
    if (ins.duplicate_of >= 0) {
      if (duplicate_of)
        (*duplicate_of)[order[k]] =
            static_cast<VertexId>(order[static_cast<std::size_t>(ins.duplicate_of)]);
    } else {
      start = ins.tet;
    }
  }
}

}  // namespace

DelaunayBuilder::DelaunayBuilder() : mesh_(nullptr, 0), inserter_(mesh_) {}

const TetMesh& DelaunayBuilder::build(const double* points, std::size_t n) {
  if (n < 4) {
    throw Error(ErrorKind::Input, "input points: only " + std::to_string(n) +
                                      " point(s); a tetrahedralization needs at least 4");
  }
  order_ = brio_order(points, n, 64, 1, nullptr, 1);
  pick_first_tet(points, order_);
  sorted_.resize(3 * n);
  for (std::size_t k = 0; k < n; ++k)
    std::copy(points + 3 * static_cast<std::size_t>(order_[k]),
              points + 3 * static_cast<std::size_t>(order_[k]) + 3, sorted_.begin() + 3 * k);
  mesh_.reset(sorted_.data(), n);
  mesh_.reserve(7 * n + 16);
  inserter_.restart();
  report::Progress idle;
  insert_in_order(inserter_, start_mesh(mesh_), n, order_, idle, nullptr);
  mesh_.relabel_vertices(points, n, order_);
  return mesh_;
}

DelaunayResult build_delaunay(const double* points, std::size_t n, const BuildOptions& options) {
  if (n > static_cast<std::size_t>(std::numeric_limits<VertexId>::max())) {
    throw Error(ErrorKind::Input, "input points: " + std::to_string(n) +
                                      " points exceed the 32-bit vertex index limit");
  }
  if (n < 4) {
    throw Error(ErrorKind::Input, "input points: only " + std::to_string(n) +
                                      " point(s); a tetrahedralization needs at least 4");
  }
  // Inputs this big always take the two-part path, on one thread if need be: the result (slot
  // for slot) then depends on the input only, not on the machine.
  const bool parallel = n >= options.parallel_min;
  std::vector<std::uint64_t> keys;  // Hilbert key of each input point (parallel build only)
  std::vector<std::uint32_t> order = brio_order(points, n, 64, 1, parallel ? &keys : nullptr,
                                                 parallel ? thread_count(options) : 1);
  pick_first_tet(points, order);
  // Vertex k of the mesh under construction is input point order[k], copied so that the
  // points are contiguous in insertion order.
  std::vector<double> sorted;
  memory::reserve_huge(sorted, 3 * n);
  sorted.resize(3 * n);
  for (std::size_t k = 0; k < n; ++k)
    std::copy(points + 3 * static_cast<std::size_t>(order[k]),
              points + 3 * static_cast<std::size_t>(order[k]) + 3, sorted.begin() + 3 * k);

  DelaunayResult r{TetMesh(sorted.data(), n), std::vector<VertexId>(n, -1)};
  TetMesh& mesh = r.mesh;
  mesh.reserve(7 * n + 16);  // a random DT has about 6.5 tets a point, plus the ghosts

  const TetId first = start_mesh(mesh);

  report::Progress idle;
  report::Progress& progress = options.progress ? *options.progress : idle;
  if (!parallel) {
    Inserter inserter(mesh);
    insert_in_order(inserter, first, n, order, progress, &r.duplicate_of);
    r.large_cavities = inserter.large_cavities();
    mesh.relabel_vertices(points, n, order);
    return r;
  }

  // Parallel build: the first BRIO rounds (about n/64 points, enough to span the hull) on one
  // thread, the rest in two parts (parallel_insert.h).
  std::vector<VertexId> dup(n, -1);  // by vertex (insertion position)
  const std::vector<std::size_t> rounds = brio_rounds(n);
  std::size_t split_at = 4;
  for (std::size_t s : rounds)
    if (s <= n / 64) split_at = std::max(split_at, s);
  // Cut 0 (bit 0) halves the Hilbert curve at its middle, cut 1 (bit 1) takes its middle two
  // quarters against the outer ones; the last round is sorted by key, so its quantiles are
  // the curve's.
  const std::size_t last = rounds[rounds.size() - 2], span = n - last;
  const std::uint64_t q1 = keys[order[last + span / 4]], q2 = keys[order[last + span / 2]],
                      q3 = keys[order[last + 3 * span / 4]];
  std::vector<std::uint8_t> part(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t key = keys[order[k]];
    part[k] = static_cast<std::uint8_t>((key >= q2 ? 1 : 0) | (key >= q1 && key < q3 ? 2 : 0));
  }
  std::vector<std::uint64_t>().swap(keys);
  TetId start = first;
  // One stamp array for all phases, zeroed lazily by the system (calloc): pages no slot uses
  // cost nothing. Each phase uses its own range of stamp values (parallel_insert.cpp).
  const std::size_t chunks_per_part = (9 * n / 2) / TetMesh::kChunkSize + 2;
  const std::size_t capacity =
      (split_at * 8 / TetMesh::kChunkSize + 2 + 2 * chunks_per_part) * TetMesh::kChunkSize;
  std::unique_ptr<std::uint32_t, void (*)(void*)> stamps(
      static_cast<std::uint32_t*>(std::calloc(capacity, sizeof(std::uint32_t))), std::free);
  if (!stamps) throw std::bad_alloc();
  memory::advise_huge_pages(stamps.get(), capacity * sizeof(std::uint32_t));
  {
    Ownership sole;  // no part: the only inserter, on the shared stamp array
    sole.stamps = stamps.get();
    sole.stamp_capacity = capacity;
    sole.first_stamp = 2;
    Inserter inserter(mesh, sole);
    for (std::size_t k = 4; k < split_at; ++k) {
      progress.step(k);
      const InsertResult ins = inserter.insert(static_cast<VertexId>(k), start);
      if (ins.duplicate_of >= 0) {
        dup[k] = ins.duplicate_of;
      } else {
        start = ins.tet;
      }
    }
    r.large_cavities = inserter.large_cavities();
  }
  TwoPartJob job;
  job.begin = split_at;
  job.end = n;
  job.part = part.data();
  job.rounds = rounds;
  job.seed = start;
  job.stamps = stamps.get();
  job.chunks_per_part = chunks_per_part;
  job.threads = thread_count(options);
  job.progress = &progress;
  if (two_part_stamp_capacity(mesh, chunks_per_part) > capacity)
    job.chunks_per_part = 0;  // the first phase grew unexpectedly: every point is deferred
  TwoPartResult two = insert_two_parts(mesh, job, dup);
  r.large_cavities += two.large_cavities;
  r.deferred = two.deferred.size();
  std::vector<std::uint8_t>().swap(part);
  {
    Ownership sole;
    sole.stamps = stamps.get();
    sole.stamp_capacity = capacity;
    sole.first_stamp = 2 + 3 * (std::uint32_t{1} << 30);
    Inserter inserter(mesh, sole);
    TetId from = two.last;
    if (from < 0 || mesh.is_dead(from) || mesh.is_ghost(from)) from = any_live_real_tet(mesh);
    const std::size_t first_deferred = n - two.deferred.size();
    for (std::size_t i = 0; i < two.deferred.size(); ++i) {
      progress.step(first_deferred + i);
      const VertexId k = two.deferred[i];
      const InsertResult ins = inserter.insert(k, from);
      if (ins.duplicate_of >= 0) {
        dup[static_cast<std::size_t>(k)] = ins.duplicate_of;
      } else {
        from = ins.tet;
      }
    }
    r.large_cavities += inserter.large_cavities();
  }
  stamps.reset();
  keep_earliest_duplicates(dup, order, r.duplicate_of);
  mesh.relabel_vertices(points, n, order, thread_count(options));
  return r;
}

}  // namespace tetmesh::delaunay
