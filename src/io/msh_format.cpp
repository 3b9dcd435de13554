// gmsh .msh, versions 2.2 and 4.1, ascii and binary: "$Name ... $EndName" sections after a
// "$MeshFormat version file-type data-size" header (binary files then hold the int 1, which
// tells the byte order). We read $Nodes, $Elements, $PhysicalNames (for the values tetmesh -GG
// gives its groups) and, in 4.1, $Entities (for the physical tags); every other section is
// stepped over by its $End line. The sections' contents are
// read by msh2_sections.cpp and msh4_sections.cpp into an MshMesh (msh_mesh.h).
#include <charconv>
#include <string>

#include "io/file_text.h"
#include "io/msh_sections.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {
namespace {

struct MshHeader {
  int version = 0;  // 2 (2.0-2.2) or 4 (4.1)
  bool binary = false;
};

std::string shown(std::string_view token) {
  std::string s(token.substr(0, 40));
  for (char& ch : s)
    if (static_cast<unsigned char>(ch) < 32 || static_cast<unsigned char>(ch) > 126) ch = '?';
  return "'" + s + "'";
}

MshHeader read_header(MshCursor& c) {
  if (c.at_end()) c.fail_at(0, "empty file; a gmsh .msh file begins with $MeshFormat");
  std::string_view first = c.token("$MeshFormat");
  if (first == "$NOD" || first == "$PTS")
    c.fail("this is the MSH 1.0 format; tetmesh reads MSH 2.2 and 4.1 (gmsh -format msh41)");
  if (first != "$MeshFormat")
    c.fail("not a gmsh .msh file: it must begin with $MeshFormat, not " + shown(first));

  std::string_view v = c.token("the version number");
  double version = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), version);
  MshHeader h;
  if (ec == std::errc() && p == v.data() + v.size() &&
      (version == 2.0 || version == 2.1 || version == 2.2))
    h.version = 2;
  else if (v == "4.1")
    h.version = 4;
  else if (v == "4" || v == "4.0")
    c.fail("MSH version 4.0 is not read; tetmesh reads 2.2 and 4.1 (gmsh -format msh41)");
  else
    c.fail("unknown MSH version " + shown(v) + "; tetmesh reads 2.2 and 4.1");

  int file_type = c.integer("the file type");
  if (file_type != 0 && file_type != 1)
    c.fail("file type " + std::to_string(file_type) + " is neither 0 (ascii) nor 1 (binary)");
  int data_size = c.integer("the data size");
  h.binary = file_type == 1;
  if (h.binary) {
    if (h.version == 2 && data_size != 8)
      c.fail("binary MSH 2.2 with data-size " + std::to_string(data_size) +
             ": only 8-byte reals are read");
    if (h.version == 4 && data_size != 4 && data_size != 8)
      c.fail("binary MSH 4.1 with data-size " + std::to_string(data_size) +
             ": its size_t must be 4 or 8 bytes");
    c.end_line("the $MeshFormat line");
    std::size_t at = c.offset();
    std::uint32_t one = c.raw_u32(Endian::Little, "the endianness marker (the int 1)");
    Endian endian = Endian::Little;
    if (one != 1) {
      if (one != 0x01000000u)
        c.fail_at(at, "the endianness marker reads " + std::to_string(one) +
                          " in either byte order, not the int 1; the file is not binary MSH");
      endian = Endian::Big;
    }
    c.set_binary(endian, h.version == 4 ? data_size : 8);
  } else if (data_size <= 0) {
    c.fail("data size " + std::to_string(data_size) + " is not positive");
  }
  std::string_view end = c.token("$EndMeshFormat");
  if (end != "$EndMeshFormat") c.fail("expected $EndMeshFormat, found " + shown(end));
  return h;
}

void expect_end(MshCursor& c, std::string_view section) {
  std::string want = "$End" + std::string(section.substr(1));
  std::string_view got = c.token(want.c_str());
  if (got != want)
    c.fail("expected " + want + ", found " + shown(got) + " (a count in " + std::string(section) +
           " does not match its items)");
}

}  // namespace

void parse_msh(std::string_view text, const std::string& name, MeshData& m, MshTet10 tet10) {
  MshCursor c(text, name);
  const MshHeader h = read_header(c);
  MshMesh mesh(c, tet10);
  MshPhysicalTags physical;
  MshNamedValues names;
  std::vector<MshBlock> blocks;
  bool have_elements = false;

  while (!c.at_end()) {
    std::string_view s = c.token("a section name");
    std::size_t at = c.last();
    if (s.size() < 2 || s[0] != '$') c.fail("expected a section name ($Name), found " + shown(s));
    if (s.substr(0, 4) == "$End") c.fail(shown(s) + " ends a section that was never begun");
    bool binary_data = h.binary && h.version == 4;  // 2.2 counts stay text
    if (s == "$MeshFormat") {
      c.fail("a second $MeshFormat section");
    } else if (s == "$Nodes") {
      if (mesh.have_nodes()) c.fail("a second $Nodes section");
      if (binary_data) c.end_line("$Nodes");
      if (h.version == 2)
        read_msh2_nodes(c, mesh);
      else
        read_msh4_nodes(c, mesh);
    } else if (s == "$Elements") {
      if (!mesh.have_nodes()) c.fail("$Elements before $Nodes: elements refer to nodes");
      if (have_elements) c.fail("a second $Elements section");
      have_elements = true;
      if (binary_data) c.end_line("$Elements");
      if (h.version == 2)
        read_msh2_elements(c, mesh);
      else
        read_msh4_elements(c, mesh, blocks);
    } else if (s == "$PhysicalNames") {
      read_msh_physical_names(c, names);
    } else if (s == "$Entities" && h.version == 4) {
      if (binary_data) c.end_line("$Entities");
      read_msh4_entities(c, physical);
    } else {
      // $Comments, $Periodic, $NodeData ...: not used. Their end is found by
      // its name, which also steps over binary data.
      std::string end = "$End" + std::string(s.substr(1));
      if (!c.skip_past(end)) c.fail_at(at, "section " + shown(s) + " has no " + end + " line");
      continue;
    }
    expect_end(c, s);
  }
  if (!mesh.have_nodes()) c.fail_at(text.size(), "no $Nodes section");

  // 4.1: elements of an entity in a physical group take its (first) physical tag.
  for (const MshBlock& b : blocks) {
    auto it = physical.find({b.dim, b.entity});
    if (it == physical.end()) continue;
    if (b.tets)
      mesh.set_tet_markers(b.begin, b.end, it->second);
    else
      mesh.set_facet_markers(b.begin, b.end, it->second);
  }
  mesh.install(m, names);
}

void read_msh(const std::string& path, MeshData& m, MshTet10 tet10) {
  const detail::FileText file(path);
  parse_msh(file.view(), path, m, tet10);
}

}  // namespace tetmesh::io
