#ifndef SCANFORGE_SERVICES_SCANPLAN_PLAN_MONITOR_H_
#define SCANFORGE_SERVICES_SCANPLAN_PLAN_MONITOR_H_

#include <functional>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace scanforge {

// How a planning run reports its phases and learns that it should stop (a cancelled job).
struct PlanMonitor {
  std::function<void(absl::string_view phase, double fraction, const std::string& message)>
      progress;
  std::function<absl::Status()> check_stop;

  void Progress(absl::string_view phase, double fraction, const std::string& message = "") const {
    if (progress) progress(phase, fraction, message);
  }
  absl::Status CheckStop() const { return check_stop ? check_stop() : absl::OkStatus(); }
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_PLAN_MONITOR_H_
