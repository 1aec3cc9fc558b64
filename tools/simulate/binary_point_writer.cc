#include "tools/simulate/binary_point_writer.h"

#include <cstdint>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "tools/simulate/binary_file.h"

namespace scanforge::simulate {
namespace {

constexpr char kMagic[8] = {'S', 'F', 'P', 'O', 'I', 'N', 'T', 'S'};
constexpr uint32_t kVersion = 1;
enum Record : uint32_t { kScanRecord = 1, kBlockRecord = 2, kEndRecord = 3 };

template <typename T>
void Append(std::string* out, const T& value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

class BinaryPointWriter : public PointWriter {
 public:
  explicit BinaryPointWriter(std::unique_ptr<BinaryFile> file) : file_(std::move(file)) {}

  absl::Status BeginScan(const ScanInfo& scan) override {
    fields_ = scan.fields;
    in_scan_ = true;
    const Eigen::Quaterniond& q = scan.pose.rotation;
    const Eigen::Vector3d& t = scan.pose.translation;
    const Eigen::Vector3d origin = scan.origin.value_or(Eigen::Vector3d::Zero());
    std::string record;
    Append(&record, kScanRecord);
    Append(&record, static_cast<uint32_t>(scan.name.size()));
    record += scan.name;
    for (const double v : {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()}) Append(&record, v);
    Append(&record, static_cast<uint8_t>(scan.origin.has_value()));
    for (const double v : {origin.x(), origin.y(), origin.z()}) Append(&record, v);
    Append(&record, scan.rows);
    Append(&record, scan.columns);
    Append(&record, scan.fields);
    return file_->Write(record.data(), record.size());
  }

  absl::Status Write(const PointBlock& block) override {
    if (!in_scan_) return absl::FailedPreconditionError("points before the first scan");
    if (block.fields != fields_) {
      return absl::InvalidArgumentError(absl::StrCat(file_->path(), ": block fields ", block.fields,
                                                     " differ from the scan's ", fields_));
    }
    const auto n = static_cast<uint32_t>(block.size());
    if (absl::Status s = file_->WriteValue(kBlockRecord); !s.ok()) return s;
    if (absl::Status s = file_->WriteValue(n); !s.ok()) return s;
    for (const std::vector<double>* axis : {&block.x, &block.y, &block.z}) {
      scratch_.assign(axis->begin(), axis->end());
      if (absl::Status s = WriteColumn(scratch_); !s.ok()) return s;
    }
    if (block.has(kFieldIntensity)) {
      if (absl::Status s = WriteColumn(block.intensity); !s.ok()) return s;
    }
    if (block.has(kFieldColor)) {
      for (const std::vector<uint8_t>* c : {&block.red, &block.green, &block.blue}) {
        if (absl::Status s = WriteColumn(*c); !s.ok()) return s;
      }
    }
    if (block.has(kFieldRowColumn)) {
      if (absl::Status s = WriteColumn(block.row); !s.ok()) return s;
      if (absl::Status s = WriteColumn(block.column); !s.ok()) return s;
    }
    if (block.has(kFieldClassification)) return WriteColumn(block.classification);
    return absl::OkStatus();
  }

  absl::Status Finish() override {
    if (absl::Status s = file_->WriteValue(kEndRecord); !s.ok()) return s;
    return file_->Close();
  }

 private:
  template <typename T>
  absl::Status WriteColumn(const std::vector<T>& column) {
    return file_->Write(column.data(), column.size() * sizeof(T));
  }

  std::unique_ptr<BinaryFile> file_;
  uint32_t fields_ = 0;
  bool in_scan_ = false;
  std::vector<float> scratch_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<PointWriter>> OpenBinaryPointWriter(const std::string& path) {
  absl::StatusOr<std::unique_ptr<BinaryFile>> file = BinaryFile::Create(path);
  if (!file.ok()) return file.status();
  const uint32_t reserved = 0;
  if (absl::Status s = (*file)->Write(kMagic, sizeof kMagic); !s.ok()) return s;
  if (absl::Status s = (*file)->WriteValue(kVersion); !s.ok()) return s;
  if (absl::Status s = (*file)->WriteValue(reserved); !s.ok()) return s;
  return std::unique_ptr<PointWriter>(new BinaryPointWriter(std::move(*file)));
}

}  // namespace scanforge::simulate
