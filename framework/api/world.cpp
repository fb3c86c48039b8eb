#include "c3to/world.hpp"

#include <cstdio>
#include <fstream>

#include "c3to/error.hpp"
#include "yaml_read.hpp"

#include <cmath>
#include <limits>

namespace c3to {

double Primitive::distance(const Vec3& p, Vec3* gradient) const {
  switch (type) {
    case Type::kSphere: {
      const Vec3 d = p - centre;
      const double n = d.norm();
      if (gradient) *gradient = n > 0.0 ? Vec3(d / n) : Vec3::UnitZ();
      return n - radius;
    }
    case Type::kPlane: {
      if (gradient) *gradient = normal;
      return normal.dot(p - centre);
    }
    case Type::kBox: {
      const Vec3 half = 0.5 * size;
      const Vec3 local = p - centre;
      const Vec3 q = local.cwiseAbs() - half;
      const Vec3 outside = q.cwiseMax(0.0);
      const double outside_norm = outside.norm();
      if (outside_norm > 0.0) {
        if (gradient) *gradient = outside.cwiseProduct(local.cwiseSign()) / outside_norm;
        return outside_norm;
      }
      // Inside: the nearest face is the axis with the largest (least negative) q.
      int axis = 0;
      q.maxCoeff(&axis);
      if (gradient) {
        *gradient = Vec3::Zero();
        (*gradient)[axis] = local[axis] >= 0.0 ? 1.0 : -1.0;
      }
      return q[axis];
    }
    case Type::kCylinder: {
      const Vec3 local = p - centre;
      const double radial = std::hypot(local.x(), local.y());
      const double dr = radial - radius;
      const double dz = std::abs(local.z()) - 0.5 * height;
      const Vec3 radial_dir = radial > 0.0 ? Vec3(local.x() / radial, local.y() / radial, 0.0) : Vec3::UnitX();
      const Vec3 axial_dir(0.0, 0.0, local.z() >= 0.0 ? 1.0 : -1.0);
      if (dr > 0.0 && dz > 0.0) {
        const double n = std::hypot(dr, dz);
        if (gradient) *gradient = (dr * radial_dir + dz * axial_dir) / n;
        return n;
      }
      if (dr >= dz) {
        if (gradient) *gradient = radial_dir;
        return dr;
      }
      if (gradient) *gradient = axial_dir;
      return dz;
    }
  }
  return std::numeric_limits<double>::infinity();
}

Aabb Primitive::bounds(double plane_extent) const {
  switch (type) {
    case Type::kSphere: return Aabb{centre.array() - radius, centre.array() + radius};
    case Type::kBox: return Aabb::from_centre(centre, size);
    case Type::kCylinder: return Aabb::from_centre(centre, Vec3(2 * radius, 2 * radius, height));
    case Type::kPlane: return Aabb::from_centre(centre, Vec3::Constant(2 * plane_extent));
  }
  return Aabb{};
}

const char* Primitive::type_name() const {
  switch (type) {
    case Type::kSphere: return "sphere";
    case Type::kBox: return "box";
    case Type::kCylinder: return "cylinder";
    case Type::kPlane: return "plane";
  }
  return "?";
}

double World::distance(const Vec3& p, Vec3* gradient) const {
  double best = std::numeric_limits<double>::infinity();
  Vec3 g;
  for (const auto& primitive : primitives_) {
    const double d = primitive.distance(p, gradient ? &g : nullptr);
    if (d < best) {
      best = d;
      if (gradient) *gradient = g;
    }
  }
  if (gradient && primitives_.empty()) *gradient = Vec3::Zero();
  return best;
}

Aabb World::bounds() const {
  Aabb box;
  for (const auto& primitive : primitives_) {
    const Aabb b = primitive.bounds();
    box.extend(b.min);
    box.extend(b.max);
  }
  return box;
}

World World::prior_map() const {
  World prior;
  for (const Primitive& p : primitives_) {
    if (p.mapped) prior.add(p);
  }
  return prior;
}

namespace {

double positive(const YAML::Node& node, const std::string& file, const std::string& context) {
  const double v = yaml::read_double(node, file, context);
  if (v <= 0.0) throw Error(yaml::where(file, node) + ": '" + context + "' must be > 0, got " + node.Scalar());
  return v;
}

Primitive read_primitive(const YAML::Node& node, const std::string& file, const std::string& context) {
  yaml::require_map(node, file, context);
  Primitive p;
  const std::string type = yaml::read_string(yaml::child(node, "type", file, context, true), file, context + ".type");
  auto need = [&](const char* key) { return yaml::child(node, key, file, context, true); };
  if (type == "sphere") {
    yaml::reject_unknown_keys(node, {"type", "centre", "radius", "mapped"}, file, context);
    p.type = Primitive::Type::kSphere;
    p.centre = yaml::read_vec3(need("centre"), file, context + ".centre");
    p.radius = positive(need("radius"), file, context + ".radius");
  } else if (type == "box") {
    yaml::reject_unknown_keys(node, {"type", "centre", "size", "mapped"}, file, context);
    p.type = Primitive::Type::kBox;
    p.centre = yaml::read_vec3(need("centre"), file, context + ".centre");
    p.size = yaml::read_vec3(need("size"), file, context + ".size");
    if ((p.size.array() <= 0.0).any()) {
      throw Error(yaml::where(file, node["size"]) + ": '" + context + ".size' must be three lengths > 0");
    }
  } else if (type == "cylinder") {
    yaml::reject_unknown_keys(node, {"type", "centre", "radius", "height", "mapped"}, file, context);
    p.type = Primitive::Type::kCylinder;
    p.centre = yaml::read_vec3(need("centre"), file, context + ".centre");
    p.radius = positive(need("radius"), file, context + ".radius");
    p.height = positive(need("height"), file, context + ".height");
  } else if (type == "plane") {
    yaml::reject_unknown_keys(node, {"type", "point", "normal", "mapped"}, file, context);
    p.type = Primitive::Type::kPlane;
    p.centre = yaml::read_vec3(need("point"), file, context + ".point");
    const Vec3 n = yaml::read_vec3(need("normal"), file, context + ".normal");
    if (n.norm() < 1e-9) throw Error(yaml::where(file, node["normal"]) + ": '" + context + ".normal' must be non-zero");
    p.normal = n.normalized();
  } else {
    std::string message = "'" + context + ".type' must be one of: sphere, box, cylinder, plane; got '" + type + "'";
    const std::string s = closest_name(type, {"sphere", "box", "cylinder", "plane"});
    if (!s.empty()) message += "; did you mean '" + s + "'?";
    throw Error(yaml::where(file, node["type"]) + ": " + message);
  }
  if (const YAML::Node mapped = node["mapped"]) {
    if (!mapped.IsScalar() || (mapped.Scalar() != "true" && mapped.Scalar() != "false")) {
      throw Error(yaml::where(file, mapped) + ": '" + context + ".mapped' must be true or false");
    }
    p.mapped = mapped.Scalar() == "true";
  }
  return p;
}

World read_world(const YAML::Node& root, const std::string& file) {
  yaml::require_map(root, file, "");
  const YAML::Node list = yaml::child(root, "world", file, "", true);
  if (!list.IsSequence()) throw Error(yaml::where(file, list) + ": 'world' must be a list of primitives");
  World world;
  for (std::size_t i = 0; i < list.size(); ++i) {
    world.add(read_primitive(list[i], file, "world[" + std::to_string(i) + "]"));
  }
  return world;
}

}  // namespace

std::string world_yaml(const World& world) {
  auto vec = [](const Vec3& v) {
    char text[128];
    std::snprintf(text, sizeof(text), "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
    return std::string(text);
  };
  auto num = [](double v) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", v);
    return std::string(text);
  };
  // An empty block would read back as null, not as the empty list.
  if (world.primitives().empty()) return "world: []\n";
  std::string out = "world:\n";
  for (const Primitive& p : world.primitives()) {
    out += std::string("  - {type: ") + p.type_name();
    switch (p.type) {
      case Primitive::Type::kSphere: out += ", centre: " + vec(p.centre) + ", radius: " + num(p.radius); break;
      case Primitive::Type::kBox: out += ", centre: " + vec(p.centre) + ", size: " + vec(p.size); break;
      case Primitive::Type::kCylinder:
        out += ", centre: " + vec(p.centre) + ", radius: " + num(p.radius) + ", height: " + num(p.height);
        break;
      case Primitive::Type::kPlane: out += ", point: " + vec(p.centre) + ", normal: " + vec(p.normal); break;
    }
    out += p.mapped ? "}\n" : ", mapped: false}\n";
  }
  return out;
}

void save_world_file(const World& world, const std::string& path) {
  std::ofstream out(path);
  out << world_yaml(world);
  if (!out) throw Error(path + ": cannot write the world file");
}

World load_world_file(const std::string& path) { return read_world(yaml::load_file(path), path); }

World parse_world(const std::string& yaml_text, const std::string& origin) {
  return read_world(yaml::load_text(yaml_text, origin), origin);
}

}  // namespace c3to
