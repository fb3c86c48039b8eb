#include "inside_distance.hpp"

#include <algorithm>
#include <limits>

namespace c3to::octomap_field {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

/// One 1-D pass in place over n values f[0], f[stride], ...: f(p) <- min_q (p - q)^2 + f(q).
/// `site`, `edge` and `line` are scratch buffers of at least n (+1) entries.
void envelope_pass(float* f, int n, std::size_t stride, std::vector<int>& site, std::vector<float>& edge,
                   std::vector<float>& line) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    const float fq = f[std::size_t(q) * stride];
    line[std::size_t(q)] = fq;
    if (fq == kInf) continue;  // not a site: never part of the lower envelope
    float s = -kInf;
    while (k >= 0) {
      const int v = site[std::size_t(k)];
      s = ((fq + float(q) * float(q)) - (line[std::size_t(v)] + float(v) * float(v))) / (2.0f * float(q - v));
      if (s > edge[std::size_t(k)]) break;
      --k;
    }
    ++k;
    site[std::size_t(k)] = q;
    edge[std::size_t(k)] = k == 0 ? -kInf : s;
  }
  if (k < 0) return;  // no site on this line: everything stays infinite
  edge[std::size_t(k) + 1] = kInf;
  int j = 0;
  for (int p = 0; p < n; ++p) {
    while (edge[std::size_t(j) + 1] < float(p)) ++j;
    const int v = site[std::size_t(j)];
    f[std::size_t(p) * stride] = float(p - v) * float(p - v) + line[std::size_t(v)];
  }
}

}  // namespace

std::vector<float> squared_distance_to_free(const std::vector<std::uint8_t>& blocked, const Eigen::Vector3i& size,
                                            float cap_squared) {
  const int nx = size.x(), ny = size.y(), nz = size.z();
  std::vector<float> d(blocked.size());
  for (std::size_t i = 0; i < blocked.size(); ++i) d[i] = blocked[i] ? kInf : 0.0f;
  const int longest = std::max({nx, ny, nz});
  std::vector<int> site(std::size_t(longest) + 1);
  std::vector<float> edge(std::size_t(longest) + 2), line(std::size_t(longest) + 1);
  const std::size_t sx = 1, sy = std::size_t(nx), sz = std::size_t(nx) * std::size_t(ny);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y) envelope_pass(&d[y * sy + z * sz], nx, sx, site, edge, line);
  for (int z = 0; z < nz; ++z)
    for (int x = 0; x < nx; ++x) envelope_pass(&d[x * sx + z * sz], ny, sy, site, edge, line);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) envelope_pass(&d[x * sx + y * sy], nz, sz, site, edge, line);
  for (float& v : d) v = std::min(v, cap_squared);
  return d;
}

}  // namespace c3to::octomap_field
