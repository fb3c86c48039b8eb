// The voxel_esdf_field plugin through the registry: parameters, snapshots, bad input, files.

#include "scene.hpp"

#include <c3to/error.hpp>
#include <c3to/plugin_registry.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <thread>

namespace {

using namespace c3to;
using namespace c3to::voxel::test;

struct Plugin {
  PluginRegistry registry;
  Plugin() { registry.load_file(C3TO_BUILD_DIR "/lib/c3to/plugins/c3to_voxel_esdf_field.so"); }
  std::unique_ptr<FieldSource> make(std::map<std::string, ParamValue> values = {}) {
    const ClassEntry* e = registry.find("voxel_esdf_field");
    EXPECT_NE(e, nullptr);
    Params p = Params::defaults(e->schema, "test params");
    for (auto& kv : values) p.set(kv.first, kv.second);
    return registry.create<FieldSource>("voxel_esdf_field", p);
  }
};

const World& test_world() {
  static const World w = room_with({sphere(Vec3(1.5, 0, 0.5), 0.4)});
  return w;
}

SensorScan test_scan() {
  DepthCamera camera = small_camera(64, 48);
  return camera.capture(test_world(), look_at(Vec3(-1, 0, 1.2), Vec3(1.5, 0, 0.3)));
}

std::string temp_path(const char* name) { return ::testing::TempDir() + name; }

TEST(VoxelEsdfPlugin, IntegratesAndPublishesImmutableSnapshots) {
  Plugin plugin;
  auto field = plugin.make();
  ASSERT_NE(field->map_updater(), nullptr);
  const FieldPtr before = field->snapshot();
  ASSERT_NE(before, nullptr);
  const std::size_t memory_before = field->memory_bytes();
  const SensorScan s = test_scan();
  const IntegrationReport r = field->map_updater()->integrate(s.cloud, s.sensor);
  EXPECT_EQ(r.points_used, s.cloud.size());
  const FieldPtr after = field->snapshot();
  EXPECT_GT(after->revision(), before->revision());
  EXPECT_GT(field->memory_bytes(), memory_before);
  const Vec3 probe(0.9, 0, 0.5);  // 20 cm in front of the sphere's visible side
  FieldSamples a, b;
  before->evaluate(Points(probe), a, false);
  after->evaluate(Points(probe), b, false);
  EXPECT_NE(a.status[0], PointStatus::kObserved);
  EXPECT_EQ(b.status[0], PointStatus::kObserved);
  EXPECT_NEAR(b.distance[0], 0.2, 0.05);
  // A later scan does not change a published snapshot.
  field->map_updater()->integrate(s.cloud, s.sensor);
  FieldSamples again;
  after->evaluate(Points(probe), again, false);
  EXPECT_EQ(again.distance[0], b.distance[0]);
  EXPECT_NE(after->describe().find("voxel_esdf_field"), std::string::npos);
}

TEST(VoxelEsdfPlugin, SnapshotsCanBeReadWhileTheMapIntegrates) {
  Plugin plugin;
  auto field = plugin.make();
  const SensorScan s = test_scan();
  std::atomic<bool> done{false};
  std::uint64_t last_revision = 0;
  bool monotonic = true;
  std::thread reader([&] {
    Points probes(3, 64);
    for (int i = 0; i < 64; ++i) probes.col(i) = Vec3(0.02 * i, 0.1, 0.5);
    FieldSamples out;
    while (!done) {
      const FieldPtr snap = field->snapshot();
      monotonic &= snap->revision() >= last_revision;
      last_revision = snap->revision();
      snap->evaluate(probes, out, true);
    }
  });
  for (int k = 0; k < 4; ++k) field->map_updater()->integrate(s.cloud, s.sensor);
  done = true;
  reader.join();
  EXPECT_TRUE(monotonic);
  EXPECT_EQ(field->snapshot()->revision(), 5u);  // the empty map's, then one per scan
}

TEST(VoxelEsdfPlugin, BadPointsAreSkippedAndCounted) {
  Plugin plugin;
  auto field = plugin.make({{"max_range", 5.0}});
  PointCloud cloud;
  cloud.points = {Vec3(1, 0, 0), Vec3(std::nan(""), 0, 0), Vec3(0, std::numeric_limits<double>::infinity(), 0),
                  Vec3(50, 0, 0), Vec3(0.01, 0, 0.52)};
  Pose pose;
  pose.position = Vec3(0, 0, 0.5);
  const IntegrationReport r = field->map_updater()->integrate(cloud, pose);
  EXPECT_EQ(r.points_used, 1u);
  EXPECT_EQ(r.points_rejected_non_finite, 2u);
  EXPECT_EQ(r.points_rejected_too_far, 1u);    // 50 m away
  EXPECT_EQ(r.points_rejected_too_close, 1u);  // 2 cm from the sensor
  // An empty cloud is a no-op.
  const IntegrationReport empty = field->map_updater()->integrate(PointCloud{}, pose);
  EXPECT_EQ(empty.points_used, 0u);
}

TEST(VoxelEsdfPlugin, BadPosesAndParametersAreClearErrors) {
  Plugin plugin;
  auto field = plugin.make();
  Pose bad;
  bad.orientation = Eigen::Quaterniond(1, 1, 0, 0);
  try {
    field->map_updater()->integrate(test_scan().cloud, bad);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unit quaternion"), std::string::npos) << e.what();
  }
  // The schema rejects voxel_size <= 0 before construction; the core checks on its own too.
  const ParamSpec* spec = plugin.registry.find("voxel_esdf_field")->schema.find("voxel_size");
  EXPECT_FALSE(spec->check(0.0).empty());
  EXPECT_FALSE(spec->check(-1.0).empty());
  voxel::Config c;
  c.voxel_size = 0.0;
  EXPECT_THROW(voxel::VoxelEsdfMap{c}, Error);
  c = voxel::Config{};
  c.block_size = 6;
  EXPECT_THROW(voxel::VoxelEsdfMap{c}, Error);
  EXPECT_THROW(plugin.make({{"unknown_space", std::string("maybe")}}), Error);
  EXPECT_THROW(plugin.make({{"bounds_min", std::vector<double>{1, 1, 1}}}), Error);
  try {
    plugin.make({{"unknown_space", std::string("free")}, {"unknown_margin", 2.5}});  // esdf_max_distance is 2
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown_margin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("esdf_max_distance"), std::string::npos) << e.what();
  }
  try {
    plugin.make({{"unknown_space", std::string("free")}, {"unknown_max_distance", -0.5}});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown_max_distance"), std::string::npos) << e.what();
  }
  // A map that would not fit in int16 voxel coordinates.
  EXPECT_THROW(plugin.make({{"voxel_size", 0.01}, {"bounds_min", std::vector<double>{-1e3, 0, 0}},
                            {"bounds_max", std::vector<double>{1e3, 1, 1}}}),
               Error);
}

// The schema and the core's validate() are one range: voxel_size in [0.005, 10] m (a smaller
// voxel is below any depth sensor's noise) and max_incidence_deg in [1, 90] (a narrower cone
// keeps no ray of a real scan), accepted at the edges and refused just beyond them, from the
// parameters and from a Config built in code alike.
TEST(VoxelEsdfPlugin, VoxelSizeAndIncidenceAreCheckedAtTheSameEdgesEverywhere) {
  Plugin plugin;
  const ParamSchema& schema = plugin.registry.find("voxel_esdf_field")->schema;
  const auto accepted = [&](const std::string& name, double value) {
    voxel::Config c;
    c.voxel_size = name == "voxel_size" ? value : c.voxel_size;
    c.max_incidence_deg = name == "max_incidence_deg" ? value : c.max_incidence_deg;
    c.esdf_max_distance = std::max(c.esdf_max_distance, 2.0 * c.voxel_size);  // > voxel_size, for the large edge
    bool core = true;
    try {
      c.validate("test");
    } catch (const Error& e) {
      core = false;
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
    const bool in_schema = schema.find(name)->check(value).empty();
    EXPECT_EQ(core, in_schema) << name << " = " << value;
    return core;
  };
  EXPECT_TRUE(accepted("voxel_size", 0.005));
  EXPECT_FALSE(accepted("voxel_size", 0.0049));
  EXPECT_TRUE(accepted("voxel_size", 10.0));
  EXPECT_FALSE(accepted("voxel_size", 10.01));
  EXPECT_TRUE(accepted("max_incidence_deg", 1.0));
  EXPECT_FALSE(accepted("max_incidence_deg", 0.5));
  EXPECT_TRUE(accepted("max_incidence_deg", 90.0));
  EXPECT_FALSE(accepted("max_incidence_deg", 90.5));
  EXPECT_NO_THROW(plugin.make({{"max_incidence_deg", 1.0}}));
  EXPECT_THROW(plugin.make({{"max_incidence_deg", 0.5}}), Error);
}

TEST(VoxelEsdfPlugin, AHugeMapStopsAtItsMemoryCapAndCounts) {
  Plugin plugin;
  auto field = plugin.make({{"voxel_size", 0.02}, {"max_memory_mb", std::int64_t{1}}});
  const SensorScan s = test_scan();
  const IntegrationReport r = field->map_updater()->integrate(s.cloud, s.sensor);
  EXPECT_GT(r.points_rejected_capacity, 0u);
  EXPECT_LE(field->memory_bytes(), std::size_t{1} << 20);
  FieldSamples out;
  field->snapshot()->evaluate(Points::Zero(3, 3), out, true);
  EXPECT_TRUE(out.distance.allFinite());
}

TEST(VoxelEsdfPlugin, SaveAndLoadRoundTrip) {
  Plugin plugin;
  auto field = plugin.make({{"voxel_size", 0.1}});
  const SensorScan s = test_scan();
  field->map_updater()->integrate(s.cloud, s.sensor);
  const std::string path = temp_path("voxel_roundtrip.c3vox");
  field->save(path);
  auto loaded = plugin.make({{"map_file", path}, {"voxel_size", 0.5}});  // the file's voxel size wins
  Points probes(3, 4);
  probes << Vec3(1.5, 0, 1.1), Vec3(1.0, 0.3, 0.4), Vec3(0.5, -0.2, 0.2), Vec3(0, 0, 0.6);
  FieldSamples a, b;
  field->snapshot()->evaluate(probes, a, true);
  loaded->snapshot()->evaluate(probes, b, true);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.status[i], b.status[i]);
    EXPECT_NEAR(a.distance[i], b.distance[i], 1e-5);
  }
  std::remove(path.c_str());
}

void expect_load_error(Plugin& plugin, const std::string& path, const std::string& fragment) {
  try {
    plugin.make({{"map_file", path}});
    FAIL() << "expected an error for " << path;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(VoxelEsdfPlugin, TruncatedForeignAndWrongVersionFilesAreClearErrors) {
  Plugin plugin;
  auto field = plugin.make();
  const SensorScan s = test_scan();
  field->map_updater()->integrate(s.cloud, s.sensor);
  const std::string path = temp_path("voxel_good.c3vox");
  field->save(path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto write = [](const std::string& p, const std::string& content) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << content;
  };
  const std::string truncated = temp_path("voxel_truncated.c3vox");
  write(truncated, bytes.substr(0, bytes.size() - 100));
  expect_load_error(plugin, truncated, "truncated");
  const std::string short_file = temp_path("voxel_short.c3vox");
  write(short_file, bytes.substr(0, 10));
  expect_load_error(plugin, short_file, "truncated");
  std::string versioned = bytes;
  versioned[8] = 7;
  const std::string wrong_version = temp_path("voxel_version.c3vox");
  write(wrong_version, versioned);
  expect_load_error(plugin, wrong_version, "version 7");
  const std::string foreign = temp_path("voxel_foreign.c3vox");
  write(foreign, std::string(200, 'x'));
  expect_load_error(plugin, foreign, "not a c3to voxel map");
  expect_load_error(plugin, temp_path("voxel_missing.c3vox"), "cannot open");
  for (const auto& p : {path, truncated, short_file, wrong_version, foreign}) std::remove(p.c_str());
}

}  // namespace
