#pragma once
// Internal helpers for reading YAML with errors that name file, line, column and key.
// Shared by the world reader (c3to_api) and the pipeline and scenario readers (framework).

#include "c3to/params.hpp"
#include "c3to/types.hpp"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

namespace c3to::yaml {

/// "file:line:column" of a node (1-based), or just "file" when the node has no mark.
std::string where(const std::string& file, const YAML::Node& node);

/// Limits of load_text / load_file, so that a hostile file is an error, not a hang, a crash or
/// memory exhaustion. Every YAML file c3to reads is far below them.
inline constexpr std::size_t kMaxDepth = 256;             ///< levels of nested lists and maps
inline constexpr std::size_t kMaxNodeVisits = 1000000;    ///< nodes, each *alias counting its anchor's again
inline constexpr std::size_t kMaxFileBytes = 64u << 20;   ///< bytes of one file (load_file)

/// Loads a YAML file; throws c3to::Error naming the file: "file:line:column: malformed YAML:
/// <parser message>" on bad syntax, "file: cannot open file" when unreadable, "file is a
/// directory, expected a YAML file", "file: the file is empty" (only white space) and beyond the
/// limits above. Both also reject a key repeated in one map and documents that nest deeper than
/// kMaxDepth or expand to more than kMaxNodeVisits nodes through aliases ("billion laughs").
YAML::Node load_file(const std::string& path);
YAML::Node load_text(const std::string& text, const std::string& origin);

/// Throws unless `node` is a map; `context` names it ("stages[1].costs[0]").
void require_map(const YAML::Node& node, const std::string& file, const std::string& context);
/// Throws for the first key of `node` not in `allowed`, suggesting the closest allowed key.
void reject_unknown_keys(const YAML::Node& node, const std::vector<std::string>& allowed,
                         const std::string& file, const std::string& context);
/// The child `key` of a map; throws "missing key" when required and absent.
YAML::Node child(const YAML::Node& map, const std::string& key, const std::string& file,
                 const std::string& context, bool required);

double read_double(const YAML::Node& node, const std::string& file, const std::string& context);
bool read_bool(const YAML::Node& node, const std::string& file, const std::string& context);
std::string read_string(const YAML::Node& node, const std::string& file, const std::string& context);
Vec3 read_vec3(const YAML::Node& node, const std::string& file, const std::string& context);

/// Converts one YAML value to the spec's type and checks its range; throws naming the key.
ParamValue read_param(const YAML::Node& node, const ParamSpec& spec, const std::string& file,
                      const std::string& context);
/// Reads every key of `map` except those in `skip` as a parameter of `schema` (unknown names
/// are rejected with a suggestion), filling defaults for the rest.
Params read_params(const YAML::Node& map, const ParamSchema& schema, const std::string& file,
                   const std::string& context, const std::vector<std::string>& skip = {});

}  // namespace c3to::yaml
