#pragma once
// siren_field's options: one plain settings struct and the table that binds each member to its
// parameter (the schema, the copy from parameters and the range check). No behaviour beyond
// checking values.

#include "siren_snapshot.hpp"
#include "siren_trainer.hpp"
#include "training_samples.hpp"

#include <c3to/option_table.hpp>

#include <cstdint>
#include <string>

namespace c3to::siren {

enum class TrainerKind {
  kFused,     ///< FusedTrainer: hand-derived gradients on BLAS products (fused_trainer.hpp)
  kLibtorch,  ///< SirenTrainer: libtorch autograd (the reference)
};

/// The options of siren_field (the defaults of the nested training, ray and teacher settings are
/// those of their own structs). siren_options() binds every option once to its parameter.
struct SirenFieldConfig {
  std::string origin;          ///< where the values come from, for messages (not an option)
  std::string model;           ///< TorchScript file to load; empty: a new network
  FusedKernel kernel = FusedKernel::kAuto;
  std::string evaluator = "auto";  ///< auto, fused, autograd, autograd_pointwise
  /// The map box, metres; bounds_min == bounds_max: none given (see bounds_given()).
  Vec3 bounds_min = Vec3::Zero();
  Vec3 bounds_max = Vec3::Zero();
  /// Without bounds, a new network's box is the observed box grown by this (m, >= 0.01), and
  /// grows with it (network_box.hpp).
  double bounds_margin = 1.0;
  /// The inputs' normalisation: 0, each axis's half extent of the box maps to 1 (the box to
  /// [-1, 1]^3); > 0 (m), this many metres map to 1 on every axis, centred on the box, so that
  /// the network's spatial frequencies do not change with the size of the map.
  double input_half_size = 0.0;
  /// The box whose normalisation the inputs take (normalise_to_box): `box` itself, or the cube of
  /// half size input_half_size centred on it.
  Aabb normalisation_box(const Aabb& box) const {
    return input_half_size > 0.0 ? Aabb::from_centre(box.centre(), Vec3::Constant(2.0 * input_half_size)) : box;
  }
  int hidden_layers = 4;       ///< sine layers of a new network, in [1, 16]
  int hidden_width = 256;      ///< neurons per sine layer, in [1, 4096]
  float omega0_first = 30.0f;  ///< frequency factor of the first sine layer, >= 1e-3
  float omega0 = 30.0f;        ///< frequency factor of the later sine layers, >= 1e-3
  std::uint64_t seed = 1;      ///< of the initialisation and every sample draw
  int threads = 1;             ///< libtorch intra-op and BLAS threads, in [1, 256]
  TrainerKind trainer = TrainerKind::kFused;
  TrainingOptions training;
  RaySampleOptions rays;
  TeacherSampleOptions teacher_samples;
  std::int64_t epochs_initial = 50;  ///< AdamW steps per update of the first initial_updates, in [1, 1e5]
  std::int64_t initial_updates = 5;  ///< first updates trained with epochs_initial, >= 0
  std::int64_t epochs = 10;          ///< AdamW steps per later update, in [1, 1e5]
  double max_range = 100.0;          ///< metres, farther cloud points are rejected, >= 0
  std::size_t surface_memory = 200000;  ///< cloud points kept for near-surface sampling, in [1, 1e8]
  double recent_surface_fraction = 0.0;  ///< share of near-surface samples around the latest hits, in [0, 1]
  std::string snapshot_file;         ///< TorchScript written after every round; empty: none
  UnknownSpace unknown_space = UnknownSpace::kFree;  ///< what unknown and outside points read
  double unknown_distance = 0.0;                    ///< metres, under UnknownSpace::kFixed
  double teacher_observed_cell = 0.0;               ///< m, >= 0; 0: the observed box alone gives the status

  /// Whether bounds were given (bounds_min != bounds_max).
  bool bounds_given() const { return bounds_min != bounds_max; }
  /// The given map box (meaningful when bounds_given()).
  Aabb bounds() const { return Aabb{bounds_min, bounds_max}; }
};

/// The parameters of siren_field, bound to the members of SirenFieldConfig.
const OptionTable<SirenFieldConfig>& siren_options();

/// siren_options().read(p), checked against the schema's ranges and between options; throws
/// c3to::Error naming p.origin() and the option (e.g. bounds_min > bounds_max).
SirenFieldConfig parse_siren_params(const Params& p);

/// "fused" -> kFused, ... ; "auto" is resolved by the caller.
Evaluator parse_evaluator(const std::string& name);

}  // namespace c3to::siren
