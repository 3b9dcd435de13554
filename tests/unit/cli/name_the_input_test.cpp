#include <gtest/gtest.h>

#include <string>

#include "cli/name_the_input.h"

using tetmesh::Error;
using tetmesh::ErrorKind;
using tetmesh::cli::name_the_input;

TEST(NameTheInput, LeadsAMessageAboutTheWholeInputWithThePath) {
  Error e = name_the_input(
      Error(ErrorKind::Infeasible, "the PLC encloses no volume: every tetrahedron is outside it"),
      "models/points_ascii.ply");
  EXPECT_EQ(e.kind(), ErrorKind::Infeasible);
  EXPECT_EQ(std::string(e.what()),
            "models/points_ascii.ply: the PLC encloses no volume: every tetrahedron is outside it");
  EXPECT_EQ(std::string(name_the_input(Error(ErrorKind::Input, "input points: only 0 point(s)"),
                                       "empty.stl")
                            .what()),
            "empty.stl: input points: only 0 point(s)");
}

TEST(NameTheInput, KeepsMessagesThatNameTheFileAndOtherKinds) {
  const std::string placed = "the PLC intersects itself: facets 2 (bar.poly:14) and 9 (bar.poly:28) cross";
  EXPECT_EQ(std::string(name_the_input(Error(ErrorKind::Infeasible, placed), "in/bar.poly").what()),
            placed);
  EXPECT_EQ(std::string(name_the_input(Error(ErrorKind::Internal, "broken"), "bar.poly").what()),
            "broken");
  EXPECT_EQ(std::string(name_the_input(Error(ErrorKind::Cancelled, "stopped"), "bar.poly").what()),
            "stopped");
}
