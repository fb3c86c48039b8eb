// Every field plugin of the tree against the DistanceField contract, each built on the standard
// conformance world from its own inputs: the primitives (analytic_field), a mesh of them
// (mesh_field), simulated depth scans (voxel_esdf_field, octomap_field) and a small SIREN trained
// online on those scans with the primitives as teacher (siren_field).

#include "plugin_fixture.hpp"
#include "temp_dir.hpp"

#include <c3to/testing/field_conformance_gtest.hpp>

namespace {

using c3to::FieldSource;
using c3to::testing::FieldContract;
using c3to::testing::FieldRequest;
using c3to::testing::standard_world;
using c3to::test::make_field;
using c3to::test::ParamList;

c3to::ParamValue vec(const c3to::Vec3& v) { return std::vector<double>{v.x(), v.y(), v.z()}; }

ParamList region_bounds() {
  return {{"bounds_min", vec(standard_world().region.min)}, {"bounds_max", vec(standard_world().region.max)}};
}

std::shared_ptr<FieldSource> analytic(const FieldRequest&) {
  ParamList p = region_bounds();
  p.push_back({"world", c3to::testing::standard_world_yaml()});
  return make_field("analytic_field", "analytic_field", p);
}
FieldContract exact_contract() {
  FieldContract c;
  c.exact_outside = true;  // exact geometry: the value outside bounds() is exact too
  return c;
}
}  // namespace
C3TO_FIELD_CONFORMANCE_TESTS(AnalyticFieldConformance, analytic, exact_contract(), standard_world())
namespace {

std::shared_ptr<FieldSource> mesh(const FieldRequest&) {
  static c3to::test::TempDir dir;
  const std::string path = dir.file("world.obj");
  c3to::testing::write_standard_world_obj(path);
  return make_field("mesh_field", "mesh_field", {{"mesh_file", path}, {"bounds_margin", 0.8}});
}
FieldContract mesh_contract() {
  FieldContract c;
  c.accuracy = 0.005;  // the tessellation: a 48 x 24 sphere lies within 4 mm of the exact one
  c.gradient_tolerance = 1e-4;
  c.exact_outside = true;
  c.outlier_fraction = 0.01;  // the gradient of the mesh's distance differs from the sphere's near edges
  return c;
}
}  // namespace
C3TO_FIELD_CONFORMANCE_TESTS(MeshFieldConformance, mesh, mesh_contract(), standard_world())
namespace {

std::shared_ptr<FieldSource> voxel(const FieldRequest& r) {
  ParamList p = region_bounds();
  p.insert(p.end(), {{"voxel_size", 0.1}, {"unknown_space", r.unknown_space}, {"unknown_distance", r.unknown_distance}});
  auto f = make_field("voxel_esdf_field", "voxel_esdf_field", p);
  c3to::testing::integrate_scans(*f, standard_world().scans);
  return f;
}
/// A grid field: within about a voxel of the truth; its trilinear gradient is exact except
/// where the finite differences straddle a cell plane.
FieldContract grid_contract() {
  FieldContract c;
  c.accuracy = 0.15;
  c.fd_step = 1e-5;
  c.gradient_tolerance = 1e-3;
  c.outlier_fraction = 0.05;
  c.has_unknown_space = true;
  return c;
}
}  // namespace
C3TO_FIELD_CONFORMANCE_TESTS(VoxelEsdfFieldConformance, voxel, grid_contract(), standard_world())
namespace {

std::shared_ptr<FieldSource> octomap(const FieldRequest& r) {
  ParamList p = region_bounds();
  p.insert(p.end(), {{"resolution", 0.1}, {"max_distance", 1.0}, {"unknown_space", r.unknown_space},
                     {"unknown_distance", r.unknown_distance}});
  auto f = make_field("octomap_field", "octomap_field", p);
  c3to::testing::integrate_scans(*f, standard_world().scans);
  return f;
}
}  // namespace
C3TO_FIELD_CONFORMANCE_TESTS(OctomapFieldConformance, octomap, grid_contract(), standard_world())
namespace {

/// The rolling EDT box (rolling_margin), serving the probed region as a flight's window.
std::shared_ptr<FieldSource> octomap_rolling(const FieldRequest& r) {
  auto f = make_field("octomap_field", "octomap_field",
                      {{"resolution", 0.1}, {"max_distance", 1.0}, {"rolling_margin", 0.5},
                       {"unknown_space", r.unknown_space}, {"unknown_distance", r.unknown_distance}});
  f->set_region_of_interest(standard_world().region);
  c3to::testing::integrate_scans(*f, standard_world().scans);
  return f;
}
}  // namespace
C3TO_FIELD_CONFORMANCE_TESTS(OctomapRollingFieldConformance, octomap_rolling, grid_contract(), standard_world())
namespace {

#ifdef C3TO_HAVE_SIREN
std::shared_ptr<FieldSource> siren(const FieldRequest& r) {
  ParamList p = region_bounds();
  p.insert(p.end(), {{"hidden_layers", std::int64_t{2}}, {"hidden_width", std::int64_t{32}}, {"omega0_first", 10.0},
                     {"omega0", 10.0}, {"rays", std::int64_t{300}}, {"points_per_ray", std::int64_t{10}},
                     {"surface_samples", std::int64_t{1000}}, {"free_samples", std::int64_t{1000}},
                     {"learning_rate", 3e-3}, {"epochs_initial", std::int64_t{40}}, {"epochs", std::int64_t{20}},
                     {"unknown_space", r.unknown_space}, {"unknown_distance", r.unknown_distance}});
  auto f = make_field("siren_field", "siren_field", p);
  ParamList teacher = region_bounds();
  teacher.push_back({"world", c3to::testing::standard_world_yaml()});
  f->set_teacher(make_field("analytic_field", "analytic_field", teacher));
  c3to::testing::integrate_scans(*f, standard_world().scans);
  return f;
}
/// A small network trained for seconds: a coarse approximation, float32 gradients.
FieldContract siren_contract() {
  FieldContract c;
  c.accuracy = 0.2;
  c.fd_step = 1e-3;
  c.gradient_tolerance = 0.05;
  c.outlier_fraction = 0.1;
  c.batch_tolerance = 1e-5;
  c.has_unknown_space = true;
  return c;
}
}  // namespace
C3TO_FIELD_CONFORMANCE_TESTS(SirenFieldConformance, siren, siren_contract(), standard_world())
namespace {
#endif

}  // namespace
