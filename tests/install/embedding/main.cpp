// Scans a world of one sphere with the simulated LiDAR, writes the cloud as PLY and reads it back.
// Usage: scan_to_ply OUT.ply; prints the number of points written and read.
#include <c3to/io.hpp>
#include <c3to/sensor_sim.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const c3to::World world = c3to::parse_world("world:\n  - {type: sphere, centre: [3, 0, 0], radius: 1}\n", "inline");
  c3to::Lidar lidar(c3to::LidarOptions{});
  const c3to::SensorScan scan = lidar.capture(world, c3to::Pose{});
  c3to::io::write_ply(argv[1], scan.cloud, c3to::io::PlyEncoding::kBinaryLittleEndian);
  const c3to::PointCloud back = c3to::io::read_point_cloud(argv[1]);
  std::cout << scan.cloud.size() << " " << back.size() << "\n";
  return scan.cloud.size() > 0 && back.size() == scan.cloud.size() ? 0 : 1;
}
