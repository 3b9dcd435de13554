// STL (manual 4.2.3), ascii or binary. Binary: 80-byte header, uint32 triangle count, then 50
// bytes per triangle (normal, 3 vertices as float32 little endian, uint16 attribute). Many
// binary files start their header with "solid" too, so a file passing the size test
// 84 + 50 n == file size that holds non-text bytes is binary; other "solid" files are read as
// text, and as binary if the text does not parse but the size test passes. Exactly equal vertices
// are merged so the facets share corners and the surface is connected.
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include "io/binary_cursor.h"
#include "io/surface_polygon.h"
#include "io/text_reader.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kTriangleBytes = 50;

// Merges exactly equal points (by value: -0.0 and 0.0 are the same point).
class PointMerger {
 public:
  int add(double x, double y, double z) {
    Key key{bits(x), bits(y), bits(z)};
    auto [it, inserted] = index_.try_emplace(key, static_cast<int>(points_.size() / 3));
    if (inserted) points_.insert(points_.end(), {x + 0.0, y + 0.0, z + 0.0});
    return it->second;
  }
  std::size_t size() const { return points_.size() / 3; }
  // A closed triangle surface has about half as many vertices as triangles.
  void expect_triangles(std::size_t n) {
    index_.reserve(n / 2 + 1);
    points_.reserve(3 * (n / 2 + 1));
  }
  std::vector<double> take_points() { return std::move(points_); }

 private:
  using Key = std::array<std::uint64_t, 3>;
  // Coordinates converted from float have 29 zero low bits and small integers use only a
  // few high bits, so every component goes through a full 64-bit mixer (splitmix64's).
  struct KeyHash {
    static std::uint64_t mix(std::uint64_t z) {
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      return z ^ (z >> 31);
    }
    std::size_t operator()(const Key& k) const {
      return static_cast<std::size_t>(mix(k[0] ^ mix(k[1] ^ mix(k[2]))));
    }
  };
  static std::uint64_t bits(double v) {
    v += 0.0;  // turns -0.0 into +0.0
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  std::unordered_map<Key, int, KeyHash> index_;
  std::vector<double> points_;
};

void store(MeshData& m, PointMerger& merger, std::vector<Facet> facets, FacetSources sources) {
  install_surface(m, merger.take_points(), std::move(facets), std::move(sources));
}

// One triangle facet; a triangle whose corners merged into fewer than 3 points is an error.
Facet triangle_facet(const std::vector<long long>& corners, std::size_t num_points,
                     const DescribeItem& describe) {
  Facet f;
  f.polygons.push_back(make_polygon(corners, num_points, 0, describe));
  return f;
}

bool binary_size_matches(std::string_view text) {
  if (text.size() < kHeaderBytes + 4) return false;
  BinaryCursor c(text, "", kHeaderBytes);
  std::uint64_t n = c.u32(Endian::Little, "triangle count");
  return kHeaderBytes + 4 + kTriangleBytes * n == text.size();
}

bool starts_with_solid(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  std::string_view rest = text.substr(i, 5);
  if (rest.size() < 5) return false;
  for (std::size_t k = 0; k < 5; ++k)
    if (std::tolower(static_cast<unsigned char>(rest[k])) != "solid"[k]) return false;
  return true;
}

bool looks_binary(std::string_view text) {
  for (char ch : text) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (c == 0 || (c < 0x20 && !std::isspace(c))) return true;
  }
  return false;
}

void parse_binary(std::string_view text, const std::string& name, MeshData& m) {
  BinaryCursor c(text, name);
  if (text.size() < kHeaderBytes + 4)
    c.fail("file has " + std::to_string(text.size()) +
           " bytes; not ascii STL (no 'solid') and too short for binary STL (84 bytes at least)");
  c.skip(kHeaderBytes, "header");
  std::uint64_t n = c.u32(Endian::Little, "triangle count");
  std::uint64_t expected = kHeaderBytes + 4 + kTriangleBytes * n;
  if (expected != text.size())
    c.fail_at(kHeaderBytes, "binary STL header declares " + std::to_string(n) + " triangles (" +
                                std::to_string(expected) + " bytes) but the file has " +
                                std::to_string(text.size()) + " bytes");

  PointMerger merger;
  std::vector<Facet> facets;
  facets.reserve(n);  // the size test above proved the file holds n triangles
  FacetSources sources{name, {}, true};
  sources.places.reserve(n);
  merger.expect_triangles(n);
  std::vector<long long> corners(3);
  for (std::uint64_t t = 0; t < n; ++t) {
    std::size_t start = c.offset();
    c.skip(12, "triangle normal");
    for (int k = 0; k < 3; ++k) {
      double x = c.f32(Endian::Little, "vertex");
      double y = c.f32(Endian::Little, "vertex");
      double z = c.f32(Endian::Little, "vertex");
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        c.fail_at(start, "triangle " + std::to_string(t) +
                             " has a vertex coordinate that is not a finite number");
      corners[k] = merger.add(x, y, z);
    }
    c.skip(2, "triangle attribute");
    facets.push_back(triangle_facet(corners, merger.size(), [&] {
      return name + ": byte " + std::to_string(start) + ": triangle " + std::to_string(t);
    }));
    sources.places.push_back(static_cast<long long>(start));
  }
  store(m, merger, std::move(facets), std::move(sources));
}

bool keyword_is(std::string_view token, std::string_view keyword) {
  if (token.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < token.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(token[i])) != keyword[i]) return false;
  return true;
}

void expect(TextReader& r, const char* keyword) {
  std::string_view t = r.take_continued(keyword);
  if (!keyword_is(t, keyword))
    r.fail(std::string("expected '") + keyword + "', found '" + std::string(t.substr(0, 40)) + "'");
}

void parse_ascii(std::string_view text, const std::string& name, MeshData& m) {
  TextReader r(text, name);
  PointMerger merger;
  std::vector<Facet> facets;
  FacetSources sources{name, {}, false};
  std::vector<long long> corners(3);
  if (!r.next_record()) r.fail("empty file; expected 'solid'");
  for (;;) {
    expect(r, "solid");
    bool more = r.next_record();  // the rest of the line is the solid's name
    bool ended = false;
    while (more && !r.at_end()) {
      std::string_view t = r.take_continued("'facet' or 'endsolid'");
      if (keyword_is(t, "endsolid")) {
        ended = true;
        break;
      }
      if (!keyword_is(t, "facet"))
        r.fail("expected 'facet' or 'endsolid', found '" + std::string(t.substr(0, 40)) + "'");
      int line = r.line();
      expect(r, "normal");
      for (int k = 0; k < 3; ++k) r.take_continued("normal component");  // recomputed later
      expect(r, "outer");
      expect(r, "loop");
      for (int k = 0; k < 3; ++k) {
        expect(r, "vertex");
        double x = r.take_double_continued("vertex x coordinate");
        double y = r.take_double_continued("vertex y coordinate");
        double z = r.take_double_continued("vertex z coordinate");
        corners[k] = merger.add(x, y, z);
      }
      expect(r, "endloop");
      expect(r, "endfacet");
      facets.push_back(triangle_facet(corners, merger.size(), [&] {
        return name + ":" + std::to_string(line) + ": facet " + std::to_string(facets.size());
      }));
      sources.places.push_back(line);
    }
    // A missing final 'endsolid' is tolerated; another solid may follow an 'endsolid'.
    if (!ended || !r.next_record() || r.at_end()) break;
  }
  store(m, merger, std::move(facets), std::move(sources));
}

}  // namespace

void parse_stl(std::string_view text, const std::string& name, MeshData& m) {
  bool size_matches = binary_size_matches(text);
  // Pure text that says "solid" is ascii even if its size happens to pass the binary test.
  if (!starts_with_solid(text) || (size_matches && looks_binary(text)))
    return parse_binary(text, name, m);
  try {
    parse_ascii(text, name, m);
  } catch (const Error&) {
    // A "solid" header that does not parse as text: a binary file, or one with a wrong triangle
    // count, whose binary error says more.
    if (size_matches || (looks_binary(text) && text.size() >= kHeaderBytes + 4))
      return parse_binary(text, name, m);
    throw;
  }
}

void read_stl(const std::string& path, MeshData& m) { parse_stl(read_file(path), path, m); }

}  // namespace tetmesh::io
