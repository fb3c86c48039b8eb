// analytic_field: the exact signed distance of a world: the scenario's ground truth (primitives,
// mesh or OctoMap, handed over in the CreationContext) or a world of primitives given as a
// parameter (c3to/world.hpp). The oracle of tests, scenarios and benchmarks. Exact geometry is
// known everywhere, so by default the field is unbounded: every finite point reads kObserved (a
// start beside the obstacles, outside their box, is known space). Explicit bounds_min/bounds_max
// restore a bounded field whose points outside read kOutside (still with the exact distance).

#include "analytic_options.hpp"

#include <c3to/error.hpp>
#include <c3to/ground_truth.hpp>
#include <c3to/plugin.hpp>
#include <c3to/world.hpp>

namespace {

using c3to::Aabb;

class AnalyticFieldSource final : public c3to::FieldSource {
 public:
  static void declare(c3to::ParamSchema& s) { c3to::analytic_field::analytic_options().declare(s); }

  AnalyticFieldSource(const c3to::Params& p, const c3to::CreationContext& context) {
    const c3to::analytic_field::AnalyticOptions o = c3to::analytic_field::analytic_options().read(p);
    c3to::GroundTruthPtr truth = context.ground_truth;
    if (!o.world_file.empty() || !o.world.empty()) {
      const bool from_file = !o.world_file.empty();
      c3to::World world;
      try {
        world = from_file ? c3to::load_world_file(o.world_file)
                          : c3to::parse_world(o.world, p.origin() + " parameter 'world'");
      } catch (const c3to::Error& e) {
        // A generated scenario's file, named by ${scenario}, lists no world: say what serves it.
        throw c3to::Error(std::string(e.what()) + (from_file ? " (to fly the scenario's own ground truth, generated or "
                                                               "not, leave world_file and world empty)"
                                                             : ""));
      }
      if (world.primitives().empty()) {
        // Its distance would be +inf everywhere, which no cost term can use.
        throw c3to::Error(p.origin() + ": analytic_field: the world " +
                          (from_file ? "file " + o.world_file : std::string("parameter")) +
                          " has no primitives (an analytic field needs at least one, e.g. the floor plane); leave "
                          "world_file and world empty to serve the scenario's ground truth, whatever its kind");
      }
      truth = std::make_shared<c3to::AnalyticGroundTruth>(std::move(world));
    } else if (!truth) {
      throw c3to::ScenarioRequired(p.origin() + ": analytic_field has no world: give 'world_file' or 'world', or run it on a "
                        "scenario (c3to plan, fly, bench and replay hand it the scenario's ground truth)");
    }
    if (truth->bounds().empty()) {
      throw c3to::Error(p.origin() + ": analytic_field: the scenario's ground truth (" + truth->describe() +
                        ") has no solid, whose distance no cost term could use");
    }
    Aabb bounds{o.bounds_min, o.bounds_max};
    const bool bounded = bounds.min != bounds.max;
    if (!bounded) {
      bounds = truth->bounds();
    } else if (bounds.empty()) {
      throw c3to::Error(p.origin() + ": bounds_min must be <= bounds_max on every axis");
    }
    field_ = c3to::make_ground_truth_field(std::move(truth), bounds, bounded);
  }

  c3to::FieldPtr snapshot() const override { return field_; }

 private:
  c3to::FieldPtr field_;
};

}  // namespace

C3TO_PLUGIN("analytic_field",
            c3to::make_class<c3to::FieldSource, AnalyticFieldSource>(
                "analytic_field", "Exact signed distance of the scenario's ground truth, or of given primitives (the oracle)"))
