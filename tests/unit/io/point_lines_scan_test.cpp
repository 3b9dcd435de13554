// The fast point-line scan under big .node reads: wherever it succeeds it must give exactly
// what the TextReader loop gives, and wherever it refuses, the TextReader loop must still name
// the problem with the right line, also in the half the second thread scanned.
#include "io/point_lines_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "io/format_checks.h"
#include "io/node_list.h"
#include "io/text_reader.h"
#include "io/text_writer.h"
#include "tetgen_format_test_util.h"
#include "unit/delaunay/point_sets.h"

namespace tetmesh::io::test {
namespace {

// A .node text of n points with a bit of everything the format allows between them.
std::string node_text(std::size_t n, int num_attributes, bool markers, std::uint64_t seed) {
  ::tetmesh::testing::Random r(seed);
  std::string t = "# header comment\n" + std::to_string(n) + " 3 " +
                  std::to_string(num_attributes) + " " + (markers ? "1" : "0") + "\n";
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t pick = r.next() % 16;
    if (pick == 0) t += "# a comment line\n";
    if (pick == 1) t += "\n  \t\n";
    t += std::to_string(i + 1);
    for (int k = 0; k < 3 + num_attributes; ++k) {
      const double x = (static_cast<double>(r.next() % 2000001) - 1e6) * 1e-3 / 7.0;
      t += (pick == 2 ? "\t" : "  ") + format_double(k == 1 && pick == 3 ? -1e-300 * x : x);
    }
    if (markers) t += " " + std::to_string(static_cast<int>(r.next() % 5) - 2);
    if (pick == 4) t += "   # trailing comment";
    t += pick == 5 ? "\r\n" : "\n";
  }
  return t;
}

// The reference: every point through TextReader (the list is read as part 1 of a .poly).
detail::NodeList read_slowly(const std::string& text) {
  TextReader r(text, "ref.node");
  return detail::read_node_list(r, /*rest_is_points=*/false);
}

void expect_same_list(const detail::NodeList& a, const detail::NodeList& b) {
  EXPECT_EQ(a.first_number, b.first_number);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.num_attributes, b.num_attributes);
  EXPECT_EQ(a.attributes, b.attributes);
  EXPECT_EQ(a.markers, b.markers);
}

TEST(PointLinesScan, SameListsAsTheTextReaderOnOneAndTwoThreads) {
  // 120 000 points are read on two threads (>= 100 000 on two cores), 5 000 on one.
  struct Case {
    std::size_t n;
    int na;
    bool markers;
  };
  for (const Case& c : {Case{1, 0, false}, Case{5000, 0, true}, Case{5000, 2, false},
                        Case{120000, 0, false}, Case{120000, 2, true}}) {
    const std::string text = node_text(c.n, c.na, c.markers, c.n + c.na + c.markers);
    TextReader r(text, "fast.node");
    const detail::NodeList fast = detail::read_node_list(r, /*rest_is_points=*/true);
    EXPECT_TRUE(r.at_end());
    expect_same_list(fast, read_slowly(text));
    EXPECT_EQ(fast.points.size(), 3 * c.n);
  }
}

TEST(PointLinesScan, ScansBothHalvesAndJoinsThemInOrder) {
  const std::string text = node_text(3000, 1, true, 9);
  const std::string body = text.substr(text.find('\n', text.find("3000 3")) + 1);
  detail::ScannedPoints one, two;
  ASSERT_TRUE(detail::scan_point_lines(body, 1, true, one));
  ASSERT_TRUE(detail::scan_point_lines_parallel(body, 1, true, two));
  EXPECT_EQ(one.count, 3000u);
  EXPECT_EQ(two.count, 3000u);
  EXPECT_EQ(one.first_number, 1);
  EXPECT_EQ(two.first_number, 1);
  EXPECT_EQ(one.points, two.points);
  EXPECT_EQ(one.attributes, two.attributes);
  EXPECT_EQ(one.markers, two.markers);
}

TEST(PointLinesScan, HalvesThatDoNotNumberOnAreRefused) {
  // Each half is consecutive by itself; together they skip from 2 to 5.
  const std::string body = "1 0 0 0\n2 0 0 1\n5 1 0 0\n6 1 1 1\n";
  detail::ScannedPoints one, two;
  EXPECT_FALSE(detail::scan_point_lines(body, 0, false, one));
  EXPECT_FALSE(detail::scan_point_lines_parallel(body, 0, false, two));
}

TEST(PointLinesScan, RefusesWhatTheTextReaderReadsDifferentlyOrRejects) {
  for (const char* line : {"1 +1 2 3\n", "1.0 1 2 3\n", "1 1 2 3 4\n", "1 1 2\n", "1 1x 2 3\n",
                           "1 1 2 inf\n", "1 1 2 nan\n", "1 1e999 2 3\n", "3000000000 1 2 3\n",
                           "1 1 2 3#\n2 0x1 2 3\n", "1 1,5 2 3\n"}) {
    detail::ScannedPoints p;
    EXPECT_FALSE(detail::scan_point_lines(line, 0, false, p)) << line;
  }
  // Accepted as they are: the TextReader reads them the same way.
  for (const char* line : {"1 1 2 3#x\n", "1 1 2 3", "1\t-0 2e-3 .5\r\n", "\n\n1 1 2 3\n\n"}) {
    detail::ScannedPoints p;
    EXPECT_TRUE(detail::scan_point_lines(line, 0, false, p)) << line;
    EXPECT_EQ(p.count, 1u) << line;
  }
}

TEST(PointLinesScan, ValuesTheScanRefusesStillReadThroughTheTextReader) {
  // '+' signs and "2.0" as a point number are fine for TetGen-format readers.
  MeshData m;
  parse_node("2 3 0 1\n1 +1 2 3 1.0\n2.0 4 5 6 0\n", "plus.node", m);
  EXPECT_EQ(m.points, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(m.point_markers, (std::vector<int>{1, 0}));
}

TEST(PointLinesScan, ErrorsInTheSecondHalfNameTheirLine) {
  const std::size_t n = 110000;
  const std::string good = node_text(n, 0, false, 4);
  // Break a line in the last quarter: a bad coordinate, then a number out of sequence.
  const std::size_t at = good.find("\n100000");
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(good.begin(), good.begin() + at + 1, '\n'));
  std::string bad = good;
  bad.insert(at + 8, "q");
  expect_input_error(parse_node, bad, "big.node",
                     {"big.node:" + std::to_string(line) + ":", "coordinate"});
  // A number out of sequence there: the fast scan refuses, the TextReader loop takes the
  // points in file order (as TetGen does) and warns with the line.
  std::string skipped = good;
  skipped.replace(at + 1, 6, "100001");
  MeshData fast, slow;
  std::vector<std::string> warnings;
  parse_node(skipped, "big.node", slow, warnings);
  parse_node(good, "big.node", fast);
  EXPECT_EQ(slow.points, fast.points);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("big.node:" + std::to_string(line) + ":"), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[0].find("out of sequence"), std::string::npos) << warnings[0];
  expect_input_error(parse_node, good + "110001 0 0 0\n", "big.node",
                     {"unexpected data after the points"});
  expect_input_error(parse_node, good.substr(0, good.rfind("\n109999") + 1), "big.node",
                     {"unexpected end of file", "of 110000 points read"});
}

TEST(PointLinesScan, NegativePointNumbersAreTreatedAsByTheTextReader) {
  // Found in review: "no line yet" was first_number < 0, so each negative number restarted the
  // numbering in the fast scan. A negative first number is an error; a later one is out of
  // sequence, which the TextReader loop accepts with a warning (the fast scan refuses it).
  expect_input_error(parse_node, "3 3 0 0\n-7 0 0 0\n-9 1 0 0\n1 0 1 0\n", "neg.node",
                     {"neg.node:2:", "-7"});
  expect_input_error(parse_node, "3 3 0 0\n-1 0 0 0\n0 1 0 0\n1 0 1 0\n", "neg.node",
                     {"neg.node:2:", "-1"});
  // In the second thread's half: an extra line numbered -77777 first in it, the last one gone.
  const std::size_t n = 200000;
  const std::string good = node_text(n, 0, false, 6);
  const std::size_t mid = good.find('\n', good.size() / 2) + 1;
  std::string bad = good.substr(0, mid) + "-77777 0 0 0\n" + good.substr(mid);
  bad.erase(bad.rfind("\n200000") + 1);
  MeshData m;
  std::vector<std::string> warnings;
  parse_node(bad, "big.node", m, warnings);
  EXPECT_EQ(m.num_points(), n);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("point number -77777"), std::string::npos) << warnings[0];
}

// Outcome of a parse: the points, or the error message.
std::string outcome(const std::string& text, bool rest_is_points) {
  try {
    TextReader r(text, "m.node");
    const detail::NodeList list = detail::read_node_list(r, rest_is_points);
    detail::expect_end_of_text(r, "the points the header declares");
    std::string s = "first " + std::to_string(list.first_number) + ":";
    for (double x : list.points) s += " " + format_double(x);
    for (double x : list.attributes) s += " a" + format_double(x);
    for (int k : list.markers) s += " m" + std::to_string(k);
    return s;
  } catch (const Error& e) {
    return std::string("error: ") + e.what();
  }
}

TEST(PointLinesScan, HugeDeclaredCountsAllocateNothingBig) {
  // Found by fuzz_node: the two-thread scan sized the second half's attributes by the header.
  for (const char* header : {"100000 3 2000000000 0\n", "2000000000 3 100000 1\n"}) {
    std::string text = header;
    for (int i = 1; i <= 2000; ++i) text += std::to_string(i) + " 0 0 0\n";
    expect_input_error(parse_node, text, "huge.node", {"huge.node:2:", "point attribute"});
  }
}

TEST(PointLinesScan, RandomlyDamagedTextsReadAsByTheTextReader) {
  // Small fuzzing in the test: bytes of a valid text replaced, inserted or deleted; the scan
  // path must give the TextReader's points or its exact error message, and a two-thread scan
  // the one-thread scan's answer.
  const char kAlphabet[] = "0123456789 \t\r\n#+-.eE,x";
  ::tetmesh::testing::Random r(77);
  int refused = 0;
  for (int round = 0; round < 4000; ++round) {
    const int na = static_cast<int>(r.next() % 2);
    const bool markers = r.next() % 2 == 0;
    std::string text = node_text(2 + r.next() % 6, na, markers, round);
    const int edits = 1 + static_cast<int>(r.next() % 3);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = r.next() % text.size();
      const char c = kAlphabet[r.next() % (sizeof kAlphabet - 1)];
      switch (r.next() % 3) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.insert(at, 1, c);
          break;
        default:
          text.erase(at, 1);
          break;
      }
    }
    const std::string slow = outcome(text, false);
    ASSERT_EQ(outcome(text, true), slow) << "text:\n" << text;
    if (slow.rfind("error", 0) == 0) ++refused;

    const std::size_t header_end = text.find('\n');
    if (header_end == std::string::npos) continue;
    const std::string body = text.substr(header_end + 1);
    detail::ScannedPoints one, two;
    const bool one_ok = detail::scan_point_lines(body, na, markers, one);
    ASSERT_EQ(detail::scan_point_lines_parallel(body, na, markers, two), one_ok) << body;
    if (one_ok) {
      EXPECT_EQ(two.count, one.count);
      EXPECT_EQ(two.first_number, one.first_number);
      EXPECT_EQ(two.points, one.points);
      EXPECT_EQ(two.attributes, one.attributes);
      EXPECT_EQ(two.markers, one.markers);
    }
  }
  // Both outcomes happen often enough to mean something.
  EXPECT_GT(refused, 400);
  EXPECT_LT(refused, 3600);
}

}  // namespace
}  // namespace tetmesh::io::test
