#include "common/formats/e57/e57_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "absl/random/random.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/formats/e57/byte_order.h"
#include "common/formats/e57/compressed_vector_writer.h"
#include "common/formats/e57/e57_model.h"
#include "common/formats/e57/paged_file.h"

namespace scanforge {
namespace {

using e57::CompressedVectorWriter;
using e57::E57Scan;
using e57::Encoding;
using e57::FieldCodec;
using e57::PagedWriter;
using e57::PrototypeField;
using e57::Range;

constexpr size_t kFileHeaderSize = 48;
constexpr uint32_t kWrittenFields = kFieldIntensity | kFieldColor | kFieldRowColumn;

// The prototype's fields in the order the writer lays them out.
enum Field { kX, kY, kZ, kState, kIntensity, kRed, kGreen, kBlue, kRow, kColumn };

std::string NewGuid() {
  absl::BitGen random;
  const uint64_t hi = absl::Uniform<uint64_t>(random);
  const uint64_t lo = absl::Uniform<uint64_t>(random);
  // Laid out as a version 4 (random) UUID, the form E57 guids usually take.
  return absl::StrFormat("{%08x-%04x-4%03x-%04x-%012x}", hi >> 32, (hi >> 16) & 0xffff, hi & 0xfff,
                         0x8000 | ((lo >> 48) & 0x3fff), lo & 0xffffffffffff);
}

double GpsSecondsNow() {
  // GPS time counts from 1980-01-06 and, unlike Unix time, counts the 18 leap seconds since.
  return absl::ToDoubleSeconds(absl::Now() - absl::FromUnixSeconds(315964800)) + 18;
}

class E57Writer final : public PointWriter {
 public:
  E57Writer(std::string path, const E57WriterOptions& options, std::unique_ptr<PagedWriter> file)
      : path_(std::move(path)), options_(options), file_(std::move(file)) {}

  ~E57Writer() override {
    if (finished_) return;
    file_.reset();
    unlink(partial_path().c_str());
  }

  absl::Status BeginScan(const ScanInfo& scan) override {
    if (absl::Status s = Usable(); !s.ok()) return s;
    if (vector_ != nullptr) {
      if (absl::Status s = EndScan(); !s.ok()) return Fail(s);
    }
    const Pose& pose = scan.pose;
    if (!pose.rotation.coeffs().allFinite() || !pose.translation.allFinite() ||
        !(pose.rotation.norm() > 1e-9)) {
      return Fail(absl::InvalidArgumentError(
          absl::StrCat(path_, ": scan \"", scan.name, "\": the pose is not a finite rotation")));
    }
    E57Scan e;
    e.name = scan.name;
    e.guid = scan.guid.empty() ? NewGuid() : scan.guid;
    e.pose.rotation = pose.rotation.normalized();
    e.pose.translation = pose.translation;
    fields_ = scan.fields & kWrittenFields;
    std::fill(std::begin(prototype_index_), std::end(prototype_index_), -1);

    FieldCodec coordinate;
    switch (options_.coordinates) {
      case E57WriterOptions::Coordinates::kFloat:
        coordinate.encoding = Encoding::kFloat;
        break;
      case E57WriterOptions::Coordinates::kDouble:
        coordinate.encoding = Encoding::kDouble;
        break;
      case E57WriterOptions::Coordinates::kScaledInteger:
        // Bounds fixed before any point is seen: packets are written as points arrive.
        coordinate.encoding = Encoding::kScaledInteger;
        coordinate.minimum = std::numeric_limits<int32_t>::min();
        coordinate.maximum = std::numeric_limits<int32_t>::max();
        coordinate.scale = options_.scale;
        break;
    }
    const auto add = [&](Field field, const char* name, FieldCodec codec,
                         std::optional<Range> declared = std::nullopt) {
      prototype_index_[field] = static_cast<int>(e.prototype.size());
      e.prototype.push_back(PrototypeField{name, false, codec, declared});
    };
    const auto integer = [](int64_t maximum) { return FieldCodec{Encoding::kInteger, 0, maximum}; };
    add(kX, "cartesianX", coordinate);
    add(kY, "cartesianY", coordinate);
    add(kZ, "cartesianZ", coordinate);
    // Every point written is valid, but readers (the Rust e57 crate among them) look for it.
    add(kState, "cartesianInvalidState", integer(2));
    if ((fields_ & kFieldIntensity) != 0) {
      add(kIntensity, "intensity", FieldCodec{Encoding::kFloat}, Range{0, 1});
      e.intensity_limits = Range{0, 1};
    }
    if ((fields_ & kFieldColor) != 0) {
      add(kRed, "colorRed", integer(255));
      add(kGreen, "colorGreen", integer(255));
      add(kBlue, "colorBlue", integer(255));
      for (auto& limits : e.color_limits) limits = Range{0, 255};
    }
    if ((fields_ & kFieldRowColumn) != 0) {
      // The grid size, when the scan gives it, bounds the indices and so their bits.
      row_maximum_ = scan.rows > 0 ? scan.rows - 1 : std::numeric_limits<int32_t>::max();
      column_maximum_ = scan.columns > 0 ? scan.columns - 1 : std::numeric_limits<int32_t>::max();
      add(kRow, "rowIndex", integer(row_maximum_));
      add(kColumn, "columnIndex", integer(column_maximum_));
      if (scan.rows > 0) e.row_maximum = row_maximum_;
      if (scan.columns > 0) e.column_maximum = column_maximum_;
      observed_row_ = observed_column_ = -1;
    }
    std::vector<FieldCodec> codecs;
    for (const PrototypeField& field : e.prototype) codecs.push_back(field.codec);
    absl::StatusOr<std::unique_ptr<CompressedVectorWriter>> vector =
        CompressedVectorWriter::Begin(file_.get(), std::move(codecs));
    if (!vector.ok()) return Fail(vector.status());
    vector_ = *std::move(vector);
    bounds_.fill(
        Range{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
    scans_.push_back(std::move(e));
    return absl::OkStatus();
  }

  absl::Status Write(const PointBlock& block) override {
    if (absl::Status s = Usable(); !s.ok()) return s;
    if (vector_ == nullptr) {
      return Fail(absl::FailedPreconditionError(absl::StrCat(path_, ": Write before BeginScan")));
    }
    if (absl::Status s = CheckBlock(block); !s.ok()) return Fail(s);
    const size_t chunk = vector_->chunk_records();
    for (size_t start = 0; start < block.size(); start += chunk) {
      const size_t n = std::min(chunk, block.size() - start);
      if (absl::Status s = CheckChunk(block, start, n); !s.ok()) return Fail(s);
      if (absl::Status s = PutChunk(block, start, n); !s.ok()) return Fail(s);
    }
    return absl::OkStatus();
  }

  absl::Status Finish() override {
    if (absl::Status s = Usable(); !s.ok()) return s;
    if (absl::Status s = WriteRest(); !s.ok()) return Fail(s);
    if (std::rename(partial_path().c_str(), path_.c_str()) != 0) {
      return Fail(absl::InternalError(
          absl::StrCat(path_, ": cannot rename ", partial_path(), ": ", std::strerror(errno))));
    }
    finished_ = true;
    return absl::OkStatus();
  }

 private:
  std::string partial_path() const { return path_ + ".partial"; }

  // After a failure (part of a block may be packed) nothing more goes in and Finish() never
  // names the file.
  absl::Status Usable() const {
    if (!failed_.ok()) return failed_;
    if (finished_) return absl::FailedPreconditionError(absl::StrCat(path_, ": already finished"));
    return absl::OkStatus();
  }
  absl::Status Fail(absl::Status status) {
    failed_ = status;
    return status;
  }

  std::string Where(size_t point) const {
    return absl::StrCat(path_, ": scan \"", scans_.back().name, "\" point ",
                        vector_->record_count() + point, ": ");
  }

  absl::Status CheckBlock(const PointBlock& block) const {
    if ((block.fields & fields_) != fields_) {
      return absl::InvalidArgumentError(absl::StrCat(path_, ": scan \"", scans_.back().name,
                                                     "\": a block lacks fields the scan declared"));
    }
    const size_t n = block.size();
    bool sizes_agree = block.y.size() == n && block.z.size() == n;
    if ((fields_ & kFieldIntensity) != 0) sizes_agree &= block.intensity.size() == n;
    if ((fields_ & kFieldColor) != 0) {
      sizes_agree &= block.red.size() == n && block.green.size() == n && block.blue.size() == n;
    }
    if ((fields_ & kFieldRowColumn) != 0) {
      sizes_agree &= block.row.size() == n && block.column.size() == n;
    }
    if (!sizes_agree) {
      return absl::InvalidArgumentError(
          absl::StrCat(path_, ": scan \"", scans_.back().name, "\": block columns differ in size"));
    }
    return absl::OkStatus();
  }

  // Everything a point can get wrong, before any of the chunk is packed.
  absl::Status CheckChunk(const PointBlock& block, size_t start, size_t n) const {
    const bool scaled = options_.coordinates == E57WriterOptions::Coordinates::kScaledInteger;
    const double reach = static_cast<double>(std::numeric_limits<int32_t>::max()) * options_.scale;
    for (size_t i = start; i < start + n; ++i) {
      const double p[3] = {block.x[i], block.y[i], block.z[i]};
      for (double v : p) {
        if (!std::isfinite(v)) {
          return absl::InvalidArgumentError(
              absl::StrCat(Where(i), "coordinate ", v, " is not finite"));
        }
        if (scaled && std::abs(v) > reach) {
          return absl::OutOfRangeError(
              absl::StrCat(Where(i), "coordinate ", v, " is beyond the +-", reach,
                           " m that 32-bit integers reach at scale ", options_.scale,
                           ": use a coarser scale or float coordinates"));
        }
      }
      if ((fields_ & kFieldIntensity) != 0 &&
          !(block.intensity[i] >= 0.0f && block.intensity[i] <= 1.0f)) {
        return absl::InvalidArgumentError(
            absl::StrCat(Where(i), "intensity ", block.intensity[i], " is not in [0, 1]"));
      }
      if ((fields_ & kFieldRowColumn) != 0 &&
          (block.row[i] < 0 || block.row[i] > row_maximum_ || block.column[i] < 0 ||
           block.column[i] > column_maximum_)) {
        return absl::InvalidArgumentError(absl::StrCat(
            Where(i), "row/column (", block.row[i], ", ", block.column[i],
            ") is outside the scan's grid of ", row_maximum_ + 1, " x ", column_maximum_ + 1));
      }
    }
    return absl::OkStatus();
  }

  absl::Status PutChunk(const PointBlock& block, size_t start, size_t n) {
    const std::vector<double>* axes[3] = {&block.x, &block.y, &block.z};
    for (int a = 0; a < 3; ++a) {
      e57::BitPacker& packer = vector_->field(prototype_index_[kX + a]);
      Range& bounds = bounds_[a];
      for (size_t i = start; i < start + n; ++i) {
        double stored = (*axes[a])[i];  // becomes the value a reader will get back
        switch (options_.coordinates) {
          case E57WriterOptions::Coordinates::kScaledInteger: {
            const int64_t raw = std::llround(stored / options_.scale);
            packer.PutInteger(raw);
            stored = static_cast<double>(raw) * options_.scale;
            break;
          }
          case E57WriterOptions::Coordinates::kFloat:
            stored = static_cast<float>(stored);
            packer.PutFloat(stored);
            break;
          case E57WriterOptions::Coordinates::kDouble:
            packer.PutFloat(stored);
            break;
        }
        bounds.minimum = std::min(bounds.minimum, stored);
        bounds.maximum = std::max(bounds.maximum, stored);
      }
    }
    e57::BitPacker& state = vector_->field(prototype_index_[kState]);
    for (size_t i = 0; i < n; ++i) state.PutInteger(0);
    if ((fields_ & kFieldIntensity) != 0) {
      e57::BitPacker& packer = vector_->field(prototype_index_[kIntensity]);
      for (size_t i = start; i < start + n; ++i) packer.PutFloat(block.intensity[i]);
    }
    if ((fields_ & kFieldColor) != 0) {
      const std::vector<uint8_t>* channels[3] = {&block.red, &block.green, &block.blue};
      for (int c = 0; c < 3; ++c) {
        e57::BitPacker& packer = vector_->field(prototype_index_[kRed + c]);
        for (size_t i = start; i < start + n; ++i) packer.PutInteger((*channels[c])[i]);
      }
    }
    if ((fields_ & kFieldRowColumn) != 0) {
      e57::BitPacker& rows = vector_->field(prototype_index_[kRow]);
      e57::BitPacker& columns = vector_->field(prototype_index_[kColumn]);
      for (size_t i = start; i < start + n; ++i) {
        rows.PutInteger(block.row[i]);
        columns.PutInteger(block.column[i]);
        observed_row_ = std::max<int64_t>(observed_row_, block.row[i]);
        observed_column_ = std::max<int64_t>(observed_column_, block.column[i]);
      }
    }
    return vector_->EndChunk(n);
  }

  absl::Status EndScan() {
    absl::StatusOr<uint64_t> offset = vector_->Finish();
    if (!offset.ok()) return offset.status();
    E57Scan& e = scans_.back();
    e.section_offset = *offset;
    e.record_count = vector_->record_count();
    if (e.record_count > 0) {
      e.cartesian_bounds = bounds_;
      if ((fields_ & kFieldRowColumn) != 0) {
        if (!e.row_maximum.has_value()) e.row_maximum = observed_row_;
        if (!e.column_maximum.has_value()) e.column_maximum = observed_column_;
      }
    }
    vector_.reset();
    return absl::OkStatus();
  }

  absl::Status WriteRest() {
    if (vector_ != nullptr) {
      if (absl::Status s = EndScan(); !s.ok()) return s;
    }
    const std::string xml = e57::RenderE57Xml(scans_, NewGuid(), GpsSecondsNow());
    const uint64_t xml_offset = file_->logical_size();
    if (absl::Status s = file_->Append(xml); !s.ok()) return s;
    char header[kFileHeaderSize] = {};
    std::memcpy(header, "ASTM-E57", 8);
    e57::StoreLittle<uint32_t>(header + 8, 1);  // version 1.0
    e57::StoreLittle<uint32_t>(header + 12, 0);
    e57::StoreLittle<uint64_t>(header + 16, file_->physical_size_when_closed());
    e57::StoreLittle<uint64_t>(header + 24, e57::LogicalToPhysical(xml_offset));
    e57::StoreLittle<uint64_t>(header + 32, xml.size());
    e57::StoreLittle<uint64_t>(header + 40, e57::kPageSize);
    if (absl::Status s = file_->Patch(0, header); !s.ok()) return s;
    return file_->Close();
  }

  std::string path_;
  E57WriterOptions options_;
  std::unique_ptr<PagedWriter> file_;
  absl::Status failed_;
  bool finished_ = false;
  std::vector<E57Scan> scans_;  // finished ones, then the one being written

  // The scan being written.
  std::unique_ptr<CompressedVectorWriter> vector_;
  uint32_t fields_ = 0;
  int prototype_index_[kColumn + 1];
  std::array<Range, 3> bounds_;
  int64_t row_maximum_ = 0, column_maximum_ = 0;  // declared
  int64_t observed_row_ = -1, observed_column_ = -1;
};

}  // namespace

absl::StatusOr<std::unique_ptr<PointWriter>> OpenE57Writer(const std::string& path,
                                                           const E57WriterOptions& options) {
  if (options.coordinates == E57WriterOptions::Coordinates::kScaledInteger &&
      !(std::isfinite(options.scale) && options.scale > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": scale ", options.scale, " must be positive and finite"));
  }
  absl::StatusOr<std::unique_ptr<PagedWriter>> file = PagedWriter::Create(path + ".partial");
  if (!file.ok()) return file.status();
  // The header's lengths and offsets are known last; Finish() patches them in.
  if (absl::Status s = (*file)->AppendZeros(kFileHeaderSize); !s.ok()) return s;
  return std::make_unique<E57Writer>(path, options, *std::move(file));
}

}  // namespace scanforge
