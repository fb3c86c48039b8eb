// c3to_mapping_node: the pipeline's field on a ROS 1 graph. Every cloud (with the sensor pose of
// the odometry nearest its stamp) goes to the field's map updater — a SIREN forwards it to its
// teacher and trains — and every ~snapshot_period_s, when the field has a new revision, it
// leaves the node one of two ways (~transport):
//  - changes (default): what changed since the previous publication (FieldSource::
//    export_changes: the voxel blocks, the OctoMap leaves, the SIREN's weights), published on
//    ~field_changes_topic for c3to_planner_node (~field: changes) to apply to its own copy; every
//    ~full_export_every-th publication, and the next one after a planner asks on
//    ~field_resync_topic, is a full export, from which a planner that joined late or missed one
//    catches up;
//  - files: the snapshot written in the field's own format (FieldSource::save: TorchScript for
//    the SIREN, the voxel map file, an OctoMap .bt), renamed into place and announced on
//    ~field_updated_topic with its file and revision, for c3to_planner_node (~field: snapshots)
//    to reload.
// The map work runs on a worker thread; the main thread only spins. docs/ros.md.

#include "ros_convert.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/plugin_registry.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <filesystem>
#include <variant>

namespace c3to::ros1 {
namespace {

// The file extension of a field class's save() format (~snapshot_extension overrides it).
std::string default_extension(const std::string& field_class) {
  if (field_class == "siren_field") return "pt";
  if (field_class == "octomap_field") return "bt";
  return "c3vox";
}

class MappingNode {
 public:
  MappingNode(ros::NodeHandle& node, ros::NodeHandle& priv, const PipelineConfig& config, const PluginRegistry& registry)
      : topics_(NodeTopics::from_params(priv)), field_class_(config.field.plugin), input_(topics_.frame) {
    source_ = create_field(config, registry);
    updater_ = source_->map_updater();
    if (!updater_) throw Error(config.source + ": field " + field_class_ + " takes no sensor data (a static field)");
    // The map leaves this node as changes or files, from which the planner keeps its own distance
    // field: a distance transform here after every cloud would be work nobody queries (for an
    // OctoMap it covers the whole map and grows with it until the snapshots lag the sensor).
    updater_->set_publishing(false);
    const std::string start_param = snapshot_param(priv, field_class_);
    const Params& params = config.field.params;
    starts_from_file_ = params.has(start_param) && std::holds_alternative<std::string>(params.values().at(start_param)) &&
                        !params.text(start_param).empty();
    period_ = std::max(0.05, param(priv, "snapshot_period_s", 1.0));
    const std::string transport = param(priv, "transport", std::string("changes"));
    if (transport != "changes" && transport != "files") {
      throw Error("parameter ~transport is '" + transport + "', expected 'changes' or 'files'");
    }
    changes_ = transport == "changes";
    cloud_sub_ = node.subscribe(topics_.cloud, 2, &CloudQueue::push, &clouds_);
    odom_sub_ = node.subscribe(topics_.odometry, 50, &MappingNode::on_odometry, this);
    if (changes_) {
      const double every = param(priv, "full_export_every", 10.0);
      if (!(every >= 1.0 && every == std::floor(every))) throw Error("parameter ~full_export_every must be a whole number >= 1");
      full_every_ = static_cast<long>(every);
      try {
        source_->export_changes(0);  // the class can export its changes (the map is small yet)
      } catch (const Error& e) {
        throw Error(config.source + ": field " + field_class_ + ": " + e.what() + "; use ~transport: files");
      }
      changes_pub_ = node.advertise<std_msgs::UInt8MultiArray>(topics_.field_changes, 10);
      resync_sub_ = node.subscribe(topics_.field_resync, 10, &MappingNode::on_resync, this);
      ROS_INFO("c3to mapping: field %s, changes every %.2f s on %s (a full export every %ld)", field_class_.c_str(),
               period_, changes_pub_.getTopic().c_str(), full_every_);
    } else {
      directory_ = param(priv, "snapshot_dir", std::string("c3to_snapshots"));
      extension_ = param(priv, "snapshot_extension", default_extension(field_class_));
      keep_ = std::max(1, static_cast<int>(param(priv, "keep_snapshots", 3.0)));
      std::filesystem::create_directories(directory_);
      updated_pub_ = node.advertise<diagnostic_msgs::DiagnosticArray>(topics_.field_updated, 10, /*latch=*/true);
      ROS_INFO("c3to mapping: field %s, snapshots every %.2f s into %s", field_class_.c_str(), period_,
               std::filesystem::absolute(directory_).c_str());
    }
  }

  /// Spins on this thread; the map work (integration, snapshots) runs on the worker's, so that
  /// SIGINT is answered at once whatever the map is doing.
  void run() {
    // The worker's thread calls write_snapshot: it must not read worker_, which this thread sets.
    worker_ = start_node_mapping(*updater_, period_, [this](long integrated, double newest_stamp_s) {
      if (changes_) {
        publish_changes(integrated, newest_stamp_s);
      } else {
        write_snapshot(integrated, newest_stamp_s);
      }
    });
    while (ros::ok()) {
      ros::spinOnce();
      integrate_clouds();
      ros::WallDuration(0.002).sleep();
    }
    worker_->detach();  // main() leaves without waiting for a map operation in progress
  }

 private:
  void integrate_clouds() {
    clouds_.read_all(input_, drops_, [this](const ros::Time& stamp, PointCloud&& cloud, const Pose& sensor) {
      worker_->submit(node_scan(std::move(cloud), sensor), stamp.toSec());
    });
  }

  void on_odometry(const nav_msgs::Odometry::ConstPtr& msg) {
    std::string error;
    if (!input_.add_odometry(*msg, error)) drops_.drop("odometry", error);
  }

  // A planner holds no revision the changes apply to: the next publication is a full export.
  void on_resync(const std_msgs::Empty::ConstPtr&) { resync_ = true; }

  // On the worker's thread, between map updates: the changes since the previous publication (a
  // full export every full_every_-th time or when asked for), stamped with the newest scan.
  void publish_changes(long integrated, double newest_stamp_s) {
    // As write_snapshot: nothing before the first cloud, unless the map started from a file.
    if (integrated == 0 && !starts_from_file_) return;
    const bool asked = resync_.exchange(false);
    const bool full = asked || publications_ % full_every_ == 0;
    const auto begin = std::chrono::steady_clock::now();
    FieldChanges changes;
    try {
      changes = source_->export_changes(full ? 0 : published_revision_);
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(10.0, "c3to mapping: cannot export the field's changes: %s", e.what());
      return;
    }
    // Unchanged: a message without bytes all the same when scans came, so that the planner
    // knows its copy reflects them (its ~max_snapshot_age_s).
    if (changes.bytes.empty() && integrated == published_integrated_) return;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
    ROS_DEBUG("c3to mapping: %s r%llu -> r%llu, %zu bytes, exported in %.1f ms", changes.base == 0 ? "full export" : "changes",
              static_cast<unsigned long long>(changes.base), static_cast<unsigned long long>(changes.revision),
              changes.bytes.size(), ms);
    published_revision_ = changes.revision;
    published_integrated_ = integrated;
    if (!changes.bytes.empty()) ++publications_;
    changes_pub_.publish(make_field_changes(std::move(changes), ros::Time(newest_stamp_s)));
  }

  // On the worker's thread, between map updates: the field reflects exactly the clouds integrated.
  void write_snapshot(long integrated, double newest_stamp_s) {
    const FieldPtr field = source_->snapshot();
    // A new map holds nothing before its first cloud; one started from a file (a prior map) does.
    // A new snapshot when clouds were integrated since the last one, or when the field changed
    // without them (a network trains on); numbered in the order written.
    if (!field || (integrated == 0 && !starts_from_file_)) return;
    if (snapshots_ > 0 && integrated == written_integrated_ && field->revision() == written_revision_) return;
    const std::uint64_t revision = snapshots_ + 1;
    const std::filesystem::path file =
        std::filesystem::absolute(directory_) / (field_class_ + "_" + std::to_string(revision) + "." + extension_);
    // Written under a temporary name and renamed, so that a reader never sees half a file.
    const std::filesystem::path partial = file.string() + ".partial." + extension_;
    try {
      source_->save(partial.string());
      std::filesystem::rename(partial, file);
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(10.0, "c3to mapping: cannot write the snapshot %s: %s", file.c_str(), e.what());
      return;
    }
    snapshots_ = revision;
    written_integrated_ = integrated;
    written_revision_ = field->revision();
    updated_pub_.publish(make_field_updated(file.string(), revision, field_class_, ros::Time(newest_stamp_s)));
    written_.push_back(file);
    while (static_cast<int>(written_.size()) > keep_) {
      std::error_code ignored;  // a reader may still hold it open; the name goes, the data stays
      std::filesystem::remove(written_.front(), ignored);
      written_.pop_front();
    }
  }

  NodeTopics topics_;
  std::string field_class_;
  StateInput input_;
  std::shared_ptr<FieldSource> source_;
  MapUpdater* updater_ = nullptr;
  std::string directory_, extension_;
  double period_ = 1.0;
  int keep_ = 3;
  bool starts_from_file_ = false;
  bool changes_ = true;                 ///< ~transport: changes (else files)
  long full_every_ = 10;                ///< ~full_export_every
  long publications_ = 0;               ///< change messages published
  std::uint64_t published_revision_ = 0;  ///< the field's change revision the newest message brings a planner to
  long published_integrated_ = -1;      ///< clouds the newest message reflects
  std::atomic<bool> resync_{false};     ///< a planner asked for a full export
  std::uint64_t snapshots_ = 0;         ///< snapshots written (the newest one's number)
  long written_integrated_ = 0;         ///< clouds the newest snapshot reflects
  std::uint64_t written_revision_ = 0;  ///< the field's revision when it was written
  std::unique_ptr<flight::MappingThread> worker_;
  std::deque<std::filesystem::path> written_;
  DropLog drops_;
  CloudQueue clouds_;
  ros::Subscriber cloud_sub_, odom_sub_, resync_sub_;
  ros::Publisher updated_pub_, changes_pub_;
};

}  // namespace
}  // namespace c3to::ros1

int main(int argc, char** argv) {
  ros::init(argc, argv, "c3to_mapping");
  ros::NodeHandle node, priv("~");
  return c3to::ros1::run_node("c3to mapping", [&] {
    c3to::PluginRegistry registry;
    c3to::PipelineConfig config;
    if (!c3to::ros1::load_node_pipeline(priv, registry, config)) return 2;
    c3to::ros1::MappingNode mapping(node, priv, config, registry);
    mapping.run();
    c3to::ros1::leave_now();  // every snapshot written is complete (renamed into place); a message is sent whole or not
  });
}
