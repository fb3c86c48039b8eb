#include "planner/plan_call.hpp"

#include <cstdio>

namespace c3to::planner {

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f m", value);
  return text;
}

std::string position(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof(text), "[%.3f, %.3f, %.3f]", p.x(), p.y(), p.z());
  return text;
}

}  // namespace c3to::planner
