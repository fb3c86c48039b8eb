#include "sample_source.hpp"

#include <algorithm>
#include <cmath>

namespace c3to::siren {

SampleSource::SampleSource(const RaySampleOptions& rays, const TeacherSampleOptions& teacher,
                           std::size_t surface_memory, double recent_surface_fraction, std::uint64_t seed)
    : rays_(rays), teacher_(teacher), surface_memory_(surface_memory), recent_fraction_(recent_surface_fraction),
      rng_(seed + 0x9e3779b97f4a7c15ULL) {}

void SampleSource::add_scan(const Scan& scan) {
  observed_.extend(scan.sensor.position);
  for (const Vec3& p : scan.hits) {
    observed_.extend(p);
    ++surface_seen_;
    if (surface_.size() < surface_memory_) {
      surface_.push_back(p);
    } else {
      std::uniform_int_distribution<std::size_t> slot(0, surface_seen_ - 1);
      const std::size_t k = slot(rng_);
      if (k < surface_memory_) surface_[k] = p;
    }
  }
}

void SampleSource::begin_round(const std::deque<Scan>& scans) {
  round_.clear();
  round_origins_.clear();
  round_hits_.clear();
  for (const Scan& scan : scans) {
    round_.emplace_back(scan.hits);
    round_origins_.push_back(scan.sensor.position);
    if (recent_fraction_ > 0.0) round_hits_.insert(round_hits_.end(), scan.hits.begin(), scan.hits.end());
  }
}

TrainingSet SampleSource::draw(const DistanceField* teacher) {
  TrainingSet set;
  RaySampleOptions per_scan = rays_;
  per_scan.rays = std::max(1, rays_.rays / std::max(1, static_cast<int>(round_.size())));
  for (std::size_t i = 0; i < round_.size(); ++i) add_ray_samples(round_[i], round_origins_[i], per_scan, rng_, set);
  if (!teacher) return set;
  Aabb region = observed_;
  const Aabb tb = teacher->bounds();
  if (!tb.empty()) region = Aabb{region.min.cwiseMax(tb.min), region.max.cwiseMin(tb.max)};
  // The focused draws take their samples from the whole region's share.
  TeacherSampleOptions all = teacher_;
  auto focused = [&](const Aabb& where, const std::vector<Vec3>& around, int surface, int free) {
    TeacherSampleOptions focus = teacher_;
    focus.surface_samples = surface;
    focus.free_samples = free;
    add_teacher_samples(*teacher, where, around, focus, rng_, set);
    all.surface_samples -= surface;
    all.free_samples -= free;
  };
  const int in_window = static_cast<int>(std::lround(teacher_.window_free_fraction * teacher_.free_samples));
  if (in_window > 0 && !round_origins_.empty()) {
    Aabb window;
    for (const Vec3& o : round_origins_) window.extend(o);
    const Vec3 grow = Vec3::Constant(teacher_.window_half_size);
    window = Aabb{(window.min - grow).cwiseMax(region.min), (window.max + grow).cwiseMin(region.max)};
    if (!window.empty()) focused(window, {}, 0, in_window);
  }
  const int recent = static_cast<int>(std::lround(recent_fraction_ * teacher_.surface_samples));
  if (recent > 0 && !round_hits_.empty()) focused(region, round_hits_, recent, 0);
  add_teacher_samples(*teacher, region, surface_, all, rng_, set);
  return set;
}

}  // namespace c3to::siren
