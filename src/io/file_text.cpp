#include "io/file_text.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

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
  // generic_category().message is strerror without its shared buffer (safe on any thread).
  if (!f)
    throw Error(ErrorKind::Io, path + ": cannot open: " + std::generic_category().message(errno));
  // The size from the file system, not fseek/ftell: those report nonsense for directories
  // (ext4 gives ~2^63), and a pipe has none (0: the buffer grows instead).
  std::error_code size_error;
  const std::uintmax_t size = std::filesystem::file_size(path, size_error);
  const std::size_t expected = size_error ? 0 : static_cast<std::size_t>(size);
  // One byte more than the size: a full buffer then means the file grew, never "exactly full".
  allocate(expected + 1);
  for (;;) {
    size_ += std::fread(data_.get() + size_, 1, capacity_ - size_, f.get());
    if (size_ < capacity_) break;
    allocate(2 * capacity_);
  }
  if (std::ferror(f.get()))
    throw Error(ErrorKind::Io, path + ": read failed: " + std::generic_category().message(errno));
}

}  // namespace tetmesh::io::detail
