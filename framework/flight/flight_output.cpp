// The files of a flight (write_flight_outputs) and its human summary.

#include "c3to/error.hpp"
#include "c3to/flight.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace c3to {

namespace {

using nlohmann::json;

json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

json stats(const SeriesStats& s) {
  return {{"median", s.median}, {"p95", s.p95}, {"max", s.max}, {"mean", s.mean}, {"count", s.count}};
}

/// NaN and infinity are not JSON numbers: write them as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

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
  j["brakes"] = f.brakes;
  j["min_clearance_m"] = number(f.min_clearance_m);
  j["mean_clearance_m"] = number(f.mean_clearance_m);
  j["loop_time_ms"] = stats(f.loop_time_ms);
  j["map_update_ms"] = stats(f.map_update_ms);
  j["training_ms"] = stats(f.training_ms);
  j["snapshot_age_s"] = stats(f.snapshot_age_s);
  j["scans"] = f.scans;
  j["survey_scans"] = f.survey_scans;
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
  j["wall_time_s"] = f.wall_time_s;
  return j;
}

json plan_json(const FlightPlan& p, int index) {
  const PlanResult& r = p.result;
  json j;
  j["index"] = index;
  j["t"] = p.t;
  j["success"] = r.success;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["braking"] = p.braking;
  j["start"] = vec(r.start_state.position);
  j["start_velocity"] = vec(r.start_state.velocity);
  j["start_acceleration"] = vec(r.start_state.acceleration);
  j["warm_started"] = r.warm_started;
  j["time_scale_solves"] = r.time_scale_solves;
  j["coefficients"] = r.coefficients;
  j["duration_s"] = r.duration_s;
  json samples = json::array();
  for (const TrajectorySample& s : p.samples) samples.push_back({s.t, s.position.x(), s.position.y(), s.position.z()});
  j["samples"] = samples;
  j["local_goal"] = r.goal.found ? vec(r.goal.goal) : json(nullptr);
  j["goal_status"] = to_string(r.goal.status);
  json stages = json::array();
  for (const StageResult& s : r.stages) {
    stages.push_back({{"name", s.name},
                      {"solver", s.summary.solver},
                      {"iterations", s.summary.iterations},
                      {"evaluations", s.summary.evaluations},
                      {"termination", s.summary.termination},
                      {"cost_initial", number(s.summary.cost_initial)},
                      {"cost_final", number(s.summary.cost_final)},
                      {"time_ms", s.summary.time_ms},
                      {"field_queries", s.field.calls}});
  }
  j["stages"] = stages;
  j["loop_time_ms"] = r.loop_time_ms;
  j["field_queries"] = r.field.calls;
  j["field_points"] = r.field.points;
  j["field_time_ms"] = r.field.time_ms;
  j["planning_field_min_clearance_m"] = number(r.min_clearance_planned);
  j["ground_truth_min_clearance_m"] = number(p.ground_truth_min_clearance_m);
  j["max_speed"] = number(r.max_speed);
  j["max_acceleration"] = number(r.max_acceleration);
  j["snapshot_age_s"] = p.snapshot_age_s;
  j["field_revision"] = p.field_revision;
  j["velocity_jump"] = p.velocity_jump;
  j["acceleration_jump"] = p.acceleration_jump;
  j["window"] = {{"min", vec(p.window.min)}, {"max", vec(p.window.max)}};
  return j;
}

json world_json(const World& world) {
  json list = json::array();
  for (const Primitive& p : world.primitives()) {
    json e{{"type", p.type_name()}, {"mapped", p.mapped}};
    switch (p.type) {
      case Primitive::Type::kSphere: e["centre"] = vec(p.centre); e["radius"] = p.radius; break;
      case Primitive::Type::kBox: e["centre"] = vec(p.centre); e["size"] = vec(p.size); break;
      case Primitive::Type::kCylinder:
        e["centre"] = vec(p.centre); e["radius"] = p.radius; e["height"] = p.height; break;
      case Primitive::Type::kPlane: e["point"] = vec(p.centre); e["normal"] = vec(p.normal); break;
    }
    list.push_back(e);
  }
  return list;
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
  row("flight time", "%.2f s (wall %.2f s)", time_s, wall_time_s);
  row("distance flown", "%.2f m", distance_m);
  row("plans / failed / brakes", "%d / %d / %d", plans, plans_failed, brakes);
  if (global_plans > 0) row("global plans / failed", "%d / %d", global_plans, global_plan_failures);
  row("ground-truth clearance min / mean", "%.3f / %.3f m (robot radius %.2f m)", min_clearance_m, mean_clearance_m,
      robot_radius_m);
  row("collisions", "%d", collisions);
  row("loop time median / p95 / max", "%.2f / %.2f / %.2f ms", loop_time_ms.median, loop_time_ms.p95, loop_time_ms.max);
  row("map update median / p95 (scans)", "%.2f / %.2f ms (%d, %d of the prior map before take-off)",
      map_update_ms.median, map_update_ms.p95, scans, survey_scans);
  row("training wait median / p95", "%.2f / %.2f ms", training_ms.median, training_ms.p95);
  row("snapshot age median / max", "%.3f / %.3f s", snapshot_age_s.median, snapshot_age_s.max);
  row("max velocity / acceleration", "%.2f m/s / %.2f m/s^2 (limits %.2f / %.2f)", max_velocity, max_acceleration, v_max,
      a_max);
  row("dynamic-limit violations", "%d samples", dynamic_limit_violations);
  row("largest v / a jump between plans", "%.2e m/s / %.2e m/s^2", max_velocity_jump, max_acceleration_jump);
  row("unknown share (flown samples)", "%.3f", unknown_share);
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
  j["goal"] = vec(scenario.goal_only || scenario.path.waypoints.empty() ? scenario.goal : scenario.path.waypoints.back());
  j["start"] = vec(scenario.start);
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
  for (const Vec3& w : (scenario.goal_only ? f.global_path : scenario.path).waypoints) path.push_back(vec(w));
  world["global_path"] = path;
  world["robot_radius"] = scenario.robot_radius;
  write(dir / "world.json", world.dump() + "\n");

  std::ostringstream md;
  md << "# Flight " << f.scenario << " (seed " << f.seed << ")\n\n" << f.summary();
  md << "\nFiles: flight.json, flight.csv, plans.jsonl, world.json";
  if (std::filesystem::exists(dir / "top_view.png")) md << "; plots top_view.png, clearance.png, loop_time.png";
  md << ".\n";
  write(dir / "report.md", md.str());
}

}  // namespace c3to
