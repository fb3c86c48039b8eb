#include "c3to/distance_field.hpp"
#include "c3to/error.hpp"
#include "c3to/goal_selector.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/trajectory.hpp"
#include "log_capture.hpp"

#include <elf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

namespace c3to {
namespace {

using test::LogCapture;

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

// A plugin file named where the search path takes directories is named as a file, whether it
// came from --plugin-path (an extra directory) or from C3TO_PLUGIN_PATH, which is otherwise quiet
// about entries that do not exist.
TEST(PluginIndex, AFileOnTheSearchPathIsAWarningThatSaysItIsAFile) {
  const std::string dir = make_dir("index_file_on_path");
  install_good_plugin(dir, "c3to_good.so", kGoodClasses);
  const std::string file = dir + "/c3to_good.so";
  {
    PluginRegistry registry;
    LogCapture log;
    registry.index_search_path({file});
    EXPECT_NE(log.text().find("plugin path " + file + " is a file, expected a directory"), std::string::npos)
        << log.text();
    EXPECT_EQ(log.text().find("does not exist"), std::string::npos) << log.text();
  }
  {
    setenv("C3TO_PLUGIN_PATH", (file + ":" + dir + "/no_such_directory").c_str(), 1);
    PluginRegistry registry;
    LogCapture log;
    registry.index_search_path();
    unsetenv("C3TO_PLUGIN_PATH");
    EXPECT_NE(log.text().find("plugin path " + file + " is a file, expected a directory"), std::string::npos)
        << log.text();
    EXPECT_EQ(log.text().find("no_such_directory"), std::string::npos) << log.text();
  }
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

// Broken shared objects. dlopen maps a file's segments as its headers say, so a truncated one was
// a SIGBUS inside glibc's loader; each must be refused before that with a message naming the file.
const std::string kRealPlugin = kPlugins + "/c3to_analytic_field.so";

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// A copy of a real plugin of the build tree cut to its first `size` bytes.
std::string truncated_copy(const std::string& path, std::size_t size) {
  return write_bytes(path, read_bytes(kRealPlugin).substr(0, size));
}

// A copy of a real plugin with its ELF header changed by `patch`.
template <class F>
std::string patched_copy(const std::string& path, F&& patch) {
  std::string bytes = read_bytes(kRealPlugin);
  Elf64_Ehdr header;
  EXPECT_GE(bytes.size(), sizeof header);
  std::memcpy(&header, bytes.data(), sizeof header);
  patch(header);
  std::memcpy(&bytes[0], &header, sizeof header);
  return write_bytes(path, bytes);
}

Elf64_Half machine_of_this_host() {
  Elf64_Ehdr header;
  std::memcpy(&header, read_bytes(kRealPlugin).data(), sizeof header);
  return header.e_machine;
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(BrokenSharedObject, ATruncatedCopyOfARealPluginIsRefusedSayingWhereItsSegmentEnds) {
  const std::string dir = make_dir("broken_truncated");
  const std::uint64_t full = std::filesystem::file_size(kRealPlugin);
  ASSERT_GT(full, 4096u);
  const std::string path = truncated_copy(dir + "/c3to_cut.so", 4096);
  PluginRegistry registry;
  const std::string message = error_of([&] { registry.load_file(path); });
  expect_contains(message, path + ": cannot load plugin: truncated: PT_LOAD segment ends at byte ");
  expect_contains(message, ", the file has 4096 bytes");
  // The end reported is where the real file's segments end: past the cut, within the whole file.
  const std::string marker = "ends at byte ";
  const std::size_t at = message.find(marker);
  ASSERT_NE(at, std::string::npos);
  const std::uint64_t end = std::stoull(message.substr(at + marker.size()));
  EXPECT_GT(end, 4096u);
  EXPECT_LE(end, full);
  EXPECT_TRUE(registry.files().empty());
}

TEST(BrokenSharedObject, ACopyCutInsideItsHeadersIsRefusedSayingWhatIsMissing) {
  const std::string dir = make_dir("broken_headers");
  PluginRegistry registry;
  const std::string program_headers = truncated_copy(dir + "/c3to_cut_phdr.so", 100);
  std::string message = error_of([&] { registry.load_file(program_headers); });
  expect_contains(message, "c3to_cut_phdr.so: cannot load plugin: truncated: the program headers end at byte ");
  expect_contains(message, ", the file has 100 bytes");

  const std::string elf_header = truncated_copy(dir + "/c3to_cut_ehdr.so", 40);
  message = error_of([&] { registry.load_file(elf_header); });
  expect_contains(message, "c3to_cut_ehdr.so: cannot load plugin: truncated: the ELF header needs " +
                               std::to_string(sizeof(Elf64_Ehdr)) + " bytes, the file has 40 bytes");

  const std::string magic = truncated_copy(dir + "/c3to_cut_magic.so", 3);
  message = error_of([&] { registry.load_file(magic); });
  expect_contains(message, "c3to_cut_magic.so: cannot load plugin: not an ELF file");
}

TEST(BrokenSharedObject, AZeroLengthFileIsRefused) {
  const std::string path = write_bytes(make_dir("broken_empty") + "/c3to_empty.so", "");
  PluginRegistry registry;
  expect_contains(error_of([&] { registry.load_file(path); }), path + ": cannot load plugin: the file is empty (0 bytes)");
}

TEST(BrokenSharedObject, AnotherMachineIsRefusedNamingBothMachines) {
  const Elf64_Half host = machine_of_this_host();
  if (host != EM_X86_64 && host != EM_AARCH64) GTEST_SKIP() << "the expected names are known for x86_64 and aarch64";
  const Elf64_Half other = host == EM_X86_64 ? EM_AARCH64 : EM_X86_64;
  const std::string path =
      patched_copy(make_dir("broken_machine") + "/c3to_foreign.so", [&](Elf64_Ehdr& h) { h.e_machine = other; });
  PluginRegistry registry;
  expect_contains(error_of([&] { registry.load_file(path); }),
                  path + ": cannot load plugin: " +
                      (host == EM_X86_64 ? "built for aarch64, this host is x86_64" : "built for x86_64, this host is aarch64"));
}

TEST(BrokenSharedObject, A32BitElfClassIsRefused) {
  if (sizeof(void*) != 8) GTEST_SKIP() << "a 64-bit host";
  const std::string path =
      patched_copy(make_dir("broken_class") + "/c3to_32bit.so", [](Elf64_Ehdr& h) { h.e_ident[EI_CLASS] = ELFCLASS32; });
  PluginRegistry registry;
  expect_contains(error_of([&] { registry.load_file(path); }),
                  path + ": cannot load plugin: built for 32-bit (ELFCLASS32), this host is 64-bit (ELFCLASS64)");
}

TEST(BrokenSharedObject, AnExecutableIsRefused) {
  const std::string path =
      patched_copy(make_dir("broken_type") + "/c3to_exec.so", [](Elf64_Ehdr& h) { h.e_type = ET_EXEC; });
  PluginRegistry registry;
  expect_contains(error_of([&] { registry.load_file(path); }),
                  path + ": cannot load plugin: an executable (ELF type ET_EXEC), not a shared object");
}

// What `c3to plan` and `c3to info` do (index) and what `c3to plugins` does (load everything).
TEST(BrokenSharedObject, EachIsAWarningWhenIndexingAndTheRealPluginsStillLoad) {
  const std::string dir = make_dir("broken_all");
  install_good_plugin(dir, "c3to_good.so", kGoodClasses);
  const std::vector<std::string> broken = {
      truncated_copy(dir + "/c3to_cut.so", 4096),
      write_bytes(dir + "/c3to_empty.so", ""),
      patched_copy(dir + "/c3to_foreign.so", [](Elf64_Ehdr& h) { h.e_machine = EM_S390; }),
      patched_copy(dir + "/c3to_32bit.so", [](Elf64_Ehdr& h) { h.e_ident[EI_CLASS] = ELFCLASS32; }),
  };
  PluginRegistry registry;
  LogCapture log;
  registry.index_search_path({dir});
  for (const std::string& file : broken) expect_contains(log.text(), "plugin skipped: " + file + ": cannot load plugin: ");
  EXPECT_NE(registry.find("test_last_waypoint"), nullptr);
  EXPECT_NE(registry.find("analytic_field"), nullptr);
  EXPECT_NE(registry.find("quintic_polynomial"), nullptr);
  expect_contains(registry.unknown_class_message("field", "cut_field"), "a plugin that could not be loaded: " + broken[0]);

  // Loading everything lists every problem and still loads every real plugin.
  const std::string message = error_of([&] { registry.load_all(); });
  expect_contains(message, "4 plugin problems");
  for (const std::string& file : broken) expect_contains(message, file + ": cannot load plugin: ");
  const std::size_t real = static_cast<std::size_t>(std::count_if(
      std::filesystem::directory_iterator(kPlugins), std::filesystem::directory_iterator(),
      [](const std::filesystem::directory_entry& e) { return e.path().extension() == ".so"; }));
  EXPECT_EQ(registry.files().size(), real + 1);  // the build tree's plugins and the good copy
}

TEST(BrokenSharedObject, ATruncatedFileShadowingARealPluginIsAWarningNamingIt) {
  const std::string dir = make_dir("broken_shadow");
  const std::string path = truncated_copy(dir + "/c3to_analytic_field.so", 4096);
  {
    PluginRegistry registry;
    LogCapture log;
    registry.index_search_path({dir});
    expect_contains(log.text(), "plugin skipped: " + path + ": cannot load plugin: truncated: PT_LOAD segment ends at byte ");
    expect_contains(log.text(), "plugin " + kRealPlugin + " is shadowed by " + path);
    // The file name is taken by the broken file, so its class is missing and the file is named.
    EXPECT_EQ(registry.find("analytic_field"), nullptr);
    expect_contains(registry.unknown_class_message("field", "analytic_field"), "a plugin that could not be loaded: " + path);
    EXPECT_NE(registry.find("quintic_polynomial"), nullptr);
    // `c3to plugins`: an error naming it.
    PluginRegistry strict;
    expect_contains(error_of([&] { strict.load_search_path({dir}); }), path + ": cannot load plugin: truncated");
  }
  {
    // Beside a manifest that is not YAML: both are warnings.
    std::ofstream(PluginRegistry::manifest_path(path)) << "plugin: [not closed\n";
    PluginRegistry registry;
    LogCapture log;
    registry.index_search_path({dir});
    expect_contains(log.text(), "c3to_analytic_field.manifest");
    expect_contains(log.text(), "plugin skipped: " + path + ": cannot load plugin: truncated");
    EXPECT_NE(registry.find("quintic_polynomial"), nullptr);
  }
  {
    // Beside the real plugin's manifest it is indexed without loading; asking for its class is an
    // error naming the file.
    std::filesystem::copy_file(PluginRegistry::manifest_path(kRealPlugin), PluginRegistry::manifest_path(path),
                               std::filesystem::copy_options::overwrite_existing);
    PluginRegistry registry;
    registry.index_search_path({dir});
    expect_contains(error_of([&] { registry.find("analytic_field"); }), path + ": cannot load plugin: truncated");
    EXPECT_NE(registry.find("quintic_polynomial"), nullptr);
  }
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
