#pragma once
// Forwards to a field and counts every batched query, so that a plan reports all of them (goal
// selection, stages, validation) in one place (PlanResult::field).

#include "c3to/planner.hpp"
#include "c3to/timing.hpp"

#include <chrono>

namespace c3to::planner {

class CountingField final : public DistanceField {
 public:
  CountingField(const DistanceField& inner, FieldQueryStats& stats) : inner_(inner), stats_(stats) {}
  Aabb bounds() const override { return inner_.bounds(); }
  std::uint64_t revision() const override { return inner_.revision(); }
  std::string describe() const override { return inner_.describe(); }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    const auto begin = std::chrono::steady_clock::now();
    inner_.evaluate(points, out, with_gradients);
    stats_.time_ms += ms_since(begin);
    ++stats_.calls;
    stats_.points += points.cols();
  }

 private:
  const DistanceField& inner_;
  FieldQueryStats& stats_;
};

}  // namespace c3to::planner
