c3to_add_plugin(global_planners SOURCES clearance.cpp grid_search.cpp astar.cpp lazy_theta_star.cpp plugin.cpp)
