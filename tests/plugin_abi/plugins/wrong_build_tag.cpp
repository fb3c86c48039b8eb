// A plugin whose build settings differ from the host's (e.g. another Eigen alignment).
#include <c3to/plugin.hpp>

extern "C" __attribute__((visibility("default"))) const c3to::PluginDescriptor* c3to_plugin_descriptor() {
  static const c3to::PluginDescriptor descriptor{
      c3to::kPluginAbiVersion, sizeof(c3to::PluginDescriptor), "libstdc++/cxx11abi=0 eigen=3.3.0 eigen_align=32",
      "wrong_build_tag", nullptr, 0};
  return &descriptor;
}
