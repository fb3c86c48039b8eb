#include "octree_file.hpp"

#include <c3to/error.hpp>

#include <octomap/AbstractOcTree.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <fstream>
#include <iterator>
#include <sstream>

namespace c3to::octree_io {
namespace {

std::string extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// The value of the header line "<key> <value>" before the data starts, or "".
std::string header_value(std::istream& in, const std::string& key) {
  std::string line;
  for (int i = 0; i < 32 && std::getline(in, line); ++i) {
    if (line.rfind("data", 0) == 0) break;
    if (line.rfind(key + " ", 0) == 0) {
      const std::size_t first = line.find_first_not_of(" \t", key.size());
      const std::size_t last = line.find_last_not_of(" \t\r");
      return first == std::string::npos ? "" : line.substr(first, last - first + 1);
    }
  }
  return "";
}

std::string header_value(const std::string& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  return header_value(in, key);
}

/// After a read: the file must have been read to its end without running out.
void check_complete(std::istream& in, const std::string& path, const char* what) {
  if (in.fail()) throw Error(path + ": truncated or corrupt " + what + " (the node data ends early)");
  in.peek();
  if (!in.eof()) throw Error(path + ": corrupt " + what + " (bytes left after the tree's data)");
}

constexpr int kTreeDepth = 16;  // OcTree's depth: nodes at this depth are leaves

/// Offset of the first byte after the header line starting with "data", or npos.
std::size_t data_offset(const std::string& bytes) {
  std::size_t pos = 0;
  for (int line = 0; line < 64 && pos < bytes.size(); ++line) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) return std::string::npos;
    if (bytes.compare(pos, 4, "data") == 0) return end + 1;
    pos = end + 1;
  }
  return std::string::npos;
}

// OctoMap's node readers recurse with no depth limit and do not check the stream: past the end
// of a truncated file they branch on uninitialised bytes, which can build a tree of any size or
// overflow the stack. These walk the same node layout first and say where it goes wrong.

/// A .bt node: 2 bytes, 2 bits per child (11: has children, read next, depth first).
bool walk_binary_node(const std::string& b, std::size_t& pos, int depth, std::string& problem) {
  if (pos + 2 > b.size()) return (problem = "truncated or corrupt .bt file (the node data ends early)", false);
  const unsigned bits = static_cast<unsigned char>(b[pos]) | static_cast<unsigned char>(b[pos + 1]) << 8;
  pos += 2;
  for (int child = 0; child < 8; ++child) {
    if (((bits >> (2 * child)) & 3u) != 3u) continue;
    if (depth == kTreeDepth) return (problem = "corrupt .bt file (a node below the tree's 16 levels)", false);
    if (!walk_binary_node(b, pos, depth + 1, problem)) return false;
  }
  return true;
}

/// An OcTree .ot node: its float log-odds, then one byte with a bit per existing child.
bool walk_full_node(const std::string& b, std::size_t& pos, int depth, std::string& problem) {
  if (pos + sizeof(float) + 1 > b.size()) return (problem = "truncated or corrupt .ot file (the node data ends early)", false);
  const unsigned children = static_cast<unsigned char>(b[pos + sizeof(float)]);
  pos += sizeof(float) + 1;
  for (int child = 0; child < 8; ++child) {
    if (!(children >> child & 1u)) continue;
    if (depth == kTreeDepth) return (problem = "corrupt .ot file (a node below the tree's 16 levels)", false);
    if (!walk_full_node(b, pos, depth + 1, problem)) return false;
  }
  return true;
}

/// Throws unless the node data after the header of `bytes` is exactly one well-formed tree
/// (`path` names them in messages).
void check_node_bytes(const std::string& bytes, const std::string& path, bool binary) {
  const char* what = binary ? ".bt file" : ".ot file";
  std::size_t pos = data_offset(bytes);
  if (pos == std::string::npos) throw Error(path + ": corrupt " + what + " (no 'data' line ends the header)");
  std::string problem;
  if (!(binary ? walk_binary_node : walk_full_node)(bytes, pos, 0, problem)) throw Error(path + ": " + problem);
  if (pos != bytes.size()) throw Error(path + ": corrupt " + what + " (bytes left after the tree's data)");
}

void check_node_data(const std::string& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  check_node_bytes(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), path, binary);
}

/// While alive, what is written to the process's stderr goes to a temporary file that is
/// discarded: the OctoMap library prints progress ("Reading binary octree type OcTree",
/// " done.") to stderr from its readers and writers, with no way to turn it off, and every
/// failure it can report is reported by the checks here instead.
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    std::cerr.flush();
    sink_ = std::tmpfile();
    if (sink_ != nullptr) saved_ = dup(STDERR_FILENO);
    if (saved_ >= 0 && dup2(fileno(sink_), STDERR_FILENO) < 0) {
      close(saved_);
      saved_ = -1;
    }
  }
  ~QuietStderr() {
    std::fflush(stderr);
    std::cerr.flush();
    if (saved_ >= 0) {
      dup2(saved_, STDERR_FILENO);
      close(saved_);
    }
    if (sink_ != nullptr) std::fclose(sink_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  std::FILE* sink_ = nullptr;
  int saved_ = -1;
};

/// OctoMap's binary reader fills an OcTree from a file of any tree id (a ColorOcTree's, or a
/// misspelt one) without a word, and its full reader makes another tree type: either would be
/// misread as occupancy, so the header's id is checked first.
void check_tree_id(const std::string& path, const std::string& id) {
  if (id == "OcTree" || id == "1") return;  // "1": OctoMap's deprecated id of an OcTree
  if (id.empty()) throw Error(path + ": the header has no 'id' line: expected 'id OcTree'");
  bool known = false;
  {
    QuietStderr quiet;  // createTree prints its own error for an unknown id
    known = std::unique_ptr<octomap::AbstractOcTree>(octomap::AbstractOcTree::createTree(id, 0.1)) != nullptr;
  }
  throw Error(path + ": tree id '" + id + "': expected 'OcTree' (" +
              (known ? "another OctoMap tree type, whose nodes hold more than occupancy; c3to reads OcTree only"
                     : "not a tree type the OctoMap library knows, or a corrupt header") +
              ")");
}

}  // namespace

std::unique_ptr<octomap::OcTree> load_octree(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  const std::string ext = extension(path);
  if (ext == ".bt") {
    std::string first;
    std::getline(in, first);
    if (first.rfind("# Octomap OcTree binary file", 0) != 0) {
      throw Error(path + ": not an OctoMap binary file (the first line must be '# Octomap OcTree binary file')");
    }
    check_tree_id(path, header_value(path, "id"));
    check_node_data(path, true);
    in.seekg(0);
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    bool read = false;
    {
      QuietStderr quiet;
      read = tree->readBinary(in);
    }
    if (!read) {
      throw Error(path + ": truncated or corrupt .bt file (OctoMap could not read its header, or fewer nodes than "
                  "its 'size' line states)");
    }
    check_complete(in, path, ".bt file");
    if (tree->size() == 0) throw Error(path + ": the OctoMap file holds no nodes");
    return tree;
  }
  if (ext == ".ot") {
    return octree_from_bytes(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), path);
  }
  throw Error(path + ": unknown OctoMap extension '" + ext + "' (expected .bt or .ot)");
}

std::string octree_bytes(const octomap::OcTree& tree) {
  std::ostringstream out(std::ios::binary);
  bool ok = false;
  {
    QuietStderr quiet;
    ok = tree.write(out);
  }
  if (!ok || !out) throw Error("writing the OctoMap to memory failed");
  return out.str();
}

std::unique_ptr<octomap::OcTree> octree_from_bytes(const std::string& bytes, const std::string& what) {
  if (bytes.rfind("# Octomap OcTree file", 0) != 0) {
    throw Error(what + ": not an OctoMap file (the first line must be '# Octomap OcTree file')");
  }
  {
    std::istringstream header(bytes, std::ios::binary);
    check_tree_id(what, header_value(header, "id"));
  }
  check_node_bytes(bytes, what, false);
  std::istringstream in(bytes, std::ios::binary);
  std::unique_ptr<octomap::AbstractOcTree> tree;
  {
    QuietStderr quiet;
    tree.reset(octomap::AbstractOcTree::read(in));
  }
  auto* octree = dynamic_cast<octomap::OcTree*>(tree.get());
  if (octree == nullptr) throw Error(what + ": corrupt .ot file (OctoMap could not read its header)");
  check_complete(in, what, ".ot file");
  tree.release();
  return std::unique_ptr<octomap::OcTree>(octree);
}

void save_octree(const octomap::OcTree& tree, const std::string& path) {
  const std::string ext = extension(path);
  if (ext != ".bt" && ext != ".ot") throw Error(path + ": octomap_field saves .bt or .ot files, not '" + ext + "'");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  bool ok = false;
  {
    QuietStderr quiet;
    ok = ext == ".bt" ? tree.writeBinaryConst(out) : tree.write(out);
  }
  out.close();
  if (!ok || !out) throw Error(path + ": writing the OctoMap failed");
}

}  // namespace c3to::octree_io
