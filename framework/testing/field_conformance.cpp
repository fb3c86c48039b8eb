#include "c3to/testing/field_conformance.hpp"

#include <c3to/error.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <thread>
#include <unordered_set>

namespace c3to::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string str(const Vec3& p) {
  std::ostringstream s;
  s << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
  return s.str();
}

FieldSamples query(const DistanceField& field, const Points& points, bool gradients) {
  FieldSamples s;
  field.evaluate(points, s, gradients);
  return s;
}

Points to_points(const std::vector<Vec3>& v) {
  Points p(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = v[i];
  return p;
}

/// Uniform points in the region (fixed seed: every run probes the same points).
std::vector<Vec3> uniform_points(const Aabb& region, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> out;
  out.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(region.min[a], region.max[a])(rng);
    out.push_back(p);
  }
  return out;
}

/// Points of the region within `band` of a surface, on both sides.
std::vector<Vec3> near_surface_points(const ConformanceWorld& w, double band, int n, unsigned seed) {
  std::vector<Vec3> out;
  for (const Vec3& p : uniform_points(w.region, 40 * n, seed)) {
    if (std::abs(w.truth.distance(p)) <= band) out.push_back(p);
    if (int(out.size()) == n) break;
  }
  return out;
}

/// Points inside the solids.
std::vector<Vec3> inside_points(const ConformanceWorld& w, int n, unsigned seed) {
  std::vector<Vec3> out;
  for (const Vec3& p : uniform_points(w.region, 200 * n, seed)) {
    if (w.truth.distance(p) < 0.0) out.push_back(p);
    if (int(out.size()) == n) break;
  }
  return out;
}

/// How much nearer the nearest primitive is than the second nearest (infinite for one primitive).
double nearest_margin(const World& truth, const Vec3& p) {
  double first = std::numeric_limits<double>::infinity(), second = first;
  for (const Primitive& q : truth.primitives()) {
    const double d = q.distance(p);
    if (d < first) {
      second = first;
      first = d;
    } else if (d < second) {
      second = d;
    }
  }
  return second - first;
}

/// Collects failures of one check; a check may fail on at most outlier_fraction of its points.
class Tally {
 public:
  Tally(std::string check, const FieldContract& c) : check_(std::move(check)), contract_(c) {}
  void pass() { ++checked_; }
  void fail(const std::string& detail) {
    ++checked_;
    ++failed_;
    if (examples_.size() < 5) examples_.push_back(detail);
  }
  /// Appends the violations: the failures beyond the allowance, and too few points checked.
  void report(Violations& out, const std::string& what) const {
    if (checked_ < contract_.min_checked) {
      out.push_back({check_, "only " + std::to_string(checked_) + " " + what + " to check (at least " +
                                 std::to_string(contract_.min_checked) + " needed)"});
    }
    report_failures(out, what);
  }
  /// Only the failures beyond the allowance.
  void report_failures(Violations& out, const std::string& what) const {
    if (failed_ > contract_.outlier_fraction * double(checked_)) {
      for (const std::string& e : examples_) {
        out.push_back({check_, e + " (" + std::to_string(failed_) + " of " + std::to_string(checked_) + " " + what +
                                   " failed)"});
      }
    }
  }

 private:
  std::string check_;
  const FieldContract& contract_;
  int checked_ = 0, failed_ = 0;
  std::vector<std::string> examples_;
};

/// Whether the value at a point of this status is meant to describe the geometry there.
bool describes_geometry(PointStatus s, const FieldRequest& r) {
  return s == PointStatus::kObserved || (s == PointStatus::kUnknown && r.unknown_space == "occupied");
}

/// Cells (0.1 m) that a ray of any scan passed within 0.3 m of, over the region grown by 1 m.
class SeenCells {
 public:
  explicit SeenCells(const ConformanceWorld& w) {
    box_ = w.region;
    box_.min.array() -= 1.0;
    box_.max.array() += 1.0;
    for (const auto* list : {&w.scans, &w.extra_scans})
      for (const SensorScan& scan : *list) {
        const Vec3 o = scan.sensor.position;
        for (const Vec3& hit : scan.cloud.points) {
          const Vec3 ray = hit - o;
          const double length = ray.norm() + 0.3;  // past the hit: a TSDF's truncation band
          const Vec3 dir = ray / std::max(ray.norm(), 1e-9);
          for (double t = 0.0; t <= length; t += 0.05) mark(o + t * dir);
        }
      }
    // Dilate by 3 cells: "seen" means some ray came within about 0.3 m.
    std::unordered_set<long long> grown;
    for (long long k : cells_) {
      const Eigen::Vector3i c = unpack(k);
      for (int dx = -3; dx <= 3; ++dx)
        for (int dy = -3; dy <= 3; ++dy)
          for (int dz = -3; dz <= 3; ++dz) grown.insert(pack(c + Eigen::Vector3i(dx, dy, dz)));
    }
    cells_.swap(grown);
  }
  bool seen(const Vec3& p) const { return cells_.count(pack(cell(p))) != 0; }

 private:
  Eigen::Vector3i cell(const Vec3& p) const { return ((p - box_.min) / 0.1).array().floor().cast<int>(); }
  static long long pack(const Eigen::Vector3i& c) {
    return (long long)(c.x() + 4096) | ((long long)(c.y() + 4096) << 13) | ((long long)(c.z() + 4096) << 26);
  }
  static Eigen::Vector3i unpack(long long k) {
    return Eigen::Vector3i(int(k & 8191) - 4096, int((k >> 13) & 8191) - 4096, int((k >> 26) & 8191) - 4096);
  }
  void mark(const Vec3& p) {
    if (box_.contains(p)) cells_.insert(pack(cell(p)));
  }
  Aabb box_;
  std::unordered_set<long long> cells_;
};

// ---------------------------------------------------------------- the standard world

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

void integrate_scans(FieldSource& source, const std::vector<SensorScan>& scans) {
  MapUpdater* updater = source.map_updater();
  if (updater == nullptr) throw Error("integrate_scans: the field source has no map updater");
  for (const SensorScan& scan : scans) updater->integrate(scan.cloud, scan.sensor);
  updater->wait_until_current();
}

std::string format(const Violations& violations, std::size_t limit) {
  std::ostringstream s;
  for (std::size_t i = 0; i < violations.size() && i < limit; ++i) {
    s << "  [" << violations[i].check << "] " << violations[i].detail << '\n';
  }
  if (violations.size() > limit) s << "  ... and " << violations.size() - limit << " more\n";
  return s.str();
}

// ---------------------------------------------------------------- checks

Violations check_sign(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c,
                      const FieldRequest& r) {
  Violations out;
  Tally inside("sign", c), outside("sign", c);
  std::vector<Vec3> probes = uniform_points(w.region, 4000, 11);
  const std::vector<Vec3> near = near_surface_points(w, c.band, 2000, 12);
  probes.insert(probes.end(), near.begin(), near.end());
  const std::vector<Vec3> in = inside_points(w, 800, 21);
  probes.insert(probes.end(), in.begin(), in.end());
  const FieldSamples s = query(field, to_points(probes), false);
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const double exact = w.truth.distance(probes[i]);
    if (std::abs(exact) <= c.accuracy) continue;
    // Unknown space under occupied is solid by definition: it must read < 0 inside the real
    // solids, and may read < 0 outside them.
    if (s.status[i] != PointStatus::kObserved && !(exact < 0.0 && describes_geometry(s.status[i], r))) continue;
    std::ostringstream d;
    d << "at " << str(probes[i]) << " (" << to_string(s.status[i]) << ") exact " << exact << " m, read "
      << s.distance[i] << " m";
    Tally& t = exact < 0.0 ? inside : outside;
    if ((exact < 0.0) == (s.distance[i] < 0.0) && s.distance[i] != 0.0) t.pass();
    else t.fail(d.str() + (exact < 0.0 ? ": inside a solid must read < 0" : ": outside must read > 0"));
  }
  // A map from scans observes little of a solid's interior: the count is required where unknown
  // space counts as solid.
  if (!c.has_unknown_space || r.unknown_space == "occupied") inside.report(out, "points inside solids");
  else inside.report_failures(out, "points inside solids");
  outside.report(out, "points outside solids");
  return out;
}

Violations check_zero_crossing(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c,
                               const FieldRequest& r) {
  Violations out;
  Tally t("zero_crossing", c);
  const double step = 1.5 * c.accuracy + 1e-3;
  std::vector<Vec3> surface, plus, minus;
  for (const Vec3& p : near_surface_points(w, 0.05, 1500, 13)) {
    Vec3 g;
    const double d = w.truth.distance(p, &g);
    const Vec3 s = p - d * g;
    Vec3 gs;
    if (std::abs(w.truth.distance(s, &gs)) > 1e-6) continue;  // not a clean projection (edges, corners)
    // Skip surface points near edges, where the normal offset leaves the nearest face.
    if (std::abs(w.truth.distance(s + step * gs) - step) > 1e-6 || std::abs(w.truth.distance(s - step * gs) + step) > 1e-6)
      continue;
    surface.push_back(s);
    plus.push_back(s + step * gs);
    minus.push_back(s - step * gs);
  }
  const FieldSamples a = query(field, to_points(plus), false), b = query(field, to_points(minus), false);
  for (std::size_t i = 0; i < surface.size(); ++i) {
    if (a.status[i] != PointStatus::kObserved || !describes_geometry(b.status[i], r)) continue;
    if (a.distance[i] > 0.0 && b.distance[i] < 0.0) {
      t.pass();
    } else {
      std::ostringstream d;
      d << "across the surface at " << str(surface[i]) << ": " << a.distance[i] << " m at +" << step << " m, "
        << b.distance[i] << " m at -" << step << " m (expected > 0 then < 0)";
      t.fail(d.str());
    }
  }
  // Under free, the inside of a surface seen only from outside is unknown: counted under occupied.
  if (!c.has_unknown_space || r.unknown_space == "occupied") t.report(out, "surface crossings");
  else t.report_failures(out, "surface crossings");
  return out;
}

Violations check_accuracy(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c) {
  Violations out;
  Tally t("accuracy", c);
  const std::vector<Vec3> probes = near_surface_points(w, c.band, 2000, 14);
  const FieldSamples s = query(field, to_points(probes), false);
  for (std::size_t i = 0; i < probes.size(); ++i) {
    if (s.status[i] != PointStatus::kObserved) continue;
    const double exact = w.truth.distance(probes[i]);
    if (std::abs(s.distance[i] - exact) <= c.accuracy) {
      t.pass();
    } else {
      std::ostringstream d;
      d << "at " << str(probes[i]) << " exact " << exact << " m, read " << s.distance[i] << " m (accuracy "
        << c.accuracy << " m)";
      t.fail(d.str());
    }
  }
  t.report(out, "observed points near surfaces");
  return out;
}

Violations check_gradient(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c) {
  Violations out;
  Tally fd("gradient", c), direction("gradient", c);
  std::vector<Vec3> probes;
  for (const Vec3& p : near_surface_points(w, c.band, 3000, 15)) {
    if (std::abs(w.truth.distance(p)) >= 2.0 * c.accuracy + 1e-3) probes.push_back(p);
    if (probes.size() == 600) break;
  }
  const Eigen::Index n = Eigen::Index(probes.size());
  // Each probe and its six neighbours at +-fd_step, in one batch.
  Points all(3, 7 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    all.col(7 * i) = probes[std::size_t(i)];
    for (int a = 0; a < 3; ++a) {
      all.col(7 * i + 1 + 2 * a) = probes[std::size_t(i)] + c.fd_step * Vec3::Unit(a);
      all.col(7 * i + 2 + 2 * a) = probes[std::size_t(i)] - c.fd_step * Vec3::Unit(a);
    }
  }
  const FieldSamples s = query(field, all, true);
  for (Eigen::Index i = 0; i < n; ++i) {
    bool observed = true;
    for (int k = 0; k < 7; ++k) observed &= s.status[std::size_t(7 * i + k)] == PointStatus::kObserved;
    if (!observed) continue;
    const Vec3 p = probes[std::size_t(i)];
    const Vec3 g = s.gradient.col(7 * i);
    Vec3 diff;
    for (int a = 0; a < 3; ++a) diff[a] = (s.distance[7 * i + 1 + 2 * a] - s.distance[7 * i + 2 + 2 * a]) / (2 * c.fd_step);
    if ((g - diff).cwiseAbs().maxCoeff() <= c.gradient_tolerance && g.allFinite()) {
      fd.pass();
    } else {
      std::ostringstream d;
      d << "at " << str(p) << " gradient " << str(g) << ", finite differences " << str(diff) << " (tolerance "
        << c.gradient_tolerance << ")";
      fd.fail(d.str());
    }
    // "The nearest surface" is ambiguous where two are within the field's accuracy of each other.
    if (nearest_margin(w.truth, p) <= 2.0 * c.accuracy) continue;
    Vec3 exact;
    w.truth.distance(p, &exact);
    if (g.norm() > 0.0 && g.dot(exact) >= 0.5 * g.norm()) {
      direction.pass();
    } else {
      std::ostringstream d;
      d << "at " << str(p) << " gradient " << str(g) << " does not point away from the nearest surface (exact "
        << str(exact) << ")";
      direction.fail(d.str());
    }
  }
  fd.report(out, "observed points (finite differences)");
  direction.report(out, "observed points (direction)");
  return out;
}

Violations check_status(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c,
                        const FieldRequest& r) {
  Violations out;
  const Aabb b = field.bounds();
  if (b.empty()) {
    out.push_back({"status", "bounds() is empty"});
    return out;
  }
  // Outside: beyond each face and corner of bounds(), 0.05 .. 1 m out.
  std::vector<Vec3> outside;
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 half = 0.5 * b.size(), centre = b.centre();
  for (int i = 0; i < 200; ++i) {
    Vec3 dir(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    dir /= dir.cwiseAbs().cwiseQuotient(half).maxCoeff();  // onto the box's surface
    const Vec3 on = centre + dir;
    outside.push_back(on + (0.05 + 0.95 * u(rng)) * (on - centre).normalized());
  }
  const FieldSamples s = query(field, to_points(outside), true);
  int wrong_status = 0;
  for (std::size_t i = 0; i < outside.size(); ++i) {
    const Vec3& p = outside[i];
    std::ostringstream at;
    at << "outside bounds at " << str(p) << ": ";
    if (s.status[i] != PointStatus::kOutside) {
      if (++wrong_status <= 3) out.push_back({"status", at.str() + "status " + to_string(s.status[i]) + ", expected outside"});
      continue;
    }
    if (!std::isfinite(s.distance[i]) || !s.gradient.col(Eigen::Index(i)).allFinite()) {
      out.push_back({"status", at.str() + "the value or gradient is not finite"});
    } else if (c.has_unknown_space && r.unknown_space == "fixed" &&
               (s.distance[i] != r.unknown_distance || !s.gradient.col(Eigen::Index(i)).isZero())) {
      out.push_back({"status", at.str() + "read " + std::to_string(s.distance[i]) + " m under fixed, expected unknown_distance " +
                                   std::to_string(r.unknown_distance) + " m with zero gradient"});
    } else if (c.has_unknown_space && r.unknown_space == "occupied" && !(s.distance[i] < 0.0)) {
      out.push_back({"status", at.str() + "read " + std::to_string(s.distance[i]) + " m under occupied, expected < 0"});
    } else if (c.exact_outside && std::abs(s.distance[i] - w.truth.distance(p)) > c.accuracy) {
      out.push_back({"status", at.str() + "read " + std::to_string(s.distance[i]) + " m, exact " +
                                   std::to_string(w.truth.distance(p)) + " m"});
    }
    if (out.size() > 20) return out;
  }
  if (wrong_status > 3) out.push_back({"status", std::to_string(wrong_status) + " outside points in all had another status"});
  // Non-finite points.
  Points bad(3, 2);
  bad.col(0) = Vec3(std::nan(""), 0.0, 0.0);
  bad.col(1) = Vec3(0.0, std::numeric_limits<double>::infinity(), 0.0);
  const FieldSamples nf = query(field, bad, true);
  for (int i = 0; i < 2; ++i) {
    if (nf.status[std::size_t(i)] != PointStatus::kOutside || !std::isfinite(nf.distance[i]) || !nf.gradient.col(i).allFinite()) {
      out.push_back({"status", std::string("a non-finite point read ") + to_string(nf.status[std::size_t(i)]) + " " +
                                   std::to_string(nf.distance[i]) + " m: expected status outside and finite values"});
    }
  }
  if (!c.has_unknown_space) return out;
  // Unobserved: points no ray came near. A field may call them unknown (then the value follows
  // unknown_space) or, for a coarse notion of observed, observed.
  static thread_local const ConformanceWorld* cached_world = nullptr;
  static thread_local std::vector<Vec3> unseen;
  if (cached_world != &w) {
    const SeenCells seen(w);
    unseen.clear();
    for (const Vec3& p : uniform_points(w.region, 6000, 17)) {
      if (!seen.seen(p)) unseen.push_back(p);
    }
    cached_world = &w;
  }
  const FieldSamples us = query(field, to_points(unseen), true);
  Tally t("status", c);
  for (std::size_t i = 0; i < unseen.size(); ++i) {
    if (us.status[i] != PointStatus::kUnknown) continue;
    std::ostringstream d;
    d << "unobserved point " << str(unseen[i]) << " read " << us.distance[i] << " m under unknown_space: " << r.unknown_space;
    const double v = us.distance[i];
    if (!std::isfinite(v)) t.fail(d.str() + ": not finite");
    else if (r.unknown_space == "occupied" && !(v < 0.0)) t.fail(d.str() + ": expected < 0");
    else if (r.unknown_space == "fixed" && (v != r.unknown_distance || !us.gradient.col(Eigen::Index(i)).isZero()))
      t.fail(d.str() + ": expected unknown_distance " + std::to_string(r.unknown_distance) + " with zero gradient");
    else t.pass();
  }
  t.report(out, "unobserved points reported unknown");
  return out;
}

Violations check_batch(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c) {
  Violations out;
  std::vector<Vec3> probes = uniform_points(w.region, 300, 18);
  const std::vector<Vec3> near = near_surface_points(w, c.band, 200, 19);
  probes.insert(probes.end(), near.begin(), near.end());
  const FieldSamples batch = query(field, to_points(probes), true);
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const FieldSamples one = query(field, Points(probes[i]), true);
    const double dd = std::abs(one.distance[0] - batch.distance[Eigen::Index(i)]);
    const double dg = (one.gradient.col(0) - batch.gradient.col(Eigen::Index(i))).cwiseAbs().maxCoeff();
    if (one.status[0] != batch.status[i] || !(dd <= c.batch_tolerance) || !(dg <= c.batch_tolerance)) {
      std::ostringstream d;
      d << "at " << str(probes[i]) << " one point read " << one.distance[0] << " m (" << to_string(one.status[0])
        << "), in a batch " << batch.distance[Eigen::Index(i)] << " m (" << to_string(batch.status[i])
        << "); gradients differ by " << dg;
      out.push_back({"batch", d.str()});
      if (out.size() >= 5) break;
    }
  }
  return out;
}

Violations check_threads(FieldSource& source, const ConformanceWorld& w, const FieldContract& c) {
  Violations out;
  const FieldPtr snap = source.snapshot();
  if (!snap) return {{"threads", "snapshot() is null"}};
  std::vector<Vec3> probes = uniform_points(w.region, 1000, 20);
  const Points p = to_points(probes);
  const FieldSamples reference = query(*snap, p, true);
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&] {
      for (int round = 0; round < 4; ++round) {
        const FieldSamples s = query(*snap, p, true);
        if (s.distance != reference.distance || s.gradient != reference.gradient || s.status != reference.status) ++mismatches;
      }
    });
  }
  const std::uint64_t before = snap->revision();
  std::string integrate_error;
  if (source.map_updater() && !w.extra_scans.empty()) {
    try {
      integrate_scans(source, w.extra_scans);
    } catch (const std::exception& e) {
      integrate_error = e.what();
    }
  }
  for (auto& t : threads) t.join();
  if (mismatches > 0) {
    out.push_back({"threads", std::to_string(mismatches.load()) + " of 16 concurrent queries of one snapshot differed from the "
                                                                  "single-threaded answer"});
  }
  if (!integrate_error.empty()) out.push_back({"threads", "integrate() threw: " + integrate_error});
  if (source.map_updater() && !w.extra_scans.empty()) {
    const FieldSamples after = query(*snap, p, true);
    if (after.distance != reference.distance || after.status != reference.status) {
      out.push_back({"threads", "a snapshot changed after integrate(): snapshots must be immutable"});
    }
    const FieldPtr next = source.snapshot();
    if (!next || next->revision() <= before) {
      out.push_back({"threads", "integrate() published no snapshot with a larger revision"});
    }
  }
  return out;
}

// ---------------------------------------------------------------- suite

ConformanceSuite::ConformanceSuite(FieldFactory factory, FieldContract contract, const ConformanceWorld& world)
    : factory_(std::move(factory)), contract_(contract), world_(world) {}

std::shared_ptr<FieldSource> ConformanceSuite::source(const FieldRequest& request, Violations& out) {
  const std::string key = request.unknown_space + "/" + std::to_string(request.unknown_distance);
  for (const auto& [k, s] : built_) {
    if (k == key) return s;
  }
  std::shared_ptr<FieldSource> s;
  try {
    s = factory_(request);
    if (!s || !s->snapshot()) throw Error("the factory returned no field or no snapshot");
  } catch (const std::exception& e) {
    out.push_back({"build", "unknown_space " + request.unknown_space + ": " + e.what()});
    return nullptr;
  }
  built_.emplace_back(key, s);
  return s;
}

std::shared_ptr<FieldSource> ConformanceSuite::field(const FieldRequest& request) {
  Violations v;
  auto s = source(request, v);
  if (!s) throw Error("field conformance: " + (v.empty() ? std::string("no field") : v.front().detail));
  return s;
}

namespace {
void append(Violations& to, const Violations& from) { to.insert(to.end(), from.begin(), from.end()); }
}  // namespace

Violations ConformanceSuite::geometry() {
  Violations out;
  const FieldRequest free;  // unknown_space: free
  auto s = source(free, out);
  if (!s) return out;
  const FieldPtr f = s->snapshot();
  append(out, check_sign(*f, world_, contract_, free));
  append(out, check_zero_crossing(*f, world_, contract_, free));
  append(out, check_accuracy(*f, world_, contract_));
  append(out, check_gradient(*f, world_, contract_));
  if (contract_.has_unknown_space) {
    // Under occupied the sign must hold in unknown space as well.
    FieldRequest occupied;
    occupied.unknown_space = "occupied";
    if (auto o = source(occupied, out)) {
      append(out, check_sign(*o->snapshot(), world_, contract_, occupied));
      append(out, check_zero_crossing(*o->snapshot(), world_, contract_, occupied));
    }
  }
  return out;
}

Violations ConformanceSuite::status() {
  Violations out;
  const std::vector<std::string> policies =
      contract_.has_unknown_space ? std::vector<std::string>{"occupied", "free", "fixed"} : std::vector<std::string>{"free"};
  for (const std::string& policy : policies) {
    FieldRequest r;
    r.unknown_space = policy;
    if (auto s = source(r, out)) append(out, check_status(*s->snapshot(), world_, contract_, r));
  }
  return out;
}

Violations ConformanceSuite::batch() {
  Violations out;
  if (auto s = source(FieldRequest{}, out)) append(out, check_batch(*s->snapshot(), world_, contract_));
  return out;
}

Violations ConformanceSuite::threads() {
  Violations out;
  // A field of its own: integrating the extra scan changes it.
  std::shared_ptr<FieldSource> s;
  try {
    s = factory_(FieldRequest{});
  } catch (const std::exception& e) {
    out.push_back({"build", e.what()});
    return out;
  }
  if (!s || !s->snapshot()) return {{"build", "the factory returned no field or no snapshot"}};
  append(out, check_threads(*s, world_, contract_));
  return out;
}

Violations ConformanceSuite::all() {
  Violations out = geometry();
  append(out, status());
  append(out, batch());
  append(out, threads());
  return out;
}

}  // namespace c3to::testing
