#include "sim/embree_scene.hpp"

#include "c3to/error.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace c3to {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

RTCDevice as_device(void* p) { return static_cast<RTCDevice>(p); }
RTCScene as_scene(void* p) { return static_cast<RTCScene>(p); }

/// Collects the first Embree error of a device, so that it can be thrown with the file name.
struct ErrorSink {
  std::string message;
};

void on_error(void* user, RTCError code, const char* text) {
  auto* sink = static_cast<ErrorSink*>(user);
  if (sink->message.empty()) sink->message = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (text ? text : "");
}

/// Closest point of triangle (a, b, c) to p, by the Voronoi regions of its vertices, edges and
/// face (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// Signed distance of p to box b and its gradient (exact for one box).
double box_distance(const Aabb& b, const Vec3& p, Vec3* gradient) {
  const Vec3 c = b.centre(), h = 0.5 * (b.max - b.min);
  const Vec3 q = (p - c).cwiseAbs() - h;
  const Vec3 outside = q.cwiseMax(0.0);
  const double out_norm = outside.norm();
  if (out_norm > 0.0) {
    if (gradient) {
      Vec3 g = outside / out_norm;
      for (int a = 0; a < 3; ++a) g[a] *= (p[a] >= c[a] ? 1.0 : -1.0);
      *gradient = g;
    }
    return out_norm;
  }
  int axis = 0;
  q.maxCoeff(&axis);
  if (gradient) {
    *gradient = Vec3::Zero();
    (*gradient)[axis] = p[axis] >= c[axis] ? 1.0 : -1.0;
  }
  return q[axis];
}

/// Entry range of the ray into box b (0 when it starts inside), or +infinity.
double box_entry(const Aabb& b, const Vec3& o, const Vec3& d) {
  double lo = -kInf, hi = kInf;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-300) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return kInf;
      continue;
    }
    double t1 = (b.min[a] - o[a]) / d[a], t2 = (b.max[a] - o[a]) / d[a];
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
  }
  if (lo > hi || hi < 0.0) return kInf;
  return std::max(lo, 0.0);
}

/// Range to the plane of triangle (a, b, c) along the ray, in double precision; +infinity when
/// the ray is parallel to it. Embree has already decided that the ray crosses the triangle, so
/// the plane gives the exact range even at an edge shared by two triangles, where a barycentric
/// test in either triangle may fail by rounding.
double plane_hit(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double nd = n.dot(d);
  if (std::abs(nd) < 1e-300) return kInf;
  const double t = n.dot(a - o) / nd;
  return t >= 0.0 ? t : kInf;
}

RTCRayHit make_ray(const Vec3& o, const Vec3& d, float tnear, float tfar) {
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(o.x());
  rh.ray.org_y = static_cast<float>(o.y());
  rh.ray.org_z = static_cast<float>(o.z());
  rh.ray.dir_x = static_cast<float>(d.x());
  rh.ray.dir_y = static_cast<float>(d.y());
  rh.ray.dir_z = static_cast<float>(d.z());
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

float ray_limit(double max_range) {
  return max_range >= static_cast<double>(std::numeric_limits<float>::max())
             ? std::numeric_limits<float>::infinity()
             : std::nextafter(static_cast<float>(max_range), std::numeric_limits<float>::infinity());
}

/// State of one closest-point query (the callback sees it through userPtr).
struct NearestQuery {
  const EmbreeScene* scene;
  const std::vector<Vec3>* vertices;
  const std::vector<Eigen::Vector3i>* triangles;
  const std::vector<Aabb>* boxes;
  Vec3 p;
  double best = kInf;   // meshes: unsigned distance; boxes: smallest signed distance
  Vec3 best_vec = Vec3::Zero();
};

bool nearest_callback(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<NearestQuery*>(args->userPtr);
  if (!q->boxes->empty()) {
    // The query scene of boxes is a user geometry whose primitives are the boxes themselves, so
    // every box containing p overlaps a query of any radius and is visited.
    const Aabb& b = (*q->boxes)[args->primID];
    Vec3 g;
    const double d = box_distance(b, q->p, &g);
    if (d < q->best) {
      q->best = d;
      q->best_vec = g;
      const float r = std::nextafter(static_cast<float>(std::max(d, 0.0)), std::numeric_limits<float>::infinity()) *
                      (1.0f + 1e-6f);
      if (r < args->query->radius) {
        args->query->radius = r;
        return true;
      }
    }
    return false;
  }
  const Eigen::Vector3i& t = (*q->triangles)[args->primID];
  const Vec3 c = closest_on_triangle(q->p, (*q->vertices)[t[0]], (*q->vertices)[t[1]], (*q->vertices)[t[2]]);
  const double d = (c - q->p).norm();
  if (d < q->best) {
    q->best = d;
    q->best_vec = c;
    // Rounded up to float so the query never drops the exact nearest triangle.
    const float r = std::nextafter(static_cast<float>(d), std::numeric_limits<float>::infinity()) * (1.0f + 1e-6f);
    if (r < args->query->radius) {
      args->query->radius = r;
      return true;
    }
  }
  return false;
}

void box_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* boxes = static_cast<const std::vector<Aabb>*>(args->geometryUserPtr);
  const Aabb& b = (*boxes)[args->primID];
  const float inf = std::numeric_limits<float>::infinity();
  args->bounds_o->lower_x = std::nextafter(static_cast<float>(b.min.x()), -inf);
  args->bounds_o->lower_y = std::nextafter(static_cast<float>(b.min.y()), -inf);
  args->bounds_o->lower_z = std::nextafter(static_cast<float>(b.min.z()), -inf);
  args->bounds_o->upper_x = std::nextafter(static_cast<float>(b.max.x()), inf);
  args->bounds_o->upper_y = std::nextafter(static_cast<float>(b.max.y()), inf);
  args->bounds_o->upper_z = std::nextafter(static_cast<float>(b.max.z()), inf);
}

}  // namespace

EmbreeScene::EmbreeScene(std::vector<Vec3> vertices, std::vector<Eigen::Vector3i> triangles, const std::string& origin)
    : origin_(origin), vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) throw Error(origin_ + ": the mesh has no triangle");
  const int n = static_cast<int>(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    if (!vertices_[i].allFinite()) throw Error(origin_ + ": vertex " + std::to_string(i) + " is not finite");
    bounds_.extend(vertices_[i]);
  }
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    const Eigen::Vector3i& t = triangles_[i];
    if ((t.array() < 0).any() || (t.array() >= n).any()) {
      throw Error(origin_ + ": triangle " + std::to_string(i) + " has a vertex index outside [0, " +
                  std::to_string(n) + ")");
    }
  }
  std::vector<Eigen::Vector3f> fv(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i) fv[i] = vertices_[i].cast<float>();
  build(fv, triangles_);
}

EmbreeScene::EmbreeScene(std::vector<Aabb> boxes, const std::string& origin) : origin_(origin), boxes_(std::move(boxes)) {
  if (boxes_.empty()) throw Error(origin_ + ": no box");
  std::vector<Eigen::Vector3f> fv;
  std::vector<Eigen::Vector3i> ft;
  fv.reserve(8 * boxes_.size());
  ft.reserve(12 * boxes_.size());
  // Corner k has bit 0 = x, bit 1 = y, bit 2 = z (0 min, 1 max); two triangles per face.
  static constexpr std::array<std::array<int, 3>, 12> kFaces = {{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                                                  {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                                                  {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}}};
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const Aabb& b = boxes_[i];
    if (!b.min.allFinite() || !b.max.allFinite() || b.empty()) {
      throw Error(origin_ + ": box " + std::to_string(i) + " is not finite or has min > max");
    }
    bounds_.extend(b.min);
    bounds_.extend(b.max);
    const int base = static_cast<int>(fv.size());
    for (int k = 0; k < 8; ++k) {
      fv.emplace_back(static_cast<float>((k & 1) ? b.max.x() : b.min.x()), static_cast<float>((k & 2) ? b.max.y() : b.min.y()),
                      static_cast<float>((k & 4) ? b.max.z() : b.min.z()));
    }
    for (const auto& f : kFaces) ft.emplace_back(base + f[0], base + f[1], base + f[2]);
  }
  build(fv, ft);
}

void EmbreeScene::build(const std::vector<Eigen::Vector3f>& vertices, const std::vector<Eigen::Vector3i>& triangles) {
  ErrorSink sink;
  RTCDevice device = rtcNewDevice(nullptr);
  if (device == nullptr) throw Error(origin_ + ": cannot create an Embree device (error " +
                                     std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  device_ = device;
  rtcSetDeviceErrorFunction(device, on_error, &sink);
  RTCScene scene = rtcNewScene(device);
  scene_ = scene;
  // The inside test gathers every crossing of a ray through a context filter.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), vertices.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), triangles.size()));
  if (vb == nullptr || ib == nullptr) {
    rtcReleaseGeometry(geom);
    throw Error(origin_ + ": Embree cannot allocate the geometry (" + sink.message + ")");
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    vb[3 * i] = vertices[i].x();
    vb[3 * i + 1] = vertices[i].y();
    vb[3 * i + 2] = vertices[i].z();
  }
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) ib[3 * i + k] = static_cast<unsigned>(triangles[i][k]);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  if (is_boxes()) {
    // Point queries on boxes run on a second scene whose primitives are the boxes (see
    // nearest_callback); rays keep the triangles, which Embree traverses fastest.
    RTCScene qscene = rtcNewScene(device);
    query_scene_ = qscene;
    RTCGeometry user = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(user, static_cast<unsigned>(boxes_.size()));
    rtcSetGeometryUserData(user, &boxes_);
    rtcSetGeometryBoundsFunction(user, box_bounds, nullptr);
    rtcCommitGeometry(user);
    rtcAttachGeometry(qscene, user);
    rtcReleaseGeometry(user);
    rtcCommitScene(qscene);
  } else {
    query_scene_ = scene_;
  }
  // Later errors (none are expected from queries) must not write to the sink on this stack.
  rtcSetDeviceErrorFunction(device, nullptr, nullptr);
  if (!sink.message.empty()) throw Error(origin_ + ": " + sink.message);
}

EmbreeScene::~EmbreeScene() {
  if (query_scene_ && query_scene_ != scene_) rtcReleaseScene(as_scene(query_scene_));
  if (scene_) rtcReleaseScene(as_scene(scene_));
  if (device_) rtcReleaseDevice(as_device(device_));
}

double EmbreeScene::refine(unsigned prim, const Vec3& o, const Vec3& d, double fallback) const {
  double t = kInf;
  if (is_boxes()) {
    t = box_entry(boxes_[prim / 12], o, d);
  } else {
    const Eigen::Vector3i& tri = triangles_[prim];
    t = plane_hit(o, d, vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]);
  }
  // Far from Embree's range only for a ray grazing a triangle's plane: keep Embree's range.
  return std::isfinite(t) && std::abs(t - fallback) <= 1e-4 * (1.0 + fallback) ? t : fallback;
}

double EmbreeScene::intersect(const Vec3& origin, const Vec3& direction, double max_range) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = make_ray(origin, direction, 0.0f, ray_limit(max_range));
  rtcIntersect1(as_scene(scene_), &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return kInf;
  const double t = refine(rh.hit.primID, origin, direction, rh.ray.tfar);
  return t <= max_range ? t : kInf;
}

void EmbreeScene::intersect_many(const Vec3& origin, const Points& directions, double max_range,
                                 Eigen::VectorXd& ranges) const {
  const auto n = directions.cols();
  ranges.resize(n);
  // Rays from one origin are coherent: stream them through rtcIntersect1M in blocks.
  constexpr Eigen::Index kBlock = 256;
  std::vector<RTCRayHit> block(static_cast<std::size_t>(kBlock));
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const float limit = ray_limit(max_range);
  for (Eigen::Index start = 0; start < n; start += kBlock) {
    const Eigen::Index m = std::min(kBlock, n - start);
    for (Eigen::Index i = 0; i < m; ++i) block[static_cast<std::size_t>(i)] = make_ray(origin, directions.col(start + i), 0.0f, limit);
    rtcIntersect1M(as_scene(scene_), &context, block.data(), static_cast<unsigned>(m), sizeof(RTCRayHit));
    for (Eigen::Index i = 0; i < m; ++i) {
      const RTCRayHit& rh = block[static_cast<std::size_t>(i)];
      double t = kInf;
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) t = refine(rh.hit.primID, origin, directions.col(start + i), rh.ray.tfar);
      ranges[start + i] = t <= max_range ? t : kInf;
    }
  }
}

double EmbreeScene::nearest(const Vec3& p, Vec3* out) const {
  NearestQuery q{this, &vertices_, &triangles_, &boxes_, p};
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(as_scene(query_scene_), &query, &context, nearest_callback, &q);
  if (out) *out = q.best_vec;
  return q.best;
}

namespace {

/// Every surface crossing of one ray, gathered by a context filter that records each candidate
/// hit and rejects it so that Embree keeps traversing.
struct AllHits {
  RTCIntersectContext context;  // first member: the filter gets this pointer back
  std::vector<std::pair<float, bool>> hits;  // (range, the ray leaves through the face)
};

void collect_hit(const RTCFilterFunctionNArguments* args) {
  auto* all = reinterpret_cast<AllHits*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const float t = RTCRayN_tfar(args->ray, args->N, i);
    const float along = RTCHitN_Ng_x(args->hit, args->N, i) * RTCRayN_dir_x(args->ray, args->N, i) +
                        RTCHitN_Ng_y(args->hit, args->N, i) * RTCRayN_dir_y(args->ray, args->N, i) +
                        RTCHitN_Ng_z(args->hit, args->N, i) * RTCRayN_dir_z(args->ray, args->N, i);
    all->hits.emplace_back(t, along > 0.0f);
    args->valid[i] = 0;
  }
}

}  // namespace

int EmbreeScene::crossings(const Vec3& origin, const Vec3& direction) const {
  AllHits all;
  rtcInitIntersectContext(&all.context);
  all.context.filter = collect_hit;
  RTCRayHit rh = make_ray(origin, direction, 0.0f, std::numeric_limits<float>::infinity());
  rtcIntersect1(as_scene(scene_), &all.context, &rh);
  std::sort(all.hits.begin(), all.hits.end());
  // A ray through an edge shared by two triangles of one surface may report both: merge equal
  // ranges facing the same way. Two solids touching face to face give two crossings at one
  // range facing opposite ways (leave one, enter the other): both count.
  const float eps = static_cast<float>(1e-6 * (1.0 + bounds_.size().norm()));
  int count = 0;
  for (std::size_t i = 0; i < all.hits.size(); ++i) {
    bool duplicate = false;
    for (std::size_t j = i; j-- > 0 && all.hits[i].first - all.hits[j].first <= eps;) {
      if (all.hits[j].second == all.hits[i].second) duplicate = true;
    }
    if (!duplicate) ++count;
  }
  return count;
}

bool EmbreeScene::inside(const Vec3& p) const {
  if (!bounds_.contains(p)) return false;
  if (is_boxes()) return nearest(p, nullptr) <= 0.0;
  // Three fixed, skewed directions: a ray grazing an edge or vertex can still miscount; a
  // majority of three independent rays does not (unless the point is on the surface, where the
  // sign is moot).
  static const std::array<Vec3, 3> kDirs = {Vec3(0.8017, 0.5345, 0.2673).normalized(),
                                            Vec3(-0.3015, 0.9045, -0.3015).normalized(),
                                            Vec3(0.2182, -0.4364, 0.8729).normalized()};
  int odd = 0;
  for (const Vec3& d : kDirs) odd += crossings(p, d) % 2;
  return odd >= 2;
}

}  // namespace c3to
