// A host program's C locale does not reach the library: with LC_ALL=de_DE.UTF-8 (decimal comma)
// switches still parse "1.5" as 1.5, and the -V report and files are those of the "C" locale.
// setlocale is process-wide, so a library that formatted or parsed through it would also race
// with any thread changing it. The locale is compiled by the build with localedef into the
// build tree (tools/setup installs Debian's `locales`): no system-wide configuration needed.
#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "io/c_number.h"
#include "tetmesh/io.h"
#include "tetmesh/options.h"
#include "tetmesh/tetrahedralize.h"

namespace fs = std::filesystem;

namespace {

constexpr const char* kCommaLocale = "de_DE.UTF-8";

class CommaLocale : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Compiled by the build (tests/CMakeLists.txt: localedef into the build tree).
    const fs::path dir = fs::path(TETMESH_BINARY_DIR) / "tests" / "locales";
    ::setenv("LOCPATH", dir.c_str(), 1);
  }
  void TearDown() override { std::setlocale(LC_ALL, "C"); }

  static void use_comma_locale() {
    ASSERT_NE(std::setlocale(LC_ALL, kCommaLocale), nullptr)
        << kCommaLocale << " cannot be loaded from " << std::getenv("LOCPATH")
        << " (target tetmesh_comma_locale: localedef, Debian's locales package)";
    char text[16];
    std::snprintf(text, sizeof text, "%g", 0.5);
    ASSERT_STREQ(text, "0,5");  // the locale really has a decimal comma
  }
};

// Everything the -V run of a point set produces, as text.
std::vector<std::string> verbose_run(const fs::path& dir) {
  tetmesh::MeshData in;
  tetmesh::io::read_node(std::string(TETMESH_SOURCE_DIR) + "/corpora/points/sphere_2000.node", in);
  std::vector<std::string> lines;
  tetmesh::MeshData out =
      tetmesh::tetrahedralize("Vfe", in, [&](std::string_view line) { lines.emplace_back(line); });
  const std::string node = (dir / "sphere.1.node").string();
  tetmesh::io::write_node(node, out, tetmesh::io::WriteOptions{});
  lines.push_back(tetmesh::io::read_file(node));
  return lines;
}

}  // namespace

TEST_F(CommaLocale, SwitchNumbersKeepTheirDecimalPoint) {
  use_comma_locale();
  const tetmesh::Options o = tetmesh::parse_switches("pq1.5a0.25T1e-9");
  EXPECT_EQ(o.min_ratio, 1.5);
  EXPECT_EQ(o.max_volume, 0.25);
  EXPECT_EQ(o.tolerance, 1e-9);
}

TEST_F(CommaLocale, VerboseReportAndFilesAreThoseOfTheCLocale) {
  const fs::path dir = fs::path(TETMESH_BINARY_DIR) / "tests" / "locale_report";
  fs::create_directories(dir);
  const std::vector<std::string> in_c = verbose_run(dir);
  use_comma_locale();
  const std::vector<std::string> in_comma = verbose_run(dir);
  EXPECT_EQ(in_c, in_comma);
  bool report = false;
  for (const std::string& line : in_c) report |= line.find("Smallest dihedral:") != std::string::npos;
  EXPECT_TRUE(report);
  fs::remove_all(dir);
}

// c_number is printf in the "C" locale: the same text for every conversion, precision, width.
TEST_F(CommaLocale, CNumberIsPrintfOfTheCLocale) {
  const double values[] = {0,       0.5,    -0.5,   1,     1.0 / 3, 2.0 / 3 * 1e-7, 123456789.0,
                           1e-300,  1e300,  0.1,    1e-5,  99999.95, 0.000123456, 5e-324};
  for (int pass = 0; pass < 2; ++pass) {
    for (double v : values)
      for (char conversion : {'g', 'e', 'f'})
        for (int precision : {1, 3, 6})
          for (int width : {0, 14}) {
            const std::string format =
                "%" + std::to_string(width) + "." + std::to_string(precision) + conversion;
            char text[400];
            std::setlocale(LC_ALL, "C");
            std::snprintf(text, sizeof text, format.c_str(), v);
            if (pass == 1) use_comma_locale();
            EXPECT_EQ(tetmesh::io::c_number(v, conversion, precision, width), text) << format;
          }
  }
}
