#include "grid_search.hpp"
#include <c3to/timing.hpp>

#include <c3to/error.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <queue>
#include <sstream>
#include <tuple>

namespace c3to::global_planners {
namespace {

using Clock = std::chrono::steady_clock;

std::string text(const Vec3& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

GlobalPlanResult failure(GlobalPlanStatus status, std::string message) {
  GlobalPlanResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

const OptionTable<GridOptions>& grid_options() {
  using O = GridOptions;
  static const OptionTable<O> table = [] {
    OptionTable<O> t;
    t.add("resolution", &O::resolution, "m", "edge of the grid cells the field is sampled on").min(0.01);
    t.add("robot_radius", &O::robot_radius, "m",
          "the vehicle's radius; the path keeps at least robot_radius + clearance (a request's own robot_radius, GlobalPlanRequest, replaces it)")
        .min(0.0);
    t.add("clearance", &O::clearance, "m", "extra margin on top of robot_radius").min(0.0);
    t.add("cost_weight", &O::cost_weight, "",
          "weight of the clearance cost: a segment costs length * (1 + cost_weight * exp(-cost_decay * (d - r))), "
          "r = robot_radius + clearance; 0 gives the shortest path")
        .min(0.0);
    t.add("cost_decay", &O::cost_decay, "1/m",
          "how fast the clearance cost falls off with distance beyond robot_radius + clearance")
        .min(0.0);
    t.add("unknown_cost", &O::unknown_cost, "",
          "with unknown_is_free: what a metre through unknown or outside space costs beyond a metre of open known "
          "space (a segment costs length * (1 + cost_weight * c(d) + unknown_cost) in such cells), so that a path "
          "the map has seen is taken over one through space no scan reached (over an unseen ceiling, through an unseen "
          "wall) unless the known one is much longer; 0: unknown space costs as known space")
        .min(0.0);
    t.add("unknown_is_free", &O::unknown_is_free, "",
          "space the field reports as unknown or outside its bounds is traversable, with the distance the field "
          "reads there (default: only observed space is)");
    t.add("max_expansions", &O::max_expansions, "",
          "stop the search after this many expansions with status expansion_limit; 0: no limit")
        .min(0);
    t.add("check_spacing", &O::check_spacing, "m",
          "finest spacing of the field queries along an edge or segment that the 1-Lipschitz bounds from the "
          "grid do not prove safe; an accepted segment keeps robot_radius + clearance everywhere, and one that keeps "
          "check_spacing / 2 more is never rejected")
        .min(0.001);
    return t;
  }();
  return table;
}

const std::vector<Neighbour>& neighbours() {
  static const std::vector<Neighbour> table = [] {
    std::vector<Neighbour> n;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          n.push_back({Eigen::Vector3i(dx, dy, dz), std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz))});
        }
      }
    }
    return n;
  }();
  return table;
}

SearchGrid::SearchGrid(const DistanceGrid& g, const DistanceField* field, const GridOptions& o)
    : grid(&g),
      required(o.robot_radius + o.clearance),
      unknown_is_free(o.unknown_is_free),
      field_(field),
      check_spacing_(o.check_spacing),
      checker_(field, o.robot_radius + o.clearance, o.check_spacing, o.unknown_is_free) {
  penalty.resize(g.cell_count());
  usable.resize(g.cell_count());
  for (std::size_t i = 0; i < g.cell_count(); ++i) {
    const double d = g.distance[i];
    const bool passable = status_passable(g.status[i], o.unknown_is_free);
    const double unknown = g.status[i] == PointStatus::kObserved ? 0.0 : o.unknown_cost;
    penalty[i] = passable ? static_cast<float>(o.cost_weight * std::exp(-o.cost_decay * (std::max(d, required) - required)) +
                                               unknown)
                          : -1.0f;
    usable[i] = passable && d >= required ? 1 : 0;
  }
}

bool SearchGrid::segment_clear(const Eigen::Vector3i& ca, const Eigen::Vector3i& cb, double* weighted,
                               Narrowest* narrowest) const {
  const DistanceGrid& g = *grid;
  const Vec3 a = g.centre(ca), b = g.centre(cb);
  const double da = g.distance[g.index(ca)], db = g.distance[g.index(cb)];
  // 1. The ends' bound proves the whole segment: the usual case away from obstacles.
  const bool proven = 0.5 * (da + db - (b - a).norm()) >= required;
  const bool field = checker_.has_field();
  const double half_diagonal = 0.5 * std::sqrt(3.0) * g.resolution;
  pieces_.clear();
  double t = 0.0, sum = 0.0;
  const bool passable = walk_segment(ca, cb, [&](const Eigen::Vector3i& c, double fraction) {
    const double t1 = std::min(1.0, t + fraction);
    // A cell the segment only touches at an edge or a corner holds none of it.
    if (fraction > 1e-12) {
      const std::size_t i = g.index(c);
      if (penalty[i] < 0.0f) {
        narrowest->take(-std::numeric_limits<double>::infinity(), g.centre(c), g.status[i]);
        return false;
      }
      sum += fraction * penalty[i];
      // 2. The cell's own sample bounds the piece inside it: no point of the piece is farther
      // from the centre than the piece's ends (distance to a point is convex along a line),
      // and none farther than half the cell's diagonal (the quick test first).
      if (!proven && g.distance[i] - half_diagonal < required) {
        const Vec3 centre = g.centre(c);
        const double lb0 = g.distance[i] - (a + t * (b - a) - centre).norm();
        const double lb1 = g.distance[i] - (a + t1 * (b - a) - centre).norm();
        if (std::min(lb0, lb1) < required) {
          if (!field) {  // nothing to ask: the piece stays unproven
            narrowest->take(std::min(lb0, lb1), centre, g.status[i]);
            return false;
          }
          const bool at_b = t1 >= 1.0 - 1e-12;
          if (!pieces_.empty() && pieces_.back().t1 == t) {  // one piece across consecutive cells
            pieces_.back().t1 = at_b ? 1.0 : t1;
            pieces_.back().known1 = at_b;
            pieces_.back().d1 = db;
          } else {
            pieces_.push_back(Piece{t, at_b ? 1.0 : t1, da, db, t == 0.0, at_b});
          }
        }
      }
    }
    t = t1;
    return true;
  });
  if (!passable) return false;
  *weighted = sum;
  // 3. The field itself, where the grid proves nothing.
  return pieces_.empty() || checker_.check(a, b, pieces_, narrowest);
}

bool SearchGrid::edge_clear(std::size_t a, std::size_t b, double length) const {
  // A lattice edge lies in its two end cells only (it meets the others at a corner or an edge),
  // both usable, and the per-cell bound of segment_clear is never better than the ends' bound
  // here: the ends' bound (no cell coordinates needed: the usual, cheap case), then the field.
  const double da = grid->distance[a], db = grid->distance[b];
  const double bound = 0.5 * (da + db - length);
  if (bound >= required) return true;
  Narrowest narrowest;
  const Vec3 pa = grid->centre(grid->cell(a)), pb = grid->centre(grid->cell(b));
  if (checker_.has_field()) {
    pieces_.assign(1, Piece{0.0, 1.0, da, db, true, true});
    if (checker_.check(pa, pb, pieces_, &narrowest)) return true;
  } else {
    narrowest.take(bound, 0.5 * (pa + pb), PointStatus::kObserved);
  }
  rejected_.emplace(edge_key(a, b), narrowest);
  return false;
}

bool SearchGrid::line_of_sight(const Eigen::Vector3i& a, const Eigen::Vector3i& b, double* cost) const {
  double weighted = 0.0;
  Narrowest narrowest;
  if (!segment_clear(a, b, &weighted, &narrowest)) return false;
  const double length = (b - a).cast<double>().norm() * grid->resolution;
  *cost = length * (1.0 + weighted);
  return true;
}

bool SearchGrid::connect(const Vec3& p, std::size_t cell, double* distance, Narrowest* narrowest) const {
  const Vec3 c = grid->centre(grid->cell(cell));
  const double dc = grid->distance[cell];
  if (!checker_.has_field()) {
    // Every point of the segment is at most |p - c| from the centre.
    *distance = dc - (p - c).norm();
    narrowest->take(*distance, p, grid->status[cell]);
    return *distance >= required;
  }
  PointStatus status = PointStatus::kObserved;
  const bool ok = checker_.sample(p, distance, &status);
  narrowest->take(status_passable(status, unknown_is_free) ? *distance : -std::numeric_limits<double>::infinity(), p,
                  status);
  pieces_.assign(1, Piece{0.0, 1.0, *distance, dc, true, true});
  return ok && checker_.check(p, c, pieces_, narrowest);
}

bool SearchGrid::escape(const Vec3& p, double from_distance, std::size_t* cell) const {
  if (field_ == nullptr) return false;
  const DistanceGrid& g = *grid;
  const Eigen::Vector3i c = g.nearest_cell(p);
  const int reach = static_cast<int>(std::ceil(required / g.resolution)) + 1;
  const double radius = required + std::sqrt(3.0) * g.resolution;
  std::vector<std::pair<double, std::size_t>> candidates;
  for (int dz = -reach; dz <= reach; ++dz)
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
        if (!free(n)) continue;
        const double away = (g.centre(n) - p).norm();
        if (away <= radius) candidates.emplace_back(away, g.index(n));
      }
  std::sort(candidates.begin(), candidates.end());
  const SegmentChecker keeps(field_, from_distance, check_spacing_, unknown_is_free);
  for (const auto& [away, index] : candidates) {
    Narrowest narrowest;
    pieces_.assign(1, Piece{0.0, 1.0, from_distance, double(g.distance[index]), true, true});
    if (keeps.check(p, g.centre(g.cell(index)), pieces_, &narrowest)) {
      *cell = index;
      return true;
    }
  }
  return false;
}

namespace {

/// Status-blocked cells in the bottleneck search: below every distance, above "not reached yet".
constexpr float kStatusBlocked = -1e30f;

/// Where the search came closest to passing: the narrowest place on the widest way from the goal
/// to the region the search reached. A bottleneck (maximin) search from the goal over every cell
/// (a cell weighs its grid distance, or kStatusBlocked; a lattice edge the search rejected
/// weighs the tightest place its check saw) pops cells in decreasing order of the best
/// bottleneck; the first reached cell it pops ends it. Every other way from the start to the
/// goal passes a place at least as narrow.
bool narrowest_passage(const SearchGrid& sg, const std::vector<std::uint8_t>& reached, std::size_t start,
                       std::size_t goal, Narrowest* out) {
  const DistanceGrid& g = *sg.grid;
  const std::size_t n = g.cell_count();
  const auto weight = [&](std::size_t i) {
    return sg.penalty[i] < 0.0f ? kStatusBlocked : g.distance[i];
  };
  std::vector<float> best(n, -std::numeric_limits<float>::infinity());
  // Where each cell's bottleneck lies: a cell index, or -(k + 1) for the k-th rejected edge used.
  std::vector<std::int64_t> where(n, 0);
  std::vector<const Narrowest*> edges;
  std::vector<std::uint8_t> done(n, 0);
  // Largest bottleneck first; among equal ones the cell nearest the start, so that a tie (say,
  // a whole band of unknown space) names the place on the way, not a corner of the grid.
  using Entry = std::tuple<float, float, std::size_t>;
  std::priority_queue<Entry> open;
  const Eigen::Vector3i cs = g.cell(start);
  const auto toward_start = [&](const Eigen::Vector3i& c) { return -static_cast<float>((c - cs).cast<float>().norm()); };
  best[goal] = weight(goal);
  where[goal] = static_cast<std::int64_t>(goal);
  open.push({best[goal], toward_start(g.cell(goal)), goal});
  while (!open.empty()) {
    const std::size_t c = std::get<2>(open.top());
    open.pop();
    if (done[c]) continue;
    done[c] = 1;
    if (reached[c]) {
      if (where[c] >= 0) {
        const auto i = static_cast<std::size_t>(where[c]);
        out->clearance = best[c] <= kStatusBlocked ? -std::numeric_limits<double>::infinity() : best[c];
        out->where = g.centre(g.cell(i));
        out->status = g.status[i];
      } else {
        *out = *edges[static_cast<std::size_t>(-where[c] - 1)];
      }
      return true;
    }
    const Eigen::Vector3i cc = g.cell(c);
    for (const Neighbour& nb : neighbours()) {
      const Eigen::Vector3i cn = cc + nb.offset;
      if (!g.contains(cn)) continue;
      const std::size_t j = g.index(cn);
      if (done[j]) continue;
      float b = best[c];
      std::int64_t w = where[c];
      if (weight(j) < b) {
        b = weight(j);
        w = static_cast<std::int64_t>(j);
      }
      if (reached[j]) {  // every rejected edge has a reached end
        const auto e = sg.rejected_edges().find(sg.edge_key(c, j));
        if (e != sg.rejected_edges().end() && std::max(static_cast<float>(e->second.clearance), kStatusBlocked) < b) {
          b = std::max(static_cast<float>(e->second.clearance), kStatusBlocked);
          edges.push_back(&e->second);
          w = -static_cast<std::int64_t>(edges.size());
        }
      }
      if (b > best[j]) {
        best[j] = b;
        where[j] = w;
        open.push({b, toward_start(cn), j});
      }
    }
  }
  return false;
}

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v);  // no "-0.00"
  return buf;
}

std::string at(const Vec3& p) { return "[" + fixed(p.x()) + ", " + fixed(p.y()) + ", " + fixed(p.z()) + "]"; }

/// "narrowest passage at [x, y, z]: ..." for a no-path message.
std::string describe_narrowest(const Narrowest& n, const SearchGrid& sg, double spacing) {
  std::string m = "narrowest passage at " + at(n.where) + ": ";
  if (!std::isfinite(n.clearance)) {
    return m + (n.status == PointStatus::kUnknown ? "unknown space (unknown_is_free is off)"
                                                  : std::string(to_string(n.status)) + " space, never traversable");
  }
  const std::string r = "robot_radius + clearance " + fixed(sg.required) + " m";
  if (n.clearance < sg.required) {
    return m + fixed(n.clearance) + " m of clearance, " + fixed(sg.required - n.clearance) + " m less than " + r;
  }
  return m + fixed(n.clearance) + " m of clearance, less than " + r + " + check_spacing / 2 (" + fixed(0.5 * spacing) +
         " m) between the field's samples there";
}

/// Smallest field distance along the polyline, sampled every `spacing` (both ends included).
double sampled_min_distance(const DistanceField& field, const std::vector<Vec3>& w, double spacing) {
  std::vector<Vec3> points;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const int steps = std::max(1, static_cast<int>(std::ceil((w[i + 1] - w[i]).norm() / spacing)));
    for (int s = 0; s < steps; ++s) points.push_back(w[i] + (w[i + 1] - w[i]) * (static_cast<double>(s) / steps));
  }
  if (!w.empty()) points.push_back(w.back());
  double best = std::numeric_limits<double>::infinity();
  constexpr std::size_t kBatch = 4096;
  Points batch;
  FieldSamples samples;
  for (std::size_t begin = 0; begin < points.size(); begin += kBatch) {
    const std::size_t m = std::min(kBatch, points.size() - begin);
    batch.resize(3, static_cast<Eigen::Index>(m));
    for (std::size_t k = 0; k < m; ++k) batch.col(static_cast<Eigen::Index>(k)) = points[begin + k];
    field.evaluate(batch, samples, false);
    best = std::min(best, samples.distance.minCoeff());
  }
  return best;
}

/// The grid a request is planned on: the request's own, or one sampled from its field.
struct PlanningGrid {
  DistanceGrid sampled;
  const DistanceGrid* grid = nullptr;  // the request's grid or &sampled
  double grid_ms = 0.0;                // time spent sampling
};

/// Sets out->grid to the request's grid after checking it against the options, or samples one
/// from the request's field. Returns nothing, or why neither is usable.
std::optional<std::string> prepare_grid(const GlobalPlanRequest& request, const GridOptions& o, PlanningGrid* out) {
  const DistanceGrid* grid = request.grid;
  if (grid != nullptr) {
    if (std::abs(grid->resolution - o.resolution) > 1e-9 * o.resolution || grid->cell_count() == 0 ||
        grid->status.size() != grid->cell_count()) {
      return "the given grid has resolution " + std::to_string(grid->resolution) + " m and " +
             std::to_string(grid->cell_count()) + " cells; expected the planner's resolution " +
             std::to_string(o.resolution) + " m and matching distance and status arrays";
    }
    out->grid = grid;
    return std::nullopt;
  }
  if (request.field == nullptr) return "the request has no field and no grid";
  const Aabb bounds = request.bounds.empty() ? request.field->bounds() : request.bounds;
  const auto tg = Clock::now();
  try {
    out->sampled = sample_distance_grid(*request.field, bounds, o.resolution);
  } catch (const Error& e) {
    return std::string(e.what());
  }
  out->grid_ms = ms_since(tg);
  out->grid = &out->sampled;
  return std::nullopt;
}

/// The start or goal: in the grid, its nearest cell usable, the segment to it clear. Sets
/// *index to the cell; returns status kFound, or `status` with the reason. With `escaped` (the
/// start), a point that fails so but is clear of the obstacles joins the grid by
/// SearchGrid::escape instead; *escaped then says what distance the way there keeps.
GlobalPlanResult check_end(const SearchGrid& sg, const Vec3& p, const char* what, GlobalPlanStatus status,
                           const std::string& who, std::size_t* index, double* escaped = nullptr) {
  const DistanceGrid& grid = *sg.grid;
  const std::string needs = "robot_radius + clearance " + fixed(sg.required) + " m";
  const Eigen::Vector3i c = grid.nearest_cell(p);
  if (!grid.contains(c)) {
    return failure(status, who + ": the " + what + " " + text(p) + " is outside the planning grid");
  }
  *index = grid.index(c);
  GlobalPlanResult ok;
  ok.status = GlobalPlanStatus::kFound;
  double d = std::numeric_limits<double>::quiet_NaN();
  Narrowest narrowest;
  const bool usable = sg.usable[*index] != 0;
  if (usable && sg.connect(p, *index, &d, &narrowest)) return ok;
  if (escaped != nullptr && sg.checker().has_field()) {
    PointStatus at_p = PointStatus::kObserved;
    double from = 0.0;
    sg.checker().sample(p, &from, &at_p);
    // A start that keeps the radius itself (only its nearest cell centre does not) needs no more.
    from = std::min(from, sg.required);
    if (from > 0.0 && status_passable(at_p, sg.unknown_is_free) && sg.escape(p, from, index)) {
      *escaped = from;
      return ok;
    }
  }
  if (!usable) {
    return failure(status, who + ": the " + what + " " + text(p) + " is blocked: its nearest cell centre " +
                               at(grid.centre(c)) + " has grid distance " + fixed(grid.distance[*index]) + " m (" +
                               to_string(grid.status[*index]) + "), usable from " + needs +
                               (escaped != nullptr ? ", and no usable cell nearby is reached without coming closer" : ""));
  }
  return failure(status, who + ": the " + what + " " + text(p) + " is blocked: field distance " + fixed(d) +
                             " m there, and the way to its nearest cell centre " + at(grid.centre(c)) +
                             " keeps at best " + fixed(narrowest.clearance) + " m, needs " + needs);
}

/// The status and message of a search that found no path: the expansion limit, or no way
/// through with the narrowest passage the search met.
void describe_no_path(const SearchOutcome& outcome, const SearchGrid& sg, std::size_t start, std::size_t goal,
                      const std::string& who, double check_spacing, GlobalPlanResult* r) {
  r->status = outcome.hit_limit ? GlobalPlanStatus::kExpansionLimit : GlobalPlanStatus::kNoPath;
  if (outcome.hit_limit) {
    r->message = who + ": stopped after " + std::to_string(outcome.expansions) + " expansions (max_expansions)";
    return;
  }
  r->message = who + ": no path: the goal is not reachable keeping robot_radius + clearance " + fixed(sg.required) +
               " m (" + std::to_string(outcome.expansions) + " cells searched)";
  Narrowest narrowest;
  if (narrowest_passage(sg, outcome.reached, start, goal, &narrowest)) {
    r->message += "; " + describe_narrowest(narrowest, sg, check_spacing);
  }
}

/// The path's cells; with merge_collinear only its turning points (and its last cell).
std::vector<Eigen::Vector3i> path_cells(const DistanceGrid& grid, const std::vector<std::size_t>& found,
                                        bool merge_collinear) {
  std::vector<Eigen::Vector3i> cells;
  for (std::size_t k = 0; k < found.size(); ++k) {
    const Eigen::Vector3i c = grid.cell(found[k]);
    if (merge_collinear && cells.size() >= 2 && k + 1 < found.size() &&
        (c - cells.back()) == (cells.back() - cells[cells.size() - 2])) {
      cells.back() = c;
      continue;
    }
    cells.push_back(c);
  }
  return cells;
}

/// Waypoints: the start, the cells' centres, the goal (no two consecutive ones equal).
std::vector<Vec3> waypoints(const Vec3& start, const DistanceGrid& grid, const std::vector<Eigen::Vector3i>& cells,
                            const Vec3& goal) {
  std::vector<Vec3> w{start};
  for (const Eigen::Vector3i& c : cells) {
    const Vec3 p = grid.centre(c);
    if ((p - w.back()).norm() > 1e-9) w.push_back(p);
  }
  if ((goal - w.back()).norm() > 1e-9) w.push_back(goal);
  return w;
}

/// The path's smallest clearance: the field's, sampled along it, or with only the grid the
/// smallest at its cell centres (the segments between them are proven to keep
/// robot_radius + clearance).
double min_clearance(const DistanceField* field, const DistanceGrid& grid, const std::vector<Eigen::Vector3i>& cells,
                     const std::vector<Vec3>& w, double check_spacing) {
  if (field != nullptr) return sampled_min_distance(*field, w, check_spacing);
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& c : cells) least = std::min(least, double{grid.distance[grid.index(c)]});
  return least;
}

double polyline_length(const std::vector<Vec3>& w) {
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) length += (w[k + 1] - w[k]).norm();
  return length;
}

}  // namespace

GlobalPlanResult GridPlanner::plan(const GlobalPlanRequest& request) const {
  const auto t0 = Clock::now();
  GridOptions o = options_;
  if (request.robot_radius >= 0.0) o.robot_radius = request.robot_radius;
  const std::string who = name();
  if (!request.start.allFinite() || !request.goal.allFinite()) {
    return failure(GlobalPlanStatus::kInvalidInput, who + ": start and goal must be finite");
  }
  PlanningGrid planning;
  if (const auto unusable = prepare_grid(request, o, &planning)) {
    return failure(GlobalPlanStatus::kInvalidInput, who + ": " + *unusable);
  }
  const DistanceGrid& grid = *planning.grid;

  const auto ts = Clock::now();
  // With a given grid the request's field, when set, still serves the exact segment checks.
  const SearchGrid sg(grid, request.field, o);
  std::size_t start = 0, goal = 0;
  double escaped_from = std::numeric_limits<double>::quiet_NaN();
  GlobalPlanResult check =
      check_end(sg, request.start, "start", GlobalPlanStatus::kStartBlocked, who, &start, &escaped_from);
  if (check.status == GlobalPlanStatus::kFound) {
    check = check_end(sg, request.goal, "goal", GlobalPlanStatus::kGoalBlocked, who, &goal);
  }
  if (check.status != GlobalPlanStatus::kFound) {
    check.grid_cells = grid.cell_count();
    check.grid_ms = planning.grid_ms;
    check.total_ms = ms_since(t0);
    return check;
  }

  SearchOutcome outcome = search(sg, start, goal);
  GlobalPlanResult r;
  r.grid_cells = grid.cell_count();
  r.expansions = outcome.expansions;
  r.grid_ms = planning.grid_ms;
  if (outcome.cells.empty()) {
    describe_no_path(outcome, sg, start, goal, who, o.check_spacing, &r);
    r.search_ms = ms_since(ts);
    r.total_ms = ms_since(t0);
    return r;
  }

  const std::vector<Eigen::Vector3i> cells = path_cells(grid, outcome.cells, merge_collinear());
  r.path.waypoints = waypoints(request.start, grid, cells, request.goal);
  r.min_clearance_m = min_clearance(request.field, grid, cells, r.path.waypoints, o.check_spacing);
  r.length_m = polyline_length(r.path.waypoints);
  r.status = GlobalPlanStatus::kFound;
  r.cost = outcome.cost;
  r.search_ms = ms_since(ts);
  r.total_ms = ms_since(t0);
  std::ostringstream m;
  m << who << ": path of " << r.path.waypoints.size() << " waypoints, " << r.length_m << " m, min clearance "
    << r.min_clearance_m << " m, " << r.expansions << " expansions over " << r.grid_cells << " cells, "
    << sg.checker().field_points() << " field points for the clearance checks";
  if (!std::isnan(escaped_from)) {
    m << "; the start is too close to an obstacle for its nearest cell (robot_radius + clearance " << fixed(sg.required)
      << " m): the path joins the grid at " << at(grid.centre(grid.cell(start))) << " by a straight way keeping "
      << fixed(escaped_from) << " m";
  }
  r.message = m.str();
  return r;
}

}  // namespace c3to::global_planners
