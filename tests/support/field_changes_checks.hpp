#pragma once
// Checks of FieldSource::export_changes / apply_changes shared by the tests of the fields that
// map (voxel_esdf_field, octomap_field): a copy fed by a full export and then by changes reads
// what the mapping source reads, and bad bytes are refused with a clear error.

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>
#include <c3to/sensor_sim.hpp>
#include <c3to/world.hpp>

#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace c3to::test {

/// A grid of nx * ny * nz points spanning [lo, hi].
inline Points probe_grid(const Vec3& lo, const Vec3& hi, int nx, int ny, int nz) {
  Points p(3, nx * ny * nz);
  int k = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int l = 0; l < nz; ++l) {
        const Vec3 t((i + 0.5) / nx, (j + 0.5) / ny, (l + 0.5) / nz);
        p.col(k++) = lo + (hi - lo).cwiseProduct(t);
      }
  return p;
}

/// How close a copy's distances must be: within `exact` at all but `fraction_beyond` of the
/// probes, and within `at_most` at every one.
struct ReadingTolerance {
  double exact = 1e-6;
  double fraction_beyond = 0.0;
  double at_most = 1e-6;
};

/// Expects the same status at every probe and distances within `tolerance`; returns how many
/// probes were observed (a comparison of two empty maps proves nothing).
inline int expect_same_readings(const DistanceField& expected, const DistanceField& actual, const Points& probes,
                                const ReadingTolerance& tolerance) {
  FieldSamples e, a;
  expected.evaluate(probes, e, false);
  actual.evaluate(probes, a, false);
  int observed = 0, status_mismatches = 0, distance_mismatches = 0, beyond_exact = 0;
  for (Eigen::Index k = 0; k < probes.cols(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (e.status[i] == PointStatus::kObserved) ++observed;
    if (e.status[i] != a.status[i]) {
      if (status_mismatches++ < 5) {
        ADD_FAILURE() << "status at [" << probes.col(k).transpose() << "]: expected " << to_string(e.status[i]) << ", got "
                      << to_string(a.status[i]);
      }
    }
    if (!(std::abs(e.distance[k] - a.distance[k]) <= tolerance.exact)) ++beyond_exact;
    if (!(std::abs(e.distance[k] - a.distance[k]) <= tolerance.at_most)) {
      if (distance_mismatches++ < 5) {
        ADD_FAILURE() << "distance at [" << probes.col(k).transpose() << "]: expected " << e.distance[k] << ", got "
                      << a.distance[k];
      }
    }
  }
  EXPECT_EQ(status_mismatches, 0);
  EXPECT_EQ(distance_mismatches, 0);
  EXPECT_LE(beyond_exact, tolerance.fraction_beyond * double(probes.cols()))
      << beyond_exact << " of " << probes.cols() << " probes differ by more than " << tolerance.exact << " m";
  return observed;
}

/// The message of the c3to::Error `f` throws; fails when it throws none.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no c3to::Error was thrown";
  return {};
}

/// The test scene every change test maps: a room (so that every ray returns) with a box in it.
inline World changes_world() {
  std::vector<Primitive> all;
  auto plane = [&](const Vec3& point, const Vec3& normal) {
    Primitive p;
    p.type = Primitive::Type::kPlane;
    p.centre = point;
    p.normal = normal;
    all.push_back(p);
  };
  plane(Vec3(3, 0, 0), -Vec3::UnitX());
  plane(Vec3(-3, 0, 0), Vec3::UnitX());
  plane(Vec3(0, 3, 0), -Vec3::UnitY());
  plane(Vec3(0, -3, 0), Vec3::UnitY());
  plane(Vec3(0, 0, 0), Vec3::UnitZ());
  plane(Vec3(0, 0, 2.5), -Vec3::UnitZ());
  Primitive box;
  box.type = Primitive::Type::kBox;
  box.centre = Vec3(1.2, 0.4, 0.6);
  box.size = Vec3(0.6, 0.8, 1.2);
  all.push_back(box);
  return World(all);
}

/// A depth camera of `width` x `height` rays over `fov_deg` at `position` looking at `target`.
inline SensorScan camera_scan(const World& world, int width, int height, double fov_deg, const Vec3& position,
                              const Vec3& target) {
  DepthCameraOptions o;
  o.width = width;
  o.height = height;
  o.horizontal_fov_deg = fov_deg;
  o.max_range = 8;
  o.range_noise_stddev = 0.0;
  DepthCamera camera(o);
  const Vec3 x = (target - position).normalized();
  const Vec3 y = Vec3::UnitZ().cross(x).normalized();
  const Vec3 z = x.cross(y);
  Eigen::Matrix3d r;
  r << x, y, z;
  Pose pose;
  pose.position = position;
  pose.orientation = Eigen::Quaterniond(r).normalized();
  return camera.capture(world, pose);
}

/// Scan A: a wide view of most of the room; scan B: a narrow view of the box from the other
/// side (little of the map changes).
inline SensorScan changes_scan_a(const World& w) { return camera_scan(w, 96, 72, 100, Vec3(-2.4, -1.8, 1.4), Vec3(1.2, 0.4, 0.6)); }
inline SensorScan changes_scan_b(const World& w) { return camera_scan(w, 12, 9, 20, Vec3(2.4, 1.8, 1.0), Vec3(1.2, 0.4, 0.6)); }

inline void integrate(FieldSource& source, const SensorScan& scan) {
  source.map_updater()->integrate_with_free_rays(scan.cloud, scan.free_ray_ends, scan.sensor);
  source.map_updater()->wait_until_current();
}

/// Feeds `mapping` scans A then B, and a fresh copy (`make`) the full export at A, then the
/// changes A -> B: the copy must read what the mapping source reads at every probe, at A and
/// at B; the changes must be much smaller than a full export (`max_ratio` of it).
inline void check_full_export_then_changes(const std::function<std::shared_ptr<FieldSource>()>& make,
                                           const Points& probes, const ReadingTolerance& tolerance, double max_ratio) {
  const World world = changes_world();
  auto mapping = make();
  auto copy = make();
  integrate(*mapping, changes_scan_a(world));
  const FieldChanges full = mapping->export_changes(0);
  EXPECT_EQ(full.base, 0u);
  ASSERT_GT(full.revision, 0u);
  EXPECT_EQ(copy->apply_changes(full.bytes.data(), full.bytes.size()), full.revision);
  {
    SCOPED_TRACE("after the full export at scan A");
    EXPECT_GT(expect_same_readings(*mapping->snapshot(), *copy->snapshot(), probes, tolerance), probes.cols() / 10);
  }
  EXPECT_TRUE(mapping->export_changes(full.revision).bytes.empty()) << "nothing changed since";

  integrate(*mapping, changes_scan_b(world));
  const FieldChanges delta = mapping->export_changes(full.revision);
  EXPECT_EQ(delta.base, full.revision);
  EXPECT_GT(delta.revision, full.revision);
  ASSERT_FALSE(delta.bytes.empty());
  EXPECT_EQ(copy->apply_changes(delta.bytes.data(), delta.bytes.size()), delta.revision);
  {
    SCOPED_TRACE("after the changes A -> B");
    expect_same_readings(*mapping->snapshot(), *copy->snapshot(), probes, tolerance);
  }
  const FieldChanges full_b = mapping->export_changes(0);
  EXPECT_LT(double(delta.bytes.size()), max_ratio * double(full_b.bytes.size()))
      << "changes " << delta.bytes.size() << " bytes, full export " << full_b.bytes.size() << " bytes";
  std::cout << "changes A -> B: " << delta.bytes.size() << " bytes; full export at B: " << full_b.bytes.size() << " bytes\n";
  // A late joiner catches up from a full export of B alone.
  auto late = make();
  late->apply_changes(full_b.bytes.data(), full_b.bytes.size());
  SCOPED_TRACE("a late joiner from the full export at B");
  expect_same_readings(*mapping->snapshot(), *late->snapshot(), probes, tolerance);
}

/// A full export of `mapping` (after scan A) applied to `other` (another resolution) is refused
/// with an error that says `expected`.
inline void check_other_resolution_refused(FieldSource& mapping, FieldSource& other, const std::string& expected) {
  integrate(mapping, changes_scan_a(changes_world()));
  const FieldChanges full = mapping.export_changes(0);
  const std::string message = error_of([&] { other.apply_changes(full.bytes.data(), full.bytes.size()); });
  EXPECT_NE(message.find(expected), std::string::npos) << message;
}

/// Bad bytes are refused with an error naming what is wrong, and leave the copy as it was: it
/// then still applies the right changes. `other_class` makes a mapping source of another class.
inline void check_bad_changes_are_refused(const std::function<std::shared_ptr<FieldSource>()>& make,
                                          const std::function<std::shared_ptr<FieldSource>()>& other_class,
                                          const std::string& class_name) {
  const World world = changes_world();
  auto mapping = make();
  integrate(*mapping, changes_scan_a(world));
  const FieldChanges full = mapping->export_changes(0);
  integrate(*mapping, changes_scan_b(world));
  const FieldChanges delta = mapping->export_changes(full.revision);
  ASSERT_FALSE(delta.bytes.empty());

  // Changes on a copy that holds nothing, or another revision.
  auto copy = make();
  EXPECT_NE(error_of([&] { copy->apply_changes(delta.bytes.data(), delta.bytes.size()); })
                .find("they apply to revision " + std::to_string(full.revision) + ", this source holds none"),
            std::string::npos);
  copy->apply_changes(full.bytes.data(), full.bytes.size());
  const FieldPtr before = copy->snapshot();
  integrate(*mapping, changes_scan_a(world));  // a third scan: changes B -> C
  const FieldChanges later = mapping->export_changes(delta.revision);
  if (!later.bytes.empty()) {
    EXPECT_NE(error_of([&] { copy->apply_changes(later.bytes.data(), later.bytes.size()); })
                  .find("this source holds revision " + std::to_string(full.revision)),
              std::string::npos);
  }

  // Another class's bytes.
  auto other = other_class();
  integrate(*other, changes_scan_a(world));
  const FieldChanges foreign = other->export_changes(0);
  EXPECT_NE(error_of([&] { copy->apply_changes(foreign.bytes.data(), foreign.bytes.size()); }).find("come from class"),
            std::string::npos);

  // Truncated anywhere: in the header, in the payload, one byte short.
  for (const std::size_t size : {std::size_t(5), std::size_t(30), delta.bytes.size() / 2, delta.bytes.size() - 1}) {
    const std::string message = error_of([&] { copy->apply_changes(delta.bytes.data(), size); });
    EXPECT_NE(message.find("truncated"), std::string::npos) << size << " bytes: " << message;
    EXPECT_NE(message.find(class_name), std::string::npos) << message;
  }
  // Trailing bytes.
  std::vector<std::uint8_t> longer = delta.bytes;
  longer.push_back(0);
  EXPECT_NE(error_of([&] { copy->apply_changes(longer.data(), longer.size()); }).find("trailing bytes"), std::string::npos);
  // A flipped byte in the payload, in the class name, in the magic.
  std::vector<std::uint8_t> corrupt = delta.bytes;
  corrupt[corrupt.size() - 3] ^= 0x5a;
  EXPECT_NE(error_of([&] { copy->apply_changes(corrupt.data(), corrupt.size()); }).find("corrupted"), std::string::npos);
  corrupt = delta.bytes;
  corrupt[17] ^= 0x20;
  EXPECT_NE(error_of([&] { copy->apply_changes(corrupt.data(), corrupt.size()); }).find("come from class"),
            std::string::npos);
  corrupt = delta.bytes;
  corrupt[0] = 'X';
  EXPECT_NE(error_of([&] { copy->apply_changes(corrupt.data(), corrupt.size()); }).find("not c3to field changes"),
            std::string::npos);
  EXPECT_NE(error_of([&] { copy->apply_changes(nullptr, 0); }).find("truncated"), std::string::npos);

  // Nothing of that changed the copy, which still takes the right changes.
  EXPECT_EQ(copy->snapshot(), before);
  EXPECT_EQ(copy->apply_changes(delta.bytes.data(), delta.bytes.size()), delta.revision);
  EXPECT_THROW(mapping->export_changes(later.revision + 1), Error);
}

}  // namespace c3to::test
