// PLY (manual 4.2.2): a text header ("ply", "format ...", "element <name> <count>",
// "property <type> <name>", "property list <count type> <item type> <name>", "end_header"),
// then the elements in header order, as text or binary in either byte order. We keep the
// x y z properties of "vertex" and the vertex_indices (or vertex_index) list of "face" and step
// over everything else by its declared type, so any extra property or element is harmless.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "io/binary_cursor.h"
#include "io/surface_polygon.h"
#include "io/text_reader.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {
namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;  // lists only
  PlyType type = PlyType::Float32;      // value, or list item
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLittle, BinaryBig };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // first byte after the end_header line
  int lines = 0;                // lines in the header, end_header included
};

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 1;
}

bool parse_type(std::string_view s, PlyType& t) {
  struct Name {
    const char* a;
    const char* b;
    PlyType t;
  };
  static const Name names[] = {
      {"char", "int8", PlyType::Int8},        {"uchar", "uint8", PlyType::UInt8},
      {"short", "int16", PlyType::Int16},     {"ushort", "uint16", PlyType::UInt16},
      {"int", "int32", PlyType::Int32},       {"uint", "uint32", PlyType::UInt32},
      {"float", "float32", PlyType::Float32}, {"double", "float64", PlyType::Float64}};
  for (const Name& n : names) {
    if (s == n.a || s == n.b) {
      t = n.t;
      return true;
    }
  }
  return false;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

PlyHeader parse_header(std::string_view text, const std::string& name) {
  PlyHeader h;
  std::size_t pos = 0;
  bool have_format = false;
  for (int line = 1;; ++line) {
    auto fail = [&](const std::string& message) -> void {
      throw Error(ErrorKind::Input, name + ":" + std::to_string(line) + ": " + message);
    };
    if (pos >= text.size()) fail("file ends inside the header (no 'end_header' line)");
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::vector<std::string_view> w = split_words(text.substr(pos, end - pos));
    pos = end < text.size() ? end + 1 : end;
    h.lines = line;

    if (line == 1) {
      if (w.size() != 1 || w[0] != "ply") fail("not a PLY file: the first line must be 'ply'");
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (!have_format) fail("'end_header' before the 'format' line");
      h.body_offset = pos;
      return h;
    }
    if (w[0] == "format") {
      if (w.size() != 3)
        fail("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (w[1] == "ascii")
        h.format = PlyFormat::Ascii;
      else if (w[1] == "binary_little_endian")
        h.format = PlyFormat::BinaryLittle;
      else if (w[1] == "binary_big_endian")
        h.format = PlyFormat::BinaryBig;
      else
        fail("unknown PLY format '" + std::string(w[1].substr(0, 40)) + "'");
      have_format = true;
    } else if (w[0] == "element") {
      if (w.size() != 3) fail("expected 'element <name> <count>'");
      long long count = -1;
      auto [p, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
      if (ec != std::errc() || p != w[2].data() + w[2].size() || count < 0 ||
          count > std::numeric_limits<int>::max())
        fail("element '" + std::string(w[1].substr(0, 40)) + "' has an invalid count '" +
             std::string(w[2].substr(0, 40)) + "'");
      h.elements.push_back({std::string(w[1]), count, {}});
    } else if (w[0] == "property") {
      if (h.elements.empty()) fail("'property' before any 'element'");
      PlyProperty prop;
      bool ok = false;
      if (w.size() == 5 && w[1] == "list") {
        prop.is_list = true;
        ok = parse_type(w[2], prop.count_type) && parse_type(w[3], prop.type);
        prop.name = std::string(w[4]);
      } else if (w.size() == 3) {
        ok = parse_type(w[1], prop.type);
        prop.name = std::string(w[2]);
      }
      if (!ok) fail("expected 'property <type> <name>' or 'property list <type> <type> <name>'");
      h.elements.back().properties.push_back(prop);
    } else {
      fail("unknown PLY header line '" + std::string(w[0].substr(0, 40)) + "'");
    }
  }
}

// The element values, from either an ascii or a binary body.
class PlyBody {
 public:
  PlyBody(std::string_view text, const std::string& name, const PlyHeader& h)
      : text_reader_(text, name),
        cursor_(text, name, h.body_offset),
        ascii_(h.format == PlyFormat::Ascii),
        endian_(h.format == PlyFormat::BinaryBig ? Endian::Big : Endian::Little),
        name_(name) {
    if (ascii_) {
      // Step the tokenizer past the header so its line numbers are the file's.
      while (text_reader_.next_record())
        if (text_reader_.line() > h.lines) break;
    }
  }

  bool ascii() const { return ascii_; }
  std::size_t remaining() const {
    return ascii_ ? text_reader_.remaining_bytes() : cursor_.remaining();
  }
  // Where the next value starts: its line (ascii) or byte offset (binary).
  std::size_t position() {
    if (!ascii_) return cursor_.offset();
    // Settle on the record of the next token (take_continued would move there too).
    while (text_reader_.at_record_end())
      if (!text_reader_.next_record()) break;
    return static_cast<std::size_t>(text_reader_.line());
  }
  // A position for messages: "x.ply:12" or "x.ply: byte 345".
  std::string where_at(std::size_t position) const {
    return ascii_ ? name_ + ":" + std::to_string(position)
                  : name_ + ": byte " + std::to_string(position);
  }
  std::string where() { return where_at(position()); }
  [[noreturn]] void fail(const std::string& message) {
    throw Error(ErrorKind::Input, where() + ": " + message);
  }

  double number(PlyType t, const char* what) {
    if (ascii_) return text_reader_.to_double(text_reader_.take_continued(what), what);
    switch (t) {
      case PlyType::Int8:
        return static_cast<std::int8_t>(cursor_.u8(what));
      case PlyType::UInt8:
        return cursor_.u8(what);
      case PlyType::Int16:
        return static_cast<std::int16_t>(cursor_.u16(endian_, what));
      case PlyType::UInt16:
        return cursor_.u16(endian_, what);
      case PlyType::Int32:
        return static_cast<std::int32_t>(cursor_.u32(endian_, what));
      case PlyType::UInt32:
        return cursor_.u32(endian_, what);
      case PlyType::Float32:
        return cursor_.f32(endian_, what);
      case PlyType::Float64:
        return cursor_.f64(endian_, what);
    }
    return 0;
  }

  long long integer(PlyType t, const char* what) {
    if (ascii_) return text_reader_.to_int(text_reader_.take_continued(what), what);
    std::size_t at = cursor_.offset();
    double v = number(t, what);
    if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 4e18)
      cursor_.fail_at(at, std::string(what) + " is not an integer");
    return static_cast<long long>(v);
  }

  void skip(PlyType t, const char* what) {
    if (ascii_)
      text_reader_.take_continued(what);  // not parsed: "nan" normals are harmless
    else
      cursor_.skip(type_size(t), what);
  }

  // Reads a list count and checks that the items can still be in the file.
  long long list_count(const PlyProperty& p) {
    std::size_t at = position();
    long long n = integer(p.count_type, "list count");
    if (n < 0)
      throw Error(ErrorKind::Input, where_at(at) + ": negative list count " + std::to_string(n));
    std::size_t per_item = ascii_ ? 2 : type_size(p.type);
    if (static_cast<unsigned long long>(n) > remaining() / per_item + 1)
      throw Error(ErrorKind::Input, where_at(at) + ": list of " + std::to_string(n) +
                                        " items runs past the end of the file");
    return n;
  }

  void skip_property(const PlyProperty& p) {
    if (!p.is_list) return skip(p.type, p.name.c_str());
    long long n = list_count(p);
    if (ascii_) {
      for (long long i = 0; i < n; ++i) skip(p.type, p.name.c_str());
    } else {
      cursor_.skip(static_cast<std::size_t>(n) * type_size(p.type), p.name.c_str());
    }
  }

 private:
  TextReader text_reader_;
  BinaryCursor cursor_;
  bool ascii_;
  Endian endian_;
  std::string name_;
};

std::size_t min_bytes_per_item(const PlyElement& e, bool ascii) {
  std::size_t n = 0;
  for (const PlyProperty& p : e.properties)
    n += ascii ? 2 : type_size(p.is_list ? p.count_type : p.type);
  return std::max<std::size_t>(n, 1);
}

int find_property(const PlyElement& e, std::string_view name, bool list) {
  for (std::size_t i = 0; i < e.properties.size(); ++i)
    if (e.properties[i].name == name && e.properties[i].is_list == list) return static_cast<int>(i);
  return -1;
}

struct RawFace {
  std::vector<long long> corners;
  std::size_t position = 0;  // for messages, see PlyBody::where_at
};

}  // namespace

void parse_ply(std::string_view text, const std::string& name, MeshData& m) {
  PlyHeader h = parse_header(text, name);
  PlyBody body(text, name, h);

  std::vector<double> points;
  std::vector<RawFace> faces;
  bool have_vertices = false;
  for (const PlyElement& e : h.elements) {
    if (e.properties.empty()) continue;  // nothing stored per item
    std::size_t reservable =
        std::min<std::size_t>(e.count, body.remaining() / min_bytes_per_item(e, body.ascii()));
    if (e.name == "vertex") {
      if (have_vertices) body.fail("second 'vertex' element");
      have_vertices = true;
      int axis[3] = {find_property(e, "x", false), find_property(e, "y", false),
                     find_property(e, "z", false)};
      if (axis[0] < 0 || axis[1] < 0 || axis[2] < 0)
        throw Error(ErrorKind::Input, name + ": the vertex element lacks an x, y or z property");
      points.reserve(3 * reservable);
      for (long long i = 0; i < e.count; ++i) {
        std::size_t at = body.position();
        double xyz[3] = {0, 0, 0};
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const PlyProperty& p = e.properties[k];
          int which = static_cast<int>(std::find(axis, axis + 3, static_cast<int>(k)) - axis);
          if (which < 3)
            xyz[which] = body.number(p.type, "vertex coordinate");
          else
            body.skip_property(p);
        }
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
          throw Error(ErrorKind::Input, body.where_at(at) + ": vertex " + std::to_string(i) +
                                            " has a coordinate that is not a finite number");
        points.insert(points.end(), xyz, xyz + 3);
      }
    } else if (e.name == "face") {
      int list = find_property(e, "vertex_indices", true);
      if (list < 0) list = find_property(e, "vertex_index", true);
      if (list < 0)
        throw Error(ErrorKind::Input, name + ": the face element lacks a vertex_indices list");
      faces.reserve(faces.size() + reservable);
      for (long long i = 0; i < e.count; ++i) {
        RawFace f;
        f.position = body.position();
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const PlyProperty& p = e.properties[k];
          if (static_cast<int>(k) != list) {
            body.skip_property(p);
            continue;
          }
          long long n = body.list_count(p);
          f.corners.reserve(static_cast<std::size_t>(n));
          for (long long c = 0; c < n; ++c)
            f.corners.push_back(body.integer(p.type, "vertex index"));
        }
        faces.push_back(std::move(f));
      }
    } else {
      for (long long i = 0; i < e.count; ++i)
        for (const PlyProperty& p : e.properties) body.skip_property(p);
    }
  }

  // Elements may come in any order, so indices are checked once all vertices are known.
  std::size_t num_points = points.size() / 3;
  std::vector<Facet> facets(faces.size());
  FacetSources sources{name, std::vector<long long>(faces.size()), !body.ascii()};
  for (std::size_t i = 0; i < faces.size(); ++i) {
    facets[i].polygons.push_back(make_polygon(faces[i].corners, num_points, 0, [&] {
      return body.where_at(faces[i].position) + ": face " + std::to_string(i);
    }));
    sources.places[i] = static_cast<long long>(faces[i].position);
  }

  install_surface(m, std::move(points), std::move(facets), std::move(sources));
}

void read_ply(const std::string& path, MeshData& m) { parse_ply(read_file(path), path, m); }

}  // namespace tetmesh::io
