#pragma once
// The A/B benchmark: a bench file names a matrix of pipeline configurations x scenarios x seeds
// and a mode; run_bench() expands it into runs, executes them in one process (so that ratios
// are measured side by side) and returns one RunRecord per run; write_bench_outputs() turns the
// rows into results.csv, results.json, summary.md and an OMPL benchmark log. A failing
// configuration is a row with its status, never an exception out of run_bench().
//
//   name: paper_table2                  # required
//   description: one line               # optional
//   mode: plan                          # plan (default): repeated warm plans on one field;
//                                       # fly: one closed-loop flight per run (c3to/flight.hpp);
//                                       # accuracy: the field against the exact ground truth
//                                       # on a grid (no planning; docs/bench.md)
//   flight: {max_time_s: 60, replanning_period_s: 0.5, step_s: 0.02, lidar_rate_hz: 10,  # fly
//            prior_survey_m: 0,      # metres between prior-map survey poses (0: none; FlightOptions)
//            nearer_goal_attempts: 3, detour_to_via_when_stuck: 2, global_replan_when_stuck: 4,
//            teacher_guard: true}    # FlightOptions' defaults and ranges (flight_option_table())
//   accuracy: {resolution: 0.05, range: 1.8,                   # accuracy mode only
//              box_min: [x, y, z], box_max: [x, y, z]}  # or window: [x, y, z]
//                                       # the field is queried at the voxel centres of box_min..
//                                       # box_max (default: the ground truth's bounds; window: a
//                                       # box of that size centred on each scenario's start, the
//                                       # local planner's window at the first plan) spaced by
//                                       # resolution (metres, default 0.05); a point counts where
//                                       # the field reports it observed and its true distance is
//                                       # in [0, range) (metres, default 1.8; Voxblox's
//                                       # simulation_eval rule), and again in a strict mask
//                                       # where the field's distance is > 0 as well; a grid of
//                                       # more than 2e8 points is refused
//   repetitions: 20                     # timed plans per run (default 20; the paper averages 20)
//   warmup: 1                           # untimed plans before them (default 1)
//   seeds: [1]                          # one run per seed per cell (default [1])
//   samples: 401                        # trajectory samples for the ground-truth metrics (default 401)
//   nominal_speed: 1.0                  # m/s, the planner's time scale (default 1.0)
//   start: free                         # plan mode: free (default): the paper's free start, whose
//                                       # start velocity and acceleration the optimiser picks (the
//                                       # paper's tables); state: from the scenario's start state
//                                       # (its start_velocity, zero acceleration, fixed), as
//                                       # `c3to plan` and a flight's first plan
//   dynamic_limits: {max_velocity: 3.0, max_acceleration: 5.0}   # counted as violations (defaults)
//   pipelines:                          # configurations, in order
//     - file: ../pipelines/ceres.yaml   # a pipeline file as it is (relative to this file)
//       label: ceres                    # default: the file's stem
//     - base: ../pipelines/ceres.yaml   # a base pipeline edited by key path, then validated
//       label: c3to                     # prefix of the generated labels
//       set:                            # overrides applied to every variant (in a flow map
//         stages[1].costs[1].sigma: 1.5 # {...}, quote keys holding '[': {"stages[1].x": 1})
//       variants:                       # optional: named override sets (one configuration each)
//         - {label: voxel, set: {field: {plugin: voxel_esdf_field, params: {...}}}}
//       local_planner: {plugin: astar, params: {resolution: 0.2}}   # optional: a global_planner
//                                       # class plans in the window instead of the stages (the
//                                       # paper's grid baselines); metrics as for a trajectory,
//                                       # without velocity, acceleration and jerk (a polyline)
//       grid:                           # optional: every combination of the listed values
//         stages[0].solver.params.max_iterations: [50, 30]            # axis named by its path, or
//         iter_main: {key: stages[1].solver.params.max_iterations, values: [50, 30, 10]}
//         solver: {key: [stages[0].solver.plugin, stages[1].solver.plugin], values: [...]}  # one
//                                       # value for several paths
//   scenarios:
//     - file: ../scenarios/s1_corridor_one_obstacle.yaml
//       label: S1                       # default: the scenario's name
//       seeds: [1, 2, 3]                # a generated scenario (`generator:`): one scenario per
//                                       # generator seed, labelled "<label> seed=N"
//       scans: [[x, y, z], ...]         # sensor positions whose simulated LiDAR scans build the
//                                       # map of fields with a MapUpdater (default: the start;
//                                       # plan and accuracy modes), or
//       scans: {path_spacing: 1.0, path_length: 4.0}  # the global path's waypoints within
//                                       # path_length m of path, one every path_spacing m (the
//                                       # first included): each generated seed along its own path
//       lidar: {channels: 32, horizontal_samples: 720, vertical_fov_min_deg: -45,
//               vertical_fov_max_deg: 30, max_range: 20, range_noise_stddev: 0}
//                                       # the defaults shown are plan mode's; in fly mode the keys
//                                       # given change the flight's LiDAR (default_flight_lidar():
//                                       # 16 rings, +-15 deg, 360 steps, 30 m, no noise), e.g.
//                                       # {range_noise_stddev: 0.03} for seeds that differ
//   paper:                              # optional: published figures shown beside ours
//     source: "C-3TO, Table II"
//     hardware: "AMD Ryzen 7 7735HS CPU 3.20 GHz, 32 GB RAM"
//     rows:                             # matched on configuration label or axis values (+ scenario)
//       - {match: {iter_ini: 50, iter_main: 50, n_ESDF: 5}, scenario: S1,
//          loop_ms: [418, 327, 576], clearance_m: [1.04, 0.82], length_m: 4.54}
//
// Key paths: dot-separated keys and [index] for list entries, e.g. `field.plugin`,
// `stages[1].costs[1].samples`, `field.params.voxel_size`. Every path and value is checked
// against the pipeline's structure and the named plugin's parameter schema when the bench file
// is read; errors name the bench file, line and column, and the closest known key.
// A run's string parameters may contain ${scenario} (the scenario file) and ${seed}.

#include "c3to/flight.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/scenario.hpp"
#include "c3to/sensor_sim.hpp"
#include "c3to/types.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace c3to {

/// One pipeline configuration of the matrix.
struct BenchConfiguration {
  std::string label;                          ///< unique within the bench
  std::string group;                          ///< the label without its grid axes (entry + variant)
  std::string pipeline_text;                  ///< the full pipeline YAML after overrides (provenance)
  std::string origin;                         ///< where it came from: "bench.yaml:12:5 (base.yaml + overrides)"
  std::vector<std::pair<std::string, std::string>> axes;  ///< grid axis name -> value, in grid order
  std::map<std::string, std::string> overrides;           ///< key path -> value (YAML flow text)
  PipelineConfig pipeline;                    ///< parsed and validated
  /// A global_planner class (grid A*, Lazy Theta*) that replaces the pipeline's stages: it plans
  /// from the start to the pipeline's local goal inside the local window, on the same field.
  std::optional<ComponentConfig> local_planner;
};

/// One scenario of the matrix.
struct BenchScenario {
  std::string label;
  /// The bench file's entry it came from: its label, the same for every seed of a generated
  /// family (`seeds:`); the summary pools a family's runs into one table.
  std::string family;
  std::string file;                 ///< absolute path (substituted for ${scenario})
  Scenario scenario;
  std::vector<Vec3> scans;          ///< sensor positions of the mapping scans (plan, accuracy)
  LidarOptions lidar;               ///< the simulated LiDAR of the mapping scans
  bool lidar_given = false;         ///< the bench file set `lidar:` (fly mode uses it then)
};

/// A published figure row (the paper's tables), shown in a labelled column beside ours.
struct PaperRow {
  std::map<std::string, std::string> match;  ///< axis name (or "label") -> value
  std::string scenario;                      ///< empty: any scenario
  std::vector<double> loop_ms;               ///< mean, min, max (as published)
  std::vector<double> clearance_m;           ///< mean, min
  double length_m = 0.0;
};

struct PaperReference {
  std::string source;    ///< e.g. "C-3TO paper, Table II"
  std::string hardware;  ///< the paper's machine, printed beside every published figure
  std::vector<PaperRow> rows;
};

/// A bench file, read and validated.
struct BenchSpec {
  std::string name;
  std::string description;
  std::string source;                 ///< the bench file
  std::string text;                   ///< its full text (provenance)
  std::string mode = "plan";
  int repetitions = 20;
  int warmup = 1;
  std::vector<std::uint64_t> seeds = {1};
  int samples = 401;
  double nominal_speed = 1.0;
  /// plan mode's start (`start: free | state`): true (default), the paper's Planner::plan(Vec3);
  /// false, plan(VehicleState) from the scenario's start and start_velocity at zero acceleration.
  bool free_start = true;
  double max_velocity = 3.0;          ///< m/s: samples above count as dynamic violations
  double max_acceleration = 5.0;      ///< m/s^2
  /// fly mode: the flight's options, the `flight:` block's keys set (flight_option_table()
  /// names them; c3to/flight.hpp lists the keys the block takes), the others FlightOptions'
  /// defaults. Each run sets seed, nominal_speed, v_max and a_max (from `dynamic_limits`) and
  /// the LiDAR (a scenario's `lidar:`) on a copy.
  FlightOptions flight;
  /// accuracy mode: `accuracy: {resolution: 0.05, range: 1.8, box_min: [...], box_max: [...]}`
  double accuracy_resolution = 0.05;  ///< metres between the evaluation grid's points
  double accuracy_range = 1.8;        ///< metres: points whose true distance is in [0, range) count
  Aabb accuracy_box;                  ///< the evaluation box; empty: the ground truth's bounds
  Vec3 accuracy_window = Vec3::Zero();  ///< metres; non-zero: the box of this size centred on the start
  std::vector<std::string> axis_names;        ///< union of the grid axes, in first-seen order
  std::vector<BenchConfiguration> configurations;
  std::vector<BenchScenario> scenarios;
  PaperReference paper;

  /// Runs in matrix order: configuration-major, then scenario, then seed.
  int run_count() const { return static_cast<int>(configurations.size() * scenarios.size() * seeds.size()); }
};

/// Reads a bench file (see the top of this header). Plugins named by the pipelines are loaded
/// into `registry`. Throws c3to::Error naming file:line:column and key for anything invalid.
BenchSpec load_bench(const std::string& path, PluginRegistry& registry);

/// One run: one configuration on one scenario with one seed.
struct RunRecord {
  int index = 0;                      ///< position in the matrix (stable across shards)
  std::string configuration;
  std::string scenario;
  std::uint64_t seed = 0;
  std::string mode;
  std::vector<std::pair<std::string, std::string>> axes;

  /// "ok" and the planner's statuses (c3to/planner.hpp), "in_collision_ground_truth" when the
  /// plan is safe on its field but not on the ground truth (a sample closer to the ground
  /// truth's solids than the scenario's robot_radius, as a flight's collision), "setup_failed" when the
  /// configuration could not be built for this scenario, "error" for an exception in the run;
  /// in accuracy mode "ok", or "no_observed_points" when the field observes none of the grid.
  std::string status = "error";
  bool success = false;
  std::string message;

  std::vector<double> loop_times_ms;  ///< every timed plan, wall clock
  std::vector<double> cpu_times_ms;   ///< every timed plan, CPU time of the planning thread
  /// Named metrics in a fixed order (see bench_metric_names()); NaN where not measured.
  std::map<std::string, double> metrics;
  std::vector<Vec3> trajectory;       ///< world-frame positions (for the top views), <= 101 points
  std::string field_description;      ///< the planning field's describe() (kernel/ISA for SIRENs)
};

/// The metric columns, in output order. Names ending in "_ms" are timings (not deterministic).
const std::vector<std::string>& bench_metric_names();

/// How the machine and the build that ran a bench are described in every output.
struct Provenance {
  std::string git_revision;  ///< `git describe --always --dirty` of the source the binary was built from (taken at build time), or "unknown"
  std::string version;       ///< c3to version
  std::string build_type;    ///< CMAKE_BUILD_TYPE
  std::string compiler;      ///< compiler id and version
  std::string cxx_flags;     ///< the flags of that build type
  std::string cpu_model;     ///< /proc/cpuinfo "model name"
  std::string cpu_isa;       ///< "avx512f avx2 fma" (the SIMD extensions the CPU reports)
  std::string hostname;
  std::string date_utc;      ///< ISO 8601 start time
  std::string command;       ///< the command line
};
Provenance current_provenance(const std::string& command);

struct BenchResults;

struct BenchOptions {
  /// Run only the runs whose index % shard_count == shard_index (0-based; default: all).
  int shard_index = 0;
  int shard_count = 1;
  /// When not empty, only these run indices (to rerun one row).
  std::vector<int> only;
  /// Called after every run with (runs done, runs in this slice, the record, seconds elapsed).
  std::function<void(int, int, const RunRecord&, double)> progress;
  /// Called after every run with the results so far (the rows done, in run order), after
  /// `progress`: `c3to bench` writes its outputs from them, so that a bench stopped part way
  /// keeps the runs it finished.
  std::function<void(const BenchResults&)> checkpoint;
};

struct BenchResults {
  BenchSpec spec;
  Provenance provenance;
  std::string shard = "1/1";          ///< "K/N" of a slice, or the list of merged slices
  std::vector<RunRecord> rows;        ///< ordered by index
};

/// Runs the slice of `spec` chosen by `options`. Never throws for a failing run (see
/// RunRecord::status).
BenchResults run_bench(const BenchSpec& spec, const BenchOptions& options, PluginRegistry& registry,
                       const Provenance& provenance);

/// Writes results.csv, results.json, summary.md and ompl/<scenario>.log into `directory`.
void write_bench_outputs(const BenchResults& results, const std::string& directory);

/// Reads the results.json of each slice directory and combines them (rows by index). Throws
/// c3to::Error when the slices come from different bench files or hold the same run twice.
BenchResults merge_bench_results(const std::vector<std::string>& directories);

/// A benchmark mode: how one run is executed. `plan` is built in; others register themselves.
class BenchMode {
 public:
  virtual ~BenchMode() = default;
  /// Executes one run and fills `record` (status, success, metrics ...). May throw: the bench
  /// turns an exception into a row with status "error".
  virtual void run(const BenchSpec& spec, const BenchConfiguration& configuration, const BenchScenario& scenario,
                   std::uint64_t seed, PluginRegistry& registry, RunRecord& record) = 0;
};
using BenchModeFactory = std::function<std::unique_ptr<BenchMode>()>;
/// The registered modes by name ("plan", ...).
std::map<std::string, BenchModeFactory>& bench_modes();

}  // namespace c3to
