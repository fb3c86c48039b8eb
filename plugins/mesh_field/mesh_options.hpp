#pragma once
// The options of the mesh_field class, each bound once to its parameter in mesh_options(): the
// schema, the copy from parameters and the range check come from that table.

#include <c3to/option_table.hpp>

#include <string>

namespace c3to::mesh_field {

enum class Sign {
  kAuto,      ///< signed when the mesh is closed
  kSigned,    ///< an error unless the mesh is closed
  kUnsigned,
};

struct MeshOptions {
  std::string mesh_file;                    ///< the triangle mesh; required
  double scale = 1.0;                       ///< multiplies the file's coordinates first, >= 1e-9
  Vec3 rotation_rpy_deg = Vec3::Zero();     ///< degrees, R = Rz(yaw) Ry(pitch) Rx(roll), after scale
  Vec3 translation = Vec3::Zero();          ///< metres, applied last
  Sign sign = Sign::kAuto;
  bool drop_degenerate = false;             ///< drop zero-area triangles instead of rejecting the mesh
  double bounds_margin = 1.0;               ///< metres the mesh's box grows by to the field's bounds, >= 0
};

inline const OptionTable<MeshOptions>& mesh_options() {
  using O = MeshOptions;
  static const OptionTable<O> table = [] {
    OptionTable<O> t;
    t.path("mesh_file", &O::mesh_file, "triangle mesh (OBJ, STL, PLY, DAE/COLLADA, OFF, or any format Assimp reads); required");
    t.add("scale", &O::scale, "", "multiplies the file's coordinates first (e.g. 0.0254 for inches; COLLADA <unit> is applied already)")
        .min(1e-9);
    t.add("rotation_rpy_deg", &O::rotation_rpy_deg, "deg", "roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)), applied after scale");
    t.add("translation", &O::translation, "m", "applied last");
    t.choice("sign", &O::sign, {{"auto", Sign::kAuto}, {"signed", Sign::kSigned}, {"unsigned", Sign::kUnsigned}},
             "auto (signed when the mesh is closed), signed (error unless closed) or unsigned");
    t.add("drop_degenerate", &O::drop_degenerate, "", "drop zero-area triangles instead of rejecting the mesh");
    t.add("bounds_margin", &O::bounds_margin, "m", "the field's bounds are the mesh's box grown by this").min(0.0);
    return t;
  }();
  return table;
}

}  // namespace c3to::mesh_field
