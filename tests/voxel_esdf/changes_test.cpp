// voxel_esdf_field's changes (FieldSource::export_changes / apply_changes): a copy fed a full
// export and then the changes reads what the mapping source reads; bad bytes are refused.

#include "field_changes_checks.hpp"
#include "plugin_fixture.hpp"

#include <gtest/gtest.h>

namespace c3to {
namespace {

std::shared_ptr<FieldSource> voxel_source(double voxel_size = 0.1) {
  return test::make_field("voxel_esdf_field", "voxel_esdf_field", {{"voxel_size", voxel_size}});
}

const Points& probes() {
  static const Points p = test::probe_grid(Vec3(-2.9, -2.9, 0.05), Vec3(2.9, 2.9, 2.45), 30, 30, 12);
  return p;
}

TEST(VoxelEsdfChanges, ACopyFedAFullExportAndThenChangesReadsWhatTheMapReads) {
  // The copy takes the map's snapshot blocks as they are: the same status and the same
  // distances (float) at every probe.
  test::check_full_export_then_changes([] { return voxel_source(); }, probes(), {1e-6, 0.0, 1e-6}, 0.1);
}

TEST(VoxelEsdfChanges, AMirrorServesSnapshotsOnly) {
  // A copy holds no TSDF or ESDF of its own: integrating, saving or exporting is refused with
  // the reason, and a loaded map file makes it a map again.
  auto mapping = voxel_source();
  test::integrate(*mapping, test::changes_scan_a(test::changes_world()));
  const FieldChanges full = mapping->export_changes(0);
  auto copy = voxel_source();
  copy->apply_changes(full.bytes.data(), full.bytes.size());
  const std::string scan = test::error_of([&] { test::integrate(*copy, test::changes_scan_b(test::changes_world())); });
  EXPECT_NE(scan.find("integrating a scan needs a map of its own"), std::string::npos) << scan;
  EXPECT_NE(test::error_of([&] { copy->save(testing::TempDir() + "/mirror.c3vox"); }).find("mirrors another map"),
            std::string::npos);
  EXPECT_NE(test::error_of([&] { copy->export_changes(0); }).find("mirrors another map"), std::string::npos);
  EXPECT_GT(copy->memory_bytes(), 0u) << "the copies it holds";
  EXPECT_NE(copy->snapshot()->describe().find("a mirror of another map's revision"), std::string::npos)
      << copy->snapshot()->describe();
}

TEST(VoxelEsdfChanges, BadChangesAreRefusedAndLeaveTheCopyAsItWas) {
  test::check_bad_changes_are_refused(
      [] { return voxel_source(); },
      [] { return test::make_field("octomap_field", "octomap_field", {}); }, "voxel_esdf_field");
}

TEST(VoxelEsdfChanges, AnotherVoxelSizeIsRefused) {
  test::check_other_resolution_refused(*voxel_source(0.1), *voxel_source(0.2), "same voxel_size");
}

TEST(VoxelEsdfChanges, AStaticFieldCannotExport) {
  auto analytic = test::make_field("analytic_field", "analytic_field",
                                   {{"world_file", std::string(C3TO_SOURCE_DIR "/examples/scenarios/s1_corridor_one_obstacle.yaml")}});
  EXPECT_NE(test::error_of([&] { analytic->export_changes(0); }).find("cannot export"), std::string::npos);
  EXPECT_NE(test::error_of([&] { analytic->apply_changes(nullptr, 0); }).find("cannot apply"), std::string::npos);
}

}  // namespace
}  // namespace c3to
