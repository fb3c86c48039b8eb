#include "planner/stage_problem.hpp"

#include "c3to/error.hpp"

#include <chrono>
#include <stdexcept>
#include <cmath>
#include <limits>

namespace c3to {

StageProblem::StageProblem(std::vector<WeightedTerm> terms) : terms_(std::move(terms)) {
  for (int i = 0; i < static_cast<int>(terms_.size()); ++i) {
    const WeightedTerm& t = terms_[i];
    if (!t.term) throw Error("stage problem: term '" + t.name + "' is null");
    if (!(t.weight > 0.0) || !std::isfinite(t.weight)) {
      throw Error("stage problem: term '" + t.name + "' needs a finite weight > 0");
    }
    (t.constraint ? constraints_ : objective_).push_back(i);
    root_weights_.push_back(t.constraint ? 1.0 : std::sqrt(t.weight));
  }
  sizes_.assign(terms_.size(), 0);
  point_offsets_.assign(terms_.size(), 0);
  views_.assign(terms_.size(), FieldView{});
}

void StageProblem::setup(const PlanningContext& context, const DistanceField& field) {
  if (context.trajectory == nullptr) throw Error("stage problem: the planning context has no trajectory");
  field_ = &field;
  origin_ = context.origin_world;
  num_parameters_ = context.trajectory->num_parameters();
  num_residuals_ = num_constraints_ = num_points_ = 0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    CostTerm& term = *terms_[i].term;
    term.setup(context);
    sizes_[i] = term.num_residuals();
    point_offsets_[i] = num_points_;
    num_points_ += term.num_field_points();
    (terms_[i].constraint ? num_constraints_ : num_residuals_) += sizes_[i];
  }
  points_.resize(3, num_points_);
  residuals_.resize(num_residuals_);
  jacobian_.resize(num_residuals_, num_parameters_);
  prepared_ = false;
  stats_ = FieldQueryStats{};
  non_finite_reason_.clear();
}

void StageProblem::record_non_finite(int index, const std::string& what) {
  if (non_finite_reason_.empty()) non_finite_reason_ = "term '" + terms_[index].name + "': " + what;
}

bool StageProblem::prepare(const Eigen::VectorXd& x, bool with_jacobians) {
  if (field_ == nullptr) throw Error("stage problem: prepare() called before setup()");
  if (x.size() != num_parameters_) {
    throw Error("stage problem: expected " + std::to_string(num_parameters_) + " parameters, got " +
                std::to_string(x.size()));
  }
  prepared_x_ = x;
  prepared_ = true;
  prepared_with_jacobians_ = with_jacobians;
  prepared_ok_ = true;
  if (num_points_ == 0) return true;

  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const int n = terms_[i].term->num_field_points();
    if (n > 0) terms_[i].term->field_points(x, points_.middleCols(point_offsets_[i], n));
  }
  points_.colwise() += origin_;
  const auto begin = std::chrono::steady_clock::now();
  try {
    field_->evaluate(points_, samples_, with_jacobians);
  } catch (const Error& e) {
    throw Error("field '" + field_->describe() + "' failed in evaluate: " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error("field '" + field_->describe() + "' threw in evaluate: " + e.what());
  }
  stats_.time_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  ++stats_.calls;
  stats_.points += num_points_;

  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const int offset = point_offsets_[i];
    views_[i].count = terms_[i].term->num_field_points();
    views_[i].distance = samples_.distance.data() + offset;
    views_[i].status = samples_.status.data() + offset;
    views_[i].gradient = with_jacobians ? samples_.gradient.data() + 3 * offset : nullptr;
  }
  prepared_ok_ = samples_.distance.allFinite() && (!with_jacobians || samples_.gradient.allFinite());
  if (!prepared_ok_) {
    for (std::size_t i = 0; i < terms_.size() && non_finite_reason_.empty(); ++i) {
      const int n = terms_[i].term->num_field_points();
      for (int k = point_offsets_[i]; k < point_offsets_[i] + n; ++k) {
        if (std::isfinite(samples_.distance[k]) && (!with_jacobians || samples_.gradient.col(k).allFinite())) continue;
        const Vec3 p = points_.col(k);
        record_non_finite(static_cast<int>(i), "the field returned a non-finite " +
                                                   std::string(std::isfinite(samples_.distance[k]) ? "gradient" : "distance") +
                                                   " at world (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                                                   ", " + std::to_string(p.z()) + ")");
        break;
      }
    }
  }
  return prepared_ok_;
}

bool StageProblem::ensure_prepared(const Eigen::VectorXd& x, bool with_jacobians) {
  const bool current = prepared_ && (prepared_with_jacobians_ || !with_jacobians) && prepared_x_.size() == x.size() &&
                       prepared_x_ == x;
  return current ? prepared_ok_ : prepare(x, with_jacobians);
}

void StageProblem::evaluate_term(int index, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> residuals,
                                 Eigen::MatrixXd* jacobian) {
  if (jacobian) jacobian->resize(sizes_[index], num_parameters_);
  try {
    terms_[index].term->evaluate(x, views_[index], residuals, jacobian);
  } catch (const Error& e) {
    throw Error("cost term '" + terms_[index].name + "' failed in evaluate: " + e.what());
  } catch (const std::exception& e) {
    // Not the user's input: still an internal error, but one that names the plugin class.
    throw std::runtime_error("cost term '" + terms_[index].name + "' threw in evaluate: " + e.what());
  }
  const double w = root_weights_[index];
  if (w != 1.0) {
    residuals *= w;
    if (jacobian) *jacobian *= w;
  }
  // The weighted sum of squares must be finite too: huge finite residuals can overflow it.
  if (!std::isfinite(residuals.squaredNorm())) {
    record_non_finite(index, residuals.allFinite() ? "the weighted sum of squares overflows" : "non-finite residual");
  } else if (jacobian && !jacobian->allFinite()) {
    record_non_finite(index, "non-finite Jacobian");
  }
}

void StageProblem::evaluate_block(int block, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> residuals,
                                  Eigen::MatrixXd* jacobian) {
  ensure_prepared(x, jacobian != nullptr);
  evaluate_term(objective_[block], x, residuals, jacobian);
}

bool StageProblem::stack(const std::vector<int>& indices, int rows, const Eigen::VectorXd& x, Eigen::VectorXd& values,
                         Eigen::MatrixXd* jacobian) {
  if (!ensure_prepared(x, jacobian != nullptr)) return false;
  values.resize(rows);
  if (jacobian) jacobian->resize(rows, num_parameters_);
  int row = 0;
  for (int index : indices) {
    evaluate_term(index, x, values.segment(row, sizes_[index]), jacobian ? &block_jacobian_ : nullptr);
    if (jacobian) jacobian->middleRows(row, sizes_[index]) = block_jacobian_;
    row += sizes_[index];
  }
  return std::isfinite(values.squaredNorm()) && (!jacobian || jacobian->allFinite());
}

bool StageProblem::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) {
  return stack(objective_, num_residuals_, x, residuals ? *residuals : residuals_, jacobian);
}

bool StageProblem::evaluate_constraints(const Eigen::VectorXd& x, Eigen::VectorXd* values, Eigen::MatrixXd* jacobian) {
  return stack(constraints_, num_constraints_, x, values ? *values : constraint_values_, jacobian);
}

double StageProblem::cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) {
  if (!evaluate(x, &residuals_, gradient ? &jacobian_ : nullptr)) return std::numeric_limits<double>::quiet_NaN();
  const double value = residuals_.squaredNorm();
  if (!std::isfinite(value)) {
    // Every term is finite on its own but their sum overflows.
    if (non_finite_reason_.empty()) non_finite_reason_ = "the stage cost (sum of all terms) overflows";
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (gradient) *gradient = 2.0 * jacobian_.transpose() * residuals_;
  return value;
}

}  // namespace c3to
