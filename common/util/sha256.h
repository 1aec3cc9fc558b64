#ifndef SCANFORGE_COMMON_UTIL_SHA256_H_
#define SCANFORGE_COMMON_UTIL_SHA256_H_

#include <memory>
#include <string>

#include "absl/strings/string_view.h"

namespace scanforge {

// Incremental SHA-256; Finish() returns the lower-case hex digest.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void Update(absl::string_view data);
  std::string FinishHex();

  static std::string HexOf(absl::string_view data);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_UTIL_SHA256_H_
