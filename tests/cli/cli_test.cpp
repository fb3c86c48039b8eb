// The c3to tool as a user runs it: exit codes and messages.
#include "cli_support.hpp"

#include <cstdlib>

namespace {

using c3to_cli::Outcome;
using c3to_cli::run;
using c3to_cli::write;

TEST(Cli, VersionAndHelp) {
  const Outcome version = run("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("c3to 0."), std::string::npos) << version.output;
  const Outcome help = run("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("plugins"), std::string::npos);
  EXPECT_NE(help.output.find("validate"), std::string::npos);
  EXPECT_EQ(run("validate --help").exit_code, 0);
}

TEST(Cli, PluginsListsTheCorePluginsWithParameters) {
  const Outcome text = run("plugins");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("analytic_field"), std::string::npos);
  EXPECT_NE(text.output.find("quintic_polynomial"), std::string::npos);
  EXPECT_NE(text.output.find("- degree: int = 5"), std::string::npos) << text.output;
  const Outcome json = run("plugins --json");
  ASSERT_EQ(json.exit_code, 0);
  EXPECT_NE(json.output.find("\"name\": \"world_file\""), std::string::npos);
}

TEST(Cli, ValidateExitsTwoWithTheLocationOfTheProblem) {
  const std::string path = write("bad.yaml", "field: {plugin: analytic_feld}\n");
  const Outcome bad = run("validate " + path);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find(path + ":1:"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("did you mean 'analytic_field'?"), std::string::npos) << bad.output;
  EXPECT_EQ(run("validate /nonexistent.yaml").exit_code, 2);
}

TEST(Cli, UnknownSubcommandsAndOptionsAreBadInput) {
  EXPECT_EQ(run("fly-to-the-moon").exit_code, 2);
  EXPECT_EQ(run("plugins --no-such-flag").exit_code, 2);
  EXPECT_EQ(run("--log-level loud plugins").exit_code, 2);
}

TEST(Cli, AnUnknownSubcommandSuggestsTheNearestAlsoWithHelp) {
  const Outcome typo = run("plna");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.output.find("unknown command 'plna'; did you mean 'plan'?"), std::string::npos) << typo.output;
  const Outcome help = run("--log-level warn plna --help");
  EXPECT_EQ(help.exit_code, 2) << help.output;
  EXPECT_NE(help.output.find("did you mean 'plan'?"), std::string::npos) << help.output;
}

TEST(Cli, ARangeErrorIsInWords) {
  const Outcome result = run("plan --speed 0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("--speed: expected a number of m/s in (0, 100], got '0'"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("179769313486231570"), std::string::npos) << result.output;
}

TEST(Cli, TheBytesOfAJunkInputAreNotEchoedRaw) {
  const std::string path = write("junk.xyz", std::string("\x1b[31m\x01\x02 2 3\n", 11));
  const Outcome result = run("info " + path);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_EQ(result.output.find('\x1b'), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find('\x01'), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("\\x1b[31m\\x01\\x02"), std::string::npos) << result.output;
}

TEST(Cli, OutNamingAnExistingFileIsBadInput) {
  const std::string file = write("not_a_directory", "x");
  const Outcome result = run("plan --out " + file);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("exists and is not a directory"), std::string::npos) << result.output;
}

TEST(Cli, ValidateBuildsTheFieldAndSchemaOnlyDoesNot) {
  // A world the field's constructor refuses; the schema cannot see inside the string.
  const std::string path = write("bad_world.yaml", R"(field:
  plugin: analytic_field
  params: {world: "world: [{type: sphere, centre: [0, 0, 0], radius: -1}]"}
trajectory: {plugin: quintic_polynomial}
goal_selector: {plugin: furthest_safe_waypoint}
stages:
  - name: s
    solver: {plugin: ceres}
    costs: [{term: goal}]
)");
  const Outcome built = run("validate " + path);
  EXPECT_EQ(built.exit_code, 2) << built.output;
  EXPECT_NE(built.output.find("'world[0].radius' must be > 0, got -1"), std::string::npos) << built.output;
  EXPECT_NE(built.output.find("bad_world.yaml:2:"), std::string::npos) << built.output;
  EXPECT_EQ(run("validate --schema-only " + path).exit_code, 0);
}

TEST(Cli, PlanRepeatPrintsWarmTimingsAndTheFieldBuildTime) {
  const Outcome result = run("plan --repeat 5 --out " + c3to_cli::fresh_folder("c3to_cli_plan_repeat").string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("Warm plans (5 after the first)"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("Median loop time"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("p95 loop time"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("Field build"), std::string::npos) << result.output;
}

TEST(Cli, ABrokenPluginOnThePluginPathIsReportedByName) {
  const std::string dir = testing::TempDir() + "/broken_plugins";
  std::system(("mkdir -p " + dir).c_str());
  write("broken_plugins/c3to_broken.so", "not an ELF file");
  const Outcome result = run("--plugin-path " + dir + " plugins");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("c3to_broken.so"), std::string::npos) << result.output;
}

TEST(Cli, ABrokenPluginAPipelineDoesNotNameIsAWarningForValidatePlanAndFly) {
  const std::string dir = testing::TempDir() + "/broken_plugins_unused";
  std::system(("mkdir -p " + dir).c_str());
  write("broken_plugins_unused/c3to_broken.so", "not an ELF file");
  const Outcome validate = run("--plugin-path " + dir + " validate " C3TO_SOURCE_DIR "/examples/pipelines/ceres.yaml");
  EXPECT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_NE(validate.output.find("c3to_broken.so"), std::string::npos) << validate.output;
  const Outcome plan = run("--plugin-path " + dir + " plan --out " + c3to_cli::fresh_folder("c3to_cli_broken_unused_plan").string());
  EXPECT_EQ(plan.exit_code, 0) << plan.output;
  const Outcome fly = run("--plugin-path " + dir + " fly --no-plots --pipeline " C3TO_SOURCE_DIR
                          "/examples/pipelines/flight_analytic.yaml --scenario " C3TO_SOURCE_DIR
                          "/examples/scenarios/s1_corridor_one_obstacle.yaml --out " + c3to_cli::fresh_folder("c3to_cli_broken_unused_fly").string());
  EXPECT_EQ(fly.exit_code, 0) << fly.output;
  EXPECT_NE(fly.output.find("c3to_broken.so"), std::string::npos) << fly.output;
}

}  // namespace
