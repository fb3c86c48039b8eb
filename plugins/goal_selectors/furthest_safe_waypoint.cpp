// furthest_safe_waypoint: the paper's local goal. Walking forward from the waypoint nearest the
// vehicle while the path stays inside the local window, take the furthest waypoint whose field
// distance is at least robot_radius + min_clearance (in known space); if it is unsafe, step back
// along the path; if no waypoint is safe, take the point of largest clearance on the in-window
// path (sampled every sample_spacing metres) when that clearance exceeds the robot radius. A
// path that ends at the vehicle is `at_goal`: there is nothing to fly to.
//
// With side_search > 0 (beyond the paper) an unsafe furthest waypoint is first looked beside:
// points across the path every sample_spacing up to side_search metres away, left and right
// first, then up and down; the first safe one in the window becomes the goal in its place.
// Stepping back keeps the goal between the vehicle and the obstacle, so a vehicle that reaches
// it finds the same unsafe waypoints ahead and hovers; the goal beside the obstacle leads
// around it.
//
// With back_to_path (beyond the paper) a vehicle whose nearest waypoint lies outside its local
// window (carried off the path, e.g. up over an obstacle's unseen top) flies back to the path:
// the goal is the point of the window, kBackToPathInset inside its faces, nearest that waypoint
// or, when that is not safe, the next one along the path. Without it such a vehicle has no goal
// and hovers.

#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using c3to::GoalStatus;
using c3to::LocalGoal;
using c3to::PointStatus;
using c3to::Vec3;

class FurthestSafeWaypoint final : public c3to::GoalSelector {
 public:
  static void declare(c3to::ParamSchema& s) {
    s.real("min_clearance", 0.2,
           "metres beyond the robot radius: a waypoint is a safe goal when its field distance is at least "
           "robot_radius + min_clearance")
        .min(0.0);
    s.real("min_distance", 0.3, "metres: waypoints closer than this to the vehicle are never chosen").min(0.0);
    s.real("sample_spacing", 0.1, "metres between the path samples of the largest-clearance fallback").min(1e-3);
    s.real("side_search", 0.0,
           "metres: an unsafe furthest in-window waypoint is first replaced by the nearest safe point beside it "
           "(across the path, at most this far; left or right before up or down); 0 (default, the paper): step back "
           "along the path")
        .min(0.0);
    s.flag("back_to_path", false,
           "when the waypoint nearest the vehicle lies outside the local window, the goal is the point of the window "
           "(0.2 m inside its faces) nearest that waypoint, or the next along the path, if safe (status back_to_path); "
           "false (default, the paper): no_waypoint_in_window");
  }

  explicit FurthestSafeWaypoint(const c3to::Params& p)
      : min_clearance_(p.real("min_clearance")),
        min_distance_(p.real("min_distance")),
        spacing_(p.real("sample_spacing")),
        side_search_(p.real("side_search")),
        back_to_path_(p.flag("back_to_path")) {}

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
    const double required = q.robot_radius + min_clearance_;
    if (!q.window.contains(w[nearest])) {
      if (back_to_path_) return back_to_path(q, nearest, required);
      return failure(GoalStatus::kNoWaypointInWindow, "the waypoint nearest the vehicle (" + std::to_string(nearest) +
                                                          ") is outside the local window");
    }
    std::size_t last = nearest;
    while (last + 1 < w.size() && q.window.contains(w[last + 1])) ++last;

    // One batched query for every in-window waypoint.
    const auto count = static_cast<Eigen::Index>(last - nearest + 1);
    c3to::Points points(3, count);
    for (Eigen::Index k = 0; k < count; ++k) points.col(k) = w[nearest + k];
    c3to::FieldSamples samples;
    q.field->evaluate(points, samples, false);

    if (side_search_ > 0.0 && (w[last] - q.position).norm() >= min_distance_) {
      const double clearance = samples.distance[static_cast<Eigen::Index>(last - nearest)];
      if (!usable(samples.status[last - nearest], q) || !(clearance >= required)) {
        LocalGoal beside = beside_waypoint(q, last, required);
        if (beside.found) return beside;
      }
    }
    bool any_ahead = false;
    for (std::size_t i = last + 1; i-- > nearest;) {
      const auto k = static_cast<std::size_t>(i - nearest);
      if ((w[i] - q.position).norm() < min_distance_) continue;
      any_ahead = true;
      const double clearance = samples.distance[static_cast<Eigen::Index>(k)];
      if (!usable(samples.status[k], q) || !(clearance >= required)) continue;
      LocalGoal goal;
      goal.found = true;
      goal.goal = w[i];
      goal.waypoint_index = static_cast<int>(i);
      goal.clearance = clearance;
      goal.status = i == last ? GoalStatus::kOk : GoalStatus::kSteppedBack;
      goal.message = i == last ? "furthest in-window waypoint " + std::to_string(i)
                               : "waypoint " + std::to_string(last) + " is unsafe; stepped back to waypoint " +
                                     std::to_string(i);
      return goal;
    }
    if (!any_ahead && last + 1 == w.size()) return at_goal(q);
    return best_clearance(q, nearest, last);
  }

 private:
  static bool usable(PointStatus status, const c3to::GoalQuery& q) {
    return status == PointStatus::kObserved || q.unknown_is_free;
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
    constexpr double kBackToPathInset = 0.2;  // metres: the goal stays inside the window
    const Vec3 inset = (q.window.size() / 2.0).cwiseMin(Vec3::Constant(kBackToPathInset));
    const Vec3 lo = q.window.min + inset, hi = q.window.max - inset;
    c3to::Points targets(3, static_cast<Eigen::Index>(w.size() - nearest));
    for (std::size_t i = nearest; i < w.size(); ++i) targets.col(static_cast<Eigen::Index>(i - nearest)) = w[i].cwiseMax(lo).cwiseMin(hi);
    c3to::FieldSamples s;
    q.field->evaluate(targets, s, false);
    for (Eigen::Index k = 0; k < targets.cols(); ++k) {
      const Vec3 target = targets.col(k);
      if ((target - q.position).norm() < min_distance_ || !usable(s.status[static_cast<std::size_t>(k)], q) ||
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
    goal.message = "the global path ends within min_distance (" + std::to_string(min_distance_) +
                   " m) of the vehicle: hold position";
    return goal;
  }

  /// The largest-clearance point of the polyline vehicle -> w[nearest] -> ... -> w[last].
  LocalGoal best_clearance(const c3to::GoalQuery& q, std::size_t nearest, std::size_t last) const {
    const std::vector<Vec3>& w = q.path->waypoints;
    std::vector<Vec3> samples;
    Vec3 from = q.position;
    for (std::size_t i = nearest; i <= last; ++i) {
      const double length = (w[i] - from).norm();
      const int steps = std::max(1, static_cast<int>(std::ceil(length / spacing_)));
      for (int s = 1; s <= steps; ++s) samples.push_back(from + (w[i] - from) * (static_cast<double>(s) / steps));
      from = w[i];
    }
    c3to::Points points(3, static_cast<Eigen::Index>(samples.size()));
    for (std::size_t k = 0; k < samples.size(); ++k) points.col(static_cast<Eigen::Index>(k)) = samples[k];
    c3to::FieldSamples field;
    q.field->evaluate(points, field, false);
    double best = -std::numeric_limits<double>::infinity();
    std::size_t best_k = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const double d = field.distance[static_cast<Eigen::Index>(k)];
      if ((samples[k] - q.position).norm() >= min_distance_ && usable(field.status[k], q) && d > best) {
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
    goal.message = "no in-window waypoint has " + std::to_string(q.robot_radius + min_clearance_) +
                   " m clearance; chose the path point of largest clearance";
    for (std::size_t i = nearest; i <= last; ++i) {
      if (w[i] == goal.goal) goal.waypoint_index = static_cast<int>(i);
    }
    return goal;
  }

  /// The nearest safe point across the path from waypoint `i` (not found: none within side_search).
  LocalGoal beside_waypoint(const c3to::GoalQuery& q, std::size_t i, double required) const {
    const std::vector<Vec3>& w = q.path->waypoints;
    const Vec3 along = (i > 0 ? w[i] - w[i - 1] : w[i] - q.position).normalized();
    Vec3 side = along.cross(Vec3::UnitZ());
    if (side.norm() < 1e-6) side = Vec3::UnitX();  // a vertical segment
    side.normalize();
    const Vec3 up = side.cross(along).normalized();
    // Beside first (left and right, nearest first), then above and below: a LiDAR's rings see
    // beside the vehicle, and a way over an obstacle leads into space they have not seen.
    std::vector<Vec3> candidates;
    for (const Vec3& axis : {side, up}) {
      for (double r = spacing_; r <= side_search_ + 1e-9; r += spacing_) {
        for (const Vec3& c : {Vec3(w[i] + r * axis), Vec3(w[i] - r * axis)}) {
          if (q.window.contains(c) && (c - q.position).norm() >= min_distance_) candidates.push_back(c);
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
      goal.waypoint_index = static_cast<int>(i);
      goal.clearance = d;
      goal.status = GoalStatus::kOk;
      goal.message = "waypoint " + std::to_string(i) + " is unsafe; the goal is " +
                     std::to_string((candidates[k] - w[i]).norm()) + " m beside it";
      return goal;
    }
    return goal;
  }

  double min_clearance_, min_distance_, spacing_, side_search_;
  bool back_to_path_;
};

}  // namespace

C3TO_PLUGIN("goal_selectors",
            c3to::make_class<c3to::GoalSelector, FurthestSafeWaypoint>(
                "furthest_safe_waypoint",
                "The paper's local goal: the furthest in-window waypoint with safe clearance, stepping back if unsafe"))
