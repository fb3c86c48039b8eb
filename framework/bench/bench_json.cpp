#include "bench/bench_json.hpp"

#include "c3to/error.hpp"

#include <cmath>
#include <limits>

namespace c3to::bench {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "c3to-bench-results-1";

json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 vec(const json& j) { return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()); }
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double number(const json& j) { return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>(); }

json primitive_json(const Primitive& p) {
  json j = {{"type", p.type_name()}, {"centre", vec(p.centre)}};
  switch (p.type) {
    case Primitive::Type::kSphere: j["radius"] = p.radius; break;
    case Primitive::Type::kBox: j["size"] = vec(p.size); break;
    case Primitive::Type::kCylinder: j["radius"] = p.radius; j["height"] = p.height; break;
    case Primitive::Type::kPlane: j["normal"] = vec(p.normal); break;
  }
  return j;
}

Primitive primitive_from(const json& j) {
  Primitive p;
  const std::string type = j.at("type");
  p.centre = vec(j.at("centre"));
  if (type == "sphere") {
    p.type = Primitive::Type::kSphere;
    p.radius = j.at("radius");
  } else if (type == "box") {
    p.type = Primitive::Type::kBox;
    p.size = vec(j.at("size"));
  } else if (type == "cylinder") {
    p.type = Primitive::Type::kCylinder;
    p.radius = j.at("radius");
    p.height = j.at("height");
  } else {
    p.type = Primitive::Type::kPlane;
    p.normal = vec(j.at("normal"));
  }
  return p;
}

json pairs(const std::vector<std::pair<std::string, std::string>>& v) {
  json j = json::array();
  for (const auto& [a, b] : v) j.push_back({a, b});
  return j;
}

std::vector<std::pair<std::string, std::string>> pairs(const json& j) {
  std::vector<std::pair<std::string, std::string>> v;
  for (const auto& e : j) v.emplace_back(e.at(0).get<std::string>(), e.at(1).get<std::string>());
  return v;
}

}  // namespace

json results_to_json(const BenchResults& r) {
  const BenchSpec& s = r.spec;
  json bench = {{"name", s.name},           {"description", s.description}, {"source", s.source},
                {"text", s.text},           {"mode", s.mode},               {"repetitions", s.repetitions},
                {"warmup", s.warmup},       {"seeds", s.seeds},             {"samples", s.samples},
                {"nominal_speed", s.nominal_speed}, {"start", s.free_start ? "free" : "state"},
                {"max_velocity", s.max_velocity},
                {"max_acceleration", s.max_acceleration}, {"axis_names", s.axis_names},
                {"run_count", s.run_count()}};
  json configurations = json::array();
  for (const BenchConfiguration& c : s.configurations) {
    configurations.push_back({{"label", c.label}, {"group", c.group}, {"origin", c.origin}, {"axes", pairs(c.axes)},
                              {"overrides", c.overrides}, {"pipeline_text", c.pipeline_text}});
  }
  bench["accuracy"] = {{"resolution", s.accuracy_resolution}, {"range", s.accuracy_range},
                       {"box_min", s.accuracy_box.empty() ? json(nullptr) : vec(s.accuracy_box.min)},
                       {"box_max", s.accuracy_box.empty() ? json(nullptr) : vec(s.accuracy_box.max)},
                       {"window", s.accuracy_window.isZero() ? json(nullptr) : vec(s.accuracy_window)}};
  bench["configurations"] = configurations;
  json scenarios = json::array();
  for (const BenchScenario& sc : s.scenarios) {
    json world = json::array();
    for (const Primitive& p : sc.scenario.world.primitives()) world.push_back(primitive_json(p));
    json path = json::array();
    for (const Vec3& w : sc.scenario.path.waypoints) path.push_back(vec(w));
    json scans = json::array();
    for (const Vec3& w : sc.scans) scans.push_back(vec(w));
    scenarios.push_back({{"label", sc.label}, {"file", sc.file}, {"name", sc.scenario.name},
                         {"start", vec(sc.scenario.start)}, {"global_path", path}, {"world", world}, {"scans", scans}});
  }
  bench["scenarios"] = scenarios;
  json paper_rows = json::array();
  for (const PaperRow& p : s.paper.rows) {
    paper_rows.push_back({{"match", p.match}, {"scenario", p.scenario}, {"loop_ms", p.loop_ms},
                          {"clearance_m", p.clearance_m}, {"length_m", p.length_m}});
  }
  bench["paper"] = {{"source", s.paper.source}, {"hardware", s.paper.hardware}, {"rows", paper_rows}};

  const Provenance& p = r.provenance;
  json provenance = {{"git_revision", p.git_revision}, {"version", p.version},     {"build_type", p.build_type},
                     {"compiler", p.compiler},         {"cxx_flags", p.cxx_flags}, {"cpu_model", p.cpu_model},
                     {"cpu_isa", p.cpu_isa},           {"hostname", p.hostname},   {"date_utc", p.date_utc},
                     {"command", p.command}};
  json rows = json::array();
  for (const RunRecord& row : r.rows) {
    json metrics = json::object();
    for (const std::string& name : bench_metric_names()) {
      const auto it = row.metrics.find(name);
      metrics[name] = number(it == row.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second);
    }
    json trajectory = json::array();
    for (const Vec3& q : row.trajectory) trajectory.push_back(vec(q));
    rows.push_back({{"index", row.index},       {"configuration", row.configuration}, {"scenario", row.scenario},
                    {"seed", row.seed},         {"mode", row.mode},                   {"axes", pairs(row.axes)},
                    {"status", row.status},     {"success", row.success},             {"message", row.message},
                    {"metrics", metrics},       {"loop_times_ms", row.loop_times_ms}, {"cpu_times_ms", row.cpu_times_ms},
                    {"field", row.field_description}, {"trajectory", trajectory}});
  }
  return {{"format", kFormat}, {"bench", bench}, {"provenance", provenance}, {"shard", r.shard}, {"rows", rows}};
}

BenchResults results_from_json(const json& j, const std::string& origin) {
  try {
    if (j.value("format", "") != kFormat) throw Error(origin + ": not a c3to bench results.json (format '" + std::string(kFormat) + "')");
    BenchResults r;
    const json& b = j.at("bench");
    BenchSpec& s = r.spec;
    s.name = b.at("name");
    s.description = b.at("description");
    s.source = b.at("source");
    s.text = b.at("text");
    s.mode = b.at("mode");
    s.repetitions = b.at("repetitions");
    s.warmup = b.at("warmup");
    s.seeds = b.at("seeds").get<std::vector<std::uint64_t>>();
    s.samples = b.at("samples");
    s.nominal_speed = b.at("nominal_speed");
    s.free_start = b.value("start", "free") == "free";  // results written before the key: the free start
    s.max_velocity = b.at("max_velocity");
    s.max_acceleration = b.at("max_acceleration");
    s.axis_names = b.at("axis_names").get<std::vector<std::string>>();
    if (b.contains("accuracy")) {  // results written before the accuracy mode have none
      const json& a = b.at("accuracy");
      s.accuracy_resolution = a.at("resolution");
      s.accuracy_range = a.at("range");
      if (!a.at("box_min").is_null()) s.accuracy_box = {vec(a.at("box_min")), vec(a.at("box_max"))};
      if (a.contains("window") && !a.at("window").is_null()) s.accuracy_window = vec(a.at("window"));
    }
    for (const json& c : b.at("configurations")) {
      BenchConfiguration config;
      config.label = c.at("label");
      config.group = c.at("group");
      config.origin = c.at("origin");
      config.axes = pairs(c.at("axes"));
      config.overrides = c.at("overrides").get<std::map<std::string, std::string>>();
      config.pipeline_text = c.at("pipeline_text");
      s.configurations.push_back(config);
    }
    for (const json& sc : b.at("scenarios")) {
      BenchScenario scenario;
      scenario.label = sc.at("label");
      scenario.file = sc.at("file");
      scenario.scenario.name = sc.at("name");
      scenario.scenario.source = scenario.file;
      scenario.scenario.start = vec(sc.at("start"));
      for (const json& w : sc.at("global_path")) scenario.scenario.path.waypoints.push_back(vec(w));
      for (const json& p : sc.at("world")) scenario.scenario.world.add(primitive_from(p));
      for (const json& w : sc.at("scans")) scenario.scans.push_back(vec(w));
      s.scenarios.push_back(scenario);
    }
    const json& paper = b.at("paper");
    s.paper.source = paper.at("source");
    s.paper.hardware = paper.at("hardware");
    for (const json& p : paper.at("rows")) {
      PaperRow row;
      row.match = p.at("match").get<std::map<std::string, std::string>>();
      row.scenario = p.at("scenario");
      row.loop_ms = p.at("loop_ms").get<std::vector<double>>();
      row.clearance_m = p.at("clearance_m").get<std::vector<double>>();
      row.length_m = p.at("length_m");
      s.paper.rows.push_back(row);
    }
    if (b.at("run_count").get<int>() != s.run_count()) throw Error(origin + ": run_count does not match the matrix");

    const json& p = j.at("provenance");
    r.provenance = {p.at("git_revision"), p.at("version"),  p.at("build_type"), p.at("compiler"), p.at("cxx_flags"),
                    p.at("cpu_model"),    p.at("cpu_isa"),  p.at("hostname"),   p.at("date_utc"), p.at("command")};
    r.shard = j.at("shard");
    for (const json& row : j.at("rows")) {
      RunRecord rec;
      rec.index = row.at("index");
      rec.configuration = row.at("configuration");
      rec.scenario = row.at("scenario");
      rec.seed = row.at("seed");
      rec.mode = row.at("mode");
      rec.axes = pairs(row.at("axes"));
      rec.status = row.at("status");
      rec.success = row.at("success");
      rec.message = row.at("message");
      for (const auto& [name, value] : row.at("metrics").items()) rec.metrics[name] = number(value);
      rec.loop_times_ms = row.at("loop_times_ms").get<std::vector<double>>();
      rec.cpu_times_ms = row.at("cpu_times_ms").get<std::vector<double>>();
      rec.field_description = row.at("field");
      for (const json& q : row.at("trajectory")) rec.trajectory.push_back(vec(q));
      r.rows.push_back(rec);
    }
    return r;
  } catch (const json::exception& e) {
    throw Error(origin + ": malformed bench results: " + e.what());
  }
}

}  // namespace c3to::bench
