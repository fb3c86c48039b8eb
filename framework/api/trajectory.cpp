#include "c3to/trajectory.hpp"

#include "c3to/error.hpp"

namespace c3to {

void Trajectory::set_start(const TrajectoryStart& start) {
  check_start(start);
  start_ = start;
}

void Trajectory::check_start(const TrajectoryStart& start) const {
  if (start.fixed) throw Error("this trajectory parameterisation cannot fix its start velocity and acceleration");
}

}  // namespace c3to
