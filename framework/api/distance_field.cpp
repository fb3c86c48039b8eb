#include "c3to/distance_field.hpp"

namespace c3to {

const char* to_string(PointStatus status) {
  switch (status) {
    case PointStatus::kObserved: return "observed";
    case PointStatus::kUnknown: return "unknown";
    case PointStatus::kOutside: return "outside";
  }
  return "?";
}

}  // namespace c3to
