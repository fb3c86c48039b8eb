// Online training from simulated scans of an analytic world with the analytic field as the
// teacher: the error falls, training is deterministic, snapshots are handed over safely.

#include "siren_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

namespace {

using siren_test::kBoundsMax;
using siren_test::kBoundsMin;
using siren_test::kWorldYaml;
using siren_test::make_field;
using siren_test::vec;

// Small and quick: the test checks behaviour, the benchmark measures the 4 x 256 network.
std::map<std::string, c3to::ParamValue> small_training(std::int64_t seed = 3) {
  return {{"hidden_layers", std::int64_t{2}}, {"hidden_width", std::int64_t{32}}, {"omega0_first", 15.0},
          {"omega0", 15.0},                   {"seed", seed},                     {"bounds_min", vec(kBoundsMin)},
          {"bounds_max", vec(kBoundsMax)},    {"rays", std::int64_t{300}},         {"points_per_ray", std::int64_t{10}},
          {"surface_samples", std::int64_t{600}}, {"free_samples", std::int64_t{1400}},
          {"learning_rate", 3e-3},            {"epochs_initial", std::int64_t{40}}, {"epochs", std::int64_t{20}}};
}

std::shared_ptr<c3to::FieldSource> analytic_teacher() {
  return make_field("analytic_field", {{"world", std::string(kWorldYaml)}, {"bounds_min", vec(kBoundsMin)},
                                       {"bounds_max", vec(kBoundsMax)}});
}

const c3to::World& world() {
  static const c3to::World w = c3to::parse_world(kWorldYaml, "test world");
  return w;
}

std::vector<c3to::Vec3> sensor_path() {
  return {{0.0, 0.0, 1.5}, {1.0, -2.5, 1.5}, {-1.0, 0.5, 1.8}, {0.5, 3.5, 1.4}, {-3.5, 0.0, 1.5}, {3.5, -3.0, 2.0}};
}

// Points within 2 m of a surface, inside the region the sensors saw.
c3to::Points evaluation_points() {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> x(-4.5, 4.5), y(-4.5, 4.5), z(0.05, 3.0);
  c3to::Points p(3, 400);
  int n = 0;
  while (n < p.cols()) {
    const c3to::Vec3 q(x(rng), y(rng), z(rng));
    if (world().distance(q) < 2.0) p.col(n++) = q;
  }
  return p;
}

double mean_absolute_error(const c3to::DistanceField& field, const c3to::Points& points) {
  c3to::FieldSamples s;
  field.evaluate(points, s, false);
  double sum = 0.0;
  for (int i = 0; i < points.cols(); ++i) sum += std::abs(s.distance[i] - world().distance(points.col(i)));
  return sum / static_cast<double>(points.cols());
}

void train_lock_step(c3to::FieldSource& field, std::size_t scans = 6) {
  for (const c3to::Vec3& origin : sensor_path()) {
    if (scans-- == 0) break;
    c3to::Pose pose;
    pose.position = origin;
    field.map_updater()->integrate(siren_test::scan(world(), origin, 48, 12), pose);
    field.map_updater()->wait_until_current();
  }
}

TEST(SirenTraining, ErrorFallsOnAnAnalyticWorld) {
  auto field = make_field("siren_field", small_training());
  field->set_teacher(analytic_teacher());
  const c3to::Points points = evaluation_points();
  const double before = mean_absolute_error(*field->snapshot(), points);
  train_lock_step(*field);
  const c3to::FieldPtr trained = field->snapshot();
  const double after = mean_absolute_error(*trained, points);
  std::printf("MAE within 2 m of surfaces: %.3f m untrained, %.3f m after %zu scans\n", before, after,
              sensor_path().size());
  // Measured (fused trainer, scans by c3to::Lidar): 0.99 m -> 0.051 m.
  EXPECT_LT(after, 0.15 * before);
  EXPECT_LT(after, 0.10);
  EXPECT_EQ(trained->revision(), 1 + sensor_path().size());
  c3to::FieldSamples s;
  field->snapshot()->evaluate(points, s, false);
  EXPECT_EQ(s.status[0], c3to::PointStatus::kObserved);
}

// A coarse voxel teacher over the test box; free-space carving from every ray passing a voxel
// (the scans are sparse).
std::map<std::string, c3to::ParamValue> voxel_teacher() {
  return {{"voxel_size", 0.2},
          {"max_range", 20.0},
          {"free_ray_radius_voxels", 1.0},
          {"bounds_min", vec(kBoundsMin)},
          {"bounds_max", vec(kBoundsMax)}};
}

// The paper's and HIO-SDF's design: a voxel ESDF, fed the same scans, teaches the network
// (pipeline `field: {plugin: siren_field, teacher: {plugin: voxel_esdf_field}}`). Coarse voxels;
// free-space carving from every ray passing a voxel (the scans are sparse). The error is measured
// where a twin of the teacher, built from the same scans, has observed space: elsewhere (the sky
// of this open world) no teacher knows anything.
TEST(SirenTraining, VoxelTeacherReducesTheError) {
  const std::map<std::string, c3to::ParamValue> voxel = voxel_teacher();
  const auto field = siren_test::make_field_with_teacher(siren_test::component("siren_field", small_training()),
                                                         siren_test::component("voxel_esdf_field", voxel));
  const auto twin = make_field("voxel_esdf_field", voxel);
  train_lock_step(*twin);
  const c3to::Points candidates = evaluation_points();
  c3to::FieldSamples s;
  twin->snapshot()->evaluate(candidates, s, false);
  c3to::Points points(3, candidates.cols());
  int n = 0;
  for (int i = 0; i < candidates.cols(); ++i)
    if (s.status[i] == c3to::PointStatus::kObserved) points.col(n++) = candidates.col(i);
  points.conservativeResize(3, n);
  ASSERT_GT(n, 50);

  const double before = mean_absolute_error(*field->snapshot(), points);
  train_lock_step(*field);
  const double after = mean_absolute_error(*field->snapshot(), points);
  std::printf("voxel teacher: MAE at %d observed points within 2 m of surfaces: teacher %.3f m; network %.3f m "
              "untrained, %.3f m after %zu scans\n",
              n, mean_absolute_error(*twin->snapshot(), points), before, after, sensor_path().size());
  // Measured: 0.86 m -> 0.091 m (the 20 cm teacher itself: 0.040 m).
  EXPECT_LT(after, 0.15 * before);
  EXPECT_LT(after, 0.13);
}

// The box of every scan's hits (within the field's max_range, 100 m) and its sensor position.
c3to::Aabb scan_box(const c3to::PointCloud& cloud, const c3to::Vec3& origin) {
  c3to::Aabb box;
  box.extend(origin);
  for (const c3to::Vec3& p : cloud.points)
    if ((p - origin).norm() <= 100.0) box.extend(p);
  return box;
}

// Without bounds_min / bounds_max on the network or its voxel teacher (the flight pipeline): no
// box before the first round, then the observed box grown by bounds_margin, growing as later
// scans pass its faces; training goes on through the growths and learns the world about as well
// as the network given the test box (the teacher without bounds draws its samples over all the
// observed space, farther than the test box, so both are coarser than VoxelTeacherReducesTheError).
TEST(SirenTraining, WithoutBoundsTheBoxFollowsTheObservedSpaceAndTrains) {
  std::map<std::string, c3to::ParamValue> network = small_training();
  network.erase("bounds_min");
  network.erase("bounds_max");
  std::map<std::string, c3to::ParamValue> voxel = voxel_teacher();
  voxel.erase("bounds_min");
  voxel.erase("bounds_max");
  const auto field = siren_test::make_field_with_teacher(siren_test::component("siren_field", network),
                                                         siren_test::component("voxel_esdf_field", voxel));
  // The same network and teacher, the network given the test box.
  const auto boxed = siren_test::make_field_with_teacher(siren_test::component("siren_field", small_training()),
                                                         siren_test::component("voxel_esdf_field", voxel));
  const auto teacher = make_field("voxel_esdf_field", voxel);  // a twin of field's teacher
  EXPECT_TRUE(field->snapshot()->bounds().empty());
  EXPECT_NE(field->snapshot()->describe().find("no bounds yet"), std::string::npos) << field->snapshot()->describe();
  c3to::FieldSamples s;
  field->snapshot()->evaluate(c3to::Points(c3to::Vec3(0.0, 0.0, 1.0)), s, false);
  EXPECT_EQ(s.status[0], c3to::PointStatus::kOutside);

  c3to::Aabb observed, previous;
  int growths = 0;
  for (const c3to::Vec3& origin : sensor_path()) {
    c3to::Pose pose;
    pose.position = origin;
    const c3to::PointCloud cloud = siren_test::scan(world(), origin, 48, 12);
    const c3to::Aabb seen = scan_box(cloud, origin);
    observed.extend(seen.min);
    observed.extend(seen.max);
    for (auto* f : {field.get(), boxed.get(), teacher.get()}) {
      f->map_updater()->integrate(cloud, pose);
      f->map_updater()->wait_until_current();
    }
    // The teacher without bounds grows by itself: its box holds every hit it integrated (20 m).
    const c3to::Aabb teacher_box = teacher->snapshot()->bounds();
    for (const c3to::Vec3& p : cloud.points) {
      if ((p - origin).norm() <= 20.0) {
        ASSERT_TRUE(teacher_box.contains(p)) << p.transpose();
      }
    }
    const c3to::Aabb box = field->snapshot()->bounds();
    if (previous.empty()) {
      // The first round: the observed box grown by the default margin of 1 m.
      EXPECT_TRUE(box.min.isApprox(observed.min - c3to::Vec3::Constant(1.0), 1e-9)) << box.min.transpose();
      EXPECT_TRUE(box.max.isApprox(observed.max + c3to::Vec3::Constant(1.0), 1e-9)) << box.max.transpose();
    } else {
      EXPECT_TRUE(box.contains(previous.min) && box.contains(previous.max)) << "the box shrank";
      if (box.min != previous.min || box.max != previous.max) ++growths;
    }
    EXPECT_TRUE(box.contains(observed.min) && box.contains(observed.max));
    previous = box;
  }
  EXPECT_GE(growths, 1);
  EXPECT_LT(growths, static_cast<int>(sensor_path().size()) - 1) << "grew on every scan";
  const std::string described = field->snapshot()->describe();
  EXPECT_NE(described.find("grown " + std::to_string(growths) + " times"), std::string::npos) << described;

  // Measured where the teacher observed space (as VoxelTeacherReducesTheError).
  const c3to::Points candidates = evaluation_points();
  teacher->snapshot()->evaluate(candidates, s, false);
  c3to::Points points(3, candidates.cols());
  int n = 0;
  for (int i = 0; i < candidates.cols(); ++i)
    if (s.status[static_cast<std::size_t>(i)] == c3to::PointStatus::kObserved) points.col(n++) = candidates.col(i);
  points.conservativeResize(3, n);
  ASSERT_GT(n, 50);
  field->snapshot()->evaluate(points, s, false);
  int inside = 0;
  for (int i = 0; i < points.cols(); ++i) inside += s.status[static_cast<std::size_t>(i)] == c3to::PointStatus::kObserved;
  const double untrained = mean_absolute_error(*make_field("siren_field", network)->snapshot(), points);
  const double grown = mean_absolute_error(*field->snapshot(), points), fixed = mean_absolute_error(*boxed->snapshot(), points);
  std::printf("without bounds: box [%s] .. [%s] after %d growths, MAE within 2 m of surfaces %.3f m (given the test "
              "box: %.3f m; untrained %.3f m)\n",
              [&] { std::ostringstream o; o << previous.min.transpose(); return o.str(); }().c_str(),
              [&] { std::ostringstream o; o << previous.max.transpose(); return o.str(); }().c_str(), growths, grown,
              fixed, untrained);
  EXPECT_EQ(inside, points.cols());
  // Measured: 0.896 m untrained -> 0.179 m (the network given the test box: 0.147 m).
  EXPECT_LT(grown, 0.25 * untrained);
  EXPECT_LT(grown, 1.5 * fixed);
}

// teacher_observed_cell: the same network (same seeds, same scans) with and without the cells;
// with them, points of the observed box that the teacher never observed read unknown.
TEST(SirenTraining, TeacherObservedCellsMarkWhatNoScanReachedAsUnknown) {
  const std::map<std::string, c3to::ParamValue> voxel = voxel_teacher();
  auto with_cells = small_training();
  with_cells["teacher_observed_cell"] = 0.1;
  const auto box_only = siren_test::make_field_with_teacher(siren_test::component("siren_field", small_training()),
                                                            siren_test::component("voxel_esdf_field", voxel));
  const auto cells = siren_test::make_field_with_teacher(siren_test::component("siren_field", with_cells),
                                                         siren_test::component("voxel_esdf_field", voxel));
  const auto twin = make_field("voxel_esdf_field", voxel);
  for (auto* f : {box_only.get(), cells.get(), twin.get()}) train_lock_step(*f, 2);
  const c3to::Points points = evaluation_points();
  c3to::FieldSamples a, b, t;
  box_only->snapshot()->evaluate(points, a, false);
  cells->snapshot()->evaluate(points, b, false);
  twin->snapshot()->evaluate(points, t, false);
  int unknown_in_box = 0, observed = 0, observed_by_teacher = 0;
  for (int i = 0; i < points.cols(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (b.status[k] == c3to::PointStatus::kObserved) {
      EXPECT_EQ(a.status[k], c3to::PointStatus::kObserved);
      EXPECT_EQ(a.distance[i], b.distance[i]) << "the same network";
      ++observed;
      observed_by_teacher += t.status[k] == c3to::PointStatus::kObserved;
    } else if (a.status[k] == c3to::PointStatus::kObserved) {
      ++unknown_in_box;
    }
  }
  std::printf("teacher cells: %d of %lld points observed (%d of them by the teacher), %d in the box but unknown\n",
              observed, static_cast<long long>(points.cols()), observed_by_teacher, unknown_in_box);
  EXPECT_GT(observed, 0);
  EXPECT_GT(unknown_in_box, 0);
  // A cell's centre stands for the whole cell (half a voxel), and near the teacher's frontier its
  // status at a point depends on the voxels around it: measured 38 of 43 agree.
  EXPECT_GT(observed_by_teacher, 0.8 * observed);
  EXPECT_GT(unknown_in_box, 5 * observed) << "two sparse scans: most of the box of the hits was never observed";
  EXPECT_NE(cells->snapshot()->describe().find("cells of the observed box observed by the teacher"), std::string::npos);
}

TEST(SirenTraining, SameSeedSameNetwork) {
  auto a = make_field("siren_field", small_training(5));
  auto b = make_field("siren_field", small_training(5));
  auto c = make_field("siren_field", small_training(6));
  for (auto* f : {a.get(), b.get(), c.get()}) {
    f->set_teacher(analytic_teacher());
    train_lock_step(*f, 2);
  }
  const c3to::Points points = evaluation_points();
  c3to::FieldSamples sa, sb, sc;
  a->snapshot()->evaluate(points, sa, false);
  b->snapshot()->evaluate(points, sb, false);
  c->snapshot()->evaluate(points, sc, false);
  EXPECT_EQ((sa.distance - sb.distance).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT((sa.distance - sc.distance).cwiseAbs().maxCoeff(), 1e-4);
}

// Mean cosine between the field's gradient and the true surface normal.
double normal_agreement(const c3to::DistanceField& field, const c3to::Points& points) {
  c3to::FieldSamples s;
  field.evaluate(points, s, true);
  double sum = 0.0;
  for (int i = 0; i < points.cols(); ++i) {
    c3to::Vec3 normal;
    world().distance(points.col(i), &normal);
    sum += s.gradient.col(i).normalized().dot(normal);
  }
  return sum / static_cast<double>(points.cols());
}

TEST(SirenTraining, LocalSamplesAloneTrainWithoutTeacher) {
  auto params = small_training();
  params["free_space_weight"] = 1.0;
  auto field = make_field("siren_field", params);
  // Rays alone teach the band within the truncation around the surface.
  const c3to::Points points = evaluation_points();
  c3to::Points near(3, points.cols());
  int n = 0;
  for (int i = 0; i < points.cols(); ++i)
    if (std::abs(world().distance(points.col(i))) < 0.15) near.col(n++) = points.col(i);
  near.conservativeResize(3, n);
  ASSERT_GT(n, 10);
  const double before = normal_agreement(*field->snapshot(), near);
  train_lock_step(*field);
  const double after = normal_agreement(*field->snapshot(), near);
  std::printf("near-surface mean cos(gradient, normal) from rays only: %.3f -> %.3f\n", before, after);
  // Measured: 0.11 -> 0.67.
  EXPECT_LT(before, 0.3);
  EXPECT_GT(after, 0.6);
  EXPECT_GT(after, before + 0.4);
}

class SnapshotHandOver : public ::testing::TestWithParam<std::string> {};

TEST_P(SnapshotHandOver, WhileQueryingAndTraining) {
  const std::string file = testing::TempDir() + "siren_snapshot_" + GetParam() + ".pt";
  auto params = small_training();
  params["snapshot_file"] = file;
  params["evaluator"] = GetParam();
  auto field = make_field("siren_field", params);
  field->set_teacher(analytic_teacher());
  std::mutex notices_mutex;
  std::vector<std::uint64_t> notified;
  c3to::FieldPtr last_notified;
  field->map_updater()->set_snapshot_listener([&](const c3to::SnapshotNotice& notice) {
    std::lock_guard<std::mutex> lock(notices_mutex);
    EXPECT_EQ(notice.file, file);
    EXPECT_TRUE(std::ifstream(notice.file).good());
    notified.push_back(notice.revision);
    last_notified = notice.field;
  });

  std::atomic<bool> done{false};
  std::atomic<int> failures{0}, queries{0};
  auto query = [&](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::uint64_t last_revision = 0;
    while (!done.load()) {
      const c3to::FieldPtr f = field->snapshot();
      if (!f || f->revision() < last_revision) ++failures;
      last_revision = f->revision();
      c3to::Points p(3, 64);
      for (int i = 0; i < p.cols(); ++i) p.col(i) = c3to::Vec3(u(rng), u(rng), 1.0 + 0.2 * u(rng));
      c3to::FieldSamples s;
      f->evaluate(p, s, true);
      if (!s.distance.allFinite() || !s.gradient.allFinite()) ++failures;
      ++queries;
    }
  };
  std::thread q1(query, 1), q2(query, 2);
  struct Joiner {  // joins the query threads even when an assertion throws
    std::atomic<bool>& done;
    std::thread &a, &b;
    ~Joiner() {
      done = true;
      if (a.joinable()) a.join();
      if (b.joinable()) b.join();
    }
  } joiner{done, q1, q2};
  // Scans arrive without waiting: the trainer takes whatever is pending per round.
  for (const c3to::Vec3& origin : sensor_path()) {
    c3to::Pose pose;
    pose.position = origin;
    const auto report = field->map_updater()->integrate(siren_test::scan(world(), origin, 48, 12), pose);
    EXPECT_GT(report.points_used, 100u);
  }
  field->map_updater()->wait_until_current();
  done = true;
  q1.join();
  q2.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_GT(queries.load(), 0);
  const c3to::FieldPtr final_snapshot = field->snapshot();
  EXPECT_GE(final_snapshot->revision(), 2u);
  std::lock_guard<std::mutex> lock(notices_mutex);
  ASSERT_FALSE(notified.empty());
  EXPECT_TRUE(std::is_sorted(notified.begin(), notified.end()));
  EXPECT_EQ(notified.back(), final_snapshot->revision());
  // The file written for the last notice holds that snapshot.
  auto reloaded = make_field("siren_field", {{"model", file}});
  const c3to::Points points = evaluation_points();
  c3to::FieldSamples a, b;
  last_notified->evaluate(points, a, false);
  reloaded->snapshot()->evaluate(points, b, false);
  // The reload takes the fused path; the autograd snapshot differs by float32 rounding only.
  EXPECT_LT((a.distance - b.distance).cwiseAbs().maxCoeff(), 1e-5);
  std::remove(file.c_str());
}

INSTANTIATE_TEST_SUITE_P(Evaluators, SnapshotHandOver, ::testing::Values("fused", "autograd"));

// A teacher whose first integrate() fails (a full disk, a driver error): the round fails.
class FlakyTeacher final : public c3to::FieldSource, public c3to::MapUpdater {
 public:
  FlakyTeacher() : inner_(analytic_teacher()) {}
  c3to::FieldPtr snapshot() const override { return inner_->snapshot(); }
  c3to::MapUpdater* map_updater() override { return this; }
  c3to::IntegrationReport integrate(const c3to::PointCloud&, const c3to::Pose&) override {
    if (calls_++ == 0) throw c3to::Error("teacher: disk full");
    return {};
  }

 private:
  std::shared_ptr<c3to::FieldSource> inner_;
  int calls_ = 0;  // only the training thread calls integrate()
};

TEST(SirenTraining, AFailedRoundIsReportedOnceAndTheLastGoodSnapshotServesMarkedStale) {
  auto field = make_field("siren_field", small_training());
  field->set_teacher(std::make_shared<FlakyTeacher>());
  const c3to::FieldPtr untrained = field->snapshot();
  c3to::Pose pose;
  pose.position = sensor_path()[0];
  // The failure is reported by whichever call comes first after it: this integrate() when the
  // round already failed (a fast training thread), else wait_until_current().
  int reports = 0;
  for (int call = 0; call < 2; ++call) {
    try {
      if (call == 0) {
        field->map_updater()->integrate(siren_test::scan(world(), pose.position, 48, 12), pose);
      } else {
        field->map_updater()->wait_until_current();
      }
    } catch (const c3to::Error& e) {
      ++reports;
      EXPECT_NE(std::string(e.what()).find("training failed: teacher: disk full"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(reports, 1) << "the failed round must be reported exactly once";
  const c3to::FieldPtr stale = field->snapshot();
  EXPECT_EQ(stale->revision(), untrained->revision());
  EXPECT_NE(stale->describe().find("STALE"), std::string::npos) << stale->describe();
  EXPECT_NE(stale->describe().find("disk full"), std::string::npos) << stale->describe();
  const c3to::Points points = evaluation_points();
  c3to::FieldSamples a, b;
  untrained->evaluate(points, a, true);
  stale->evaluate(points, b, true);
  EXPECT_EQ((a.distance - b.distance).cwiseAbs().maxCoeff(), 0.0);  // the same network serves
  EXPECT_NO_THROW(field->map_updater()->wait_until_current());       // reported once, not forever

  // The next scan trains again (the teacher works now) and the snapshot is fresh.
  pose.position = sensor_path()[1];
  EXPECT_NO_THROW(field->map_updater()->integrate(siren_test::scan(world(), pose.position, 48, 12), pose));
  EXPECT_NO_THROW(field->map_updater()->wait_until_current());
  const c3to::FieldPtr fresh = field->snapshot();
  EXPECT_EQ(fresh->revision(), untrained->revision() + 1);
  EXPECT_EQ(fresh->describe().find("STALE"), std::string::npos) << fresh->describe();
  EXPECT_LT(mean_absolute_error(*fresh, points), mean_absolute_error(*untrained, points));
}

TEST(SirenTraining, BadInputToIntegrate) {
  auto field = make_field("siren_field", small_training());
  c3to::Pose bad;
  bad.orientation = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);
  c3to::PointCloud cloud;
  cloud.points = {{1.0, 0.0, 0.0}, {std::nan(""), 0.0, 0.0}, {500.0, 0.0, 0.0}};
  EXPECT_THROW(field->map_updater()->integrate(cloud, bad), c3to::Error);
  const auto report = field->map_updater()->integrate(cloud, c3to::Pose{});
  EXPECT_EQ(report.points_used, 1u);
  EXPECT_EQ(report.points_rejected_non_finite, 1u);
  EXPECT_EQ(report.points_rejected_too_far, 1u);
  field->map_updater()->wait_until_current();
  EXPECT_THROW(field->set_teacher(nullptr), c3to::Error);
}

}  // namespace
