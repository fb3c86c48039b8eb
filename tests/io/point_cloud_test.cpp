// Point-cloud readers: round trips through every writer, and each malformed file rejected with
// a message that names the file and the problem.

#include "temp_dir.hpp"

#include <c3to/error.hpp>
#include <c3to/io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace c3to {
namespace {

using ::testing::HasSubstr;

PointCloud random_cloud(std::size_t n, bool with_intensity, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    // float32 values, so that every format can hold them exactly
    cloud.points.emplace_back(static_cast<float>(u(rng)), static_cast<float>(u(rng)), static_cast<float>(u(rng)));
    if (with_intensity) cloud.intensities.push_back(static_cast<float>(u(rng) + 50.0));
  }
  return cloud;
}

void expect_same(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.intensities.size(), b.intensities.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.points[i], b.points[i]) << "point " << i;
    if (!a.intensities.empty()) EXPECT_EQ(a.intensities[i], b.intensities[i]) << "intensity " << i;
  }
}

std::string expect_error(const std::string& path) {
  try {
    io::read_point_cloud(path);
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    return e.what();
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

TEST(PointCloudIo, PcdRoundTripsInEveryEncoding) {
  test::TempDir dir;
  for (bool intensity : {false, true}) {
    const PointCloud cloud = random_cloud(1000, intensity, 7);
    for (auto enc : {io::PcdEncoding::kAscii, io::PcdEncoding::kBinary, io::PcdEncoding::kBinaryCompressed}) {
      const std::string path = dir.file("c" + std::to_string(int(enc)) + ".pcd");
      io::write_pcd(path, cloud, enc);
      expect_same(cloud, io::read_point_cloud(path));
    }
  }
}

TEST(PointCloudIo, PlyRoundTripsInEveryEncoding) {
  test::TempDir dir;
  for (bool intensity : {false, true}) {
    const PointCloud cloud = random_cloud(500, intensity, 8);
    for (auto enc : {io::PlyEncoding::kAscii, io::PlyEncoding::kBinaryLittleEndian, io::PlyEncoding::kBinaryBigEndian}) {
      const std::string path = dir.file("c" + std::to_string(int(enc)) + ".ply");
      io::write_ply(path, cloud, enc);
      expect_same(cloud, io::read_point_cloud(path));
    }
  }
}

TEST(PointCloudIo, XyzRoundTripsPlainAndBzip2) {
  test::TempDir dir;
  PointCloud cloud = random_cloud(2000, false, 9);
  cloud.points[3] = Vec3(0.1, -1e-300, 123456.789);  // doubles survive the text form exactly
  for (const char* name : {"scan.xyz", "scan.dat.bz2"}) {
    io::write_xyz(dir.file(name), cloud);
    expect_same(cloud, io::read_point_cloud(dir.file(name)));
  }
  const PointCloud with_intensity = random_cloud(10, true, 10);
  io::write_xyz(dir.file("i.txt"), with_intensity);
  expect_same(with_intensity, io::read_point_cloud(dir.file("i.txt")));
}

TEST(PointCloudIo, PcdReadsOtherTypesPaddingAndComments) {
  test::TempDir dir;
  const std::string path = dir.write("mixed.pcd",
                                     "# comment\nVERSION .7\nFIELDS x y z rgb normal intensity\nSIZE 8 8 8 4 4 2\n"
                                     "TYPE F F F U F U\nCOUNT 1 1 1 1 3 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                                     "POINTS 2\nDATA ascii\n1.5 2 3 0 0 0 1 7\n-4 5e-1 +6 1 0 1 0 65535\n");
  const PointCloud c = io::read_point_cloud(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1], Vec3(-4, 0.5, 6));
  EXPECT_EQ(c.intensities[1], 65535.0f);
}

TEST(PointCloudIo, ReadsOctomapStyleScanText) {
  test::TempDir dir;
  const std::string path = dir.write("scan.dat", "# header\n-0.0434742 -4.82982 0.499645\r\n\n0.0295245,-4.82834,0.541775\n");
  const PointCloud c = io::read_point_cloud(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c.points[1].y(), -4.82834);
  EXPECT_TRUE(c.intensities.empty());
}

const char* kPcdHeader = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n";

TEST(PointCloudIo, RejectsPcdWhoseFieldCountDoesNotMatchItsData) {
  test::TempDir dir;
  EXPECT_THAT(expect_error(dir.write("a.pcd", std::string(kPcdHeader) + "DATA ascii\n1 2 3 4\n5 6 7 8\n")),
              HasSubstr("4 values, but the header's fields need 3"));
  // Binary data written with an intensity field that the header does not declare.
  std::string binary = std::string(kPcdHeader) + "DATA binary\n" + std::string(2 * 16, '\0');
  EXPECT_THAT(expect_error(dir.write("b.pcd", binary)), HasSubstr("holds 32 bytes but the header's 2 points of 12 bytes need 24"));
  EXPECT_THAT(expect_error(dir.write("c.pcd", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n")),
              HasSubstr("FIELDS names 3 fields but SIZE gives 2 sizes"));
}

TEST(PointCloudIo, RejectsMalformedPcdHeadersAndData) {
  test::TempDir dir;
  EXPECT_THAT(expect_error(dir.write("d.pcd", std::string(kPcdHeader) + "DATA ascii\n1 2 3\n")), HasSubstr("ends after 1 of the header's 2 points"));
  EXPECT_THAT(expect_error(dir.write("e.pcd", std::string(kPcdHeader) + "DATA ascii\n1 2 3\n1 x 3\n")), HasSubstr("e.pcd:11: field 'y' is not a number: 'x'"));
  EXPECT_THAT(expect_error(dir.write("f.pcd", "FIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n")), HasSubstr("must include x, y and z"));
  EXPECT_THAT(expect_error(dir.write("g.pcd", std::string(kPcdHeader))), HasSubstr("ends before its DATA line"));
  EXPECT_THAT(expect_error(dir.write("h.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nWIDTH 1\nDATA ascii\n")), HasSubstr("TYPE of field 'z' must be F, I or U"));
  EXPECT_THAT(expect_error(dir.write("i.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nPOINTS 2\nDATA ascii\n")), HasSubstr("POINTS 2 but WIDTH * HEIGHT = 3"));
  EXPECT_THAT(expect_error(dir.write("j.pcd", std::string(kPcdHeader) + "DATA binary_compressed\n\x05")), HasSubstr("shorter than its 8-byte size header"));
  std::string claims(8, '\0');
  const std::uint32_t sizes[2] = {4, 24};
  std::memcpy(claims.data(), sizes, 8);
  EXPECT_THAT(expect_error(dir.write("k.pcd", std::string(kPcdHeader) + "DATA binary_compressed\n" + claims + "\xff\xff\xff\xff")),
              HasSubstr("corrupt (LZF decompression failed)"));
  EXPECT_THAT(expect_error(dir.write("l.pcd", std::string(kPcdHeader) + "WIBBLE 3\nDATA ascii\n")), HasSubstr("unknown PCD header key 'WIBBLE'"));
}

TEST(PointCloudIo, RejectsPlyWithMissingVertexCountAndOtherFaults) {
  test::TempDir dir;
  const std::string props = "property float x\nproperty float y\nproperty float z\nend_header\n";
  EXPECT_THAT(expect_error(dir.write("a.ply", "ply\nformat ascii 1.0\nelement vertex\n" + props + "1 2 3\n")),
              HasSubstr("a.ply:3: 'element vertex' needs a name and a count"));
  EXPECT_THAT(expect_error(dir.write("b.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + props + "1 2 3\n4 5 6\n")),
              HasSubstr("ends after 2 of the header's 3 vertices"));
  EXPECT_THAT(expect_error(dir.write("c.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 2\n" + props + std::string(20, '\0'))),
              HasSubstr("binary data ends early"));
  EXPECT_THAT(expect_error(dir.write("d.ply", "plyx\n")), HasSubstr("not a PLY file"));
  EXPECT_THAT(expect_error(dir.write("e.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n")),
              HasSubstr("must have properties x, y and z"));
  EXPECT_THAT(expect_error(dir.write("f.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + props + "1 2 3 4\n")),
              HasSubstr("f.ply:8: vertex line has 4 values, the header's properties need 3"));
  EXPECT_THAT(expect_error(dir.write("g.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\n" + props + "1 2 3\n")),
              HasSubstr("declares 99999999999 vertices but only"));
}

TEST(PointCloudIo, ReadsPlyVerticesAfterOtherElementsAndSkipsFaces) {
  test::TempDir dir;
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement camera 1\nproperty list uchar int ids\n"
                    "element vertex 1\nproperty double x\nproperty double y\nproperty double z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const unsigned char list[] = {2, 1, 0, 0, 0, 2, 0, 0, 0};
  ply.append(reinterpret_cast<const char*>(list), sizeof(list));
  const double xyz[3] = {1.25, -2.5, 1e10};
  ply.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  const PointCloud c = io::read_point_cloud(dir.write("v.ply", ply));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.points[0], Vec3(1.25, -2.5, 1e10));
}

// Found by the fuzzer: an element without properties and a huge count used to loop over the count.
TEST(PointCloudIo, SkipsAPropertylessElementOfAnyCountAtOnce) {
  test::TempDir dir;
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement marker 5555555555555555\n"
                    "element vertex 1\nproperty double x\nproperty double y\nproperty double z\nend_header\n";
  const double xyz[3] = {1.0, 2.0, 3.0};
  ply.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  const PointCloud c = io::read_point_cloud(dir.write("m.ply", ply));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.points[0], Vec3(1.0, 2.0, 3.0));
}

TEST(PointCloudIo, RejectsBadTextAndBzip2) {
  test::TempDir dir;
  EXPECT_THAT(expect_error(dir.write("a.xyz", "1 2 3\n1 2\n")), HasSubstr("a.xyz:2: expected 3 or 4 numbers"));
  EXPECT_THAT(expect_error(dir.write("b.xyz", "1 2 3\n1 2 3 4\n")), HasSubstr("b.xyz:2: 4 values, but earlier lines have 3"));
  EXPECT_THAT(expect_error(dir.write("c.xyz", "1 2 zz\n")), HasSubstr("not a number: 'zz'"));
  EXPECT_THAT(expect_error(dir.write("d.xyz.bz2", "1 2 3\n")), HasSubstr("not bzip2 data"));
  io::write_xyz(dir.file("e.xyz.bz2"), random_cloud(100, false, 1));
  const std::string whole = io::read_file_bytes(dir.file("e.xyz.bz2"));
  EXPECT_THAT(expect_error(dir.write("f.xyz.bz2", whole.substr(0, whole.size() / 2))), HasSubstr("truncated bzip2 data"));
  EXPECT_THAT(expect_error(dir.file("missing.pcd")), HasSubstr("cannot open"));
  EXPECT_THAT(expect_error(dir.write("g.las", "")), HasSubstr("unknown point cloud extension '.las'"));
}

TEST(PointCloudIo, DecompressionRefusesToGrowPastItsLimit) {
  test::TempDir dir;
  io::write_xyz(dir.file("big.xyz.bz2"), random_cloud(2000, false, 2));
  const std::string bytes = io::read_file_bytes(dir.file("big.xyz.bz2"));
  EXPECT_THROW(io::decompress_bz2(bytes, "big", 1000), Error);
  EXPECT_GT(io::decompress_bz2(bytes, "big").size(), 1000u);
}

}  // namespace
}  // namespace c3to
