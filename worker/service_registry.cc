#include "worker/service_registry.h"

#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace scanforge {

absl::Status ServiceRegistry::Register(const std::string& service, const std::string& kind,
                                       JobHandler handler) {
  if (!kinds_.emplace(kind, Entry{service, std::move(handler)}).second) {
    return absl::InvalidArgumentError(absl::StrCat("job kind '", kind, "' registered twice"));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<std::string>> ServiceRegistry::KindsOf(
    const std::vector<std::string>& services) const {
  std::set<std::string> wanted(services.begin(), services.end());
  for (const std::string& service : wanted) {
    bool known = false;
    for (const auto& [kind, entry] : kinds_) known = known || entry.service == service;
    if (!known) {
      return absl::InvalidArgumentError(
          absl::StrCat("--services: unknown service '", service,
                       "' (known: ", absl::StrJoin(this->services(), ", "), ")"));
    }
  }
  std::vector<std::string> kinds;
  for (const auto& [kind, entry] : kinds_) {
    if (wanted.empty() || wanted.contains(entry.service)) kinds.push_back(kind);
  }
  return kinds;
}

const JobHandler* ServiceRegistry::Find(const std::string& kind) const {
  auto it = kinds_.find(kind);
  return it == kinds_.end() ? nullptr : &it->second.handler;
}

std::vector<std::string> ServiceRegistry::services() const {
  std::set<std::string> names;
  for (const auto& [kind, entry] : kinds_) names.insert(entry.service);
  return std::vector<std::string>(names.begin(), names.end());
}

bool IsRetryable(const absl::Status& status) {
  switch (status.code()) {
    case absl::StatusCode::kInvalidArgument:
    case absl::StatusCode::kNotFound:
    case absl::StatusCode::kFailedPrecondition:
    case absl::StatusCode::kOutOfRange:
    case absl::StatusCode::kDataLoss:
    case absl::StatusCode::kUnimplemented:
    case absl::StatusCode::kPermissionDenied:
      return false;
    default:
      return true;
  }
}

}  // namespace scanforge
