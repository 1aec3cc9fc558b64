#include "services/floorplan/ray_buckets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

constexpr size_t kBufferedRays = 4096;  // 64 KiB a sub-grid

}  // namespace

RayBuckets::RayBuckets(const SubgridLayout& layout, std::vector<Eigen::Vector3f> origins,
                       std::string dir)
    : layout_(layout),
      origins_(std::move(origins)),
      dir_(std::move(dir)),
      buckets_(static_cast<size_t>(layout.count())) {}

RayBuckets::~RayBuckets() {
  for (int i = 0; i < layout_.count(); ++i) {
    std::error_code ignored;
    std::filesystem::remove(PathOf(i), ignored);
  }
}

std::string RayBuckets::PathOf(int index) const {
  return (std::filesystem::path(dir_) / absl::StrCat("rays-", index, ".bin")).string();
}

absl::Status RayBuckets::Add(const TracedRay& ray) {
  ++rays_;
  // A 2D DDA over the sub-grid lattice along the ray's plan view, clipped to the frame.
  const double cell = layout_.side * layout_.frame.size;
  const double width = layout_.frame.nx * layout_.frame.size;
  const double height = layout_.frame.ny * layout_.frame.size;
  const Eigen::Vector3f& o = origins_[ray.scan];
  const double x0 = o.x(), y0 = o.y(), dx = ray.x - x0, dy = ray.y - y0;
  double t0 = 0, t1 = 1;
  auto clip = [&](double p, double d, double lo, double hi) {
    if (std::abs(d) < 1e-12) return p >= lo && p <= hi;
    double a = (lo - p) / d, b = (hi - p) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    return t0 <= t1;
  };
  if (!clip(x0, dx, 0, width) || !clip(y0, dy, 0, height)) return absl::OkStatus();
  const double sx = x0 + t0 * dx, sy = y0 + t0 * dy;
  int cx = std::clamp(static_cast<int>(std::floor(sx / cell)), 0, layout_.count_x() - 1);
  int cy = std::clamp(static_cast<int>(std::floor(sy / cell)), 0, layout_.count_y() - 1);
  const int ex =
      std::clamp(static_cast<int>(std::floor((x0 + t1 * dx) / cell)), 0, layout_.count_x() - 1);
  const int ey =
      std::clamp(static_cast<int>(std::floor((y0 + t1 * dy) / cell)), 0, layout_.count_y() - 1);
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_x = dx != 0 ? cell / std::abs(dx) : kInf;
  const double delta_y = dy != 0 ? cell / std::abs(dy) : kInf;
  double next_x = dx != 0 ? ((cx + (dx > 0)) * cell - x0) / dx : kInf;
  double next_y = dy != 0 ? ((cy + (dy > 0)) * cell - y0) / dy : kInf;
  for (int guard = layout_.count_x() + layout_.count_y() + 2; guard > 0; --guard) {
    if (absl::Status s = Append(layout_.Of(cx, cy), ray); !s.ok()) return s;
    if (cx == ex && cy == ey) break;
    if (next_x < next_y) {
      cx += step_x;
      next_x += delta_x;
    } else {
      cy += step_y;
      next_y += delta_y;
    }
    if (cx < 0 || cy < 0 || cx >= layout_.count_x() || cy >= layout_.count_y()) break;
  }
  return absl::OkStatus();
}

absl::Status RayBuckets::Append(int index, const TracedRay& ray) {
  ++records_;
  Bucket& bucket = buckets_[static_cast<size_t>(index)];
  absl::MutexLock lock(&bucket.mu);
  bucket.buffer.push_back(ray);
  if (bucket.buffer.size() < kBufferedRays) return absl::OkStatus();
  return WriteOut(index, bucket.buffer);
}

absl::Status RayBuckets::WriteOut(int index, std::vector<TracedRay>& buffer) {
  if (buffer.empty()) return absl::OkStatus();
  const std::string path = PathOf(index);
  std::FILE* file = std::fopen(path.c_str(), "ab");
  if (file == nullptr) return absl::UnavailableError(absl::StrCat(path, ": cannot open"));
  const size_t written = std::fwrite(buffer.data(), sizeof(TracedRay), buffer.size(), file);
  const bool closed = std::fclose(file) == 0;
  if (written != buffer.size() || !closed) {
    return absl::UnavailableError(absl::StrCat(path, ": write failed (disk full?)"));
  }
  buffer.clear();
  return absl::OkStatus();
}

absl::Status RayBuckets::Flush() {
  for (int i = 0; i < layout_.count(); ++i) {
    Bucket& bucket = buckets_[static_cast<size_t>(i)];
    absl::MutexLock lock(&bucket.mu);
    if (absl::Status s = WriteOut(i, bucket.buffer); !s.ok()) return s;
    bucket.buffer.shrink_to_fit();
  }
  return absl::OkStatus();
}

absl::Status RayBuckets::ReadBatches(
    int index, size_t batch_rays,
    absl::FunctionRef<absl::Status(std::vector<TracedRay>&)> visit) const {
  const std::string path = PathOf(index);
  std::error_code error;
  const uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return absl::OkStatus();  // no ray crosses it
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return absl::UnavailableError(absl::StrCat(path, ": cannot open"));
  const size_t total = size / sizeof(TracedRay);
  std::vector<TracedRay> rays;
  absl::Status status;
  for (size_t done = 0; done < total && status.ok();) {
    rays.resize(std::min(batch_rays, total - done));
    if (std::fread(rays.data(), sizeof(TracedRay), rays.size(), file) != rays.size()) {
      status = absl::DataLossError(
          absl::StrCat(path, ": short read at byte ", done * sizeof(TracedRay), " of ", size));
      break;
    }
    done += rays.size();
    status = visit(rays);
  }
  std::fclose(file);
  return status;
}

}  // namespace scanforge
