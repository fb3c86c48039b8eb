// The prior survey: LiDAR scans of what the prior map knows, along the global path, integrated
// as a map built on an earlier flight would be.

#include "c3to/flight.hpp"

#include "c3to/error.hpp"

namespace c3to {

int survey_prior_map(MapUpdater& updater, const Scenario& scenario, const std::vector<Vec3>& waypoints,
                     double spacing_m, const LidarOptions& lidar, const Pose& mount) {
  if (!(spacing_m > 0.0)) throw Error("the prior survey's spacing must be > 0 m, got " + std::to_string(spacing_m));
  if (waypoints.empty()) throw Error(scenario.source + ": the prior survey needs a global path");
  Lidar survey_lidar(lidar);
  const GroundTruthPtr prior = scenario.prior_map();
  int scans = 0;
  double since = spacing_m;  // the first waypoint is surveyed
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (i > 0) since += (waypoints[i] - waypoints[i - 1]).norm();
    if (since < spacing_m && i + 1 < waypoints.size()) continue;  // the last one is surveyed too
    since = 0.0;
    Pose sensor;
    sensor.position = waypoints[i] + mount.position;
    sensor.orientation = mount.orientation;
    const SensorScan scan = survey_lidar.capture(*prior, sensor);
    updater.integrate_with_free_rays(scan.cloud, scan.free_ray_ends, scan.sensor);
    updater.wait_until_current();
    ++scans;
  }
  return scans;
}

}  // namespace c3to
