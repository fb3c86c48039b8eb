#include "c3to/error.hpp"
#include "c3to/plugin_registry.hpp"

#include <gtest/gtest.h>

#include <fstream>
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
