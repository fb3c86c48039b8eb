#pragma once
// The kind of a plugin class: which interface it implements, by name ("field", "solver", ...).
// Each interface header specialises InterfaceKind for its interface right after declaring it, so
// that c3to/plugin.hpp (make_class) and c3to/plugin_registry.hpp (create<Interface>) map a type to
// its kind without including every interface. Using a type whose header is not included is a
// compile error (an incomplete InterfaceKind), never a wrong kind.

namespace c3to {

/// `InterfaceKind<Interface>::value`: the kind name written into a plugin's ClassInfo and its
/// manifest.
template <class Interface>
struct InterfaceKind;

}  // namespace c3to
