#pragma once
// siren_field's parameters: the schema (names, defaults, documentation) and their parsing into
// one plain settings struct. No behaviour beyond checking values.

#include "siren_snapshot.hpp"
#include "siren_trainer.hpp"
#include "training_samples.hpp"

#include <c3to/params.hpp>

#include <cstdint>
#include <string>

namespace c3to::siren {

enum class TrainerKind {
  kFused,     ///< FusedTrainer: hand-derived gradients on BLAS products (fused_trainer.hpp)
  kLibtorch,  ///< SirenTrainer: libtorch autograd (the reference)
};

struct SirenFieldConfig {
  std::string origin;          ///< where the values come from, for messages
  std::string model;           ///< TorchScript file to load; empty: a new network
  FusedKernel kernel = FusedKernel::kAuto;
  std::string evaluator = "auto";  ///< auto, fused, autograd, autograd_pointwise
  Aabb bounds;
  bool bounds_given = false;   ///< bounds_min != bounds_max
  /// Without bounds, a new network's box is the observed box grown by this (m), and grows with
  /// it (network_box.hpp).
  double bounds_margin = 1.0;
  int hidden_layers = 4, hidden_width = 256;
  float omega0_first = 30.0f, omega0 = 30.0f;
  std::uint64_t seed = 1;
  int threads = 1;
  TrainerKind trainer = TrainerKind::kFused;
  TrainingOptions training;
  RaySampleOptions rays;
  TeacherSampleOptions teacher_samples;
  std::int64_t epochs_initial = 50, initial_updates = 5, epochs = 10;
  double max_range = 100.0;
  std::size_t surface_memory = 200000;
  double recent_surface_fraction = 0.0;
  std::string snapshot_file;
  UnknownSpace unknown_space = UnknownSpace::kFree;  ///< what unknown and outside points read
  double unknown_distance = 0.0;                    ///< under UnknownSpace::kFixed
  double teacher_observed_cell = 0.0;               ///< m; 0: the observed box alone gives the status
};

void declare_siren_params(ParamSchema& s);

/// Reads every parameter of `p` (checked against the schema already). Throws c3to::Error naming
/// p.origin() for values the schema cannot check alone (bounds_min > bounds_max, bounds_margin 0).
SirenFieldConfig parse_siren_params(const Params& p);

/// "fused" -> kFused, ... ; "auto" is resolved by the caller.
Evaluator parse_evaluator(const std::string& name);

}  // namespace c3to::siren
