// The files of a flight (write_flight_outputs) and its human summary.

#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "planner/plan_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace c3to {

namespace {

using nlohmann::json;

json stats(const SeriesStats& s) {
  return {{"median", s.median}, {"p95", s.p95}, {"max", s.max}, {"mean", s.mean}, {"count", s.count}};
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw Error(path.string() + ": cannot write");
}

json flight_json(const FlightResult& f) {
  json j;
  j["success"] = f.success;
  j["status"] = to_string(f.status);
  j["message"] = f.message;
  j["scenario"] = f.scenario;
  j["pipeline"] = f.pipeline;
  j["seed"] = f.seed;
  j["robot_radius_m"] = f.robot_radius_m;
  j["collisions"] = f.collisions;
  j["time_s"] = f.time_s;
  j["distance_m"] = f.distance_m;
  j["plans"] = f.plans;
  j["plans_failed"] = f.plans_failed;
  j["global_plans"] = f.global_plans;
  j["global_plan_failures"] = f.global_plan_failures;
  j["global_plan_message"] = f.global_plan_message;
  j["brakes"] = f.brakes;
  j["stuck_plans"] = f.stuck_plans;
  j["nearer_goal_plans"] = f.nearer_goal_plans;
  j["stuck_global_replans"] = f.stuck_global_replans;
  j["plans_brought_forward"] = f.plans_brought_forward;
  j["teacher_vetoes"] = f.teacher_vetoes;
  j["teacher_passes"] = f.teacher_passes;
  j["min_clearance_m"] = finite_or_null(f.min_clearance_m);
  j["mean_clearance_m"] = finite_or_null(f.mean_clearance_m);
  j["loop_time_ms"] = stats(f.loop_time_ms);
  j["map_update_ms"] = stats(f.map_update_ms);
  j["field_memory_bytes"] = f.field_memory_bytes;
  j["training_ms"] = stats(f.training_ms);
  j["snapshot_age_s"] = stats(f.snapshot_age_s);
  j["region_update_ms"] = stats(f.region_update_ms);
  j["scans"] = f.scans;
  j["survey_scans"] = f.survey_scans;
  j["scans_dropped"] = f.scans_dropped;
  j["survey_wall_s"] = f.survey_wall_s;
  j["max_velocity"] = f.max_velocity;
  j["max_acceleration"] = f.max_acceleration;
  j["v_max"] = f.v_max;
  j["a_max"] = f.a_max;
  j["dynamic_limit_violations"] = f.dynamic_limit_violations;
  j["max_velocity_jump"] = f.max_velocity_jump;
  j["max_acceleration_jump"] = f.max_acceleration_jump;
  j["max_velocity_jump_relative"] = f.max_velocity_jump_relative;
  j["max_acceleration_jump_relative"] = f.max_acceleration_jump_relative;
  j["unknown_share"] = f.unknown_share;
  j["field_overestimate_max_m"] = f.field_overestimate_max_m;
  j["wall_time_s"] = f.wall_time_s;
  if (f.command_wall_time_s > 0.0) j["command_wall_time_s"] = f.command_wall_time_s;
  return j;
}

json plan_json(const FlightPlan& p, int index) {
  json j = plan_result_json(p.result, p.samples);
  j["index"] = index;
  j["t"] = p.t;
  j["braking"] = p.braking;
  j["nearer_goal_attempts"] = p.nearer_goal_attempts;
  j["global_replan"] = p.global_replan;
  j["brought_forward"] = p.brought_forward;
  j["ground_truth_min_clearance_m"] = finite_or_null(p.ground_truth_min_clearance_m);
  j["field_error_max_m"] = finite_or_null(p.field_error_max_m);
  j["field_overestimate_max_m"] = finite_or_null(p.field_overestimate_max_m);
  j["snapshot_age_s"] = p.snapshot_age_s;
  j["field_revision"] = p.field_revision;
  j["velocity_jump"] = p.velocity_jump;
  j["acceleration_jump"] = p.acceleration_jump;
  j["window"] = {{"min", vec3_json(p.window.min)}, {"max", vec3_json(p.window.max)}};
  return j;
}

json world_json(const World& world) {
  json list = json::array();
  for (const Primitive& p : world.primitives()) {
    json e{{"type", p.type_name()}, {"mapped", p.mapped}};
    switch (p.type) {
      case Primitive::Type::kSphere: e["centre"] = vec3_json(p.centre); e["radius"] = p.radius; break;
      case Primitive::Type::kBox: e["centre"] = vec3_json(p.centre); e["size"] = vec3_json(p.size); break;
      case Primitive::Type::kCylinder:
        e["centre"] = vec3_json(p.centre); e["radius"] = p.radius; e["height"] = p.height; break;
      case Primitive::Type::kPlane: e["point"] = vec3_json(p.centre); e["normal"] = vec3_json(p.normal); break;
    }
    list.push_back(e);
  }
  return list;
}

/// The ground truth's signed distance on a level grid at the flight's mean height, over the
/// flown path's box plus `kSliceMargin`: how the plots draw a mesh or an OctoMap ground truth,
/// which have no primitives to draw. Null without a ground truth file or flown samples.
json ground_truth_slice(const Scenario& scenario, const FlightResult& f) {
  if (!scenario.file_truth || f.samples.empty()) return nullptr;
  constexpr double kSliceMargin = 4.5;   // metres: the top view's margin around the path
  constexpr double kMaxCells = 300.0;    // per axis, so that a long flight's slice stays small
  Eigen::Vector2d lo = f.samples.front().state.position.head<2>(), hi = lo;
  double height = 0.0;
  for (const FlightSample& s : f.samples) {
    lo = lo.cwiseMin(s.state.position.head<2>());
    hi = hi.cwiseMax(s.state.position.head<2>());
    height += s.state.position.z();
  }
  height /= static_cast<double>(f.samples.size());
  lo.array() -= kSliceMargin;
  hi.array() += kSliceMargin;
  const double step = std::max(0.05, (hi - lo).maxCoeff() / kMaxCells);
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / step)) + 1;
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / step)) + 1;
  Points points(3, static_cast<Eigen::Index>(nx) * ny);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) points.col(static_cast<Eigen::Index>(j) * nx + i) = Vec3(lo.x() + i * step, lo.y() + j * step, height);
  }
  const GroundTruthPtr truth = scenario.truth();  // the file's solids with the primitives placed in it
  Eigen::VectorXd distance;
  truth->distance(points, distance);
  json values = json::array();
  for (Eigen::Index k = 0; k < distance.size(); ++k) values.push_back(std::round(distance[k] * 1000.0) / 1000.0);
  return {{"height", height}, {"min", {lo.x(), lo.y()}}, {"step", step}, {"nx", nx}, {"ny", ny},
          {"distance", values}, {"source", truth->describe()}};
}

}  // namespace

std::string FlightResult::summary() const {
  std::ostringstream s;
  char line[256];
  auto row = [&](const char* name, const char* format, auto... values) {
    std::snprintf(line, sizeof(line), format, values...);
    s << "| " << name << " | " << line << " |\n";
  };
  s << "| figure | value |\n|---|---|\n";
  row("status", "%s (%s)", to_string(status), success ? "success" : "FAILED");
  row("message", "%s", message.c_str());
  row("scenario / seed", "%s / %llu", scenario.c_str(), static_cast<unsigned long long>(seed));
  row("pipeline", "%s", pipeline.c_str());
  // Milliseconds matter: a lock-step flight on an exact field is over in a few.
  if (command_wall_time_s > 0.0) {
    row("flight time", "%.2f s simulated; wall clock %.3f s for the command, %.3f s of it in the flight (field, "
        "survey and loop)", time_s, command_wall_time_s, wall_time_s);
  } else {
    row("flight time", "%.2f s simulated; wall clock %.3f s in the flight (field, survey and loop)", time_s,
        wall_time_s);
  }
  row("distance flown", "%.2f m", distance_m);
  row("plans / failed / brakes", "%d / %d / %d", plans, plans_failed, brakes);
  if (stuck_plans > 0) row("plans for a vehicle stuck at rest (via points allowed)", "%d", stuck_plans);
  if (nearer_goal_plans > 0) row("plans flown to a nearer local goal after a failed one", "%d", nearer_goal_plans);
  if (stuck_global_replans > 0) row("global paths planned again for a vehicle stuck at rest", "%d", stuck_global_replans);
  if (plans_brought_forward > 0) {
    row("plans brought forward (a scan showed the plan flown unsafe)", "%d", plans_brought_forward);
  }
  if (teacher_vetoes > 0) row("trajectories the teacher refused (closer than the robot radius to what it observed)", "%d", teacher_vetoes);
  if (teacher_passes > 0) {
    row("trajectories the teacher passed (the network read them closer than the robot radius)", "%d", teacher_passes);
  }
  if (global_plans > 0) {
    row("global plans / failed", "%d / %d", global_plans, global_plan_failures);
    row("last global plan", "%s", global_plan_message.c_str());
  }
  row("ground-truth clearance min / mean", "%.3f / %.3f m (robot radius %.2f m)", min_clearance_m, mean_clearance_m,
      robot_radius_m);
  row("collisions", "%d", collisions);
  row("loop time median / p95 / max", "%.2f / %.2f / %.2f ms", loop_time_ms.median, loop_time_ms.p95, loop_time_ms.max);
  row("map update median / p95 (scans)", "%.2f / %.2f ms (%d, %d of the prior map before take-off)",
      map_update_ms.median, map_update_ms.p95, scans, survey_scans);
  if (survey_scans > 0) row("prior survey (mapping and training)", "%.2f s wall", survey_wall_s);
  row("field memory at the end", "%.2f MiB", field_memory_bytes / (1024.0 * 1024.0));
  row("training wait median / p95", "%.2f / %.2f ms", training_ms.median, training_ms.p95);
  row("snapshot age median / max", "%.3f / %.3f s", snapshot_age_s.median, snapshot_age_s.max);
  row("region of interest update p95 / max", "%.2f / %.2f ms", region_update_ms.p95, region_update_ms.max);
  if (scans_dropped > 0) row("scans dropped by the busy mapping thread", "%d", scans_dropped);
  row("max velocity / acceleration", "%.2f m/s / %.2f m/s^2 (limits %.2f / %.2f)", max_velocity, max_acceleration, v_max,
      a_max);
  row("dynamic-limit violations", "%d samples", dynamic_limit_violations);
  row("largest v / a jump between plans", "%.2e m/s / %.2e m/s^2", max_velocity_jump, max_acceleration_jump);
  row("unknown share (flown samples)", "%.3f", unknown_share);
  row("largest field overestimate along a plan", "%.3f m (field minus ground truth)", field_overestimate_max_m);
  return s.str();
}

void write_flight_outputs(const FlightResult& f, const Scenario& scenario, const std::string& directory,
                          const std::string& extra) {
  const std::filesystem::path dir = directory;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(directory + ": cannot create the output directory: " + ec.message());

  json j = flight_json(f);
  if (!extra.empty()) {
    const json more = json::parse(extra, nullptr, false);
    if (!more.is_object()) throw Error("write_flight_outputs: 'extra' is not a JSON object");
    j.update(more);
  }
  j["goal"] = vec3_json(scenario.goal_only || scenario.path.waypoints.empty() ? scenario.goal : scenario.path.waypoints.back());
  j["start"] = vec3_json(scenario.start);
  write(dir / "flight.json", j.dump(2) + "\n");

  std::string csv = "t,x,y,z,vx,vy,vz,ax,ay,az,clearance,braking,field_status\n";
  char line[512];
  for (const FlightSample& s : f.samples) {
    const VehicleState& v = s.state;
    std::snprintf(line, sizeof(line), "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%s\n", s.t,
                  v.position.x(), v.position.y(), v.position.z(), v.velocity.x(), v.velocity.y(), v.velocity.z(),
                  v.acceleration.x(), v.acceleration.y(), v.acceleration.z(), s.clearance_m, s.braking ? 1 : 0,
                  to_string(s.field_status));
    csv += line;
  }
  write(dir / "flight.csv", csv);

  std::string lines;
  for (std::size_t i = 0; i < f.plan_log.size(); ++i) lines += plan_json(f.plan_log[i], static_cast<int>(i)).dump() + "\n";
  write(dir / "plans.jsonl", lines);

  json world;
  world["primitives"] = world_json(scenario.world);
  json path = json::array();
  // The path flown: the scenario's, or the last one the global planner made.
  for (const Vec3& w : (scenario.goal_only ? f.global_path : scenario.path).waypoints) path.push_back(vec3_json(w));
  world["global_path"] = path;
  world["robot_radius"] = scenario.robot_radius;
  world["ground_truth_slice"] = ground_truth_slice(scenario, f);
  write(dir / "world.json", world.dump() + "\n");

  std::ostringstream md;
  md << "# Flight " << f.scenario << " (seed " << f.seed << ")\n\n" << f.summary();
  md << "\nFiles: flight.json, flight.csv, plans.jsonl, world.json.\n";
  write(dir / "report.md", md.str());
}

}  // namespace c3to
