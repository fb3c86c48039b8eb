// The inside half of octomap_field's signed distance against brute force: the separable
// transform must give the exact squared distance to the nearest free cell.

#include "inside_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace c3to::octomap_field {
namespace {

TEST(InsideDistance, EqualsBruteForceOnARandomGrid) {
  const Eigen::Vector3i n(17, 13, 11);
  std::vector<std::uint8_t> blocked(std::size_t(n.prod()));
  std::mt19937 rng(5);
  for (auto& b : blocked) b = std::uniform_real_distribution<double>(0, 1)(rng) < 0.93 ? 1 : 0;  // few free cells
  const float cap = 40.0f;
  const std::vector<float> d = squared_distance_to_free(blocked, n, cap);
  auto index = [&](int x, int y, int z) { return std::size_t(x + n.x() * (y + n.y() * z)); };
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        float best = cap;
        for (int c = 0; c < n.z(); ++c)
          for (int b = 0; b < n.y(); ++b)
            for (int a = 0; a < n.x(); ++a)
              if (!blocked[index(a, b, c)]) best = std::min(best, float((a - x) * (a - x) + (b - y) * (b - y) + (c - z) * (c - z)));
        ASSERT_EQ(d[index(x, y, z)], best) << x << " " << y << " " << z;
      }
}

TEST(InsideDistance, NoFreeCellReadsTheCap) {
  const Eigen::Vector3i n(4, 3, 2);
  const std::vector<float> d = squared_distance_to_free(std::vector<std::uint8_t>(24, 1), n, 9.0f);
  for (float v : d) EXPECT_EQ(v, 9.0f);
}

}  // namespace
}  // namespace c3to::octomap_field
