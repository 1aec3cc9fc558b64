#include "services/ingest/export.h"

namespace scanforge {
namespace {

Pose FromProto(const v1::Pose& pose) {
  Pose out;
  if (pose.has_rotation()) {
    out.rotation = Eigen::Quaterniond(pose.rotation().w(), pose.rotation().x(), pose.rotation().y(),
                                      pose.rotation().z());
  }
  out.translation =
      Eigen::Vector3d(pose.translation().x(), pose.translation().y(), pose.translation().z());
  return out;
}

// Sets the class of every point of `block` (world coordinates) of `scan` from `mask`.
void Classify(const PointMask& mask, uint32_t scan, PointBlock& block) {
  if (!block.has(kFieldClassification)) {
    block.classification.assign(block.size(), kUnclassifiedClass);
    block.fields |= kFieldClassification;
  }
  for (size_t i = 0; i < block.size(); ++i) {
    switch (mask.Classify(scan, block.x[i], block.y[i], block.z[i])) {
      case Exclusion::kNone:
        break;
      case Exclusion::kCleaned:
        block.classification[i] = kCleanedClass;
        break;
      case Exclusion::kMoving:
        block.classification[i] = kMovingClass;
        break;
    }
  }
}

}  // namespace

absl::StatusOr<uint64_t> ExportSurvey(const SurveyReader& survey, PointWriter& writer,
                                      const std::function<absl::Status(double fraction)>& progress,
                                      const ExportOptions& options) {
  const uint64_t total = std::max<uint64_t>(1, survey.record().point_count());
  uint64_t written = 0;
  for (uint32_t index = 0; index < survey.record().scan_count(); ++index) {
    absl::StatusOr<v1::ScanRecord> record = survey.Scan(index);
    if (!record.ok()) return record.status();
    ScanInfo info;
    info.name = record->name();
    info.guid = record->guid();
    info.pose = FromProto(record->pose());
    if (record->has_origin()) {
      info.origin =
          Eigen::Vector3d(record->origin().x(), record->origin().y(), record->origin().z());
    }
    info.point_count = record->point_count();
    info.fields =
        record->fields() | (options.classify_exclusions ? uint32_t{kFieldClassification} : 0u);
    info.rows = record->rows();
    info.columns = record->columns();
    if (absl::Status s = writer.BeginScan(info); !s.ok()) return s;
    // Tiles hold world coordinates; the scan's frame is what the writer expects.
    const Eigen::Quaterniond inverse = info.pose.rotation.normalized().conjugate();
    absl::Status status = survey.ReadScan(index, [&](const PointBlock& world) {
      PointBlock local = world;
      if (options.classify_exclusions) Classify(survey.mask(), index, local);
      for (size_t i = 0; i < local.size(); ++i) {
        const Eigen::Vector3d p =
            inverse * (Eigen::Vector3d(world.x[i], world.y[i], world.z[i]) - info.pose.translation);
        local.x[i] = p.x();
        local.y[i] = p.y();
        local.z[i] = p.z();
      }
      written += local.size();
      if (absl::Status s = progress(static_cast<double>(written) / total); !s.ok()) return s;
      return writer.Write(local);
    });
    if (!status.ok()) return status;
  }
  if (absl::Status s = writer.Finish(); !s.ok()) return s;
  return written;
}

}  // namespace scanforge
