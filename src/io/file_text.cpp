#include "io/file_text.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "memory/huge_pages.h"
#include "tetmesh/error.h"

namespace tetmesh::io::detail {

void FileText::Release::operator()(char* p) const noexcept {
  if (huge)
    memory::free_huge(p);
  else
    delete[] p;
}

void FileText::allocate(std::size_t capacity) {
  // Small files stay on the ordinary heap: a huge-page-aligned block would waste 2 MiB each.
  const bool huge = capacity >= memory::kHugePageBytes;
  std::unique_ptr<char, Release> fresh(
      huge ? static_cast<char*>(memory::allocate_huge(capacity)) : new char[capacity],
      Release{huge});
  if (size_ > 0) std::memcpy(fresh.get(), data_.get(), size_);
  data_ = std::move(fresh);
  capacity_ = capacity;
}

FileText::FileText(const std::string& path) : data_(nullptr, Release{}) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw Error(ErrorKind::Io, path + ": cannot open: " + std::strerror(errno));
  std::size_t expected = 0;
  if (std::fseek(f.get(), 0, SEEK_END) == 0) {
    const long size = std::ftell(f.get());
    if (size > 0) expected = static_cast<std::size_t>(size);
    std::rewind(f.get());
  }
  // One byte more than the size: a full buffer then means the file grew, never "exactly full".
  allocate(expected + 1);
  for (;;) {
    size_ += std::fread(data_.get() + size_, 1, capacity_ - size_, f.get());
    if (size_ < capacity_) break;
    allocate(2 * capacity_);
  }
  if (std::ferror(f.get()))
    throw Error(ErrorKind::Io, path + ": read failed: " + std::strerror(errno));
}

}  // namespace tetmesh::io::detail
