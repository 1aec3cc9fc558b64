#ifndef SCANFORGE_TOOLS_CLI_MEDIA_TYPE_H_
#define SCANFORGE_TOOLS_CLI_MEDIA_TYPE_H_

#include <string>

namespace scanforge::cli {

// The media type of an uploaded file, from its extension (case-insensitive):
// "application/octet-stream" when unknown. E57 has no registered type, so it falls there too.
std::string GuessMediaType(const std::string& path);

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_MEDIA_TYPE_H_
