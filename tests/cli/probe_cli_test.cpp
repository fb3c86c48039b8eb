// `c3to probe` as a user meets it: coordinates that are no place (NaN, infinity, an overflow) are
// refused, a field is probed alone (--field, or a pipeline file that holds only a field), a field
// that reads the scenario's world asks for --scenario, and the default slice frames the scenario.

#include "cli_support.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using c3to_cli::run;

const std::string kPipeline = std::string(C3TO_SOURCE_DIR) + "/examples/pipelines/ceres.yaml";
const std::string kS1 = std::string(C3TO_SOURCE_DIR) + "/examples/scenarios/s1_corridor_one_obstacle.yaml";

/// One sphere of radius 0.5 at (3, 0, 1.5) on a 2-waypoint path from the origin at z = 1.5.
const char* kSphereScenario =
    "name: sphere\nstart: [0.0, 0.0, 1.5]\nglobal_path: [[0.0, 0.0, 1.5], [6.0, 0.0, 1.5]]\n"
    "world:\n  - {type: sphere, centre: [3.0, 0.0, 1.5], radius: 0.5}\n";

struct Row {
  double x, y, z, distance;
  std::string status;
};

std::vector<Row> read_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,z,distance,gx,gy,gz,status");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream fields(line);
    Row r;
    double g;
    fields >> r.x >> r.y >> r.z >> r.distance >> g >> g >> g >> r.status;
    rows.push_back(r);
  }
  return rows;
}

/// The x and y extent of a slice's rows: {min x, max x, min y, max y}.
std::vector<double> extent(const std::vector<Row>& rows) {
  std::vector<double> e = {1e300, -1e300, 1e300, -1e300};
  for (const Row& r : rows) {
    e[0] = std::min(e[0], r.x);
    e[1] = std::max(e[1], r.x);
    e[2] = std::min(e[2], r.y);
    e[3] = std::max(e[3], r.y);
  }
  return e;
}

/// A 0.1 m slice's rows start at (x0, y0) and end within one step of (x1, y1).
void expect_slice_extent(const std::vector<Row>& rows, double x0, double x1, double y0, double y1) {
  const std::vector<double> e = extent(rows);
  EXPECT_NEAR(e[0], x0, 1e-6);
  EXPECT_NEAR(e[1], x1, 0.1 + 1e-6);
  EXPECT_NEAR(e[2], y0, 1e-6);
  EXPECT_NEAR(e[3], y1, 0.1 + 1e-6);
}

TEST(ProbeCli, NonFiniteAndOverflowingCoordinatesAreRefusedNamingTheOptionAndTheValue) {
  c3to::test::TempDir dir;
  const std::string csv = dir.file("out.csv");
  const std::string base = "probe --pipeline " + kPipeline + " --scenario " + kS1 + " -o " + csv + " ";
  struct Case {
    std::string arguments, needle;
  };
  const std::vector<Case> cases = {
      {"--line nan 0 1.5 5 0 1.5 --n 5", "--line: expected a number of m in [-1e+06, 1e+06], got 'nan'"},
      {"--line 0 0 1.5 5 0 1e400 --n 5", "--line: expected a number of m in [-1e+06, 1e+06], got '1e400'"},
      {"--line 0 0 1.5 5 inf 1.5", "--line: expected a number of m in [-1e+06, 1e+06], got 'inf'"},
      {"--slice z=1.5 --min -1 nan 0 --max 1 1 1", "--min: expected a number of m in [-1e+06, 1e+06], got 'nan'"},
      {"--slice z=1.5 --max 1 1 1e400", "--max: expected a number of m in [-1e+06, 1e+06], got '1e400'"},
      {"--slice z=1e400", "--slice 'z=1e400': expected a number of m in [-1e+06, 1e+06]"},
      {"--points " + dir.write("nan.csv", "x,y,z\n1,0,1.5\nnan,0,1.5\n"),
       "nan.csv:3: x: expected a number of m in [-1e+06, 1e+06], got 'nan'"},
      {"--points " + dir.write("big.csv", "1,0,1.5\n1,1e400,1.5\n"),
       "big.csv:2: y: expected a number of m in [-1e+06, 1e+06], got '1e400'"},
      {"--points " + dir.write("inf.csv", "1 0 inf\n"), "inf.csv:1: z: expected a number of m in [-1e+06, 1e+06], got 'inf'"},
  };
  for (const Case& c : cases) {
    const auto out = run(base + c.arguments);
    EXPECT_EQ(out.exit_code, 2) << c.arguments << "\n" << out.output;
    EXPECT_NE(out.output.find(c.needle), std::string::npos) << c.arguments << "\n" << out.output;
    EXPECT_FALSE(std::filesystem::exists(csv)) << c.arguments;
  }
  // A header line is still skipped, and a short row is still a row of the wrong shape.
  const auto header = run(base + "--points " + dir.write("ok.csv", "x,y,z\n1,0,1.5\n"));
  EXPECT_EQ(header.exit_code, 0) << header.output;
  const auto short_row = run(base + "--points " + dir.write("short.csv", "1,2\n"));
  EXPECT_EQ(short_row.exit_code, 2) << short_row.output;
  EXPECT_NE(short_row.output.find("short.csv:1: expected three numbers x,y,z, got '1 2'"), std::string::npos)
      << short_row.output;
}

TEST(ProbeCli, AFieldIsProbedAloneWithFieldAndParamOrAFileOfAFieldSection) {
  c3to::test::TempDir dir;
  const std::string scenario = dir.write("sphere.yaml", kSphereScenario);
  const std::string points = dir.write("points.csv", "3,0,3\n3,0,1.5\n");
  const auto check = [&](const std::string& arguments) {
    const std::string csv = dir.file("out.csv");
    std::filesystem::remove(csv);
    const auto out = run("probe " + arguments + " --points " + points + " -o " + csv);
    ASSERT_EQ(out.exit_code, 0) << arguments << "\n" << out.output;
    const std::vector<Row> rows = read_rows(csv);
    ASSERT_EQ(rows.size(), 2u) << arguments;
    EXPECT_NEAR(rows[0].distance, 1.0, 1e-6) << arguments;   // 1.5 m above the centre
    EXPECT_NEAR(rows[1].distance, -0.5, 1e-6) << arguments;  // the centre
  };
  // --field serves the scenario's ground truth unless --param names a world.
  check("--field analytic_field --scenario " + scenario);
  check("--field analytic_field --param world_file=" + scenario);
  // A file that holds only a field (and one without stages) is enough.
  check("--pipeline " + dir.write("field.yaml", "field:\n  plugin: analytic_field\n") + " --scenario " + scenario);
  check("--pipeline " + dir.write("named.yaml", "field:\n  plugin: analytic_field\n  params: {world_file: \"${scenario}\"}\n") +
        " --scenario " + scenario);
  check("--pipeline " +
        dir.write("nostages.yaml", "field: {plugin: analytic_field, params: {world_file: sphere.yaml}}\n"
                                   "trajectory: {plugin: quintic_polynomial}\n") );

  // The field's section is checked as the pipeline loader checks it; so are --field and --param.
  struct Case {
    std::string arguments, needle;
  };
  const std::vector<Case> refused = {
      {"--pipeline " + dir.write("typo.yaml", "field:\n  plugin: analytic_feld\n"), "typo.yaml:2:11: field.plugin: "},
      {"--pipeline " + dir.write("none.yaml", "trajectory: {plugin: quintic_polynomial}\n"),
       "none.yaml:1:1: missing key 'field' in the document"},
      {"--pipeline " + dir.write("badparam.yaml", "field: {plugin: analytic_field, params: {wrld: x.yaml}}\n"),
       "badparam.yaml:1:42: unknown parameter 'wrld' in 'field.params'; did you mean 'world'?"},
      {"--field quintic_polynomial", "--field: 'quintic_polynomial' is a trajectory, not a field"},
      {"--field analytic_field --param wrld=x.yaml", "--param: unknown parameter 'wrld' in 'analytic_field'"},
      {"--field analytic_field --param bounds_min=[0,0] --scenario " + scenario,
       "--param: parameter 'bounds_min' in 'analytic_field' must be three doubles [x, y, z], got a list"},
      {"--field analytic_field --param world_file", "--param 'world_file': expected key=value"},
      {"--field analytic_field --pipeline " + kPipeline, "give either --pipeline P.yaml (its field: section) or --field"},
      {"--pipeline " + kPipeline + " --param a=b", "--param: only with --field"},
  };
  for (const Case& c : refused) {
    const auto out = run("probe " + c.arguments + " --points " + points + " -o " + dir.file("refused.csv"));
    EXPECT_EQ(out.exit_code, 2) << c.arguments << "\n" << out.output;
    EXPECT_NE(out.output.find(c.needle), std::string::npos) << c.arguments << "\n" << out.output;
  }
}

TEST(ProbeCli, AFieldThatReadsTheScenarioAsksForOneAndReadsAGeneratedWorld) {
  c3to::test::TempDir dir;
  const std::string points = dir.write("points.csv", "0,0,1.5\n");
  for (const std::string& field : {"--pipeline " + kPipeline, std::string("--field analytic_field")}) {
    const auto out = run("probe " + field + " --points " + points + " -o " + dir.file("out.csv"));
    EXPECT_EQ(out.exit_code, 2) << out.output;
    EXPECT_NE(out.output.find("analytic_field has no world: give 'world_file' or 'world', or run it on a scenario"),
              std::string::npos)
        << out.output;
    EXPECT_NE(out.output.find(": pass --scenario S.yaml"), std::string::npos)
        << out.output;
  }
  // A generated forest has no `world:` list in its file: the field reads the world it generates.
  const std::string forest = dir.write(
      "forest.yaml", "name: f\nstart: [0.0, 0.0, 1.5]\ngoal: [8.0, 0.0, 1.5]\n"
                     "generator: {type: forest, seed: 3, density: 0.05, area: [[2, -3], [6, 3]]}\n");
  const std::string csv = dir.file("forest.csv");
  const auto out = run("probe --pipeline " + kPipeline + " --scenario " + forest + " --points " + points + " -o " + csv);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::vector<Row> rows = read_rows(csv);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0].distance, 1.5, 1e-6);  // the floor, 1 m clear of every pole
}

TEST(ProbeCli, TheDefaultSliceFramesTheScenarioElseTheFieldsBounds) {
  c3to::test::TempDir dir;
  // Poles only between x = 3 and 5: the slice still takes in the start, the goal and 2 m around.
  const std::string poles = dir.write(
      "poles.yaml", "name: poles\nstart: [0.0, 0.0, 1.5]\nglobal_path: [[0.0, 0.0, 1.5], [10.0, 0.0, 1.5]]\n"
                    "world:\n  - {type: cylinder, centre: [4.0, 0.5, 2.0], radius: 0.3, height: 4.0}\n"
                    "  - {type: cylinder, centre: [5.0, -0.5, 2.0], radius: 0.3, height: 4.0}\n");
  const std::string csv = dir.file("poles.csv");
  auto out = run("probe --field analytic_field --scenario " + poles + " --slice z=1.5 --step 0.1 --no-plot -o " + csv);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  expect_slice_extent(read_rows(csv), -2.0, 12.0, -2.0, 2.0);

  // S1's floor plane (clipped to +-50 m) does not blow the slice up: the corridor fills it, its
  // walls (|y| 3.5 .. 4) with the robot radius beyond them.
  out = run("probe --pipeline " + kPipeline + " --scenario " + kS1 + " --slice z=1.5 --step 0.1 --no-plot -o " + csv);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  expect_slice_extent(read_rows(csv), -2.3, 12.3, -4.3, 4.3);

  // Without a scenario, a bounded field's box.
  const std::string world = dir.write("world.yaml", "world:\n  - {type: sphere, centre: [1, 1, 1], radius: 0.5}\n");
  out = run("probe --field analytic_field --param world_file=" + world +
            " --param bounds_min=[-1,-2,0] --param bounds_max=[3,4,2] --slice z=1 --step 0.1 --no-plot -o " + csv);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  expect_slice_extent(read_rows(csv), -1.0, 3.0, -2.0, 4.0);
}

}  // namespace
