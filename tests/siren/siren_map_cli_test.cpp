// `c3to map --field siren_field --teacher ...`: the command line trains like the pipeline (global
// samples from the teacher, local samples from the rays), and bad teachers are clear errors.

#include "siren_support.hpp"

#include <c3to/io.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>
#include <sstream>
#include <sys/wait.h>

namespace {

const c3to::World& world() {
  static const c3to::World w = c3to::parse_world(siren_test::kWorldYaml, "test world");
  return w;
}

struct CommandResult {
  int status;
  std::string output;
};

CommandResult run(const std::string& arguments) {
  // ctest runs each test in its own process, several at once: one log per process.
  const std::string log = testing::TempDir() + "siren_map_cli_" + std::to_string(::getpid()) + ".log";
  const std::string command = std::string(C3TO_EXE) + " " + arguments + " > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

const std::string& scan_file() {
  static const std::string file = [] {
    const std::string f = testing::TempDir() + "siren_map_cli_scan_" + std::to_string(::getpid()) + ".ply";
    c3to::io::write_ply(f, siren_test::scan(world(), {0.0, 0.0, 1.5}, 180, 16),
                        c3to::io::PlyEncoding::kBinaryLittleEndian);
    return f;
  }();
  return file;
}

std::string small_siren_args(const std::string& output) {
  return "map " + scan_file() + " -o " + output +
         " --field siren_field --sensor 0 0 1.5 --param hidden_layers=2 --param hidden_width=32 --param omega0=15"
         " --param omega0_first=15 --param learning_rate=3e-3 --param epochs_initial=200 --param rays=300"
         " --param bounds_min=[-6,-6,-0.5] --param bounds_max=[6,6,3.5]";
}

const std::map<std::string, c3to::ParamValue> kVoxel = {{"voxel_size", 0.1},
                                                         {"free_ray_radius_voxels", 1.0},
                                                         {"max_range", 20.0},
                                                         {"bounds_min", siren_test::vec({-6, -6, -0.5})},
                                                         {"bounds_max", siren_test::vec({6, 6, 3.5})}};

// Free points 0.3 to 1.5 m from surfaces that the scan observed (a voxel twin of the teacher says
// which): rays alone teach nothing there beyond the truncation.
const c3to::Points& free_points() {
  static const c3to::Points points = [] {
    const auto twin = siren_test::make_field("voxel_esdf_field", kVoxel);
    c3to::Pose pose;
    pose.position = {0.0, 0.0, 1.5};
    twin->map_updater()->integrate(c3to::io::read_point_cloud(scan_file()), pose);
    twin->map_updater()->wait_until_current();
    c3to::Points p(3, 0);
    c3to::FieldSamples s;
    for (double x = -4.0; x <= 4.0; x += 0.25)
      for (double y = -4.0; y <= 4.0; y += 0.25)
        for (double z = 0.25; z <= 3.0; z += 0.25) {
          const c3to::Vec3 q(x, y, z);
          const double d = world().distance(q);
          if (d < 0.3 || d > 1.5) continue;
          twin->snapshot()->evaluate(c3to::Points(q), s, false);
          if (s.status[0] != c3to::PointStatus::kObserved) continue;
          p.conservativeResize(3, p.cols() + 1);
          p.col(p.cols() - 1) = q;
        }
    return p;
  }();
  return points;
}

double free_space_error(const std::string& model) {
  const auto field = siren_test::make_field("siren_field", {{"model", model}});
  const c3to::Points& p = free_points();
  c3to::FieldSamples s;
  field->snapshot()->evaluate(p, s, false);
  double sum = 0.0;
  for (int i = 0; i < p.cols(); ++i) sum += std::abs(s.distance[i] - world().distance(p.col(i)));
  return sum / static_cast<double>(p.cols());
}

TEST(SirenMapCli, TeacherTrainsTheFreeSpaceThatRaysAloneDoNot) {
  const std::string taught = testing::TempDir() + "siren_map_cli_taught.pt";
  const std::string rays = testing::TempDir() + "siren_map_cli_rays.pt";
  const CommandResult a = run(small_siren_args(taught) +
                    " --teacher voxel_esdf_field:voxel_size=0.1,free_ray_radius_voxels=1,max_range=20");
  ASSERT_EQ(a.status, 0) << a.output;
  EXPECT_NE(a.output.find("trained 1 rounds"), std::string::npos) << a.output;
  const CommandResult b = run(small_siren_args(rays));
  ASSERT_EQ(b.status, 0) << b.output;
  const double with_teacher = free_space_error(taught), rays_only = free_space_error(rays);
  std::printf("c3to map, MAE at %ld observed points 0.3-1.5 m from surfaces: %.3f m with the voxel teacher, %.3f m "
              "from rays alone\n", static_cast<long>(free_points().cols()), with_teacher, rays_only);
  ASSERT_GT(free_points().cols(), 100);
  // Measured: 0.189 m with the teacher, 0.221 m from rays alone (a 2 x 32 network, 200 steps).
  EXPECT_LT(with_teacher, 0.92 * rays_only);
  EXPECT_LT(with_teacher, 0.25);
  std::remove(taught.c_str());
  std::remove(rays.c_str());
}

TEST(SirenMapCli, BadTeachersAreClearErrors) {
  const std::string out = testing::TempDir() + "siren_map_cli_bad.pt";
  const CommandResult unknown = run(small_siren_args(out) + " --teacher nosuch_field");
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("--teacher: unknown field 'nosuch_field'"), std::string::npos) << unknown.output;
  const CommandResult typo = run(small_siren_args(out) + " --teacher voxel_esdf_field:voxel_sise=0.1");
  EXPECT_EQ(typo.status, 2) << typo.output;
  EXPECT_NE(typo.output.find("did you mean 'voxel_size'"), std::string::npos) << typo.output;
  const CommandResult no_value = run(small_siren_args(out) + " --teacher voxel_esdf_field:voxel_size");
  EXPECT_EQ(no_value.status, 2) << no_value.output;
  EXPECT_NE(no_value.output.find("expected key=value"), std::string::npos) << no_value.output;
  // A field that takes no teacher says so.
  const CommandResult voxel = run("map " + scan_file() + " -o " + testing::TempDir() +
                        "siren_map_cli_voxel.c3vox --field voxel_esdf_field --param bounds_min=[-6,-6,-0.5]"
                        " --param bounds_max=[6,6,3.5] --teacher voxel_esdf_field");
  EXPECT_NE(voxel.status, 0) << voxel.output;
  EXPECT_NE(voxel.output.find("takes no teacher"), std::string::npos) << voxel.output;
}

}  // namespace
