#include <gtest/gtest.h>

#include "tetmesh/error.h"
#include "tetmesh/options.h"

using tetmesh::Error;
using tetmesh::ErrorKind;
using tetmesh::parse_switches;

TEST(ParseSwitches, EmptyGivesDefaults) {
  auto o = parse_switches("");
  EXPECT_FALSE(o.plc);
  EXPECT_DOUBLE_EQ(o.min_ratio, 2.0);
  EXPECT_DOUBLE_EQ(o.tolerance, 1e-8);
  EXPECT_TRUE(o.jettison);
  EXPECT_EQ(o.order, 1);
}

TEST(ParseSwitches, NumbersGlueToSwitches) {
  auto o = parse_switches("-pq1.414a0.1T1e-10o2S500");
  EXPECT_TRUE(o.plc);
  EXPECT_TRUE(o.quality);
  EXPECT_DOUBLE_EQ(o.min_ratio, 1.414);
  EXPECT_TRUE(o.fixed_volume);
  EXPECT_DOUBLE_EQ(o.max_volume, 0.1);
  EXPECT_DOUBLE_EQ(o.tolerance, 1e-10);
  EXPECT_EQ(o.order, 2);
  EXPECT_EQ(o.max_steiner, 500);
}

TEST(ParseSwitches, LeadingDashOptional) {
  auto a = parse_switches("pq");
  auto b = parse_switches("-pq");
  EXPECT_EQ(a.plc, b.plc);
  EXPECT_EQ(a.quality, b.quality);
}

TEST(ParseSwitches, RepeatedSwitchesCount) {
  auto o = parse_switches("AAYYCCVVV");
  EXPECT_EQ(o.region_attributes, 2);
  EXPECT_EQ(o.no_boundary_split, 2);
  EXPECT_EQ(o.check, 2);
  EXPECT_EQ(o.verbose, 3);
}

TEST(ParseSwitches, VolumeSwitchTwice) {
  auto o = parse_switches("pa0.5a");
  EXPECT_TRUE(o.fixed_volume);
  EXPECT_TRUE(o.varying_volume);
  EXPECT_DOUBLE_EQ(o.max_volume, 0.5);
  auto p = parse_switches("paa2");
  EXPECT_TRUE(p.fixed_volume);
  EXPECT_TRUE(p.varying_volume);
  EXPECT_DOUBLE_EQ(p.max_volume, 2.0);
}

TEST(ParseSwitches, ExponentOnlyWithDigits) {
  // 'e' after a number is the edges switch unless digits follow it.
  auto o = parse_switches("q1.4e");
  EXPECT_DOUBLE_EQ(o.min_ratio, 1.4);
  EXPECT_TRUE(o.edges);
  auto p = parse_switches("a1e2");
  EXPECT_DOUBLE_EQ(p.max_volume, 100.0);
  EXPECT_FALSE(p.edges);
}

TEST(ParseSwitches, EverySwitchLetterSetsItsField) {
  auto o = parse_switches("iYMdzjfengGOBNEFIQvh");
  EXPECT_TRUE(o.insert_points);
  EXPECT_TRUE(o.no_merge);
  EXPECT_TRUE(o.detect_intersections);
  EXPECT_TRUE(o.zero_index);
  EXPECT_TRUE(o.all_faces && o.edges && o.neighbors);
  EXPECT_TRUE(o.medit && o.gid && o.geomview);
  EXPECT_TRUE(o.no_boundary_markers && o.no_node && o.no_ele && o.no_face && o.no_iteration);
  EXPECT_TRUE(o.quiet && o.version && o.help);
  EXPECT_FALSE(parse_switches("J").jettison);
}

TEST(ParseSwitches, VtkAndGmshOutputSwitches) {
  EXPECT_EQ(parse_switches("k").vtk, 1);
  EXPECT_EQ(parse_switches("kk").vtk, 2);
  EXPECT_EQ(parse_switches("kkk").vtk, 2);
  EXPECT_EQ(parse_switches("pkAk").vtk, 2);
  auto g = parse_switches("G");
  EXPECT_TRUE(g.gid && !g.gmsh);
  auto gg = parse_switches("GG");  // both would be xxx.1.msh: gmsh replaces Gid
  EXPECT_TRUE(gg.gmsh && !gg.gid);
  auto split = parse_switches("GpG");
  EXPECT_TRUE(split.gmsh && !split.gid);
  EXPECT_EQ(parse_switches("p").vtk, 0);
  EXPECT_FALSE(parse_switches("p").gmsh);
}

void expect_usage_error(const char* switches, const char* fragment) {
  try {
    parse_switches(switches);
    FAIL() << "no error for " << switches;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(ParseSwitches, ErrorsNameTheCharacter) {
  expect_usage_error("pqx", "switch 'x'");
  expect_usage_error("o3", "switch 'o'");
  expect_usage_error("T", "switch 'T'");
  expect_usage_error("q-1", "switch 'q'");
  expect_usage_error("a0", "switch 'a'");
  expect_usage_error("a1a2", "twice");
  expect_usage_error("pr", "-p and -r");
  expect_usage_error("q1e999", "out of range");
  expect_usage_error("p7", "switch '7'");
}
