// siren_field: a neural signed distance field (SIREN MLP) trained online from LiDAR clouds and a
// teacher field, or loaded from any TorchScript model. See docs/siren_field.md.

#include "siren_snapshot.hpp"
#include "siren_trainer.hpp"
#include "torch_model.hpp"
#include "training_samples.hpp"

#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <random>
#include <thread>

namespace {

using namespace c3to;
using namespace c3to::siren;

struct Scan {
  std::vector<Vec3> hits;
  Pose sensor;
  PointCloud cloud;  // as given, for the teacher
};

Evaluator parse_evaluator(const std::string& name) {
  if (name == "fused") return Evaluator::kFused;
  if (name == "autograd") return Evaluator::kAutograd;
  return Evaluator::kAutogradPointwise;
}

class SirenFieldSource final : public FieldSource, public MapUpdater {
 public:
  static void declare(ParamSchema& s) {
    s.path("model", "", "TorchScript .pt to load (any module mapping [N,3] -> [N] or [N,1]); empty: a new SIREN trained online");
    s.text("fused_kernel", "auto", "kernels of the fused path: auto (the widest the CPU runs), avx512, avx2 (+ FMA), portable (Eigen)")
        .one_of({"auto", "avx512", "avx2", "portable"});
    s.text("evaluator", "auto", "query path: auto (fused for recognised SIRENs, else autograd), fused, autograd, autograd_pointwise")
        .one_of({"auto", "fused", "autograd", "autograd_pointwise"});
    s.vec3("bounds_min", Vec3::Zero(), "lower corner of the map box (input normalisation, bounds()); with bounds_max = bounds_min, the model's stored bounds");
    s.vec3("bounds_max", Vec3::Zero(), "upper corner of the map box");
    s.integer("hidden_layers", 4, "sine layers of a new network").range(1, 16);
    s.integer("hidden_width", 256, "neurons per sine layer of a new network").range(1, 4096);
    s.real("omega0_first", 30.0, "frequency factor of the first sine layer (on inputs normalised to [-1, 1])").min(1e-3);
    s.real("omega0", 30.0, "frequency factor of the later sine layers").min(1e-3);
    s.integer("seed", 1, "seed of the initialisation and of every sample draw").min(0);
    s.integer("threads", 1, "libtorch intra-op threads (process-wide); 1 makes training deterministic").range(1, 256);
    s.real("learning_rate", 4e-4, "AdamW learning rate").min(0.0);
    s.real("weight_decay", 0.012, "AdamW weight decay").min(0.0);
    s.real("l1_weight", 5.0, "weight of the L1 term on exact distance samples").min(0.0);
    s.real("eikonal_weight", 2.0, "weight of the eikonal term mean | |grad f| - 1 |").min(0.0);
    s.real("free_space_weight", 0.0, "weight of iSDF's free-space bound term on ray samples beyond the truncation; 0 = off").min(0.0);
    s.integer("epochs_initial", 50, "AdamW steps per update during the first initial_updates updates").range(1, 100000);
    s.integer("initial_updates", 5, "updates trained with epochs_initial").min(0);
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
    s.text("unknown_space", "free",
           "points outside the observed box (status unknown) and outside bounds (outside): free (the network's value: "
           "what the teacher's own unknown_space taught it), occupied (minus the distance to the observed box, gradient "
           "towards it) or fixed (unknown_distance, zero gradient)")
        .one_of({"occupied", "free", "fixed"});
    s.real("unknown_distance", 0.0, "distance of unknown and outside points under unknown_space: fixed (metres)");
    s.text("snapshot_file", "", "TorchScript .pt written atomically after every training round; empty: none");
  }

  explicit SirenFieldSource(const Params& p) : origin_(p.origin()) {
    threads_ = static_cast<int>(p.integer("threads"));
    set_torch_threads(threads_);
    const std::string& kernel = p.text("fused_kernel");
    kernel_ = kernel == "avx512"     ? FusedKernel::kAvx512
              : kernel == "avx2"     ? FusedKernel::kAvx2
              : kernel == "portable" ? FusedKernel::kPortable
                                     : FusedKernel::kAuto;
    const std::string evaluator = p.text("evaluator");
    Aabb bounds{p.vec3("bounds_min"), p.vec3("bounds_max")};
    const bool bounds_given = bounds.min != bounds.max;
    if (bounds_given && bounds.empty()) throw Error(origin_ + ": bounds_min must be <= bounds_max on every axis");
    SnapshotContent content;
    if (!p.text("model").empty()) {
      auto model = std::make_shared<const TorchModel>(TorchModel::load(p.text("model")));
      if (auto w = model->as_siren()) content.siren = std::make_shared<const FusedSiren>(std::move(*w), kernel_);
      if (!bounds_given) {
        const auto stored = model->stored_bounds();
        if (!stored) {
          throw Error(origin_ + ": " + p.text("model") +
                      " stores no bounds_min/bounds_max attributes; give bounds_min and bounds_max");
        }
        bounds = *stored;
      }
      if (evaluator == "fused" && !content.siren) {
        throw Error(origin_ + ": " + p.text("model") +
                    " is not a recognised SIREN MLP (expected parameters alternating [out,in] weight and [out] bias "
                    "from 3 inputs to 1 output, a float attribute omega0, and a forward matching them); use evaluator: "
                    "autograd");
      }
      content.model = model;
      content.observed_everywhere = true;
      content.label = "loaded";
    } else {
      if (!bounds_given) throw Error(origin_ + ": a new network needs bounds_min and bounds_max (the map box)");
      SirenWeights w = init_siren(static_cast<int>(p.integer("hidden_layers")), static_cast<int>(p.integer("hidden_width")),
                                  static_cast<float>(p.real("omega0_first")), static_cast<float>(p.real("omega0")),
                                  static_cast<std::uint64_t>(p.integer("seed")));
      normalise_to_box(w, bounds.min, bounds.max);
      content.siren = std::make_shared<const FusedSiren>(std::move(w), kernel_);
      content.label = "untrained";
    }
    content.bounds = bounds;
    const std::string& unknown = p.text("unknown_space");
    unknown_space_ = unknown == "occupied" ? UnknownSpace::kOccupied : unknown == "fixed" ? UnknownSpace::kFixed : UnknownSpace::kFree;
    unknown_distance_ = p.real("unknown_distance");
    content.unknown_space = unknown_space_;
    content.unknown_distance = unknown_distance_;
    content.evaluator = evaluator == "auto" ? (content.siren ? Evaluator::kFused : Evaluator::kAutograd)
                                            : parse_evaluator(evaluator);
    if (content.evaluator != Evaluator::kFused && !content.model) {
      content.model = std::make_shared<const TorchModel>(TorchModel::from_siren(content.siren->weights(), bounds));
    }
    content.revision = 1;
    evaluator_ = content.evaluator;
    bounds_ = bounds;
    trainable_ = content.siren != nullptr;
    publish(std::make_shared<const SirenSnapshot>(content));

    options_.learning_rate = p.real("learning_rate");
    options_.weight_decay = p.real("weight_decay");
    options_.l1_weight = p.real("l1_weight");
    options_.eikonal_weight = p.real("eikonal_weight");
    options_.free_space_weight = p.real("free_space_weight");
    rays_.rays = static_cast<int>(p.integer("rays"));
    rays_.points_per_ray = static_cast<int>(p.integer("points_per_ray"));
    rays_.extension = p.real("ray_extension");
    rays_.truncation = p.real("truncation");
    teacher_samples_.surface_samples = static_cast<int>(p.integer("surface_samples"));
    teacher_samples_.free_samples = static_cast<int>(p.integer("free_samples"));
    teacher_samples_.surface_noise = p.real("surface_noise");
    epochs_initial_ = p.integer("epochs_initial");
    initial_updates_ = p.integer("initial_updates");
    epochs_ = p.integer("epochs");
    max_range_ = p.real("max_range");
    surface_memory_ = static_cast<std::size_t>(p.integer("surface_memory"));
    snapshot_file_ = p.text("snapshot_file");
    rng_.seed(static_cast<std::uint64_t>(p.integer("seed")) + 0x9e3779b97f4a7c15ULL);
    if (content.siren) initial_weights_ = content.siren->weights();
  }

  ~SirenFieldSource() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    if (worker_.joinable()) worker_.join();
  }

  FieldPtr snapshot() const override { return std::atomic_load(&snapshot_); }

  MapUpdater* map_updater() override { return trainable_ ? this : nullptr; }

  void set_teacher(std::shared_ptr<FieldSource> teacher) override {
    if (!teacher) throw Error(origin_ + ": set_teacher needs a field source, got null");
    if (!trainable_) throw Error(origin_ + ": the loaded model is not a recognised SIREN and cannot be trained");
    std::lock_guard<std::mutex> lock(mutex_);
    if (worker_.joinable()) throw Error(origin_ + ": set_teacher must come before the first integrate()");
    teacher_ = std::move(teacher);
  }

  void save(const std::string& path) const override {
    const auto current = std::static_pointer_cast<const SirenSnapshot>(snapshot());
    const SnapshotContent& c = current->content();
    if (c.siren) {
      TorchModel::from_siren(c.siren->weights(), c.bounds).save(path);
    } else {
      c.model->save(path);
    }
  }

  std::size_t memory_bytes() const override {
    const auto current = std::static_pointer_cast<const SirenSnapshot>(snapshot());
    const auto& siren = current->content().siren;
    return siren ? siren->memory_bytes() : 0;
  }

  IntegrationReport integrate(const PointCloud& cloud, const Pose& sensor) override {
    const auto start = std::chrono::steady_clock::now();
    if (std::abs(sensor.orientation.norm() - 1.0) > 1e-6) {
      throw Error(origin_ + ": integrate: the sensor pose's quaternion has norm " +
                  std::to_string(sensor.orientation.norm()) + ", expected a unit quaternion");
    }
    if (!sensor.position.allFinite()) throw Error(origin_ + ": integrate: the sensor position is not finite");
    rethrow_worker_error();
    IntegrationReport report;
    Scan scan;
    scan.sensor = sensor;
    scan.cloud = cloud;
    scan.hits.reserve(cloud.size());
    for (const Vec3& p : cloud.points) {
      if (!p.allFinite()) {
        ++report.points_rejected_non_finite;
      } else if ((p - sensor.position).norm() > max_range_) {
        ++report.points_rejected_range;
      } else {
        scan.hits.push_back(p);
      }
    }
    report.points_used = scan.hits.size();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_.push_back(std::move(scan));
      if (!worker_.joinable()) worker_ = std::thread([this] { run(); });
    }
    wake_.notify_all();
    report.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

  void wait_until_current() override {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] { return (pending_.empty() && !training_) || !worker_error_.empty(); });
    if (!worker_error_.empty()) throw Error(worker_error_);
  }

  void set_snapshot_listener(SnapshotListener listener) override {
    std::lock_guard<std::mutex> lock(listener_mutex_);
    listener_ = std::move(listener);
  }

 private:
  void publish(FieldPtr field) { std::atomic_store(&snapshot_, std::move(field)); }

  void rethrow_worker_error() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!worker_error_.empty()) throw Error(worker_error_);
  }

  // The training thread: takes every pending scan, feeds the teacher, trains one round.
  void run() {
    set_torch_threads(threads_);  // OpenMP's thread count is a per-thread setting
    trainer_ = std::make_unique<SirenTrainer>(initial_weights_, options_);
    for (;;) {
      std::deque<Scan> scans;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
        if (stopping_) return;
        scans.swap(pending_);
        training_ = true;
      }
      try {
        train_round(scans);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        worker_error_ = origin_ + ": training failed: " + e.what();
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        training_ = false;
      }
      idle_.notify_all();
    }
  }

  bool stop_requested() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopping_;
  }

  void remember_surface(const std::vector<Vec3>& hits) {
    for (const Vec3& p : hits) {
      ++surface_seen_;
      if (surface_.size() < surface_memory_) {
        surface_.push_back(p);
      } else {
        std::uniform_int_distribution<std::size_t> slot(0, surface_seen_ - 1);
        const std::size_t k = slot(rng_);
        if (k < surface_memory_) surface_[k] = p;
      }
    }
  }

  // Local samples along the rays of this round's scans and global samples from the teacher.
  TrainingSet draw_samples(const std::deque<Scan>& scans, const DistanceField* teacher_field) {
    TrainingSet set;
    RaySampleOptions per_scan = rays_;
    per_scan.rays = std::max(1, rays_.rays / static_cast<int>(scans.size()));
    for (const Scan& scan : scans) add_ray_samples(scan.hits, scan.sensor.position, per_scan, rng_, set);
    if (teacher_field) {
      Aabb region = observed_;
      const Aabb tb = teacher_field->bounds();
      if (!tb.empty()) region = Aabb{region.min.cwiseMax(tb.min), region.max.cwiseMin(tb.max)};
      add_teacher_samples(*teacher_field, region, surface_, teacher_samples_, rng_, set);
    }
    return set;
  }

  void train_round(const std::deque<Scan>& scans) {
    MapUpdater* teacher_updater = teacher_ ? teacher_->map_updater() : nullptr;
    for (const Scan& scan : scans) {
      if (teacher_updater) teacher_updater->integrate(scan.cloud, scan.sensor);
      observed_.extend(scan.sensor.position);
      for (const Vec3& p : scan.hits) observed_.extend(p);
      remember_surface(scan.hits);
    }
    FieldPtr teacher_field;
    if (teacher_) {
      if (teacher_updater) teacher_updater->wait_until_current();
      teacher_field = teacher_->snapshot();
    }
    // Every step draws fresh samples (as iSDF and HIO-SDF do), so a round does not overfit one set.
    const std::int64_t epochs = rounds_ < initial_updates_ ? epochs_initial_ : epochs_;
    for (std::int64_t e = 0; e < epochs && !stop_requested(); ++e) {
      const TrainingSet set = draw_samples(scans, teacher_field.get());
      if (set.size() == 0) break;
      trainer_->step(set);
    }
    ++rounds_;
    SnapshotContent content;
    content.siren = std::make_shared<const FusedSiren>(trainer_->weights(), kernel_);
    content.evaluator = evaluator_;
    content.bounds = bounds_;
    content.observed = observed_;
    content.unknown_space = unknown_space_;
    content.unknown_distance = unknown_distance_;
    content.revision = ++revision_;
    content.label = "trained " + std::to_string(rounds_) + " rounds";
    std::shared_ptr<const TorchModel> module;
    if (evaluator_ != Evaluator::kFused || !snapshot_file_.empty()) {
      module = std::make_shared<const TorchModel>(TorchModel::from_siren(content.siren->weights(), bounds_));
    }
    if (evaluator_ != Evaluator::kFused) content.model = module;
    auto field = std::make_shared<const SirenSnapshot>(std::move(content));
    publish(field);
    if (!snapshot_file_.empty()) module->save(snapshot_file_);
    SnapshotListener listener;
    {
      std::lock_guard<std::mutex> lock(listener_mutex_);
      listener = listener_;
    }
    if (listener) listener(SnapshotNotice{field, field->revision(), snapshot_file_});
  }

  std::string origin_;
  Evaluator evaluator_ = Evaluator::kFused;
  FusedKernel kernel_ = FusedKernel::kAuto;
  int threads_ = 1;
  Aabb bounds_;
  bool trainable_ = false;
  FieldPtr snapshot_;  // accessed only through std::atomic_load / std::atomic_store

  // Training configuration (fixed after construction).
  SirenWeights initial_weights_;
  TrainingOptions options_;
  RaySampleOptions rays_;
  TeacherSampleOptions teacher_samples_;
  std::int64_t epochs_initial_ = 50, initial_updates_ = 5, epochs_ = 10;
  double max_range_ = 100.0;
  std::size_t surface_memory_ = 200000;
  std::string snapshot_file_;

  // Shared between integrate() callers and the training thread, guarded by mutex_.
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<Scan> pending_;
  bool training_ = false, stopping_ = false;
  std::string worker_error_;
  std::shared_ptr<FieldSource> teacher_;
  std::thread worker_;

  std::mutex listener_mutex_;
  SnapshotListener listener_;

  // Owned by the training thread.
  std::unique_ptr<SirenTrainer> trainer_;
  std::mt19937_64 rng_;
  Aabb observed_;
  UnknownSpace unknown_space_ = UnknownSpace::kFree;
  double unknown_distance_ = 0.0;
  std::vector<Vec3> surface_;
  std::size_t surface_seen_ = 0;
  std::int64_t rounds_ = 0;
  std::uint64_t revision_ = 1;
};

}  // namespace

C3TO_PLUGIN("siren_field",
            c3to::make_class<c3to::FieldSource, SirenFieldSource>(
                "siren_field", "Neural SIREN distance field: online training from LiDAR + teacher, any TorchScript model"))
