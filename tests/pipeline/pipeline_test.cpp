#include "c3to/error.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/plugin.hpp"
#include "c3to/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace c3to {
namespace {

const std::string kValid = R"(plugin_paths: [)" C3TO_PIPELINE_PLUGIN_DIR R"(]
field: {plugin: analytic_field, params: {world: "world: [{type: sphere, centre: [0, 0, 0], radius: 1}]"}}
trajectory: {plugin: quintic_polynomial}
goal_selector: {plugin: test_selector, params: {min_clearance: 0.5}}
local_window: {size: [6.0, 6.0, 3.2]}
stages:
  - name: initial
    solver: {plugin: test_solver, params: {max_iterations: 50}}
    costs: [{term: test_term, weight: 10}]
  - name: main
    solver: {plugin: test_solver}
    costs:
      - {term: test_term, weight: 3, alpha: 4, sigma: 1.5, samples: 5}
      - {term: test_term, weight: 10000, constraint: true}
)";

// Replaces the first occurrence of `from` in the valid pipeline.
std::string variant(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  PluginRegistry registry;
  try {
    parse_pipeline(text, "p.yaml", registry);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected c3to::Error for:\n" << text;
  return "";
}

TEST(Pipeline, ReadsAValidPipeline) {
  PluginRegistry registry;
  const PipelineConfig config = parse_pipeline(kValid, "p.yaml", registry);
  EXPECT_EQ(config.field.plugin, "analytic_field");
  EXPECT_EQ(config.trajectory.params.integer("degree"), 5);  // defaulted
  ASSERT_EQ(config.stages.size(), 2u);
  EXPECT_EQ(config.stages[0].name, "initial");
  EXPECT_EQ(config.stages[0].solver.params.integer("max_iterations"), 50);
  EXPECT_EQ(config.stages[1].solver.params.text("strategy"), "dogleg");
  ASSERT_EQ(config.stages[1].costs.size(), 2u);
  EXPECT_DOUBLE_EQ(config.stages[1].costs[0].weight, 3.0);
  EXPECT_DOUBLE_EQ(config.stages[1].costs[0].params.real("sigma"), 1.5);
  EXPECT_FALSE(config.stages[1].costs[0].constraint);
  EXPECT_TRUE(config.stages[1].costs[1].constraint);
  EXPECT_EQ(config.local_window_size, Vec3(6.0, 6.0, 3.2));
  EXPECT_NE(create_field(config, registry)->snapshot(), nullptr);
}

TEST(Pipeline, LoadsFromAFileAndResolvesPluginPathsAgainstIt) {
  const std::string path = testing::TempDir() + "/pipeline.yaml";
  std::ofstream(path) << kValid;
  PluginRegistry registry;
  const PipelineConfig config = load_pipeline(path, registry);
  EXPECT_EQ(config.source, path);
  EXPECT_EQ(config.plugin_paths.at(0), C3TO_PIPELINE_PLUGIN_DIR);
}

TEST(Pipeline, MalformedYamlGivesLineAndColumn) {
  const std::string message = error_of("field: {plugin: analytic_field\nstages: [");
  EXPECT_NE(message.find("p.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
}

TEST(Pipeline, UnknownParameterSuggestsTheClosest) {
  const std::string message = error_of(variant("sigma: 1.5", "sigmaa: 1.5"));
  EXPECT_NE(message.find("p.yaml:13:48"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown parameter 'sigmaa' in 'stages[1].costs[0]'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'sigma'?"), std::string::npos) << message;
}

TEST(Pipeline, UnknownTopLevelKeyIsRejected) {
  const std::string message = error_of(kValid + "local_windw: {size: [1, 1, 1]}\n");
  EXPECT_NE(message.find("p.yaml:15:1"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'local_window'?"), std::string::npos) << message;
}

TEST(Pipeline, WrongTypeNamesTheParameterAndExpectation) {
  const std::string message = error_of(variant("max_iterations: 50", "max_iterations: many"));
  EXPECT_NE(message.find("p.yaml:8:"), std::string::npos) << message;
  EXPECT_NE(message.find("parameter 'max_iterations'"), std::string::npos) << message;
  EXPECT_NE(message.find("must be an int in [1, 1000], got 'many'"), std::string::npos) << message;
}

TEST(Pipeline, OutOfRangeValueIsRejected) {
  const std::string message = error_of(variant("samples: 5", "samples: 1"));
  EXPECT_NE(message.find("parameter 'samples'"), std::string::npos) << message;
  EXPECT_NE(message.find("in [2, 1000], got '1'"), std::string::npos) << message;
}

TEST(Pipeline, StringChoicesAreChecked) {
  const std::string message = error_of(variant("{max_iterations: 50}", "{strategy: newton}"));
  EXPECT_NE(message.find("one of: dogleg, levenberg_marquardt"), std::string::npos) << message;
}

TEST(Pipeline, UnknownPluginSuggestsTheClosest) {
  const std::string message = error_of(variant("plugin: quintic_polynomial", "plugin: quintic_polynomal"));
  EXPECT_NE(message.find("p.yaml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown trajectory 'quintic_polynomal'; did you mean 'quintic_polynomial'?"),
            std::string::npos)
      << message;
}

TEST(Pipeline, PluginOfTheWrongKindIsRejected) {
  const std::string message = error_of(variant("plugin: test_selector", "plugin: test_solver"));
  EXPECT_NE(message.find("'test_solver' is a solver, not a goal_selector"), std::string::npos) << message;
}

TEST(Pipeline, MissingKeysAreNamed) {
  const std::string message = error_of(variant("trajectory: {plugin: quintic_polynomial}\n", ""));
  EXPECT_NE(message.find("missing key 'trajectory'"), std::string::npos) << message;
}

TEST(Pipeline, NonPositiveWeightIsRejected) {
  const std::string message = error_of(variant("weight: 10}", "weight: -1}"));
  EXPECT_NE(message.find("'stages[0].costs[0].weight' must be a weight in (0, 1e+12], got -1"), std::string::npos)
      << message;
}

// Numbers far past any real use (a typo such as 1e308) are refused where they are written, with
// the key and the range, instead of a plan failing later and obscurely; the limits themselves
// are accepted.
TEST(Pipeline, NumbersOutsideTheirPhysicalRangeAreRejected) {
  const std::string radius = error_of(variant("local_window:", "robot_radius: 1e308\nlocal_window:"));
  EXPECT_NE(radius.find("p.yaml:5:15: 'robot_radius' must be a length in metres in [0, 100], got 1e308"),
            std::string::npos) << radius;
  const std::string margin = error_of(variant("local_window:", "robot_radius_margin: 101\nlocal_window:"));
  EXPECT_NE(margin.find("'robot_radius_margin' must be a length in metres in [0, 100], got 101"), std::string::npos)
      << margin;
  const std::string window = error_of(variant("size: [6.0, 6.0, 3.2]", "size: [1e308, 6.0, 3.2]"));
  EXPECT_NE(window.find("p.yaml:5:23: 'local_window.size[0]' must be a length in metres in (0, 1000], got 1e308"),
            std::string::npos) << window;
  const std::string weight = error_of(variant("weight: 10000", "weight: 1e308"));
  EXPECT_NE(weight.find("'stages[1].costs[1].weight' must be a weight in (0, 1e+12], got 1e308"), std::string::npos)
      << weight;
  const std::string overflow = error_of(variant("weight: 10000", "weight: 1e400"));
  EXPECT_NE(overflow.find("'stages[1].costs[1].weight' must be a finite number"), std::string::npos) << overflow;

  PluginRegistry registry;
  const PipelineConfig limits = parse_pipeline(
      variant("local_window: {size: [6.0, 6.0, 3.2]}", "local_window: {size: [1000, 1000, 1000]}\nrobot_radius: 100"),
      "p.yaml", registry);
  EXPECT_DOUBLE_EQ(limits.robot_radius, 100.0);
  EXPECT_EQ(limits.local_window_size, Vec3(1000, 1000, 1000));
  const PipelineConfig heavy = parse_pipeline(variant("weight: 10000", "weight: 1e12"), "p.yaml", registry);
  EXPECT_DOUBLE_EQ(heavy.stages[1].costs[1].weight, 1e12);
}

TEST(Pipeline, BadWindowSizeIsRejected) {
  const std::string message = error_of(variant("size: [6.0, 6.0, 3.2]", "size: [6.0, 0, 3.2]"));
  EXPECT_NE(message.find("local_window.size"), std::string::npos) << message;
}

TEST(Pipeline, RobotRadiusAndUnknownSpaceKeys) {
  PluginRegistry registry;
  const PipelineConfig defaults = parse_pipeline(kValid, "p.yaml", registry);
  EXPECT_DOUBLE_EQ(defaults.robot_radius, 0.3);
  EXPECT_FALSE(defaults.unknown_is_free);
  const PipelineConfig set = parse_pipeline(
      variant("local_window:", "robot_radius: 0.45\nunknown_is_free: true\nlocal_window:"), "p.yaml", registry);
  EXPECT_DOUBLE_EQ(set.robot_radius, 0.45);
  EXPECT_TRUE(set.unknown_is_free);

  const std::string negative = error_of(variant("local_window:", "robot_radius: -0.1\nlocal_window:"));
  EXPECT_NE(negative.find("p.yaml:5:15: 'robot_radius' must be a length in metres in [0, 100], got -0.1"),
            std::string::npos) << negative;
  const std::string word = error_of(variant("local_window:", "unknown_is_free: maybe\nlocal_window:"));
  EXPECT_NE(word.find("p.yaml:5:18: 'unknown_is_free' must be true or false"), std::string::npos) << word;
}

// A margin sizes the planning radius to the vehicle: 0.3 m until one is known, then its radius
// plus the margin; an absolute robot_radius stays as it is; both keys together are an error.
TEST(Pipeline, RobotRadiusMarginIsAddedToTheVehiclesRadius) {
  PluginRegistry registry;
  const PipelineConfig margin =
      parse_pipeline(variant("local_window:", "robot_radius_margin: 0.05\nlocal_window:"), "p.yaml", registry);
  ASSERT_TRUE(margin.robot_radius_margin);
  EXPECT_DOUBLE_EQ(margin.robot_radius, 0.35);
  EXPECT_DOUBLE_EQ(for_vehicle(margin, 0.25).robot_radius, 0.30);
  EXPECT_DOUBLE_EQ(for_vehicle(margin, 0.5).robot_radius, 0.55);
  const PipelineConfig absolute =
      parse_pipeline(variant("local_window:", "robot_radius: 0.45\nlocal_window:"), "p.yaml", registry);
  EXPECT_FALSE(absolute.robot_radius_margin);
  EXPECT_DOUBLE_EQ(for_vehicle(absolute, 0.25).robot_radius, 0.45);

  const std::string both = error_of(variant("local_window:", "robot_radius: 0.4\nrobot_radius_margin: 0.1\nlocal_window:"));
  EXPECT_NE(both.find("give either 'robot_radius'"), std::string::npos) << both;
  const std::string negative = error_of(variant("local_window:", "robot_radius_margin: -0.1\nlocal_window:"));
  EXPECT_NE(negative.find("'robot_radius_margin' must be a length in metres in [0, 100]"), std::string::npos) << negative;
}

TEST(Pipeline, EmptyStagesAreRejected) {
  const std::string message = error_of(variant("costs: [{term: test_term, weight: 10}]", "costs: []"));
  EXPECT_NE(message.find("'stages[0].costs' must be a non-empty list"), std::string::npos) << message;
}

TEST(Pipeline, ADocumentThatIsNotAMapIsRejected) {
  EXPECT_NE(error_of("- just\n- a list\n").find("must be a map"), std::string::npos);
  EXPECT_NE(error_of("").find("must be a map"), std::string::npos);
}

TEST(Pipeline, MissingFileIsNamed) {
  PluginRegistry registry;
  try {
    load_pipeline("/nonexistent/p.yaml", registry);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/p.yaml: cannot open"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, SubstitutesScenarioPlaceholders) {
  PluginRegistry registry;
  PipelineConfig config =
      parse_pipeline(variant("params: {world: \"world: [{type: sphere, centre: [0, 0, 0], radius: 1}]\"}",
                             "params: {world_file: \"${scenario}\"}"),
                     "p.yaml", registry);
  substitute(config, "scenario", "/tmp/s1.yaml");
  EXPECT_EQ(config.field.params.text("world_file"), "/tmp/s1.yaml");
}

TEST(Pipeline, AFieldTeacherIsReadAndAFieldWithoutTeacherSupportRefusesIt) {
  PluginRegistry registry;
  const std::string sphere = "{world: \"world: [{type: sphere, centre: [0, 0, 0], radius: 1}]\"}";
  const PipelineConfig config = parse_pipeline(
      variant("params: " + sphere + "}", "params: " + sphere + ", teacher: {plugin: analytic_field, params: " + sphere + "}}"),
      "p.yaml", registry);
  ASSERT_TRUE(config.field_teacher.has_value());
  EXPECT_EQ(config.field_teacher->plugin, "analytic_field");
  EXPECT_THROW(create_field(config, registry), Error);
}

TEST(Pipeline, ADuplicateKeyIsRejectedNamingBothLines) {
  const std::string message = error_of(kValid + "trajectory: {plugin: quintic_polynomial}\n");
  EXPECT_NE(message.find("duplicate key 'trajectory'"), std::string::npos) << message;
  EXPECT_NE(message.find("first at line 3"), std::string::npos) << message;
  EXPECT_NE(message.find("p.yaml:15:"), std::string::npos) << message;
}

TEST(Pipeline, ADuplicateKeyInAScenarioIsRejected) {
  try {
    parse_scenario("name: s\nstart: [0, 0, 0]\nstart: [1, 0, 0]\nglobal_path: [[0, 0, 0]]\nworld: []\n", "s.yaml");
    FAIL() << "expected c3to::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3:1: duplicate key 'start' (first at line 2)"), std::string::npos)
        << e.what();
  }
}

// A pipeline and its world file in a fresh directory; returns the pipeline's path.
std::string pipeline_with_world_file(const std::string& name, const std::string& world_file_value) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "world.yaml") << "world: [{type: sphere, centre: [0, 0, 0], radius: 1}]\n";
  const std::string path = (dir / "pipeline.yaml").string();
  std::ofstream(path) << variant("params: {world: \"world: [{type: sphere, centre: [0, 0, 0], radius: 1}]\"}",
                                 "params: {world_file: \"" + world_file_value + "\"}");
  return path;
}

TEST(Pipeline, PathParametersResolveAgainstThePipelineFile) {
  const std::string path = pipeline_with_world_file("relative_world", "world.yaml");
  PluginRegistry registry;
  const PipelineConfig config = load_pipeline(path, registry);
  EXPECT_EQ(config.field.params.text("world_file"),
            (std::filesystem::path(path).parent_path() / "world.yaml").lexically_normal().string());
  EXPECT_NE(create_field(config, registry)->snapshot(), nullptr);  // whatever the working directory
}

TEST(Pipeline, PipelineDirIsSubstituted) {
  const std::string path = pipeline_with_world_file("pipeline_dir", "${pipeline_dir}/world.yaml");
  PluginRegistry registry;
  const PipelineConfig config = load_pipeline(path, registry);
  EXPECT_EQ(config.field.params.text("world_file"),
            (std::filesystem::absolute(path).parent_path() / "world.yaml").lexically_normal().string());
}

TEST(Pipeline, AConstructorErrorCarriesThePipelineLocation) {
  const std::string path = pipeline_with_world_file("missing_world", "no_such_world.yaml");
  PluginRegistry registry;
  const PipelineConfig config = load_pipeline(path, registry);
  try {
    create_field(config, registry);
    FAIL() << "expected c3to::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no_such_world.yaml"), std::string::npos) << e.what();
  }
}

// A cost term declaring a key the pipeline reads itself.
struct TermWithWeight {
  static void declare(ParamSchema& s) { s.real("weight", 1.0, "can never be set"); }
  explicit TermWithWeight(const Params&) {}
};

TEST(Pipeline, ACostTermMayNotDeclareAReservedKey) {
  const ClassInfo info{"cost_term", "term_with_weight", "test", &TermWithWeight::declare,
                       [](const Params&, const CreationContext&) -> void* { return nullptr; }};
  PluginRegistry registry;
  try {
    registry.add_builtin(&info, 1);
    FAIL() << "expected c3to::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'weight', a key the pipeline reserves"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace c3to
