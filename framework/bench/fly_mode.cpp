// The `fly` bench mode: one closed-loop flight per run (c3to::fly, lock-step, seeded): the
// vehicle senses the ground truth, the field maps (and trains), the planner replans from the
// vehicle's state. Metrics come from the flown samples and the ground truth.

#include "bench/modes.hpp"
#include "bench/run_metrics.hpp"
#include "c3to/flight.hpp"

#include <cmath>
#include <limits>

namespace c3to {

namespace {

class FlyMode final : public BenchMode {
 public:
  void run(const BenchSpec& spec, const BenchConfiguration& configuration, const BenchScenario& scenario,
           std::uint64_t seed, PluginRegistry& registry, RunRecord& record) override {
    if (configuration.local_planner) {
      record.status = "setup_failed";
      record.message = "fly mode flies the pipeline's planner; a local_planner (grid baseline) runs in plan mode only";
      return;
    }
    const PipelineConfig pipeline = run_pipeline(configuration, scenario, seed);
    FlightOptions options = spec.flight;
    options.seed = seed;
    options.nominal_speed = spec.nominal_speed;
    options.v_max = spec.max_velocity;
    options.a_max = spec.max_acceleration;
    if (scenario.lidar_given) options.lidar = scenario.lidar;
    FlightResult f;
    try {
      f = fly(pipeline, registry, scenario.scenario, options);
    } catch (const std::exception& e) {
      record.status = "setup_failed";
      record.message = e.what();
      return;
    }
    record.status = to_string(f.status);
    record.success = f.success;
    record.message = f.message;

    double iterations = 0.0, points = 0.0;
    for (const FlightPlan& plan : f.plan_log) {
      record.loop_times_ms.push_back(plan.result.loop_time_ms);
      iterations += plan.result.stages.empty() ? 0.0 : plan.result.stages.back().summary.iterations;
      points += static_cast<double>(plan.result.field.points);
    }
    const double plans = static_cast<double>(f.plan_log.size());
    bench::store_timing(record.loop_times_ms, "loop", record);
    auto& m = record.metrics;
    m["plans"] = plans;
    m["main_iterations"] = plans ? iterations / plans : NAN;
    m["field_points"] = plans ? points / plans : NAN;
    m["gt_min_clearance_m"] = f.min_clearance_m;
    if (f.field_memory_bytes > 0.0) m["field_memory_bytes"] = f.field_memory_bytes;
    m["gt_mean_clearance_m"] = f.mean_clearance_m;
    m["path_length_m"] = f.distance_m;
    m["max_velocity"] = f.max_velocity;
    m["max_acceleration"] = f.max_acceleration;
    m["dynamic_violations"] = f.dynamic_limit_violations;
    m["collisions"] = f.collisions;
    m["map_update_ms"] = f.map_update_ms.mean * f.map_update_ms.count + f.training_ms.mean * f.training_ms.count;
    m["flight_time_s"] = f.time_s;
    m["plans_failed"] = f.plans_failed;
    m["brakes"] = f.brakes;
    m["nearer_goal_plans"] = f.nearer_goal_plans;
    m["stuck_global_replans"] = f.stuck_global_replans;
    m["teacher_vetoes"] = f.teacher_vetoes;
    m["teacher_passes"] = f.teacher_passes;
    m["survey_scans"] = f.survey_scans;
    // The planning field's worst reading beyond the truth along any plan (> 0: the unsafe direction).
    m["field_overestimate_max_m"] = f.field_overestimate_max_m;
    if (!f.samples.empty()) {
      const Vec3 goal = scenario.scenario.path.waypoints.empty() ? f.samples.back().state.position
                                                                 : scenario.scenario.path.waypoints.back();
      m["goal_error_m"] = (f.samples.back().state.position - goal).norm();
      // Jerk by differences of the flown acceleration, integrated like c3to::measure does.
      double jerk = 0.0;
      for (std::size_t i = 1; i < f.samples.size(); ++i) {
        const double dt = f.samples[i].t - f.samples[i - 1].t;
        if (dt > 0.0) jerk += (f.samples[i].state.acceleration - f.samples[i - 1].state.acceleration).squaredNorm() / dt;
      }
      m["jerk_integral"] = jerk;
      const std::size_t stride = std::max<std::size_t>(1, f.samples.size() / 100);
      for (std::size_t i = 0; i < f.samples.size(); i += stride) record.trajectory.push_back(f.samples[i].state.position);
      record.trajectory.push_back(f.samples.back().state.position);
    }
    record.field_description = "flight: " + std::to_string(f.scans) + " scans, " + std::to_string(f.plans) + " plans";
  }
};

}  // namespace

std::unique_ptr<BenchMode> make_fly_mode() { return std::make_unique<FlyMode>(); }

}  // namespace c3to
