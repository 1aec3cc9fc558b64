#include "common/util/numbers.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace scanforge {
namespace {

// DecimalFromChars must be std::from_chars exactly: the same bits, the same end, the same error.
void ExpectLikeFromChars(const std::string& text) {
  double ours = -7.25, theirs = -7.25;
  const char* first = text.data();
  const char* last = first + text.size();
  const std::from_chars_result a = DecimalFromChars(first, last, ours);
  const std::from_chars_result b = std::from_chars(first, last, theirs);
  EXPECT_EQ(a.ec, b.ec) << '"' << text << '"';
  EXPECT_EQ(a.ptr - first, b.ptr - first) << '"' << text << '"';
  EXPECT_EQ(std::bit_cast<uint64_t>(ours), std::bit_cast<uint64_t>(theirs)) << '"' << text << '"';
}

TEST(DecimalFromCharsTest, EdgeCasesMatchFromChars) {
  for (const char* text : {"0",
                           "-0",
                           "-0.000000",
                           "5.",
                           ".5",
                           "-.5",
                           ".",
                           "-",
                           "",
                           "abc",
                           "+1",
                           "1e3",
                           "1.5E-2",
                           "1.5x",
                           "12 34",
                           "0.1",
                           "0.3",
                           "9007199254740993",
                           "123456789012345",
                           "1234567890123456",
                           "0.000000000000001",
                           "0.0000000000000000000001",
                           "0.00000000000000000000001",
                           "99999999999999.9",
                           "1.7976931348623157e308",
                           "1e400",
                           "inf",
                           "-nan",
                           "00000000000000000000000001.5",
                           "3.141592653589793",
                           "-12.345678\t7"}) {
    ExpectLikeFromChars(text);
  }
}

TEST(DecimalFromCharsTest, RandomDecimalsOfEveryLengthMatchFromChars) {
  std::mt19937_64 random(20261225);
  for (int n = 0; n < 200000; ++n) {
    const int integer_digits = static_cast<int>(random() % 12);
    const int fraction_digits = static_cast<int>(random() % 12);
    std::string text = random() % 2 ? "-" : "";
    for (int i = 0; i < integer_digits; ++i) text += static_cast<char>('0' + random() % 10);
    if (fraction_digits > 0 || random() % 4 == 0) text += '.';
    for (int i = 0; i < fraction_digits; ++i) text += static_cast<char>('0' + random() % 10);
    ExpectLikeFromChars(text);
  }
}

}  // namespace
}  // namespace scanforge
