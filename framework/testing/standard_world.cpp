// The standard world of the conformance checks: three primitives, the scans of them, and the
// same solids as YAML and as a mesh, for the fields built from each.

#include "c3to/testing/field_conformance.hpp"

#include <c3to/error.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace c3to::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

Primitive sphere(const Vec3& c, double r) {
  Primitive p;
  p.type = Primitive::Type::kSphere;
  p.centre = c;
  p.radius = r;
  return p;
}
Primitive box(const Vec3& c, const Vec3& size) {
  Primitive p;
  p.type = Primitive::Type::kBox;
  p.centre = c;
  p.size = size;
  return p;
}
Primitive cylinder(const Vec3& c, double r, double h) {
  Primitive p;
  p.type = Primitive::Type::kCylinder;
  p.centre = c;
  p.radius = r;
  p.height = h;
  return p;
}

Pose looking_at(const Vec3& from, const Vec3& target) {
  // Sensor x forward, z up: yaw about z, then pitch.
  const Vec3 d = (target - from).normalized();
  const double yaw = std::atan2(d.y(), d.x()), pitch = -std::asin(d.z());
  Pose pose;
  pose.position = from;
  pose.orientation = Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY());
  return pose;
}

ConformanceWorld make_standard_world() {
  ConformanceWorld w;
  w.truth = World({sphere(Vec3(2.0, 0.0, 1.0), 0.45), box(Vec3(2.2, 1.3, 0.9), Vec3(0.6, 0.6, 1.2)),
                   cylinder(Vec3(2.2, -1.3, 1.0), 0.3, 1.6)});
  w.region = Aabb{Vec3(-0.5, -2.5, -0.5), Vec3(3.5, 2.5, 2.5)};
  DepthCameraOptions o;
  o.width = 160;
  o.height = 120;
  o.max_range = 6.0;
  DepthCamera camera(o);
  for (const Pose& pose : {looking_at(Vec3(0.0, 0.0, 1.0), Vec3(2.0, 0.0, 1.0)),
                           looking_at(Vec3(0.3, 1.8, 1.1), Vec3(2.1, 0.4, 0.9)),
                           looking_at(Vec3(0.3, -1.8, 0.9), Vec3(2.1, -0.4, 1.0))}) {
    w.scans.push_back(camera.capture(w.truth, pose));
  }
  w.extra_scans.push_back(camera.capture(w.truth, looking_at(Vec3(0.6, 0.0, 1.9), Vec3(2.0, 0.0, 0.9))));
  return w;
}

// Mesh writing: triangles as vertex index triples, counter-clockwise seen from outside.
struct Mesh {
  std::vector<Vec3> v;
  std::vector<Eigen::Vector3i> f;
  int add(const Vec3& p) {
    v.push_back(p);
    return int(v.size()) - 1;
  }
};

void add_sphere(Mesh& m, const Vec3& c, double r, int slices, int stacks) {
  const int top = m.add(c + Vec3(0, 0, r)), bottom = m.add(c - Vec3(0, 0, r));
  std::vector<int> ring;  // (stacks - 1) rings of `slices` vertices, from the top
  for (int i = 1; i < stacks; ++i) {
    const double th = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double ph = 2 * kPi * j / slices;
      ring.push_back(m.add(c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th))));
    }
  }
  auto at = [&](int i, int j) { return ring[std::size_t(i * slices + (j % slices))]; };
  for (int j = 0; j < slices; ++j) {
    m.f.emplace_back(top, at(0, j), at(0, j + 1));
    m.f.emplace_back(bottom, at(stacks - 2, j + 1), at(stacks - 2, j));
    for (int i = 0; i + 1 < stacks - 1; ++i) {
      m.f.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.f.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
}

void add_box(Mesh& m, const Vec3& c, const Vec3& size) {
  int k[8];
  for (int i = 0; i < 8; ++i) {
    k[i] = m.add(c + 0.5 * Vec3((i & 1 ? 1 : -1) * size.x(), (i & 2 ? 1 : -1) * size.y(), (i & 4 ? 1 : -1) * size.z()));
  }
  // Each face as a quad (a, b, c, d), counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.f.emplace_back(k[q[0]], k[q[1]], k[q[2]]);
    m.f.emplace_back(k[q[0]], k[q[2]], k[q[3]]);
  }
}

void add_cylinder(Mesh& m, const Vec3& c, double r, double h, int sides) {
  const int top = m.add(c + Vec3(0, 0, h / 2)), bottom = m.add(c - Vec3(0, 0, h / 2));
  std::vector<int> up, down;
  for (int j = 0; j < sides; ++j) {
    const double ph = 2 * kPi * j / sides;
    up.push_back(m.add(c + Vec3(r * std::cos(ph), r * std::sin(ph), h / 2)));
    down.push_back(m.add(c + Vec3(r * std::cos(ph), r * std::sin(ph), -h / 2)));
  }
  for (int j = 0; j < sides; ++j) {
    const int n = (j + 1) % sides;
    m.f.emplace_back(top, up[std::size_t(j)], up[std::size_t(n)]);
    m.f.emplace_back(bottom, down[std::size_t(n)], down[std::size_t(j)]);
    m.f.emplace_back(down[std::size_t(j)], down[std::size_t(n)], up[std::size_t(n)]);
    m.f.emplace_back(down[std::size_t(j)], up[std::size_t(n)], up[std::size_t(j)]);
  }
}

}  // namespace

const ConformanceWorld& standard_world() {
  static const ConformanceWorld w = make_standard_world();
  return w;
}

std::string standard_world_yaml() {
  std::ostringstream s;
  s << "world:\n";
  for (const Primitive& p : standard_world().truth.primitives()) {
    s << "  - {type: " << p.type_name() << ", centre: [" << p.centre.x() << ", " << p.centre.y() << ", " << p.centre.z()
      << "]";
    if (p.type == Primitive::Type::kBox) s << ", size: [" << p.size.x() << ", " << p.size.y() << ", " << p.size.z() << "]";
    if (p.type != Primitive::Type::kBox) s << ", radius: " << p.radius;
    if (p.type == Primitive::Type::kCylinder) s << ", height: " << p.height;
    s << "}\n";
  }
  return s.str();
}

void write_standard_world_obj(const std::string& path) {
  Mesh m;
  for (const Primitive& p : standard_world().truth.primitives()) {
    switch (p.type) {
      case Primitive::Type::kSphere: add_sphere(m, p.centre, p.radius, 48, 24); break;
      case Primitive::Type::kBox: add_box(m, p.centre, p.size); break;
      case Primitive::Type::kCylinder: add_cylinder(m, p.centre, p.radius, p.height, 48); break;
      case Primitive::Type::kPlane: throw Error("write_standard_world_obj: the standard world has no plane");
    }
  }
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot open for writing");
  out.precision(17);
  for (const Vec3& v : m.v) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& f : m.f) out << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << '\n';
  if (!out) throw Error(path + ": writing failed");
}

}  // namespace c3to::testing
