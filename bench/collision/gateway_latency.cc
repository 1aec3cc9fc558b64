#include "bench/collision/gateway_latency.h"

#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "absl/strings/str_cat.h"
#include "common/rpc/status.h"
#include "scanforge/v1/collision.grpc.pb.h"

namespace scanforge {
namespace {

using Clock = std::chrono::steady_clock;

std::unique_ptr<v1::CollisionService::Stub> Stub(const std::string& target) {
  grpc::ChannelArguments arguments;
  arguments.SetMaxReceiveMessageSize(64 << 20);
  return v1::CollisionService::NewStub(
      grpc::CreateCustomChannel(target, grpc::InsecureChannelCredentials(), arguments));
}

double Percentile(std::vector<double>& values, double q) {
  if (values.empty()) return 0;
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * values.size()));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// One plugin: its latencies in ms, or why its stream failed.
absl::Status RunClient(v1::CollisionService::Stub& stub, const v1::CheckPosesSetup& setup,
                       const std::vector<v1::FloorPose>& poses, size_t offset, double rate,
                       double seconds, std::vector<double>* latencies) {
  grpc::ClientContext context;
  auto stream = stub.CheckPoses(&context);
  v1::CheckPosesRequest request;
  *request.mutable_setup() = setup;
  if (!stream->Write(request)) return absl::UnavailableError("the setup was not sent");
  const auto start = Clock::now();
  const int64_t count = static_cast<int64_t>(rate * seconds);
  v1::PoseCheckResult result;
  for (int64_t i = 0; i < count; ++i) {
    std::this_thread::sleep_until(start + std::chrono::duration<double>(i / rate));
    *request.mutable_pose() = poses[(offset + i) % poses.size()];
    const auto sent = Clock::now();
    if (!stream->Write(request) || !stream->Read(&result)) break;
    if (i > 0) {
      latencies->push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    }
  }
  stream->WritesDone();
  while (stream->Read(&result)) {
  }
  return FromGrpcStatus(stream->Finish());
}

}  // namespace

absl::StatusOr<double> TimeCheckPath(const std::string& target, const v1::CollisionParams& params,
                                     int64_t* poses) {
  auto stub = Stub(target);
  v1::CheckPathRequest request;
  *request.mutable_params() = params;
  v1::CheckPathResponse response;
  grpc::ClientContext context;
  const auto start = Clock::now();
  const grpc::Status status = stub->CheckPath(&context, request, &response);
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  if (!status.ok()) return FromGrpcStatus(status);
  *poses = response.poses_size();
  return elapsed;
}

absl::StatusOr<StreamLatency> StreamClients(const std::string& target,
                                            const v1::CheckPosesSetup& setup,
                                            const std::vector<v1::FloorPose>& poses, int clients,
                                            double rate, double seconds) {
  std::vector<std::vector<double>> latencies(clients);
  std::vector<absl::Status> statuses(clients);
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      auto stub = Stub(target);  // a channel each, as separate plugins would have
      statuses[c] =
          RunClient(*stub, setup, poses, c * poses.size() / clients, rate, seconds, &latencies[c]);
    });
  }
  for (std::thread& thread : threads) thread.join();
  std::vector<double> all;
  for (int c = 0; c < clients; ++c) {
    if (!statuses[c].ok()) {
      return absl::Status(statuses[c].code(),
                          absl::StrCat("client ", c, ": ", statuses[c].message()));
    }
    all.insert(all.end(), latencies[c].begin(), latencies[c].end());
  }
  StreamLatency figures;
  figures.poses = static_cast<int64_t>(all.size());
  figures.max_ms = all.empty() ? 0 : *std::max_element(all.begin(), all.end());
  figures.p50_ms = Percentile(all, 0.50);
  figures.p99_ms = Percentile(all, 0.99);
  return figures;
}

}  // namespace scanforge
