#include "common/jobs/service_registry.h"

#include <algorithm>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace scanforge {

absl::StatusOr<ServiceRegistry> ServiceRegistry::Create(std::vector<ServiceDefinition> services) {
  std::set<std::string> names, kinds;
  for (const ServiceDefinition& service : services) {
    if (service.name.empty() || !names.insert(service.name).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("service name '", service.name, "' empty or defined twice"));
    }
    for (const JobKind& kind : service.kinds) {
      if (!kinds.insert(kind.kind).second) {
        return absl::InvalidArgumentError(absl::StrCat("job kind '", kind.kind, "' defined twice"));
      }
      if (!kind.run || kind.params == nullptr) {
        return absl::InvalidArgumentError(
            absl::StrCat("job kind '", kind.kind, "': no handler or no params message"));
      }
    }
  }
  ServiceRegistry registry;
  registry.services_ = std::move(services);
  return registry;
}

absl::StatusOr<std::vector<std::string>> ServiceRegistry::KindsOf(
    const std::vector<std::string>& services) const {
  const std::set<std::string> wanted(services.begin(), services.end());
  const std::vector<std::string> known = service_names();
  for (const std::string& service : wanted) {
    if (std::find(known.begin(), known.end(), service) == known.end()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--services: unknown service '", service, "' (known: ", absl::StrJoin(known, ", "), ")"));
    }
  }
  std::vector<std::string> kinds;
  for (const ServiceDefinition& service : services_) {
    if (!wanted.empty() && !wanted.contains(service.name)) continue;
    for (const JobKind& kind : service.kinds) kinds.push_back(kind.kind);
  }
  return kinds;
}

std::vector<const ServiceDefinition*> ServiceRegistry::Hosted(
    const std::vector<std::string>& services) const {
  std::vector<const ServiceDefinition*> hosted;
  for (const ServiceDefinition& service : services_) {
    if (services.empty() ||
        std::find(services.begin(), services.end(), service.name) != services.end()) {
      hosted.push_back(&service);
    }
  }
  return hosted;
}

const JobKind* ServiceRegistry::FindKind(const std::string& kind) const {
  for (const ServiceDefinition& service : services_) {
    for (const JobKind& entry : service.kinds) {
      if (entry.kind == kind) return &entry;
    }
  }
  return nullptr;
}

const JobHandler* ServiceRegistry::Find(const std::string& kind) const {
  const JobKind* entry = FindKind(kind);
  return entry == nullptr ? nullptr : &entry->run;
}

std::vector<std::string> ServiceRegistry::service_names() const {
  std::vector<std::string> names;
  for (const ServiceDefinition& service : services_) names.push_back(service.name);
  return names;
}

std::vector<std::string> ServiceRegistry::kinds() const {
  std::vector<std::string> kinds;
  for (const ServiceDefinition& service : services_) {
    for (const JobKind& kind : service.kinds) kinds.push_back(kind.kind);
  }
  return kinds;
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
