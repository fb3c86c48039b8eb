#include "siren_config.hpp"

#include <c3to/error.hpp>

namespace c3to::siren {

void declare_siren_params(ParamSchema& s) {
  s.path("model", "", "TorchScript .pt to load (any module mapping [N,3] -> [N] or [N,1]); empty: a new SIREN trained online");
  s.text("fused_kernel", "auto", "kernels of the fused path (queries and the fused trainer's sines): auto (the widest the CPU runs), avx512, avx2 (+ FMA), portable (Eigen)")
      .one_of({"auto", "avx512", "avx2", "portable"});
  s.text("evaluator", "auto", "query path: auto (fused for recognised SIRENs, else autograd), fused, autograd, autograd_pointwise")
      .one_of({"auto", "fused", "autograd", "autograd_pointwise"});
  s.vec3("bounds_min", Vec3::Zero(), "lower corner of the map box (input normalisation, bounds()); with bounds_max = bounds_min: a loaded model's stored bounds, and a new network's box follows the observed space (bounds_margin)");
  s.vec3("bounds_max", Vec3::Zero(), "upper corner of the map box");
  s.real("bounds_margin", 1.0,
         "without bounds, a new network's box: at the first round the box of the hits and sensor positions grown by this "
         "on every side (m); when later scans pass a face, that face moves this far beyond them, absorbed into the first "
         "layer so the network's function stays")
      .min(0.01);
  s.integer("hidden_layers", 4, "sine layers of a new network").range(1, 16);
  s.integer("hidden_width", 256, "neurons per sine layer of a new network").range(1, 4096);
  s.real("omega0_first", 30.0, "frequency factor of the first sine layer (on inputs normalised to [-1, 1])").min(1e-3);
  s.real("omega0", 30.0, "frequency factor of the later sine layers").min(1e-3);
  s.integer("seed", 1, "seed of the initialisation and of every sample draw").min(0);
  s.integer("threads", 1, "libtorch intra-op and BLAS threads (process-wide); 1 makes training deterministic").range(1, 256);
  s.text("trainer", "fused", "training step: fused (hand-derived gradients on BLAS products, passes of pass_samples) or libtorch (autograd; the reference)")
      .one_of({"fused", "libtorch"});
  s.integer("pass_samples", 0, "samples per forward/backward pass of a step, gradients accumulated over the passes; 0: 512 (fused) or the whole set (libtorch)")
      .range(0, 100000);  // the fused trainer's buffers hold ~20 x width floats per sample of a pass
  s.real("learning_rate", 1e-4, "AdamW learning rate (1e-4 suits the default 4 x 256 network; 3 x 128 learns as fast at 4e-4)").min(0.0);
  s.real("weight_decay", 0.012, "AdamW weight decay").min(0.0);
  s.real("l1_weight", 5.0, "weight of the L1 term on exact distance samples").min(0.0);
  s.real("eikonal_weight", 2.0, "weight of the eikonal term mean | |grad f| - 1 |").min(0.0);
  s.real("free_space_weight", 0.0, "weight of iSDF's free-space bound term on ray samples beyond the truncation; 0 = off").min(0.0);
  s.integer("epochs_initial", 50, "AdamW steps per update during the first initial_updates updates").range(1, 100000);
  s.integer("initial_updates", 5, "first updates of a new network trained with epochs_initial (none for a loaded model)").min(0);
  s.integer("epochs", 10, "AdamW steps per later update").range(1, 100000);
  s.integer("rays", 1000, "LiDAR rays sampled per cloud").range(0, 10000000);
  s.integer("points_per_ray", 20, "samples per ray, stratified over the ray plus ray_extension").range(1, 10000);
  s.real("ray_extension", 0.2, "metres sampled behind each hit (negative targets)").min(0.0);
  s.real("truncation", 0.2, "ray samples farther than this from every cloud point are free-space bounds, not targets").min(0.0);
  s.integer("surface_samples", 4000, "global near-surface samples drawn from the teacher per update").range(0, 10000000);
  s.integer("free_samples", 12000, "global free-space samples drawn from the teacher per update").range(0, 10000000);
  s.real("surface_noise", 0.1, "standard deviation (m) of the jitter of near-surface samples").min(0.0);
  s.real("max_range", 100.0, "cloud points farther than this from the sensor are rejected (m)").min(0.0);
  s.integer("surface_memory", 200000, "cloud points kept for near-surface sampling (reservoir)").range(1, 100000000);
  s.real("recent_surface_fraction", 0.0, "share of the near-surface samples drawn around the hits of the round being trained (what the latest scans changed) rather than from the memory of all scans")
      .range(0.0, 1.0);
  s.text("unknown_space", "free",
         "points outside the observed box (status unknown) and outside bounds (outside): free (the network's value: "
         "what the teacher's own unknown_space taught it), occupied (minus the distance to the observed box, gradient "
         "towards it) or fixed (unknown_distance, zero gradient)")
      .one_of({"occupied", "free", "fixed"});
  s.real("teacher_observed_cell", 0.0,
         "with a teacher: edge (m) of the cells of the observed box whose status comes from the teacher (a cell is "
         "observed when the teacher reports its centre observed), so that space no scan reached reads as unknown "
         "(and as unknown_space says); 0: the whole box of the hits and sensor positions counts as observed")
      .min(0.0);
  s.real("unknown_distance", 0.0, "distance of unknown and outside points under unknown_space: fixed (metres)");
  s.path("snapshot_file", "", "TorchScript .pt written atomically after every training round; empty: none");
}

Evaluator parse_evaluator(const std::string& name) {
  if (name == "fused") return Evaluator::kFused;
  if (name == "autograd") return Evaluator::kAutograd;
  return Evaluator::kAutogradPointwise;
}

SirenFieldConfig parse_siren_params(const Params& p) {
  SirenFieldConfig c;
  c.origin = p.origin();
  c.model = p.text("model");
  const std::string& kernel = p.text("fused_kernel");
  c.kernel = kernel == "avx512"     ? FusedKernel::kAvx512
             : kernel == "avx2"     ? FusedKernel::kAvx2
             : kernel == "portable" ? FusedKernel::kPortable
                                    : FusedKernel::kAuto;
  c.evaluator = p.text("evaluator");
  c.bounds = Aabb{p.vec3("bounds_min"), p.vec3("bounds_max")};
  c.bounds_given = c.bounds.min != c.bounds.max;
  if (c.bounds_given && c.bounds.empty()) {
    throw Error(c.origin + ": bounds_min must be <= bounds_max on every axis");
  }
  c.bounds_margin = p.real("bounds_margin");
  if (!(c.bounds_margin > 0.0)) throw Error(c.origin + ": bounds_margin must be > 0 m (the box grows by it)");
  c.hidden_layers = static_cast<int>(p.integer("hidden_layers"));
  c.hidden_width = static_cast<int>(p.integer("hidden_width"));
  c.omega0_first = static_cast<float>(p.real("omega0_first"));
  c.omega0 = static_cast<float>(p.real("omega0"));
  c.seed = static_cast<std::uint64_t>(p.integer("seed"));
  c.threads = static_cast<int>(p.integer("threads"));
  c.trainer = p.text("trainer") == "libtorch" ? TrainerKind::kLibtorch : TrainerKind::kFused;
  c.training.chunk_samples = static_cast<int>(p.integer("pass_samples"));
  c.training.learning_rate = p.real("learning_rate");
  c.training.weight_decay = p.real("weight_decay");
  c.training.l1_weight = p.real("l1_weight");
  c.training.eikonal_weight = p.real("eikonal_weight");
  c.training.free_space_weight = p.real("free_space_weight");
  c.rays.rays = static_cast<int>(p.integer("rays"));
  c.rays.points_per_ray = static_cast<int>(p.integer("points_per_ray"));
  c.rays.extension = p.real("ray_extension");
  c.rays.truncation = p.real("truncation");
  c.teacher_samples.surface_samples = static_cast<int>(p.integer("surface_samples"));
  c.teacher_samples.free_samples = static_cast<int>(p.integer("free_samples"));
  c.teacher_samples.surface_noise = p.real("surface_noise");
  c.epochs_initial = p.integer("epochs_initial");
  c.initial_updates = p.integer("initial_updates");
  c.epochs = p.integer("epochs");
  c.max_range = p.real("max_range");
  c.surface_memory = static_cast<std::size_t>(p.integer("surface_memory"));
  c.recent_surface_fraction = p.real("recent_surface_fraction");
  c.snapshot_file = p.text("snapshot_file");
  const std::string& unknown = p.text("unknown_space");
  c.unknown_space = unknown == "occupied" ? UnknownSpace::kOccupied
                    : unknown == "fixed"  ? UnknownSpace::kFixed
                                          : UnknownSpace::kFree;
  c.unknown_distance = p.real("unknown_distance");
  c.teacher_observed_cell = p.real("teacher_observed_cell");
  return c;
}

}  // namespace c3to::siren
