#pragma once
// `octomap_file`: the file inspector for OctoMap .bt / .ot files (c3to/file_inspector.hpp). It
// reads through load_octree, so `c3to info` gets the same checks of truncated and corrupt
// files as the field.

#include <c3to/plugin.hpp>

namespace c3to::octomap_field {

/// The ClassInfo listed in the plugin's descriptor.
ClassInfo octree_inspector_class();

}  // namespace c3to::octomap_field
