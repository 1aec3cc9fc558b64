#include "tools/cli/media_type.h"

#include <filesystem>

#include "absl/strings/ascii.h"

namespace scanforge::cli {

std::string GuessMediaType(const std::string& path) {
  const std::string extension =
      absl::AsciiStrToLower(std::filesystem::path(path).extension().string());
  if (extension == ".las") return "application/vnd.las";
  if (extension == ".json") return "application/json";
  if (extension == ".png") return "image/png";
  if (extension == ".txt") return "text/plain";
  if (extension == ".md") return "text/markdown";
  return "application/octet-stream";
}

}  // namespace scanforge::cli
