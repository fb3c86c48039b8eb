#pragma once
// Analytic worlds: primitives with exact signed distance and gradient. The ground truth of tests,
// scenarios and simulation, and the content of the `analytic_field` plugin.
//
// A world is written in YAML as a list of primitives (all lengths metres):
//
//   world:
//     - {type: sphere,   centre: [x, y, z], radius: r}
//     - {type: box,      centre: [x, y, z], size: [sx, sy, sz]}          # axis-aligned
//     - {type: cylinder, centre: [x, y, z], radius: r, height: h}        # axis along z
//     - {type: plane,    point: [x, y, z], normal: [nx, ny, nz]}         # solid behind the normal
//
// Any primitive may say `mapped: false` (default true): it is part of the ground truth but left
// out of the prior map (World::prior_map), the paper's "unmapped obstacle" that a flight has to
// discover with its sensor.
//
// The distance of a world is the minimum over its primitives (a union of solids), negative inside.

#include "c3to/types.hpp"

#include <string>
#include <vector>

namespace c3to {

struct Primitive {
  enum class Type { kSphere, kBox, kCylinder, kPlane };
  Type type = Type::kSphere;
  Vec3 centre = Vec3::Zero();  ///< sphere, box, cylinder centre; a point on a plane
  Vec3 size = Vec3::Zero();    ///< box edge lengths
  Vec3 normal = Vec3::UnitZ(); ///< plane normal (unit), pointing into free space
  double radius = 0.0;         ///< sphere, cylinder
  double height = 0.0;         ///< cylinder
  bool mapped = true;          ///< false: missing from the prior map (still in the ground truth)

  /// Exact signed distance at `p`; writes the unit gradient when `gradient` is non-null.
  double distance(const Vec3& p, Vec3* gradient = nullptr) const;
  /// A box containing the solid, clipped for planes to +-`plane_extent` around their point.
  Aabb bounds(double plane_extent = 50.0) const;
  const char* type_name() const;
};

class World {
 public:
  World() = default;
  explicit World(std::vector<Primitive> primitives) : primitives_(std::move(primitives)) {}

  /// Exact signed distance (minimum over primitives; +infinity for an empty world).
  double distance(const Vec3& p, Vec3* gradient = nullptr) const;
  const std::vector<Primitive>& primitives() const { return primitives_; }
  void add(const Primitive& primitive) { primitives_.push_back(primitive); }
  /// Union of the primitives' bounds (planes clipped as in Primitive::bounds).
  Aabb bounds() const;
  /// The primitives with `mapped` set: what the prior map knows.
  World prior_map() const;

 private:
  std::vector<Primitive> primitives_;
};

/// Exact first intersection of the ray origin + t * direction, t in [0, max_range], with the
/// union of the world's solids. `direction` must be unit length. Returns true and writes the
/// range t of the first point inside a solid; a ray starting inside a solid hits at t = 0.
bool cast_ray(const World& world, const Vec3& origin, const Vec3& direction, double max_range, double* range);

/// Reads the `world:` list of a YAML file (a scenario or a world file). Throws c3to::Error naming
/// the file, line and column, and the key, for anything malformed.
World load_world_file(const std::string& path);
/// The same from YAML text; `origin` names it in messages.
World parse_world(const std::string& yaml_text, const std::string& origin);
/// The world as YAML text (`world:` list) that parse_world reads back exactly (17 digits).
std::string world_yaml(const World& world);
/// Writes world_yaml(world) to `path`; throws c3to::Error naming the file when it cannot.
void save_world_file(const World& world, const std::string& path);

}  // namespace c3to
