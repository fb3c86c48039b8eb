// Mesh reading through Assimp and surface sampling.

#include "temp_dir.hpp"

#include <c3to/error.hpp>
#include <c3to/io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace c3to
