#pragma once
// Ground truth: the world a simulation flies in and every metric is measured against. A ground
// truth answers two questions exactly: the signed distance of points (metres, negative inside
// solids) and the first hit of rays. Simulated sensors cast into it; a flight's clearance and
// collisions come from it, never from the planning field.
//
// Four implementations (all immutable after construction, every method const and safe to call
// from several threads at once):
//
//   AnalyticGroundTruth  a c3to::World of primitives: closed-form distance and ray hits.
//   UnionGroundTruth     several ground truths' solids together, e.g. a building's OctoMap and
//                        the obstacles a scenario places in it.
//   MeshGroundTruth      a triangle mesh: rays through Embree; distance exact to the nearest
//                        triangle (Embree's point query), signed by ray parity, so a closed mesh
//                        has a negative inside and an open one is treated as a surface.
//   BoxesGroundTruth     axis-aligned boxes, e.g. the occupied leaves of an OctoMap: rays
//                        through Embree; distance exact outside the union of boxes, and inside it
//                        the most negative box distance (a lower bound on the depth).
//                        The mesh and the boxes share one implementation, EmbreeGroundTruth.
//
// Files (load_ground_truth): a world YAML (`world:` list, see world.hpp), a mesh in any format
// io::read_mesh reads (with scale and transform), or an OctoMap .bt/.ot (occupied leaves become
// boxes). Every loader throws c3to::Error naming the file and what was wrong.
//
// Libraries: the interface, the analytic and union kinds and make_ground_truth_field are in
// c3to::api (plugins may use them); the Embree kinds and the file loaders in c3to::sim.
//
// Example:
//
//   auto truth = c3to::load_ground_truth("building.obj");
//   Eigen::VectorXd d;
//   truth->distance(points, d);                 // exact clearance of each column
//   double range;
//   if (truth->cast_ray(origin, direction, 100.0, &range)) { ... }

#include "c3to/distance_field.hpp"
#include "c3to/io.hpp"
#include "c3to/types.hpp"
#include "c3to/world.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace c3to {

class GroundTruth {
 public:
  virtual ~GroundTruth() = default;

  /// Exact signed distance of every column of `points` into `distance` (resized to N). When
  /// `gradient` is non-null it is resized to 3 x N and receives the unit gradient (zero where it
  /// is undefined, e.g. on a surface). Non-finite points get NaN.
  virtual void distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient = nullptr) const = 0;
  /// One point (slow path: prefer batches).
  double distance(const Vec3& p) const;

  /// First intersection of origin + t * direction, t in [0, max_range], with the solids (or,
  /// for a mesh, its surface). `direction` must be unit length. Returns true and writes the
  /// range t; a ray starting inside a solid hits at t = 0 (meshes: only when the origin is
  /// inside a closed mesh).
  virtual bool cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const = 0;
  /// Casts every column of `directions` (unit) from one origin: `ranges` (resized to N) holds
  /// the hit range or +infinity for a miss within max_range. Implementations batch this.
  virtual void cast_rays(const Vec3& origin, const Points& directions, double max_range, Eigen::VectorXd& ranges) const;

  /// A box containing every solid (planes clipped as in World::bounds).
  virtual Aabb bounds() const = 0;
  /// One line for logs: kind, size, source file.
  virtual std::string describe() const = 0;

 protected:
  /// distance() point by point: `exact(p, g)` returns the distance of a finite point and writes
  /// its gradient to g (non-null only when a gradient is wanted); non-finite points get NaN and a
  /// zero gradient.
  static void distance_per_point(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient,
                                 const std::function<double(const Vec3& p, Vec3* g)>& exact);
};

using GroundTruthPtr = std::shared_ptr<const GroundTruth>;

/// A c3to::World: exact closed-form distance (with gradient) and ray hits.
class AnalyticGroundTruth final : public GroundTruth {
 public:
  explicit AnalyticGroundTruth(World world);
  void distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient = nullptr) const override;
  using GroundTruth::distance;
  bool cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const override;
  Aabb bounds() const override { return world_.bounds(); }
  std::string describe() const override;
  const World& world() const { return world_; }

 private:
  World world_;
};

/// The union of several ground truths' solids. The distance is the minimum over the parts: exact
/// outside every solid and where solids do not overlap (inside overlapping parts it is the
/// deepest part's, a bound on the depth); the gradient is the nearest part's; a ray hits the
/// nearest part's surface.
class UnionGroundTruth final : public GroundTruth {
 public:
  /// Throws c3to::Error for no part or a null one.
  explicit UnionGroundTruth(std::vector<GroundTruthPtr> parts);
  void distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient = nullptr) const override;
  using GroundTruth::distance;
  bool cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const override;
  void cast_rays(const Vec3& origin, const Points& directions, double max_range, Eigen::VectorXd& ranges) const override;
  Aabb bounds() const override;
  std::string describe() const override;

 private:
  std::vector<GroundTruthPtr> parts_;
};

/// Internal Embree scene shared by the mesh and box ground truths (defined in framework/sim/).
class EmbreeScene;

/// Solids in an Embree scene, one implementation for both kinds: a triangle mesh
/// (MeshGroundTruth) or a union of axis-aligned boxes (BoxesGroundTruth). A ray starting inside a
/// solid hits at range 0.
class EmbreeGroundTruth : public GroundTruth {
 public:
  ~EmbreeGroundTruth() override;
  void distance(const Points& points, Eigen::VectorXd& distance, Eigen::Matrix3Xd* gradient = nullptr) const override;
  using GroundTruth::distance;
  bool cast_ray(const Vec3& origin, const Vec3& direction, double max_range, double* range) const override;
  void cast_rays(const Vec3& origin, const Points& directions, double max_range, Eigen::VectorXd& ranges) const override;
  Aabb bounds() const override;
  /// "mesh ORIGIN: N triangles, X x Y x Z m" or "boxes ORIGIN: N boxes, X x Y x Z m".
  std::string describe() const override;
  std::size_t triangle_count() const;  ///< a mesh's triangles (0 for boxes)
  std::size_t box_count() const;       ///< the boxes (0 for a mesh)

 protected:
  EmbreeGroundTruth(std::unique_ptr<EmbreeScene> scene, std::string origin);

 private:
  std::unique_ptr<EmbreeScene> scene_;
  std::string origin_;
};

/// A triangle mesh. Distances are exact to the nearest triangle; the sign is negative where a
/// ray from the point crosses the surface an odd number of times (a majority over three skewed
/// directions, so a ray through an edge does not flip it). A mesh may be several closed parts
/// that touch face to face (walls meeting a floor); parts must not overlap, since a point inside
/// two parts counts as outside. For an open mesh (a single wall, a terrain) the sign is
/// meaningful only where the surface encloses space.
class MeshGroundTruth final : public EmbreeGroundTruth {
 public:
  /// Throws c3to::Error for a mesh without triangles, a non-finite vertex or an index out of
  /// range; `origin` (the file name) prefixes the message.
  MeshGroundTruth(const io::TriangleMesh& mesh, const std::string& origin = "mesh");
};

/// A union of axis-aligned boxes (an OctoMap's occupied leaves, a voxel model): distances exact
/// outside the union, and inside it the most negative box distance.
class BoxesGroundTruth final : public EmbreeGroundTruth {
 public:
  /// Throws c3to::Error for no box, a non-finite box or one with min > max; `origin` prefixes it.
  BoxesGroundTruth(const std::vector<Aabb>& boxes, const std::string& origin = "boxes");
};

/// How a mesh file is placed in the world: p_world = transform * (scale * p_file).
struct MeshPlacement {
  double scale = 1.0;                                         ///< > 0; e.g. 0.001 for millimetres
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  ///< rigid, applied after scale
};

/// Reads a mesh with io::read_mesh and places it. Throws c3to::Error naming the file.
GroundTruthPtr load_mesh_ground_truth(const std::string& path, const MeshPlacement& placement = {});
/// Reads an OctoMap .bt or .ot; every occupied leaf (at its own depth) becomes a box. Throws
/// c3to::Error naming the file for a missing file, another format or a map with no occupied leaf.
GroundTruthPtr load_octomap_ground_truth(const std::string& path);
/// By extension: .yaml/.yml a world file (see world.hpp), .bt/.ot an OctoMap, anything else a
/// mesh (with `placement`). Throws c3to::Error naming the file.
GroundTruthPtr load_ground_truth(const std::string& path, const MeshPlacement& placement = {});

/// The ground truth as a distance field snapshot, e.g. to plan or sample a grid on the exact
/// world (an oracle field, or the "precalculated ground-truth field" of a benchmark). bounds()
/// reports `bounds` (empty: truth->bounds()). `bounded` true: points inside `bounds` are
/// kObserved, outside they are kOutside with the same exact distance; false: every finite point
/// is kObserved (exact geometry is known everywhere). Gradients are the ground truth's;
/// non-finite points read kOutside with distance 0. Throws c3to::Error for a null truth.
FieldPtr make_ground_truth_field(GroundTruthPtr truth, const Aabb& bounds = {}, bool bounded = true);

}  // namespace c3to
