#include "snapshot_publisher.hpp"

namespace c3to::siren {

SnapshotPublisher::SnapshotPublisher(std::string snapshot_file) : file_(std::move(snapshot_file)) {}

void SnapshotPublisher::publish_initial(SnapshotContent content) {
  std::atomic_store(&current_, std::make_shared<const SirenSnapshot>(std::move(content)));
}

void SnapshotPublisher::publish(SnapshotContent content) {
  std::shared_ptr<const TorchModel> module = content.model;
  if (!file_.empty() && !module) {
    module = std::make_shared<const TorchModel>(TorchModel::from_siren(content.siren->weights(), content.bounds));
  }
  auto field = std::make_shared<const SirenSnapshot>(std::move(content));
  std::atomic_store(&current_, field);
  if (!file_.empty()) module->save(file_);
  SnapshotListener listener;
  {
    std::lock_guard<std::mutex> lock(listener_mutex_);
    listener = listener_;
  }
  if (listener) listener(SnapshotNotice{field, field->revision(), file_});
}

void SnapshotPublisher::mark_stale(const std::string& cause) {
  const auto now = current();
  if (!now) return;
  SnapshotContent content = now->content();
  content.stale = cause;
  std::atomic_store(&current_, std::make_shared<const SirenSnapshot>(std::move(content)));
}

void SnapshotPublisher::set_listener(SnapshotListener listener) {
  std::lock_guard<std::mutex> lock(listener_mutex_);
  listener_ = std::move(listener);
}

}  // namespace c3to::siren
