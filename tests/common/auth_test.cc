#include "common/rpc/auth.h"

#include "gtest/gtest.h"

namespace scanforge {
namespace {

TEST(TokenTableTest, LooksUpRoles) {
  absl::StatusOr<TokenTable> table = TokenTable::Parse(
      "# comment\n\noperator op-token-0123456789\nviewer  view-token-0123456789\n"
      "worker\twork-token-0123456789\n",
      "tokens");
  ASSERT_TRUE(table.ok()) << table.status();
  EXPECT_EQ(table->size(), 3u);
  EXPECT_EQ(*table->Lookup("op-token-0123456789"), Role::kOperator);
  EXPECT_EQ(*table->Lookup("view-token-0123456789"), Role::kViewer);
  EXPECT_EQ(*table->Lookup("work-token-0123456789"), Role::kWorker);
  EXPECT_EQ(table->Lookup("op-token-012345678").status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(table->Lookup("").status().code(), absl::StatusCode::kNotFound);
}

TEST(TokenTableTest, RejectsBadLinesWithTheirLineNumber) {
  absl::StatusOr<TokenTable> table =
      TokenTable::Parse("operator good-token-0123456789\nadmin x-token-0123456789\n", "tokens");
  ASSERT_FALSE(table.ok());
  EXPECT_EQ(table.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(table.status().message().find("tokens:2"), absl::string_view::npos);

  EXPECT_FALSE(TokenTable::Parse("operator short\n", "t").ok());
  EXPECT_FALSE(TokenTable::Parse("operator a-token-0123456789 extra\n", "t").ok());
  EXPECT_FALSE(TokenTable::Parse("# nothing\n", "t").ok());
}

TEST(TokenTableTest, MissingFileIsNotFound) {
  EXPECT_EQ(TokenTable::LoadFile("/nonexistent/tokens").status().code(),
            absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace scanforge
