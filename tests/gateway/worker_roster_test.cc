#include "gateway/worker_roster.h"

#include "gtest/gtest.h"
#include "tests/testing/fake_clock.h"

namespace scanforge {
namespace {

using Kinds = std::vector<std::string>;

constexpr int64_t kLivenessMs = 3000;

class WorkerRosterTest : public ::testing::Test {
 protected:
  FakeClock clock_;
  WorkerRoster roster_{&clock_, kLivenessMs};
};

TEST_F(WorkerRosterTest, ServesWhatLiveWorkersAnnounced) {
  EXPECT_TRUE(roster_.ServedKinds().empty());
  EXPECT_FALSE(roster_.Serves("ground"));
  roster_.BeginLease("w1/0", Kinds{"ground", "ingest"});
  roster_.EndLease("w1/0");
  roster_.BeginLease("w2/0", Kinds{"checksum"});
  roster_.EndLease("w2/0");
  EXPECT_EQ(roster_.ServedKinds(), (std::set<std::string>{"checksum", "ground", "ingest"}));
  EXPECT_TRUE(roster_.Serves("ingest"));
  EXPECT_FALSE(roster_.Serves("grond"));
}

TEST_F(WorkerRosterTest, AWorkerGoesSilentAfterTheLivenessWindow) {
  roster_.BeginLease("w1/0", Kinds{"ground"});
  roster_.EndLease("w1/0");
  clock_.Advance(kLivenessMs);
  EXPECT_TRUE(roster_.Serves("ground"));
  clock_.Advance(1);
  EXPECT_FALSE(roster_.Serves("ground"));
  EXPECT_TRUE(roster_.ServedKinds().empty());
}

TEST_F(WorkerRosterTest, ALeaseInFlightKeepsItsWorkerLive) {
  roster_.BeginLease("w1/0", Kinds{"ground"});
  clock_.Advance(10 * kLivenessMs);
  EXPECT_TRUE(roster_.Serves("ground"));
  // The window runs from the end of the call, not its start.
  roster_.EndLease("w1/0");
  clock_.Advance(kLivenessMs);
  EXPECT_TRUE(roster_.Serves("ground"));
  clock_.Advance(1);
  EXPECT_FALSE(roster_.Serves("ground"));
}

TEST_F(WorkerRosterTest, HeartbeatsKeepABusyWorkerLive) {
  roster_.BeginLease("w1/0", Kinds{"ground", "ingest"});
  roster_.EndLease("w1/0");
  for (int i = 0; i < 5; ++i) {
    clock_.Advance(kLivenessMs - 1);
    EXPECT_FALSE(roster_.Touch("w1/0", "ground"));
  }
  EXPECT_TRUE(roster_.Serves("ingest")) << "every announced kind stays served, not only the job's";
}

TEST_F(WorkerRosterTest, AHeartbeatOfAnUnknownWorkerRecordsTheKindOfItsJob) {
  EXPECT_FALSE(roster_.Touch("w1/0", ""));
  EXPECT_TRUE(roster_.ServedKinds().empty());
  EXPECT_TRUE(roster_.Touch("w1/0", "ground"));
  EXPECT_EQ(roster_.ServedKinds(), (std::set<std::string>{"ground"}));
}

TEST_F(WorkerRosterTest, SaysWhenTheServedKindsMayHaveChanged) {
  EXPECT_TRUE(roster_.BeginLease("w1/0", Kinds{"ground"})) << "a new worker";
  roster_.EndLease("w1/0");
  EXPECT_FALSE(roster_.BeginLease("w1/0", Kinds{"ground"})) << "the same worker again";
  roster_.EndLease("w1/0");
  EXPECT_TRUE(roster_.BeginLease("w1/0", Kinds{"ground", "ingest"})) << "other kinds";
  roster_.EndLease("w1/0");
  clock_.Advance(kLivenessMs + 1);
  EXPECT_TRUE(roster_.Touch("w1/0", "ground")) << "a worker back from silence";
  clock_.Advance(kLivenessMs + 1);
  EXPECT_TRUE(roster_.BeginLease("w1/0", Kinds{"ground", "ingest"})) << "back from silence";
  roster_.EndLease("w1/0");
}

TEST_F(WorkerRosterTest, PruneForgetsSilentWorkersOnly) {
  roster_.BeginLease("gone/0", Kinds{"ground"});
  roster_.EndLease("gone/0");
  roster_.BeginLease("polling/0", Kinds{"ingest"});
  clock_.Advance(kLivenessMs + 1);
  roster_.Prune();
  // A forgotten worker that comes back is new again.
  EXPECT_TRUE(roster_.BeginLease("gone/0", Kinds{"ground"}));
  EXPECT_FALSE(roster_.BeginLease("polling/0", Kinds{"ingest"}));
  EXPECT_EQ(roster_.ServedKinds(), (std::set<std::string>{"ground", "ingest"}));
}

TEST_F(WorkerRosterTest, RpcAddressesOfLiveWorkersServingTheKinds) {
  roster_.BeginLease("a/0", Kinds{"collision", "ground"}, "a:1");
  roster_.EndLease("a/0");
  roster_.BeginLease("a/1", Kinds{"collision", "ground"}, "a:1");
  roster_.EndLease("a/1");
  roster_.BeginLease("b/0", Kinds{"collision"});  // jobs only: no address
  roster_.EndLease("b/0");
  roster_.BeginLease("c/0", Kinds{"ingest"}, "c:1");
  roster_.EndLease("c/0");
  EXPECT_EQ(roster_.RpcAddresses(Kinds{"collision"}), Kinds{"a:1"}) << "one per address";
  EXPECT_EQ(roster_.RpcAddresses(Kinds{"floorplan"}), Kinds{});
  // A heartbeat of a worker the gateway forgot (it restarted) brings the address back.
  clock_.Advance(kLivenessMs + 1);
  roster_.Prune();
  EXPECT_EQ(roster_.RpcAddresses(Kinds{"collision"}), Kinds{});
  EXPECT_TRUE(roster_.Touch("a/0", "collision", "a:2"));
  EXPECT_EQ(roster_.RpcAddresses(Kinds{"collision"}), Kinds{"a:2"});
}

}  // namespace
}  // namespace scanforge
