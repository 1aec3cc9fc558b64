#ifndef SCANFORGE_COMMON_STORE_PROTO_CONVERT_H_
#define SCANFORGE_COMMON_STORE_PROTO_CONVERT_H_

#include "absl/status/statusor.h"
#include "common/store/store.h"
#include "scanforge/v1/data.pb.h"
#include "scanforge/v1/store.pb.h"

namespace scanforge {

// The store's plain structs and their wire forms.
v1::BlobInfo ToProto(const BlobInfo& info);
BlobInfo FromProto(const v1::BlobInfo& proto);
v1::Family ToProto(Family family);
absl::StatusOr<Family> FromProto(v1::Family family);
v1::StoreWrite ToProto(const StoreWrite& write);
absl::StatusOr<StoreWrite> FromProto(const v1::StoreWrite& proto);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_STORE_PROTO_CONVERT_H_
