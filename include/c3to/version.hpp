#pragma once
// Version of the c3to framework and of its plugin binary interface.

namespace c3to {

/// Semantic version of the framework (`c3to --version`, the bench provenance, the loader's
/// message for a plugin of another ABI).
inline constexpr const char* kVersion = "0.1.0";

/// Version of the plugin binary interface (the layout of PluginDescriptor and of every
/// interface class in include/c3to/). Bumped on any incompatible change; the loader refuses a
/// plugin whose number differs from the host's.
inline constexpr unsigned kPluginAbiVersion = 9;

}  // namespace c3to
