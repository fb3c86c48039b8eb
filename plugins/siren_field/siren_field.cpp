// siren_field: a neural signed distance field (SIREN MLP) trained online from LiDAR clouds and a
// teacher field, or loaded from any TorchScript model. See docs/siren_field.md.
//
// This file only wires the parts together: siren_config (parameters), initial_snapshot (a new
// or loaded network), training_worker (the thread), sample_source (what a step learns from),
// the trainers, snapshot_publisher (hand-over to planners, file, listener).

#include "fused_trainer.hpp"
#include "initial_snapshot.hpp"
#include "model_inspector.hpp"
#include "network_box.hpp"
#include "sample_source.hpp"
#include "siren_config.hpp"
#include "snapshot_publisher.hpp"
#include "training_worker.hpp"
#include "weight_changes.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <mutex>

namespace {

using namespace c3to;
using namespace c3to::siren;

class SirenFieldSource final : public FieldSource, public MapUpdater {
 public:
  static void declare(ParamSchema& s) { siren_options().declare(s); }

  explicit SirenFieldSource(const Params& p)
      : config_(parse_siren_params(p)),
        publisher_(config_.snapshot_file),
        samples_(config_.rays, config_.teacher_samples, config_.surface_memory, config_.recent_surface_fraction,
                 config_.seed),
        worker_(config_.origin, [this](const std::deque<Scan>& scans) { train_round(scans); },
                [this](const std::string& cause) { training_failed(cause); }) {
    set_torch_threads(config_.threads);
    SnapshotContent content = initial_snapshot(config_);
    trainable_ = content.siren != nullptr;
    grows_ = trainable_ && config_.model.empty() && !config_.bounds_given();
    publisher_.publish_initial(std::move(content));
  }

  FieldPtr snapshot() const override { return publisher_.current(); }

  MapUpdater* map_updater() override { return trainable_ ? this : nullptr; }

  void set_teacher(std::shared_ptr<FieldSource> teacher) override {
    if (!teacher) throw Error(config_.origin + ": set_teacher needs a field source, got null");
    if (!trainable_) throw Error(config_.origin + ": the loaded model is not a recognised SIREN and cannot be trained");
    if (worker_.started()) throw Error(config_.origin + ": set_teacher must come before the first integrate()");
    std::lock_guard<std::mutex> lock(teacher_mutex_);
    teacher_ = std::move(teacher);
  }

  void save(const std::string& path) const override {
    const SnapshotContent& c = publisher_.current()->content();
    if (c.siren) {
      TorchModel::from_siren(c.siren->weights(), c.bounds).save(path);
    } else {
      c.model->save(path);
    }
  }

  // The whole network is the change (it is small): every export is a full one.
  FieldChanges export_changes(std::uint64_t since) const override {
    const auto current = publisher_.current();
    const SnapshotContent& c = current->content();
    if (since > c.revision) {
      throw Error(config_.origin + ": changes since revision " + std::to_string(since) + " asked for, the network is at revision " +
                  std::to_string(c.revision));
    }
    FieldChanges out;
    out.base = since;
    out.revision = c.revision;
    if (since == c.revision) return out;  // nothing changed
    if (!c.siren) throw Error(config_.origin + ": the loaded model is not a recognised SIREN: its weights cannot be exported");
    out.base = 0;
    out.bytes = wrap_changes(ChangeHeader{kChangesClass, kChangesFormatVersion, 0, c.revision},
                             network_payload(c.siren->weights(), c));
    return out;
  }

  // The received network replaces this one (planners are not trained further here).
  std::uint64_t apply_changes(const std::uint8_t* data, std::size_t size) override {
    UnwrappedChanges in = unwrap_changes(data, size, kChangesClass, kChangesFormatVersion);
    check_change_base(in.header, held_revision_);
    NetworkChange change = read_network_payload(in.payload);
    const auto previous = publisher_.current();
    SnapshotContent content;
    content.siren = std::make_shared<const FusedSiren>(std::move(change.weights), config_.kernel);
    content.evaluator = previous->content().evaluator;
    if (content.evaluator != Evaluator::kFused) {
      content.model = std::make_shared<const TorchModel>(TorchModel::from_siren(content.siren->weights(), change.bounds));
    }
    content.bounds = change.bounds;
    content.observed = change.observed;
    content.observed_everywhere = change.observed_everywhere;
    content.unknown_space = config_.unknown_space;
    content.unknown_distance = config_.unknown_distance;
    content.revision = previous->revision() + 1;
    content.label = "received revision " + std::to_string(in.header.revision);
    publisher_.publish(std::move(content));
    held_revision_ = in.header.revision;
    return held_revision_;
  }

  std::size_t memory_bytes() const override {
    const auto& siren = publisher_.current()->content().siren;
    return siren ? siren->memory_bytes() : 0;
  }

  IntegrationReport integrate(const PointCloud& cloud, const Pose& sensor) override {
    return integrate_with_free_rays(cloud, PointCloud{}, sensor);
  }

  // The network learns from the returns alone; the free rays go to the teacher (whose map uses
  // them as it says), so they are kept with the scan and not counted here.
  IntegrationReport integrate_with_free_rays(const PointCloud& cloud, const PointCloud& free_ray_ends,
                                             const Pose& sensor) override {
    const auto start = std::chrono::steady_clock::now();
    if (std::abs(sensor.orientation.norm() - 1.0) > 1e-6) {
      throw Error(config_.origin + ": integrate: the sensor pose's quaternion has norm " +
                  std::to_string(sensor.orientation.norm()) + ", expected a unit quaternion");
    }
    if (!sensor.position.allFinite()) throw Error(config_.origin + ": integrate: the sensor position is not finite");
    IntegrationReport report;
    Scan scan;
    scan.sensor = sensor;
    scan.cloud = cloud;
    scan.free_ray_ends = free_ray_ends;
    scan.hits.reserve(cloud.size());
    for (const Vec3& p : cloud.points) {
      if (!p.allFinite()) {
        ++report.points_rejected_non_finite;
      } else if ((p - sensor.position).norm() > config_.max_range) {
        ++report.points_rejected_too_far;
      } else {
        scan.hits.push_back(p);
      }
    }
    report.points_used = scan.hits.size();
    worker_.push(std::move(scan));
    report.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    worker_.check();  // a failed earlier round is reported once; this scan is queued all the same
    return report;
  }

  void wait_until_current() override { worker_.wait_until_current(); }

  void set_snapshot_listener(SnapshotListener listener) override { publisher_.set_listener(std::move(listener)); }

 private:
  // On the training thread: a fresh trainer from the newest published network (the first round,
  // or after a failed one, whose optimiser state is not to be trusted), its box `box`.
  Trainer& trainer(const Aabb& box) {
    if (!trainer_) {
      const SnapshotContent& published = publisher_.current()->content();
      SirenWeights start = published.siren->weights();
      trainer_box_ = published.bounds;
      // An untrained network without bounds: its initialisation's frequencies are meant for
      // inputs normalised to its box, so it takes the first box as its normalisation outright.
      if (grows_ && rounds_ == 0) {
        const Aabb norm = config_.normalisation_box(box);
        normalise_to_box(start, norm.min, norm.max);
        trainer_box_ = box;
      }
      if (config_.trainer == TrainerKind::kFused) {
        trainer_ = std::make_unique<FusedTrainer>(start, config_.training, config_.kernel);
      } else {
        trainer_ = std::make_unique<SirenTrainer>(start, config_.training);
      }
    }
    // A trained network whose box grew: the same function, the normalisation of the new box.
    if (trainer_box_.min != box.min || trainer_box_.max != box.max) {
      const Aabb norm = config_.normalisation_box(box);
      trainer_->renormalise_to_box(norm.min, norm.max);
      trainer_box_ = box;
    }
    return *trainer_;
  }

  // The training thread: feeds the teacher, trains one round, publishes.
  void train_round(const std::deque<Scan>& scans) {
    set_torch_threads(config_.threads);  // OpenMP's thread count is a per-thread setting
    std::shared_ptr<FieldSource> teacher;
    {
      std::lock_guard<std::mutex> lock(teacher_mutex_);
      teacher = teacher_;
    }
    MapUpdater* teacher_updater = teacher ? teacher->map_updater() : nullptr;
    for (const Scan& scan : scans) {
      if (teacher_updater) teacher_updater->integrate_with_free_rays(scan.cloud, scan.free_ray_ends, scan.sensor);
      samples_.add_scan(scan);
    }
    FieldPtr teacher_field;
    if (teacher) {
      if (teacher_updater) teacher_updater->wait_until_current();
      teacher_field = teacher->snapshot();
    }
    samples_.begin_round(scans);
    // Without bounds the network's box follows what it has been shown (bounds_margin).
    const Aabb box = grows_ ? network_box(publisher_.current()->content().bounds, samples_.observed(), config_.bounds_margin)
                            : publisher_.current()->content().bounds;
    if (box.empty()) return;  // not reached: every scan adds its sensor position to the observed box
    Trainer& t = trainer(box);
    // Every step draws fresh samples (as iSDF and HIO-SDF do), so a round does not overfit one set.
    // A loaded model is trained already (a prior map's network): only a new one gets the long rounds.
    const bool initial = config_.model.empty() && rounds_ < config_.initial_updates;
    const std::int64_t epochs = initial ? config_.epochs_initial : config_.epochs;
    for (std::int64_t e = 0; e < epochs && !worker_.stopping(); ++e) {
      const TrainingSet set = samples_.draw(teacher_field.get());
      if (set.size() == 0) break;
      const StepLoss loss = t.step(set);
      if (!std::isfinite(loss.total)) {
        throw Error("the loss became " + std::to_string(loss.total) + " at step " + std::to_string(e + 1) +
                    " of round " + std::to_string(rounds_ + 1) + " (l1 " + std::to_string(loss.l1) + ", eikonal " +
                    std::to_string(loss.eikonal) + "); try a lower learning_rate");
      }
    }
    ++rounds_;
    const auto previous = publisher_.current();
    SnapshotContent content;
    content.siren = std::make_shared<const FusedSiren>(t.weights(), config_.kernel);
    content.evaluator = previous->content().evaluator;
    content.bounds = box;
    const Aabb& before = previous->content().bounds;
    if (grows_ && (before.empty() || before.min != box.min || before.max != box.max)) {
      if (!before.empty()) ++box_growths_;
      const Aabb& o = samples_.observed();
      spdlog::debug("{}: round {}: the network's box {} [{:.2f}, {:.2f}, {:.2f}] .. [{:.2f}, {:.2f}, {:.2f}] "
                    "(growth {}), observed [{:.2f}, {:.2f}, {:.2f}] .. [{:.2f}, {:.2f}, {:.2f}]",
                    config_.origin, rounds_, before.empty() ? "is" : "grew to", box.min.x(), box.min.y(), box.min.z(),
                    box.max.x(), box.max.y(), box.max.z(), box_growths_, o.min.x(), o.min.y(), o.min.z(), o.max.x(),
                    o.max.y(), o.max.z());
    }
    content.observed = samples_.observed();
    if (teacher_field && config_.teacher_observed_cell > 0.0) {
      content.observed_cells = ObservedCells::of_teacher(*teacher_field, content.observed, config_.teacher_observed_cell);
    }
    content.unknown_space = config_.unknown_space;
    content.unknown_distance = config_.unknown_distance;
    content.revision = previous->revision() + 1;
    content.label = "trained " + std::to_string(rounds_) + " rounds";
    if (grows_) content.label += ", box from the observed space (grown " + std::to_string(box_growths_) + " times)";
    content.trainer = t.describe();
    if (content.evaluator != Evaluator::kFused) {
      content.model = std::make_shared<const TorchModel>(TorchModel::from_siren(content.siren->weights(), content.bounds));
    }
    publisher_.publish(std::move(content));
  }

  // The training thread, after a round threw: planners keep the last good network, marked stale.
  void training_failed(const std::string& cause) {
    trainer_.reset();
    publisher_.mark_stale(cause);
  }

  const SirenFieldConfig config_;
  bool trainable_ = false;
  bool grows_ = false;  // a new network without bounds: its box follows the observed space
  SnapshotPublisher publisher_;
  std::uint64_t held_revision_ = 0;  // the exporter's revision the applied changes brought it to
  std::mutex teacher_mutex_;
  std::shared_ptr<FieldSource> teacher_;

  // Owned by the training thread.
  SampleSource samples_;
  std::unique_ptr<Trainer> trainer_;
  Aabb trainer_box_;              // the box the trainer's weights are normalised to
  std::int64_t box_growths_ = 0;  // growths of the published box after the first round's
  std::int64_t rounds_ = 0;

  // Last: destroyed first, so the thread has stopped before anything it uses goes away.
  TrainingWorker worker_;
};

}  // namespace

C3TO_PLUGIN("siren_field",
            c3to::make_class<c3to::FieldSource, SirenFieldSource>(
                "siren_field", "Neural SIREN distance field: online training from LiDAR + teacher, any TorchScript model"),
            c3to::siren::model_inspector_class())
