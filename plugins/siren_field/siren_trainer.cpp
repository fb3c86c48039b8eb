#include "siren_trainer.hpp"

#include "torch_eigen.hpp"

#include <torch/autograd.h>
#include <torch/optim/adamw.h>

namespace c3to::siren {

namespace {

at::Tensor points_tensor(const Eigen::Matrix3Xf& p) {
  return torch::from_blob(const_cast<float*>(p.data()), {p.cols(), 3}, torch::kFloat32).clone();
}

}  // namespace

struct SirenTrainer::Impl {
  SirenWeights layout;  // omegas and normalisation; the matrices are refreshed by weights()
  std::vector<at::Tensor> weights, biases;
  at::Tensor offset, scale;
  TrainingOptions options;
  std::unique_ptr<torch::optim::AdamW> optimizer;

  at::Tensor forward(const at::Tensor& x) const {
    at::Tensor h = (x - offset) * scale;
    const std::size_t sine_layers = weights.size() - 1;
    for (std::size_t k = 0; k < sine_layers; ++k) {
      const double omega = k == 0 ? layout.omega0_first : layout.omega0;
      h = torch::sin(omega * torch::addmm(biases[k], h, weights[k].t()));
    }
    return torch::addmm(biases[sine_layers], h, weights[sine_layers].t()).squeeze(1);
  }
};

SirenTrainer::SirenTrainer(const SirenWeights& initial, const TrainingOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->layout = initial;
  impl_->options = options;
  std::vector<at::Tensor> parameters;
  for (std::size_t k = 0; k < initial.weights.size(); ++k) {
    impl_->weights.push_back(tensor_from_matrix(initial.weights[k]).requires_grad_(true));
    impl_->biases.push_back(tensor_from_vector(initial.biases[k]).requires_grad_(true));
    parameters.push_back(impl_->weights.back());
    parameters.push_back(impl_->biases.back());
  }
  impl_->offset = tensor_from_vector(initial.input_offset);
  impl_->scale = tensor_from_vector(initial.input_scale);
  impl_->optimizer = std::make_unique<torch::optim::AdamW>(
      parameters, torch::optim::AdamWOptions(options.learning_rate).weight_decay(options.weight_decay));
}

SirenTrainer::~SirenTrainer() = default;

StepLoss SirenTrainer::step(const TrainingSet& set) {
  torch::AutoGradMode grad_mode(true);
  const TrainingOptions& o = impl_->options;
  const Eigen::Index n_exact = set.exact_points.cols();
  const Eigen::Index n_bound = set.bound_points.cols();
  at::Tensor x = torch::cat({points_tensor(set.exact_points), points_tensor(set.bound_points)}, 0).requires_grad_(true);
  const at::Tensor f = impl_->forward(x);
  StepLoss loss;
  at::Tensor total = torch::zeros({}, torch::kFloat32);
  if (n_exact > 0) {
    const at::Tensor l1 = (f.slice(0, 0, n_exact) - tensor_from_vector(set.exact_targets)).abs().mean();
    total = total + o.l1_weight * l1;
    loss.l1 = l1.item<double>();
  }
  if (o.eikonal_weight > 0.0) {
    const at::Tensor g = torch::autograd::grad({f.sum()}, {x}, {}, /*retain_graph=*/true, /*create_graph=*/true)[0];
    const at::Tensor eikonal = (g.norm(2, 1) - 1.0).abs().mean();
    total = total + o.eikonal_weight * eikonal;
    loss.eikonal = eikonal.item<double>();
  }
  if (o.free_space_weight > 0.0 && n_bound > 0) {
    const at::Tensor fb = f.slice(0, n_exact, n_exact + n_bound);
    const at::Tensor free_space = (torch::relu(fb - tensor_from_vector(set.bounds)) + torch::relu(-fb)).mean();
    total = total + o.free_space_weight * free_space;
    loss.free_space = free_space.item<double>();
  }
  impl_->optimizer->zero_grad();
  total.backward();
  impl_->optimizer->step();
  loss.total = total.item<double>();
  return loss;
}

SirenWeights SirenTrainer::weights() const {
  SirenWeights w = impl_->layout;
  for (std::size_t k = 0; k < impl_->weights.size(); ++k) {
    w.weights[k] = matrix_from_tensor(impl_->weights[k]);
    w.biases[k] = vector_from_tensor(impl_->biases[k]);
  }
  return w;
}

}  // namespace c3to::siren
