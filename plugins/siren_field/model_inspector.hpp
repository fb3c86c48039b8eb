#pragma once
// `siren_model_file`: the file inspector for TorchScript models (.pt) as siren_field reads them
// (c3to/file_inspector.hpp): the SIREN's architecture and parameter count when the module is a
// recognised SIREN, its stored bounds.

#include <c3to/plugin.hpp>

namespace c3to::siren {

/// The ClassInfo listed in the plugin's descriptor.
ClassInfo model_inspector_class();

}  // namespace c3to::siren
