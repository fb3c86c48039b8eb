name: voxblox_sim_world
description: >-
  The world of Voxblox's simulation_eval (voxblox_ros/src/simulation_eval.cc) in its bounds
  (-5, -5, -1) .. (5, 5, 6) m: a sphere, two walls, a cube and the ground at z = 0.03 m, for
  measuring distance fields against the exact distance (examples/bench/esdf_accuracy.yaml).
# Voxblox's walls and ground are infinite planes. Here each is the box that fills the half-space
# behind it up to the bounds (the cube is cut there too), so that inside the bounds every
# distance is that of Voxblox's world, and the world's bounds, the accuracy bench's default
# evaluation box, are Voxblox's and not the 100 m a plane primitive spans. The same world with
# planes: benchmarks/voxel_esdf/simulation_world.hpp (the voxel core's simulation_eval).
start: [-3.0, -1.5, 1.5]
global_path: [[-3.0, -1.5, 1.5], [0.0, -3.0, 1.5], [2.5, -2.5, 1.5]]
world:
  - {type: sphere, centre: [0.0, 0.0, 2.0], radius: 2.0}
  - {type: box, centre: [0.0, -4.5, 2.5], size: [10.0, 1.0, 7.0]}     # wall y = -4, normal +y
  - {type: box, centre: [4.5, 0.0, 2.5], size: [1.0, 10.0, 7.0]}      # wall x = 4, normal -x
  - {type: box, centre: [-3.5, 3.5, 2.0], size: [3.0, 3.0, 4.0]}      # cube (-4, 4, 2), side 4
  - {type: box, centre: [0.0, 0.0, -0.485], size: [10.0, 10.0, 1.03]} # ground z = 0.03
