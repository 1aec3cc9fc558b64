#include "tools/simulate/label_file.h"

#include "absl/strings/str_cat.h"

namespace scanforge::simulate {
namespace {

constexpr uint64_t kCountsOffset = 12;  // after the magic and the version

}  // namespace

absl::StatusOr<std::unique_ptr<LabelFileSink>> LabelFileSink::Create(const std::string& path) {
  absl::StatusOr<std::unique_ptr<BinaryFile>> file = BinaryFile::Create(path);
  if (!file.ok()) return file.status();
  const uint8_t zeros[kLabelFileHeaderBytes - sizeof kLabelFileMagic - sizeof(uint32_t)] = {};
  if (absl::Status s = (*file)->Write(kLabelFileMagic, sizeof kLabelFileMagic); !s.ok()) return s;
  if (absl::Status s = (*file)->WriteValue(kLabelFileVersion); !s.ok()) return s;
  if (absl::Status s = (*file)->Write(zeros, sizeof zeros); !s.ok()) return s;
  return std::unique_ptr<LabelFileSink>(new LabelFileSink(std::move(*file)));
}

absl::Status LabelFileSink::BeginScan(const ScanInfo&) {
  ++scans_;
  return absl::OkStatus();
}

absl::Status LabelFileSink::Write(const PointBlock& block, absl::Span<const uint8_t> labels) {
  if (labels.size() != block.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat(file_->path(), ": ", labels.size(), " labels for ", block.size(), " points"));
  }
  points_ += labels.size();
  return file_->Write(labels.data(), labels.size());
}

absl::Status LabelFileSink::Finish() {
  if (absl::Status s = file_->Patch(kCountsOffset, &scans_, sizeof scans_); !s.ok()) return s;
  if (absl::Status s = file_->Patch(kCountsOffset + sizeof scans_, &points_, sizeof points_);
      !s.ok()) {
    return s;
  }
  return file_->Close();
}

}  // namespace scanforge::simulate
