// siren_field's changes (FieldSource::export_changes / apply_changes): the whole network is the
// change; a network given another's weights reads what it reads.

#include "field_changes_checks.hpp"
#include "siren_support.hpp"

#include <gtest/gtest.h>

namespace {

using siren_test::make_field;
using siren_test::vec;

std::shared_ptr<c3to::FieldSource> network(std::int64_t seed) {
  return make_field("siren_field", {{"hidden_layers", std::int64_t(2)}, {"hidden_width", std::int64_t(32)},
                                    {"seed", seed}, {"bounds_min", vec(c3to::Vec3(-2, -2, 0))},
                                    {"bounds_max", vec(c3to::Vec3(2, 2, 2))}});
}

TEST(SirenChanges, ANetworkGivenAnothersWeightsReadsWhatItReads) {
  auto from = network(1), to = network(2);
  const c3to::Points probes = c3to::test::probe_grid(c3to::Vec3(-2.5, -2.5, -0.5), c3to::Vec3(2.5, 2.5, 2.5), 10, 10, 6);
  c3to::FieldSamples a, b;
  from->snapshot()->evaluate(probes, a, false);
  to->snapshot()->evaluate(probes, b, false);
  ASSERT_GT((a.distance - b.distance).cwiseAbs().maxCoeff(), 1e-3) << "two seeds, two networks";
  const c3to::FieldChanges full = from->export_changes(0);
  EXPECT_EQ(full.base, 0u);
  EXPECT_EQ(full.revision, from->snapshot()->revision());
  EXPECT_TRUE(from->export_changes(full.revision).bytes.empty());
  EXPECT_EQ(to->apply_changes(full.bytes.data(), full.bytes.size()), full.revision);
  c3to::test::expect_same_readings(*from->snapshot(), *to->snapshot(), probes, {1e-6, 0.0, 1e-6});
  // 4 bytes a parameter (3 -> 32 -> 32 -> 1: 1217) and a few hundred for the header and boxes.
  const std::size_t parameters = 3 * 32 + 32 + 32 * 32 + 32 + 32 + 1;
  EXPECT_GT(full.bytes.size(), 4 * parameters);
  EXPECT_LT(full.bytes.size(), 4 * parameters + 300);
}

TEST(SirenChanges, BadBytesAreRefused) {
  auto from = network(1), to = network(2);
  const c3to::FieldChanges full = from->export_changes(0);
  const c3to::FieldPtr before = to->snapshot();
  std::vector<std::uint8_t> corrupt = full.bytes;
  corrupt[corrupt.size() / 2] ^= 0x11;
  EXPECT_NE(c3to::test::error_of([&] { to->apply_changes(corrupt.data(), corrupt.size()); }).find("corrupted"),
            std::string::npos);
  EXPECT_NE(c3to::test::error_of([&] { to->apply_changes(full.bytes.data(), full.bytes.size() - 8); }).find("truncated"),
            std::string::npos);
  auto voxel = make_field("voxel_esdf_field", {});
  const c3to::FieldChanges foreign = voxel->export_changes(0);
  EXPECT_NE(c3to::test::error_of([&] { to->apply_changes(foreign.bytes.data(), foreign.bytes.size()); }).find("come from class"),
            std::string::npos);
  EXPECT_EQ(to->snapshot(), before);
}

}  // namespace
