#include "tsdf_integrator.hpp"

#include "snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c3to::voxel {

namespace {

/// Amanatides-Woo traversal of a ray from `start` (in voxel `vox`, voxels of size `v`) along the
/// unit `dir`: the voxel step per axis, the ray parameter of the next voxel face on each axis and
/// the parameter between two faces.
struct VoxelWalk {
  int step[3];
  double s_max[3], s_delta[3];
  VoxelWalk(const Vec3& start, const Vec3& dir, const Index3& vox, double v) {
    for (int a = 0; a < 3; ++a) {
      if (dir[a] > 0) {
        step[a] = 1;
        s_max[a] = ((vox[a] + 1) * v - start[a]) / dir[a];
        s_delta[a] = v / dir[a];
      } else if (dir[a] < 0) {
        step[a] = -1;
        s_max[a] = (vox[a] * v - start[a]) / dir[a];
        s_delta[a] = -v / dir[a];
      } else {
        step[a] = 0;
        s_max[a] = s_delta[a] = std::numeric_limits<double>::infinity();
      }
    }
  }
  /// Steps `vox` into the next voxel along the ray; false when that lies beyond `length`.
  bool advance(Index3& vox, double length) {
    const int axis = s_max[0] < s_max[1] ? (s_max[0] < s_max[2] ? 0 : 2) : (s_max[1] < s_max[2] ? 1 : 2);
    if (s_max[axis] > length) return false;
    vox[axis] += step[axis];
    s_max[axis] += s_delta[axis];
    return true;
  }
};

}  // namespace

std::size_t bytes_per_block(int block_size) {
  const std::size_t n = static_cast<std::size_t>(block_size) * block_size * block_size;
  // Voxels, the block record, its published copy, a frame accumulator, a hash node.
  return sizeof(Block) + n * (sizeof(TsdfVoxel) + sizeof(EsdfVoxel)) + sizeof(SnapshotBlock) +
         n * (sizeof(float) + sizeof(std::uint8_t)) + n * kAccumulatorBytes + 64;
}

TsdfIntegrator::TsdfIntegrator(const Config& config, VoxelGrid& grid)
    : config_(config),
      grid_(grid),
      max_blocks_(config.max_memory_mb * 1024 * 1024 / bytes_per_block(config.block_size)),
      cos_max_incidence_(std::cos(config.max_incidence_deg * M_PI / 180.0)),
      free_clip_sq_(std::pow(config.free_ray_radius_voxels * config.voxel_size, 2)),
      normals_(config.voxel_size) {
  const double limit = (kMaxVoxelCoord - 2 * config.block_size) * config.voxel_size;
  clip_box_ = Aabb{Vec3::Constant(-limit), Vec3::Constant(limit)};
  if (const Aabb bounds = config.bounds(); !bounds.empty()) {
    clip_box_.min = clip_box_.min.cwiseMax(bounds.min);
    clip_box_.max = clip_box_.max.cwiseMin(bounds.max);
  }
}

void TsdfIntegrator::integrate(const PointCloud& cloud, const PointCloud& free_ray_ends, const Vec3& origin,
                               TsdfFrameResult& result) {
  const std::vector<Vec3>& points = cloud.points;
  std::vector<char> use(points.size(), 0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec3& p = points[k];
    if (!p.allFinite()) {
      ++result.points_non_finite;
      continue;
    }
    const double range = (p - origin).norm();
    if (range < config_.min_range || range <= 0.0) {
      ++result.points_too_close;
      continue;
    }
    if (range > config_.max_range) {
      ++result.points_too_far;
      continue;
    }
    use[k] = 1;
  }
  if (config_.non_projective) normals_.build(points, use);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!use[k]) continue;
    const Vec3 ray = points[k] - origin;
    const double range = ray.norm();
    Eigen::Vector3f n;
    const bool has_normal = config_.non_projective && normals_.normal_at(points[k], &n);
    if (cast(origin, ray / range, range, has_normal ? &n : nullptr, result)) ++result.points_used;
  }
  // After the returns, so that the voxels in their bands are known (kReturnBand).
  for (const Vec3& end : free_ray_ends.points) {
    const Vec3 ray = end - origin;
    const double length = ray.norm();
    if (!end.allFinite() || !(length > 0.0)) {
      ++result.free_rays_ignored;
      continue;
    }
    if (cast_free(origin, ray / length, std::min(length, config_.max_range), result)) {
      ++result.free_rays_used;
    } else {
      ++result.free_rays_ignored;
    }
  }
  merge(result);
}

bool TsdfIntegrator::clip(const Vec3& origin, const Vec3& dir, double* t0, double* t1) const {
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12) {
      if (origin[a] < clip_box_.min[a] || origin[a] > clip_box_.max[a]) return false;
      continue;
    }
    double ta = (clip_box_.min[a] - origin[a]) / dir[a];
    double tb = (clip_box_.max[a] - origin[a]) / dir[a];
    if (ta > tb) std::swap(ta, tb);
    *t0 = std::max(*t0, ta);
    *t1 = std::min(*t1, tb);
  }
  return *t0 < *t1;
}

bool TsdfIntegrator::cast_free(const Vec3& origin, const Vec3& dir, double range, TsdfFrameResult& result) {
  double t0 = 0.0, t1 = range;
  if (!clip(origin, dir, &t0, &t1)) return false;
  const double v = grid_.voxel_size();
  const float plateau = 0.99f * static_cast<float>(config_.truncation());
  // Amanatides-Woo from the sensor end outwards.
  const Vec3 start = origin + (t0 + 1e-9) * dir;
  Index3 vox = grid_.voxel_of(start);
  VoxelWalk walk(start, dir, vox, v);
  const double length = t1 - t0;
  Index3 block_key = grid_.block_of(vox);
  Block* block = block_for(nullptr, block_key, result);
  while (true) {
    if (!block) return false;  // the memory cap
    const int i = grid_.local_index(vox);
    const Vec3 c = (vox.cast<double>().array() + 0.5).matrix() * v;
    const double along = (c - origin).dot(dir);
    // Only voxels the ray passes near the centre of, and not beyond its end.
    if (along <= range && ((c - origin) - along * dir).squaredNorm() <= free_clip_sq_) {
      const TsdfVoxel& stored = block->tsdf[i];
      Accumulator& acc = accumulator(block, i);
      // Inside what the map or this scan's returns hold as an obstacle the ray stops: it says
      // nothing of the obstacle's unseen interior (a dark surface, or one that left: the returns
      // that pass through it clear it).
      if ((stored.weight > 0.0f && stored.distance < 0.0f) || (acc.normal_state & kReturnInside)) break;
      const bool stored_surface = stored.weight > 0.0f && stored.distance < plateau;
      if (!stored_surface && !(acc.normal_state & kReturnBand)) {
        acc.sum_wd += static_cast<float>(config_.truncation());
        acc.sum_w += 1.0f;
      }
    }
    if (!walk.advance(vox, length)) break;
    const Index3 key = grid_.block_of(vox);
    if (key != block_key) {
      block = block_for(block, key, result);
      block_key = key;
    }
  }
  return true;
}

Block* TsdfIntegrator::block_for(Block* current, const Index3& key, TsdfFrameResult& result) {
  if (current) {
    const Index3 d = key - current->key;
    if (d.cwiseAbs().maxCoeff() <= 1) {
      Block* n = current->neighbours[(d.x() + 1) * 9 + (d.y() + 1) * 3 + (d.z() + 1)];
      if (n) return n;
    }
  }
  Block* b = grid_.find(key);
  if (b) return b;
  if (grid_.num_blocks() >= max_blocks_) return nullptr;
  b = grid_.get_or_create(key);
  result.created.push_back(b);
  return b;
}

TsdfIntegrator::Accumulator& TsdfIntegrator::accumulator(Block* b, int i) {
  if (b->scratch < 0) {
    b->scratch = static_cast<int>(scratch_blocks_.size());
    if (scratch_.size() <= scratch_blocks_.size()) scratch_.emplace_back(grid_.voxels_per_block());
    scratch_blocks_.push_back(b);
  }
  return scratch_[b->scratch][i];
}

bool TsdfIntegrator::normal(Block* b, int i, Eigen::Vector3f* n) const {
  const TsdfVoxel& c = b->tsdf[i];
  // A voxel on the truncated plateau has no gradient worth reading.
  if (c.weight <= 0.0f || std::abs(c.distance) >= 0.999f * static_cast<float>(config_.truncation())) return false;
  Eigen::Vector3f g;
  for (int a = 0; a < 3; ++a) {
    int jp = 0, jm = 0;
    const int dp[3] = {a == 0, a == 1, a == 2};
    Block* bp = grid_.neighbour(b, i, dp[0], dp[1], dp[2], &jp);
    Block* bm = grid_.neighbour(b, i, -dp[0], -dp[1], -dp[2], &jm);
    const bool hp = bp && bp->tsdf[jp].weight > 0.0f;
    const bool hm = bm && bm->tsdf[jm].weight > 0.0f;
    if (hp && hm) {
      g[a] = 0.5f * (bp->tsdf[jp].distance - bm->tsdf[jm].distance);
    } else if (hp) {
      g[a] = bp->tsdf[jp].distance - c.distance;
    } else if (hm) {
      g[a] = c.distance - bm->tsdf[jm].distance;
    } else {
      return false;
    }
  }
  const float norm = g.norm();
  // A gradient much flatter than 1 (per voxel, in voxel units) is a truncated plateau.
  if (norm < 0.1f * static_cast<float>(grid_.voxel_size())) return false;
  *n = g / norm;
  return true;
}

bool TsdfIntegrator::map_normal_cos(Block* b, int i, Accumulator& acc, const Vec3& dir, double* cos_theta) const {
  if ((acc.normal_state & kNormalMask) == kNormalUnknown) {
    Eigen::Vector3f n;
    if (normal(b, i, &n)) {
      for (int a = 0; a < 3; ++a) acc.normal[a] = static_cast<std::int8_t>(std::lround(n[a] * 127.0f));
      acc.normal_state |= kNormalValid;
    } else {
      acc.normal_state |= kNormalNone;
    }
  }
  if ((acc.normal_state & kNormalMask) != kNormalValid) return false;
  *cos_theta = std::min(1.0, std::abs(dir.x() * acc.normal[0] + dir.y() * acc.normal[1] + dir.z() * acc.normal[2]) / 127.0);
  return true;
}

bool TsdfIntegrator::cast(const Vec3& origin, const Vec3& dir, double range, const Eigen::Vector3f* hit_normal,
                          TsdfFrameResult& result) {
  const double trunc = config_.truncation();
  const double v = grid_.voxel_size();
  // The hit surface's |cos| to the ray.
  const double cos_hit =
      hit_normal ? std::min(1.0, std::abs(dir.x() * (*hit_normal)[0] + dir.y() * (*hit_normal)[1] + dir.z() * (*hit_normal)[2]))
                 : 1.0;
  // Clip [0, range + band] to the map box (slabs).
  // Behind the hit the ray goes on for the truncation distance (a deeper band along oblique rays
  // was tried: it made the 10 cm benchmark worse, MAE 6 -> 20 mm).
  const double behind = trunc;
  double t0 = 0.0, t1 = range + behind;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12) {
      if (origin[a] < clip_box_.min[a] || origin[a] > clip_box_.max[a]) t1 = -1.0;
      continue;
    }
    double ta = (clip_box_.min[a] - origin[a]) / dir[a];
    double tb = (clip_box_.max[a] - origin[a]) / dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 >= t1) {
    ++result.points_outside_bounds;
    return false;
  }
  // Traverse from the far end of the band back towards the sensor (any order would do: the
  // contributions are accumulated and merged after the whole scan).
  const Vec3 back = -dir;
  const double length = t1 - t0;
  const Vec3 start = origin + (t1 - 1e-9) * dir;
  Index3 vox = grid_.voxel_of(start);
  VoxelWalk walk(start, back, vox, v);
  Index3 block_key = grid_.block_of(vox);
  Block* block = block_for(nullptr, block_key, result);
  while (true) {
    if (!block) {
      ++result.points_over_capacity;
      return false;
    }
    const int i = grid_.local_index(vox);
    const Vec3 c = (vox.cast<double>().array() + 0.5).matrix() * v;
    const double sdf_projective = range - (c - origin).dot(dir);
    if (sdf_projective >= -behind) {
      double value = sdf_projective;
      float weight = 1.0f;
      Accumulator& acc = accumulator(block, i);
      // Voxfield's non-projective distance: the projective one times |cos| of the angle between
      // the ray and the surface normal, applied before truncating so that oblique rays do not
      // push near-surface voxels to the truncation value. The normal is the hit's (from this
      // scan's points) for voxels within the band of the surface this ray hit; without one, the
      // voxel's own normal from the map. Voxels outside the hit's band are free space.
      if (hit_normal && sdf_projective * cos_hit <= trunc) {
        value = sdf_projective * cos_hit;
        if (cos_hit < cos_max_incidence_) weight = 0.0f;
      } else if (config_.non_projective && !hit_normal) {
        double cos_theta = 1.0;
        if (map_normal_cos(block, i, acc, dir, &cos_theta)) {
          value *= cos_theta;
          // Grazing rays give no reliable distance to a surface they run along. (They still
          // carve free space: a removed obstacle's side faces are seen only by such rays.)
          if (cos_theta < cos_max_incidence_ && value <= trunc) weight = 0.0f;
        }
      }
      if (weight == 0.0f) ++result.grazing_updates;
      if (value <= trunc) acc.normal_state |= kReturnBand;
      if (value < 0.0) acc.normal_state |= kReturnInside;
      if (value > trunc) {
        // Free space. A ray that only clips a corner of the voxel says little about its centre,
        // and next to a silhouette such rays would carve voxels whose centre is inside a solid.
        const Vec3 off = (c - origin) - (range - sdf_projective) * dir;
        if (off.squaredNorm() > free_clip_sq_) weight = 0.0f;
        value = trunc;
      } else if (config_.weight_dropoff && value < -v) {
        weight *= static_cast<float>((trunc + value) / (trunc - v));
      }
      if (weight > 0.0f) {
        acc.sum_wd += weight * static_cast<float>(value);
        acc.sum_w += weight;
      }
    }
    if (!walk.advance(vox, length)) break;
    const Index3 key = grid_.block_of(vox);
    if (key != block_key) {
      block = block_for(block, key, result);
      block_key = key;
    }
  }
  return true;
}

void TsdfIntegrator::merge(TsdfFrameResult& result) {
  const float trunc = static_cast<float>(config_.truncation());
  const float max_weight = static_cast<float>(config_.max_weight);
  for (Block* b : scratch_blocks_) {
    std::vector<Accumulator>& acc = scratch_[b->scratch];
    bool changed = false;
    for (int i = 0; i < grid_.voxels_per_block(); ++i) {
      Accumulator& a = acc[i];
      if (a.sum_w > 0.0f) {
        const float m = std::clamp(a.sum_wd / a.sum_w, -trunc, trunc);
        TsdfVoxel& t = b->tsdf[i];
        const bool was_observed = t.weight > 0.0f, was_inside = t.distance <= 0.0f;
        // The newest frame wins where it contradicts the map: a sign flip by more than half
        // the truncation (an obstacle left, or appeared behind free space), or free space at the
        // plateau that now lies close in front of a surface (the front of a new obstacle). The
        // opposite case (near-surface now read as plateau) is averaged: rays passing a
        // silhouette produce it in static scenes.
        const bool contradicts =
            t.weight > 0.0f && ((((m < 0.0f) != (t.distance < 0.0f)) && std::abs(m - t.distance) > 0.5f * trunc) ||
                                (t.distance >= 0.99f * trunc && m < 0.5f * trunc));
        if (t.weight <= 0.0f || contradicts) {
          t.distance = m;
          t.weight = std::min(a.sum_w, max_weight);
        } else {
          const float w = t.weight + a.sum_w;
          t.distance = (t.distance * t.weight + m * a.sum_w) / w;
          t.weight = std::min(w, max_weight);
        }
        changed = true;
        // What a snapshot reads of the TSDF (observed, inside) changed: a mirror needs the block.
        if (!was_observed || (t.distance <= 0.0f) != was_inside) b->map_changed = true;
      }
      a = Accumulator{};
    }
    b->scratch = -1;
    if (changed) {
      b->dirty = true;
      result.touched.push_back(b);
    }
  }
  scratch_blocks_.clear();
}

}  // namespace c3to::voxel
