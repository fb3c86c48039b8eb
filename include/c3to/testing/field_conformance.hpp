#pragma once
// The DistanceField conformance checks: what every field plugin (ours and third parties') must
// satisfy, checked against exact ground truth on a small world.
//
// Each check takes a field (or a way to build one), returns the list of violations it found and
// never throws for a bad field, so that a test can assert both that a field conforms and that a
// deliberately broken field does not. field_conformance_gtest.hpp wraps them as GoogleTest tests;
// the installed CMake function c3to_add_field_conformance_test() builds such a test.
//
// The contract (docs/fields.md):
//  - sign:          observed points deeper than `accuracy` inside a solid read < 0, observed
//                   points farther than `accuracy` outside read > 0; under unknown_space:
//                   occupied, unknown points inside solids must read < 0 as well;
//  - zero crossing: across the surface (surface point +- (1.5 accuracy + 1 mm) along the
//                   normal, the outer point observed, the inner one observed or unknown under
//                   occupied) the value goes from > 0 to < 0;
//  - accuracy:      within `band` of a surface, observed points read within `accuracy` of exact;
//  - gradient:      matches central finite differences, and points away from the nearest
//                   surface (cosine >= 0.5 with the exact gradient, where the nearest primitive
//                   is nearer than the next by more than 2 accuracy), at observed points between
//                   2 accuracy and `band` from a surface;
//  - status:        outside bounds() and for non-finite points kOutside with a finite value; a
//                   point that no ray came near, if reported kUnknown, reads < 0 under
//                   unknown_space: occupied and exactly unknown_distance with zero gradient under
//                   fixed, and so does every outside point; fields without unknown space that
//                   are exact everywhere read the exact value outside too;
//  - batching:      one batch of N points equals N single-point queries;
//  - threads:       a snapshot queried from several threads at once (while the source integrates
//                   another scan, when it maps) gives the single-threaded answer, and the new
//                   snapshot has a larger revision.

#include <c3to/distance_field.hpp>
#include <c3to/sensor_sim.hpp>
#include <c3to/world.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace c3to::testing {

/// What a factory is asked to build. Fields without unobserved space ignore it.
struct FieldRequest {
  std::string unknown_space = "free";  ///< "occupied", "free" or "fixed": pass as the field's unknown_space
  double unknown_distance = 0.25;      ///< pass as the field's unknown_distance
};

/// Builds the field under test from its own inputs (primitives, a mesh, the scans, ...).
/// It may throw; the checks report that as a violation.
using FieldFactory = std::function<std::shared_ptr<FieldSource>(const FieldRequest&)>;

/// What the field promises. Defaults suit an exact field.
struct FieldContract {
  double accuracy = 1e-6;          ///< metres: |value - exact| in observed space within `band`
  double band = 0.5;               ///< metres from a surface where the accuracy and gradients are checked
  double fd_step = 1e-6;           ///< metres, central finite differences
  double gradient_tolerance = 1e-4;  ///< max |gradient - finite difference| per component
  double outlier_fraction = 0.0;   ///< share of checked points a geometric check may fail (kinks of
                                   ///< interpolants, medial axes, surfaces seen at grazing angles)
  double batch_tolerance = 0.0;    ///< max |batched - single| (distance and gradient)
  bool has_unknown_space = false;  ///< takes unknown_space / unknown_distance; statuses are checked
                                   ///< under each value, and the field must report unknown points
  bool exact_outside = false;      ///< outside bounds() the value is still exact within accuracy
  int min_checked = 30;            ///< a check that finds fewer points to test is itself a violation
};

/// The world the field is built on, the region probed, and the scans of it.
struct ConformanceWorld {
  World truth;                       ///< exact signed distance of the solids
  Aabb region;                       ///< where probe points are drawn (inside the field's bounds)
  std::vector<SensorScan> scans;     ///< what a mapping field integrates (may be empty)
  std::vector<SensorScan> extra_scans;  ///< integrated during the thread check (may be empty)
};

/// The standard world: a sphere, a box and a cylinder in [-0.5, -2.5, -0.5] .. [3.5, 2.5, 2.5],
/// seen by three 160 x 120 depth-camera scans (c3to/sensor_sim.hpp) from x = 0 .. 0.3.
const ConformanceWorld& standard_world();
/// The standard world's primitives as a `world:` YAML list (for analytic_field's `world`).
std::string standard_world_yaml();
/// Writes the standard world's solids as one closed, outward-oriented triangle mesh (OBJ):
/// a 48 x 24 UV sphere, a 12-triangle box and a 48-sided capped cylinder (at most 4 mm from
/// the exact primitives).
void write_standard_world_obj(const std::string& path);
/// Integrates every scan into `source` (which must have a map updater) and waits until current.
void integrate_scans(FieldSource& source, const std::vector<SensorScan>& scans);

struct Violation {
  std::string check;   ///< "sign", "zero_crossing", "accuracy", "gradient", "status", "batch", "threads", "build"
  std::string detail;  ///< what was expected and what was read, with the point
};
using Violations = std::vector<Violation>;

/// One line per violation (at most `limit`, then a count of the rest).
std::string format(const Violations& violations, std::size_t limit = 12);

Violations check_sign(const DistanceField& field, const ConformanceWorld& world, const FieldContract& contract,
                      const FieldRequest& request);
Violations check_zero_crossing(const DistanceField& field, const ConformanceWorld& world, const FieldContract& contract,
                               const FieldRequest& request);
Violations check_accuracy(const DistanceField& field, const ConformanceWorld& world, const FieldContract& contract);
Violations check_gradient(const DistanceField& field, const ConformanceWorld& world, const FieldContract& contract);
Violations check_status(const DistanceField& field, const ConformanceWorld& world, const FieldContract& contract,
                        const FieldRequest& request);
Violations check_batch(const DistanceField& field, const ConformanceWorld& world, const FieldContract& contract);
/// Needs the source: integrates world.extra_scans (when it maps) while threads query.
Violations check_threads(FieldSource& source, const ConformanceWorld& world, const FieldContract& contract);

/// Builds fields once per request and runs the checks on them.
class ConformanceSuite {
 public:
  ConformanceSuite(FieldFactory factory, FieldContract contract, const ConformanceWorld& world = standard_world());

  /// The geometric checks (sign, zero crossing, accuracy, gradient) under unknown_space: free,
  /// where an unobserved solid interior cannot hide the observed surface.
  Violations geometry();
  /// Statuses and unknown/outside values under occupied, free and fixed (one field each), or
  /// under the default request for a field without unknown space.
  Violations status();
  Violations batch();
  Violations threads();
  /// Everything above.
  Violations all();

  const FieldContract& contract() const { return contract_; }
  /// The field built for `request` (built on first use and kept, shared with the checks), e.g.
  /// for planning tests on the same fields. Throws c3to::Error when the factory fails.
  std::shared_ptr<FieldSource> field(const FieldRequest& request);

 private:
  /// The field built for `request`, or null with a "build" violation appended.
  std::shared_ptr<FieldSource> source(const FieldRequest& request, Violations& out);

  FieldFactory factory_;
  FieldContract contract_;
  const ConformanceWorld& world_;
  std::vector<std::pair<std::string, std::shared_ptr<FieldSource>>> built_;
};

}  // namespace c3to::testing
