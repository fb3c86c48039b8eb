#pragma once
// The bench modes compiled into the framework.

#include "c3to/bench.hpp"

namespace c3to {

/// `plan`: repeated warm single plans on one field per run (plan_mode.cpp).
std::unique_ptr<BenchMode> make_plan_mode();
/// `fly`: one closed-loop flight per run (fly_mode.cpp).
std::unique_ptr<BenchMode> make_fly_mode();

}  // namespace c3to
