#include "common/util/media_type.h"

#include <filesystem>
#include <map>

#include "absl/strings/ascii.h"

namespace scanforge {

std::string MediaTypeOf(const std::string& path) {
  static const auto* types = new std::map<std::string, std::string>{
      {".csv", "text/csv"},
      {".dxf", "image/vnd.dxf"},
      {".e57", "application/e57"},
      {".f32", "application/octet-stream"},
      {".json", "application/json"},
      {".las", "application/vnd.las"},
      {".md", "text/markdown"},
      {".pcd", "application/vnd.pcd"},
      {".ply", "application/vnd.ply"},
      {".png", "image/png"},
      {".ptx", "application/vnd.ptx"},
      {".svg", "image/svg+xml"},
      {".txt", "text/plain"},
      {".xyz", "text/plain"},
  };
  const std::string extension =
      absl::AsciiStrToLower(std::filesystem::path(path).extension().string());
  auto it = types->find(extension);
  return it == types->end() ? "application/octet-stream" : it->second;
}

}  // namespace scanforge
