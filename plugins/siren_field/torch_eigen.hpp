#pragma once
// Copies between Eigen float matrices and torch tensors in torch's [out, in] layout. Include
// only from the torch translation units (torch_model.cpp, siren_trainer.cpp).

#include <Eigen/Core>
#include <torch/types.h>

namespace c3to::siren {

/// An Eigen rows x cols matrix as a [rows, cols] tensor (owning copy).
inline at::Tensor tensor_from_matrix(const Eigen::MatrixXf& m) {
  // Column-major rows x cols is row-major cols x rows: transpose into [rows, cols].
  return torch::from_blob(const_cast<float*>(m.data()), {m.cols(), m.rows()}, torch::kFloat32).t().contiguous().clone();
}

/// A 2-d tensor as an Eigen matrix of the same shape.
inline Eigen::MatrixXf matrix_from_tensor(const at::Tensor& t) {
  const at::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(c.data_ptr<float>(), c.size(0), c.size(1));
}

/// A vector as a 1-d tensor (owning copy), and back.
inline at::Tensor tensor_from_vector(const Eigen::VectorXf& v) {
  return torch::from_blob(const_cast<float*>(v.data()), {v.size()}, torch::kFloat32).clone();
}
inline Eigen::VectorXf vector_from_tensor(const at::Tensor& t) {
  const at::Tensor c = t.detach().to(torch::kFloat32).reshape({-1}).contiguous();
  return Eigen::Map<const Eigen::VectorXf>(c.data_ptr<float>(), c.numel());
}

}  // namespace c3to::siren
