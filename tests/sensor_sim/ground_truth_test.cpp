// Ground truths: the mesh and box implementations (Embree) against exact analytic answers for
// the same shapes, the loaders, and bad input.

#include "mesh_shapes.hpp"
#include "temp_dir.hpp"

#include <c3to/error.hpp>
#include <c3to/ground_truth.hpp>
#include <c3to/sensor_sim.hpp>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include <cmath>
#include <random>

namespace c3to {
namespace {

using test::box_mesh;
using test::box_primitive;

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

/// Exact double-precision first hit of a ray with a list of triangles, by brute force.
double brute_force_hit(const io::TriangleMesh& m, const Vec3& o, const Vec3& d) {
  double best = kInf;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]], e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a;
    const Eigen::Matrix3d A = (Eigen::Matrix3d() << -d, e1, e2).finished();
    if (std::abs(A.determinant()) < 1e-14) continue;
    const Vec3 x = A.partialPivLu().solve(o - a);  // o + t d = a + u e1 + v e2
    if (x[0] >= 0 && x[1] >= 0 && x[2] >= 0 && x[1] + x[2] <= 1) best = std::min(best, x[0]);
  }
  return best;
}

TEST(AnalyticGroundTruth, IsTheWorldsExactDistanceAndRays) {
  const Aabb b{Vec3(-1, -2, 0), Vec3(1, 2, 3)};
  World world({box_primitive(b)});
  Primitive s;
  s.type = Primitive::Type::kSphere;
  s.centre = Vec3(4, 0, 1);
  s.radius = 1;
  world.add(s);
  const AnalyticGroundTruth truth(world);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-6, 6);
  Points p(3, 200);
  for (int i = 0; i < p.cols(); ++i) p.col(i) = Vec3(u(rng), u(rng), u(rng));
  Eigen::VectorXd d;
  Eigen::Matrix3Xd g;
  truth.distance(p, d, &g);
  for (int i = 0; i < p.cols(); ++i) {
    Vec3 gw;
    EXPECT_DOUBLE_EQ(d[i], world.distance(p.col(i), &gw));
    EXPECT_TRUE(g.col(i).isApprox(gw));
    const Vec3 dir = random_unit(rng);
    double r1 = 0, r2 = 0;
    const bool h1 = truth.cast_ray(p.col(i), dir, 20, &r1), h2 = cast_ray(world, p.col(i), dir, 20, &r2);
    ASSERT_EQ(h1, h2);
    if (h1) {
      EXPECT_EQ(r1, r2);
    }
  }
  EXPECT_TRUE(truth.bounds().contains(Vec3(4.9, 0, 1)));
}

TEST(MeshGroundTruth, RaysAndDistancesOfABoxMeshEqualTheAnalyticBox) {
  const Aabb b{Vec3(-1, -2, 0.5), Vec3(1.5, 2, 3)};
  const MeshGroundTruth mesh(box_mesh(b), "box mesh");
  const Primitive exact = box_primitive(b);
  const World world({exact});
  EXPECT_EQ(mesh.triangle_count(), 12u);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-5, 5);
  int hits = 0, inside = 0;
  Points p(3, 2000);
  for (int i = 0; i < p.cols(); ++i) p.col(i) = Vec3(u(rng), u(rng), u(rng));
  Eigen::VectorXd d;
  Eigen::Matrix3Xd g;
  mesh.distance(p, d, &g);
  for (int i = 0; i < p.cols(); ++i) {
    Vec3 ge;
    const double de = exact.distance(p.col(i), &ge);
    ASSERT_NEAR(d[i], de, 1e-12) << "point " << p.col(i).transpose();
    if (de < -1e-6) ++inside;
    // The gradient outside is the exact one; inside the box's own gradient is a face normal.
    if (de > 1e-6) {
      EXPECT_LT((g.col(i) - ge).norm(), 1e-9);
    }
    const Vec3 dir = random_unit(rng);
    double rm = 0, ra = 0;
    const bool hm = mesh.cast_ray(p.col(i), dir, 20, &rm), ha = cast_ray(world, p.col(i), dir, 20, &ra);
    ASSERT_EQ(hm, ha) << "ray from " << p.col(i).transpose() << " along " << dir.transpose();
    if (hm) {
      EXPECT_NEAR(rm, ra, 1e-9);
      ++hits;
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(hits, 100);
}

TEST(MeshGroundTruth, ClosedPartsTouchingFaceToFaceAreOneSolid) {
  // Three boxes meeting face to face (an L of walls on a floor slab), as one mesh: rays from
  // inside cross the shared faces, which must not flip the sign.
  const std::vector<Aabb> parts{Aabb{Vec3(0, 0, 0), Vec3(4, 4, 0.2)}, Aabb{Vec3(0, 0, 0.2), Vec3(4, 0.2, 3)},
                                Aabb{Vec3(0, 0.2, 0.2), Vec3(0.2, 4, 3)}};
  io::TriangleMesh m;
  World world;
  for (const Aabb& b : parts) {
    test::append(m, box_mesh(b));
    world.add(box_primitive(b));
  }
  const MeshGroundTruth truth(m, "walls");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 4.5);
  int inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p(u(rng), u(rng), 0.7 * u(rng));
    const double exact = world.distance(p);
    if (std::abs(exact) < 1e-6) continue;
    ASSERT_EQ(truth.distance(p) < 0, exact < 0) << p.transpose() << " exact " << exact;
    // Outside, the nearest triangle is the nearest point of the union.
    if (exact > 0) {
      ASSERT_NEAR(truth.distance(p), exact, 1e-12);
    }
    inside += exact < 0;
  }
  EXPECT_GT(inside, 100);
}

TEST(MeshGroundTruth, BatchedRaysOnASphereMeshEqualBruteForceExactHits) {
  const io::TriangleMesh m = test::sphere_mesh(Vec3(0.3, -0.2, 1.0), 1.5, 24, 48);
  const MeshGroundTruth truth(m, "sphere mesh");
  std::mt19937 rng(3);
  const Vec3 origin(-2.5, 1.0, 1.7);
  Points dirs(3, 600);
  for (int i = 0; i < dirs.cols(); ++i) dirs.col(i) = random_unit(rng);
  Eigen::VectorXd ranges;
  truth.cast_rays(origin, dirs, 50, ranges);
  int hits = 0;
  for (int i = 0; i < dirs.cols(); ++i) {
    const double exact = brute_force_hit(m, origin, dirs.col(i));
    if (std::isinf(exact)) {
      EXPECT_TRUE(std::isinf(ranges[i])) << i;
    } else {
      EXPECT_NEAR(ranges[i], exact, 1e-9) << i;
      ++hits;
    }
  }
  EXPECT_GT(hits, 30);
  // Inside the closed sphere: negative distance, within the chord error of the exact sphere.
  EXPECT_LT(truth.distance(Vec3(0.3, -0.2, 1.0)), -1.45);
  EXPECT_NEAR(truth.distance(Vec3(0.3, -0.2, 4.0)), 1.5, 0.01);
  // A ray from inside a closed mesh hits at once.
  double r = -1;
  ASSERT_TRUE(truth.cast_ray(Vec3(0.3, -0.2, 1.0), Vec3::UnitX(), 10, &r));
  EXPECT_EQ(r, 0.0);
}

TEST(BoxesGroundTruth, EqualsTheWorldOfTheSameBoxes) {
  std::vector<Aabb> boxes;
  World world;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> c(-4, 4), s(0.2, 1.5);
  for (int i = 0; i < 40; ++i) {
    const Aabb b = Aabb::from_centre(Vec3(c(rng), c(rng), c(rng)), Vec3(s(rng), s(rng), s(rng)));
    boxes.push_back(b);
    world.add(box_primitive(b));
  }
  const BoxesGroundTruth truth(boxes, "random boxes");
  EXPECT_EQ(truth.box_count(), 40u);
  std::uniform_real_distribution<double> u(-5, 5);
  Points p(3, 2000);
  for (int i = 0; i < p.cols(); ++i) p.col(i) = Vec3(u(rng), u(rng), u(rng));
  Eigen::VectorXd d;
  Eigen::Matrix3Xd g;
  truth.distance(p, d, &g);
  int inside = 0;
  for (int i = 0; i < p.cols(); ++i) {
    Vec3 gw;
    const double dw = world.distance(p.col(i), &gw);
    ASSERT_NEAR(d[i], dw, 1e-12) << p.col(i).transpose();
    if (dw < 0) ++inside;
    const Vec3 dir = random_unit(rng);
    double rb = 0, rw = 0;
    const bool hb = truth.cast_ray(p.col(i), dir, 30, &rb), hw = cast_ray(world, p.col(i), dir, 30, &rw);
    ASSERT_EQ(hb, hw);
    if (hb) {
      EXPECT_NEAR(rb, rw, 1e-9);
    }
  }
  EXPECT_GT(inside, 20);
}

TEST(GroundTruthFiles, LoadAMeshWithScaleAndTransform) {
  test::TempDir dir;
  // A 1000 x 1000 x 1000 mm cube in an OBJ file.
  const std::string obj = dir.write("cube.obj",
                                    "v 0 0 0\nv 1000 0 0\nv 0 1000 0\nv 1000 1000 0\nv 0 0 1000\nv 1000 0 1000\n"
                                    "v 0 1000 1000\nv 1000 1000 1000\n"
                                    "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\n"
                                    "f 3 7 4\nf 4 7 8\nf 1 5 3\nf 3 5 7\nf 2 4 6\nf 4 8 6\n");
  MeshPlacement place;
  place.scale = 0.001;
  place.transform.translate(Vec3(5, 0, 0));
  const GroundTruthPtr truth = load_ground_truth(obj, place);
  EXPECT_TRUE(truth->bounds().min.isApprox(Vec3(5, 0, 0)));
  EXPECT_TRUE(truth->bounds().max.isApprox(Vec3(6, 1, 1)));
  EXPECT_NEAR(truth->distance(Vec3(5.5, 0.5, 0.5)), -0.5, 1e-9);
  EXPECT_NEAR(truth->distance(Vec3(8, 0.5, 0.5)), 2.0, 1e-9);
  EXPECT_NE(truth->describe().find("cube.obj"), std::string::npos);
  place.scale = 0;
  EXPECT_THROW(load_ground_truth(obj, place), Error);
}

TEST(GroundTruthFiles, LoadAnOctoMapAsBoxes) {
  test::TempDir dir;
  octomap::OcTree tree(0.1);
  for (int i = 0; i < 10; ++i) tree.updateNode(octomap::point3d(0.05f + 0.1f * i, 0.05f, 0.05f), true);
  tree.updateNode(octomap::point3d(2.05f, 2.05f, 2.05f), false);  // free: no box
  const std::string bt = dir.file("row.bt");
  ASSERT_TRUE(tree.writeBinary(bt));
  const GroundTruthPtr truth = load_ground_truth(bt);
  EXPECT_NE(truth->describe().find("10 boxes"), std::string::npos) << truth->describe();
  // A row of ten 10 cm cells along x from 0 to 1 m: exact distances to it.
  EXPECT_NEAR(truth->distance(Vec3(0.5, 1.1, 0.05)), 1.0, 1e-6);
  EXPECT_NEAR(truth->distance(Vec3(2.0, 0.05, 0.05)), 1.0, 1e-6);
  double r = 0;
  ASSERT_TRUE(truth->cast_ray(Vec3(-1, 0.05, 0.05), Vec3::UnitX(), 5, &r));
  EXPECT_NEAR(r, 1.0, 1e-6);
}

TEST(GroundTruthFiles, BadFilesAreClearErrorsNamingTheFile) {
  test::TempDir dir;
  const auto message = [](const std::string& path) {
    try {
      load_ground_truth(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = dir.file("missing.obj");
  EXPECT_NE(message(missing).find(missing), std::string::npos);
  const std::string bad_bt = dir.write("bad.bt", "not an octomap\n");
  EXPECT_NE(message(bad_bt).find(bad_bt), std::string::npos) << message(bad_bt);
  const std::string empty_bt = dir.file("empty.bt");
  octomap::OcTree empty(0.1);
  empty.updateNode(octomap::point3d(0, 0, 0), false);
  ASSERT_TRUE(empty.writeBinary(empty_bt));
  EXPECT_NE(message(empty_bt).find("no occupied"), std::string::npos) << message(empty_bt);
  // A truncated OctoMap (OctoMap's own reader recurses into the missing bytes): a clear error.
  octomap::OcTree row(0.1);
  for (int i = 0; i < 50; ++i) row.updateNode(octomap::point3d(0.05f + 0.1f * i, 0.05f, 0.05f), true);
  const std::string whole_bt = dir.file("whole.bt");
  ASSERT_TRUE(row.writeBinary(whole_bt));
  std::ifstream in(whole_bt, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated_bt = dir.write("truncated.bt", bytes.substr(0, bytes.size() - 7));
  EXPECT_NE(message(truncated_bt).find("truncated or corrupt .bt"), std::string::npos) << message(truncated_bt);
  const std::string bad_obj = dir.write("bad.obj", "this is not a mesh\n");
  EXPECT_NE(message(bad_obj).find(bad_obj), std::string::npos) << message(bad_obj);
  const std::string empty_world = dir.write("w.yaml", "world: []\n");
  EXPECT_NE(message(empty_world).find("no primitive"), std::string::npos) << message(empty_world);
  const std::string bad_world = dir.write("bw.yaml", "world:\n  - {type: blob}\n");
  EXPECT_NE(message(bad_world).find(bad_world), std::string::npos) << message(bad_world);
}

TEST(MeshGroundTruth, BadMeshesAreClearErrors) {
  io::TriangleMesh m = box_mesh(Aabb{Vec3(0, 0, 0), Vec3(1, 1, 1)});
  m.triangles.emplace_back(0, 1, 99);
  try {
    MeshGroundTruth truth(m, "walls.obj");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("walls.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("triangle 12"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MeshGroundTruth(io::TriangleMesh{}, "empty"), Error);
  io::TriangleMesh nan = box_mesh(Aabb{Vec3(0, 0, 0), Vec3(1, 1, 1)});
  nan.vertices[3].x() = std::nan("");
  EXPECT_THROW(MeshGroundTruth(nan, "nan"), Error);
  EXPECT_THROW(BoxesGroundTruth({}, "none"), Error);
  EXPECT_THROW(BoxesGroundTruth({Aabb{}}, "inverted"), Error);
  // Non-finite query points give NaN distances, not a crash.
  const MeshGroundTruth ok(box_mesh(Aabb{Vec3(0, 0, 0), Vec3(1, 1, 1)}), "ok");
  EXPECT_TRUE(std::isnan(ok.distance(Vec3(std::nan(""), 0, 0))));
}

// A box mesh and a sphere together: the nearer solid's distance and gradient, the nearer hit, the
// joint box; the same as the analytic world of both.
TEST(UnionGroundTruth, IsTheNearerPartsDistanceGradientAndHit) {
  const Aabb box{Vec3(4, -1, 0), Vec3(5, 1, 2)};
  Primitive ball;
  ball.type = Primitive::Type::kSphere;
  ball.centre = Vec3(0, 3, 1);
  ball.radius = 0.5;
  const auto mesh = std::make_shared<MeshGroundTruth>(box_mesh(box), "box.obj");
  const auto sphere = std::make_shared<AnalyticGroundTruth>(World({ball}));
  const UnionGroundTruth both({mesh, sphere});
  Primitive solid_box;
  solid_box.type = Primitive::Type::kBox;
  solid_box.centre = box.centre();
  solid_box.size = box.size();
  const World exact({solid_box, ball});

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-2, 7), y(-2, 5), z(-1, 3);
  Points points(3, 200);
  for (Eigen::Index i = 0; i < points.cols(); ++i) points.col(i) = Vec3(x(rng), y(rng), z(rng));
  Eigen::VectorXd d;
  Eigen::Matrix3Xd g;
  both.distance(points, d, &g);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    Vec3 expected_gradient;
    const double expected = exact.distance(points.col(i), &expected_gradient);
    EXPECT_NEAR(d[i], expected, 1e-5) << points.col(i).transpose();
    if (expected > 1e-3) {
      EXPECT_LT((g.col(i) - expected_gradient).norm(), 1e-4) << points.col(i).transpose();
    }
  }
  double range = 0.0;
  ASSERT_TRUE(both.cast_ray(Vec3(0, 0, 1), Vec3::UnitX(), 10.0, &range));
  EXPECT_NEAR(range, 4.0, 1e-5);  // the box
  ASSERT_TRUE(both.cast_ray(Vec3(0, 0, 1), Vec3::UnitY(), 10.0, &range));
  EXPECT_NEAR(range, 2.5, 1e-9);  // the sphere
  EXPECT_FALSE(both.cast_ray(Vec3(0, 0, 1), -Vec3::UnitX(), 10.0, &range));
  Points directions(3, 3);
  directions << 1, 0, -1, 0, 1, 0, 0, 0, 0;
  Eigen::VectorXd ranges;
  both.cast_rays(Vec3(0, 0, 1), directions, 10.0, ranges);
  EXPECT_NEAR(ranges[0], 4.0, 1e-5);
  EXPECT_NEAR(ranges[1], 2.5, 1e-9);
  EXPECT_TRUE(std::isinf(ranges[2]));
  EXPECT_TRUE(both.bounds().contains(Vec3(0, 3.4, 1)) && both.bounds().contains(Vec3(4.9, -0.9, 1.9)));
  EXPECT_NE(both.describe().find("box.obj"), std::string::npos) << both.describe();
  EXPECT_THROW(UnionGroundTruth({}), Error);
  EXPECT_THROW(UnionGroundTruth({mesh, nullptr}), Error);
}

}  // namespace
}  // namespace c3to
