// TorchScript files: models scripted by Python's torch, and files that are not what siren_field
// expects.

#include "siren_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace {

using siren_test::make_field;
using siren_test::relative_error;

// Runs the Python script once per test binary; the models land in a temporary folder.
const std::string& python_models() {
  static const std::string dir = [] {
    const std::string out = testing::TempDir() + "siren_python_models";
    const std::string command = "/usr/bin/python3 " C3TO_SOURCE_DIR "/scripts/make_torch_test_models.py " + out;
    if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
    return out;
  }();
  return dir;
}

struct Reference {
  c3to::Points points;
  Eigen::VectorXd values;
  Eigen::Matrix3Xd gradients;
};

Reference read_reference(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> row(7);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    for (double& v : row) s >> v;
    rows.push_back(row);
  }
  Reference r;
  const auto n = static_cast<Eigen::Index>(rows.size());
  r.points.resize(3, n);
  r.values.resize(n);
  r.gradients.resize(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& v = rows[static_cast<std::size_t>(i)];
    r.points.col(i) << v[0], v[1], v[2];
    r.values[i] = v[3];
    r.gradients.col(i) << v[4], v[5], v[6];
  }
  return r;
}

const std::map<std::string, c3to::ParamValue> kGenericBounds = {{"bounds_min", std::vector<double>{-4, -3, -1}},
                                                                 {"bounds_max", std::vector<double>{6, 5, 3}}};

void expect_matches_python(const std::string& model, const std::string& evaluator, const std::string& values_file,
                           std::map<std::string, c3to::ParamValue> params = {}) {
  params["model"] = python_models() + "/" + model;
  params["evaluator"] = evaluator;
  const auto field = make_field("siren_field", params);
  const Reference ref = read_reference(python_models() + "/" + values_file);
  ASSERT_GT(ref.points.cols(), 100);
  c3to::FieldSamples s;
  field->snapshot()->evaluate(ref.points, s, true);
  EXPECT_LT(relative_error(s.distance, ref.values), 1e-4) << model << " " << evaluator;
  EXPECT_LT(relative_error(s.gradient, ref.gradients), 1e-4) << model << " " << evaluator;
}

TEST(SirenModelFile, PythonScriptedSirenIsRecognisedAndMatchesPython) {
  const auto field = make_field("siren_field", {{"model", python_models() + "/siren.pt"}});
  EXPECT_NE(field->snapshot()->describe().find("fused"), std::string::npos) << field->snapshot()->describe();
  EXPECT_NE(field->map_updater(), nullptr);  // a recognised SIREN can be trained further
  expect_matches_python("siren.pt", "fused", "siren_values.txt");
  expect_matches_python("siren.pt", "autograd", "siren_values.txt");
}

TEST(SirenModelFile, PythonScriptedGenericNetworkUsesAutogradAndMatchesPython) {
  auto params = kGenericBounds;
  params["model"] = python_models() + "/generic.pt";
  const auto field = make_field("siren_field", params);
  EXPECT_NE(field->snapshot()->describe().find("batched autograd"), std::string::npos) << field->snapshot()->describe();
  EXPECT_EQ(field->map_updater(), nullptr);
  expect_matches_python("generic.pt", "autograd", "generic_values.txt", kGenericBounds);
  expect_matches_python("generic.pt", "autograd_pointwise", "generic_values.txt", kGenericBounds);
}

void expect_error(const std::map<std::string, c3to::ParamValue>& params, const std::vector<std::string>& fragments) {
  try {
    make_field("siren_field", params);
    FAIL() << "no error";
  } catch (const c3to::Error& e) {
    const std::string what = e.what();
    for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << f << "' not in: " << what;
  }
}

TEST(SirenModelFile, GenericModelWithoutBoundsOrForcedFusedIsAnError) {
  const std::string generic = python_models() + "/generic.pt";
  expect_error({{"model", generic}}, {generic, "bounds_min"});
  expect_error({{"model", generic}, {"evaluator", "fused"}, {"bounds_min", std::vector<double>{0, 0, 0}},
                {"bounds_max", std::vector<double>{1, 1, 1}}},
               {generic, "not a recognised SIREN", "evaluator: autograd"});
}

TEST(SirenModelFile, WrongShapesNameTheFileAndTheExpectation) {
  const std::string wrong_output = python_models() + "/wrong_output.pt";
  expect_error({{"model", wrong_output}}, {wrong_output, "[4, 2]", "expected [4] or [4, 1]"});
  const std::string wrong_input = python_models() + "/wrong_input.pt";
  expect_error({{"model", wrong_input}}, {wrong_input, "forward failed", "[N,3]"});
}

TEST(SirenModelFile, CorruptMissingAndTruncatedFiles) {
  const std::string garbage = testing::TempDir() + "siren_garbage.pt";
  std::ofstream(garbage) << "this is not a zip archive";
  expect_error({{"model", garbage}}, {garbage, "not a readable TorchScript archive"});

  const std::string missing = testing::TempDir() + "siren_missing.pt";
  expect_error({{"model", missing}}, {missing, "cannot open"});

  std::ifstream in(python_models() + "/siren.pt", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = testing::TempDir() + "siren_truncated.pt";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expect_error({{"model", truncated}}, {truncated, "not a readable TorchScript archive"});
}

// A new network without bounds has none until its first round (every query outside); once its
// box has grown, the file it saves keeps that box and the same network.
TEST(SirenModelFile, ANetworkWithoutBoundsSavesTheBoxItGrewTo) {
  const std::map<std::string, c3to::ParamValue> small = {{"hidden_layers", std::int64_t{1}}, {"hidden_width", std::int64_t{16}},
                                                         {"rays", std::int64_t{50}}, {"epochs_initial", std::int64_t{2}},
                                                         {"epochs", std::int64_t{2}}, {"bounds_margin", 0.5}};
  auto field = make_field("siren_field", small);
  EXPECT_TRUE(field->snapshot()->bounds().empty());
  c3to::PointCloud cloud;
  for (int i = 0; i < 30; ++i) cloud.points.emplace_back(1.0 + 0.1 * i, -1.0, 0.2 * (i % 5));
  c3to::Pose pose;
  field->map_updater()->integrate(cloud, pose);
  pose.position = c3to::Vec3(8.0, 3.0, 1.0);  // a second scan from beyond the first box
  cloud.points.emplace_back(9.5, 4.0, 2.0);
  field->map_updater()->integrate(cloud, pose);
  field->map_updater()->wait_until_current();
  const c3to::Aabb box = field->snapshot()->bounds();
  EXPECT_TRUE(box.min.isApprox(c3to::Vec3(-0.5, -1.5, -0.5), 1e-9)) << box.min.transpose();
  EXPECT_TRUE(box.max.isApprox(c3to::Vec3(10.0, 4.5, 2.5), 1e-9)) << box.max.transpose();
  const std::string file = testing::TempDir() + "siren_grown_box.pt";
  field->save(file);
  const auto loaded = make_field("siren_field", {{"model", file}});
  EXPECT_EQ(loaded->snapshot()->bounds().min, box.min);
  EXPECT_EQ(loaded->snapshot()->bounds().max, box.max);
  const c3to::Points probe = (c3to::Points(3, 3) << 0.0, 5.0, 9.0, 0.0, 2.0, 4.0, 1.0, 1.0, 2.0).finished();
  c3to::FieldSamples a, b;
  field->snapshot()->evaluate(probe, a, true);
  loaded->snapshot()->evaluate(probe, b, true);
  EXPECT_LT((a.distance - b.distance).cwiseAbs().maxCoeff(), 1e-6);
  std::remove(file.c_str());
}

TEST(SirenModelFile, ABoundsMarginOfZeroIsAnError) {
  try {
    make_field("siren_field", {{"bounds_margin", 0.0}});
    FAIL() << "no error";
  } catch (const c3to::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bounds_margin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(">= 0.01"), std::string::npos) << e.what();
  }
}

}  // namespace
