#pragma once
// Readers and writers for the files users bring: point clouds (PCD, PLY, XYZ text, each
// optionally bzip2-compressed), global paths (CSV, YAML) and triangle meshes (through Assimp).
// Library: c3to::core, except read_mesh in c3to::sim (Assimp).
//
// Every reader throws c3to::Error naming the file (and the line, where text has lines), the
// header field or value that is wrong and what was expected. Readers never crash, hang or
// allocate without bound on malformed input: the parsers below are fuzzed (tests/fuzz/).
// Non-finite coordinates are kept as they are in the file (organised LiDAR clouds mark missing
// returns with NaN); MapUpdater::integrate skips and counts them.
//
// docs/formats.md describes each format and what the readers accept.

#include "c3to/types.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace c3to::io {

// ----------------------------------------------------------------------------------------------
// Point clouds

/// Reads a point cloud, choosing the format by the file name's extension:
///   .pcd                       PCL's PCD v0.7 (DATA ascii, binary or binary_compressed);
///                              fields x, y, z (float or double) required, `intensity` optional
///   .ply                       PLY (ascii, binary_little_endian, binary_big_endian); the
///                              `vertex` element's x, y, z and optional `intensity`
///   .xyz .txt .dat .asc .pts   text, one point per line: x y z [intensity], separated by
///                              spaces, tabs or commas; '#' starts a comment
/// and any of these followed by .bz2 (decompressed first, e.g. OctoMap's scan.dat.bz2).
/// Throws c3to::Error for an unknown extension, an unreadable file or malformed content.
PointCloud read_point_cloud(const std::string& path);
/// The same, and `viewpoint` receives the PCD header's VIEWPOINT (tx ty tz qw qx qy qz: the pose
/// the cloud was taken from, whose translation is the sensor position) when the file is a PCD
/// with a VIEWPOINT line, else std::nullopt. The points are returned as stored: c3to takes
/// them as already in the world frame. A VIEWPOINT with a non-finite value or a quaternion
/// that is not of unit length (within 1e-3) is an error naming the line.
PointCloud read_point_cloud(const std::string& path, std::optional<Pose>* viewpoint);

/// The format parsers on bytes already in memory; `origin` names the source in messages.
PointCloud parse_pcd(std::string_view bytes, const std::string& origin);
PointCloud parse_pcd(std::string_view bytes, const std::string& origin, std::optional<Pose>* viewpoint);
PointCloud parse_ply(std::string_view bytes, const std::string& origin);
PointCloud parse_xyz(std::string_view text, const std::string& origin);

/// Largest decompressed size accepted from one bzip2 stream (guards against
/// decompression bombs): 4 GiB.
constexpr std::size_t kMaxDecompressedBytes = std::size_t{4} << 30;
/// Decompresses a whole bzip2 stream; throws naming `origin` when it is not bzip2, is truncated
/// or would exceed `max_bytes`.
std::string decompress_bz2(std::string_view bytes, const std::string& origin,
                           std::size_t max_bytes = kMaxDecompressedBytes);

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };
enum class PlyEncoding { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

/// Writers (fields x y z and, when the cloud has intensities, intensity; all float32 except
/// ASCII, which prints 9 significant digits so that float32 values survive a round trip).
/// Throw c3to::Error naming the file when it cannot be written.
void write_pcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding);
/// The same with `viewpoint` in the header's VIEWPOINT (the other overload writes the identity).
void write_pcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding, const Pose& viewpoint);
void write_ply(const std::string& path, const PointCloud& cloud, PlyEncoding encoding);
/// Text x y z [intensity] with 17 significant digits (exact for doubles); a path ending in .bz2
/// is compressed.
void write_xyz(const std::string& path, const PointCloud& cloud);

// ----------------------------------------------------------------------------------------------
// Global paths

/// Reads a global path by extension:
///   .csv          one waypoint per line, `x,y,z`; an optional first line of column names
///                 (when it names x, y and z, those columns are used and others ignored);
///                 blank lines and lines starting with '#' are skipped
///   .yaml .yml    either a sequence of [x, y, z] or a map with key `waypoints:` holding one
/// A path needs at least one waypoint, every coordinate finite.
GlobalPath read_global_path(const std::string& path);
GlobalPath parse_path_csv(std::string_view text, const std::string& origin);
GlobalPath parse_path_yaml(const std::string& text, const std::string& origin);
/// Writes `path` as read_global_path() reads a .csv: a header line `x,y,z`, then one waypoint a
/// line with 9 decimals (nanometres). Throws c3to::Error naming the file when it cannot.
void write_path_csv(const std::string& file, const GlobalPath& path);

// ----------------------------------------------------------------------------------------------
// Triangle meshes

/// A triangle mesh as stored in a file: every mesh of the scene, node transforms applied
/// (Assimp's PreTransformVertices), polygons triangulated. COLLADA's <unit meter="..."> is
/// applied by Assimp; no other scaling.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices
  /// The box of the triangles' vertices. Vertices no triangle uses (the points and lines a
  /// scene file may also hold) do not count: they are no surface.
  Aabb bounds() const;
  /// Triangles with no area: a repeated vertex index, or a cross product of two edges no
  /// larger than 1e-12 times the squared longest edge (collinear or coincident corners).
  std::size_t degenerate_triangles() const;
  /// Vertices no triangle uses.
  std::size_t unused_vertices() const;
};

/// Reads OBJ, STL, PLY, DAE (COLLADA), OFF and the other formats Assimp knows. Throws
/// c3to::Error naming the file when Assimp cannot read it, it holds no triangle, or a vertex is
/// NaN or infinite (a corrupt mesh: for OBJ, ASCII STL and OFF the message names the line and
/// the vertex's number in the file).
TriangleMesh read_mesh(const std::string& path);

/// Points on the mesh surface no further than `spacing` apart along each triangle (its
/// vertices, points along its edges and a barycentric grid inside), e.g. to build an
/// occupancy map from a mesh. `spacing` must be > 0.
PointCloud sample_mesh_surface(const TriangleMesh& mesh, double spacing);

// ----------------------------------------------------------------------------------------------
// Helpers

/// The whole file as bytes; throws "<path>: cannot open (<reason>)" when unreadable.
std::string read_file_bytes(const std::string& path);
/// The file name's extension in lower case with its dot (".pcd"), ignoring a final ".bz2".
std::string format_extension(const std::string& path);

}  // namespace c3to::io
