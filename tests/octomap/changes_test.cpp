// octomap_field's changes (FieldSource::export_changes / apply_changes): a copy fed a full
// export (the whole octree) and then the changed leaves reads what the mapping source reads;
// bad bytes are refused.

#include "field_changes_checks.hpp"
#include "plugin_fixture.hpp"

#include <gtest/gtest.h>

namespace c3to {
namespace {

std::shared_ptr<FieldSource> octomap_source(double resolution = 0.1) {
  return test::make_field("octomap_field", "octomap_field", {{"resolution", resolution}});
}

const Points& probes() {
  static const Points p = test::probe_grid(Vec3(-2.9, -2.9, 0.05), Vec3(2.9, 2.9, 2.45), 30, 30, 12);
  return p;
}

TEST(OctomapChanges, ACopyFedAFullExportAndThenChangesReadsWhatTheMapReads) {
  // The copy holds the same occupancy and known leaves and updates its EDT the same way.
  test::check_full_export_then_changes([] { return octomap_source(); }, probes(), {1e-6, 0.0, 1e-6}, 0.1);
}

TEST(OctomapChanges, BadChangesAreRefusedAndLeaveTheCopyAsItWas) {
  test::check_bad_changes_are_refused(
      [] { return octomap_source(); },
      [] { return test::make_field("voxel_esdf_field", "voxel_esdf_field", {}); }, "octomap_field");
}

TEST(OctomapChanges, AnotherResolutionIsRefused) {
  test::check_other_resolution_refused(*octomap_source(0.1), *octomap_source(0.2), "same resolution");
}

TEST(OctomapChanges, ARollingCopyServesTheRegionItIsAskedFor) {
  // A planner's copy with a rolling EDT box: the changes update the box around its region.
  const World world = test::changes_world();
  auto make = [] {
    return test::make_field("octomap_field", "octomap_field", {{"resolution", 0.1}, {"rolling_margin", 1.0}});
  };
  auto mapping = make(), copy = make();
  const Aabb region = Aabb::from_centre(Vec3(0.5, 0.0, 1.0), Vec3(2.0, 2.0, 1.5));
  mapping->set_region_of_interest(region);
  copy->set_region_of_interest(region);
  test::integrate(*mapping, test::changes_scan_a(world));
  const FieldChanges full = mapping->export_changes(0);
  copy->apply_changes(full.bytes.data(), full.bytes.size());
  test::integrate(*mapping, test::changes_scan_b(world));
  const FieldChanges delta = mapping->export_changes(full.revision);
  copy->apply_changes(delta.bytes.data(), delta.bytes.size());
  const Points inside = test::probe_grid(region.min, region.max, 12, 12, 8);
  EXPECT_GT(test::expect_same_readings(*mapping->snapshot(), *copy->snapshot(), inside, {1e-6, 0.0, 1e-6}), 100);
}

}  // namespace
}  // namespace c3to
