#include "yaml_read.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/depthguard.h>

namespace c3to::yaml {

std::string where(const std::string& file, const YAML::Node& node) {
  if (!node.IsDefined()) return file;  // a missing key (Mark() would throw on it)
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

namespace {
std::string key_text(const std::string& context) { return context.empty() ? "the document" : "'" + context + "'"; }

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& message) {
  throw Error(where(file, node) + ": " + message);
}
}  // namespace

namespace {
// One walk over a loaded document that bounds what later readers will walk, and rejects repeated
// keys. yaml-cpp loads an alias as the node of its anchor, shared, so a walk that follows aliases
// visits an anchor once per alias: ten levels of ten aliases ("billion laughs") are 10^10 visits
// from a 300-byte file, and an alias inside its own anchor (`a: &a [*a]`) is a cycle. Counting
// visits against kMaxNodeVisits and depth against kMaxDepth stops both before any reader hangs or
// overflows its stack.
class DocumentCheck {
 public:
  explicit DocumentCheck(const std::string& origin) : origin_(origin) {}

  void visit(const YAML::Node& node) {
    if (++visits_ > kMaxNodeVisits) {
      throw Error(where(origin_, node) + ": the YAML document expands to more than " + std::to_string(kMaxNodeVisits) +
                  " nodes through aliases (each *alias repeats its &anchor's nodes); expected a document of at most " +
                  std::to_string(kMaxNodeVisits) + " nodes");
    }
    if (!node.IsMap() && !node.IsSequence()) return;
    if (path_.size() >= kMaxDepth) {
      // A node that is its own ancestor can only come from an alias inside its anchor.
      const bool cycle = std::any_of(path_.begin(), path_.end(), [&](const YAML::Node& n) { return n.is(node); });
      throw Error(where(origin_, node) + ": the YAML document nests deeper than " + std::to_string(kMaxDepth) + " levels" +
                  (cycle ? " (an *alias inside its own &anchor repeats it without end)" : "") +
                  "; expected at most " + std::to_string(kMaxDepth) + " levels of lists and maps");
    }
    path_.push_back(node);
    if (node.IsMap()) {
      // yaml-cpp keeps both entries of a repeated key and lookups return the first: a second
      // `trajectory:` would be silently ignored. Reject it, naming both lines.
      std::map<std::string, YAML::Mark> seen;
      for (const auto& entry : node) {
        if (entry.first.IsScalar()) {
          const auto [first, inserted] = seen.emplace(entry.first.Scalar(), entry.first.Mark());
          if (!inserted) {
            throw Error(where(origin_, entry.first) + ": duplicate key '" + entry.first.Scalar() + "' (first at line " +
                        std::to_string(first->second.line + 1) + "); each key may appear once");
          }
        }
        visit(entry.first);
        visit(entry.second);
      }
    } else {
      for (const auto& item : node) visit(item);
    }
    path_.pop_back();
  }

 private:
  const std::string& origin_;
  std::size_t visits_ = 0;
  std::vector<YAML::Node> path_;  ///< the maps and lists above the node being visited
};

std::string depth_message(const std::string& origin, const YAML::Mark& mark) {
  return origin + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) +
         ": the YAML document nests deeper than " + std::to_string(kMaxDepth) + " levels; expected at most " +
         std::to_string(kMaxDepth) + " levels of lists and maps";
}
}  // namespace

YAML::Node load_text(const std::string& text, const std::string& origin) {
  try {
    YAML::Node root = YAML::Load(text);
    DocumentCheck(origin).visit(root);
    return root;
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's parser stops at its own depth limit (500, above kMaxDepth) with "bad file".
    throw Error(depth_message(origin, e.mark));
  } catch (const YAML::ParserException& e) {
    throw Error(origin + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                ": malformed YAML: " + e.msg);
  }
}

YAML::Node load_file(const std::string& path) {
  std::error_code ec;
  // An ifstream opens a directory and reads nothing: say what it is instead of "must be a map".
  if (std::filesystem::is_directory(path, ec)) throw Error(path + " is a directory, expected a YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open file");
  // Read at most kMaxFileBytes (+1 to notice more): /dev/zero or a wrong multi-GB file must not
  // fill the memory. Pipes (`<(...)`) stay readable, so this is a size cap, not a file-type check.
  std::string text;
  char chunk[65536];
  while (text.size() <= kMaxFileBytes && in.read(chunk, sizeof chunk).gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw Error(path + ": cannot read file");
  if (text.size() > kMaxFileBytes) {
    throw Error(path + ": larger than " + std::to_string(kMaxFileBytes / (1024 * 1024)) + " MiB; expected a YAML file");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(path + ": the file is empty, expected a YAML document");
  return load_text(text, path);
}

void require_map(const YAML::Node& node, const std::string& file, const std::string& context) {
  if (!node.IsMap()) fail(file, node, key_text(context) + " must be a map of key: value");
}

void reject_unknown_keys(const YAML::Node& node, const std::vector<std::string>& allowed,
                         const std::string& file, const std::string& context) {
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string message = "unknown key '" + key + "' in " + key_text(context);
    const std::string suggestion = closest_name(key, allowed);
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    std::string known;
    for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
    message += " (known: " + known + ")";
    fail(file, entry.first, message);
  }
}

YAML::Node child(const YAML::Node& map, const std::string& key, const std::string& file,
                 const std::string& context, bool required) {
  YAML::Node value = map[key];
  if (!value && required) fail(file, map, "missing key '" + key + "' in " + key_text(context));
  return value;
}

double read_double(const YAML::Node& node, const std::string& file, const std::string& context) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    fail(file, node, "'" + context + "' must be a finite number");
  }
  return value;
}

bool read_bool(const YAML::Node& node, const std::string& file, const std::string& context) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) fail(file, node, "'" + context + "' must be true or false");
  return value;
}

std::string read_string(const YAML::Node& node, const std::string& file, const std::string& context) {
  if (!node.IsScalar()) fail(file, node, "'" + context + "' must be a string");
  return node.Scalar();
}

Vec3 read_vec3(const YAML::Node& node, const std::string& file, const std::string& context) {
  if (!node.IsSequence() || node.size() != 3) fail(file, node, "'" + context + "' must be three numbers [x, y, z]");
  return Vec3(read_double(node[0], file, context + "[0]"), read_double(node[1], file, context + "[1]"),
              read_double(node[2], file, context + "[2]"));
}

ParamValue read_param(const YAML::Node& node, const ParamSpec& spec, const std::string& file,
                      const std::string& context) {
  ParamValue value;
  bool parsed = false;
  switch (spec.type) {
    case ParamType::kBool: {
      bool b = false;
      parsed = node.IsScalar() && YAML::convert<bool>::decode(node, b);
      value = b;
      break;
    }
    case ParamType::kInt: {
      long long i = 0;
      parsed = node.IsScalar() && YAML::convert<long long>::decode(node, i);
      value = static_cast<std::int64_t>(i);
      break;
    }
    case ParamType::kDouble: {
      double d = 0.0;
      parsed = node.IsScalar() && YAML::convert<double>::decode(node, d);
      value = d;
      break;
    }
    case ParamType::kString:
      parsed = node.IsScalar();
      if (parsed) value = node.Scalar();
      break;
    case ParamType::kVec3:
    case ParamType::kDoubleList: {
      std::vector<double> list;
      parsed = node.IsSequence();
      for (std::size_t i = 0; parsed && i < node.size(); ++i) {
        double d = 0.0;
        parsed = node[i].IsScalar() && YAML::convert<double>::decode(node[i], d);
        list.push_back(d);
      }
      value = list;
      break;
    }
  }
  const std::string problem = parsed ? spec.check(value) : spec.expectation();
  if (!problem.empty()) {
    std::string got = node.IsScalar() ? "'" + node.Scalar() + "'" : (node.IsSequence() ? "a list" : "a map");
    fail(file, node, "parameter '" + spec.name + "' in " + key_text(context) + " must be " + problem + ", got " + got);
  }
  return value;
}

namespace {
// A relative path parameter names a file next to the YAML file that holds it. Text that is not
// a file on disk ("<embedded ...>") leaves the path relative to the working directory.
std::string resolve_path(const std::string& value, const std::string& file) {
  namespace fs = std::filesystem;
  if (value.empty() || value.rfind("${", 0) == 0 || fs::path(value).is_absolute()) return value;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return value;
  return (fs::absolute(file, ec).parent_path() / value).lexically_normal().string();
}
}  // namespace

Params read_params(const YAML::Node& map, const ParamSchema& schema, const std::string& file,
                   const std::string& context, const std::vector<std::string>& skip) {
  Params params = Params::defaults(schema, where(file, map) + " (" + context + ")");
  if (!map || map.IsNull()) return params;
  require_map(map, file, context);
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const ParamSpec* spec = schema.find(key);
    if (spec == nullptr) {
      std::string message = "unknown parameter '" + key + "' in " + key_text(context);
      const std::string suggestion = schema.closest(key);
      if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
      if (schema.specs().empty()) message += " (this class takes no parameters)";
      fail(file, entry.first, message);
    }
    ParamValue value = read_param(entry.second, *spec, file, context);
    if (spec->is_path) value = resolve_path(std::get<std::string>(value), file);
    params.set(key, std::move(value));
  }
  return params;
}

}  // namespace c3to::yaml

namespace c3to {

Params params_from_assignments(const ParamSchema& schema, const std::string& owner,
                               const std::vector<std::string>& assignments, Params params, const std::string& flag) {
  // Each value goes through the reader of pipeline files, as the YAML scalar or list it would be
  // there, so that a command line and a file accept and refuse the same text.
  std::vector<std::string> given;
  for (const std::string& assignment : assignments) {
    const std::size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) throw Error(flag + " '" + assignment + "': expected key=value");
    const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
    const ParamSpec* spec = schema.find(key);
    if (spec == nullptr) {
      const std::string hint = schema.closest(key);
      throw Error(flag + ": unknown parameter '" + key + "' in '" + owner + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
    if (std::find(given.begin(), given.end(), key) != given.end()) {
      throw Error(flag + " " + key + ": given twice; expected each parameter once");
    }
    given.push_back(key);
    YAML::Node node;
    if (text.size() >= 2 && text.front() == '[' && text.back() == ']') {
      node = YAML::Node(YAML::NodeType::Sequence);
      std::istringstream items(text.substr(1, text.size() - 2));
      for (std::string item; std::getline(items, item, ',');) node.push_back(item);
    } else {
      node = YAML::Node(text);
    }
    params.set(key, yaml::read_param(node, *spec, flag, owner));
  }
  return params;
}

}  // namespace c3to
