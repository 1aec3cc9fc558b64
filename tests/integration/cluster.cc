#include "tests/integration/cluster.h"

#include <fcntl.h>
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "common/util/file.h"
#include "common/util/sha256.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "gtest/gtest.h"

namespace scanforge {

Process::Process(const std::string& binary, const std::vector<std::string>& args,
                 const std::string& log_path)
    : log_path_(log_path) {
  std::vector<std::string> argv_storage = {binary};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  pid_ = fork();
  if (pid_ == 0) {
    int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv;
    for (std::string& arg : argv_storage) argv.push_back(arg.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
}

Process::~Process() {
  if (!exited_) {
    Signal(SIGKILL);
    Wait();
  }
}

void Process::Signal(int signal) {
  if (!exited_) kill(pid_, signal);
}

int Process::Wait() {
  int status = 0;
  if (!exited_) {
    waitpid(pid_, &status, 0);
    exited_ = true;
  }
  return status;
}

bool Process::Running() {
  if (exited_) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) exited_ = true;
  return !exited_;
}

Cluster::Cluster() {
  tokens_file_ = dir_.path() + "/tokens";
  std::ofstream tokens(tokens_file_);
  tokens << "operator " << kOperator << "\nviewer " << kViewer << "\nworker " << kWorker << "\n";
}

void Cluster::StartGateway(std::vector<std::string> extra_args) {
  if (!extra_args.empty() || gateway_starts_ == 0) gateway_args_ = std::move(extra_args);
  const std::string port_file = absl::StrCat(dir_.path(), "/port-", ++gateway_starts_);
  std::vector<std::string> args = {"--listen=127.0.0.1:0", "--data_dir=" + dir_.path() + "/data",
                                   "--tokens_file=" + tokens_file_, "--port_file=" + port_file,
                                   "--http_listen=127.0.0.1:0"};
  args.insert(args.end(), gateway_args_.begin(), gateway_args_.end());
  gateway_ = std::make_unique<Process>(SCANFORGE_GATEWAY_BIN, args, dir_.path() + "/gateway.log");
  const absl::Time give_up = absl::Now() + absl::Seconds(30);
  while (absl::Now() < give_up) {
    absl::StatusOr<std::string> port = ReadFileToString(port_file, "port");
    if (port.ok() && !port->empty()) {
      target_ = absl::StrCat("127.0.0.1:", std::stoi(*port));
      return;
    }
    ASSERT_TRUE(gateway_->Running()) << "gateway exited:\n" << ReadLog(*gateway_);
    absl::SleepFor(absl::Milliseconds(20));
  }
  FAIL() << "gateway did not start:\n" << ReadLog(*gateway_);
}

Process& Cluster::StartWorker(const std::string& name, std::vector<std::string> extra_args,
                              const std::string& binary) {
  std::vector<std::string> args = {"--gateway=" + target_, std::string("--token=") + kWorker,
                                   "--worker_id=" + name, "--heartbeat_ms=200",
                                   "--lease_wait_ms=500"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  auto process =
      std::make_unique<Process>(binary, args, absl::StrCat(dir_.path(), "/worker-", name, ".log"));
  Process& ref = *process;
  workers_[name] = std::move(process);
  return ref;
}

GatewayChannel Cluster::Channel(const std::string& token) const {
  return *GatewayChannel::Open(ChannelOptions{target_, "", token});
}

std::unique_ptr<v1::JobService::Stub> Cluster::Jobs(const std::string& token) const {
  return v1::JobService::NewStub(Channel(token).channel());
}
std::unique_ptr<v1::DataService::Stub> Cluster::Data(const std::string& token) const {
  return v1::DataService::NewStub(Channel(token).channel());
}
std::unique_ptr<v1::WorkerService::Stub> Cluster::Workers(const std::string& token) const {
  return v1::WorkerService::NewStub(Channel(token).channel());
}
std::unique_ptr<v1::StoreService::Stub> Cluster::Stores(const std::string& token) const {
  return v1::StoreService::NewStub(Channel(token).channel());
}

std::unique_ptr<grpc::ClientContext> Cluster::Context(const std::string& token,
                                                      absl::Duration timeout) const {
  auto context = std::make_unique<grpc::ClientContext>();
  if (!token.empty()) context->AddMetadata("authorization", absl::StrCat("Bearer ", token));
  context->set_deadline(absl::ToChronoTime(absl::Now() + timeout));
  return context;
}

v1::Job Cluster::Submit(const std::string& kind, const std::string& params_json,
                        std::vector<std::string> depends_on) {
  v1::SubmitJobRequest request;
  request.set_kind(kind);
  google::protobuf::Struct params;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(params_json, &params).ok());
  request.mutable_params()->PackFrom(params);
  for (const std::string& dep : depends_on) request.add_depends_on(dep);
  request.set_queue_unserved(true);
  v1::SubmitJobResponse response;
  grpc::Status status = Jobs()->Submit(Context().get(), request, &response);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return response.job();
}

std::string Cluster::Upload(const std::string& name, const std::string& data) {
  v1::BlobInfo info;
  auto context = Context();
  auto writer = Data()->Upload(context.get(), &info);
  v1::UploadRequest header;
  header.mutable_header()->set_name(name);
  header.mutable_header()->set_size_bytes(static_cast<int64_t>(data.size()));
  header.mutable_header()->set_sha256_hex(Sha256::HexOf(data));
  writer->Write(header);
  for (size_t at = 0; at < data.size(); at += 1 << 20) {
    v1::UploadRequest chunk;
    chunk.set_chunk(data.substr(at, 1 << 20));
    writer->Write(chunk);
  }
  writer->WritesDone();
  EXPECT_TRUE(writer->Finish().ok());
  return info.id();
}

std::string Cluster::Download(const std::string& blob_id, const std::string& token) {
  v1::DownloadRequest request;
  request.set_blob_id(blob_id);
  auto context = Context(token);
  auto reader = Data(token)->Download(context.get(), request);
  std::string data;
  v1::DownloadChunk chunk;
  while (reader->Read(&chunk)) data += chunk.data();
  EXPECT_TRUE(reader->Finish().ok());
  return data;
}

bool Cluster::WaitForKind(const std::string& kind, absl::Duration timeout) {
  auto health = grpc::health::v1::Health::NewStub(Channel("").channel());
  grpc::health::v1::HealthCheckRequest request;
  request.set_service("scanforge.kind." + kind);
  const absl::Time give_up = absl::Now() + timeout;
  while (absl::Now() < give_up) {
    grpc::health::v1::HealthCheckResponse response;
    if (health->Check(Context("").get(), request, &response).ok() &&
        response.status() == grpc::health::v1::HealthCheckResponse::SERVING) {
      return true;
    }
    absl::SleepFor(absl::Milliseconds(25));
  }
  return false;
}

v1::Job Cluster::Get(const std::string& job_id) {
  v1::GetJobRequest request;
  request.set_id(job_id);
  v1::Job job;
  grpc::Status status = Jobs()->Get(Context().get(), request, &job);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return job;
}

v1::Job Cluster::WaitFor(const std::string& job_id, const std::function<bool(const v1::Job&)>& done,
                         absl::Duration timeout) {
  const absl::Time give_up = absl::Now() + timeout;
  v1::Job job;
  while (absl::Now() < give_up) {
    job = Get(job_id);
    if (done(job)) return job;
    absl::SleepFor(absl::Milliseconds(25));
  }
  ADD_FAILURE() << "timed out waiting on job " << job_id << ", last seen: " << job.DebugString()
                << "\ngateway log:\n"
                << ReadLog(*gateway_);
  return job;
}

std::string Cluster::ReadLog(const Process& process) const {
  absl::StatusOr<std::string> log = ReadFileToString(process.log_path(), "log");
  return log.ok() ? *log : "";
}

bool IsDone(const v1::Job& job) {
  return job.state() == v1::SUCCEEDED || job.state() == v1::FAILED || job.state() == v1::CANCELLED;
}

}  // namespace scanforge
