// Flights through poles in the open (no floor, no walls: most LiDAR rays return nothing) on the
// maps built in flight: the rays that return nothing are the only evidence of the free space
// between the poles. Without it the 1.55 m gap between the second and third pole read narrower
// than the planning radius (unknown space less unknown_margin) and both flights stalled there.

#include "c3to/flight.hpp"
#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace c3to {
namespace {

std::string three_poles_file() {
  const std::string path = (std::filesystem::temp_directory_path() / "c3to_open_poles_test_three.yaml").string();
  std::ofstream(path) << R"(name: three_poles
start: [0.0, 0.0, 1.5]
global_path: [[0.0, 0.0, 1.5], [10.0, 0.0, 1.5]]
world:
  - {type: cylinder, centre: [3.0, 0.2, 1.5], radius: 0.4, height: 3.0}
  - {type: cylinder, centre: [5.0, -0.9, 1.5], radius: 0.5, height: 3.0}
  - {type: cylinder, centre: [7.0, 0.6, 1.5], radius: 0.45, height: 3.0}
)";
  return path;
}

FlightOptions sparse_lidar() {
  FlightOptions o;
  o.max_time_s = 30.0;
  o.lidar.horizontal_samples = 180;  // a sparser LiDAR (2 degree steps) at 2.5 Hz keeps the flights to seconds
  o.lidar_rate_hz = 2.5;
  return o;
}

class OpenPoles : public ::testing::TestWithParam<const char*> {};

TEST_P(OpenPoles, TheMappingFlightPassesBetweenThePolesToTheGoal) {
  const std::string file = three_poles_file();
  const Scenario scenario = load_scenario(file);
  const PipelineConfig config = test::pipeline(GetParam(), file);
  const FlightResult f = fly(config, test::registry(), scenario, sparse_lidar());
  ASSERT_TRUE(f.success) << f.summary();
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GE(f.min_clearance_m, scenario.robot_radius);
}

INSTANTIATE_TEST_SUITE_P(Pipelines, OpenPoles, ::testing::Values("flight_voxel.yaml", "flight_octomap.yaml"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param).substr(7, std::string(info.param).size() - 12);
                         });

}  // namespace
}  // namespace c3to
