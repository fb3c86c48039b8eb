#include "c3to/flight_mapper.hpp"

#include "c3to/flight_record.hpp"
#include "c3to/timing.hpp"
#include "c3to/mapping_thread.hpp"

#include <chrono>
#include <limits>

namespace c3to::flight {

Mapper::Mapper(MapUpdater* updater, bool realtime)
    : updater_(updater), reflected_t_(-std::numeric_limits<double>::infinity()) {
  if (updater_ && realtime) thread_ = std::make_unique<MappingThread>(*updater_);
}

Mapper::~Mapper() = default;

void Mapper::submit(SensorScan scan, double t) {
  if (!updater_) return;
  ++scans_;
  if (thread_) return thread_->submit(std::move(scan), t);
  const auto begin = std::chrono::steady_clock::now();
  updater_->integrate_with_free_rays(scan.cloud, scan.free_ray_ends, scan.sensor);
  integrate_ms_.push_back(ms_since(begin));
  const auto wait_begin = std::chrono::steady_clock::now();
  updater_->wait_until_current();
  wait_ms_.push_back(ms_since(wait_begin));
  reflected_t_ = t;
}

double Mapper::reflected_time() const { return thread_ ? thread_->completed_scan_time() : reflected_t_; }

void Mapper::wait_until_reflected(double t) {
  if (thread_) thread_->wait_until_completed(t);
}

void Mapper::finish(FlightRecord& record) {
  FlightResult& r = record.result();
  r.scans = scans_;
  if (thread_) {
    thread_->stop();
    r.scans_dropped = thread_->dropped();
    record.map_update_ms = thread_->integrate_ms();
    record.training_ms = thread_->wait_ms();
  } else {
    record.map_update_ms = integrate_ms_;
    record.training_ms = wait_ms_;
  }
}

}  // namespace c3to::flight
