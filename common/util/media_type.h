#ifndef SCANFORGE_COMMON_UTIL_MEDIA_TYPE_H_
#define SCANFORGE_COMMON_UTIL_MEDIA_TYPE_H_

#include <string>

namespace scanforge {

// The media type of a file from its extension (case-insensitive), for uploads and deliverables
// alike: "application/octet-stream" when unknown. E57 and PTX have no registered type; they get
// the names their communities use.
std::string MediaTypeOf(const std::string& path);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_MEDIA_TYPE_H_
