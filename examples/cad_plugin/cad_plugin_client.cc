// What a CAD plugin does (C++): load vehicle.json and path.json, stream the path's poses from the
// CollisionService and print the first collision. Copy this file; it needs only the generated
// scanforge/v1/collision.{pb,grpc.pb}.{h,cc} and gRPC.
//
//   cad_plugin_client GATEWAY TOKEN_FILE SURVEY_ID vehicle.json path.json
#include <grpcpp/create_channel.h>
#include <grpcpp/security/credentials.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "scanforge/v1/collision.grpc.pb.h"

namespace {

std::string Slurp(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Trimmed(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s GATEWAY TOKEN_FILE SURVEY_ID vehicle.json path.json\n",
                 argv[0]);
    return 2;
  }
  scanforge::v1::CheckPathRequest request;
  request.mutable_params()->set_survey_id(argv[3]);
  request.mutable_params()->set_vehicle(Slurp(argv[4]));
  request.mutable_params()->set_path(Slurp(argv[5]));
  auto stub = scanforge::v1::CollisionService::NewStub(
      grpc::CreateChannel(argv[1], grpc::InsecureChannelCredentials()));

  grpc::ClientContext context;
  // A viewer's token is enough; an interactive plugin gives every call a deadline.
  context.AddMetadata("authorization", "Bearer " + Trimmed(Slurp(argv[2])));
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto stream = stub->StreamPath(&context, request);
  scanforge::v1::PoseCheckResult result;
  int64_t poses = 0;
  bool found = false;
  while (!found && stream->Read(&result)) {
    ++poses;
    if (result.events().empty()) continue;
    const scanforge::v1::CollisionEventReport& event = result.events(0);
    std::printf("first collision at pose %lld (s = %.3f m): %s '%s' at (%.3f, %.3f, %.3f)\n",
                static_cast<long long>(result.pose().index()), result.pose().s(),
                event.kind().c_str(),
                (event.kind() == "safety_zone" ? event.zone() : event.part()).c_str(),
                event.point(0), event.point(1), event.point(2));
    found = true;
    context.TryCancel();  // the rest of the path is not needed
  }
  const grpc::Status status = stream->Finish();
  if (!found && !status.ok()) {
    std::fprintf(stderr, "StreamPath: %s\n", status.error_message().c_str());
    return 1;
  }
  if (!found) std::printf("no collision along %lld poses\n", static_cast<long long>(poses));
  return 0;
}
