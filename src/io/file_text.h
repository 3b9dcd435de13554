// The whole text of an input file in one buffer, read straight into memory on huge pages.
//
// Why not std::string: a million-point .node is 65 MB. Appending it to a string touched it
// twice (copy from a block buffer, then page faults on 16 000 fresh 4 KiB pages, slow on
// virtual machines: 0.29 s of a 0.6 s read_node). Here the file size is asked first, the
// buffer allocated once on 2 MiB pages and filled by fread directly (0.03 s).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace tetmesh::io::detail {

class FileText {
 public:
  // Reads all of `path`; throws Error{Io} "<path>: cannot open: ..." / "read failed: ...".
  // Files whose size cannot be asked up front (pipes) or that grow meanwhile are read too:
  // the buffer then doubles until the end of the file.
  explicit FileText(const std::string& path);
  std::string_view view() const { return {data_.get(), size_}; }

 private:
  struct Release {
    bool huge = false;
    void operator()(char* p) const noexcept;
  };
  void allocate(std::size_t capacity);
  std::unique_ptr<char, Release> data_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace tetmesh::io::detail
