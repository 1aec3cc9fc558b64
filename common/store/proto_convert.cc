#include "common/store/proto_convert.h"

#include "absl/strings/str_cat.h"

namespace scanforge {

v1::BlobInfo ToProto(const BlobInfo& info) {
  v1::BlobInfo proto;
  proto.set_id(info.id);
  proto.set_name(info.name);
  proto.set_size_bytes(info.size_bytes);
  proto.set_sha256_hex(info.sha256_hex);
  proto.set_media_type(info.media_type);
  proto.set_created_ms(info.created_ms);
  proto.set_job_id(info.job_id);
  return proto;
}

BlobInfo FromProto(const v1::BlobInfo& proto) {
  BlobInfo info;
  info.id = proto.id();
  info.name = proto.name();
  info.size_bytes = proto.size_bytes();
  info.sha256_hex = proto.sha256_hex();
  info.media_type = proto.media_type();
  info.created_ms = proto.created_ms();
  info.job_id = proto.job_id();
  return info;
}

v1::Family ToProto(Family family) {
  switch (family) {
    case Family::kSurveys:
      return v1::SURVEYS;
    case Family::kScans:
      return v1::SCANS;
    case Family::kTiles:
      return v1::TILES;
    case Family::kResults:
      return v1::RESULTS;
  }
  return v1::FAMILY_UNSPECIFIED;
}

absl::StatusOr<Family> FromProto(v1::Family family) {
  switch (family) {
    case v1::SURVEYS:
      return Family::kSurveys;
    case v1::SCANS:
      return Family::kScans;
    case v1::TILES:
      return Family::kTiles;
    case v1::RESULTS:
      return Family::kResults;
    default:
      return absl::InvalidArgumentError(absl::StrCat("family: unknown value ", family));
  }
}

v1::StoreWrite ToProto(const StoreWrite& write) {
  v1::StoreWrite proto;
  proto.set_family(ToProto(write.family));
  proto.set_key(write.key);
  proto.set_value(write.value);
  proto.set_delete_(write.erase);
  return proto;
}

absl::StatusOr<StoreWrite> FromProto(const v1::StoreWrite& proto) {
  absl::StatusOr<Family> family = FromProto(proto.family());
  if (!family.ok()) return family.status();
  return StoreWrite{*family, proto.key(), proto.value(), proto.delete_()};
}

}  // namespace scanforge
