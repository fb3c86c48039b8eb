find_package(Ceres REQUIRED)
c3to_add_plugin(ceres_solver SOURCES ceres_solver.cpp LIBRARIES Ceres::ceres)
