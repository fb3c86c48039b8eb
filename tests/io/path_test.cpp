// Global path readers: CSV with and without a header, YAML in both shapes, and bad files.

#include "temp_dir.hpp"

#include <c3to/error.hpp>
#include <c3to/io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace c3to {
namespace {

using ::testing::HasSubstr;

std::string expect_error(const std::string& path) {
  try {
    io::read_global_path(path);
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    return e.what();
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

TEST(PathIo, ReadsCsvWithAndWithoutHeader) {
  test::TempDir dir;
  const GlobalPath plain = io::read_global_path(dir.write("a.csv", "0,0,1\n# comment\n\n 2.5 , -1, 1e1\r\n"));
  ASSERT_EQ(plain.waypoints.size(), 2u);
  EXPECT_EQ(plain.waypoints[1], Vec3(2.5, -1, 10));
  const GlobalPath named = io::read_global_path(dir.write("b.csv", "t,Z,y,x\n0,3,2,1\n1,6,5,4\n"));
  ASSERT_EQ(named.waypoints.size(), 2u);
  EXPECT_EQ(named.waypoints[0], Vec3(1, 2, 3));
  EXPECT_EQ(named.waypoints[1], Vec3(4, 5, 6));
}

TEST(PathIo, ReadsYamlListAndMap) {
  test::TempDir dir;
  const GlobalPath list = io::read_global_path(dir.write("a.yaml", "- [0, 0, 1]\n- [1, 2, 3]\n"));
  ASSERT_EQ(list.waypoints.size(), 2u);
  EXPECT_EQ(list.waypoints[1], Vec3(1, 2, 3));
  const GlobalPath map = io::read_global_path(dir.write("b.yml", "waypoints:\n  - [4, 5, 6]\n"));
  ASSERT_EQ(map.waypoints.size(), 1u);
  EXPECT_EQ(map.waypoints[0], Vec3(4, 5, 6));
}

TEST(PathIo, RejectsBadPathsWithTheirMessage) {
  test::TempDir dir;
  EXPECT_THAT(expect_error(dir.file("missing.csv")), HasSubstr("cannot open"));
  EXPECT_THAT(expect_error(dir.write("a.csv", "1,2,3\n1,2\n")), HasSubstr("a.csv:2: expected 3 comma-separated values (x,y,z), found 2"));
  EXPECT_THAT(expect_error(dir.write("b.csv", "1,2,nan\n")), HasSubstr("b.csv:1: z must be a finite number, found 'nan'"));
  EXPECT_THAT(expect_error(dir.write("c.csv", "a,b,c\n1,2,3\n")), HasSubstr("c.csv:1: header line has no column named 'x'"));
  EXPECT_THAT(expect_error(dir.write("d.csv", "# nothing\n")), HasSubstr("has no waypoints"));
  EXPECT_THAT(expect_error(dir.write("e.csv", "1,,3\n")), HasSubstr("e.csv:1:"));
  EXPECT_THAT(expect_error(dir.write("a.yaml", "- [0, 0]\n")), HasSubstr("a.yaml:1:3: 'waypoints[0]' must be three numbers"));
  EXPECT_THAT(expect_error(dir.write("b.yaml", "points: []\n")), HasSubstr("missing key 'waypoints'"));
  EXPECT_THAT(expect_error(dir.write("c.yaml", "- [0, 0, 1\n")), HasSubstr("malformed YAML"));
  EXPECT_THAT(expect_error(dir.write("d.yaml", "waypoints: 3\n")), HasSubstr("must be a list of [x, y, z] waypoints"));
  EXPECT_THAT(expect_error(dir.write("e.txt", "1,2,3\n")), HasSubstr("unknown path extension '.txt'"));
}

}  // namespace
}  // namespace c3to
