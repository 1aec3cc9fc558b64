#include "common/formats/pcd/lzf.h"

#include <cstring>

#include "absl/strings/str_cat.h"

namespace scanforge::pcd {

// Each control byte starts either a literal run (values 0-31: that many plus one bytes follow)
// or a back reference (top 3 bits: length - 2, 7 meaning a length byte follows; low 5 bits and
// the next byte: distance - 1 back into the output).
absl::Status LzfDecompress(absl::string_view in, absl::Span<char> out) {
  size_t ip = 0;
  size_t op = 0;
  auto error = [&](size_t at, absl::string_view what) {
    return absl::DataLossError(absl::StrCat("LZF byte ", at, ": ", what));
  };
  while (ip < in.size()) {
    const size_t at = ip;
    const unsigned control = static_cast<unsigned char>(in[ip++]);
    if (control < 32) {
      const size_t length = control + 1;
      if (length > in.size() - ip) return error(at, "literal run past the end of the input");
      if (length > out.size() - op) return error(at, "literal run past the end of the output");
      std::memcpy(out.data() + op, in.data() + ip, length);
      ip += length;
      op += length;
      continue;
    }
    size_t length = control >> 5;
    if (length == 7) {
      if (ip >= in.size()) return error(at, "back reference cut short");
      length += static_cast<unsigned char>(in[ip++]);
    }
    length += 2;
    if (ip >= in.size()) return error(at, "back reference cut short");
    const size_t distance = (((control & 0x1f) << 8) | static_cast<unsigned char>(in[ip++])) + 1;
    if (distance > op) return error(at, "back reference before the start of the output");
    if (length > out.size() - op) return error(at, "back reference past the end of the output");
    // Byte by byte: a reference may overlap the bytes it produces (a run).
    for (size_t k = 0; k < length; ++k, ++op) out[op] = out[op - distance];
  }
  if (op != out.size()) {
    return absl::DataLossError(
        absl::StrCat("LZF data ends after ", op, " of ", out.size(), " bytes"));
  }
  return absl::OkStatus();
}

}  // namespace scanforge::pcd
