#include "gateway/http/map_tiles.h"

#include <filesystem>
#include <fstream>
#include <memory>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/util/atomic_file.h"
#include "common/util/file.h"
#include "gateway/http/png_rows.h"

namespace scanforge::http {
namespace {

constexpr char kInfoFile[] = "pyramid.txt";

// Blob ids name folders: only letters, digits and '_' may pass.
absl::Status CheckBlobId(const std::string& blob_id) {
  if (blob_id.empty()) return absl::InvalidArgumentError("blob_id: required");
  for (char c : blob_id) {
    if (!absl::ascii_isalnum(c) && c != '_') {
      return absl::InvalidArgumentError(absl::StrCat("blob_id: not a blob id: ", blob_id));
    }
  }
  return absl::OkStatus();
}

std::string TilePath(const std::string& dir, int level, int x, int y) {
  return absl::StrCat(dir, "/", level, "/", x, "_", y, ".png");
}

// "width height tile_size levels".
absl::StatusOr<PyramidInfo> ReadInfo(const std::string& path) {
  absl::StatusOr<std::string> text = ReadFileToString(path, "tile pyramid");
  if (!text.ok()) return text.status();
  std::vector<std::string> parts = absl::StrSplit(absl::StripAsciiWhitespace(*text), ' ');
  PyramidInfo info;
  if (parts.size() != 4 || !absl::SimpleAtoi(parts[0], &info.width) ||
      !absl::SimpleAtoi(parts[1], &info.height) || !absl::SimpleAtoi(parts[2], &info.tile_size) ||
      !absl::SimpleAtoi(parts[3], &info.levels)) {
    return absl::DataLossError(absl::StrCat("corrupt tile pyramid ", path));
  }
  return info;
}

}  // namespace

absl::StatusOr<PyramidInfo> MapTiles::Info(const std::string& blob_id) {
  if (absl::Status s = CheckBlobId(blob_id); !s.ok()) return s;
  const std::string dir = absl::StrCat(cache_dir_, "/", blob_id);
  std::error_code error;
  if (std::filesystem::exists(absl::StrCat(dir, "/", kInfoFile), error)) {
    return ReadInfo(absl::StrCat(dir, "/", kInfoFile));
  }
  absl::MutexLock lock(&build_mu_);
  if (std::filesystem::exists(absl::StrCat(dir, "/", kInfoFile), error)) {
    return ReadInfo(absl::StrCat(dir, "/", kInfoFile));
  }
  return Build(blob_id, dir);
}

absl::StatusOr<PyramidInfo> MapTiles::Build(const std::string& blob_id, const std::string& dir) {
  absl::StatusOr<BlobInfo> blob = blobs_->Info(blob_id);
  if (!blob.ok()) return blob.status();
  if (blob->media_type != "image/png") {
    return absl::InvalidArgumentError(
        absl::StrCat("blob_id: ", blob->name, " is ", blob->media_type, ", not a PNG map"));
  }
  // Cut into a staging folder renamed into place at the end: a crash leaves no half pyramid.
  const std::string staging = absl::StrCat(dir, ".partial");
  std::error_code error;
  std::filesystem::remove_all(staging, error);
  std::unique_ptr<TilePyramidBuilder> builder;
  auto emit = [&staging](int level, int x, int y, const std::string& png) -> absl::Status {
    std::error_code error;
    std::filesystem::create_directories(absl::StrCat(staging, "/", level), error);
    if (error) {
      return absl::InternalError(absl::StrCat("cannot create ", staging, ": ", error.message()));
    }
    // No fsync per tile: the folder becomes the cache only once its info file is written.
    const std::string path = TilePath(staging, level, x, y);
    std::ofstream out(path, std::ios::binary);
    out.write(png.data(), static_cast<std::streamsize>(png.size()));
    if (!out) return absl::InternalError(absl::StrCat("cannot write ", path));
    return absl::OkStatus();
  };
  absl::StatusOr<std::unique_ptr<PngRowReader>> reader = PngRowReader::Create(
      [&](int width, int height) {
        builder = std::make_unique<TilePyramidBuilder>(width, height, kTileSize, emit);
        return absl::OkStatus();
      },
      [&](int, absl::Span<const uint8_t> rgba) { return builder->AddRow(rgba); });
  if (!reader.ok()) return reader.status();
  absl::Status status =
      blobs_->Read(blob_id, [&](absl::string_view chunk) { return (*reader)->Feed(chunk); });
  if (status.ok()) status = (*reader)->Finish();
  if (status.ok()) status = builder->Finish();
  if (status.ok()) {
    const PyramidInfo& info = builder->info();
    status = WriteFileAtomically(
        absl::StrCat(staging, "/", kInfoFile),
        absl::StrCat(info.width, " ", info.height, " ", info.tile_size, " ", info.levels, "\n"),
        0644);
  }
  if (status.ok()) {
    std::filesystem::rename(staging, dir, error);
    if (error) {
      status =
          absl::InternalError(absl::StrCat("cannot move tiles to ", dir, ": ", error.message()));
    }
  }
  if (!status.ok()) {
    std::filesystem::remove_all(staging, error);
    return absl::Status(status.code(), absl::StrCat(blob->name, ": ", status.message()));
  }
  return builder->info();
}

absl::StatusOr<std::string> MapTiles::Tile(const std::string& blob_id, int level, int x, int y) {
  absl::StatusOr<PyramidInfo> info = Info(blob_id);
  if (!info.ok()) return info.status();
  const std::string path = TilePath(absl::StrCat(cache_dir_, "/", blob_id), level, x, y);
  std::error_code error;
  if (level < 0 || level >= info->levels || !std::filesystem::exists(path, error)) {
    return absl::NotFoundError(absl::StrCat("no tile ", level, "/", x, "/", y, " of ", blob_id));
  }
  return ReadFileToString(path, "tile");
}

}  // namespace scanforge::http
