#pragma once
// results.json: every row with the bench's matrix and provenance, enough to write every other
// output again (c3to bench merge) and to rerun any row.

#include "c3to/bench.hpp"

#include <nlohmann/json.hpp>

namespace c3to::bench {

nlohmann::json results_to_json(const BenchResults& results);
/// Inverse of results_to_json (`origin` names the file in messages). The configurations'
/// PipelineConfig is left empty: outputs need only their text.
BenchResults results_from_json(const nlohmann::json& json, const std::string& origin);

}  // namespace c3to::bench
