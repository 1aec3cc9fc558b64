#ifndef SCANFORGE_COMMON_FORMATS_PCD_LZF_H_
#define SCANFORGE_COMMON_FORMATS_PCD_LZF_H_

#include <cstdint>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "absl/types/span.h"

namespace scanforge::pcd {

// The most an LZF stream can expand: a 3-byte back reference copies at most 264 bytes.
inline constexpr uint64_t kLzfMaxExpansion = 88;

// Decompresses the LZF stream `in` (the format of liblzf, which PCD binary_compressed uses)
// into exactly out.size() bytes. Every reference is checked against the input and the output,
// so damaged data fails with the offset in `in` of the bad control byte, never reads or writes
// out of bounds.
absl::Status LzfDecompress(absl::string_view in, absl::Span<char> out);

}  // namespace scanforge::pcd

#endif  // SCANFORGE_COMMON_FORMATS_PCD_LZF_H_
