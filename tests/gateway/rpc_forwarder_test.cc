// The gateway's forwarding of interactive services (RpcForwarder, ForwardedCall) against an
// in-process fake worker: messages both ways in order, the caller's deadline and cancellation
// reaching the worker, the token checked before anything is forwarded, and the refusals.
#include "gateway/rpc_forwarder.h"

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server_builder.h>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/notification.h"
#include "gtest/gtest.h"
#include "scanforge/v1/collision.grpc.pb.h"
#include "scanforge/v1/jobs.grpc.pb.h"
#include "tests/testing/fake_clock.h"

namespace scanforge {
namespace {

constexpr const char* kToken = "viewer-token-0123456789";

// A worker's CollisionService that echoes what reached it.
class FakeWorker final : public v1::CollisionService::Service {
 public:
  grpc::Status CheckPath(grpc::ServerContext* context, const v1::CheckPathRequest* request,
                         v1::CheckPathResponse* response) override {
    deadline_ = context->deadline();
    response->mutable_summary()->set_poses(request->params().threads());
    return grpc::Status::OK;
  }
  // One pose, then waits to be cancelled.
  grpc::Status StreamPath(grpc::ServerContext* context, const v1::CheckPathRequest* request,
                          grpc::ServerWriter<v1::PoseCheckResult>* writer) override {
    writer->Write(v1::PoseCheckResult());
    const absl::Time give_up = absl::Now() + absl::Seconds(30);
    while (!context->IsCancelled() && absl::Now() < give_up) absl::SleepFor(absl::Milliseconds(5));
    if (context->IsCancelled()) cancelled_.Notify();
    return grpc::Status(grpc::StatusCode::ABORTED, "not cancelled");
  }
  // Each pose back with its x as the index.
  grpc::Status CheckPoses(
      grpc::ServerContext* context,
      grpc::ServerReaderWriter<v1::PoseCheckResult, v1::CheckPosesRequest>* stream) override {
    v1::CheckPosesRequest request;
    while (stream->Read(&request)) {
      v1::PoseCheckResult result;
      result.mutable_pose()->set_index(static_cast<int64_t>(request.pose().x()));
      stream->Write(result);
    }
    return grpc::Status(grpc::StatusCode::OUT_OF_RANGE, "the worker's own status");
  }

  std::chrono::system_clock::time_point deadline_;
  absl::Notification cancelled_;
};

std::unique_ptr<grpc::Server> Serve(grpc::ServerBuilder& builder, int* port) {
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), port);
  return builder.BuildAndStart();
}

class RpcForwarderTest : public ::testing::Test {
 protected:
  RpcForwarderTest() {
    grpc::ServerBuilder worker;
    worker.RegisterService(&worker_);
    worker_server_ = Serve(worker, &worker_port_);
    grpc::ServerBuilder gateway;
    gateway.RegisterCallbackGenericService(&forwarder_);
    gateway_server_ = Serve(gateway, &gateway_port_);
    stub_ = v1::CollisionService::NewStub(grpc::CreateChannel(
        absl::StrCat("127.0.0.1:", gateway_port_), grpc::InsecureChannelCredentials()));
  }
  ~RpcForwarderTest() override {
    gateway_server_->Shutdown();
    worker_server_->Shutdown();
  }

  void Announce(bool with_address) {
    roster_.BeginLease("w/0", {"collision"},
                       with_address ? absl::StrCat("127.0.0.1:", worker_port_) : "");
    roster_.EndLease("w/0");
  }
  std::unique_ptr<grpc::ClientContext> Context(const std::string& token = kToken) {
    auto context = std::make_unique<grpc::ClientContext>();
    if (!token.empty()) context->AddMetadata("authorization", absl::StrCat("Bearer ", token));
    context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    return context;
  }

  FakeClock clock_;
  WorkerRoster roster_{&clock_, 3000};
  TokenTable tokens_ = *TokenTable::Parse(absl::StrCat("viewer ", kToken, "\n"), "test");
  Authorizer auth_{&tokens_};
  RpcForwarder forwarder_{
      {{.name = "scanforge.v1.CollisionService", .kinds = {"collision"}}}, &roster_, &auth_};
  FakeWorker worker_;
  int worker_port_ = 0, gateway_port_ = 0;
  std::unique_ptr<grpc::Server> worker_server_, gateway_server_;
  std::unique_ptr<v1::CollisionService::Stub> stub_;
};

TEST_F(RpcForwarderTest, AUnaryCallReachesTheWorkerWithItsDeadline) {
  Announce(true);
  v1::CheckPathRequest request;
  request.mutable_params()->set_threads(7);
  v1::CheckPathResponse response;
  auto context = Context();
  const auto deadline = context->deadline();
  ASSERT_TRUE(stub_->CheckPath(context.get(), request, &response).ok());
  EXPECT_EQ(response.summary().poses(), 7);
  // The deadline travels as a timeout: equal up to its encoding and the time in transit.
  EXPECT_LT(std::chrono::abs(worker_.deadline_ - deadline), std::chrono::seconds(1));
}

TEST_F(RpcForwarderTest, BothStreamsKeepTheirOrderAndTheWorkersStatusComesBack) {
  Announce(true);
  auto context = Context();
  auto stream = stub_->CheckPoses(context.get());
  v1::PoseCheckResult result;
  for (int i = 0; i < 20; ++i) {
    v1::CheckPosesRequest request;
    request.mutable_pose()->set_x(i);
    ASSERT_TRUE(stream->Write(request));
    ASSERT_TRUE(stream->Read(&result));
    EXPECT_EQ(result.pose().index(), i);
  }
  stream->WritesDone();
  EXPECT_FALSE(stream->Read(&result));
  const grpc::Status status = stream->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::OUT_OF_RANGE);
  EXPECT_EQ(status.error_message(), "the worker's own status");
}

TEST_F(RpcForwarderTest, CancellingTheCallCancelsTheWorkersCall) {
  Announce(true);
  auto context = Context();
  auto stream = stub_->StreamPath(context.get(), v1::CheckPathRequest());
  v1::PoseCheckResult result;
  ASSERT_TRUE(stream->Read(&result));
  context->TryCancel();
  EXPECT_TRUE(worker_.cancelled_.WaitForNotificationWithTimeout(absl::Seconds(30)));
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
}

TEST_F(RpcForwarderTest, TheTokenIsCheckedBeforeForwarding) {
  Announce(true);
  v1::CheckPathRequest request;
  request.mutable_params()->set_threads(7);
  v1::CheckPathResponse response;
  EXPECT_EQ(stub_->CheckPath(Context("").get(), request, &response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(stub_->CheckPath(Context("wrong").get(), request, &response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(worker_.deadline_, std::chrono::system_clock::time_point()) << "the worker was called";
}

TEST_F(RpcForwarderTest, RefusesWithoutAWorkerAddressAndForUnknownMethods) {
  v1::CheckPathResponse response;
  grpc::Status status = stub_->CheckPath(Context().get(), v1::CheckPathRequest(), &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "no live worker serves 'collision'"))
      << status.error_message();
  Announce(false);
  status = stub_->CheckPath(Context().get(), v1::CheckPathRequest(), &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "without --rpc_listen"))
      << status.error_message();

  auto jobs = v1::JobService::NewStub(grpc::CreateChannel(absl::StrCat("127.0.0.1:", gateway_port_),
                                                          grpc::InsecureChannelCredentials()));
  v1::Job job;
  EXPECT_EQ(jobs->Get(Context().get(), v1::GetJobRequest(), &job).error_code(),
            grpc::StatusCode::UNIMPLEMENTED);
}

}  // namespace
}  // namespace scanforge
