#pragma once
// Reading and writing OctoMap files with messages that say what is wrong, since the OctoMap
// library itself only prints warnings and returns false or null, and recurses unchecked into
// truncated files. Shared by the framework (OctoMap ground truths) and octomap_field (maps,
// `c3to info`): one hardened reader.

#include <octomap/OcTree.h>

#include <memory>
#include <string>

namespace c3to::octree_io {

/// Loads an OcTree from .bt (binary, occupancy only) or .ot (full, with probabilities). Throws
/// c3to::Error naming the file for a missing file, another format, a header tree id other than
/// OcTree, a truncated or corrupt file and a file without nodes.
std::unique_ptr<octomap::OcTree> load_octree(const std::string& path);

/// Writes .bt (writeBinary: pruned, maximum-likelihood occupancy) or .ot (write: every
/// probability). Throws c3to::Error naming the file on failure or another extension.
void save_octree(const octomap::OcTree& tree, const std::string& path);

/// The .ot form of `tree` (write: every probability) in memory. Throws c3to::Error on failure.
std::string octree_bytes(const octomap::OcTree& tree);

/// Reads an OcTree from .ot bytes (octree_bytes, or a .ot file's) with the checks of
/// load_octree; `what` names the bytes in messages.
std::unique_ptr<octomap::OcTree> octree_from_bytes(const std::string& bytes, const std::string& what);

}  // namespace c3to::octree_io
