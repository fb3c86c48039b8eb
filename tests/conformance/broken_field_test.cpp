// The test of the test: fields that break the contract in one way each must fail the checks that
// cover it, while the exact field they are made from passes.

#include <c3to/testing/field_conformance.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace c3to;
namespace conf = c3to::testing;
using conf::standard_world;

enum class Flaw { kNone, kClampsAtZero, kNoOutsideStatus, kBatchDependent };

class FlawedField final : public DistanceField {
 public:
  FlawedField(Flaw flaw) : flaw_(flaw) {}
  Aabb bounds() const override { return standard_world().region; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "flawed field"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const Vec3 p = points.col(i);
      Vec3 g = Vec3::Zero();
      double d = p.allFinite() ? standard_world().truth.distance(p, &g) : 0.0;
      if (!p.allFinite()) g.setZero();
      if (flaw_ == Flaw::kClampsAtZero && d < 0.0) {
        d = 0.0;  // the unsigned-distance mistake: flat zero inside obstacles
        g.setZero();
      }
      if (flaw_ == Flaw::kBatchDependent && points.cols() > 1) d += 1e-3;
      out.distance[i] = d;
      if (with_gradients) out.gradient.col(i) = g;
      const bool inside = p.allFinite() && bounds().contains(p);
      out.status[std::size_t(i)] = inside || flaw_ == Flaw::kNoOutsideStatus ? PointStatus::kObserved : PointStatus::kOutside;
    }
  }

 private:
  Flaw flaw_;
};

class FlawedSource final : public FieldSource {
 public:
  explicit FlawedSource(Flaw flaw) : field_(std::make_shared<FlawedField>(flaw)) {}
  FieldPtr snapshot() const override { return field_; }

 private:
  FieldPtr field_;
};

conf::ConformanceSuite suite_for(Flaw flaw) {
  conf::FieldContract c;
  c.exact_outside = true;
  return conf::ConformanceSuite([flaw](const conf::FieldRequest&) { return std::make_shared<FlawedSource>(flaw); }, c);
}

bool has(const conf::Violations& v, const std::string& check) {
  return std::any_of(v.begin(), v.end(), [&](const conf::Violation& x) { return x.check == check; });
}

TEST(FieldConformanceChecks, TheExactFieldPasses) {
  const conf::Violations v = suite_for(Flaw::kNone).all();
  EXPECT_TRUE(v.empty()) << conf::format(v);
}

TEST(FieldConformanceChecks, AFieldThatClampsAtZeroFails) {
  const conf::Violations v = suite_for(Flaw::kClampsAtZero).geometry();
  EXPECT_TRUE(has(v, "sign")) << conf::format(v);
  EXPECT_TRUE(has(v, "zero_crossing")) << conf::format(v);
  EXPECT_TRUE(has(v, "accuracy")) << conf::format(v);
  EXPECT_NE(conf::format(v).find("inside a solid must read < 0"), std::string::npos) << conf::format(v);
}

TEST(FieldConformanceChecks, AFieldThatCallsEverythingObservedFails) {
  const conf::Violations v = suite_for(Flaw::kNoOutsideStatus).status();
  EXPECT_TRUE(has(v, "status")) << conf::format(v);
  EXPECT_NE(conf::format(v).find("expected outside"), std::string::npos) << conf::format(v);
}

TEST(FieldConformanceChecks, AFieldWhoseBatchesDifferFromSinglePointsFails) {
  EXPECT_TRUE(has(suite_for(Flaw::kBatchDependent).batch(), "batch"));
}

TEST(FieldConformanceChecks, AFactoryThatThrowsIsAViolationNotACrash) {
  conf::ConformanceSuite suite([](const conf::FieldRequest&) -> std::shared_ptr<FieldSource> { throw Error("no map"); },
                                  conf::FieldContract{});
  const conf::Violations v = suite.all();
  EXPECT_TRUE(has(v, "build"));
  EXPECT_NE(conf::format(v).find("no map"), std::string::npos);
}

}  // namespace
