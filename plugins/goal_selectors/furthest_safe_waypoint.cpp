// furthest_safe_waypoint: the paper's local goal. Walking forward from the waypoint nearest the
// vehicle while the path stays inside the local window, take the furthest waypoint whose field
// distance is at least robot_radius + min_clearance (in known space); if it is unsafe, step back
// along the path; if no waypoint is safe, take the point of largest clearance on the in-window
// path (sampled every sample_spacing metres) when that clearance exceeds the robot radius. A
// path that ends at the vehicle is `at_goal`: there is nothing to fly to.
//
// With window_exit (the default, beyond the paper) the path's candidates are not only its
// in-window waypoints: where the path leaves the window between w[last] and w[last + 1], the
// furthest candidate is the point of that segment where it leaves the window shrunk by
// kWindowInset, and stepping back tries the path's points every sample_spacing along its
// segments, not only its waypoints. A sparse path (two waypoints 10 m apart) then has goals;
// with the paper's rule its only in-window waypoint is the one at the vehicle, and no plan has a
// goal. The largest-clearance fallback then also samples the path up to the exit point. When
// the waypoint nearest the vehicle lies outside the window (along a long segment both of its
// waypoints can), the in-window path starts at the point of a segment next to that waypoint
// nearest the vehicle, when that point is in the window.
//
// With side_search > 0 (beyond the paper) an unsafe furthest candidate is first looked beside:
// points across the path every sample_spacing up to side_search metres away, left and right
// first, then up and down; the first safe one in the window becomes the goal in its place.
// Stepping back keeps the goal between the vehicle and the obstacle, so a vehicle that reaches
// it finds the same unsafe waypoints ahead and hovers; the goal beside the obstacle leads
// around it.
//
// With relax_path_end (the default, beyond the paper) the path's last waypoint, the mission's
// goal, is safe with the robot radius of field distance: min_clearance keeps intermediate goals
// away from obstacles, but no goal beside or behind the path's end can end the flight, and a
// user's goal near a floor or a wall would be circled until the flight stalls. A flight's
// nearer-goal attempt gives the path up to the waypoint it plans to, so that waypoint is judged
// the same way: the attempt exists to get there.
//
// With back_to_path (beyond the paper) a vehicle whose nearest waypoint lies outside its local
// window (carried off the path, e.g. up over an obstacle's unseen top) flies back to the path:
// the goal is the point of the window, kWindowInset inside its faces, nearest that waypoint
// or, when that is not safe, the next one along the path. Without it such a vehicle has no goal
// and hovers.
//
// waypoint_index (c3to/goal_selector.hpp) is the index of the first waypoint at or after the goal
// along the path: the planner fits the waypoints from the nearest one up to waypoint_index - 1,
// then the goal. A goal between w[i - 1] and w[i] (a sample, or the exit point with i = last + 1)
// has index i.

#include "furthest_safe_waypoint_options.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>
#include <c3to/goal_selector.hpp>
#include <c3to/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace {

using c3to::GoalStatus;
using c3to::LocalGoal;
using c3to::PointStatus;
using c3to::Vec3;

/// Metres: goals made from the window's faces (the exit point, back_to_path's) lie this far
/// inside them (at most half the window), so that the goal and the trajectory's approach to it
/// stay inside the window, where the planner's field is read, rather than on its face.
constexpr double kWindowInset = 0.2;

/// The window shrunk by kWindowInset on every side.
c3to::Aabb inset_window(const c3to::Aabb& window) {
  const Vec3 inset = (window.size() / 2.0).cwiseMin(Vec3::Constant(kWindowInset));
  return c3to::Aabb{window.min + inset, window.max - inset};
}

/// The largest t in (0, 1] with a + t (b - a) inside `box` such that the whole segment a .. that
/// point after entering the box stays in it (slab clipping); negative when the segment's part
/// in the box ends at or before a.
double leaving_parameter(const Vec3& a, const Vec3& b, const c3to::Aabb& box) {
  double t_in = 0.0, t_out = 1.0;
  const Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (a[k] < box.min[k] || a[k] > box.max[k]) return -1.0;
      continue;
    }
    double t1 = (box.min[k] - a[k]) / d[k], t2 = (box.max[k] - a[k]) / d[k];
    if (t1 > t2) std::swap(t1, t2);
    t_in = std::max(t_in, t1);
    t_out = std::min(t_out, t2);
  }
  return t_in <= t_out && t_out > 1e-9 ? t_out : -1.0;
}

/// One goal candidate on the path: `index` is its waypoint_index (the first waypoint at or after it).
struct Candidate {
  Vec3 point;
  std::size_t index;
  bool waypoint;  ///< the point is w[index] itself
  bool exit;      ///< the path's exit point from the (inset) window
};

class FurthestSafeWaypoint final : public c3to::GoalSelector {
 public:
  static void declare(c3to::ParamSchema& s) { c3to_goal_selectors::furthest_safe_waypoint_options().declare(s); }

  explicit FurthestSafeWaypoint(const c3to::Params& p)
      : options_(c3to_goal_selectors::furthest_safe_waypoint_options().read(p)) {}

  LocalGoal select(const c3to::GoalQuery& q) const override {
    if (q.path == nullptr || q.field == nullptr) throw c3to::Error("furthest_safe_waypoint: query without path or field");
    const std::vector<Vec3>& w = q.path->waypoints;
    if (w.empty()) return failure(GoalStatus::kInvalidPath, "the global path is empty");
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!w[i].allFinite()) return failure(GoalStatus::kInvalidPath, "waypoint " + std::to_string(i) + " is not finite");
    }
    if (!q.position.allFinite()) return failure(GoalStatus::kInvalidPath, "the vehicle position is not finite");

    std::size_t nearest = 0;
    if (q.nearest_waypoint >= 0 && static_cast<std::size_t>(q.nearest_waypoint) < w.size()) {
      nearest = static_cast<std::size_t>(q.nearest_waypoint);
    } else {
      for (std::size_t i = 1; i < w.size(); ++i) {
        if ((w[i] - q.position).squaredNorm() < (w[nearest] - q.position).squaredNorm()) nearest = i;
      }
    }
    const double required = q.robot_radius + options_.min_clearance;
    Run run;
    if (!in_window_run(q, nearest, run)) {
      if (options_.back_to_path) return back_to_path(q, nearest, required);
      return failure(GoalStatus::kNoWaypointInWindow, "the waypoint nearest the vehicle (" + std::to_string(nearest) +
                                                          ") is outside the local window" +
                                                          (options_.window_exit ? ", and so is the path beside it" : ""));
    }

    // The candidates in path order; the furthest safe one is the goal. One batched query for all.
    const std::vector<Candidate> candidates = path_candidates(q, run);
    const auto count = static_cast<Eigen::Index>(candidates.size());
    c3to::Points points(3, count);
    for (Eigen::Index k = 0; k < count; ++k) points.col(k) = candidates[static_cast<std::size_t>(k)].point;
    c3to::FieldSamples samples;
    q.field->evaluate(points, samples, false);
    const auto safe = [&](std::size_t k) {
      const Candidate& c = candidates[k];
      const bool path_end = options_.relax_path_end && c.waypoint && c.index + 1 == w.size();
      return usable(samples.status[k], q) && samples.distance[static_cast<Eigen::Index>(k)] >= (path_end ? q.robot_radius : required);
    };

    const Candidate& furthest = candidates.back();
    if (options_.side_search > 0.0 && (furthest.point - q.position).norm() >= options_.min_distance && !safe(candidates.size() - 1)) {
      // Along the path at the furthest candidate: its segment's direction (from the vehicle for
      // the path's first waypoint).
      const Vec3 along = furthest.index > 0 ? Vec3(w[furthest.index] - w[furthest.index - 1])
                                            : Vec3(furthest.point - q.position);
      LocalGoal beside = beside_point(q, furthest, along, required);
      if (beside.found) return beside;
    }
    bool any_ahead = false;
    for (std::size_t k = candidates.size(); k-- > 0;) {
      const Candidate& c = candidates[k];
      if ((c.point - q.position).norm() < options_.min_distance) continue;
      any_ahead = true;
      if (!safe(k)) continue;
      LocalGoal goal;
      goal.found = true;
      goal.goal = c.point;
      goal.waypoint_index = static_cast<int>(c.index);
      goal.clearance = samples.distance[static_cast<Eigen::Index>(k)];
      const bool is_furthest = k + 1 == candidates.size();
      goal.status = is_furthest ? GoalStatus::kOk : GoalStatus::kSteppedBack;
      goal.message = is_furthest ? (c.waypoint ? "furthest in-window " : "furthest candidate: ") + describe(c, w)
                                 : describe(furthest, w) + " is unsafe; stepped back to " + describe(c, w);
      return goal;
    }
    if (!any_ahead && !run.leaves) return at_goal(q);
    return best_clearance(q, run, furthest.exit ? &furthest.point : nullptr);
  }

 private:
  static bool usable(PointStatus status, const c3to::GoalQuery& q) {
    return status == PointStatus::kObserved || q.unknown_is_free;
  }

  /// The path inside the window from the vehicle on: its vertices (waypoints, or first the path
  /// point beside the vehicle) and whether it goes on to w[next] outside the window.
  struct Run {
    std::vector<Candidate> vertices;
    bool leaves = false;
    std::size_t next = 0;
  };

  /// The run from w[nearest] while the waypoints stay in the window. With window_exit, when
  /// w[nearest] lies outside the window (a sparse path's waypoints can all lie outside it while
  /// the vehicle flies along a segment between them), the run starts at the point of a segment
  /// next to w[nearest] nearest the vehicle, if that point is in the window. False: no run.
  bool in_window_run(const c3to::GoalQuery& q, std::size_t nearest, Run& run) const {
    const std::vector<Vec3>& w = q.path->waypoints;
    std::size_t first = nearest;  // the first waypoint of the run after its start point
    if (q.window.contains(w[nearest])) {
      run.vertices.push_back({w[nearest], nearest, true, false});
      first = nearest + 1;
    } else {
      if (!options_.window_exit) return false;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t end : {nearest, nearest + 1}) {  // the segments w[end - 1] .. w[end]
        if (end == 0 || end >= w.size()) continue;
        const Vec3 a = w[end - 1], d = w[end] - a;
        const double t = std::clamp((q.position - a).dot(d) / std::max(d.squaredNorm(), 1e-18), 0.0, 1.0);
        const Vec3 point = a + t * d;
        if (!q.window.contains(point) || !((point - q.position).squaredNorm() < best)) continue;
        best = (point - q.position).squaredNorm();
        run.vertices.assign(1, Candidate{point, end, false, false});
        first = end;
      }
      if (run.vertices.empty()) return false;
    }
    std::size_t i = first;
    for (; i < w.size() && q.window.contains(w[i]); ++i) run.vertices.push_back({w[i], i, true, false});
    run.leaves = i < w.size();
    run.next = i;
    return true;
  }

  /// The goal candidates along the run in path order. The paper's: its waypoints. With
  /// window_exit also the points every sample_spacing between them (each with the index of the
  /// waypoint it precedes) and, when the path leaves the window, the points up to where it
  /// leaves the inset window, that exit point last.
  std::vector<Candidate> path_candidates(const c3to::GoalQuery& q, const Run& run) const {
    const std::vector<Vec3>& w = q.path->waypoints;
    std::vector<Candidate> out;
    // The points of a..b after a, every sample_spacing (b itself not), preceding waypoint `index`.
    const auto add_segment = [&](const Vec3& a, const Vec3& b, std::size_t index) {
      const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / options_.sample_spacing - 1e-9)));
      for (int s = 1; s < steps; ++s) out.push_back({a + (b - a) * (static_cast<double>(s) / steps), index, false, false});
    };
    for (std::size_t k = 0; k < run.vertices.size(); ++k) {
      if (options_.window_exit && k > 0) add_segment(run.vertices[k - 1].point, run.vertices[k].point, run.vertices[k].index);
      out.push_back(run.vertices[k]);
    }
    if (options_.window_exit && run.leaves) {
      const Vec3 from = run.vertices.back().point;
      const double t = leaving_parameter(from, w[run.next], inset_window(q.window));
      if (t > 0.0) {
        const Vec3 exit = from + t * (w[run.next] - from);
        add_segment(from, exit, run.next);
        out.push_back({exit, run.next, false, true});
      }
    }
    return out;
  }

  static std::string describe(const Candidate& c, const std::vector<Vec3>& w) {
    if (c.waypoint) return "waypoint " + std::to_string(c.index);
    char text[160];
    std::snprintf(text, sizeof(text), "%s %.2f m before waypoint %zu",
                  c.exit ? "the path's exit point from the local window," : "the path point",
                  (w[c.index] - c.point).norm(), c.index);
    return text;
  }

  static LocalGoal failure(GoalStatus status, const std::string& message) {
    LocalGoal goal;
    goal.status = status;
    goal.message = message;
    return goal;
  }

  /// The waypoint nearest the vehicle, w[nearest], lies outside the window: the goal is the
  /// point of the shrunk window nearest the first waypoint from w[nearest] on whose point keeps
  /// `required` (the point below the nearest one can lie over the obstacle that carried the
  /// vehicle off; one further along leads on past it).
  LocalGoal back_to_path(const c3to::GoalQuery& q, std::size_t nearest, double required) const {
    const std::vector<Vec3>& w = q.path->waypoints;
    const std::string where = "the waypoint nearest the vehicle (" + std::to_string(nearest) + ") is outside the local window";
    const c3to::Aabb inside = inset_window(q.window);
    const Vec3 lo = inside.min, hi = inside.max;
    c3to::Points targets(3, static_cast<Eigen::Index>(w.size() - nearest));
    for (std::size_t i = nearest; i < w.size(); ++i) targets.col(static_cast<Eigen::Index>(i - nearest)) = w[i].cwiseMax(lo).cwiseMin(hi);
    c3to::FieldSamples s;
    q.field->evaluate(targets, s, false);
    for (Eigen::Index k = 0; k < targets.cols(); ++k) {
      const Vec3 target = targets.col(k);
      if ((target - q.position).norm() < options_.min_distance || !usable(s.status[static_cast<std::size_t>(k)], q) ||
          !(s.distance[k] >= required)) {
        continue;
      }
      LocalGoal goal;
      goal.found = true;
      goal.goal = target;
      goal.clearance = s.distance[k];
      goal.status = GoalStatus::kBackToPath;
      goal.message = where + "; back towards waypoint " + std::to_string(nearest + static_cast<std::size_t>(k));
      return goal;
    }
    return failure(GoalStatus::kNoWaypointInWindow, where + "; no way back towards the path from it on is safe");
  }

  /// Every waypoint up to the end of the path lies within min_distance of the vehicle: the goal
  /// is the vehicle position, when that is itself clear.
  LocalGoal at_goal(const c3to::GoalQuery& q) const {
    c3to::FieldSamples here;
    q.field->evaluate(c3to::Points(q.position), here, false);
    if (!usable(here.status[0], q) || !(here.distance[0] >= q.robot_radius)) {
      return failure(GoalStatus::kNoSafeGoal, "the global path ends at the vehicle, whose own position is not clear (" +
                                                  std::string(c3to::to_string(here.status[0])) + ", field distance " +
                                                  std::to_string(here.distance[0]) + " m)");
    }
    LocalGoal goal;
    goal.found = true;
    goal.goal = q.position;
    goal.clearance = here.distance[0];
    goal.status = GoalStatus::kAtGoal;
    goal.message = "the global path ends within min_distance (" + std::to_string(options_.min_distance) +
                   " m) of the vehicle: hold position";
    return goal;
  }

  /// The largest-clearance point of the polyline vehicle -> the run's vertices (w[nearest] ..
  /// w[last]) (-> `exit`, the window exit point, when given).
  LocalGoal best_clearance(const c3to::GoalQuery& q, const Run& run, const Vec3* exit) const {
    const std::size_t nearest = run.vertices.front().index, last = run.vertices.back().index;
    std::vector<Vec3> samples;
    Vec3 from = q.position;
    const auto add = [&](const Vec3& to) {
      const double length = (to - from).norm();
      const int steps = std::max(1, static_cast<int>(std::ceil(length / options_.sample_spacing)));
      for (int s = 1; s <= steps; ++s) samples.push_back(from + (to - from) * (static_cast<double>(s) / steps));
      from = to;
    };
    for (const Candidate& vertex : run.vertices) add(vertex.point);
    if (exit != nullptr) add(*exit);
    c3to::Points points(3, static_cast<Eigen::Index>(samples.size()));
    for (std::size_t k = 0; k < samples.size(); ++k) points.col(static_cast<Eigen::Index>(k)) = samples[k];
    c3to::FieldSamples field;
    q.field->evaluate(points, field, false);
    double best = -std::numeric_limits<double>::infinity();
    std::size_t best_k = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const double d = field.distance[static_cast<Eigen::Index>(k)];
      if ((samples[k] - q.position).norm() >= options_.min_distance && usable(field.status[k], q) && d > best) {
        best = d;
        best_k = k;
      }
    }
    if (!(best > q.robot_radius)) {
      return failure(GoalStatus::kNoSafeGoal, "no point of the in-window path (waypoints " + std::to_string(nearest) +
                                                  ".." + std::to_string(last) + ") in known space is more than the " +
                                                  "robot radius (" + std::to_string(q.robot_radius) +
                                                  " m) from obstacles");
    }
    LocalGoal goal;
    goal.found = true;
    goal.goal = samples[best_k];
    goal.clearance = best;
    goal.status = GoalStatus::kBestClearance;
    goal.message = std::string("no in-window ") + (options_.window_exit ? "path point" : "waypoint") + " has " +
                   std::to_string(q.robot_radius + options_.min_clearance) + " m clearance; chose the path point of largest clearance";
    for (const Candidate& vertex : run.vertices) {
      if (vertex.waypoint && vertex.point == goal.goal) goal.waypoint_index = static_cast<int>(vertex.index);
    }
    return goal;
  }

  /// The nearest safe point across the path from the furthest candidate `at`, whose path
  /// direction is `along` (not found: none within side_search).
  LocalGoal beside_point(const c3to::GoalQuery& q, const Candidate& at, const Vec3& direction, double required) const {
    const Vec3 along = direction.normalized();
    Vec3 side = along.cross(Vec3::UnitZ());
    if (side.norm() < 1e-6) side = Vec3::UnitX();  // a vertical segment
    side.normalize();
    const Vec3 up = side.cross(along).normalized();
    const Vec3& centre = at.point;
    // Beside first (left and right, nearest first), then above and below: a LiDAR's rings see
    // beside the vehicle, and a way over an obstacle leads into space they have not seen.
    std::vector<Vec3> candidates;
    for (const Vec3& axis : {side, up}) {
      for (double r = options_.sample_spacing; r <= options_.side_search + 1e-9; r += options_.sample_spacing) {
        for (const Vec3& c : {Vec3(centre + r * axis), Vec3(centre - r * axis)}) {
          if (q.window.contains(c) && (c - q.position).norm() >= options_.min_distance) candidates.push_back(c);
        }
      }
    }
    LocalGoal goal;
    if (candidates.empty()) return goal;
    c3to::Points points(3, static_cast<Eigen::Index>(candidates.size()));
    for (std::size_t k = 0; k < candidates.size(); ++k) points.col(static_cast<Eigen::Index>(k)) = candidates[k];
    c3to::FieldSamples field;
    q.field->evaluate(points, field, false);
    for (std::size_t k = 0; k < candidates.size(); ++k) {  // nearest first
      const double d = field.distance[static_cast<Eigen::Index>(k)];
      if (!usable(field.status[k], q) || !(d >= required)) continue;
      goal.found = true;
      goal.goal = candidates[k];
      goal.waypoint_index = static_cast<int>(at.index);
      goal.clearance = d;
      goal.status = GoalStatus::kOk;
      goal.message = describe(at, q.path->waypoints) + " is unsafe; the goal is " +
                     std::to_string((candidates[k] - centre).norm()) + " m beside it";
      return goal;
    }
    return goal;
  }

  c3to_goal_selectors::FurthestSafeWaypointOptions options_;
};

}  // namespace

C3TO_PLUGIN("goal_selectors",
            c3to::make_class<c3to::GoalSelector, FurthestSafeWaypoint>(
                "furthest_safe_waypoint",
                "The paper's local goal: the furthest in-window waypoint with safe clearance, stepping back if unsafe"))
