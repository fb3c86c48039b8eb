#include "torch_model.hpp"

#include "blas_info.hpp"
#include "torch_eigen.hpp"

#include <c3to/error.hpp>

#include <ATen/Parallel.h>
#include <torch/autograd.h>
#include <torch/script.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace c3to::siren {

struct TorchModel::Impl {
  // forward() of a TorchScript module is safe to call from several threads at once.
  mutable torch::jit::Module module;
  torch::Dtype dtype = torch::kFloat32;
};

namespace {

std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

std::string shape_text(const at::Tensor& t) {
  std::ostringstream s;
  s << "[";
  for (int64_t i = 0; i < t.dim(); ++i) s << (i ? ", " : "") << t.size(i);
  s << "]";
  return s.str();
}

at::Tensor to_tensor(const Points& points, torch::Dtype dtype) {
  // Eigen's 3 x N column-major block is an N x 3 row-major tensor.
  const auto n = static_cast<int64_t>(points.cols());
  return torch::from_blob(const_cast<double*>(points.data()), {n, 3}, torch::kFloat64).to(dtype);
}

at::Tensor run_forward(torch::jit::Module& module, const at::Tensor& x) {
  return module.forward({x}).toTensor();
}

void copy_values(const at::Tensor& out, Eigen::VectorXd& values) {
  const at::Tensor flat = out.detach().reshape({-1}).to(torch::kFloat64).contiguous();
  values = Eigen::Map<const Eigen::VectorXd>(flat.data_ptr<double>(), flat.numel());
}

void copy_gradients(const at::Tensor& grad, Eigen::Matrix3Xd& gradients) {
  const at::Tensor g = grad.to(torch::kFloat64).contiguous();
  gradients = Eigen::Map<const Eigen::Matrix3Xd>(g.data_ptr<double>(), 3, g.size(0));
}

std::optional<double> float_attribute(const torch::jit::Module& m, const char* name) {
  if (!m.hasattr(name)) return std::nullopt;
  const c10::IValue v = m.attr(name);
  if (v.isDouble()) return v.toDouble();
  if (v.isInt()) return static_cast<double>(v.toInt());
  if (v.isTensor() && v.toTensor().numel() == 1) return v.toTensor().item<double>();
  return std::nullopt;
}

std::optional<at::Tensor> vec3_attribute(const torch::jit::Module& m, const char* name) {
  if (!m.hasattr(name)) return std::nullopt;
  const c10::IValue v = m.attr(name);
  if (!v.isTensor() || v.toTensor().numel() != 3) return std::nullopt;
  return v.toTensor();
}

std::string siren_source(std::size_t sine_layers) {
  std::ostringstream s;
  s << "def forward(self, x):\n"
    << "    h = (x.float() - self.input_offset) * self.input_scale\n";
  for (std::size_t k = 0; k < sine_layers; ++k) {
    s << "    h = torch.sin(" << (k == 0 ? "self.omega0_first" : "self.omega0") << " * torch.addmm(self.b" << k
      << ", h, self.w" << k << ".t()))\n";
  }
  s << "    return torch.addmm(self.b" << sine_layers << ", h, self.w" << sine_layers << ".t()).squeeze(1)\n";
  return s.str();
}

}  // namespace

void set_torch_threads(int threads) {
  at::set_num_threads(threads);
  set_blas_threads(threads);  // OpenBLAS keeps its own pool, one thread per core unless told
}

TorchModel TorchModel::load(const std::string& path) {
  TorchModel model;
  model.origin_ = path;
  model.impl_ = std::make_shared<Impl>();
  if (!std::ifstream(path).good()) throw Error(path + ": cannot open the TorchScript model file");
  try {
    model.impl_->module = torch::jit::load(path, torch::kCPU);
  } catch (const std::exception& e) {
    throw Error(path + ": not a readable TorchScript archive (expected a file written by torch.jit.save or "
                "siren_field): " + first_line(e.what()));
  }
  model.impl_->module.eval();
  for (const auto& p : model.impl_->module.parameters()) {
    model.impl_->dtype = p.scalar_type();
    break;
  }
  // Probe the contract on a small batch: [N,3] in, [N] or [N,1] floating out.
  constexpr int64_t kProbe = 4;
  const at::Tensor probe = torch::zeros({kProbe, 3}, model.impl_->dtype);
  at::Tensor out;
  try {
    torch::NoGradGuard no_grad;
    const c10::IValue result = model.impl_->module.forward({probe});
    if (!result.isTensor()) {
      throw Error(path + ": forward returned " + result.tagKind() + ", expected a tensor of shape [N] or [N,1]");
    }
    out = result.toTensor();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path + ": forward failed on a [" + std::to_string(kProbe) +
                ", 3] input (expected a module mapping [N,3] points to [N] or [N,1] distances): " + first_line(e.what()));
  }
  const bool shape_ok = (out.dim() == 1 && out.size(0) == kProbe) ||
                        (out.dim() == 2 && out.size(0) == kProbe && out.size(1) == 1);
  if (!shape_ok || !out.is_floating_point()) {
    throw Error(path + ": forward maps a [" + std::to_string(kProbe) + ", 3] input to " +
                (out.is_floating_point() ? "" : "a non-floating tensor of shape ") + shape_text(out) + ", expected [" +
                std::to_string(kProbe) + "] or [" + std::to_string(kProbe) + ", 1]");
  }
  return model;
}

TorchModel TorchModel::from_siren(const SirenWeights& w, const Aabb& bounds) {
  const std::string shapes = w.check_shapes();
  if (!shapes.empty()) throw Error("siren_field: invalid SIREN weights: " + shapes);
  TorchModel model;
  model.origin_ = "siren_field network";
  model.impl_ = std::make_shared<Impl>();
  torch::jit::Module m("SirenField");
  m.register_attribute("omega0_first", c10::FloatType::get(), static_cast<double>(w.omega0_first));
  m.register_attribute("omega0", c10::FloatType::get(), static_cast<double>(w.omega0));
  auto vec = [](const Eigen::Vector3d& v) { return torch::tensor({v.x(), v.y(), v.z()}, torch::kFloat64); };
  m.register_buffer("input_offset", tensor_from_vector(w.input_offset));
  m.register_buffer("input_scale", tensor_from_vector(w.input_scale));
  m.register_buffer("bounds_min", vec(bounds.min));
  m.register_buffer("bounds_max", vec(bounds.max));
  for (std::size_t k = 0; k < w.weights.size(); ++k) {
    m.register_parameter("w" + std::to_string(k), tensor_from_matrix(w.weights[k]), false);
    m.register_parameter("b" + std::to_string(k), tensor_from_vector(w.biases[k]), false);
  }
  m.define(siren_source(w.weights.size() - 1));
  m.eval();
  model.impl_->module = m;
  return model;
}

void TorchModel::save(const std::string& path) const {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  try {
    impl_->module.save(temporary);
  } catch (const std::exception& e) {
    std::remove(temporary.c_str());
    throw Error(path + ": cannot write the TorchScript model: " + first_line(e.what()));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw Error(path + ": cannot move the written model into place (rename failed)");
  }
}

void TorchModel::evaluate(const Points& points, Eigen::VectorXd& values, Eigen::Matrix3Xd* gradients) const {
  if (!gradients) {
    torch::NoGradGuard no_grad;
    copy_values(run_forward(impl_->module, to_tensor(points, impl_->dtype)), values);
    return;
  }
  torch::AutoGradMode grad_mode(true);
  const at::Tensor x = to_tensor(points, impl_->dtype).requires_grad_(true);
  const at::Tensor out = run_forward(impl_->module, x);
  const auto grads = torch::autograd::grad({out.sum()}, {x}, {}, false, false, /*allow_unused=*/true);
  copy_values(out, values);
  if (grads[0].defined()) {
    copy_gradients(grads[0], *gradients);
  } else {
    gradients->setZero(3, points.cols());
  }
}

void TorchModel::evaluate_pointwise(const Points& points, Eigen::VectorXd& values, Eigen::Matrix3Xd* gradients) const {
  values.resize(points.cols());
  if (gradients) gradients->resize(3, points.cols());
  Eigen::VectorXd one_value;
  Eigen::Matrix3Xd one_gradient;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Points one = points.col(i);
    evaluate(one, one_value, gradients ? &one_gradient : nullptr);
    values[i] = one_value[0];
    if (gradients) gradients->col(i) = one_gradient.col(0);
  }
}

std::optional<SirenWeights> TorchModel::as_siren() const {
  const torch::jit::Module& m = impl_->module;
  const auto omega0 = float_attribute(m, "omega0");
  if (!omega0) return std::nullopt;
  SirenWeights w;
  w.omega0 = static_cast<float>(*omega0);
  w.omega0_first = static_cast<float>(float_attribute(m, "omega0_first").value_or(*omega0));
  if (auto offset = vec3_attribute(m, "input_offset")) w.input_offset = vector_from_tensor(*offset);
  if (auto scale = vec3_attribute(m, "input_scale")) w.input_scale = vector_from_tensor(*scale);
  std::vector<at::Tensor> params;
  for (const auto& p : m.parameters()) params.push_back(p);
  if (params.size() % 2 != 0) return std::nullopt;
  for (std::size_t i = 0; i < params.size(); i += 2) {
    if (params[i].dim() != 2 || params[i + 1].dim() != 1) return std::nullopt;
    w.weights.push_back(matrix_from_tensor(params[i]));
    w.biases.push_back(vector_from_tensor(params[i + 1]));
  }
  if (!w.check_shapes().empty()) return std::nullopt;
  // The names fit; the values must too (a module may hold the same tensors but compute
  // something else). Probe points spread over the normalised box [-1.5, 1.5]^3.
  Points probe(3, 64);
  for (Eigen::Index i = 0; i < probe.cols(); ++i) {
    const Eigen::Vector3d u(std::sin(1.7 * i), std::cos(2.3 * i + 0.4), std::sin(0.9 * i + 1.1));
    probe.col(i) = (1.5 * u).cwiseQuotient(w.input_scale.cast<double>()) + w.input_offset.cast<double>();
  }
  Eigen::VectorXd fused_values, torch_values;
  Eigen::Matrix3Xd fused_gradients, torch_gradients;
  evaluate_fused(w, probe, fused_values, &fused_gradients);
  evaluate(probe, torch_values, &torch_gradients);
  const double value_scale = 1e-3 * (1.0 + torch_values.cwiseAbs().maxCoeff());
  const double gradient_scale = 1e-3 * (1.0 + torch_gradients.cwiseAbs().maxCoeff());
  if ((fused_values - torch_values).cwiseAbs().maxCoeff() > value_scale) return std::nullopt;
  if ((fused_gradients - torch_gradients).cwiseAbs().maxCoeff() > gradient_scale) return std::nullopt;
  return w;
}

std::optional<Aabb> TorchModel::stored_bounds() const {
  const auto lo = vec3_attribute(impl_->module, "bounds_min");
  const auto hi = vec3_attribute(impl_->module, "bounds_max");
  if (!lo || !hi) return std::nullopt;
  const at::Tensor l = lo->to(torch::kFloat64).contiguous(), h = hi->to(torch::kFloat64).contiguous();
  return Aabb{Vec3(Eigen::Map<const Eigen::Vector3d>(l.data_ptr<double>())),
              Vec3(Eigen::Map<const Eigen::Vector3d>(h.data_ptr<double>()))};
}

}  // namespace c3to::siren
