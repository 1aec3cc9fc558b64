#include "common/cli/params_flags.h"

#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "scanforge/v1/ground.pb.h"
#include "scanforge/v1/ingest.pb.h"
#include "tests/testing/temp_dir.h"

namespace scanforge::cli {
namespace {

using ::testing::HasSubstr;

FlagSet Flags() { return FlagSet({.name = "scanforge t", .summary = "t", .usage = ""}); }

TEST(ParamsFlagsTest, DeclaredDefaultsAreAppliedAndShown) {
  v1::GroundParams params;
  FlagSet flags = Flags();
  ASSERT_TRUE(BindParamsFlags(flags, params).ok());
  EXPECT_DOUBLE_EQ(params.max_slope(), 0.02);
  EXPECT_EQ(params.threads(), 2);
  EXPECT_EQ(params.cache_mib(), 768);
  const std::string help = flags.Help();
  EXPECT_THAT(help, HasSubstr("--max_slope=V"));
  EXPECT_THAT(help, HasSubstr("[default: 0.02]"));
  // Named by the option's flag, not the field.
  EXPECT_THAT(help, HasSubstr("--survey=V"));
  EXPECT_THAT(help, HasSubstr("--skip_las\n"));
}

TEST(ParamsFlagsTest, FlagsSetFieldsAndFilesAreRead) {
  TempDir dir;
  const std::string csv = dir.path() + "/limits.csv";
  std::ofstream(csv) << "0.1,2\n1,4\n";
  v1::GroundParams params;
  FlagSet flags = Flags();
  ASSERT_TRUE(BindParamsFlags(flags, params).ok());
  ASSERT_TRUE(flags
                  .ParseArgs({"--survey=s1", "--grow_radius=0.2", "--threads", "1", "--skip_e57",
                              "--flatness_table=" + csv})
                  .ok());
  EXPECT_EQ(params.survey_id(), "s1");
  EXPECT_DOUBLE_EQ(params.grow_radius(), 0.2);
  EXPECT_EQ(params.threads(), 1);
  EXPECT_TRUE(params.skip_ground_e57());
  EXPECT_EQ(params.flatness_table_csv(), "0.1,2\n1,4\n");
}

TEST(ParamsFlagsTest, ErrorsNameTheFlag) {
  v1::GroundParams params;
  FlagSet flags = Flags();
  ASSERT_TRUE(BindParamsFlags(flags, params).ok());
  absl::StatusOr<std::vector<std::string>> bad = flags.ParseArgs({"--beta=a lot"});
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.status().message(), HasSubstr("--beta"));
  EXPECT_THAT(bad.status().message(), HasSubstr("a lot"));
  bad = flags.ParseArgs({"--lanes=/no/such/lanes.json"});
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.status().message(), HasSubstr("/no/such/lanes.json"));
  bad = flags.ParseArgs({"--threads=3000000000"});
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.status().message(), HasSubstr("threads"));
}

TEST(ParamsFlagsTest, HiddenFieldsHaveNoFlag) {
  v1::IngestParams params;
  FlagSet flags = Flags();
  ASSERT_TRUE(BindParamsFlags(flags, params).ok());
  EXPECT_FALSE(flags.ParseArgs({"--blob_ids=b1"}).ok());
  ASSERT_TRUE(flags.ParseArgs({"--origins=o.csv", "--tile_size=5"}).ok());
  EXPECT_EQ(params.origins_path(), "o.csv");
  EXPECT_DOUBLE_EQ(params.tile_size(), 5);
}

}  // namespace
}  // namespace scanforge::cli
