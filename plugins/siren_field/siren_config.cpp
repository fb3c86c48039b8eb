#include "siren_config.hpp"

#include <c3to/error.hpp>

namespace c3to::siren {

const OptionTable<SirenFieldConfig>& siren_options() {
  using C = SirenFieldConfig;
  static const OptionTable<C> table = [] {
    OptionTable<C> t;
    t.path("model", &C::model, "TorchScript .pt to load (any module mapping [N,3] -> [N] or [N,1]); empty: a new SIREN trained online");
    t.choice("fused_kernel", &C::kernel,
             {{"auto", FusedKernel::kAuto}, {"avx512_bf16", FusedKernel::kAvx512Bf16}, {"avx512", FusedKernel::kAvx512}, {"avx2", FusedKernel::kAvx2}, {"portable", FusedKernel::kPortable}},
             "kernels of the fused path (queries and the fused trainer's sines): auto (the widest float kernel the CPU runs), "
             "avx512_bf16 (AVX512_BF16 products: bfloat16 weights and layer inputs summed in float, about 3 significant "
             "digits per product; float sines), avx512, avx2 (+ FMA), portable (Eigen)");
    t.add("evaluator", &C::evaluator, "", "query path: auto (fused for recognised SIRENs, else autograd), fused, autograd, autograd_pointwise")
        .one_of({"auto", "fused", "autograd", "autograd_pointwise"});
    t.add("bounds_min", &C::bounds_min, "m", "lower corner of the map box (input normalisation, bounds()); with bounds_max = bounds_min: a loaded model's stored bounds, and a new network's box follows the observed space (bounds_margin)");
    t.add("bounds_max", &C::bounds_max, "m", "upper corner of the map box");
    t.add("bounds_margin", &C::bounds_margin, "m",
          "without bounds, a new network's box: at the first round the box of the hits and sensor positions grown by this "
          "on every side; when later scans pass a face, that face moves this far beyond them, absorbed into the first "
          "layer so the network's function stays")
        .min(0.01);
    t.add("input_half_size", &C::input_half_size, "m",
          "input normalisation: 0, the box's half extent per axis maps to 1 (the box to [-1, 1]^3); > 0, this many "
          "metres map to 1 on every axis (centred on the box), so that the network's spatial frequencies stay as the map "
          "grows")
        .min(0.0);
    t.add("hidden_layers", &C::hidden_layers, "", "sine layers of a new network").range(1, 16);
    t.add("hidden_width", &C::hidden_width, "", "neurons per sine layer of a new network").range(1, 4096);
    t.add("omega0_first", &C::omega0_first, "", "frequency factor of the first sine layer (on inputs normalised to [-1, 1])").min(1e-3);
    t.add("omega0", &C::omega0, "", "frequency factor of the later sine layers").min(1e-3);
    t.add("seed", &C::seed, "", "seed of the initialisation and of every sample draw").min(0);
    t.add("threads", &C::threads, "", "libtorch intra-op and BLAS threads (process-wide); 1 makes training deterministic").range(1, 256);
    t.choice("trainer", &C::trainer, {{"fused", TrainerKind::kFused}, {"libtorch", TrainerKind::kLibtorch}},
             "training step: fused (hand-derived gradients on BLAS products, passes of pass_samples) or libtorch (autograd; the reference)");
    // The fused trainer's buffers hold ~20 x width floats per sample of a pass.
    t.add("pass_samples", nested(&C::training, &TrainingOptions::chunk_samples), "",
          "samples per forward/backward pass of a step, gradients accumulated over the passes; 0: 512 (fused) or the whole set (libtorch)")
        .range(0, 100000);
    t.add("learning_rate", nested(&C::training, &TrainingOptions::learning_rate), "",
          "AdamW learning rate (1e-4 suits the default 4 x 256 network; 3 x 128 learns as fast at 4e-4)")
        .min(0.0);
    t.add("weight_decay", nested(&C::training, &TrainingOptions::weight_decay), "", "AdamW weight decay").min(0.0);
    t.add("l1_weight", nested(&C::training, &TrainingOptions::l1_weight), "", "weight of the L1 term on exact distance samples").min(0.0);
    t.add("eikonal_weight", nested(&C::training, &TrainingOptions::eikonal_weight), "", "weight of the eikonal term mean | |grad f| - 1 |").min(0.0);
    t.add("free_space_weight", nested(&C::training, &TrainingOptions::free_space_weight), "",
          "weight of iSDF's free-space bound term on ray samples beyond the truncation; 0 = off")
        .min(0.0);
    t.add("epochs_initial", &C::epochs_initial, "", "AdamW steps per update during the first initial_updates updates").range(1, 100000);
    t.add("initial_updates", &C::initial_updates, "", "first updates of a new network trained with epochs_initial (none for a loaded model)").min(0);
    t.add("epochs", &C::epochs, "", "AdamW steps per later update").range(1, 100000);
    t.add("rays", nested(&C::rays, &RaySampleOptions::rays), "", "LiDAR rays sampled per cloud").range(0, 10000000);
    t.add("points_per_ray", nested(&C::rays, &RaySampleOptions::points_per_ray), "",
          "samples per ray, stratified over the ray plus ray_extension")
        .range(1, 10000);
    t.add("ray_extension", nested(&C::rays, &RaySampleOptions::extension), "m", "sampled behind each hit (negative targets)").min(0.0);
    t.add("truncation", nested(&C::rays, &RaySampleOptions::truncation), "m",
          "ray samples farther than this from every cloud point are free-space bounds, not targets")
        .min(0.0);
    t.add("surface_samples", nested(&C::teacher_samples, &TeacherSampleOptions::surface_samples), "",
          "global near-surface samples drawn from the teacher per update")
        .range(0, 10000000);
    t.add("free_samples", nested(&C::teacher_samples, &TeacherSampleOptions::free_samples), "",
          "global free-space samples drawn from the teacher per update")
        .range(0, 10000000);
    t.add("surface_noise", nested(&C::teacher_samples, &TeacherSampleOptions::surface_noise), "m",
          "standard deviation of the jitter of near-surface samples")
        .min(0.0);
    t.add("window_free_fraction", nested(&C::teacher_samples, &TeacherSampleOptions::window_free_fraction), "",
          "share of the teacher's free-space samples drawn in the window round the round's sensor positions (their box "
          "grown by window_half_size) rather than over the whole observed box: where the local planner queries")
        .range(0.0, 1.0);
    t.add("window_half_size", nested(&C::teacher_samples, &TeacherSampleOptions::window_half_size), "m",
          "half size of that window beyond the sensor positions")
        .min(0.01);
    t.add("max_range", &C::max_range, "m", "cloud points farther than this from the sensor are rejected").min(0.0);
    t.add("surface_memory", &C::surface_memory, "", "cloud points kept for near-surface sampling (reservoir)").range(1, 100000000);
    t.add("recent_surface_fraction", &C::recent_surface_fraction, "",
          "share of the near-surface samples drawn around the hits of the round being trained (what the latest scans changed) rather than from the memory of all scans")
        .range(0.0, 1.0);
    t.choice("unknown_space", &C::unknown_space,
             {{"occupied", UnknownSpace::kOccupied}, {"free", UnknownSpace::kFree}, {"fixed", UnknownSpace::kFixed}},
             "points outside the observed box (status unknown) and outside bounds (outside): free (the network's value: "
             "what the teacher's own unknown_space taught it), occupied (minus the distance to the observed box, gradient "
             "towards it) or fixed (unknown_distance, zero gradient)");
    t.add("teacher_observed_cell", &C::teacher_observed_cell, "m",
          "with a teacher: edge of the cells of the observed box whose status comes from the teacher (a cell is "
          "observed when the teacher reports its centre observed), so that space no scan reached reads as unknown "
          "(and as unknown_space says); 0: the whole box of the hits and sensor positions counts as observed")
        .min(0.0);
    t.add("unknown_distance", &C::unknown_distance, "m", "distance of unknown and outside points under unknown_space: fixed");
    t.path("snapshot_file", &C::snapshot_file, "TorchScript .pt written atomically after every training round; empty: none");
    return t;
  }();
  return table;
}

Evaluator parse_evaluator(const std::string& name) {
  if (name == "fused") return Evaluator::kFused;
  if (name == "autograd") return Evaluator::kAutograd;
  return Evaluator::kAutogradPointwise;
}

SirenFieldConfig parse_siren_params(const Params& p) {
  SirenFieldConfig c = siren_options().read(p);
  c.origin = p.origin();
  siren_options().check(c, c.origin);  // values set past the schema (in code) too: a 0 bounds_margin never grows a box
  if (c.bounds_given() && c.bounds().empty()) {
    throw Error(c.origin + ": bounds_min must be <= bounds_max on every axis");
  }
  return c;
}

}  // namespace c3to::siren
