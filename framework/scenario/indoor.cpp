// generate_indoor: a seeded floor of rooms along a corridor, for flights and benchmarks. This
// file draws the plan (rooms, doors) and builds the walls; indoor_mission.cpp the mission on it.

#include "indoor_floor.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace c3to {
namespace indoor {
namespace {

/// A room's chance of a door to the corridor (others reach it through a neighbour, and the
/// connectivity step adds the door where nothing else reaches a room).
constexpr double kCorridorDoorProbability = 0.7;
/// A door's edge stays this far from the room's corners (m), so jambs are real wall pieces.
constexpr double kJamb = 0.4;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_options(const IndoorOptions& o) {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw Error("indoor: " + what);
  };
  const double clear = o.robot_radius + 0.2;  // the clearance every waypoint keeps
  check(o.robot_radius > 0.0 && o.robot_radius <= 1.0, "'robot_radius' must be in (0, 1] m, got " + num(o.robot_radius));
  check(o.rooms >= 2 && o.rooms <= 40, "'rooms' must be a whole number in [2, 40], got " + std::to_string(o.rooms));
  check(o.wall_thickness > 0.0 && o.wall_thickness <= 1.0, "'wall_thickness' must be in (0, 1] m, got " + num(o.wall_thickness));
  check(o.min_door_width >= 0.8 && o.min_door_width >= 2.0 * clear,
        "'door_width' [min, max]: min must be >= 0.8 m and >= 2 (robot_radius + 0.2) = " + num(2.0 * clear) +
            " m so that the door centre keeps the clearance, got " + num(o.min_door_width));
  check(o.max_door_width >= o.min_door_width, "'door_width' [min, max] must have min <= max, got [" +
                                                  num(o.min_door_width) + ", " + num(o.max_door_width) + "]");
  check(o.min_room_size >= 2.5 && o.min_room_size >= o.max_door_width + 2.0 * kJamb,
        "'room_size' [min, max]: min must be >= 2.5 m and >= the widest door + 0.8 m = " +
            num(o.max_door_width + 2.0 * kJamb) + " m, got " + num(o.min_room_size));
  check(o.max_room_size >= o.min_room_size && o.max_room_size <= 30.0,
        "'room_size' [min, max] must have min <= max <= 30 m, got [" + num(o.min_room_size) + ", " + num(o.max_room_size) + "]");
  check(o.corridor_width >= 2.0 * clear && o.corridor_width <= 10.0,
        "'corridor_width' must be in [2 (robot_radius + 0.2), 10] = [" + num(2.0 * clear) + ", 10] m, got " + num(o.corridor_width));
  check(o.flight_height >= clear, "'flight_height' must be >= robot_radius + 0.2 = " + num(clear) + " m, got " + num(o.flight_height));
  check(o.door_height > o.flight_height + clear,
        "'door_height' must be > flight_height + robot_radius + 0.2 = " + num(o.flight_height + clear) + " m, got " + num(o.door_height));
  check(o.ceiling_height >= o.door_height && o.ceiling_height <= 10.0,
        "'ceiling_height' must be in [door_height, 10] = [" + num(o.door_height) + ", 10] m, got " + num(o.ceiling_height));
  check(o.low_ceiling_height >= o.door_height && o.low_ceiling_height <= o.ceiling_height,
        "'low_ceiling_height' must be in [door_height, ceiling_height] = [" + num(o.door_height) + ", " +
            num(o.ceiling_height) + "] m, got " + num(o.low_ceiling_height));
  const std::pair<const char*, double> probabilities[] = {{"low_ceiling_probability", o.low_ceiling_probability},
                                                          {"overhang_probability", o.overhang_probability},
                                                          {"pillar_fraction", o.pillar_fraction},
                                                          {"loop_probability", o.loop_probability},
                                                          {"room_door_probability", o.room_door_probability},
                                                          {"furniture_density", o.furniture_density}};
  for (const auto& [key, value] : probabilities) {
    check(value >= 0.0 && value <= 1.0, std::string("'") + key + "' must be in [0, 1], got " + num(value));
  }
  check(o.unmapped >= 0 && o.unmapped <= 20, "'unmapped' must be a whole number in [0, 20], got " + std::to_string(o.unmapped));
  check(o.path_spacing > 0.0 && o.path_spacing <= 0.5, "'path_spacing' must be in (0, 0.5] m, got " + num(o.path_spacing));
}

bool bernoulli(Rng& rng, double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }
int uniform_int(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

/// A wall's mid-plane segment: along `axis` (0: x, 1: y) from `from` to `to` at the other
/// coordinate `fixed`, with the doors whose centre lies on it cut out (and a lintel over each).
void add_wall(const Floor& f, int axis, double fixed, double from, double to, std::vector<Part>& parts) {
  const IndoorOptions& o = f.options;
  const double t = o.wall_thickness;
  const int across = 1 - axis;
  std::vector<std::pair<double, double>> openings;  // along-axis [lo, hi]
  for (const IndoorDoor& d : f.doors) {
    if (std::abs(d.normal[across]) > 0.5 && std::abs(d.centre[across] - fixed) < 1e-9 && d.centre[axis] > from &&
        d.centre[axis] < to) {
      openings.emplace_back(d.centre[axis] - 0.5 * d.width, d.centre[axis] + 0.5 * d.width);
    }
  }
  std::sort(openings.begin(), openings.end());
  auto piece = [&](double lo, double hi, double z0, double z1) {
    if (hi - lo <= 1e-9) return;
    Vec3 a, b;
    a[axis] = lo, b[axis] = hi;
    a[across] = fixed - 0.5 * t, b[across] = fixed + 0.5 * t;
    a.z() = z0, b.z() = z1;
    parts.push_back({box_between(a, b), false});
  };
  double at = from - 0.5 * t;  // the ends reach over the crossing walls: closed corners
  for (const auto& [lo, hi] : openings) {
    piece(at, lo, 0.0, o.ceiling_height);
    piece(lo, hi, o.door_height, o.ceiling_height);
    at = hi;
  }
  piece(at, to + 0.5 * t, 0.0, o.ceiling_height);
}

}  // namespace

Primitive box_between(const Vec3& lo, const Vec3& hi, bool mapped) {
  Primitive p;
  p.type = Primitive::Type::kBox;
  p.centre = 0.5 * (lo + hi);
  p.size = hi - lo;
  p.mapped = mapped;
  return p;
}

int Floor::room_at(int row, int column) const {
  if (column < 0) return -1;
  const int south = columns;
  if (row < 0) return column < south ? column : -1;
  const int north = static_cast<int>(rooms.size()) - south;
  return column < north ? south + column : -1;
}

int Floor::row_length(int row) const {
  return row < 0 ? columns : static_cast<int>(rooms.size()) - columns;
}

int Floor::door_between(int a, int b) const {
  for (std::size_t k = 0; k < doors.size(); ++k) {
    const IndoorDoor& d = doors[k];
    if ((d.room_a == a && d.room_b == b) || (d.room_a == b && d.room_b == a)) return static_cast<int>(k);
  }
  return -1;
}

Vec3 Floor::inner_point(int node, int k) const {
  const IndoorDoor& d = doors[static_cast<std::size_t>(k)];
  if (node == kCorridor) return Vec3(d.centre.x(), 0.5 * (corridor.min.y() + corridor.max.y()), d.centre.z());
  const Vec3 into = node == d.room_b ? d.normal : Vec3(-d.normal);
  const int axis = std::abs(d.normal.x()) > 0.5 ? 0 : 1;
  const double depth = rooms[static_cast<std::size_t>(node)].interior.size()[axis];
  // Far enough in to turn with the clearance to the door's wall, but not past the middle.
  const double inset = std::min(std::max(0.8, options.robot_radius + 0.3), 0.5 * depth);
  return d.centre + into * (0.5 * options.wall_thickness + inset);
}

Vec3 Floor::room_centre(int room) const {
  Vec3 c = rooms[static_cast<std::size_t>(room)].interior.centre();
  c.z() = options.flight_height;
  return c;
}

Floor draw_floor(const IndoorOptions& o, Rng& rng) {
  Floor f;
  f.options = o;
  f.columns = (o.rooms + 1) / 2;
  const double t = o.wall_thickness, half = 0.5 * o.corridor_width, h = o.ceiling_height;
  std::uniform_real_distribution<double> size(o.min_room_size, o.max_room_size);
  f.grid_x.push_back(0.0);
  for (int c = 0; c < f.columns; ++c) f.grid_x.push_back(f.grid_x.back() + size(rng) + t);
  const double south_depth = size(rng), north_depth = size(rng);
  f.corridor = Aabb{Vec3(0.5 * t, -half, 0.0), Vec3(f.grid_x.back() - 0.5 * t, half, h)};
  f.south_wall_y = -half - 1.5 * t - south_depth;
  f.north_wall_y = half + 1.5 * t + north_depth;
  for (int row : {-1, 1}) {
    const int count = row < 0 ? f.columns : o.rooms - f.columns;
    const double y_near = row < 0 ? -half - t : half + t;
    const double y_far = row < 0 ? y_near - south_depth : y_near + north_depth;
    for (int c = 0; c < count; ++c) {
      Room r;
      r.row = row;
      r.column = c;
      r.interior = Aabb{Vec3(f.grid_x[c] + 0.5 * t, std::min(y_near, y_far), 0.0),
                        Vec3(f.grid_x[c + 1] - 0.5 * t, std::max(y_near, y_far), h)};
      f.rooms.push_back(r);
    }
  }
  return f;
}

MissionPlan draw_mission(const Floor& f, Rng& rng) {
  MissionPlan m;
  std::vector<int> rows;
  for (int row : {-1, 1}) {
    if (f.row_length(row) >= 3) rows.push_back(row);
  }
  m.loop = bernoulli(rng, f.options.loop_probability) && !rows.empty();
  if (!m.loop) {
    m.start = uniform_int(rng, 0, static_cast<int>(f.rooms.size()) - 1);
    return m;
  }
  const int row = rows[static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(rows.size()) - 1))];
  const int length = f.row_length(row);
  const int a = uniform_int(rng, 0, length - 3);
  const int far = uniform_int(rng, a + 2, length - 1);
  m.start = f.room_at(row, a);
  m.far = f.room_at(row, far);
  m.goal = f.room_at(row, a + 1);
  return m;
}

void draw_doors(Floor& f, const MissionPlan& m, Rng& rng) {
  const IndoorOptions& o = f.options;
  const int count = static_cast<int>(f.rooms.size());
  std::vector<bool> to_corridor(count), to_east(count);
  auto east_of = [&](int i) { return f.room_at(f.rooms[i].row, f.rooms[i].column + 1); };
  auto west_of = [&](int i) { return f.room_at(f.rooms[i].row, f.rooms[i].column - 1); };
  for (int i = 0; i < count; ++i) {
    to_corridor[i] = bernoulli(rng, kCorridorDoorProbability);
    to_east[i] = east_of(i) >= 0 && bernoulli(rng, o.room_door_probability);
  }
  std::vector<bool> chain(count, false);  // the loop's way back, room to room
  if (m.loop) {
    to_corridor[m.start] = to_corridor[m.far] = true;
    to_east[m.start] = false;  // else the way back would be one door from the start
    for (int i = m.goal; i != m.far; i = east_of(i)) to_east[i] = chain[i] = true;
    chain[m.far] = true;
  }
  // A dead end: one room keeps only its corridor door.
  std::vector<int> candidates;
  for (int i = 0; i < count; ++i) {
    if (!chain[i]) candidates.push_back(i);
  }
  const int dead = candidates[static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(candidates.size()) - 1))];
  to_corridor[dead] = true;
  to_east[dead] = false;
  if (west_of(dead) >= 0) to_east[west_of(dead)] = false;
  // Every room reachable from the corridor: the first unreached one gets a corridor door.
  for (;;) {
    std::vector<bool> reached(to_corridor);
    for (bool grew = true; grew;) {
      grew = false;
      for (int i = 0; i < count; ++i) {
        const int e = to_east[i] ? east_of(i) : -1;
        if (e >= 0 && reached[i] != reached[e]) reached[i] = reached[e] = grew = true;
      }
    }
    const auto missing = std::find(reached.begin(), reached.end(), false);
    if (missing == reached.end()) break;
    to_corridor[missing - reached.begin()] = true;
  }

  std::uniform_real_distribution<double> width(o.min_door_width, o.max_door_width);
  const double t = o.wall_thickness, half = 0.5 * o.corridor_width;
  auto along = [&](double lo, double hi, double w) {
    return std::uniform_real_distribution<double>(lo + 0.5 * w + kJamb, hi - 0.5 * w - kJamb)(rng);
  };
  for (int i = 0; i < count; ++i) {
    const Room& r = f.rooms[i];
    if (to_corridor[i]) {
      IndoorDoor d;
      d.width = width(rng);
      d.centre = Vec3(along(r.interior.min.x(), r.interior.max.x(), d.width), r.row * (half + 0.5 * t), o.flight_height);
      d.normal = Vec3::UnitY();
      d.room_a = r.row < 0 ? i : kCorridor;
      d.room_b = r.row < 0 ? kCorridor : i;
      f.doors.push_back(d);
    }
    if (to_east[i]) {
      IndoorDoor d;
      d.width = width(rng);
      d.centre = Vec3(f.grid_x[r.column + 1], along(r.interior.min.y(), r.interior.max.y(), d.width), o.flight_height);
      d.normal = Vec3::UnitX();
      d.room_a = i;
      d.room_b = east_of(i);
      f.doors.push_back(d);
    }
  }
}

void add_structure(const Floor& f, std::vector<Part>& parts) {
  const IndoorOptions& o = f.options;
  const double t = o.wall_thickness, half = 0.5 * o.corridor_width, h = o.ceiling_height;
  const int north = f.row_length(1);
  const double x_end = f.grid_x.back();
  const double north_edge = north > 0 ? f.north_wall_y : half + 0.5 * t;
  // Slabs under the floor and over the ceiling, over the whole plan.
  parts.push_back({box_between(Vec3(-0.5 * t, f.south_wall_y - 0.5 * t, -t), Vec3(x_end + 0.5 * t, north_edge + 0.5 * t, 0.0)), false});
  parts.push_back({box_between(Vec3(-0.5 * t, f.south_wall_y - 0.5 * t, h), Vec3(x_end + 0.5 * t, north_edge + 0.5 * t, h + t)), false});
  // Along x: the corridor's walls (the room doors), the outer walls.
  add_wall(f, 0, -(half + 0.5 * t), 0.0, x_end, parts);
  add_wall(f, 0, half + 0.5 * t, 0.0, x_end, parts);
  add_wall(f, 0, f.south_wall_y, 0.0, x_end, parts);
  if (north > 0) add_wall(f, 0, f.north_wall_y, 0.0, f.grid_x[north], parts);
  // Along y: the end walls (the corridor ends there: its dead ends) and the partitions.
  add_wall(f, 1, 0.0, f.south_wall_y, north_edge, parts);
  add_wall(f, 1, x_end, f.south_wall_y, north == f.columns ? f.north_wall_y : half + 0.5 * t, parts);
  for (int c = 1; c < f.columns; ++c) add_wall(f, 1, f.grid_x[c], f.south_wall_y, -(half + 0.5 * t), parts);
  for (int c = 1; c <= north && c < f.columns; ++c) add_wall(f, 1, f.grid_x[c], half + 0.5 * t, f.north_wall_y, parts);
}

}  // namespace indoor

IndoorLayout generate_indoor_layout(const IndoorOptions& o) {
  indoor::check_options(o);
  indoor::Rng rng(o.seed);
  indoor::Floor floor = indoor::draw_floor(o, rng);
  const indoor::MissionPlan mission = indoor::draw_mission(floor, rng);
  indoor::draw_doors(floor, mission, rng);
  std::vector<indoor::Part> parts;
  indoor::add_structure(floor, parts);
  indoor::Route route = indoor::plan_route(floor, mission);

  IndoorLayout layout;
  layout.loop = mission.loop;
  layout.unmapped = indoor::add_unmapped(floor, route, parts, rng);
  layout.path.waypoints = indoor::densify(route.anchors, o.path_spacing);
  // Furniture keeps the clearance along the whole polyline, not only at the waypoints.
  indoor::furnish(floor, indoor::densify(route.anchors, 0.1), parts, rng);
  layout.repaired = indoor::repair(floor, layout.path.waypoints, parts);
  layout.doors = floor.doors;
  layout.path_doors = route.doors;

  Scenario& s = layout.scenario;
  s.name = "indoor_seed_" + std::to_string(o.seed);
  std::ostringstream description;
  description << "indoor floor: " << o.rooms << " rooms, " << floor.doors.size() << " doors, "
              << (mission.loop ? "a loop mission" : "a mission") << " through " << route.doors.size() << " doors, "
              << layout.unmapped << " unmapped obstacles";
  s.description = description.str();
  s.robot_radius = o.robot_radius;
  s.start = layout.path.waypoints.front();
  s.goal = layout.path.waypoints.back();
  s.goal_only = o.goal_only;
  if (!o.goal_only) s.path = layout.path;
  for (const indoor::Part& p : parts) s.world.add(p.primitive);
  return layout;
}

Scenario generate_indoor(const IndoorOptions& options) { return generate_indoor_layout(options).scenario; }

}  // namespace c3to
