// A scanforge worker with test-only job kinds, for the integration tests.
//   test.steps: params Struct {steps, step_ms}; reports progress each step, honours stop
//     requests, writes result out.txt ("<job id> attempt <n>") and a commit record
//     surveys/test/<job id>.
//   test.fail: params Struct {retryable}; fails with UNAVAILABLE or INVALID_ARGUMENT.
#include <google/protobuf/struct.pb.h>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "worker/worker_main.h"

namespace scanforge {
namespace {

double Number(const google::protobuf::Struct& params, const std::string& name, double fallback) {
  auto it = params.fields().find(name);
  return it == params.fields().end() ? fallback : it->second.number_value();
}

absl::Status RunSteps(JobContext& context) {
  absl::StatusOr<google::protobuf::Struct> params = context.Params<google::protobuf::Struct>();
  if (!params.ok()) return params.status();
  const int steps = static_cast<int>(Number(*params, "steps", 3));
  const int step_ms = static_cast<int>(Number(*params, "step_ms", 50));
  for (int i = 0; i < steps; ++i) {
    if (absl::Status stop = context.CheckStop(); !stop.ok()) return stop;
    absl::SleepFor(absl::Milliseconds(step_ms));
    context.SetProgress("steps", static_cast<double>(i + 1) / steps,
                        absl::StrCat("step ", i + 1, " of ", steps));
  }
  const std::string out = absl::StrCat(context.job().id(), " attempt ", context.job().attempt());
  if (absl::Status s = context.AddResult("out.txt", "text/plain", out).status(); !s.ok()) return s;
  context.AddCommitWrite(
      StoreWrite{Family::kSurveys, absl::StrCat("test/", context.job().id()), out, false});
  return absl::OkStatus();
}

absl::Status RunFail(JobContext& context) {
  absl::StatusOr<google::protobuf::Struct> params = context.Params<google::protobuf::Struct>();
  if (!params.ok()) return params.status();
  if (Number(*params, "retryable", 0) != 0) return absl::UnavailableError("transient failure");
  return absl::InvalidArgumentError("bad input");
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) {
  const google::protobuf::Descriptor* params = google::protobuf::Struct::descriptor();
  absl::StatusOr<scanforge::ServiceRegistry> registry = scanforge::ServiceRegistry::Create(
      {{.name = "test",
        .summary = "test-only job kinds",
        .kinds = {{.kind = "test.steps", .params = params, .run = scanforge::RunSteps},
                  {.kind = "test.fail", .params = params, .run = scanforge::RunFail}},
        .command = std::nullopt}});
  if (!registry.ok()) return 2;
  return scanforge::RunWorkerMain(argc, argv, *registry);
}
