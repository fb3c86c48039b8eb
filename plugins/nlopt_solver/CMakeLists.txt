# NLopt's C++ API (nlopt.hpp, from libnlopt-cxx-dev) is an inline wrapper over the C library,
# whose imported target NLopt::nlopt comes with libnlopt-dev.
find_package(NLopt 2.7 CONFIG REQUIRED)
c3to_add_plugin(nlopt_solver
  SOURCES nlopt_solver.cpp algorithms.cpp best_point.cpp termination.cpp
  LIBRARIES NLopt::nlopt)
