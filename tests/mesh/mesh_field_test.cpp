// mesh_field against brute force on random meshes, against the analytic box distance in every
// file format, with its transform parameters, and bad meshes rejected with their message.

#include "plugin_fixture.hpp"
#include "temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

namespace c3to {
namespace {

using ::testing::HasSubstr;
using test::vec;

struct Mesh {
  std::vector<Vec3> v;
  std::vector<Eigen::Vector3i> f;
};

std::string obj_text(const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  for (const Vec3& p : m.v) s << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& t : m.f) s << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return s.str();
}

/// Binary STL holds float32 values that every reader takes exactly (Assimp's text parsers may
/// round the last bit differently from a correctly rounded conversion).
std::string binary_stl(const Mesh& m) {
  std::string out(80, ' ');
  const std::uint32_t n = static_cast<std::uint32_t>(m.f.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.f) {
    float record[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) record[3 + 3 * k + a] = static_cast<float>(m.v[t[k]][a]);
    out.append(reinterpret_cast<const char*>(record), sizeof(record));
    out.append(2, '\0');
  }
  return out;
}

// Brute force, written differently from the plugin: project onto the plane, keep the projection
// when it lies inside, otherwise the nearest of the three edges.
double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}
double triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 q = p - n.dot(p - a) * n;
  const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 && (a - c).cross(q - c).dot(n) >= 0;
  if (inside) return std::abs(n.dot(p - a));
  return std::min({segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}
double brute_force(const Mesh& m, const Vec3& p) {
  double best = 1e300;
  for (const auto& t : m.f) best = std::min(best, triangle_distance(p, m.v[t[0]], m.v[t[1]], m.v[t[2]]));
  return best;
}
/// Generalised winding number (sum of solid angles / 4 pi): about 1 inside a closed outward mesh, 0 outside.
double winding_number(const Mesh& m, const Vec3& p) {
  double total = 0.0;
  for (const auto& t : m.f) {
    const Vec3 a = m.v[t[0]] - p, b = m.v[t[1]] - p, c = m.v[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb);
  }
  return total / (4.0 * M_PI);
}

/// Assimp stores coordinates as float32: coordinates on a grid of 2^-20 (exact in float32 below
/// 8 m) are read exactly, so the brute force sees the same mesh as the plugin.
Mesh rounded_to_float(Mesh m) {
  for (Vec3& p : m.v)
    for (int a = 0; a < 3; ++a) p[a] = std::ldexp(std::round(std::ldexp(p[a], 20)), -20);
  return m;
}

Mesh random_soup(int triangles, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0), small(-0.2, 0.2);
  Mesh m;
  for (int i = 0; i < triangles; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng));
    m.v.push_back(a);
    m.v.push_back(a + Vec3(small(rng), small(rng), small(rng)));
    m.v.push_back(a + Vec3(small(rng), small(rng), small(rng)));
    m.f.emplace_back(3 * i, 3 * i + 1, 3 * i + 2);
  }
  return rounded_to_float(m);
}

/// A closed star-shaped mesh: an octahedron subdivided `levels` times, each vertex pushed to a
/// random radius in [0.7, 1.3], faces wound outwards.
Mesh random_blob(int levels, std::mt19937& rng) {
  Mesh m;
  m.v = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  m.f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.v.push_back((m.v[a] + m.v[b]).normalized());
      return mid[key] = static_cast<int>(m.v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& t : m.f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.insert(next.end(), {{t[0], ab, ca}, {ab, t[1], bc}, {ca, bc, t[2]}, {ab, bc, ca}});
    }
    m.f = next;
  }
  std::uniform_real_distribution<double> r(0.7, 1.3);
  for (Vec3& p : m.v) p *= r(rng);
  return rounded_to_float(m);
}

Points random_points(int n, double lo, double hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(lo, hi);
  Points p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = Vec3(u(rng), u(rng), u(rng));
  return p;
}

std::shared_ptr<FieldSource> mesh_field(const test::ParamList& params) {
  return test::make_field("mesh_field", "mesh_field", params);
}

TEST(MeshField, RandomSoupsMatchBruteForceToRelativeOneInABillion) {
  test::TempDir dir;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const Mesh m = random_soup(300, rng);
    auto field = mesh_field({{"mesh_file", dir.write("soup" + std::to_string(trial) + ".stl", binary_stl(m))}});
    EXPECT_THAT(field->snapshot()->describe(), HasSubstr("open, unsigned"));
    const Points p = random_points(400, -0.5, 1.5, rng);
    FieldSamples s;
    field->snapshot()->evaluate(p, s, true);
    for (int i = 0; i < p.cols(); ++i) {
      const double exact = brute_force(m, p.col(i));
      EXPECT_LE(std::abs(s.distance[i] - exact), 1e-9 * exact) << p.col(i).transpose();
      EXPECT_NEAR(s.gradient.col(i).norm(), 1.0, 1e-12);
      // The gradient points from the closest point to p: stepping along it adds the step.
      EXPECT_NEAR(brute_force(m, p.col(i) - 1e-4 * s.gradient.col(i)), exact - 1e-4, 1e-9);
    }
  }
}

TEST(MeshField, ClosedRandomMeshIsSignedAndExact) {
  test::TempDir dir;
  std::mt19937 rng(12);
  const Mesh m = random_blob(3, rng);
  auto field = mesh_field({{"mesh_file", dir.write("blob.stl", binary_stl(m))}});
  EXPECT_THAT(field->snapshot()->describe(), HasSubstr("closed, signed"));
  const Points p = random_points(1000, -1.5, 1.5, rng);
  FieldSamples s;
  field->snapshot()->evaluate(p, s, true);
  int inside = 0;
  for (int i = 0; i < p.cols(); ++i) {
    const double exact = brute_force(m, p.col(i));
    const bool is_inside = winding_number(m, p.col(i)) > 0.5;
    inside += is_inside;
    EXPECT_LE(std::abs(std::abs(s.distance[i]) - exact), 1e-9 * exact) << p.col(i).transpose();
    EXPECT_EQ(s.distance[i] < 0, is_inside) << p.col(i).transpose();
    // Gradient against central differences of the field itself.
    for (int a = 0; a < 3; ++a) {
      Vec3 lo = p.col(i), hi = p.col(i);
      lo[a] -= 1e-7;
      hi[a] += 1e-7;
      const double fd = (field->snapshot()->distance(hi) - field->snapshot()->distance(lo)) / 2e-7;
      EXPECT_NEAR(s.gradient(a, i), fd, 1e-5) << p.col(i).transpose();
    }
  }
  EXPECT_GT(inside, 50);
  // Flipping every face (an inward-wound file) gives the same signed field.
  Mesh flipped = m;
  for (auto& t : flipped.f) std::swap(t[1], t[2]);
  FieldSamples f;
  mesh_field({{"mesh_file", dir.write("flipped.stl", binary_stl(flipped))}})->snapshot()->evaluate(p, f, false);
  EXPECT_TRUE(f.distance.isApprox(s.distance, 1e-12));
}

double box_sdf(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 q = (p - 0.5 * (lo + hi)).cwiseAbs() - 0.5 * (hi - lo);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// The unit cube [0, 1]^3 as 12 outward triangles.
Mesh unit_cube() {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.v.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.f = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
         {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

std::string cube_in(const std::string& format, double unit_scale = 1.0) {
  const Mesh m = unit_cube();
  std::ostringstream s;
  s.precision(17);
  if (format == "obj") return obj_text(m);
  if (format == "off") {
    s << "OFF\n8 12 0\n";
    for (const Vec3& p : m.v) s << p.transpose() << "\n";
    for (const auto& t : m.f) s << "3 " << t.transpose() << "\n";
  } else if (format == "ply") {
    s << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& p : m.v) s << p.transpose() << "\n";
    for (const auto& t : m.f) s << "3 " << t.transpose() << "\n";
  } else if (format == "stl") {
    s << "solid cube\n";
    for (const auto& t : m.f) {
      const Vec3 n = (m.v[t[1]] - m.v[t[0]]).cross(m.v[t[2]] - m.v[t[0]]).normalized();
      s << " facet normal " << n.transpose() << "\n  outer loop\n";
      for (int k = 0; k < 3; ++k) s << "   vertex " << m.v[t[k]].transpose() << "\n";
      s << "  endloop\n endfacet\n";
    }
    s << "endsolid cube\n";
  } else if (format == "dae") {
    s << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="custom" meter=")" << unit_scale << R"("/><up_axis>Z_UP</up_axis></asset>
<library_geometries><geometry id="cube" name="cube"><mesh>
<source id="pos"><float_array id="pos-array" count="24">)";
    for (const Vec3& p : m.v) s << (p / unit_scale).transpose() << " ";
    s << R"(</float_array><technique_common><accessor source="#pos-array" count="8" stride="3">
<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
<triangles count="12"><input semantic="VERTEX" source="#verts" offset="0"/><p>)";
    for (const auto& t : m.f) s << t.transpose() << " ";
    s << R"(</p></triangles></mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="scene"><node id="n"><instance_geometry url="#cube"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#scene"/></scene></COLLADA>
)";
  }
  return s.str();
}

TEST(MeshField, EveryFormatGivesTheExactCubeDistance) {
  test::TempDir dir;
  std::mt19937 rng(13);
  const Points p = random_points(300, -1.0, 2.0, rng);
  for (const std::string format : {"obj", "stl", "off", "ply", "dae"}) {
    // COLLADA in inches: Assimp applies <unit meter="0.0254">, so the cube is still 1 m.
    auto field = mesh_field({{"mesh_file", dir.write("cube." + format, cube_in(format, 0.0254))}});
    EXPECT_THAT(field->snapshot()->describe(), HasSubstr("8 vertices, 12 triangles, closed, signed")) << format;
    FieldSamples s;
    field->snapshot()->evaluate(p, s, false);
    for (int i = 0; i < p.cols(); ++i) {
      EXPECT_NEAR(s.distance[i], box_sdf(p.col(i), Vec3::Zero(), Vec3::Ones()), 1e-6) << format << " " << p.col(i).transpose();
    }
  }
}

TEST(MeshField, AppliesScaleRotationAndTranslation) {
  test::TempDir dir;
  auto field = mesh_field({{"mesh_file", dir.write("cube.obj", cube_in("obj"))}, {"scale", 2.0},
                           {"rotation_rpy_deg", vec(0, 0, 90)}, {"translation", vec(1, 2, 3)}});
  // Scaled to [0,2]^3, turned 90 degrees about z ([-2,0] x [0,2] x [0,2]), then moved.
  const Vec3 lo(-1, 2, 3), hi(1, 4, 5);
  std::mt19937 rng(14);
  const Points p = random_points(200, -2.0, 6.0, rng);
  FieldSamples s;
  field->snapshot()->evaluate(p, s, false);
  for (int i = 0; i < p.cols(); ++i) EXPECT_NEAR(s.distance[i], box_sdf(p.col(i), lo, hi), 1e-12);
  EXPECT_TRUE(field->snapshot()->bounds().contains(Vec3(-1.9, 1.1, 5.9)));  // 1 m margin
}

std::string expect_error(const test::ParamList& params) {
  try {
    mesh_field(params);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

TEST(MeshField, RejectsBadMeshesWithTheirMessage) {
  test::TempDir dir;
  const std::string degenerate = cube_in("obj") + "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 9 10 11\n";
  EXPECT_THAT(expect_error({{"mesh_file", dir.write("d.obj", degenerate)}}),
              ::testing::AllOf(HasSubstr("d.obj: triangle 12"), HasSubstr("is degenerate")));
  auto dropped = mesh_field({{"mesh_file", dir.file("d.obj")}, {"drop_degenerate", true}});
  EXPECT_THAT(dropped->snapshot()->describe(), HasSubstr("1 degenerate dropped"));
  EXPECT_THAT(expect_error({{"mesh_file", dir.write("p.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")}}), HasSubstr("p.obj:"));
  EXPECT_THAT(expect_error({{"mesh_file", dir.file("none.stl")}}), HasSubstr("none.stl: cannot open"));
  EXPECT_THAT(expect_error({{"mesh_file", dir.write("g.stl", "solid x\n facet nonsense\n")}}), HasSubstr("g.stl: cannot read mesh"));
  EXPECT_THAT(expect_error({{"mesh_file", std::string()}}), HasSubstr("needs 'mesh_file'"));
  // PLY headers that Assimp's loader spins on (a fuzzed header; a count no file can hold) are
  // refused before it sees them.
  EXPECT_THAT(expect_error({{"mesh_file", dir.write("h.ply", "ply\nformat ascii 1.0\nelemnt vertex 3\nend_header\n")}}),
              HasSubstr("h.ply:3: unknown PLY header line"));
  EXPECT_THAT(expect_error({{"mesh_file", dir.write("c.ply", "ply\nformat binary_little_endian 1.0\nelement vertex "
                                                             "4000000000\nproperty float x\nend_header\nabc")}}),
              HasSubstr("c.ply:3: expected 'element NAME COUNT' with a count the file's"));
  std::mt19937 rng(15);
  EXPECT_THAT(expect_error({{"mesh_file", dir.write("open.obj", obj_text(random_soup(5, rng)))}, {"sign", std::string("signed")}}),
              HasSubstr("sign: signed needs a closed"));
}

}  // namespace
}  // namespace c3to
