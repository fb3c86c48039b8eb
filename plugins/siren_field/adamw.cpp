#include "adamw.hpp"

#include <cmath>

namespace c3to::siren {

namespace {
constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEps = 1e-8;
}

void AdamW::add_parameter(Eigen::Index size) {
  m_.push_back(Eigen::ArrayXf::Zero(size));
  v_.push_back(Eigen::ArrayXf::Zero(size));
}

void AdamW::update(std::size_t index, float* p, const float* g) {
  Eigen::ArrayXf& m = m_[index];
  Eigen::ArrayXf& v = v_[index];
  const Eigen::Index n = m.size();
  Eigen::Map<Eigen::ArrayXf> param(p, n);
  const Eigen::Map<const Eigen::ArrayXf> grad(g, n);
  // The same operations in the same order as torch's single-tensor AdamW (float tensors,
  // double scalars rounded to float by the tensor ops).
  param *= static_cast<float>(1.0 - lr_ * wd_);
  m = m * static_cast<float>(kBeta1) + grad * static_cast<float>(1.0 - kBeta1);
  v = v * static_cast<float>(kBeta2) + grad * grad * static_cast<float>(1.0 - kBeta2);
  const double bias1 = 1.0 - std::pow(kBeta1, static_cast<double>(t_));
  const double bias2 = 1.0 - std::pow(kBeta2, static_cast<double>(t_));
  const float step_size = static_cast<float>(lr_ / bias1);
  const float root_bias2 = static_cast<float>(std::sqrt(bias2));
  param -= step_size * m / (v.sqrt() / root_bias2 + static_cast<float>(kEps));
}

void renormalise_first_layer_moments(const InputRenormalisation& change, Eigen::Ref<Eigen::MatrixXf> m_w,
                                     const Eigen::Ref<const Eigen::VectorXf>& m_b, Eigen::Ref<Eigen::MatrixXf> v_w,
                                     const Eigen::Ref<const Eigen::VectorXf>& v_b) {
  const Eigen::ArrayXd root_v_b = v_b.cast<double>().array().sqrt();
  for (Eigen::Index j = 0; j < m_w.cols(); ++j) {
    const double u = change.shift[j], inverse_r = 1.0 / change.ratio[j];
    m_w.col(j) = ((m_w.col(j).cast<double>().array() - m_b.cast<double>().array() * u) * inverse_r).cast<float>().matrix();
    v_w.col(j) = ((v_w.col(j).cast<double>().array().sqrt() + root_v_b * std::abs(u)) * inverse_r).square().cast<float>().matrix();
  }
}

}  // namespace c3to::siren
