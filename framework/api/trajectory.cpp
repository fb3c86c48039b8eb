#include "c3to/trajectory.hpp"

#include "c3to/error.hpp"

namespace c3to {

void Trajectory::set_start(const TrajectoryStart& start) {
  if (start.fixed) throw Error("this trajectory parameterisation cannot fix its start velocity and acceleration");
  start_ = start;
}

}  // namespace c3to
