// The `plan` bench mode: one field per run (built from the scenario's mapping scans when the
// field has a MapUpdater), then `warmup` untimed and `repetitions` timed warm plans from the
// scenario's start (the paper's free start, or its start state: BenchSpec::free_start), measured
// against the scenario's exact world.

#include "bench/field_build.hpp"
#include "bench/modes.hpp"
#include "c3to/timing.hpp"
#include "bench/run_metrics.hpp"
#include "c3to/bench.hpp"
#include "c3to/error.hpp"
#include "c3to/global_planner.hpp"
#include "c3to/goal_selector.hpp"
#include "c3to/plugin.hpp"
#include "c3to/planner.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>

namespace c3to {

namespace {

double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

class PlanMode final : public BenchMode {
 public:
  void run(const BenchSpec& spec, const BenchConfiguration& configuration, const BenchScenario& scenario,
           std::uint64_t seed, PluginRegistry& registry, RunRecord& record) override {
    const PipelineConfig pipeline = run_pipeline(configuration, scenario, seed);
    const GroundTruthPtr truth = scenario.scenario.truth();

    if (configuration.local_planner) {
      run_grid_planner(spec, pipeline, *configuration.local_planner, scenario, seed, registry, record);
      return;
    }
    std::unique_ptr<Planner> planner;
    FieldPtr field;
    try {
      const bench::BuiltField& built = field_for(pipeline, scenario, seed, registry);
      field = built.field;
      bench::store(built, record);
      PlannerOptions options;
      options.nominal_speed = spec.nominal_speed;
      planner = std::make_unique<Planner>(pipeline, registry, options);
    } catch (const std::exception& e) {
      record.status = "setup_failed";
      record.message = e.what();
      return;
    }

    const Scenario& s = scenario.scenario;
    const auto plan = [&] {
      if (spec.free_start) return planner->plan(s.start, s.path, *field);
      return planner->plan(VehicleState{s.start, s.start_velocity, Vec3::Zero()}, s.path, *field);
    };
    for (int i = 0; i < spec.warmup; ++i) plan();
    PlanResult last;
    double main_iterations = 0.0, field_points = 0.0;
    for (int i = 0; i < spec.repetitions; ++i) {
      const double cpu_begin = thread_cpu_ms();
      last = plan();
      record.cpu_times_ms.push_back(thread_cpu_ms() - cpu_begin);
      record.loop_times_ms.push_back(last.loop_time_ms);
      main_iterations += last.stages.empty() ? 0.0 : last.stages.back().summary.iterations;
      field_points += static_cast<double>(last.field.points);
    }
    record.metrics["plans"] = spec.repetitions;
    bench::store_timing(record.loop_times_ms, "loop", record);
    RunRecord cpu;
    bench::store_timing(record.cpu_times_ms, "cpu", cpu);
    record.metrics["cpu_median_ms"] = cpu.metrics["cpu_median_ms"];
    record.metrics["main_iterations"] = main_iterations / spec.repetitions;
    record.metrics["field_points"] = field_points / spec.repetitions;
    record.metrics["planned_min_clearance_m"] = last.min_clearance_planned;

    // Plans are deterministic: the last stands for all. A failed plan's attempted trajectory is
    // measured (its status says it failed), so that a wrong plan shows in the ground truth.
    PlanResult measured = last;
    if (!last.success && measured.attempted_parameters.size()) measured.parameters = measured.attempted_parameters;
    const Vec3 goal = last.goal.found ? last.goal.goal : last.start;
    const std::vector<TrajectorySample> samples = measured.sample(spec.samples);
    bench::TrajectoryQuality quality =
        bench::measure_trajectory(samples, goal, *truth, scenario.scenario.robot_radius, *field, spec);
    bench::store(quality, record);
    const std::vector<TrajectorySample> view = measured.sample(std::min(spec.samples, 101));
    for (const TrajectorySample& t : view) record.trajectory.push_back(t.position);

    record.status = to_string(last.status);
    record.message = last.message;
    record.success = last.success;
    if (last.success && quality.collisions > 0) {
      record.status = "in_collision_ground_truth";
      record.success = false;
    }
  }

 private:
  // A grid planner in the local window: goal selection as the pipeline's, then the global
  // planner from the start to that goal over the window's grid, sampled from the field on every
  // plan (as a replanning loop would); the loop time covers all of it.
  void run_grid_planner(const BenchSpec& spec, const PipelineConfig& pipeline, const ComponentConfig& local,
                        const BenchScenario& scenario, std::uint64_t seed, PluginRegistry& registry, RunRecord& record) {
    FieldPtr field;
    std::unique_ptr<GoalSelector> selector;
    std::unique_ptr<GlobalPlanner> planner;
    try {
      const bench::BuiltField& built = field_for(pipeline, scenario, seed, registry);
      field = built.field;
      bench::store(built, record);
      selector = registry.create<GoalSelector>(pipeline.goal_selector.plugin, pipeline.goal_selector.params);
      planner = registry.create<GlobalPlanner>(local.plugin, local.params);
    } catch (const std::exception& e) {
      record.status = "setup_failed";
      record.message = e.what();
      return;
    }
    const Scenario& s = scenario.scenario;
    GoalQuery query;
    query.position = s.start;
    query.path = &s.path;
    query.window = Aabb::from_centre(s.start, pipeline.local_window_size);
    query.field = field.get();
    LocalGoal goal;
    GlobalPlanResult result;
    double expansions = 0.0, cells = 0.0;
    for (int i = -spec.warmup; i < spec.repetitions; ++i) {
      const double cpu_begin = thread_cpu_ms();
      const auto begin = std::chrono::steady_clock::now();
      goal = selector->select(query);
      if (goal.found) {
        GlobalPlanRequest request;
        request.start = s.start;
        request.goal = goal.goal;
        request.field = field.get();
        request.bounds = query.window;
        result = planner->plan(request);
      }
      if (i < 0) continue;
      record.loop_times_ms.push_back(ms_since(begin));
      record.cpu_times_ms.push_back(thread_cpu_ms() - cpu_begin);
      expansions += static_cast<double>(result.expansions);
      cells += static_cast<double>(result.grid_cells);
    }
    record.metrics["plans"] = spec.repetitions;
    bench::store_timing(record.loop_times_ms, "loop", record);
    RunRecord cpu;
    bench::store_timing(record.cpu_times_ms, "cpu", cpu);
    record.metrics["cpu_median_ms"] = cpu.metrics["cpu_median_ms"];
    record.metrics["main_iterations"] = expansions / spec.repetitions;  // search expansions
    record.metrics["field_points"] = cells / spec.repetitions;          // grid cells sampled
    if (!goal.found) {
      record.status = to_string(goal.status);
      record.message = goal.message;
      return;
    }
    record.status = result.status == GlobalPlanStatus::kFound ? "ok" : to_string(result.status);
    record.message = result.message;
    if (result.status != GlobalPlanStatus::kFound) return;
    record.metrics["planned_min_clearance_m"] = result.min_clearance_m;

    const std::vector<TrajectorySample> samples = polyline_samples(result.path.waypoints, spec.samples);
    bench::TrajectoryQuality quality = bench::measure_trajectory(samples, goal.goal, *s.truth(), s.robot_radius, *field, spec);
    bench::store(quality, record);
    // A polyline has no time law: no velocity, acceleration or jerk to report.
    for (const char* name : {"jerk_integral", "max_velocity", "max_acceleration", "dynamic_violations"}) {
      record.metrics[name] = std::numeric_limits<double>::quiet_NaN();
    }
    for (const TrajectorySample& t : polyline_samples(result.path.waypoints, std::min(spec.samples, 101))) {
      record.trajectory.push_back(t.position);
    }
    record.success = quality.collisions == 0;
    if (!record.success) record.status = "in_collision_ground_truth";
  }

  // `count` points evenly spaced by arc length along a polyline (positions only).
  static std::vector<TrajectorySample> polyline_samples(const std::vector<Vec3>& points, int count) {
    std::vector<double> at(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i) at[i] = at[i - 1] + (points[i] - points[i - 1]).norm();
    std::vector<TrajectorySample> samples(static_cast<std::size_t>(count));
    std::size_t segment = 0;
    for (int k = 0; k < count; ++k) {
      const double s = at.back() * k / (count - 1);
      while (segment + 2 < points.size() && at[segment + 1] < s) ++segment;
      const double length = points.size() > 1 ? at[segment + 1] - at[segment] : 0.0;
      const double u = length > 0.0 ? std::clamp((s - at[segment]) / length, 0.0, 1.0) : 0.0;
      TrajectorySample& t = samples[static_cast<std::size_t>(k)];
      t.tau = static_cast<double>(k) / (count - 1);
      t.position = points.size() > 1 ? points[segment] + u * (points[segment + 1] - points[segment]) : points.front();
    }
    return samples;
  }

  // A rolling EDT box serves the window around the start (as `c3to plan` does).
  const bench::BuiltField& field_for(const PipelineConfig& pipeline, const BenchScenario& scenario, std::uint64_t seed,
                                     PluginRegistry& registry) {
    return fields_.get(pipeline, scenario, seed, Aabb::from_centre(scenario.scenario.start, pipeline.local_window_size),
                       registry);
  }

  bench::FieldCache fields_;
};

}  // namespace

std::unique_ptr<BenchMode> make_plan_mode() { return std::make_unique<PlanMode>(); }

}  // namespace c3to
