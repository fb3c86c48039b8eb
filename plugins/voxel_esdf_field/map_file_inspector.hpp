#pragma once
// `voxel_esdf_file`: the file inspector for voxel maps written by voxel_esdf_field's save()
// (c3to/file_inspector.hpp). It reads through read_map_file, with the same checks as the field.

#include <c3to/plugin.hpp>

namespace c3to::voxel {

/// The ClassInfo listed in the plugin's descriptor.
ClassInfo map_file_inspector_class();

}  // namespace c3to::voxel
