#include "c3to/error.hpp"
#include "c3to/plugin_registry.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace c3to {
namespace {

const std::string kDir = C3TO_TEST_PLUGIN_DIR;
const std::string kPlugins = C3TO_BUILD_DIR "/lib/c3to/plugins";

// Runs `load` and returns the c3to::Error message; fails the test when nothing is thrown.
template <class F>
std::string error_of(F&& load) {
  try {
    load();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected c3to::Error";
  return "";
}

TEST(PluginLoader, LoadsAGoodPluginAndCreatesItsClass) {
  PluginRegistry registry;
  registry.load_file(kDir + "/good_plugin.so");
  const ClassEntry* entry = registry.find("test_last_waypoint");
  ASSERT_NE(entry, nullptr);
  EXPECT_STREQ(entry->info.kind, "goal_selector");
  EXPECT_EQ(entry->plugin_name, "good_plugin");
  ASSERT_EQ(entry->schema.specs().size(), 1u);

  Params params = Params::defaults(entry->schema);
  params.set("offset", 0.5);
  auto selector = registry.create<GoalSelector>("test_last_waypoint", params);
  GlobalPath path{{Vec3(1, 2, 3)}};
  GoalQuery query;
  query.path = &path;
  const LocalGoal goal = selector->select(query);
  EXPECT_TRUE(goal.found);
  EXPECT_DOUBLE_EQ(goal.goal.z(), 3.5);
}

TEST(PluginLoader, LoadingTheSameFileTwiceIsANoOp) {
  PluginRegistry registry;
  registry.load_file(kDir + "/good_plugin.so");
  registry.load_file(kDir + "/good_plugin.so");
  EXPECT_EQ(registry.files().size(), 1u);
}

TEST(PluginLoader, RejectsAMissingFile) {
  PluginRegistry registry;
  const std::string message = error_of([&] { registry.load_file(kDir + "/no_such_plugin.so"); });
  EXPECT_NE(message.find("no_such_plugin.so"), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(PluginLoader, RejectsAFileThatIsNotASharedObject) {
  const std::string path = testing::TempDir() + "/garbage.so";
  std::ofstream(path) << "this is not an ELF file";
  PluginRegistry registry;
  const std::string message = error_of([&] { registry.load_file(path); });
  EXPECT_NE(message.find("garbage.so"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot load plugin"), std::string::npos) << message;
}

TEST(PluginLoader, RejectsASharedObjectWithoutDescriptor) {
  PluginRegistry registry;
  const std::string message = error_of([&] { registry.load_file(kDir + "/no_descriptor.so"); });
  EXPECT_NE(message.find("no_descriptor.so"), std::string::npos) << message;
  EXPECT_NE(message.find("c3to_plugin_descriptor"), std::string::npos) << message;
}

TEST(PluginLoader, RejectsAnAbiVersionMismatchNamingBothVersions) {
  PluginRegistry registry;
  const std::string message = error_of([&] { registry.load_file(kDir + "/wrong_abi.so"); });
  EXPECT_NE(message.find("wrong_abi.so"), std::string::npos) << message;
  EXPECT_NE(message.find("ABI version " + std::to_string(kPluginAbiVersion + 998)), std::string::npos) << message;
  EXPECT_NE(message.find("host's ABI version " + std::to_string(kPluginAbiVersion)), std::string::npos) << message;
}

TEST(PluginLoader, RejectsADifferentBuildTag) {
  PluginRegistry registry;
  const std::string message = error_of([&] { registry.load_file(kDir + "/wrong_build_tag.so"); });
  EXPECT_NE(message.find("wrong_build_tag.so"), std::string::npos) << message;
  EXPECT_NE(message.find("eigen_align=32"), std::string::npos) << message;
}

TEST(PluginLoader, RejectsAnUndefinedSymbolAtLoadTime) {
  PluginRegistry registry;
  const std::string message = error_of([&] { registry.load_file(kDir + "/missing_symbol.so"); });
  EXPECT_NE(message.find("missing_symbol.so"), std::string::npos) << message;
  EXPECT_NE(message.find("c3to_test_function_that_does_not_exist"), std::string::npos) << message;
  EXPECT_EQ(registry.find("test_broken"), nullptr);
}

// A fresh plugin directory in the test's temporary directory.
std::string make_dir(const std::string& name) {
  const std::string dir = std::filesystem::path(testing::TempDir() + "/" + name).lexically_normal().string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Copies the good test plugin into `dir` as `file`, with a manifest listing `classes` (YAML).
void install_good_plugin(const std::string& dir, const std::string& file, const std::string& classes) {
  std::filesystem::copy_file(kDir + "/good_plugin.so", dir + "/" + file);
  std::ofstream(PluginRegistry::manifest_path(dir + "/" + file)) << "plugin: good_plugin\nclasses: " << classes << "\n";
}

const std::string kGoodClasses = "[{name: test_last_waypoint, kind: goal_selector}]";

// Captures what the framework logs at warn level and above while it lives.
class LogCapture {
 public:
  LogCapture() : previous_(spdlog::default_logger()) {
    auto logger = std::make_shared<spdlog::logger>("capture", std::make_shared<spdlog::sinks::ostream_sink_mt>(text_));
    logger->set_level(spdlog::level::warn);
    spdlog::set_default_logger(logger);
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::shared_ptr<spdlog::logger> previous_;
};

TEST(PluginIndex, APluginWithAManifestIsLoadedOnlyWhenOneOfItsClassesIsLookedUp) {
  const std::string dir = make_dir("index_lazy");
  install_good_plugin(dir, "c3to_good.so", kGoodClasses);
  PluginRegistry registry;
  registry.index_search_path({dir});
  EXPECT_TRUE(registry.files().empty());
  const std::vector<std::string> selectors = registry.names_of_kind("goal_selector");
  EXPECT_NE(std::find(selectors.begin(), selectors.end(), "test_last_waypoint"), selectors.end());
  ASSERT_NE(registry.find("test_last_waypoint"), nullptr);
  ASSERT_EQ(registry.files().size(), 1u);
  EXPECT_NE(registry.files()[0].find("c3to_good.so"), std::string::npos);
}

TEST(PluginIndex, AManifestThatDoesNotMatchTheDescriptorIsRejectedAtLoad) {
  const std::string dir = make_dir("index_stale");
  install_good_plugin(dir, "c3to_good.so", "[{name: test_renamed, kind: goal_selector}]");
  PluginRegistry registry;
  registry.index_search_path({dir});
  const std::string message = error_of([&] { registry.find("test_renamed"); });
  EXPECT_NE(message.find("c3to_good.so"), std::string::npos) << message;
  EXPECT_NE(message.find("stale"), std::string::npos) << message;
  EXPECT_NE(message.find("test_last_waypoint"), std::string::npos) << message;
}

TEST(PluginIndex, ABrokenUnrelatedPluginIsAWarningAndNamedWhenAClassIsMissing) {
  const std::string dir = make_dir("index_broken");
  install_good_plugin(dir, "c3to_good.so", kGoodClasses);
  std::ofstream(dir + "/c3to_broken.so") << "not an ELF file";
  PluginRegistry registry;
  LogCapture log;
  registry.index_search_path({dir});
  EXPECT_NE(log.text().find("c3to_broken.so"), std::string::npos) << log.text();
  EXPECT_NE(registry.find("test_last_waypoint"), nullptr);
  const std::string message = registry.unknown_class_message("field", "broken_field");
  EXPECT_NE(message.find("c3to_broken.so"), std::string::npos) << message;
  // Loading everything (what `c3to plugins` does) still fails on it.
  PluginRegistry strict;
  EXPECT_NE(error_of([&] { strict.load_search_path({dir}); }).find("c3to_broken.so"), std::string::npos);
}

TEST(PluginIndex, LoadAllLoadsEveryIndexedPluginAndListsEveryProblem) {
  const std::string dir = make_dir("index_load_all");
  install_good_plugin(dir, "c3to_good.so", kGoodClasses);
  std::ofstream(dir + "/c3to_broken.so") << "not an ELF file";
  std::ofstream(dir + "/c3to_empty.so") << "";
  PluginRegistry registry;
  registry.index_search_path({dir});
  EXPECT_TRUE(registry.files().empty());  // the good plugin has a manifest: not loaded yet
  const std::string message = error_of([&] { registry.load_all(); });
  EXPECT_NE(message.find("2 plugin problems"), std::string::npos) << message;
  EXPECT_NE(message.find("c3to_broken.so"), std::string::npos) << message;
  EXPECT_NE(message.find("c3to_empty.so"), std::string::npos) << message;
  // The good one was loaded all the same (with the default search path's plugins) and its
  // classes are listed.
  const std::vector<std::string> files = registry.files();
  EXPECT_EQ(std::count_if(files.begin(), files.end(),
                          [&](const std::string& f) { return f.rfind(dir, 0) == 0; }), 1);
  bool listed = false;
  for (const ClassEntry* entry : registry.classes()) listed |= std::string(entry->info.name) == "test_last_waypoint";
  EXPECT_TRUE(listed);

  const std::string clean = make_dir("index_load_all_clean");
  install_good_plugin(clean, "c3to_good.so", kGoodClasses);
  PluginRegistry fine;
  fine.index_search_path({clean});
  EXPECT_NO_THROW(fine.load_all());
  EXPECT_NE(fine.find("test_last_waypoint"), nullptr);
}

TEST(PluginIndex, TwoManifestsClaimingOneClassNameBothFiles) {
  const std::string dir = make_dir("index_duplicate");
  install_good_plugin(dir, "c3to_first.so", kGoodClasses);
  install_good_plugin(dir, "c3to_second.so", kGoodClasses);
  PluginRegistry registry;
  registry.index_search_path({dir});
  const std::string message = error_of([&] { registry.find("test_last_waypoint"); });
  EXPECT_NE(message.find("c3to_first.so"), std::string::npos) << message;
  EXPECT_NE(message.find("c3to_second.so"), std::string::npos) << message;
  EXPECT_NE(message.find("provided by both"), std::string::npos) << message;
}

TEST(PluginIndex, AShadowedFileNameAndAMissingDirectoryAreWarnings) {
  const std::string first = make_dir("index_shadow_a");
  const std::string second = make_dir("index_shadow_b");
  install_good_plugin(first, "c3to_good.so", kGoodClasses);
  install_good_plugin(second, "c3to_good.so", kGoodClasses);
  PluginRegistry registry;
  LogCapture log;
  registry.index_search_path({first, second, first + "/no_such_directory"});
  EXPECT_NE(log.text().find("shadowed"), std::string::npos) << log.text();
  EXPECT_NE(log.text().find(second + "/c3to_good.so"), std::string::npos) << log.text();
  EXPECT_NE(log.text().find("no_such_directory does not exist"), std::string::npos) << log.text();
  ASSERT_NE(registry.find("test_last_waypoint"), nullptr);
  EXPECT_NE(registry.find("test_last_waypoint")->file.find(first), std::string::npos);
}

TEST(PluginIndex, EveryPluginOfTheBuildTreeHasAManifestSoIndexingLoadsNone) {
  std::size_t plugins = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kPlugins)) {
    if (entry.path().extension() != ".so") continue;
    ++plugins;
    EXPECT_TRUE(std::filesystem::exists(PluginRegistry::manifest_path(entry.path().string()))) << entry.path();
  }
  EXPECT_GT(plugins, 0u);
  PluginRegistry registry;
  registry.index_search_path();
  EXPECT_TRUE(registry.files().empty());
  ASSERT_NE(registry.find("analytic_field"), nullptr);
  ASSERT_EQ(registry.files().size(), 1u);
  EXPECT_NE(registry.files()[0].find("c3to_analytic_field.so"), std::string::npos);
}

TEST(PluginLoader, RejectsTwoPluginsClaimingTheSameClassNamingBothFiles) {
  PluginRegistry registry;
  registry.load_file(kDir + "/good_plugin.so");
  const std::string message = error_of([&] { registry.load_file(kDir + "/duplicate_class.so"); });
  EXPECT_NE(message.find("duplicate_class.so"), std::string::npos) << message;
  EXPECT_NE(message.find("good_plugin.so"), std::string::npos) << message;
  EXPECT_NE(message.find("test_last_waypoint"), std::string::npos) << message;
  EXPECT_EQ(registry.files().size(), 1u);
}

TEST(PluginLoader, DirectoryWithABadPluginFailsNamingIt) {
  PluginRegistry registry;
  const std::string message = error_of([&] { registry.load_directory(kDir); });
  EXPECT_NE(message.find(kDir), std::string::npos) << message;
}

TEST(PluginLoader, SearchPathPutsExtraDirectoriesAndEnvironmentFirst) {
  setenv("C3TO_PLUGIN_PATH", "/env/a:/env/b", 1);
  const auto path = PluginRegistry::search_path({"/extra"});
  unsetenv("C3TO_PLUGIN_PATH");
  ASSERT_GE(path.size(), 4u);
  EXPECT_EQ(path[0], "/extra");
  EXPECT_EQ(path[1], "/env/a");
  EXPECT_EQ(path[2], "/env/b");
  EXPECT_NE(path[3].find("lib/c3to/plugins"), std::string::npos);
}

TEST(PluginLoader, BuildTreePluginsAreFoundByTheDefaultSearchPath) {
  PluginRegistry registry;
  registry.load_search_path();
  EXPECT_NE(registry.find("analytic_field"), nullptr);
  EXPECT_NE(registry.find("quintic_polynomial"), nullptr);
}

TEST(PluginLoader, CreatingAnUnknownClassSuggestsTheClosestName) {
  PluginRegistry registry;
  registry.load_search_path();
  const std::string message = error_of([&] { registry.create<Trajectory>("quintic_polynomal", Params()); });
  EXPECT_NE(message.find("did you mean 'quintic_polynomial'"), std::string::npos) << message;
}

TEST(PluginLoader, CreatingAClassAsTheWrongKindFails) {
  PluginRegistry registry;
  registry.load_search_path();
  const std::string message = error_of([&] { registry.create<FieldSource>("quintic_polynomial", Params()); });
  EXPECT_NE(message.find("is a trajectory, not a field"), std::string::npos) << message;
}

}  // namespace
}  // namespace c3to
