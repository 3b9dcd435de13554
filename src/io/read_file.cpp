#include "io/file_text.h"
#include "memory/huge_pages.h"
#include "tetmesh/io.h"

namespace tetmesh::io {

// The readers parse a FileText directly; this copy is for callers that want to keep the text.
// The string is reserved and advised before the copy so that it lands on huge pages too.
std::string read_file(const std::string& path) {
  const detail::FileText file(path);
  std::string text;
  text.reserve(file.view().size());
  memory::advise_huge_pages(text.data(), text.capacity());
  text.assign(file.view());
  return text;
}

}  // namespace tetmesh::io
