#include "esdf_updater.hpp"

#include <algorithm>
#include <cmath>

namespace c3to::voxel {

namespace {

struct Offset26 {
  int d[26][3];
  Offset26() {
    int k = 0;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x || y || z) {
            d[k][0] = x;
            d[k][1] = y;
            d[k][2] = z;
            ++k;
          }
  }
};
const Offset26 kOffsets;

}  // namespace

EsdfUpdater::EsdfUpdater(const Config& config, VoxelGrid& grid)
    : config_(config), grid_(grid), bucket_width_(static_cast<float>(0.5 * config.voxel_size)) {
  buckets_.resize(static_cast<std::size_t>(config.esdf_max_distance / bucket_width_) + 4);
}

Vec3 EsdfUpdater::site_point(const EsdfVoxel& e) const {
  const double v = grid_.voxel_size();
  return Vec3((e.site[0] + 0.5 + e.offset[0] / kOffsetScale) * v, (e.site[1] + 0.5 + e.offset[1] / kOffsetScale) * v,
              (e.site[2] + 0.5 + e.offset[2] / kOffsetScale) * v);
}

bool EsdfUpdater::evaluate_site(Block* b, int i, Eigen::Vector3f* offset) const {
  const TsdfVoxel& c = b->tsdf[i];
  if (c.weight <= 0.0f) return false;
  const float f = c.distance;
  const bool inside = f <= 0.0f;
  float fn[3][2];
  bool has[3][2];
  bool any_crossing = false;
  for (int a = 0; a < 3; ++a) {
    for (int s = 0; s < 2; ++s) {
      const int sign = s == 0 ? -1 : 1;
      int j = 0;
      Block* n = grid_.neighbour(b, i, a == 0 ? sign : 0, a == 1 ? sign : 0, a == 2 ? sign : 0, &j);
      has[a][s] = n && n->tsdf[j].weight > 0.0f;
      fn[a][s] = has[a][s] ? n->tsdf[j].distance : 0.0f;
      if (has[a][s] && ((fn[a][s] <= 0.0f) != inside)) any_crossing = true;
    }
  }
  if (!any_crossing) return false;
  const float v = static_cast<float>(grid_.voxel_size());
  Eigen::Vector3f g;
  for (int a = 0; a < 3; ++a) {
    if (has[a][0] && has[a][1]) {
      g[a] = 0.5f * (fn[a][1] - fn[a][0]);
    } else if (has[a][1]) {
      g[a] = fn[a][1] - f;
    } else if (has[a][0]) {
      g[a] = f - fn[a][0];
    } else {
      g[a] = 0.0f;
    }
  }
  // Distance to the surface along the normal from each axis crossing: the crossing's fraction
  // of the edge times |n_a|, averaged with weights n_a^2 (crossings along the normal count most).
  const float gn = g.norm();
  Eigen::Vector3f n = gn > 1e-6f ? Eigen::Vector3f(g / gn) : Eigen::Vector3f::Zero();
  float sum = 0.0f, sum_w = 0.0f, best_frac = 2.0f;
  int best_axis = 0, best_sign = 1;
  for (int a = 0; a < 3; ++a) {
    for (int s = 0; s < 2; ++s) {
      if (!has[a][s] || ((fn[a][s] <= 0.0f) == inside)) continue;
      const float denom = f - fn[a][s];
      const float frac = std::abs(denom) > 1e-12f ? std::clamp(f / denom, 0.0f, 1.0f) : 0.5f;
      const float w = n[a] * n[a];
      sum += w * frac * v * std::abs(n[a]);
      sum_w += w;
      if (frac < best_frac) {
        best_frac = frac;
        best_axis = a;
        best_sign = s == 0 ? -1 : 1;
      }
    }
  }
  float d;
  if (sum_w > 1e-3f) {
    d = sum / sum_w;
  } else {
    // The gradient is (numerically) parallel to every crossing edge's face: use the nearest
    // crossing along its own axis.
    d = best_frac * v;
    n = Eigen::Vector3f::Zero();
    n[best_axis] = inside ? static_cast<float>(best_sign) : -static_cast<float>(best_sign);
  }
  // n points towards increasing TSDF (outwards): inside voxels move out onto the surface.
  Eigen::Vector3f o = inside ? Eigen::Vector3f(d * n) : Eigen::Vector3f(-d * n);
  *offset = o.cwiseMax(-v).cwiseMin(v);
  return true;
}

void EsdfUpdater::push(Block* b, int i, float d) {
  std::size_t k = static_cast<std::size_t>(d / bucket_width_);
  k = std::max(k, lowest_bucket_);
  if (k >= buckets_.size()) k = buckets_.size() - 1;
  buckets_[k].push_back(Item{b, i, d});
}

void EsdfUpdater::assign_own(Block* b, int i, const std::int8_t q[3], bool was_site) {
  EsdfVoxel& e = b->esdf[i];
  for (int a = 0; a < 3; ++a) e.own[a] = q[a];
  if (was_site) clear_seeds_.emplace_back(b, i);
  insert_seeds_.emplace_back(b, i);
}

void EsdfUpdater::set_site(Block* b, int i, const Vec3& point) {
  const Index3 v = grid_.voxel_coords(*b, i);
  const Vec3 off = (point - grid_.centre(v)) / grid_.voxel_size();
  std::int8_t q[3];
  for (int a = 0; a < 3; ++a) q[a] = static_cast<std::int8_t>(std::lround(std::clamp(off[a], -1.0, 1.0) * kOffsetScale));
  const bool was = b->esdf[i].is_site();
  assign_own(b, i, q, was);
}

void EsdfUpdater::clear_site(Block* b, int i) {
  if (!b->esdf[i].is_site()) return;
  b->esdf[i].own[0] = kNotSite;
  clear_seeds_.emplace_back(b, i);
}

bool EsdfUpdater::reference_valid(const EsdfVoxel& e) {
  const Index3 site(e.site[0], e.site[1], e.site[2]);
  const Index3 key = grid_.block_of(site);
  if (!site_cache_ || site_cache_->key != key) site_cache_ = grid_.find(key);
  if (!site_cache_) return false;
  const EsdfVoxel& s = site_cache_->esdf[grid_.local_index(site)];
  return s.is_site() && s.own[0] == e.offset[0] && s.own[1] == e.offset[1] && s.own[2] == e.offset[2];
}

void EsdfUpdater::clear_wave() {
  std::vector<std::pair<Block*, int>> wave;
  wave.swap(clear_seeds_);
  // Voxels whose site is gone are cleared and expanded; valid voxels met on the way are the
  // boundary the insert wave restarts from.
  for (std::size_t w = 0; w < wave.size(); ++w) {
    Block* b = wave[w].first;
    const int i = wave[w].second;
    for (int k = -1; k < 26; ++k) {
      int j = i;
      Block* n = b;
      if (k >= 0) n = grid_.neighbour(b, i, kOffsets.d[k][0], kOffsets.d[k][1], kOffsets.d[k][2], &j);
      if (!n) continue;
      EsdfVoxel& e = n->esdf[j];
      if (e.distance == kUnreached) continue;
      if (reference_valid(e)) {
        push(n, j, e.distance);
      } else {
        e.distance = kUnreached;
        n->dirty = true;
        ++stats_.voxels_cleared;
        wave.emplace_back(n, j);
      }
    }
  }
}

void EsdfUpdater::insert_wave() {
  for (const auto& s : insert_seeds_) {
    Block* b = s.first;
    EsdfVoxel& e = b->esdf[s.second];
    if (!e.is_site()) continue;
    const Index3 v = grid_.voxel_coords(*b, s.second);
    const Vec3 p = grid_.centre(v) + Vec3(e.own[0], e.own[1], e.own[2]) * (grid_.voxel_size() / kOffsetScale);
    const float d = static_cast<float>((p - grid_.centre(v)).norm());
    if (d < e.distance || !reference_valid(e)) {
      e.distance = d;
      for (int a = 0; a < 3; ++a) {
        e.site[a] = static_cast<std::int16_t>(v[a]);
        e.offset[a] = e.own[a];
      }
      b->dirty = true;
    }
    push(b, s.second, e.distance);
  }
  insert_seeds_.clear();

  const float max_d = static_cast<float>(config_.esdf_max_distance);
  const float vs = static_cast<float>(grid_.voxel_size());
  for (lowest_bucket_ = 0; lowest_bucket_ < buckets_.size(); ++lowest_bucket_) {
    std::vector<Item>& bucket = buckets_[lowest_bucket_];
    // Items pushed into the current bucket while it is processed are appended; index, not iterate.
    for (std::size_t q = 0; q < bucket.size(); ++q) {
      const Item item = bucket[q];
      const EsdfVoxel& e = item.block->esdf[item.index];
      if (item.distance > e.distance) continue;  // superseded
      const Vec3 ps = site_point(e);
      const Eigen::Vector3f p = ps.cast<float>();
      const Index3 v = grid_.voxel_coords(*item.block, item.index);
      const Eigen::Vector3f c = ((v.cast<float>().array() + 0.5f) * vs).matrix();
      for (int k = 0; k < 26; ++k) {
        int j = 0;
        Block* n = grid_.neighbour(item.block, item.index, kOffsets.d[k][0], kOffsets.d[k][1], kOffsets.d[k][2], &j);
        if (!n) continue;
        const Eigen::Vector3f cn = c + vs * Eigen::Vector3f(kOffsets.d[k][0], kOffsets.d[k][1], kOffsets.d[k][2]);
        const float d = (cn - p).norm();
        EsdfVoxel& ne = n->esdf[j];
        if (d < ne.distance - 1e-6f && d <= max_d) {
          ne.distance = d;
          for (int a = 0; a < 3; ++a) {
            ne.site[a] = e.site[a];
            ne.offset[a] = e.offset[a];
          }
          n->dirty = true;
          ++stats_.voxels_updated;
          push(n, j, d);
        }
      }
    }
    bucket.clear();
  }
  lowest_bucket_ = 0;
}

EsdfStats EsdfUpdater::propagate() {
  clear_wave();
  insert_wave();
  EsdfStats s = stats_;
  stats_ = EsdfStats{};
  return s;
}

EsdfStats EsdfUpdater::update(const std::vector<Block*>& touched, const std::vector<Block*>& created) {
  ++pass_;
  const float trunc_skip = static_cast<float>(0.999 * config_.truncation());
  const float threshold_q = static_cast<float>(config_.site_update_voxels * kOffsetScale);
  auto evaluate_block = [&](Block* b) {
    for (int i = 0; i < grid_.voxels_per_block(); ++i) {
      EsdfVoxel& e = b->esdf[i];
      const bool was = e.is_site();
      const TsdfVoxel& t = b->tsdf[i];
      if (!was && (t.weight <= 0.0f || t.distance >= trunc_skip)) continue;
      Eigen::Vector3f off;
      if (!evaluate_site(b, i, &off)) {
        if (was) {
          e.own[0] = kNotSite;
          clear_seeds_.emplace_back(b, i);
          b->map_changed = true;
          ++stats_.sites_removed;
        }
        continue;
      }
      std::int8_t q[3];
      for (int a = 0; a < 3; ++a) q[a] = static_cast<std::int8_t>(std::lround(off[a] / grid_.voxel_size() * kOffsetScale));
      if (was) {
        const Eigen::Vector3f moved(q[0] - e.own[0], q[1] - e.own[1], q[2] - e.own[2]);
        if (moved.norm() <= threshold_q) continue;
        ++stats_.sites_moved;
      } else {
        ++stats_.sites_added;
      }
      assign_own(b, i, q, was);
      b->map_changed = true;
    }
  };
  for (Block* b : touched) {
    for (Block* n : b->neighbours) {
      if (n && n->stamp != pass_) {
        n->stamp = pass_;
        evaluate_block(n);
      }
    }
  }
  seed_created(created);
  return propagate();
}

void EsdfUpdater::seed_created(const std::vector<Block*>& created) {
  // New blocks start unreached: seed them from every reached voxel of their older neighbours.
  ++pass_;
  for (Block* b : created) b->stamp = pass_;
  for (Block* b : created) {
    for (Block* n : b->neighbours) {
      if (!n || n->stamp == pass_) continue;
      n->stamp = pass_;
      for (int i = 0; i < grid_.voxels_per_block(); ++i) {
        if (n->esdf[i].distance != kUnreached) push(n, i, n->esdf[i].distance);
      }
    }
  }
}

void EsdfUpdater::set_own(Block* b, int i, const std::int8_t own[3]) {
  const EsdfVoxel& e = b->esdf[i];
  if (own[0] == kNotSite) {
    clear_site(b, i);
    return;
  }
  if (e.is_site() && e.own[0] == own[0] && e.own[1] == own[1] && e.own[2] == own[2]) return;
  assign_own(b, i, own, e.is_site());
}

EsdfStats EsdfUpdater::update_mirrored(const std::vector<Block*>& created) {
  seed_created(created);
  return propagate();
}

EsdfStats EsdfUpdater::rebuild() {
  std::vector<Block*> all;
  grid_.for_each_block([&](Block* b) {
    for (EsdfVoxel& e : b->esdf) e = EsdfVoxel{};
    b->dirty = true;
    all.push_back(b);
  });
  return update(all, {});
}

}  // namespace c3to::voxel
