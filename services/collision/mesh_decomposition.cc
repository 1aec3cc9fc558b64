#include "services/collision/mesh_decomposition.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <deque>
#include <filesystem>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

// Cut planes tried per axis when a part is split.
constexpr int kCutsPerAxis = 7;

// The mesh's voxels: surface (touched by a triangle) and interior (not reachable from outside).
struct VoxelGrid {
  Eigen::Vector3d origin;
  double size = 0;
  Eigen::Vector3i dims;
  std::vector<uint8_t> solid;

  size_t Index(int x, int y, int z) const {
    return (static_cast<size_t>(z) * dims.y() + y) * dims.x() + x;
  }
  Eigen::Vector3i CellOf(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d c = ((p - origin) / size).array().floor();
    return c.cast<int>().cwiseMax(0).cwiseMin(dims - Eigen::Vector3i::Ones());
  }
};

VoxelGrid Voxelize(const TriangleMesh& mesh, int voxels) {
  Eigen::Vector3d lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  VoxelGrid grid;
  grid.size = std::max((hi - lo).maxCoeff(), 1e-6) / voxels;
  // One empty voxel of margin all round, so the flood fill from outside reaches every side.
  grid.origin = lo - Eigen::Vector3d::Constant(grid.size);
  grid.dims = (((hi - lo) / grid.size).array().floor().cast<int>() + 3).matrix();
  grid.solid.assign(static_cast<size_t>(grid.dims.prod()), 0);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3i c = grid.CellOf(v);
    grid.solid[grid.Index(c.x(), c.y(), c.z())] = 1;
  }
  // Samples on each triangle no farther apart than half a voxel mark its surface voxels.
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                          &c = mesh.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(2 * longest / grid.size)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        const Eigen::Vector3i cell = grid.CellOf(p);
        grid.solid[grid.Index(cell.x(), cell.y(), cell.z())] = 1;
      }
    }
  }
  // Outside = reachable from the corner through non-surface voxels; the rest is the solid.
  std::vector<uint8_t> outside(grid.solid.size(), 0);
  std::deque<Eigen::Vector3i> queue = {Eigen::Vector3i::Zero()};
  outside[0] = 1;
  while (!queue.empty()) {
    const Eigen::Vector3i c = queue.front();
    queue.pop_front();
    for (int axis = 0; axis < 3; ++axis) {
      for (int step : {-1, 1}) {
        Eigen::Vector3i n = c;
        n[axis] += step;
        if (n[axis] < 0 || n[axis] >= grid.dims[axis]) continue;
        const size_t i = grid.Index(n.x(), n.y(), n.z());
        if (outside[i] || grid.solid[i]) continue;
        outside[i] = 1;
        queue.push_back(n);
      }
    }
  }
  for (size_t i = 0; i < grid.solid.size(); ++i) grid.solid[i] = !outside[i];
  return grid;
}

struct Part {
  std::vector<Eigen::Vector3i> cells;
  Eigen::Vector3i lo, hi;  // cell range
  double hull_volume = 0;
  double concavity = 0;  // hull volume over the voxels' volume, minus 1
};

// The corners of the part's voxels that lie on its boundary (the interior's are inside their
// hull anyway).
std::vector<Eigen::Vector3d> BoundaryCorners(const VoxelGrid& grid,
                                             const std::vector<Eigen::Vector3i>& cells,
                                             const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) {
  const Eigen::Vector3i dims = hi - lo + Eigen::Vector3i::Ones();
  std::vector<uint8_t> member(static_cast<size_t>(dims.prod()), 0);
  const auto at = [&](const Eigen::Vector3i& c) {
    const Eigen::Vector3i l = c - lo;
    return (static_cast<size_t>(l.z()) * dims.y() + l.y()) * dims.x() + l.x();
  };
  for (const Eigen::Vector3i& c : cells) member[at(c)] = 1;
  std::vector<Eigen::Vector3d> corners;
  for (const Eigen::Vector3i& c : cells) {
    bool boundary = false;
    for (int axis = 0; axis < 3 && !boundary; ++axis) {
      for (int step : {-1, 1}) {
        Eigen::Vector3i n = c;
        n[axis] += step;
        if (n[axis] < lo[axis] || n[axis] > hi[axis] || !member[at(n)]) boundary = true;
      }
    }
    if (!boundary) continue;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner((c.x() + (k & 1)), (c.y() + ((k >> 1) & 1)),
                                   (c.z() + ((k >> 2) & 1)));
      corners.push_back(grid.origin + corner * grid.size);
    }
  }
  return corners;
}

absl::StatusOr<Part> MakePart(const VoxelGrid& grid, std::vector<Eigen::Vector3i> cells) {
  Part part;
  part.lo = part.hi = cells[0];
  for (const Eigen::Vector3i& c : cells) {
    part.lo = part.lo.cwiseMin(c);
    part.hi = part.hi.cwiseMax(c);
  }
  absl::StatusOr<ConvexHull> hull = BuildConvexHull(BoundaryCorners(grid, cells, part.lo, part.hi));
  if (!hull.ok()) return hull.status();
  part.hull_volume = hull->volume;
  const double voxel_volume = static_cast<double>(cells.size()) * std::pow(grid.size, 3);
  part.concavity = part.hull_volume / voxel_volume - 1;
  part.cells = std::move(cells);
  return part;
}

// The cut of `part` by an axis-aligned voxel plane that leaves the least hull volume in excess
// of the halves' voxels; none when no plane divides it.
absl::StatusOr<std::optional<std::pair<Part, Part>>> BestSplit(const VoxelGrid& grid,
                                                               const Part& part) {
  std::optional<std::pair<Part, Part>> best;
  double best_excess = std::numeric_limits<double>::infinity();
  const double voxel = std::pow(grid.size, 3);
  for (int axis = 0; axis < 3; ++axis) {
    const int span = part.hi[axis] - part.lo[axis];
    if (span < 1) continue;
    for (int k = 1; k <= kCutsPerAxis; ++k) {
      const int cut = part.lo[axis] + std::max(1, span * k / (kCutsPerAxis + 1));
      std::vector<Eigen::Vector3i> below, above;
      for (const Eigen::Vector3i& c : part.cells) (c[axis] < cut ? below : above).push_back(c);
      if (below.empty() || above.empty()) continue;
      absl::StatusOr<Part> a = MakePart(grid, std::move(below));
      if (!a.ok()) return a.status();
      absl::StatusOr<Part> b = MakePart(grid, std::move(above));
      if (!b.ok()) return b.status();
      const double excess = a->hull_volume + b->hull_volume -
                            static_cast<double>(a->cells.size() + b->cells.size()) * voxel;
      if (excess < best_excess) {
        best_excess = excess;
        best.emplace(*std::move(a), *std::move(b));
      }
    }
  }
  return best;
}

}  // namespace

absl::StatusOr<TriangleMesh> ReadTriangleMesh(const std::string& bytes, const std::string& name) {
  Assimp::Importer importer;
  const std::string extension = std::filesystem::path(name).extension().string();
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices,
      extension.empty() ? "" : extension.c_str() + 1);
  if (scene == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat("mesh ", name, ": ", importer.GetErrorString()));
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      mesh.vertices.emplace_back(part->mVertices[v].x, part->mVertices[v].y, part->mVertices[v].z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the triangulation
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("mesh ", name, ": has no triangles"));
  }
  return mesh;
}

absl::StatusOr<std::vector<PartSpec>> DecomposeMesh(const TriangleMesh& mesh,
                                                    const MeshDecompositionOptions& options,
                                                    MeshDecompositionSummary* summary) {
  if (mesh.vertices.empty()) return absl::FailedPreconditionError("the mesh has no vertices");
  const VoxelGrid grid = Voxelize(mesh, options.voxels);
  std::vector<Eigen::Vector3i> solid;
  for (int z = 0; z < grid.dims.z(); ++z) {
    for (int y = 0; y < grid.dims.y(); ++y) {
      for (int x = 0; x < grid.dims.x(); ++x) {
        if (grid.solid[grid.Index(x, y, z)]) solid.emplace_back(x, y, z);
      }
    }
  }
  absl::StatusOr<Part> whole = MakePart(grid, solid);
  if (!whole.ok()) return whole.status();
  std::vector<Part> parts = {*std::move(whole)};
  while (static_cast<int>(parts.size()) < options.max_parts) {
    auto worst = std::max_element(parts.begin(), parts.end(), [](const Part& a, const Part& b) {
      return a.concavity < b.concavity;
    });
    if (worst->concavity <= options.concavity) break;
    absl::StatusOr<std::optional<std::pair<Part, Part>>> split = BestSplit(grid, *worst);
    if (!split.ok()) return split.status();
    if (!split->has_value()) {
      worst->concavity = 0;  // a single voxel row: nothing left to cut
      continue;
    }
    *worst = std::move((*split)->first);
    parts.push_back(std::move((*split)->second));
  }

  // Every mesh vertex joins the hull of the part that owns its voxel.
  std::vector<int> owner(grid.solid.size(), -1);
  for (size_t p = 0; p < parts.size(); ++p) {
    for (const Eigen::Vector3i& c : parts[p].cells) {
      owner[grid.Index(c.x(), c.y(), c.z())] = static_cast<int>(p);
    }
  }
  std::vector<PartSpec> specs(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) {
    specs[p].name = absl::StrCat("part", p);
    specs[p].vertices = BoundaryCorners(grid, parts[p].cells, parts[p].lo, parts[p].hi);
  }
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3i c = grid.CellOf(v);
    specs[owner[grid.Index(c.x(), c.y(), c.z())]].vertices.push_back(v);
  }
  summary->mesh_vertices = static_cast<int64_t>(mesh.vertices.size());
  summary->mesh_triangles = static_cast<int64_t>(mesh.triangles.size());
  summary->mesh_volume = static_cast<double>(solid.size()) * std::pow(grid.size, 3);
  summary->hull_volume = 0;
  summary->hull_vertices = 0;
  for (PartSpec& spec : specs) {
    absl::StatusOr<ConvexHull> hull = BuildConvexHull(spec.vertices);
    if (!hull.ok()) return hull.status();
    summary->hull_volume += hull->volume;
    summary->hull_vertices += static_cast<int64_t>(hull->vertices.size());
    spec.vertices = hull->vertices;  // the rest lie inside: the part is the same hull
  }
  summary->volume_overhead = summary->hull_volume / summary->mesh_volume - 1;
  return specs;
}

}  // namespace scanforge
