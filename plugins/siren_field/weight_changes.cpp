#include "weight_changes.hpp"

#include <c3to/error.hpp>

#include <cmath>
#include <cstring>

namespace c3to::siren {

namespace {

void put_box(ByteWriter& w, const Aabb& box) {
  for (int a = 0; a < 3; ++a) w.put(box.min[a]);
  for (int a = 0; a < 3; ++a) w.put(box.max[a]);
}

Aabb get_box(ByteReader& r, const char* item) {
  Aabb box;
  for (int a = 0; a < 3; ++a) box.min[a] = r.get<double>(item);
  for (int a = 0; a < 3; ++a) box.max[a] = r.get<double>(item);
  return box;
}

void check_finite(const ByteReader& r, const float* values, std::size_t n, const std::string& item) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(values[i])) throw Error(r.what() + ": corrupt: a non-finite value in " + item);
  }
}

}  // namespace

std::vector<std::uint8_t> network_payload(const SirenWeights& weights, const SnapshotContent& content) {
  ByteWriter w;
  w.put(weights.omega0_first);
  w.put(weights.omega0);
  w.put_bytes(weights.input_offset.data(), 3 * sizeof(float));
  w.put_bytes(weights.input_scale.data(), 3 * sizeof(float));
  w.put(static_cast<std::uint32_t>(weights.weights.size()));
  for (std::size_t k = 0; k < weights.weights.size(); ++k) {
    const Eigen::MatrixXf& m = weights.weights[k];
    w.put(static_cast<std::uint32_t>(m.rows()));
    w.put(static_cast<std::uint32_t>(m.cols()));
    w.put_bytes(m.data(), static_cast<std::size_t>(m.size()) * sizeof(float));
    w.put_bytes(weights.biases[k].data(), static_cast<std::size_t>(weights.biases[k].size()) * sizeof(float));
  }
  put_box(w, content.bounds);
  put_box(w, content.observed);
  w.put(static_cast<std::uint8_t>(content.observed_everywhere ? 1 : 0));
  return std::move(w.bytes());
}

NetworkChange read_network_payload(ByteReader& r) {
  NetworkChange c;
  SirenWeights& w = c.weights;
  w.omega0_first = r.get<float>("omega0_first");
  w.omega0 = r.get<float>("omega0");
  for (int a = 0; a < 3; ++a) w.input_offset[a] = r.get<float>("the input offset");
  for (int a = 0; a < 3; ++a) w.input_scale[a] = r.get<float>("the input scale");
  check_finite(r, &w.omega0_first, 1, "omega0_first");
  check_finite(r, &w.omega0, 1, "omega0");
  check_finite(r, w.input_offset.data(), 3, "the input offset");
  check_finite(r, w.input_scale.data(), 3, "the input scale");
  const auto layers = r.get<std::uint32_t>("the number of layers");
  if (layers < 2 || layers > 64) throw Error(r.what() + ": corrupt: " + std::to_string(layers) + " layers");
  for (std::uint32_t k = 0; k < layers; ++k) {
    const auto rows = r.get<std::uint32_t>("a layer's rows");
    const auto cols = r.get<std::uint32_t>("a layer's columns");
    const std::size_t n = static_cast<std::size_t>(rows) * cols;
    if (rows == 0 || cols == 0 || rows > 65536 || cols > 65536 || n * sizeof(float) > r.remaining()) {
      throw Error(r.what() + ": corrupt or truncated: layer " + std::to_string(k) + " of " + std::to_string(rows) + " x " +
                  std::to_string(cols) + ", " + std::to_string(r.remaining()) + " bytes left");
    }
    Eigen::MatrixXf m(rows, cols);
    std::memcpy(m.data(), r.take(n * sizeof(float), "a layer's weights"), n * sizeof(float));
    Eigen::VectorXf b(rows);
    std::memcpy(b.data(), r.take(rows * sizeof(float), "a layer's biases"), rows * sizeof(float));
    check_finite(r, m.data(), n, "layer " + std::to_string(k) + "'s weights");
    check_finite(r, b.data(), rows, "layer " + std::to_string(k) + "'s biases");
    w.weights.push_back(std::move(m));
    w.biases.push_back(std::move(b));
  }
  const std::string shapes = w.check_shapes();
  if (!shapes.empty()) throw Error(r.what() + ": corrupt: the layers form no SIREN: " + shapes);
  c.bounds = get_box(r, "the bounds");
  c.observed = get_box(r, "the observed box");
  const auto everywhere = r.get<std::uint8_t>("the observed-everywhere flag");
  if (everywhere > 1) throw Error(r.what() + ": corrupt: the observed-everywhere flag is " + std::to_string(everywhere));
  c.observed_everywhere = everywhere == 1;
  for (const Aabb* box : {&c.bounds, &c.observed}) {
    if (!box->min.allFinite() || !box->max.allFinite()) throw Error(r.what() + ": corrupt: a non-finite box");
  }
  r.expect_end();
  return c;
}

}  // namespace c3to::siren
