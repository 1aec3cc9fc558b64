#include "common/cli/flag_set.h"

#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace scanforge::cli {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

struct Bound {
  std::string out = "here";
  bool watch = false;
  int32_t limit = 50;
  int64_t bytes = 0;
  double step = 0.5;
  std::vector<std::string> ids = {"a"};
};

FlagSet MakeFlags(Bound& b) {
  FlagSet flags({.name = "scanforge test", .summary = "a test command.", .usage = "FILE..."});
  flags.Add("out", &b.out, "Where to write.");
  flags.Add("watch", &b.watch, "Follow.");
  flags.Group("Numbers");
  flags.Add("limit", &b.limit, "At most.");
  flags.Add("bytes", &b.bytes, "Size.");
  flags.Add("step", &b.step, "Step.");
  flags.Add("ids", &b.ids, "Ids.");
  flags.Alias("input", "ids");
  return flags;
}

TEST(FlagSetTest, ParsesEveryFormAndKeepsPositionals) {
  Bound b;
  FlagSet flags = MakeFlags(b);
  absl::StatusOr<std::vector<std::string>> args =
      flags.ParseArgs({"f1", "--out=x", "--watch", "--limit", "7", "--bytes=-3", "--step=1e-3",
                       "f2", "--ids=b,c", "--input", "d", "--", "--not-a-flag"});
  ASSERT_TRUE(args.ok()) << args.status();
  EXPECT_THAT(*args, ElementsAre("f1", "f2", "--not-a-flag"));
  EXPECT_EQ(b.out, "x");
  EXPECT_TRUE(b.watch);
  EXPECT_EQ(b.limit, 7);
  EXPECT_EQ(b.bytes, -3);
  EXPECT_DOUBLE_EQ(b.step, 1e-3);
  // A list flag given replaces its default, then adds up.
  EXPECT_THAT(b.ids, ElementsAre("b", "c", "d"));
  EXPECT_TRUE(flags.WasSet("input"));
  EXPECT_FALSE(flags.WasSet("out_of_set"));
}

TEST(FlagSetTest, DashesAndNegatedBooleans) {
  Bound b;
  b.watch = true;
  FlagSet flags = MakeFlags(b);
  ASSERT_TRUE(flags.ParseArgs({"--nowatch", "--out", "y"}).ok());
  EXPECT_FALSE(b.watch);
  EXPECT_EQ(b.out, "y");
  ASSERT_TRUE(flags.ParseArgs({"--watch=true"}).ok());
  EXPECT_TRUE(b.watch);
}

TEST(FlagSetTest, AFlagOfAnotherCommandIsAUsageErrorNamingIt) {
  Bound b;
  FlagSet flags = MakeFlags(b);
  absl::StatusOr<std::vector<std::string>> args = flags.ParseArgs({"--lease_ms=5"});
  ASSERT_FALSE(args.ok());
  EXPECT_EQ(args.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(args.status().message(), HasSubstr("--lease_ms"));
  EXPECT_THAT(args.status().message(), HasSubstr("scanforge test"));
}

TEST(FlagSetTest, BadValuesNameTheFlagAndTheValue) {
  Bound b;
  FlagSet flags = MakeFlags(b);
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"--limit=7x"}, {"--limit=99999999999"}, {"--step=nan"}, {"--watch=maybe"}, {"--out"}}) {
    absl::StatusOr<std::vector<std::string>> args = flags.ParseArgs(bad);
    ASSERT_FALSE(args.ok()) << bad[0];
    EXPECT_THAT(args.status().message(), HasSubstr(bad[0].substr(0, bad[0].find('='))));
  }
  EXPECT_EQ(b.limit, 50);  // a refused value leaves the field alone
}

TEST(FlagSetTest, HelpListsOnlyTheCommandsFlagsWithDefaults) {
  Bound b;
  FlagSet flags = MakeFlags(b);
  absl::StatusOr<std::vector<std::string>> help = flags.ParseArgs({"--help"});
  EXPECT_EQ(help.status().message(), FlagSet::kHelpRequested);
  const std::string text = flags.Help();
  EXPECT_THAT(text, HasSubstr("Usage: scanforge test FILE..."));
  EXPECT_THAT(text, HasSubstr("--limit=N"));
  EXPECT_THAT(text, HasSubstr("[default: 50]"));
  EXPECT_THAT(text, HasSubstr("--ids=A,B (or --input)"));
  EXPECT_THAT(text, HasSubstr("Numbers:"));
  EXPECT_THAT(text, Not(HasSubstr("lease_ms")));
}

}  // namespace
}  // namespace scanforge::cli
