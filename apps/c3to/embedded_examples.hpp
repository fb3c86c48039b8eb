#pragma once
// The default pipeline and scenario of `c3to plan`, compiled in from examples/ at build time
// (apps/c3to/CMakeLists.txt), so that `./run plan` works without any argument.

namespace c3to::app {

extern const char* const kEmbeddedPipeline;       ///< examples/pipelines/ceres.yaml
extern const char* const kEmbeddedPipelineName;
extern const char* const kEmbeddedScenario;       ///< examples/scenarios/s1_corridor_one_obstacle.yaml
extern const char* const kEmbeddedScenarioName;
extern const char* const kEmbeddedFlightPipeline;  ///< examples/pipelines/flight_siren_voxel.yaml (`c3to fly`)
extern const char* const kEmbeddedFlightPipelineName;

}  // namespace c3to::app
