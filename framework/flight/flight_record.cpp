#include "c3to/flight_record.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c3to::flight {

FlightRecord::FlightRecord(FlightResult& result) : result_(result) {
  result_.min_clearance_m = std::numeric_limits<double>::infinity();
}

void FlightRecord::add(const FlightSample& sample) {
  FlightResult& r = result_;
  if (sample.field_status != PointStatus::kObserved) ++unknown_samples_;
  clearance_sum_ += sample.clearance_m;
  r.min_clearance_m = std::min(r.min_clearance_m, sample.clearance_m);
  const double speed = sample.state.velocity.norm();
  const double acceleration = sample.state.acceleration.norm();
  r.max_velocity = std::max(r.max_velocity, speed);
  r.max_acceleration = std::max(r.max_acceleration, acceleration);
  if (speed > r.v_max * (1.0 + 1e-6) || acceleration > r.a_max * (1.0 + 1e-6)) ++r.dynamic_limit_violations;
  r.time_s = sample.t;
  r.samples.push_back(sample);
}

FlightSample observe(double t, const VehicleState& state, const GroundTruth* truth, const DistanceField* field) {
  FlightSample sample;
  sample.t = t;
  sample.state = state;
  sample.field_status = PointStatus::kUnknown;
  double read = 0.0;
  if (field) {
    FieldSamples at;
    field->evaluate(Points(state.position), at, false);
    sample.field_status = at.status[0];
    read = at.distance[0];
  }
  sample.clearance_m = truth ? truth->distance(state.position) : read;
  return sample;
}

void FlightRecord::add_plan(FlightPlan plan, const GroundTruth* truth, const DistanceField* field) {
  FlightResult& r = result_;
  const PlanResult& pr = plan.result;
  ++r.plans;
  if (!pr.success) ++r.plans_failed;
  loop_ms.push_back(pr.loop_time_ms);
  snapshot_age_s.push_back(plan.snapshot_age_s);
  r.teacher_vetoes += plan.guard_vetoes;
  r.teacher_passes += plan.guard_passes;
  if (plan.stuck) ++r.stuck_plans;
  if (plan.nearer_goal_attempts > 0 && pr.success) ++r.nearer_goal_plans;
  if (plan.global_replan) ++r.stuck_global_replans;
  if (plan.brought_forward) ++r.plans_brought_forward;
  r.max_velocity_jump = std::max(r.max_velocity_jump, plan.velocity_jump);
  r.max_acceleration_jump = std::max(r.max_acceleration_jump, plan.acceleration_jump);
  r.max_velocity_jump_relative = std::max(r.max_velocity_jump_relative, plan.velocity_jump_relative);
  r.max_acceleration_jump_relative = std::max(r.max_acceleration_jump_relative, plan.acceleration_jump_relative);
  if ((pr.duration_s > 0.0 || pr.success) && (truth || field)) {
    plan.samples = pr.sample(41);
    Points at(3, static_cast<Eigen::Index>(plan.samples.size()));
    std::vector<double> clearance(plan.samples.size());
    double worst = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < plan.samples.size(); ++i) {
      const Vec3& p = plan.samples[i].position;
      clearance[i] = truth ? truth->distance(p) : field->distance(p);
      worst = std::min(worst, clearance[i]);
      at.col(static_cast<Eigen::Index>(i)) = p;
    }
    plan.ground_truth_min_clearance_m = worst;
    if (truth && field) {
      // How far the planning field is from the truth where this plan goes.
      FieldSamples read;
      field->evaluate(at, read, false);
      double error = 0.0, over = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < clearance.size(); ++i) {
        const double d = read.distance[static_cast<Eigen::Index>(i)] - clearance[i];
        error = std::max(error, std::abs(d));
        over = std::max(over, d);
      }
      plan.field_error_max_m = error;
      plan.field_overestimate_max_m = over;
      r.field_overestimate_max_m = std::max(r.field_overestimate_max_m, over);
    }
  }
  r.plan_log.push_back(std::move(plan));
}

void FlightRecord::finish(std::chrono::steady_clock::time_point wall_begin) {
  FlightResult& r = result_;
  if (r.samples.empty()) throw Error("a flight record without samples has no figures");
  const double n = static_cast<double>(r.samples.size());
  r.mean_clearance_m = clearance_sum_ / n;
  r.unknown_share = static_cast<double>(unknown_samples_) / n;
  r.loop_time_ms = SeriesStats::of(loop_ms);
  r.map_update_ms = SeriesStats::of(map_update_ms);
  r.training_ms = SeriesStats::of(training_ms);
  r.snapshot_age_s = SeriesStats::of(snapshot_age_s);
  r.region_update_ms = SeriesStats::of(region_update_ms);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_begin).count();
}

}  // namespace c3to::flight
