// The map tools of the command line as a user meets them: `c3to info` on the field plugins' own
// formats (read through their file inspectors) and on meshes, `c3to probe` of a pipeline's field
// against exact geometry, `c3to scan` against the scenario's ground truth, and the input checks
// of `c3to map`.

#include "cli_support.hpp"
#include "temp_dir.hpp"

#include <c3to/builtin.hpp>
#include <c3to/io.hpp>
#include <c3to/plugin_registry.hpp>
#include <c3to/scenario.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

using c3to_cli::run;

/// A closed 2 m wall of points at x = 2 (y, z in [-1, 1]) seen from the origin.
std::string wall_cloud(const c3to::test::TempDir& dir) {
  c3to::PointCloud cloud;
  for (double y = -1.0; y <= 1.0001; y += 0.05)
    for (double z = -1.0; z <= 1.0001; z += 0.05) cloud.points.emplace_back(2.0, y, z);
  const std::string path = dir.file("wall.xyz");
  c3to::io::write_xyz(path, cloud);
  return path;
}

TEST(InfoCli, AnOctomapIsReadThroughThePluginWithoutOctomapChatter) {
  c3to::test::TempDir dir;
  const std::string map = dir.file("wall.bt");
  const auto made = run("map " + wall_cloud(dir) + " -o " + map + " --sensor 0 0 0 --param resolution=0.1");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const auto info = run("info " + map);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("OctoMap OcTree (binary .bt"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("resolution  0.1 m"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("occupied"), std::string::npos) << info.output;
  // The OctoMap library's own progress lines stay off the terminal, for writing and reading.
  for (const auto* output : {&made.output, &info.output}) {
    EXPECT_EQ(output->find("Reading binary octree"), std::string::npos) << *output;
    EXPECT_EQ(output->find("Writing"), std::string::npos) << *output;
    EXPECT_EQ(output->find(" done."), std::string::npos) << *output;
  }

  // A truncated copy is the plugin's clear error, not OctoMap's raw reader.
  std::ifstream in(map, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = dir.write("cut.bt", bytes.substr(0, bytes.size() - 40));
  const auto bad = run("info " + cut);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("cut.bt: truncated or corrupt .bt file"), std::string::npos) << bad.output;
}

TEST(InfoCli, AVoxelMapReportsItsGridAndObservedBounds) {
  c3to::test::TempDir dir;
  const std::string map = dir.file("wall.c3vox");
  const auto made = run("map " + wall_cloud(dir) + " -o " + map +
                        " --field voxel_esdf_field --sensor 0 0 0 --param voxel_size=0.1 --param max_range=5");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const auto info = run("info " + map);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("c3to voxel map"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("voxel size  0.1 m"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("observed voxels"), std::string::npos) << info.output;
  // Observed space reaches from the sensor to just behind the wall at x = 2.
  EXPECT_NE(info.output.find("bounds  [-0."), std::string::npos) << info.output;

  const auto junk = run("info " + dir.write("junk.c3vox", "C3TOVOXM but not really"));
  EXPECT_EQ(junk.exit_code, 2) << junk.output;
  EXPECT_NE(junk.output.find("junk.c3vox"), std::string::npos) << junk.output;
}

#ifdef C3TO_TEST_SIREN
TEST(InfoCli, ASirenModelReportsItsArchitectureAndParameterCount) {
  c3to::test::TempDir dir;
  c3to::PluginRegistry& registry = c3to::default_registry();
  const c3to::ClassEntry* entry = registry.find("siren_field");
  ASSERT_NE(entry, nullptr);
  c3to::Params params = c3to::Params::defaults(entry->schema, "test");
  params.set("hidden_layers", std::int64_t{2});
  params.set("hidden_width", std::int64_t{16});
  params.set("bounds_min", std::vector<double>{-1, -2, -3});
  params.set("bounds_max", std::vector<double>{1, 2, 3});
  const std::string model = dir.file("small.pt");
  registry.create<c3to::FieldSource>("siren_field", params)->save(model);

  const auto info = run("info " + model);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("SIREN MLP"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("2 sine layers of width 16 (3 -> 16 -> 16 -> 1)"), std::string::npos) << info.output;
  const int parameters = (3 * 16 + 16) + (16 * 16 + 16) + (16 + 1);
  EXPECT_NE(info.output.find("parameters  " + std::to_string(parameters) + " "), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("bounds  [-1 -2 -3] .. [1 2 3]"), std::string::npos) << info.output;

  const auto junk = run("info " + dir.write("junk.pt", "not a zip archive"));
  EXPECT_EQ(junk.exit_code, 2) << junk.output;
  EXPECT_NE(junk.output.find("junk.pt"), std::string::npos) << junk.output;
}
#endif

TEST(InfoCli, AMeshReportsTheBoundsOfItsTrianglesAndItsDegenerateOnes) {
  c3to::test::TempDir dir;
  // Two triangles of a unit square, one degenerate (collinear) triangle, a stray vertex far away
  // and a line primitive out to it: neither is a surface.
  const std::string mesh = dir.write("square.obj",
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0 0\nv 771 0 0\n"
                                     "f 1 2 3\nf 1 3 4\nf 1 5 2\nl 1 6\n");
  const auto info = run("info " + mesh);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("triangles 3 (1 degenerate)"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("bounds  [0 0 0] .. [1 1 0]"), std::string::npos) << info.output;
}

TEST(InfoCli, AnUnknownExtensionSaysWhatInfoReads) {
  c3to::test::TempDir dir;
  const auto info = run("info " + dir.write("thing.qqq", "hello"));
  EXPECT_EQ(info.exit_code, 2) << info.output;
  EXPECT_NE(info.output.find("no reader for the extension '.qqq'"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find(".c3vox"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find(".bt"), std::string::npos) << info.output;
}

// ------------------------------------------------------------------------------------------
// probe

const std::string kPipeline = std::string(C3TO_SOURCE_DIR) + "/examples/pipelines/ceres.yaml";
const std::string kScenario = std::string(C3TO_SOURCE_DIR) + "/examples/scenarios/s1_corridor_one_obstacle.yaml";

struct ProbeRow {
  c3to::Vec3 point, gradient;
  double distance;
  std::string status;
};

std::vector<ProbeRow> read_probe_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,z,distance,gx,gy,gz,status");
  std::vector<ProbeRow> rows;
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream fields(line);
    ProbeRow r;
    fields >> r.point.x() >> r.point.y() >> r.point.z() >> r.distance >> r.gradient.x() >> r.gradient.y() >>
        r.gradient.z() >> r.status;
    rows.push_back(r);
  }
  return rows;
}

TEST(ProbeCli, ALineThroughTheExactFieldGivesTheTrueDistancesAndGradients) {
  c3to::test::TempDir dir;
  const std::string csv = dir.file("line.csv");
  // Above the S1 floor, far from the walls and the pole: the distance is the height.
  const auto out = run("probe --pipeline " + kPipeline + " --scenario " + kScenario +
                       " --line 0 0 0.25 0 0 1 --n 4 -o " + csv);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::vector<ProbeRow> rows = read_probe_csv(csv);
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(rows[i].point.z(), 0.25 * (i + 1), 1e-6);
    EXPECT_NEAR(rows[i].distance, 0.25 * (i + 1), 1e-6);
    EXPECT_NEAR((rows[i].gradient - c3to::Vec3::UnitZ()).norm(), 0.0, 1e-6);
    EXPECT_EQ(rows[i].status, "observed");
  }
}

TEST(ProbeCli, PointsFromACsvIncludingOneInsideAWall) {
  c3to::test::TempDir dir;
  const std::string points = dir.write("points.csv", "x,y,z\n0,0,1.5\n0,-3.75,2.0  # inside the right wall\n");
  const std::string csv = dir.file("points_out.csv");
  const auto out = run("probe --pipeline " + kPipeline + " --scenario " + kScenario + " --points " + points + " -o " + csv);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::vector<ProbeRow> rows = read_probe_csv(csv);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[1].distance, -0.25, 1e-6);  // the wall is 0.5 m thick
  EXPECT_NEAR(rows[1].gradient.norm(), 1.0, 1e-6);

  const std::string bad = dir.write("bad.csv", "0,0,1\n1,2\n");
  const auto refused = run("probe --pipeline " + kPipeline + " --scenario " + kScenario + " --points " + bad);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("bad.csv:2: expected three numbers x,y,z"), std::string::npos) << refused.output;
  const auto two = run("probe --pipeline " + kPipeline + " --points " + bad + " --slice z=1");
  EXPECT_EQ(two.exit_code, 2) << two.output;
  EXPECT_NE(two.output.find("exactly one of"), std::string::npos) << two.output;
}

TEST(ProbeCli, ASliceIsACsvGridAndAHeatMap) {
  c3to::test::TempDir dir;
  const std::string csv = dir.file("slice.csv");
  const auto out = run("probe --pipeline " + kPipeline + " --scenario " + kScenario +
                       " --slice z=1.5 --min -1 -3.9 0 --max 4 3.9 0 --step 0.1 -o " + csv);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::vector<ProbeRow> rows = read_probe_csv(csv);
  ASSERT_EQ(rows.size(), 51u * 79u);  // 5 m / 0.1 + 1 columns, 7.8 m / 0.1 + 1 rows
  int inside = 0;
  for (const ProbeRow& r : rows) {
    EXPECT_NEAR(r.point.z(), 1.5, 1e-9);
    if (r.distance < 0) ++inside;
    if (std::abs(r.point.y()) > 3.55 && std::abs(r.point.y()) < 3.95) {
      EXPECT_LT(r.distance, 0.0) << r.point.transpose();
    }
  }
  EXPECT_GT(inside, 0);
  std::ifstream png(dir.file("slice.png"), std::ios::binary);
  ASSERT_TRUE(png) << out.output;
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

// ------------------------------------------------------------------------------------------
// scan

TEST(ScanCli, ALidarScanLiesOnTheScenarioGroundTruthAndKeepsItsViewpoint) {
  c3to::test::TempDir dir;
  const std::string cloud = dir.file("scan.pcd");
  const auto out = run("scan --scenario " + kScenario + " --sensor lidar --pose 0,0,1.5 -o " + cloud);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  std::optional<c3to::Pose> viewpoint;
  const c3to::PointCloud scan = c3to::io::read_point_cloud(cloud, &viewpoint);
  ASSERT_TRUE(viewpoint.has_value());
  EXPECT_NEAR((viewpoint->position - c3to::Vec3(0, 0, 1.5)).norm(), 0.0, 1e-6);
  ASSERT_GT(scan.size(), 10000u);  // 16 x 1800 rays, most of them hit the walls and the floor
  const c3to::Scenario scenario = c3to::load_scenario(kScenario);
  double worst = 0.0;
  for (const c3to::Vec3& p : scan.points) worst = std::max(worst, std::abs(scenario.world.distance(p)));
  EXPECT_LT(worst, 1e-4);  // float32 storage of coordinates of a few metres
}

TEST(ScanCli, ADepthImageLooksAlongTheYawAndBadPosesAreRefused) {
  c3to::test::TempDir dir;
  const std::string cloud = dir.file("depth.ply");
  const auto out = run("scan --scenario " + kScenario + " --sensor depth --pose 1,0,1.5,90 -o " + cloud);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const c3to::PointCloud scan = c3to::io::read_point_cloud(cloud);
  ASSERT_GT(scan.size(), 1000u);
  for (const c3to::Vec3& p : scan.points) ASSERT_GT(p.y(), 0.0) << p.transpose();  // looking along +y

  const auto bad = run("scan --scenario " + kScenario + " --pose 1,zero,2 -o " + cloud);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--pose '1,zero,2': expected x,y,z[,yaw]"), std::string::npos) << bad.output;
  const auto ext = run("scan --scenario " + kScenario + " --pose 1,0,2 -o " + dir.file("scan.bt"));
  EXPECT_EQ(ext.exit_code, 2) << ext.output;
  EXPECT_NE(ext.output.find("expected a .ply, .pcd or .xyz"), std::string::npos) << ext.output;
}

// ------------------------------------------------------------------------------------------
// map input checks

TEST(MapCli, AWrongOutputExtensionIsRefusedBeforeAnyWork) {
  c3to::test::TempDir dir;
  const auto out = run("map " + wall_cloud(dir) + " -o " + dir.file("wall.c3vox") + " --sensor 0 0 0");
  EXPECT_EQ(out.exit_code, 2) << out.output;
  EXPECT_NE(out.output.find("octomap_field writes .bt, .ot files, not '.c3vox'"), std::string::npos) << out.output;
  EXPECT_EQ(out.output.find("integrated"), std::string::npos) << out.output;
  const auto voxel = run("map " + wall_cloud(dir) + " -o " + dir.file("wall.bt") + " --field voxel_esdf_field");
  EXPECT_EQ(voxel.exit_code, 2) << voxel.output;
  EXPECT_NE(voxel.output.find("voxel_esdf_field writes .c3vox files"), std::string::npos) << voxel.output;
}

TEST(MapCli, InvalidPointsAreDroppedAndCountedTheSameWayForEveryField) {
  c3to::test::TempDir dir;
  // Wall points, then a NaN, an absurd 1e300, a driver's (0,0,0) "no return", one 5 cm from the
  // sensor and one 50 m away.
  std::string text = "nan 0 0\n1e300 0 0\n0 0 0\n0.05 0 1\n50 0 1\n";
  for (double y = -1.0; y <= 1.0001; y += 0.1)
    for (double z = 0.0; z <= 2.0001; z += 0.1) text += "2 " + std::to_string(y) + " " + std::to_string(z) + "\n";
  const std::string cloud = dir.write("mixed.xyz", text);
  const std::string expected =
      "dropped 1 non-finite, 1 beyond +-1e6 m, 1 at (0,0,0) (a LiDAR driver's no-return; clouds only), 1 closer than "
      "--min-range 0.2 m, 1 farther than "
      "--max-range 20";
  for (const std::string field : {"octomap_field", "voxel_esdf_field"}) {
    const std::string map = dir.file(field == "octomap_field" ? "mixed.bt" : "mixed.c3vox");
    const auto out = run("map " + cloud + " -o " + map + " --field " + field +
                         " --sensor 0 0 1 --min-range 0.2 --max-range 20");
    ASSERT_EQ(out.exit_code, 0) << field << ": " << out.output;
    EXPECT_NE(out.output.find(expected), std::string::npos) << field << ": " << out.output;
  }
}

TEST(MapCli, APcdViewpointIsTheSensorPosition) {
  c3to::test::TempDir dir;
  const std::string cloud = dir.file("scan.pcd");
  ASSERT_EQ(run("scan --scenario " + kScenario + " --pose 1,0,1.5 --max-range 5 -o " + cloud).exit_code, 0);
  const auto out = run("map " + cloud + " -o " + dir.file("scan.bt") + " --param resolution=0.2");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::size_t at = out.output.find("rays cast from the PCD VIEWPOINT [");
  ASSERT_NE(at, std::string::npos) << out.output;
  std::istringstream numbers(out.output.substr(at + 34));
  c3to::Vec3 sensor;
  numbers >> sensor.x() >> sensor.y() >> sensor.z();
  EXPECT_NEAR((sensor - c3to::Vec3(1, 0, 1.5)).norm(), 0.0, 1e-6) << out.output;
  const auto xyz = run("map " + wall_cloud(dir) + " -o " + dir.file("wall.bt"));
  ASSERT_EQ(xyz.exit_code, 0) << xyz.output;
  EXPECT_NE(xyz.output.find("no --sensor and no PCD VIEWPOINT"), std::string::npos) << xyz.output;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// OctoMap's binary reader takes a file of any tree id as an OcTree: a ColorOcTree's or a misspelt
// id must be refused by `info` and by a pipeline's map_file alike, not described as an OcTree.
TEST(InfoCli, AnOctomapOfAnotherTreeIdIsRefusedByInfoAndByThePipeline) {
  c3to::test::TempDir dir;
  const std::string map = dir.file("wall.bt");
  ASSERT_EQ(run("map " + wall_cloud(dir) + " -o " + map + " --sensor 0 0 0").exit_code, 0);
  const std::string bytes = read_bytes(map);
  ASSERT_NE(bytes.find("\nid OcTree\n"), std::string::npos);
  for (const std::string id : {"ColorOcTree", "FooTree"}) {
    std::string copy = bytes;
    copy.replace(copy.find("\nid OcTree\n"), 11, "\nid " + id + "\n");
    const std::string file = dir.write(id + ".bt", copy);
    const auto info = run("info " + file);
    EXPECT_EQ(info.exit_code, 2) << info.output;
    EXPECT_NE(info.output.find(file + ": tree id '" + id + "': expected 'OcTree'"), std::string::npos) << info.output;
    EXPECT_EQ(info.output.find("OctoMap OcTree (binary"), std::string::npos) << info.output;
    const std::string pipeline = dir.write(id + ".yaml",
        "field:\n  plugin: octomap_field\n  params: {map_file: " + file + "}\ntrajectory: {plugin: quintic_polynomial}\n"
        "goal_selector: {plugin: furthest_safe_waypoint}\nlocal_window: {size: [6.0, 6.0, 3.2]}\nrobot_radius: 0.3\n"
        "stages:\n  - name: main\n    solver: {plugin: ceres, params: {max_iterations: 50}}\n    costs:\n"
        "      - {term: path_length, weight: 1}\n      - {term: goal, weight: 10000}\n");
    const auto validate = run("validate " + pipeline);
    EXPECT_EQ(validate.exit_code, 2) << validate.output;
    EXPECT_NE(validate.output.find(file + ": tree id '" + id + "': expected 'OcTree'"), std::string::npos)
        << validate.output;
    EXPECT_EQ(validate.output.find("field built"), std::string::npos) << validate.output;
  }
}

TEST(MapCli, PointsBeyondOctomapsKeyRangeAreCountedAndNoMapIsWritten) {
  c3to::test::TempDir dir;
  const std::string cloud = dir.write("huge.xyz", "100000 0 1\n0 100000 1\n");
  const std::string map = dir.file("huge.bt");
  const auto out = run("map " + cloud + " --sensor 0 0 1 -o " + map);
  EXPECT_EQ(out.exit_code, 2) << out.output;
  // The range follows from the resolution: 32768 voxels either side of the origin.
  EXPECT_NE(out.output.find("2 of 2 points dropped: their rays end beyond the octree's key range at its 0.1 m "
                            "resolution, [-3276.8, 3276.8) m on each axis"),
            std::string::npos)
      << out.output;
  EXPECT_NE(out.output.find("integrated 0 of 2 points"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("2 outside its bounds"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("huge.xyz: none of its 2 points was integrated"), std::string::npos) << out.output;
  EXPECT_EQ(out.output.find("does not read back"), std::string::npos) << out.output;
  EXPECT_EQ(out.output.find("out of bounds in computeRayKeys"), std::string::npos) << out.output;
  EXPECT_FALSE(std::filesystem::exists(map));
  // At 10 m voxels the same points are inside the range (+-327680 m).
  const auto coarse = run("map " + cloud + " --sensor 0 0 1 -o " + map + " --param resolution=10");
  EXPECT_EQ(coarse.exit_code, 0) << coarse.output;
  EXPECT_NE(coarse.output.find("integrated 2 of 2 points"), std::string::npos) << coarse.output;
}

TEST(MapCli, MaxRangeIsAlsoTheFieldsOwnUnlessAParameterSetsIt) {
  c3to::test::TempDir dir;
  // A wall 15 m from the sensor: beyond voxel_esdf_field's own 10 m.
  std::string text;
  for (double y = -1.0; y <= 1.0001; y += 0.1)
    for (double z = 0.0; z <= 2.0001; z += 0.1) text += "15 " + std::to_string(y) + " " + std::to_string(z) + "\n";
  const std::string cloud = dir.write("far_wall.xyz", text);
  const std::string base = "map " + cloud + " --field voxel_esdf_field --sensor 0 0 1 -o " + dir.file("w.c3vox");
  const auto lifted = run(base + " --max-range 30");
  ASSERT_EQ(lifted.exit_code, 0) << lifted.output;
  EXPECT_NE(lifted.output.find("integrated 441 of 441 points"), std::string::npos) << lifted.output;
  EXPECT_NE(lifted.output.find("0 beyond its maximum range"), std::string::npos) << lifted.output;
  // Without --max-range the field's own range holds, and the note names what lifts it.
  const auto plain = run(base);
  EXPECT_EQ(plain.exit_code, 2) << plain.output;
  EXPECT_NE(plain.output.find("441 beyond its maximum range"), std::string::npos) << plain.output;
  EXPECT_NE(plain.output.find("voxel_esdf_field's own max_range is 10 m; --max-range M (or --param max_range=M)"),
            std::string::npos)
      << plain.output;
  // An explicit --param wins over --max-range.
  const auto explicit_param = run(base + " --max-range 30 --param max_range=12");
  EXPECT_EQ(explicit_param.exit_code, 2) << explicit_param.output;
  EXPECT_NE(explicit_param.output.find("441 beyond its maximum range"), std::string::npos) << explicit_param.output;
  // A --max-range the field cannot take is refused naming both.
  const auto too_far = run(base + " --max-range 1e5");
  EXPECT_EQ(too_far.exit_code, 2) << too_far.output;
  EXPECT_NE(too_far.output.find("--max-range 100000: it also sets voxel_esdf_field's max_range, expected"),
            std::string::npos)
      << too_far.output;
}

TEST(MapCli, AnOctomapIsMappedFromItsOccupiedVoxels) {
  c3to::test::TempDir dir;
  const std::string bt = dir.file("wall.bt");
  ASSERT_EQ(run("map " + wall_cloud(dir) + " -o " + bt + " --sensor 0 0 0 --param resolution=0.1").exit_code, 0);
  const std::string vox = dir.file("wall.c3vox");
  const auto out = run("map " + bt + " --field voxel_esdf_field --param voxel_size=0.05 --sensor 0 0 0 -o " + vox);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  // The wall at x = 2, 2 x 2 m: 20 x 20 voxels of 0.1 m (a point on a voxel face may add a layer).
  const std::size_t at = out.output.find(" occupied voxels of 0.1 m taken as points");
  ASSERT_NE(at, std::string::npos) << out.output;
  const std::size_t count = std::stoul(out.output.substr(out.output.rfind(' ', at - 1) + 1));
  EXPECT_GE(count, 400u) << out.output;
  EXPECT_LE(count, 1000u) << out.output;
  EXPECT_NE(out.output.find("note: the field's voxel_size 0.05 m is finer than the map's voxels"), std::string::npos)
      << out.output;
  EXPECT_NE(out.output.find("integrated " + std::to_string(count) + " of " + std::to_string(count)), std::string::npos)
      << out.output;
  const auto info = run("info " + vox);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("observed voxels"), std::string::npos) << info.output;
  // The map's own checks apply: a ColorOcTree is refused, not mapped.
  std::string color = read_bytes(bt);
  color.replace(color.find("\nid OcTree\n"), 11, "\nid ColorOcTree\n");
  const auto refused = run("map " + dir.write("color.bt", color) + " --field voxel_esdf_field -o " + vox);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("color.bt: tree id 'ColorOcTree': expected 'OcTree'"), std::string::npos)
      << refused.output;
}

// A solid block is stored pruned (one leaf for 2 x 2 x 2 or more voxels); mapping the .bt gives
// every voxel it covers, not one point per stored leaf.
TEST(MapCli, AnOctomapsPrunedLeavesGiveEveryVoxelTheyCover) {
  c3to::test::TempDir dir;
  // 8 x 8 x 8 voxel centres of 0.1 m in [1.6, 2.4) x [0, 0.8) x [0, 0.8): aligned to the keys of
  // a 0.8 m node, so OctoMap can prune the whole block.
  c3to::PointCloud block;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) block.points.emplace_back(1.65 + 0.1 * i, 0.05 + 0.1 * j, 0.05 + 0.1 * k);
  const std::string cloud = dir.file("block.xyz");
  c3to::io::write_xyz(cloud, block);
  const std::string bt = dir.file("block.bt");
  ASSERT_EQ(run("map " + cloud + " -o " + bt + " --sensor 0 0.4 0.4 --param resolution=0.1").exit_code, 0);
  const auto info = run("info " + bt);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  const std::size_t at = info.output.find(" occupied, ");
  ASSERT_NE(at, std::string::npos) << info.output;
  const std::size_t open = info.output.rfind('(', at);
  const std::size_t stored = std::stoul(info.output.substr(open + 1, at - open - 1));
  EXPECT_LT(stored, 512u) << "the block was not stored pruned, so this test checks nothing\n" << info.output;
  const auto out = run("map " + bt + " --field voxel_esdf_field --param voxel_size=0.1 --sensor 0 0.4 0.4 -o " +
                       dir.file("block.c3vox"));
  ASSERT_EQ(out.exit_code, 0) << out.output;
  EXPECT_NE(out.output.find(" 512 occupied voxels of 0.1 m taken as points"), std::string::npos) << out.output;
}

// (0, 0, 0) is a LiDAR driver's "no return" in a sensor's cloud only: in a mesh it is geometry.
TEST(MapCli, AMeshVertexAtTheOriginIsKept) {
  c3to::test::TempDir dir;
  const std::string mesh = dir.write("corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto out = run("map " + mesh + " -o " + dir.file("corner.bt") + " --sensor 0.3 0.3 1");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  EXPECT_NE(out.output.find(", 0 at (0,0,0)"), std::string::npos) << out.output;
  const std::string cloud = dir.write("corner.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  const auto scan = run("map " + cloud + " -o " + dir.file("corner2.bt") + " --sensor 0.3 0.3 1");
  ASSERT_EQ(scan.exit_code, 0) << scan.output;
  EXPECT_NE(scan.output.find("integrated 2 of 3 points"), std::string::npos) << scan.output;
  EXPECT_NE(scan.output.find(", 1 at (0,0,0) (a LiDAR driver's no-return; clouds only)"), std::string::npos)
      << scan.output;
}

TEST(ValidateCli, InvertedBoundsAreRefusedWithTheirLocation) {
  c3to::test::TempDir dir;
  std::ifstream in(kPipeline);
  std::string pipeline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string old_field = "field: {plugin: analytic_field}";
  ASSERT_NE(pipeline.find(old_field), std::string::npos);
  pipeline.replace(pipeline.find(old_field), old_field.size(),
                   "field: {plugin: analytic_field, params: {bounds_min: [0, 5, 0], bounds_max: [10, -5, 3]}}");
  const std::string file = dir.write("inverted.yaml", pipeline);
  const auto out = run("validate " + file + " --schema-only");
  EXPECT_EQ(out.exit_code, 2) << out.output;
  EXPECT_NE(out.output.find("inverted.yaml:"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("bounds_min [0, 5, 0] is above bounds_max [10, -5, 3] on the y axis"), std::string::npos)
      << out.output;
}

}  // namespace

// `c3to survey` saves the map the prior survey of `c3to fly` builds, for a field that starts from
// it (a pipeline's map_file or model).
TEST(SurveyCli, SurveysThePriorMapAlongThePathAndSavesWhatAFieldCanStartFrom) {
  c3to::test::TempDir dir;
  const std::string examples = std::string(C3TO_SOURCE_DIR) + "/examples/";
  const std::string map = dir.file("prior.c3vox");
  const auto surveyed = run("survey --pipeline " + examples + "pipelines/flight_voxel.yaml --scenario " + examples +
                            "scenarios/s1_corridor_one_obstacle.yaml --spacing 4 -o " + map);
  ASSERT_EQ(surveyed.exit_code, 0) << surveyed.output;
  // S1's path is 10 m long: poses at 0, 4 and 8 m and its end.
  EXPECT_NE(surveyed.output.find("4 scans every 4 m"), std::string::npos) << surveyed.output;
  const auto info = run("info " + map);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("observed voxels"), std::string::npos) << info.output;

  // A field started from it knows the floor below the survey poses (0 and 4 m along the path).
  const std::string pipeline = dir.file("from_prior.yaml");
  std::ofstream(pipeline) << "field: {plugin: voxel_esdf_field, params: {voxel_size: 0.1, unknown_space: free, map_file: "
                          << map << "}}\ntrajectory: {plugin: quintic_polynomial}\n"
                          << "goal_selector: {plugin: furthest_safe_waypoint}\n"
                          << "stages:\n  - name: fit\n    solver: {plugin: ceres}\n    costs: [{term: waypoint_fit, weight: 1}]\n";
  const std::string points = dir.file("points.csv");
  std::ofstream(points) << "x,y,z\n4.0,0.0,0.5\n0.0,0.0,0.8\n";
  const std::string csv = dir.file("probe.csv");
  const auto probed = run("probe --pipeline " + pipeline + " --points " + points + " -o " + csv);
  ASSERT_EQ(probed.exit_code, 0) << probed.output;
  std::ifstream rows(csv);
  std::string line;
  std::vector<double> distances;
  while (std::getline(rows, line)) {
    double x, y, z, d;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &x, &y, &z, &d) == 4 && line.find(",observed") != std::string::npos)
      distances.push_back(d);
  }
  ASSERT_EQ(distances.size(), 2u) << "both points observed:\n" << probed.output;
  EXPECT_NEAR(distances[0], 0.5, 0.1);
  EXPECT_NEAR(distances[1], 0.8, 0.1);
}

TEST(SurveyCli, WhatCannotBeSurveyedIsRefusedWithItsReason) {
  const std::string examples = std::string(C3TO_SOURCE_DIR) + "/examples/";
  const std::string s1 = examples + "scenarios/s1_corridor_one_obstacle.yaml";
  const auto no_teacher = run("survey --pipeline " + examples + "pipelines/flight_voxel.yaml --scenario " + s1 +
                              " -o x.c3vox --teacher-output t.c3vox");
  EXPECT_EQ(no_teacher.exit_code, 2) << no_teacher.output;
  EXPECT_NE(no_teacher.output.find("flight_voxel.yaml gives its field no teacher"), std::string::npos)
      << no_teacher.output;
  const auto static_field =
      run("survey --pipeline " + examples + "pipelines/ceres.yaml --scenario " + s1 + " -o x.c3vox");
  EXPECT_EQ(static_field.exit_code, 2) << static_field.output;
  EXPECT_NE(static_field.output.find("takes no sensor data"), std::string::npos) << static_field.output;
  const auto goal_only = run("survey --pipeline " + examples + "pipelines/flight_voxel.yaml --scenario " + examples +
                             "scenarios/s1_goal_only.yaml -o x.c3vox");
  EXPECT_EQ(goal_only.exit_code, 2) << goal_only.output;
  EXPECT_NE(goal_only.output.find("needs a global path"), std::string::npos) << goal_only.output;
  const auto spacing = run("survey --pipeline " + examples + "pipelines/flight_voxel.yaml --scenario " + s1 +
                           " -o x.c3vox --spacing 0");
  EXPECT_EQ(spacing.exit_code, 2) << spacing.output;
}
