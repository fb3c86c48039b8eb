#include "bench/outputs.hpp"

#include <cmath>
#include <cstdio>

namespace c3to::bench {

namespace {

std::string quoted(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string file_stem(const std::string& label) {
  std::string stem;
  for (char c : label) stem += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  return stem.empty() ? "unnamed" : stem;
}

std::string results_csv(const BenchResults& r) {
  std::string text = "index,configuration,scenario,seed,mode";
  for (const std::string& axis : r.spec.axis_names) text += "," + quoted(axis);
  text += ",status,success";
  for (const std::string& name : bench_metric_names()) text += "," + name;
  text += ",field,message\n";
  char number[64];
  for (const RunRecord& row : r.rows) {
    text += std::to_string(row.index) + "," + quoted(row.configuration) + "," + quoted(row.scenario) + "," +
            std::to_string(row.seed) + "," + row.mode;
    for (const std::string& axis : r.spec.axis_names) {
      std::string value;
      for (const auto& [name, v] : row.axes) if (name == axis) value = v;
      text += "," + quoted(value);
    }
    text += "," + row.status + "," + (row.success ? "1" : "0");
    for (const std::string& name : bench_metric_names()) {
      const auto it = row.metrics.find(name);
      const double v = it == row.metrics.end() ? NAN : it->second;
      if (std::isfinite(v)) {
        std::snprintf(number, sizeof(number), "%.9g", v);
        text += std::string(",") + number;
      } else {
        text += ",";
      }
    }
    text += "," + quoted(row.field_description) + "," + quoted(row.message) + "\n";
  }
  return text;
}

}  // namespace c3to::bench
