#include "model_inspector.hpp"

#include <c3to/file_inspector.hpp>

#include "torch_model.hpp"

#include <cstdio>

namespace c3to::siren {
namespace {

std::string number(double value, const char* unit = "") {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g%s", value, unit);
  return text;
}

std::string vec_text(const Eigen::Vector3f& v) {
  return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
}

class ModelInspector final : public FileInspector {
 public:
  static void declare(ParamSchema&) {}
  explicit ModelInspector(const Params&) {}

  std::vector<std::string> extensions() const override { return {".pt"}; }

  FileInfo inspect(const std::string& path) const override {
    const TorchModel model = TorchModel::load(path);
    FileInfo info;
    const std::optional<Aabb> bounds = model.stored_bounds();
    if (bounds) info.bounds = *bounds;
    const std::optional<SirenWeights> w = model.as_siren();
    if (!w) {
      info.format = "TorchScript model (not a recognised SIREN MLP: siren_field evaluates it through libtorch "
                    "and cannot train it)";
      info.facts = {{"bounds", bounds ? "stored (bounds_min / bounds_max)" : "none stored"}};
      return info;
    }
    std::string layers = "3";
    for (const auto& weight : w->weights) layers += " -> " + std::to_string(weight.rows());
    info.format = "SIREN MLP (TorchScript, trainable by siren_field)";
    info.facts = {{"architecture", std::to_string(w->hidden_layers()) + " sine layers of width " +
                                       std::to_string(w->width()) + " (" + layers + ")"},
                  {"omega0", number(w->omega0_first) + " first layer, " + number(w->omega0) + " others"},
                  {"parameters", std::to_string(w->parameter_count()) + " (" +
                                     number(w->parameter_count() * sizeof(float) / 1024.0, " KiB") + " as float32)"},
                  {"input offset", vec_text(w->input_offset)},
                  {"input scale", vec_text(w->input_scale)},
                  {"bounds", bounds ? "stored (bounds_min / bounds_max)" : "none stored"}};
    return info;
  }
};

}  // namespace

ClassInfo model_inspector_class() {
  return make_class<FileInspector, ModelInspector>(
      "siren_model_file", "Reads TorchScript models (.pt) for `c3to info`: SIREN architecture, parameters, bounds");
}

}  // namespace c3to::siren
