#include "common/util/numbers.h"

#include <charconv>
#include <cmath>

#include "absl/strings/ascii.h"

namespace scanforge {
namespace {

absl::string_view Trimmed(absl::string_view text) {
  text = absl::StripAsciiWhitespace(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  return text;
}

}  // namespace

bool ParseNumber(absl::string_view text, double* out) {
  text = Trimmed(text);
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(*out);
}

bool ParseNumber(absl::string_view text, int64_t* out) {
  text = Trimmed(text);
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace scanforge
