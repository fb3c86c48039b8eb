// Mesh reading through Assimp and surface sampling.

#include "temp_dir.hpp"

#include <c3to/error.hpp>
#include <c3to/io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace c3to {
namespace {

using ::testing::HasSubstr;

const char* kTetraObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST(MeshIo, ReadsObjAndSamplesItsSurfaceDensely) {
  test::TempDir dir;
  const io::TriangleMesh mesh = io::read_mesh(dir.write("t.obj", kTetraObj));
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(mesh.bounds().max, Vec3(1, 1, 1));
  const double spacing = 0.05;
  const PointCloud cloud = io::sample_mesh_surface(mesh, spacing);
  // Every point of the surface has a sample within the spacing: check the face centroids and edge midpoints.
  for (const Vec3& q : {Vec3(1 / 3.0, 1 / 3.0, 1 / 3.0), Vec3(0.5, 0.5, 0.0), Vec3(0.2, 0.0, 0.3)}) {
    double best = 1e9;
    for (const Vec3& p : cloud.points) best = std::min(best, (p - q).norm());
    EXPECT_LE(best, spacing) << q.transpose();
  }
}

TEST(MeshIo, RejectsMissingEmptyAndUnreadableMeshes) {
  test::TempDir dir;
  EXPECT_THAT([&] { io::read_mesh(dir.file("none.obj")); }, ::testing::ThrowsMessage<Error>(HasSubstr("none.obj: cannot open")));
  EXPECT_THAT([&] { io::read_mesh(dir.write("p.obj", "v 0 0 0\nv 1 0 0\n")); }, ::testing::ThrowsMessage<Error>(HasSubstr("p.obj:")));
  EXPECT_THAT([&] { io::read_mesh(dir.write("g.stl", "garbage")); }, ::testing::ThrowsMessage<Error>(HasSubstr("g.stl: cannot read mesh")));
}

// A NaN or infinite vertex makes bounds, areas and surface samples meaningless: the mesh is refused,
// at the line and with the vertex number of the file (not Assimp's per-corner copies).
TEST(MeshIo, RefusesANonFiniteVertexNamingItsLine) {
  test::TempDir dir;
  const auto refused = [](const std::string& path, const std::string& needle) {
    EXPECT_THAT([&] { io::read_mesh(path); }, ::testing::ThrowsMessage<Error>(HasSubstr(needle))) << path;
  };
  refused(dir.write("nan.obj", "# x\nv 0 0 0\nv 1 0 0\nvn 0 0 1\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n"),
          "nan.obj:5: vertex 3: expected finite coordinates x y z, got 'v nan 1 0'");
  refused(dir.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 -inf\nf 1 2 3\nf 1 2 4\n"), "inf.obj:4: vertex 4:");
  refused(dir.write("big.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n"), "big.obj:2: vertex 2:");
  refused(dir.write("nan.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 nan 0\n"
                               "endloop\nendfacet\nendsolid t\n"),
          "nan.stl:6: vertex 3: expected finite coordinates");
  refused(dir.write("nan.off", "OFF\n# counts\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 inf\n3 0 1 2\n3 0 1 3\n"),
          "nan.off:7: vertex 4: expected finite coordinates");
  // Binary STL: one triangle with a NaN corner; no line to name, the vertex number instead.
  std::string stl(80, ' ');
  const auto put = [&stl](const auto& value) { stl.append(reinterpret_cast<const char*>(&value), sizeof(value)); };
  put(std::uint32_t{1});
  for (const float v : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, std::nanf(""), 1.f, 0.f}) put(v);
  put(std::uint16_t{0});
  refused(dir.write("bin.stl", stl), "bin.stl: vertex 3 of mesh 1 of 1: expected finite coordinates x y z, got (nan 1 0)");
  // The same file with a finite corner reads.
  std::memcpy(&stl[80 + 4 + 36], "\0\0\0\0", 4);
  EXPECT_EQ(io::read_mesh(dir.write("ok.stl", stl)).triangles.size(), 1u);
}

}  // namespace
}  // namespace c3to
