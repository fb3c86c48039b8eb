// The mission on a generated indoor floor: the route through the doors, the unmapped obstacles
// on it, the furniture beside it and the clearance check (indoor_floor.hpp).

#include "indoor_floor.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace c3to::indoor {
namespace {

bool bernoulli(Rng& rng, double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }
double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

int other_side(const IndoorDoor& d, int node) { return d.room_a == node ? d.room_b : d.room_a; }
bool touches(const IndoorDoor& d, int node) { return d.room_a == node || d.room_b == node; }

/// `p` lies within `box` shrunk by `margin` in x and y.
bool inside_xy(const Aabb& box, const Vec3& p, double margin) {
  return p.x() >= box.min.x() + margin && p.x() <= box.max.x() - margin && p.y() >= box.min.y() + margin &&
         p.y() <= box.max.y() - margin;
}

bool overlaps_xy(const Aabb& a, const Aabb& b) {
  return a.min.x() < b.max.x() && b.min.x() < a.max.x() && a.min.y() < b.max.y() && b.min.y() < a.max.y();
}

/// The doors from `start` to the room farthest from it along the doors (Dijkstra over door
/// centres: a state is a door and the side it was crossed to), the shortest way there.
std::vector<int> farthest_room_route(const Floor& f, int start, int& goal) {
  const std::vector<IndoorDoor>& doors = f.doors;
  const std::size_t states = 2 * doors.size();
  auto node_of = [&](std::size_t s) { return s % 2 ? doors[s / 2].room_b : doors[s / 2].room_a; };
  auto state = [&](std::size_t k, int node) { return 2 * k + (doors[k].room_b == node ? 1 : 0); };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(states, inf);
  std::vector<int> previous(states, -1);
  std::vector<bool> done(states, false);
  for (std::size_t k = 0; k < doors.size(); ++k) {
    if (touches(doors[k], start)) dist[state(k, other_side(doors[k], start))] = (doors[k].centre - f.room_centre(start)).norm();
  }
  for (;;) {
    std::size_t s = states;
    for (std::size_t i = 0; i < states; ++i) {
      if (!done[i] && dist[i] < inf && (s == states || dist[i] < dist[s])) s = i;
    }
    if (s == states) break;
    done[s] = true;
    const int node = node_of(s);
    for (std::size_t j = 0; j < doors.size(); ++j) {
      if (j == s / 2 || !touches(doors[j], node)) continue;
      const std::size_t next = state(j, other_side(doors[j], node));
      const double d = dist[s] + (doors[j].centre - doors[s / 2].centre).norm();
      if (d < dist[next]) dist[next] = d, previous[next] = static_cast<int>(s);
    }
  }
  // Each room's shortest arrival (to its centre), then the room whose arrival is the longest.
  std::vector<double> arrival(f.rooms.size(), inf);
  std::vector<int> via(f.rooms.size(), -1);
  for (std::size_t s = 0; s < states; ++s) {
    const int node = node_of(s);
    if (node == kCorridor || node == start || dist[s] == inf) continue;
    const double total = dist[s] + (doors[s / 2].centre - f.room_centre(node)).norm();
    if (total < arrival[static_cast<std::size_t>(node)]) arrival[static_cast<std::size_t>(node)] = total, via[static_cast<std::size_t>(node)] = static_cast<int>(s);
  }
  int best_state = -1;
  double best = -1.0;
  for (std::size_t room = 0; room < f.rooms.size(); ++room) {
    if (via[room] >= 0 && arrival[room] > best) best = arrival[room], best_state = via[room];
  }
  if (best_state < 0) throw Error("indoor: no room is reachable from the start room (a generator bug)");
  goal = node_of(static_cast<std::size_t>(best_state));
  std::vector<int> route;
  for (int s = best_state; s >= 0; s = previous[static_cast<std::size_t>(s)]) route.push_back(s / 2);
  std::reverse(route.begin(), route.end());
  return route;
}

/// A corner of the room (kept `margin` from its walls) chosen by `better(a, b)`: the mission's
/// start and goal, far from the door they leave or enter by, so that the room's stretch of the
/// path is long enough for an unmapped obstacle.
template <class Better>
Vec3 room_corner(const Floor& f, int room, double margin, Better better) {
  const Aabb& box = f.rooms[static_cast<std::size_t>(room)].interior;
  Vec3 best = f.room_centre(room);
  if (box.size().x() < 2.0 * margin || box.size().y() < 2.0 * margin) return best;
  bool first = true;
  for (double x : {box.min.x() + margin, box.max.x() - margin}) {
    for (double y : {box.min.y() + margin, box.max.y() - margin}) {
      const Vec3 c(x, y, f.options.flight_height);
      if (first || better(c, best)) best = c;
      first = false;
    }
  }
  return best;
}

}  // namespace

Route plan_route(const Floor& f, const MissionPlan& m) {
  Route r;
  if (m.loop) {
    // Out through the corridor, back room to room: the two legs never share a space.
    r.doors.push_back(f.door_between(m.start, kCorridor));
    r.doors.push_back(f.door_between(kCorridor, m.far));
    for (int i = m.far; i != m.goal;) {
      const int west = f.room_at(f.rooms[static_cast<std::size_t>(i)].row, f.rooms[static_cast<std::size_t>(i)].column - 1);
      r.doors.push_back(f.door_between(west, i));
      i = west;
    }
    r.goal = m.goal;
  } else {
    r.doors = farthest_room_route(f, m.start, r.goal);
  }
  if (r.doors.empty() || std::find(r.doors.begin(), r.doors.end(), -1) != r.doors.end()) {
    throw Error("indoor: the mission needs a door the floor lacks (a generator bug)");
  }
  // Start and goal: corners of their rooms far from the first and last door (a loop's goal: its
  // room's corner nearest the start).
  const double margin = f.options.robot_radius + 0.7;
  const Vec3 exit = f.inner_point(m.start, r.doors.front()), entry = f.inner_point(r.goal, r.doors.back());
  const Vec3 start = room_corner(f, m.start, margin, [&](const Vec3& a, const Vec3& b) {
    return (a - exit).norm() > (b - exit).norm();
  });
  const Vec3 goal = room_corner(f, r.goal, margin, [&](const Vec3& a, const Vec3& b) {
    return m.loop ? (a - start).norm() < (b - start).norm() : (a - entry).norm() > (b - entry).norm();
  });
  int node = m.start;
  r.anchors.push_back(start);
  for (int k : r.doors) {
    const int next = other_side(f.doors[static_cast<std::size_t>(k)], node);
    // Straight through the door: turn at the inner points either side of it.
    r.anchors.push_back(f.inner_point(node, k));
    r.segment_space.push_back(node);
    r.anchors.push_back(f.doors[static_cast<std::size_t>(k)].centre);
    r.segment_space.push_back(kThroughDoor);
    r.anchors.push_back(f.inner_point(next, k));
    r.segment_space.push_back(kThroughDoor);
    node = next;
  }
  r.anchors.push_back(goal);
  r.segment_space.push_back(node);
  return r;
}

int add_unmapped(const Floor& f, Route& route, std::vector<Part>& parts, Rng& rng) {
  const IndoorOptions& o = f.options;
  const double clear = o.robot_radius + 0.2;
  std::vector<int> candidates;
  for (std::size_t i = 0; i < route.segment_space.size(); ++i) {
    if (route.segment_space[i] >= 0) candidates.push_back(static_cast<int>(i));
  }
  std::shuffle(candidates.begin(), candidates.end(), rng);
  std::vector<std::array<Vec3, 2>> bends(route.segment_space.size(), {Vec3::Constant(NAN), Vec3::Constant(NAN)});
  int placed = 0;
  for (int i : candidates) {
    if (placed == o.unmapped) break;
    const Aabb& room = f.rooms[static_cast<std::size_t>(route.segment_space[i])].interior;
    const Vec3 p = route.anchors[i], q = route.anchors[i + 1];
    Primitive obstacle;
    obstacle.mapped = false;
    double extent = 0.0;  // the obstacle's reach from its axis in the plane
    if (bernoulli(rng, 0.5)) {
      obstacle.type = Primitive::Type::kCylinder;  // a pillar
      obstacle.radius = extent = uniform(rng, 0.15, 0.3);
      obstacle.height = o.ceiling_height;
      obstacle.centre.z() = 0.5 * o.ceiling_height;
    } else {  // a cabinet taller than the flight height
      const double top = std::min(o.door_height, o.ceiling_height);
      obstacle.type = Primitive::Type::kBox;
      obstacle.size = Vec3(uniform(rng, 0.3, 0.6), uniform(rng, 0.3, 0.6), uniform(rng, o.flight_height + clear, top));
      obstacle.centre.z() = 0.5 * obstacle.size.z();
      extent = 0.5 * obstacle.size.head<2>().norm();
    }
    // The path bends round at `offset` from the obstacle's axis: two corners beside it, `offset`
    // before and after it along the segment (then the legs to them stay `offset` away too).
    const double offset = extent + clear + 0.15, length = (q - p).norm();
    const Vec3 u = (q - p) / length, v(-u.y(), u.x(), 0.0);
    const double side = bernoulli(rng, 0.5) ? 1.0 : -1.0;
    bool fits = false;
    for (double along : {0.5, 0.35, 0.65}) {
      const Vec3 at = p + (q - p) * along;
      if (along * length < offset + 0.2 || (1.0 - along) * length < offset + 0.2 || !inside_xy(room, at, extent + 0.05)) continue;
      for (double s : {side, -side}) {
        const Vec3 a = at - u * offset + v * (s * offset), b = at + u * offset + v * (s * offset);
        if (!inside_xy(room, a, clear + 0.1) || !inside_xy(room, b, clear + 0.1)) continue;
        bends[static_cast<std::size_t>(i)] = {a, b};
        obstacle.centre.head<2>() = at.head<2>();
        fits = true;
        break;
      }
      if (fits) break;
    }
    if (!fits) continue;
    parts.push_back({obstacle, true});
    ++placed;
  }
  Route bent;
  bent.doors = route.doors;
  bent.goal = route.goal;
  for (std::size_t i = 0; i < route.segment_space.size(); ++i) {
    bent.anchors.push_back(route.anchors[i]);
    if (bends[i][0].allFinite()) {
      for (const Vec3& corner : bends[i]) {
        bent.anchors.push_back(corner);
        bent.segment_space.push_back(route.segment_space[i]);
      }
    }
    bent.segment_space.push_back(route.segment_space[i]);
  }
  bent.anchors.push_back(route.anchors.back());
  route = std::move(bent);
  return placed;
}

std::vector<Vec3> densify(const std::vector<Vec3>& anchors, double spacing) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i + 1 < anchors.size(); ++i) {
    const Vec3 d = anchors[i + 1] - anchors[i];
    if (d.norm() < 1e-9) continue;
    const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / spacing - 1e-9)));
    for (int s = 0; s < steps; ++s) out.push_back(anchors[i] + d * (static_cast<double>(s) / steps));
  }
  out.push_back(anchors.back());
  return out;
}

void furnish(const Floor& f, const std::vector<Vec3>& path, std::vector<Part>& parts, Rng& rng) {
  const IndoorOptions& o = f.options;
  const double clear = o.robot_radius + 0.2, keep = clear + 0.1, h = o.ceiling_height;
  auto clear_of_path = [&](const Primitive& p) {
    return std::none_of(path.begin(), path.end(), [&](const Vec3& w) { return p.distance(w) < keep; });
  };
  // The spaces: each room, then the corridor cut at the column lines.
  std::vector<Aabb> spaces;
  for (const Room& r : f.rooms) spaces.push_back(r.interior);
  for (int c = 0; c < f.columns; ++c) {
    Aabb a = f.corridor;
    a.min.x() = std::max(a.min.x(), f.grid_x[c]);
    a.max.x() = std::min(a.max.x(), f.grid_x[c + 1]);
    spaces.push_back(a);
  }
  for (const Aabb& a : spaces) {
    // A low stretch of ceiling over the whole space; an overhang below whichever ceiling is there.
    double top = h;
    if (bernoulli(rng, o.low_ceiling_probability) && o.low_ceiling_height < h) {
      top = o.low_ceiling_height;
      parts.push_back({box_between(Vec3(a.min.x(), a.min.y(), top), Vec3(a.max.x(), a.max.y(), h)), true});
    }
    const double lowest = o.flight_height + clear + 0.15;
    if (bernoulli(rng, o.overhang_probability) && top - 0.2 > lowest) {
      const Vec3 size(uniform(rng, 0.3, std::min(1.5, a.size().x())), uniform(rng, 0.3, std::min(2.0, a.size().y())), 0.0);
      const double x = uniform(rng, a.min.x(), a.max.x() - size.x()), y = uniform(rng, a.min.y(), a.max.y() - size.y());
      const Primitive p = box_between(Vec3(x, y, uniform(rng, lowest, top - 0.2)), Vec3(x + size.x(), y + size.y(), top));
      if (clear_of_path(p)) parts.push_back({p, true});
    }
  }
  for (std::size_t i = 0; i < f.rooms.size(); ++i) {
    const Aabb& room = f.rooms[i].interior;
    std::vector<Vec3> door_points;  // furniture leaves every door of the room usable
    for (const IndoorDoor& d : f.doors) {
      if (!touches(d, static_cast<int>(i))) continue;
      const Vec3 reach = d.normal * (0.5 * o.wall_thickness + 0.8);
      for (const Vec3& p : {Vec3(d.centre - reach), d.centre, Vec3(d.centre + reach)}) door_points.push_back(p);
    }
    std::vector<Aabb> taken;
    const int items = static_cast<int>(std::lround(o.furniture_density * room.size().x() * room.size().y()));
    for (int item = 0, attempts = 0; item < items && attempts < 40 * items; ++attempts) {
      Primitive p;
      if (bernoulli(rng, o.pillar_fraction)) {
        p.type = Primitive::Type::kCylinder;
        p.radius = uniform(rng, 0.15, 0.3);
        p.height = h;
        p.centre = Vec3(uniform(rng, room.min.x() + p.radius, room.max.x() - p.radius),
                        uniform(rng, room.min.y() + p.radius, room.max.y() - p.radius), 0.5 * h);
      } else {  // tables, shelves, cabinets
        p.type = Primitive::Type::kBox;
        p.size = Vec3(uniform(rng, 0.4, 1.2), uniform(rng, 0.4, 1.2), uniform(rng, 0.5, 2.0));
        p.centre = Vec3(uniform(rng, room.min.x() + 0.5 * p.size.x(), room.max.x() - 0.5 * p.size.x()),
                        uniform(rng, room.min.y() + 0.5 * p.size.y(), room.max.y() - 0.5 * p.size.y()), 0.5 * p.size.z());
      }
      const Aabb bounds = p.bounds();
      if (std::any_of(taken.begin(), taken.end(), [&](const Aabb& b) { return overlaps_xy(b, bounds); })) continue;
      if (std::any_of(door_points.begin(), door_points.end(), [&](const Vec3& d) { return p.distance(d) < keep; })) continue;
      if (!clear_of_path(p)) continue;
      parts.push_back({p, true});
      taken.push_back(bounds);
      ++item;
    }
  }
}

int repair(const Floor& f, const std::vector<Vec3>& waypoints, std::vector<Part>& parts) {
  const double clear = f.options.robot_radius + 0.2;
  std::vector<bool> drop(parts.size(), false);
  int dropped = 0;
  // The world's distance is the minimum over its parts: checking each part is the exact check.
  for (const Vec3& w : waypoints) {
    for (std::size_t j = 0; j < parts.size(); ++j) {
      if (drop[j]) continue;
      const double d = parts[j].primitive.distance(w);
      if (d >= clear - 1e-9) continue;  // a door exactly 2 (robot_radius + 0.2) wide: rounding only
      if (!parts[j].removable) {
        std::ostringstream m;
        m << "indoor: seed " << f.options.seed << ": waypoint (" << w.x() << ", " << w.y() << ", " << w.z() << ") is "
          << d << " m from a wall or slab, below robot_radius + 0.2 = " << clear << " m (a generator bug)";
        throw Error(m.str());
      }
      drop[j] = true;
      ++dropped;
    }
  }
  std::vector<Part> kept;
  for (std::size_t j = 0; j < parts.size(); ++j) {
    if (!drop[j]) kept.push_back(parts[j]);
  }
  parts = std::move(kept);
  return dropped;
}

}  // namespace c3to::indoor
