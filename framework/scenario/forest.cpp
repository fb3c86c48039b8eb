// generate_forest: a seeded random forest of poles for flights and benchmarks.

#include "c3to/error.hpp"
#include "c3to/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace c3to {

namespace {

/// Distance in the xy-plane between two points.
double xy_distance(const Vec3& p, const Vec3& a) { return (p - a).head<2>().norm(); }

}  // namespace

Scenario generate_forest(const ForestOptions& o) {
  auto check = [](bool ok, const char* what) {
    if (!ok) throw Error(std::string("forest: ") + what);
  };
  check(o.density > 0.0 && std::isfinite(o.density), "density must be > 0 (poles per square metre)");
  check(o.min_radius > 0.0 && o.max_radius >= o.min_radius, "pole radii must be 0 < min <= max");
  check(o.height > 0.0, "height must be > 0");
  check(o.keep_clear >= 0.0, "keep_clear must be >= 0");
  check(o.path_spacing > 0.0, "path_spacing must be > 0");
  check(o.min_gap >= 0.0 && std::isfinite(o.min_gap), "min_gap must be >= 0 (metres between pole surfaces)");
  check((o.area_max.head<2>().array() > o.area_min.head<2>().array()).all(), "area must have min < max in x and y");
  check(o.start.allFinite() && o.goal.allFinite() && (o.goal - o.start).norm() > 0.0,
        "start and goal must be finite and distinct");

  Scenario s;
  s.name = "forest_seed_" + std::to_string(o.seed);
  s.description = "random forest: " + std::to_string(o.density) + " poles/m^2, radii " + std::to_string(o.min_radius) +
                  "-" + std::to_string(o.max_radius) + " m";
  s.start = o.start;
  if (o.floor) {
    Primitive floor;
    floor.type = Primitive::Type::kPlane;
    floor.centre = Vec3::Zero();
    floor.normal = Vec3::UnitZ();
    s.world.add(floor);
  }

  // Pole count from the density; positions by rejection, so the start and the goal stay free.
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> ux(o.area_min.x(), o.area_max.x()), uy(o.area_min.y(), o.area_max.y()),
      ur(o.min_radius, o.max_radius);
  const Vec3 size = o.area_max - o.area_min;
  const double poles = o.density * size.x() * size.y();
  check(poles <= 10000.0, ("density x area asks for " + std::to_string(std::lround(poles)) +
                           " poles, more than 10000 (density is poles per square metre)").c_str());
  const int count = static_cast<int>(std::lround(poles));
  std::vector<Primitive> placed;
  for (int i = 0, attempts = 0; i < count && attempts < 100 * (count + 1); ++attempts) {
    Primitive pole;
    pole.type = Primitive::Type::kCylinder;
    pole.centre = Vec3(ux(rng), uy(rng), 0.5 * o.height);
    pole.radius = ur(rng);
    pole.height = o.height;
    pole.mapped = false;  // the forest is unknown before the flight
    const double margin = pole.radius + o.keep_clear;
    if (xy_distance(pole.centre, o.start) < margin || xy_distance(pole.centre, o.goal) < margin) continue;
    const auto too_close = [&](const Primitive& other) {
      return xy_distance(pole.centre, other.centre) < pole.radius + other.radius + o.min_gap;
    };
    if (o.min_gap > 0.0 && std::any_of(placed.begin(), placed.end(), too_close)) continue;  // else poles may overlap
    placed.push_back(pole);
    s.world.add(pole);
    ++i;
  }
  const double length = (o.goal - o.start).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / o.path_spacing)));
  for (int k = 0; k <= steps; ++k) {
    s.path.waypoints.push_back(o.start + (o.goal - o.start) * (static_cast<double>(k) / steps));
  }
  return s;
}

}  // namespace c3to
