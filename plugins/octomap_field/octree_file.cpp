#include "octree_file.hpp"

#include <c3to/error.hpp>

#include <octomap/AbstractOcTree.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace c3to::octomap_field {
namespace {

std::string extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// The value of the header line "<key> <value>" before the data starts, or "".
std::string header_value(const std::string& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 32 && std::getline(in, line); ++i) {
    if (line.rfind("data", 0) == 0) break;
    if (line.rfind(key + " ", 0) == 0) return line.substr(key.size() + 1);
  }
  return "";
}

/// After a read: the file must have been read to its end without running out.
void check_complete(std::istream& in, const std::string& path, const char* what) {
  if (in.fail()) throw Error(path + ": truncated or corrupt " + what + " (the node data ends early)");
  in.peek();
  if (!in.eof()) throw Error(path + ": corrupt " + what + " (bytes left after the tree's data)");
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
    in.seekg(0);
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(in)) {
      throw Error(path + ": truncated or corrupt .bt file (OctoMap could not read its header, or fewer nodes than "
                  "its 'size' line states)");
    }
    check_complete(in, path, ".bt file");
    if (tree->size() == 0) throw Error(path + ": the OctoMap file holds no nodes");
    return tree;
  }
  if (ext == ".ot") {
    std::string first;
    std::getline(in, first);
    if (first.rfind("# Octomap OcTree file", 0) != 0) {
      throw Error(path + ": not an OctoMap file (the first line must be '# Octomap OcTree file')");
    }
    in.seekg(0);
    const std::string id = header_value(path, "id");
    std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
    if (!tree) {
      throw Error(path + ": cannot read tree type '" + id +
                  "' (unknown to the OctoMap library, or a corrupt header; octomap_field reads OcTree)");
    }
    auto* octree = dynamic_cast<octomap::OcTree*>(tree.get());
    if (octree == nullptr) {
      throw Error(path + ": tree type '" + tree->getTreeType() + "' is not supported (octomap_field reads OcTree)");
    }
    check_complete(in, path, ".ot file");
    tree.release();
    return std::unique_ptr<octomap::OcTree>(octree);
  }
  throw Error(path + ": unknown OctoMap extension '" + ext + "' (expected .bt or .ot)");
}

void save_octree(const octomap::OcTree& tree, const std::string& path) {
  const std::string ext = extension(path);
  if (ext != ".bt" && ext != ".ot") throw Error(path + ": octomap_field saves .bt or .ot files, not '" + ext + "'");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  const bool ok = ext == ".bt" ? tree.writeBinaryConst(out) : tree.write(out);
  out.close();
  if (!ok || !out) throw Error(path + ": writing the OctoMap failed");
}

}  // namespace c3to::octomap_field
