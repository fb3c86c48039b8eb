// Each NLopt algorithm on a 15-parameter, 25-residual problem shaped like the planner's stage 2,
// from the straight-line start, at the paper's 50-evaluation budget. Counters: the final cost,
// evaluations, the goal error and the constraint violation (goal-as-constraint runs).
//
// problem_share: the fraction of solve time spent evaluating the problem (the rest is NLopt).
//
//   build/bin/bench_nlopt_solver --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "nlopt_plugin.hpp"
#include "planner_shaped_problem.hpp"


#include <benchmark/benchmark.h>

#include <chrono>

namespace {

/// Forwards to a problem and adds up the time spent in it, to separate NLopt's own cost.
class TimedProblem : public c3to::Problem {
 public:
  explicit TimedProblem(c3to::Problem& inner) : inner_(inner) {}
  int num_parameters() const override { return inner_.num_parameters(); }
  int num_blocks() const override { return inner_.num_blocks(); }
  int block_size(int block) const override { return inner_.block_size(block); }
  const std::string& block_name(int block) const override { return inner_.block_name(block); }
  int num_residuals() const override { return inner_.num_residuals(); }
  int num_constraints() const override { return inner_.num_constraints(); }
  bool prepare(const Eigen::VectorXd& x, bool with_jacobians) override { return inner_.prepare(x, with_jacobians); }
  void evaluate_block(int block, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> r,
                      Eigen::MatrixXd* jacobian) override {
    inner_.evaluate_block(block, x, r, jacobian);
  }
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* r, Eigen::MatrixXd* jacobian) override {
    return inner_.evaluate(x, r, jacobian);
  }
  bool evaluate_constraints(const Eigen::VectorXd& x, Eigen::VectorXd* values, Eigen::MatrixXd* jacobian) override {
    const auto start = std::chrono::steady_clock::now();
    const bool ok = inner_.evaluate_constraints(x, values, jacobian);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ok;
  }
  double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) override {
    const auto start = std::chrono::steady_clock::now();
    const double value = inner_.cost(x, gradient);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return value;
  }
  double seconds = 0.0;

 private:
  c3to::Problem& inner_;
};

c3to::PluginRegistry& registry() { return c3to_test::nlopt_registry(); }

void solve_planner_shaped(benchmark::State& state, const std::string& algorithm, bool goal_as_constraint,
                          std::int64_t max_iterations, std::int64_t vector_storage) {
  const c3to::ClassEntry* entry = registry().find("nlopt");
  c3to::Params params = c3to::Params::defaults(entry->schema, "benchmark");
  params.set("algorithm", algorithm);
  params.set("max_iterations", max_iterations);
  params.set("vector_storage", vector_storage);
  auto solver = registry().create<c3to::Optimizer>("nlopt", params);
  c3to_test::PlannerShapedProblem problem(goal_as_constraint);
  TimedProblem timed(problem);
  c3to::SolveSummary summary;
  Eigen::VectorXd x;
  double solve_seconds = 0.0;
  for (auto _ : state) {
    x = problem.straight_line();
    summary = solver->solve(timed, x);
    solve_seconds += summary.time_ms * 1e-3;
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["problem_share"] = timed.seconds / solve_seconds;
  state.counters["cost"] = summary.cost_final;
  state.counters["evals"] = summary.evaluations;
  state.counters["goal_err_m"] = (problem.position(x, 1.0) - problem.goal()).norm();
  state.counters["violation"] = summary.constraint_violation;
  state.SetLabel(summary.termination);
}

void register_all() {
  const std::vector<std::string> algorithms = registry().find("nlopt")->schema.find("algorithm")->choices;
  for (const std::int64_t budget : {50, 500}) {
    for (const std::string& algorithm : algorithms) {
      benchmark::RegisterBenchmark(("weighted_goal/" + algorithm + "/" + std::to_string(budget)).c_str(),
                                   solve_planner_shaped, algorithm, false, budget, std::int64_t{0})
          ->Unit(benchmark::kMicrosecond);
    }
    // L-BFGS with a short memory instead of NLopt's choice (as many gradients as evaluations).
    benchmark::RegisterBenchmark(("weighted_goal/LD_LBFGS_vector_storage_10/" + std::to_string(budget)).c_str(),
                                 solve_planner_shaped, std::string("LD_LBFGS"), false, budget, std::int64_t{10})
        ->Unit(benchmark::kMicrosecond);
    for (const std::string algorithm : {"LD_SLSQP", "LN_COBYLA"}) {
      benchmark::RegisterBenchmark(("goal_constraint/" + algorithm + "/" + std::to_string(budget)).c_str(),
                                   solve_planner_shaped, algorithm, true, budget, std::int64_t{0})
          ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
