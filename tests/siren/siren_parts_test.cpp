// The parts of siren_field, each on its own: parameter parsing, the sample source, the training
// worker (failures reported once, training resumes), the snapshot publisher (file, listener,
// stale marking).

#include "sample_source.hpp"
#include "siren_config.hpp"
#include "snapshot_publisher.hpp"
#include "training_worker.hpp"

#include <c3to/error.hpp>
#include <c3to/world.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <fstream>

namespace {

using namespace c3to::siren;

c3to::Params siren_params(const std::map<std::string, c3to::ParamValue>& values) {
  c3to::ParamSchema schema;
  siren_options().declare(schema);
  c3to::Params p = c3to::Params::defaults(schema, "test.yaml:3:5 field");
  for (const auto& [k, v] : values) p.set(k, v);
  return p;
}

TEST(SirenConfig, DefaultsAreThePapersNetworkAndTheFusedTrainer) {
  const SirenFieldConfig c = parse_siren_params(siren_params({}));
  EXPECT_EQ(c.hidden_layers, 4);
  EXPECT_EQ(c.hidden_width, 256);
  EXPECT_EQ(c.trainer, TrainerKind::kFused);
  EXPECT_EQ(c.training.chunk_samples, 0);
  EXPECT_FALSE(c.bounds_given());
  EXPECT_DOUBLE_EQ(c.bounds_margin, 1.0);
  EXPECT_DOUBLE_EQ(c.training.learning_rate, 1e-4);
  EXPECT_EQ(c.rays.rays, 1000);
  EXPECT_EQ(c.teacher_samples.free_samples, 12000);
}

TEST(SirenConfig, ValuesAreReadAndInvertedBoundsNameTheOrigin) {
  const SirenFieldConfig c = parse_siren_params(siren_params({{"trainer", std::string("libtorch")},
                                                              {"pass_samples", std::int64_t{2000}},
                                                              {"fused_kernel", std::string("avx2")},
                                                              {"bounds_min", std::vector<double>{-1, -2, -3}},
                                                              {"bounds_max", std::vector<double>{1, 2, 3}}}));
  EXPECT_EQ(c.trainer, TrainerKind::kLibtorch);
  EXPECT_EQ(c.training.chunk_samples, 2000);
  EXPECT_EQ(c.kernel, FusedKernel::kAvx2);
  EXPECT_TRUE(c.bounds_given());
  try {
    parse_siren_params(siren_params({{"bounds_min", std::vector<double>{1, 0, 0}},
                                     {"bounds_max", std::vector<double>{0, 1, 1}}}));
    FAIL() << "inverted bounds accepted";
  } catch (const c3to::Error& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:3:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bounds_min must be <= bounds_max"), std::string::npos) << e.what();
  }
  // A margin the schema's range would not let through (parsed from values set directly): the
  // table's check() applies the same range.
  try {
    parse_siren_params(siren_params({{"bounds_margin", 0.0}}));
    FAIL() << "a zero bounds_margin accepted";
  } catch (const c3to::Error& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:3:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'bounds_margin' must be a finite double >= 0.01, got 0"), std::string::npos) << e.what();
  }
}

Scan scan_of(std::vector<c3to::Vec3> hits, const c3to::Vec3& sensor) {
  Scan s;
  s.sensor.position = sensor;
  s.hits = std::move(hits);
  for (const auto& h : s.hits) s.cloud.points.push_back(h);
  return s;
}

TEST(SampleSource, ObservedBoxAndBoundedSurfaceMemory) {
  SampleSource source(RaySampleOptions{}, TeacherSampleOptions{}, /*surface_memory=*/50, 0.0, 1);
  std::vector<c3to::Vec3> hits;
  for (int i = 0; i < 200; ++i) hits.emplace_back(2.0 + 0.01 * i, -1.0, 0.5);
  source.add_scan(scan_of(hits, {0.0, 0.0, 1.0}));
  EXPECT_EQ(source.surface_points(), 50u);
  EXPECT_TRUE(source.observed().contains({0.0, 0.0, 1.0}));
  EXPECT_TRUE(source.observed().contains({3.99, -1.0, 0.5}));
  EXPECT_FALSE(source.observed().contains({0.0, 0.0, 1.5}));
}

// A teacher that knows the plane z = 0 exactly, everywhere in its box.
class PlaneTeacher final : public c3to::DistanceField {
 public:
  c3to::Aabb bounds() const override { return {{-5, -5, -1}, {5, 5, 3}}; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "plane"; }

 protected:
  void evaluate_batch(const c3to::Points& p, c3to::FieldSamples& out, bool) const override {
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      out.distance[i] = p(2, i);
      out.status[static_cast<std::size_t>(i)] = c3to::PointStatus::kObserved;
    }
  }
};

TEST(SampleSource, RaySamplesAndTeacherSamplesInTheObservedRegion) {
  RaySampleOptions rays;
  rays.rays = 20;
  rays.points_per_ray = 5;
  TeacherSampleOptions teacher;
  teacher.surface_samples = 100;
  teacher.free_samples = 300;
  SampleSource source(rays, teacher, 1000, 0.5, 2);
  std::vector<c3to::Vec3> hits;
  for (int i = 0; i < 40; ++i) hits.emplace_back(-2.0 + 0.1 * i, 1.0, 0.0);
  const Scan scan = scan_of(hits, {0.0, 0.0, 1.5});
  source.add_scan(scan);
  const PlaneTeacher plane;
  source.begin_round({scan});
  const TrainingSet set = source.draw(&plane);
  // 20 rays x 5 samples from the rays; 100 + 300 from the teacher (all observed).
  EXPECT_EQ(set.size(), 20 * 5 + 400);
  const c3to::Aabb region = source.observed();
  int inside_teacher_targets = 0;
  for (Eigen::Index i = set.exact_points.cols() - 300; i < set.exact_points.cols(); ++i) {
    const c3to::Vec3 p = set.exact_points.col(i).cast<double>();
    EXPECT_TRUE(region.contains(p)) << p.transpose();
    EXPECT_NEAR(set.exact_targets[i], p.z(), 1e-5);  // the teacher's value
    ++inside_teacher_targets;
  }
  EXPECT_EQ(inside_teacher_targets, 300);
  // Without a teacher only the rays.
  EXPECT_EQ(source.draw(nullptr).size(), 100);
}

// window_free_fraction draws that share of the free samples round the round's sensor positions:
// an observed box 20 m long from an earlier scan, a round whose sensor stands at its one end.
TEST(SampleSource, WindowFreeSamplesLieRoundTheRoundsSensors) {
  RaySampleOptions rays;
  rays.rays = 1;
  rays.points_per_ray = 1;
  const PlaneTeacher plane;
  const Scan far = scan_of({{20.0, 3.0, 0.0}, {20.0, -3.0, 3.0}}, {19.0, 0.0, 1.5});
  const Scan near = scan_of({{1.0, 1.0, 0.0}, {1.0, -1.0, 2.0}}, {0.0, 0.0, 1.5});
  const c3to::Aabb window{c3to::Vec3(-1.0, -1.0, 0.5), c3to::Vec3(1.0, 1.0, 2.5)};  // the sensor +- 1 m
  auto in_window = [&](double fraction) {
    TeacherSampleOptions teacher;
    teacher.surface_samples = 0;
    teacher.free_samples = 300;
    teacher.window_free_fraction = fraction;
    teacher.window_half_size = 1.0;
    SampleSource source(rays, teacher, 1000, 0.0, 3);
    source.add_scan(far);
    source.add_scan(near);
    source.begin_round({near});
    const TrainingSet set = source.draw(&plane);
    EXPECT_GE(set.exact_points.cols(), 300);
    int inside = 0;
    for (Eigen::Index i = 0; i < set.exact_points.cols(); ++i) inside += window.contains(set.exact_points.col(i).cast<double>());
    return inside;
  };
  EXPECT_GE(in_window(1.0), 300);
  const int uniform = in_window(0.0);  // 2 x 2 x 2 m of a 21 x 6 x 3 m box: about 13 of 300
  EXPECT_LT(uniform, 40);
  EXPECT_GE(in_window(0.5), 150);
}

TEST(TrainingWorker, RoundsSeeEveryScanAndAFailureIsReportedOnceWithItsCause) {
  std::atomic<int> scans_seen{0}, rounds{0};
  std::string failure_seen;  // written on the worker thread, read after wait_until_current()
  TrainingWorker worker(
      "field 'siren'",
      [&](const std::deque<Scan>& scans) {
        ++rounds;
        scans_seen += static_cast<int>(scans.size());
        if (scans.front().hits.size() == 13) throw c3to::Error("teacher exploded");
      },
      [&](const std::string& cause) { failure_seen = cause; });
  EXPECT_FALSE(worker.started());
  worker.push(scan_of({{1, 0, 0}}, {0, 0, 0}));
  worker.push(scan_of({{1, 0, 0}}, {0, 0, 0}));
  EXPECT_TRUE(worker.started());
  worker.wait_until_current();
  EXPECT_EQ(scans_seen.load(), 2);

  worker.push(scan_of(std::vector<c3to::Vec3>(13, {1, 0, 0}), {0, 0, 0}));
  try {
    worker.wait_until_current();
    FAIL() << "the failed round was not reported";
  } catch (const c3to::Error& e) {
    EXPECT_STREQ(e.what(), "field 'siren': training failed: teacher exploded");
  }
  EXPECT_EQ(failure_seen, "field 'siren': training failed: teacher exploded");
  EXPECT_NO_THROW(worker.wait_until_current());  // once, not forever
  EXPECT_NO_THROW(worker.check());
  const int before = rounds.load();
  worker.push(scan_of({{1, 0, 0}}, {0, 0, 0}));
  EXPECT_NO_THROW(worker.wait_until_current());
  EXPECT_EQ(rounds.load(), before + 1);  // training goes on
}

SnapshotContent small_content(std::uint64_t revision) {
  SnapshotContent c;
  SirenWeights w = init_siren(1, 16, 30.0f, 30.0f, revision);
  c.siren = std::make_shared<const FusedSiren>(std::move(w), FusedKernel::kPortable);
  c.bounds = c3to::Aabb{{-1, -1, -1}, {1, 1, 1}};
  c.observed = c.bounds;
  c.revision = revision;
  return c;
}

// A teacher that has observed only the half x < 0 of its box.
class HalfSeenTeacher final : public c3to::DistanceField {
 public:
  c3to::Aabb bounds() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "half seen"; }

 protected:
  void evaluate_batch(const c3to::Points& p, c3to::FieldSamples& out, bool) const override {
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      out.distance[i] = 1.0;
      out.status[static_cast<std::size_t>(i)] = p(0, i) < 0.0 ? c3to::PointStatus::kObserved : c3to::PointStatus::kUnknown;
    }
  }
};

// teacher_observed_cell: inside the observed box, the cells the teacher has not observed are
// unknown and read what unknown_space says; without cells the whole box is observed.
TEST(ObservedCells, TheTeachersUnobservedCellsOfTheBoxAreUnknown) {
  EXPECT_DOUBLE_EQ(parse_siren_params(siren_params({})).teacher_observed_cell, 0.0);
  const HalfSeenTeacher teacher;
  SnapshotContent content = small_content(1);
  content.unknown_space = UnknownSpace::kFixed;
  content.unknown_distance = -0.5;
  const SirenSnapshot whole_box(content);
  content.observed_cells = ObservedCells::of_teacher(teacher, content.observed, 0.25);
  EXPECT_EQ(content.observed_cells->size(), 8 * 8 * 8);
  EXPECT_EQ(content.observed_cells->observed_count(), 4 * 8 * 8);
  const SirenSnapshot cells(content);
  c3to::Points p(3, 3);
  p.col(0) = c3to::Vec3(-0.6, 0.2, 0.3);  // a cell the teacher observed
  p.col(1) = c3to::Vec3(0.6, 0.2, 0.3);   // inside the box, in a cell it did not
  p.col(2) = c3to::Vec3(1.5, 0.2, 0.3);   // outside bounds
  c3to::FieldSamples a, b;
  whole_box.evaluate(p, a, false);
  cells.evaluate(p, b, false);
  EXPECT_EQ(a.status[1], c3to::PointStatus::kObserved);
  EXPECT_EQ(b.status[0], c3to::PointStatus::kObserved);
  EXPECT_DOUBLE_EQ(b.distance[0], a.distance[0]);
  EXPECT_EQ(b.status[1], c3to::PointStatus::kUnknown);
  EXPECT_DOUBLE_EQ(b.distance[1], -0.5);
  EXPECT_EQ(b.status[2], c3to::PointStatus::kOutside);
  EXPECT_NE(cells.describe().find("256 of 512 cells of the observed box observed by the teacher"), std::string::npos)
      << cells.describe();
  EXPECT_TRUE(content.observed_cells->observed(c3to::Vec3(-1.0, -1.0, -1.0)));  // the box's corners belong to it
  EXPECT_FALSE(content.observed_cells->observed(c3to::Vec3(1.0, 1.0, 1.0)));   // (x >= 0: not seen)
  EXPECT_TRUE(content.observed_cells->observed(c3to::Vec3(-0.1, 1.0, 1.0)));
  EXPECT_FALSE(content.observed_cells->observed(c3to::Vec3(-0.1, 1.01, 1.0)));
  EXPECT_THROW(ObservedCells::of_teacher(teacher, content.observed, 1e-4), c3to::Error);  // 8e12 cells
}

TEST(SnapshotPublisher, PublishWritesTheFileThenNotifiesAndStaleKeepsTheNetwork) {
  const std::string file = testing::TempDir() + "siren_publisher_test.pt";
  std::remove(file.c_str());
  SnapshotPublisher publisher(file);
  EXPECT_EQ(publisher.current(), nullptr);
  std::vector<std::uint64_t> notices;
  publisher.set_listener([&](const c3to::SnapshotNotice& n) {
    EXPECT_TRUE(std::ifstream(n.file).good());
    notices.push_back(n.revision);
  });
  publisher.publish_initial(small_content(1));
  EXPECT_TRUE(notices.empty());
  EXPECT_FALSE(std::ifstream(file).good());
  publisher.publish(small_content(2));
  ASSERT_EQ(notices, std::vector<std::uint64_t>{2});
  EXPECT_TRUE(std::ifstream(file).good());

  c3to::Points p(3, 5);
  p.setRandom();
  c3to::FieldSamples fresh, stale;
  const auto before = publisher.current();
  before->evaluate(p, fresh, true);
  publisher.mark_stale("field 'siren': training failed: out of memory");
  const auto after = publisher.current();
  EXPECT_NE(after, before);
  EXPECT_EQ(after->revision(), 2u);
  after->evaluate(p, stale, true);
  EXPECT_EQ((fresh.distance - stale.distance).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NE(after->describe().find("STALE (field 'siren': training failed: out of memory)"), std::string::npos)
      << after->describe();
  EXPECT_EQ(before->describe().find("STALE"), std::string::npos);
  EXPECT_EQ(notices.size(), 1u);
  std::remove(file.c_str());
}

}  // namespace
