#ifndef SCANFORGE_COMMON_UTIL_NUMBERS_H_
#define SCANFORGE_COMMON_UTIL_NUMBERS_H_

#include <charconv>
#include <cstdint>

#include "absl/strings/string_view.h"

namespace scanforge {

// The whole of `text` (surrounding spaces and a leading '+' allowed) as a finite number; false
// for anything else, "1.5m", "nan" and overflow included. Locale-independent.
bool ParseNumber(absl::string_view text, double* out);
bool ParseNumber(absl::string_view text, int64_t* out);

// std::from_chars for a double (the same bits, end and errors), with a fast path for plain
// decimals such as "-12.345678": point-cloud text is hundreds of millions of them. Such a
// number of at most 15 digits is an exact double divided by an exact power of ten, which one
// correctly rounded division turns into the correctly rounded value (Clinger's fast path);
// anything else (exponents, long mantissas, "inf", errors) goes to std::from_chars.
std::from_chars_result DecimalFromChars(const char* first, const char* last, double& out);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_NUMBERS_H_
