// A plugin built for another ABI version: only the first two members may be read.
#include <c3to/plugin.hpp>

extern "C" __attribute__((visibility("default"))) const c3to::PluginDescriptor* c3to_plugin_descriptor() {
  static const c3to::PluginDescriptor descriptor{c3to::kPluginAbiVersion + 998, 12345, nullptr, nullptr,
                                                 nullptr, 0};
  return &descriptor;
}
