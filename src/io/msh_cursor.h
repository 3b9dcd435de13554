// MshCursor — reads a gmsh .msh file, whose text parts (section names, the $MeshFormat line,
// MSH 2.2 counts) and number parts (ascii tokens, or binary values in a binary file) interleave.
//
// Every read is bounds-checked and throws Error{Input}. Positions are byte offsets; a message
// names the line ("x.msh:12: ...") in an ascii file and the byte ("x.msh: byte 345: ...") in a
// binary one, where lines mean nothing. Line numbers are counted only when a message is made,
// so good input pays nothing for them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/binary_cursor.h"

namespace tetmesh::io {

class MshCursor {
 public:
  MshCursor(std::string_view data, std::string name);

  // From now on numbers are binary: ints 4 bytes, size_t `size_bytes` (4 or 8), reals 8.
  void set_binary(Endian endian, int size_bytes);
  bool binary() const { return binary_; }
  int size_bytes() const { return size_bytes_; }

  // --- text, in either kind of file -------------------------------------------------------
  // Skips white space; true when nothing but white space is left.
  bool at_end();
  // The next white-space separated token; fails "file ends where <what> was expected".
  std::string_view token(const char* what);
  // Consumes blanks and the end of the current line; fails when other text is left on it.
  void end_line(const char* what);
  // Moves past the next '\n' (or to the end).
  void skip_line();
  // Moves past the next occurrence of `text`; false (and no move) when there is none.
  bool skip_past(std::string_view text);
  // A count written as text even in a binary file (MSH 2.2's node and element counts).
  std::uint64_t text_count(const char* what);
  // A "double-quoted" string (text in either kind of file), without its quotes.
  std::string_view quoted_text(const char* what);
  // Four raw bytes as an int in the given byte order (the binary endianness marker).
  std::uint32_t raw_u32(Endian endian, const char* what);

  // --- numbers: ascii tokens, or binary values once set_binary was called -----------------
  int integer(const char* what);         // int (binary: 4 bytes)
  std::uint64_t size(const char* what);  // size_t, never negative (binary: size_bytes)
  double real(const char* what);         // finite double (binary: 8 bytes)
  // Steps over `count` values of `bytes` bytes each (ascii: `count` tokens).
  void skip_values(std::uint64_t count, std::size_t bytes, const char* what);

  std::size_t offset() const { return pos_; }
  // Where the last token or value began.
  std::size_t last() const { return last_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  const std::string& name() const { return name_; }

  // "x.msh:12" (ascii) or "x.msh: byte 345" (binary) for a byte offset.
  std::string where(std::size_t offset) const;
  // The lines of byte offsets (ascii files), in one pass over the text when they come in file
  // order, as the elements' offsets do.
  std::vector<long long> lines_of(const std::vector<long long>& offsets) const;
  [[noreturn]] void fail(const std::string& message) const { fail_at(last_, message); }
  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const;

 private:
  long long ascii_integer(const char* what);
  std::uint64_t binary_unsigned(std::size_t bytes, const char* what);

  std::string_view data_;
  std::string name_;
  std::size_t pos_ = 0;
  std::size_t last_ = 0;
  bool binary_ = false;
  Endian endian_ = Endian::Little;
  int size_bytes_ = 8;
};

}  // namespace tetmesh::io
