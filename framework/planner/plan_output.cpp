#include "c3to/plan_output.hpp"

#include "c3to/error.hpp"
#include "planner/plan_json.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace c3to {

namespace {

using nlohmann::json;

json metrics_json(const TrajectoryMetrics& m, bool with_goal) {
  return {{"min_clearance_m", finite_or_null(m.min_clearance_m)},
          {"mean_clearance_m", finite_or_null(m.mean_clearance_m)},
          {"path_length_m", m.path_length_m},
          {"goal_error_m", with_goal ? finite_or_null(m.goal_error_m) : json(nullptr)},
          {"max_velocity", m.max_velocity},
          {"max_acceleration", m.max_acceleration},
          {"jerk_integral", m.jerk_integral}};
}

std::string trajectory_csv(const std::vector<TrajectorySample>& samples) {
  std::string text = "t,x,y,z,vx,vy,vz,ax,ay,az\n";
  char line[512];
  for (const TrajectorySample& s : samples) {
    std::snprintf(line, sizeof(line), "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", s.t, s.position.x(),
                  s.position.y(), s.position.z(), s.velocity.x(), s.velocity.y(), s.velocity.z(), s.acceleration.x(),
                  s.acceleration.y(), s.acceleration.z());
    text += line;
  }
  return text;
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw Error(path.string() + ": cannot write");
}

}  // namespace

void write_plan_outputs(const PlanOutputs& o, const std::string& directory) {
  const std::filesystem::path dir = directory;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(directory + ": cannot create the output directory: " + ec.message());

  json j = plan_result_json(o.result, o.samples);
  j["scenario"] = o.scenario;
  j["pipeline"] = o.pipeline;
  j.update(metrics_json(o.metrics, o.result.goal.found));
  // The trajectory the result stands for (the hold on failure) keeps the robot radius on the truth.
  j["ground_truth_safe"] = o.metrics.min_clearance_m >= o.robot_radius;
  // success claims safety: a plan the ground truth refutes is no success; the planner's own
  // verdict keeps its name.
  j["planner_success"] = o.result.success;
  j["success"] = o.result.success && !o.refuted();
  // What the stages optimised under (attempted_start keeps it when the result is the hold).
  const bool fixed_start = o.result.attempted_start.fixed;
  j["start_mode"] = fixed_start ? "state" : "free";
  j["start_state_velocity"] = fixed_start ? vec3_json(o.result.start_state.velocity) : json(nullptr);
  // The trajectory's own start (the hold's on failure), not the state asked for: a free start picks its own.
  if (!o.samples.empty()) {
    j["start_velocity"] = vec3_json(o.samples.front().velocity);
    j["start_acceleration"] = vec3_json(o.samples.front().acceleration);
  }
  if (o.attempted) {
    json a = metrics_json(o.attempted->metrics, o.result.goal.found);
    a["start_velocity"] = vec3_json(o.attempted->start_velocity);
    a["start_acceleration"] = vec3_json(o.attempted->start_acceleration);
    a["coefficients"] = o.attempted->coefficients;
    j["attempted"] = a;
  } else {
    j["attempted"] = nullptr;
  }
  write(dir / "result.json", j.dump(2) + "\n");
  write(dir / "trajectory.csv", trajectory_csv(o.samples));
}

}  // namespace c3to
