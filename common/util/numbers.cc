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

// 10^0 to 10^22, every one exact in a double.
constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

bool IsDigit(char c) { return static_cast<unsigned char>(c - '0') < 10; }

}  // namespace

std::from_chars_result DecimalFromChars(const char* first, const char* last, double& out) {
  const char* p = first;
  const bool negative = p < last && *p == '-';
  if (negative) ++p;
  uint64_t mantissa = 0;
  int digits = 0, fraction = 0;
  for (; p < last && IsDigit(*p); ++p, ++digits) mantissa = mantissa * 10 + (*p - '0');
  if (p < last && *p == '.') {
    for (++p; p < last && IsDigit(*p); ++p, ++digits, ++fraction) {
      mantissa = mantissa * 10 + (*p - '0');
    }
  }
  // 15 digits keep the mantissa below 2^53, so it is exact; an exponent is the slow path's.
  if (digits == 0 || digits > 15 || (p < last && (*p == 'e' || *p == 'E'))) {
    return std::from_chars(first, last, out);
  }
  const double value = static_cast<double>(mantissa) / kPowersOfTen[fraction];
  out = negative ? -value : value;
  return {p, std::errc()};
}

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
