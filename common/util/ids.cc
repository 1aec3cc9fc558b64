#include "common/util/ids.h"

#include <fstream>

#include "absl/random/random.h"
#include "absl/strings/escaping.h"
#include "absl/strings/str_format.h"
#include "absl/synchronization/mutex.h"

namespace scanforge {

std::string NewSortableId(absl::string_view prefix, int64_t now_ms) {
  static absl::Mutex mu(absl::kConstInit);
  static absl::BitGen* gen = new absl::BitGen();
  uint32_t random;
  {
    absl::MutexLock lock(&mu);
    random = absl::Uniform<uint32_t>(*gen);
  }
  return absl::StrFormat("%s%012x%08x", prefix, now_ms, random);
}

absl::StatusOr<std::string> RandomSecretHex() {
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  char bytes[16];
  if (!urandom.read(bytes, sizeof(bytes))) {
    return absl::InternalError("cannot read /dev/urandom for a new secret");
  }
  return absl::BytesToHexString(absl::string_view(bytes, sizeof(bytes)));
}

}  // namespace scanforge
