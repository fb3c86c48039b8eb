#pragma once
// The plugin binary interface. A plugin is a shared object that exports exactly one function,
//
//   extern "C" const c3to::PluginDescriptor* c3to_plugin_descriptor();
//
// returning a static descriptor: the ABI version and build tag (checked by the loader before it
// touches anything else), and a table of classes. A class has a kind (which interface it
// implements), a name unique across all loaded plugins, a parameter schema and a factory.
// Nothing registers itself from static initialisers; the loader never unloads a plugin.
//
// A plugin source file ends with, for example:
//
//   C3TO_PLUGIN("my_fields",
//               c3to::make_class<c3to::FieldSource, MyField>("my_field", "One line of doc."));
//
// where MyField has a constructor MyField(const c3to::Params&) — or MyField(const c3to::Params&,
// const c3to::CreationContext&) when it needs what the host knows beside its parameters (the
// scenario's ground truth) — and a static `void declare(c3to::ParamSchema&)` listing its
// parameters.

// Only the descriptor machinery: a plugin includes the interface headers of the classes it offers
// (each declares its kind, c3to/interface_kind.hpp) and c3to/ground_truth.hpp when it reads the
// CreationContext's ground truth.
#include "c3to/interface_kind.hpp"
#include "c3to/params.hpp"
#include "c3to/version.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>

#define C3TO_DETAIL_STR2(x) #x
#define C3TO_DETAIL_STR(x) C3TO_DETAIL_STR2(x)

#if defined(_GLIBCXX_USE_CXX11_ABI)
#define C3TO_DETAIL_STDLIB "libstdc++/cxx11abi=" C3TO_DETAIL_STR(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define C3TO_DETAIL_STDLIB "libc++/" C3TO_DETAIL_STR(_LIBCPP_ABI_VERSION)
#else
#define C3TO_DETAIL_STDLIB "unknown-stdlib"
#endif

/// Everything that changes the layout of the types crossing the plugin boundary: the standard
/// library ABI, the Eigen version and Eigen's alignment (which -march flags change).
#define C3TO_BUILD_TAG                                                                        \
  C3TO_DETAIL_STDLIB " eigen=" C3TO_DETAIL_STR(EIGEN_WORLD_VERSION) "." C3TO_DETAIL_STR(      \
      EIGEN_MAJOR_VERSION) "." C3TO_DETAIL_STR(EIGEN_MINOR_VERSION) " eigen_align=" C3TO_DETAIL_STR(EIGEN_MAX_ALIGN_BYTES)

namespace c3to {

class GroundTruth;  // c3to/ground_truth.hpp (GroundTruthPtr is this shared_ptr)

/// What the host hands a class beside its parameters when it creates an object.
struct CreationContext {
  /// The exact world of the scenario being planned, flown or benchmarked (its primitives, mesh or
  /// OctoMap, with the obstacles the prior map lacks), or null where there is none (a vehicle's
  /// ROS node without a world, `c3to probe` on a field alone). What an oracle field
  /// (analytic_field) serves; a field that maps from sensors must not read it.
  std::shared_ptr<const GroundTruth> ground_truth;
};

/// One class a plugin offers.
struct ClassInfo {
  const char* kind;                      ///< InterfaceKind<...>::value of the interface
  const char* name;                      ///< unique across all loaded plugins, e.g. "ceres"
  const char* summary;                   ///< one line for `c3to plugins`
  void (*declare)(ParamSchema& schema);  ///< lists the accepted parameters
  /// Constructs the class from validated parameters and the host's context; returns a new object
  /// of the kind's interface type, owned by the caller. May throw c3to::Error.
  void* (*create)(const Params& params, const CreationContext& context);
};

/// Returned by c3to_plugin_descriptor(). The first two members never move, so that the loader
/// can read them from a plugin of any ABI version.
struct PluginDescriptor {
  std::uint32_t abi_version;      ///< kPluginAbiVersion the plugin was built with
  std::uint32_t descriptor_size;  ///< sizeof(PluginDescriptor) in the plugin's build
  const char* build_tag;          ///< C3TO_BUILD_TAG of the plugin's build
  const char* plugin_name;
  const ClassInfo* classes;
  std::size_t num_classes;
};

/// The ClassInfo of `Impl`, an implementation of `Interface` with a constructor from Params (and
/// optionally a CreationContext) and a static `declare(ParamSchema&)`.
template <class Interface, class Impl>
ClassInfo make_class(const char* name, const char* summary) {
  return ClassInfo{InterfaceKind<Interface>::value, name, summary, &Impl::declare,
                   [](const Params& params, const CreationContext& context) -> void* {
                     if constexpr (std::is_constructible_v<Impl, const Params&, const CreationContext&>) {
                       return static_cast<Interface*>(new Impl(params, context));
                     } else {
                       (void)context;
                       return static_cast<Interface*>(new Impl(params));
                     }
                   }};
}

}  // namespace c3to

#define C3TO_PLUGIN_ENTRY_SYMBOL "c3to_plugin_descriptor"

/// Defines the plugin's entry point. Use once per plugin, after the classes.
#define C3TO_PLUGIN(plugin_name, ...)                                                       \
  extern "C" __attribute__((visibility("default"))) const ::c3to::PluginDescriptor*          \
  c3to_plugin_descriptor() {                                                                 \
    static const ::c3to::ClassInfo classes[] = {__VA_ARGS__};                                \
    static const ::c3to::PluginDescriptor descriptor{                                        \
        ::c3to::kPluginAbiVersion, sizeof(::c3to::PluginDescriptor), C3TO_BUILD_TAG, plugin_name, \
        classes, sizeof(classes) / sizeof(classes[0])};                                        \
    return &descriptor;                                                                      \
  }
