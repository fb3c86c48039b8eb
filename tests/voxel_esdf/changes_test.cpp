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
  // The copy mirrors the observed and inside voxels and the surface sites, and runs the same ESDF
  // waves from them: the same status everywhere, the same distances to float precision almost
  // everywhere. The waves pass a voxel's closest site on from a neighbour (FIESTA-style), so
  // where two sites are nearly as close the order the copy's sites were set in may pick the
  // other one: there (13 of 10 800 probes at A) the copy reads up to a tenth of a voxel apart.
  test::check_full_export_then_changes([] { return voxel_source(); }, probes(), {1e-5, 0.005, 0.02}, 0.1);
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
