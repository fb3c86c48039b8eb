#include "siren_trainer.hpp"

#include "adamw.hpp"
#include "blas_info.hpp"
#include "torch_eigen.hpp"

#include <torch/autograd.h>
#include <torch/optim/adamw.h>

#include <algorithm>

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
  std::vector<at::Tensor> parameters;
  std::unique_ptr<torch::optim::AdamW> optimizer;

  StepLoss accumulate(const TrainingSet& set);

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
  std::vector<at::Tensor>& parameters = impl_->parameters;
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

// Forward, loss and backward over the set in passes of chunk_samples, each pass's gradient added
// to the parameters' .grad (every term is a sum over samples divided by the set's counts, so the
// passes add up to the whole set's loss and gradient).
StepLoss SirenTrainer::Impl::accumulate(const TrainingSet& set) {
  torch::AutoGradMode grad_mode(true);
  const TrainingOptions& o = options;
  const int64_t n_exact = set.exact_points.cols();
  const int64_t n_bound = set.bound_points.cols();
  const int64_t n = n_exact + n_bound;
  const at::Tensor points = torch::cat({points_tensor(set.exact_points), points_tensor(set.bound_points)}, 0);
  const at::Tensor targets = torch::cat({tensor_from_vector(set.exact_targets), tensor_from_vector(set.bounds)}, 0);
  const int64_t chunk = o.chunk_samples > 0 ? o.chunk_samples : std::max<int64_t>(n, 1);
  StepLoss loss;
  for (auto& p : parameters) p.mutable_grad() = at::Tensor();
  for (int64_t begin = 0; begin < n; begin += chunk) {
    const int64_t end = std::min(n, begin + chunk);
    const at::Tensor x = points.slice(0, begin, end).clone().requires_grad_(true);
    const at::Tensor f = forward(x);
    at::Tensor total = torch::zeros({}, torch::kFloat32);
    const int64_t exact_end = std::min(end, n_exact) - begin;  // exact samples of this pass: [0, exact_end)
    if (exact_end > 0) {
      const at::Tensor l1 = (f.slice(0, 0, exact_end) - targets.slice(0, begin, begin + exact_end)).abs().sum() /
                            static_cast<double>(n_exact);
      total = total + o.l1_weight * l1;
      loss.l1 += l1.item<double>();
    }
    if (o.eikonal_weight > 0.0) {
      const at::Tensor g = torch::autograd::grad({f.sum()}, {x}, {}, /*retain_graph=*/true, /*create_graph=*/true)[0];
      const at::Tensor eikonal = (g.norm(2, 1) - 1.0).abs().sum() / static_cast<double>(n);
      total = total + o.eikonal_weight * eikonal;
      loss.eikonal += eikonal.item<double>();
    }
    const int64_t bound_begin = std::max<int64_t>(exact_end, 0);
    if (o.free_space_weight > 0.0 && bound_begin < end - begin) {
      const at::Tensor fb = f.slice(0, bound_begin, end - begin);
      const at::Tensor b = targets.slice(0, begin + bound_begin, end);
      const at::Tensor free_space = (torch::relu(fb - b) + torch::relu(-fb)).sum() / static_cast<double>(n_bound);
      total = total + o.free_space_weight * free_space;
      loss.free_space += free_space.item<double>();
    }
    total.backward();
    loss.total += total.item<double>();
  }
  return loss;
}

StepLoss SirenTrainer::step(const TrainingSet& set) {
  const StepLoss loss = impl_->accumulate(set);
  impl_->optimizer->step();
  return loss;
}

StepLoss SirenTrainer::gradients(const TrainingSet& set, SirenWeights& gradient) {
  const StepLoss loss = impl_->accumulate(set);
  gradient = impl_->layout;
  for (std::size_t k = 0; k < impl_->weights.size(); ++k) {
    const at::Tensor& gw = impl_->weights[k].grad();
    const at::Tensor& gb = impl_->biases[k].grad();
    gradient.weights[k] = gw.defined() ? matrix_from_tensor(gw) : Eigen::MatrixXf::Zero(impl_->layout.weights[k].rows(), impl_->layout.weights[k].cols());
    gradient.biases[k] = gb.defined() ? vector_from_tensor(gb) : Eigen::VectorXf::Zero(impl_->layout.biases[k].size());
  }
  return loss;
}

std::string SirenTrainer::describe() const { return "libtorch autograd on " + blas_description(); }

void SirenTrainer::renormalise_to_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Impl& im = *impl_;
  SirenWeights w = weights();
  const InputRenormalisation change = c3to::siren::renormalise_to_box(w, lo, hi);
  torch::NoGradGuard no_grad;
  // In place: the optimiser holds these tensors.
  im.weights.front().copy_(tensor_from_matrix(w.weights.front()));
  im.biases.front().copy_(tensor_from_vector(w.biases.front()));
  im.layout.input_offset = w.input_offset;
  im.layout.input_scale = w.input_scale;
  im.offset = tensor_from_vector(w.input_offset);
  im.scale = tensor_from_vector(w.input_scale);
  // torch keys its per-parameter state by the tensor; none before the first step.
  auto& state = im.optimizer->state();
  auto adamw_state = [&state](const at::Tensor& p) -> torch::optim::AdamWParamState* {
    const auto it = state.find(c10::guts::to_string(p.unsafeGetTensorImpl()));
    return it == state.end() ? nullptr : static_cast<torch::optim::AdamWParamState*>(it->second.get());
  };
  torch::optim::AdamWParamState* sw = adamw_state(im.weights.front());
  torch::optim::AdamWParamState* sb = adamw_state(im.biases.front());
  if (!sw || !sb) return;
  Eigen::MatrixXf m_w = matrix_from_tensor(sw->exp_avg()), v_w = matrix_from_tensor(sw->exp_avg_sq());
  renormalise_first_layer_moments(change, m_w, vector_from_tensor(sb->exp_avg()), v_w, vector_from_tensor(sb->exp_avg_sq()));
  sw->exp_avg().copy_(tensor_from_matrix(m_w));
  sw->exp_avg_sq().copy_(tensor_from_matrix(v_w));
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
