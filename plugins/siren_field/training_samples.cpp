#include "training_samples.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace c3to::siren {

namespace {

struct CloudAdaptor {
  const std::vector<Vec3>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<Eigen::Index>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>, CloudAdaptor, 3,
                                                   std::size_t>;

// Appends columns to a 3 x N / N pair of growing buffers.
struct Appender {
  std::vector<float> points, values;
  void add(const Vec3& p, double value) {
    points.insert(points.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
    values.push_back(static_cast<float>(value));
  }
  void append_to(Eigen::Matrix3Xf& m, Eigen::VectorXf& v) const {
    const Eigen::Index old = m.cols(), extra = static_cast<Eigen::Index>(values.size());
    m.conservativeResize(3, old + extra);
    v.conservativeResize(old + extra);
    m.rightCols(extra) = Eigen::Map<const Eigen::Matrix3Xf>(points.data(), 3, extra);
    v.tail(extra) = Eigen::Map<const Eigen::VectorXf>(values.data(), extra);
  }
};

}  // namespace

struct ScanPoints::Impl {
  std::vector<Vec3> hits;
  CloudAdaptor adaptor{hits};
  std::unique_ptr<KdTree> tree;
};

ScanPoints::ScanPoints(std::vector<Vec3> hits) : impl_(std::make_unique<Impl>()) {
  impl_->hits = std::move(hits);
  if (!impl_->hits.empty()) {
    impl_->tree = std::make_unique<KdTree>(3, impl_->adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  }
}
ScanPoints::~ScanPoints() = default;
ScanPoints::ScanPoints(ScanPoints&&) noexcept = default;
const std::vector<Vec3>& ScanPoints::hits() const { return impl_->hits; }

double ScanPoints::nearest_distance(const Vec3& p) const {
  std::size_t nearest = 0;
  double squared = 0.0;
  impl_->tree->knnSearch(p.data(), 1, &nearest, &squared);
  return std::sqrt(squared);
}

void add_ray_samples(const ScanPoints& scan, const Vec3& origin, const RaySampleOptions& options, std::mt19937_64& rng,
                     TrainingSet& set) {
  const std::vector<Vec3>& hits = scan.hits();
  if (hits.empty()) return;
  std::vector<std::size_t> chosen(hits.size());
  std::iota(chosen.begin(), chosen.end(), std::size_t{0});
  const auto rays = std::min(chosen.size(), static_cast<std::size_t>(options.rays));
  // Partial Fisher-Yates: the first `rays` entries are a uniform choice without repetition.
  for (std::size_t i = 0; i < rays; ++i) {
    std::uniform_int_distribution<std::size_t> pick(i, chosen.size() - 1);
    std::swap(chosen[i], chosen[pick(rng)]);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Appender exact, bound;
  for (std::size_t r = 0; r < rays; ++r) {
    const Vec3& hit = hits[chosen[r]];
    const Vec3 ray = hit - origin;
    const double depth = ray.norm();
    if (depth < 1e-6) continue;
    const Vec3 direction = ray / depth;
    const double length = depth + options.extension;
    for (int j = 0; j < options.points_per_ray; ++j) {
      const double t = length * (j + unit(rng)) / options.points_per_ray;
      const Vec3 p = origin + t * direction;
      const double distance = scan.nearest_distance(p);
      if (t > depth) {
        exact.add(p, -std::min(distance, t - depth));
      } else if (distance <= options.truncation) {
        exact.add(p, distance);
      } else {
        bound.add(p, distance);
      }
    }
  }
  exact.append_to(set.exact_points, set.exact_targets);
  bound.append_to(set.bound_points, set.bounds);
}

void add_teacher_samples(const DistanceField& teacher, const Aabb& region, const std::vector<Vec3>& surface,
                         const TeacherSampleOptions& options, std::mt19937_64& rng, TrainingSet& set) {
  if (region.empty()) return;
  const int n_surface = surface.empty() ? 0 : options.surface_samples;
  Points candidates(3, n_surface + options.free_samples);
  std::normal_distribution<double> jitter(0.0, options.surface_noise);
  for (int i = 0; i < n_surface; ++i) {
    std::uniform_int_distribution<std::size_t> pick(0, surface.size() - 1);
    candidates.col(i) = surface[pick(rng)] + Vec3(jitter(rng), jitter(rng), jitter(rng));
  }
  for (int i = 0; i < options.free_samples; ++i) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) {
      std::uniform_real_distribution<double> axis(region.min[a], region.max[a]);
      p[a] = axis(rng);
    }
    candidates.col(n_surface + i) = p;
  }
  FieldSamples truth;
  teacher.evaluate(candidates, truth, false);
  Appender exact;
  for (Eigen::Index i = 0; i < candidates.cols(); ++i) {
    if (truth.status[static_cast<std::size_t>(i)] == PointStatus::kObserved && std::isfinite(truth.distance[i])) {
      exact.add(candidates.col(i), truth.distance[i]);
    }
  }
  exact.append_to(set.exact_points, set.exact_targets);
}

}  // namespace c3to::siren
