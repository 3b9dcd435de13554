// FileText reads whole files into one buffer, on huge pages when big: the bytes must be the
// file's whatever its size, also when the size cannot be asked first (a pipe) and the
// buffer has to grow.
#include "io/file_text.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <thread>

#include "tetgen_format_test_util.h"

namespace tetmesh::io::test {
namespace {

// Bytes that differ from position to position, so a shifted or repeated block shows.
std::string pattern(std::size_t n) {
  std::string s(n, '\0');
  std::uint32_t x = 12345;
  for (char& c : s) {
    x = x * 1103515245u + 12345u;
    c = static_cast<char>(x >> 24);
  }
  return s;
}

TEST(FileText, SmallAndHugePageSizedFilesReadBackExactly) {
  // Around the 2 MiB huge-page size and the ordinary-heap threshold, and empty.
  for (std::size_t n :
       {std::size_t{0}, std::size_t{1}, std::size_t{4095}, (std::size_t{2} << 20) - 1,
        std::size_t{2} << 20, (std::size_t{2} << 20) + 1, std::size_t{9} << 20}) {
    const std::string path = temp_path(std::to_string(n) + ".bin");
    const std::string bytes = pattern(n);
    write_text(path, bytes);
    const detail::FileText file(path);
    EXPECT_EQ(file.view().size(), n);
    EXPECT_TRUE(file.view() == bytes) << n << " bytes";
    EXPECT_EQ(read_file(path), bytes) << n << " bytes";
    std::remove(path.c_str());
  }
}

TEST(FileText, PipeOfUnknownSizeGrowsTheBuffer) {
  const std::string path = temp_path("fifo");
  std::remove(path.c_str());
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  const std::string bytes = pattern((std::size_t{5} << 20) + 77);
  std::thread writer([&] { write_text(path, bytes); });
  const detail::FileText file(path);
  writer.join();
  EXPECT_EQ(file.view().size(), bytes.size());
  EXPECT_TRUE(file.view() == bytes);
  std::remove(path.c_str());
}

TEST(FileText, DirectoryIsAnIoErrorNotAHugeAllocation) {
  // fseek/ftell on an ext4 directory report a size near 2^63.
  const std::string dir = temp_path("dir.node");
  std::remove(dir.c_str());
  ASSERT_EQ(mkdir(dir.c_str(), 0700), 0);
  expect_error(
      [&] {
        MeshData m;
        read_node(dir, m);
      },
      ErrorKind::Io, {dir + ": "});
  expect_error([&] { read_file(dir); }, ErrorKind::Io, {dir + ": "});
  rmdir(dir.c_str());
}

TEST(FileText, MissingFileNamesItself) {
  expect_error([] { detail::FileText file("/nonexistent/dir/x.node"); }, ErrorKind::Io,
               {"/nonexistent/dir/x.node: cannot open:"});
  expect_error(
      [] {
        MeshData m;
        read_node("/nonexistent/dir/x.node", m);
      },
      ErrorKind::Io, {"/nonexistent/dir/x.node: cannot open:"});
}

}  // namespace
}  // namespace tetmesh::io::test
