#include "common/formats/e57/e57_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "common/formats/e57/byte_order.h"
#include "common/formats/e57/compressed_vector_reader.h"
#include "common/formats/e57/e57_model.h"
#include "common/formats/e57/paged_file.h"
#include "common/formats/e57/xml_tree.h"

namespace scanforge {
namespace {

using e57::CompressedVectorReader;
using e57::E57Scan;
using e57::PagedReader;
using e57::Range;

constexpr size_t kFileHeaderSize = 48;
constexpr size_t kXmlChunk = 64 << 10;
constexpr uint64_t kMaxReserve = 1 << 20;

absl::Status Prefixed(const absl::Status& status, absl::string_view prefix) {
  return absl::Status(status.code(), absl::StrCat(prefix, status.message()));
}

struct XmlSection {
  uint64_t logical_offset = 0;
  uint64_t length = 0;
};

// The 48-byte header at the start of the first page (E2807 §7.2).
absl::StatusOr<XmlSection> ReadFileHeader(PagedReader& file) {
  char h[kFileHeaderSize];
  if (absl::Status s = file.Read(0, absl::MakeSpan(h)); !s.ok()) return s;
  if (std::memcmp(h, "ASTM-E57", 8) != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(file.name(), ": not an E57 file (no ASTM-E57 signature)"));
  }
  const uint32_t major = e57::LoadLittle<uint32_t>(h + 8);
  const uint32_t minor = e57::LoadLittle<uint32_t>(h + 12);
  const uint64_t physical_length = e57::LoadLittle<uint64_t>(h + 16);
  const uint64_t xml_offset = e57::LoadLittle<uint64_t>(h + 24);
  const uint64_t xml_length = e57::LoadLittle<uint64_t>(h + 32);
  const uint64_t page_size = e57::LoadLittle<uint64_t>(h + 40);
  if (major != 1) {
    return absl::UnimplementedError(
        absl::StrCat(file.name(), ": E57 version ", major, ".", minor, " is not supported"));
  }
  if (page_size != e57::kPageSize) {
    return absl::UnimplementedError(
        absl::StrCat(file.name(), ": page size ", page_size, " (only 1024 is defined)"));
  }
  if (physical_length != file.physical_size()) {
    return absl::InvalidArgumentError(absl::StrCat(file.name(), ": the header says the file has ",
                                                   physical_length, " bytes but it has ",
                                                   file.physical_size(), " (truncated?)"));
  }
  const std::optional<uint64_t> xml = e57::PhysicalToLogical(xml_offset);
  if (!xml.has_value() || xml_length == 0 || *xml > file.logical_size() ||
      xml_length > file.logical_size() - *xml) {
    return absl::InvalidArgumentError(absl::StrCat(file.name(), ": the XML section (offset ",
                                                   xml_offset, ", ", xml_length,
                                                   " bytes) is not inside the file"));
  }
  return XmlSection{*xml, xml_length};
}

absl::StatusOr<std::vector<E57Scan>> ReadScans(PagedReader& file, const XmlSection& xml) {
  e57::XmlTreeParser parser({"data3D"});
  std::string chunk;
  for (uint64_t done = 0; done < xml.length;) {
    chunk.resize(std::min<uint64_t>(kXmlChunk, xml.length - done));
    if (absl::Status s = file.Read(xml.logical_offset + done, absl::MakeSpan(chunk)); !s.ok()) {
      return s;
    }
    done += chunk.size();
    if (absl::Status s = parser.Feed(chunk, done == xml.length); !s.ok()) {
      return Prefixed(s, absl::StrCat(file.name(), ": XML section at byte offset ",
                                      e57::LogicalToPhysical(xml.logical_offset), ": "));
    }
  }
  absl::StatusOr<e57::XmlElement> root = parser.TakeRoot();
  if (!root.ok()) return Prefixed(root.status(), absl::StrCat(file.name(), ": "));
  absl::StatusOr<std::vector<E57Scan>> scans = e57::ParseE57Scans(*root);
  if (!scans.ok()) return Prefixed(scans.status(), absl::StrCat(file.name(), ": "));
  return scans;
}

// The columns a block is built from, by what they hold.
enum Column {
  kCoord0,
  kCoord1,
  kCoord2,
  kState,
  kIntensity,
  kRed,
  kGreen,
  kBlue,
  kRow,
  kCol,
  kColumns
};

// Where each column comes from in a scan's prototype (-1: absent) and how to normalise it.
struct Layout {
  bool spherical = false;
  std::array<int, kColumns> field;
  Range intensity;
  std::array<Range, 3> color;
};

Range LimitsOf(const std::optional<Range>& given, const e57::PrototypeField& field,
               Range fallback) {
  if (given.has_value()) return *given;
  if (field.declared.has_value()) return *field.declared;
  return fallback;
}

Layout MakeLayout(const E57Scan& scan) {
  Layout layout;
  layout.field.fill(-1);
  layout.spherical = e57::FindField(scan, "cartesianX") < 0 ||
                     e57::FindField(scan, "cartesianY") < 0 ||
                     e57::FindField(scan, "cartesianZ") < 0;
  const char* cartesian[] = {"cartesianX", "cartesianY", "cartesianZ", "cartesianInvalidState"};
  const char* spherical[] = {"sphericalRange", "sphericalAzimuth", "sphericalElevation",
                             "sphericalInvalidState"};
  for (int i = 0; i < 4; ++i) {
    layout.field[kCoord0 + i] = e57::FindField(scan, (layout.spherical ? spherical : cartesian)[i]);
  }
  layout.field[kIntensity] = e57::FindField(scan, "intensity");
  if (layout.field[kIntensity] >= 0) {
    layout.intensity =
        LimitsOf(scan.intensity_limits, scan.prototype[layout.field[kIntensity]], Range{0, 1});
  }
  const int red = e57::FindField(scan, "colorRed");
  const int green = e57::FindField(scan, "colorGreen");
  const int blue = e57::FindField(scan, "colorBlue");
  if (red >= 0 && green >= 0 && blue >= 0) {
    const int channels[3] = {red, green, blue};
    for (int c = 0; c < 3; ++c) {
      layout.field[kRed + c] = channels[c];
      layout.color[c] = LimitsOf(scan.color_limits[c], scan.prototype[channels[c]], Range{0, 255});
    }
  }
  const int row = e57::FindField(scan, "rowIndex");
  const int column = e57::FindField(scan, "columnIndex");
  if (row >= 0 && column >= 0) {
    layout.field[kRow] = row;
    layout.field[kCol] = column;
  }
  return layout;
}

// Where v lies between the limits, clamped to [0, 1]; 0 where it has no place (limits that
// are empty or not numbers, a NaN in a Float field).
double UnitOf(double v, const Range& r) {
  if (!(r.maximum > r.minimum)) return 0;
  const double unit = (v - r.minimum) / (r.maximum - r.minimum);
  if (!(unit > 0)) return 0;
  return std::min(unit, 1.0);
}

float NormaliseIntensity(double v, const Range& r) { return static_cast<float>(UnitOf(v, r)); }

uint8_t NormaliseColor(double v, const Range& r) {
  return static_cast<uint8_t>(UnitOf(v, r) * 255.0 + 0.5);
}

class E57Reader final : public PointReader {
 public:
  E57Reader(std::unique_ptr<ByteSource> source, std::unique_ptr<PagedReader> file,
            std::vector<E57Scan> scans)
      : source_(std::move(source)), file_(std::move(file)), scans_(std::move(scans)) {}

  absl::StatusOr<std::optional<ScanInfo>> NextScan() override {
    vector_.reset();
    if (next_scan_ >= scans_.size()) return std::nullopt;
    const size_t index = next_scan_++;
    const E57Scan& scan = scans_[index];
    ScanInfo info;
    info.name = scan.name.empty() ? absl::StrCat("scan ", index) : scan.name;
    prefix_ = absl::StrCat(file_->name(), ": data3D[", index, "] \"", info.name, "\": ");
    absl::StatusOr<std::unique_ptr<CompressedVectorReader>> vector =
        CompressedVectorReader::Open(file_.get(), scan);
    if (!vector.ok()) return Prefixed(vector.status(), prefix_);
    vector_ = *std::move(vector);
    layout_ = MakeLayout(scan);
    next_record_ = 0;
    record_count_ = scan.record_count;
    fields_ = 0;
    if (layout_.field[kIntensity] >= 0) fields_ |= kFieldIntensity;
    if (layout_.field[kRed] >= 0) fields_ |= kFieldColor;
    if (layout_.field[kRow] >= 0) fields_ |= kFieldRowColumn;

    info.guid = scan.guid;
    info.pose = scan.pose;
    info.origin = scan.pose.translation;
    info.point_count = scan.record_count;
    info.fields = fields_;
    if ((fields_ & kFieldRowColumn) != 0 && scan.row_maximum.has_value() &&
        scan.column_maximum.has_value() && *scan.row_maximum >= 0 &&
        *scan.row_maximum < INT32_MAX && *scan.column_maximum >= 0 &&
        *scan.column_maximum < INT32_MAX) {
      // Sized so that every index the scan uses is inside the grid.
      info.rows = *scan.row_maximum + 1;
      info.columns = *scan.column_maximum + 1;
    }
    return info;
  }

  absl::StatusOr<size_t> Read(size_t max_points, PointBlock* block) override {
    block->Reset(fields_);
    if (vector_ == nullptr) return 0;
    // Capped: a caller may ask for "everything" and a scan may have billions of points.
    block->Reserve(static_cast<size_t>(
        std::min<uint64_t>({max_points, record_count_ - next_record_, kMaxReserve})));
    const size_t step = vector_->records_per_step();
    for (auto& column : columns_) column.resize(step);
    size_t produced = 0;
    while (produced < max_points && next_record_ < record_count_) {
      const size_t n = static_cast<size_t>(
          std::min<uint64_t>({step, record_count_ - next_record_, max_points - produced}));
      for (int c = 0; c < kColumns; ++c) {
        if (layout_.field[c] < 0) continue;
        if (absl::Status s =
                vector_->ReadField(layout_.field[c], absl::MakeSpan(columns_[c].data(), n));
            !s.ok()) {
          return Prefixed(s, prefix_);
        }
      }
      absl::StatusOr<size_t> added = AddPoints(n, block);
      if (!added.ok()) return added.status();
      produced += *added;
      next_record_ += n;
    }
    return produced;
  }

 private:
  absl::Status RecordError(size_t i, absl::string_view message) const {
    return absl::InvalidArgumentError(
        absl::StrCat(prefix_, "record ", next_record_ + i, ": ", message));
  }

  // Appends the valid ones of the n decoded records.
  absl::StatusOr<size_t> AddPoints(size_t n, PointBlock* block) const {
    const bool has_state = layout_.field[kState] >= 0;
    size_t added = 0;
    for (size_t i = 0; i < n; ++i) {
      if (has_state) {
        const double state = columns_[kState][i];
        // 1 is a direction without a range and 2 no measurement: neither is a point.
        if (state == 1 || state == 2) continue;
        if (state != 0) {
          return RecordError(i, absl::StrCat("invalid state ", state, " (0, 1 or 2 expected)"));
        }
      }
      double x = columns_[kCoord0][i], y = columns_[kCoord1][i], z = columns_[kCoord2][i];
      if (layout_.spherical) {
        const double range = x, azimuth = y, elevation = z;
        x = range * std::cos(elevation) * std::cos(azimuth);
        y = range * std::cos(elevation) * std::sin(azimuth);
        z = range * std::sin(elevation);
      }
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        return RecordError(i,
                           absl::StrCat("coordinates (", x, ", ", y, ", ", z, ") are not finite"));
      }
      block->x.push_back(x);
      block->y.push_back(y);
      block->z.push_back(z);
      if ((fields_ & kFieldIntensity) != 0) {
        block->intensity.push_back(NormaliseIntensity(columns_[kIntensity][i], layout_.intensity));
      }
      if ((fields_ & kFieldColor) != 0) {
        block->red.push_back(NormaliseColor(columns_[kRed][i], layout_.color[0]));
        block->green.push_back(NormaliseColor(columns_[kGreen][i], layout_.color[1]));
        block->blue.push_back(NormaliseColor(columns_[kBlue][i], layout_.color[2]));
      }
      if ((fields_ & kFieldRowColumn) != 0) {
        const double row = columns_[kRow][i], column = columns_[kCol][i];
        if (!(std::abs(row) <= INT32_MAX && std::abs(column) <= INT32_MAX)) {
          return RecordError(i, "row or column index does not fit 32 bits");
        }
        block->row.push_back(static_cast<int32_t>(row));
        block->column.push_back(static_cast<int32_t>(column));
      }
      ++added;
    }
    return added;
  }

  std::unique_ptr<ByteSource> source_;
  std::unique_ptr<PagedReader> file_;
  std::vector<E57Scan> scans_;
  size_t next_scan_ = 0;

  // The scan being read.
  std::unique_ptr<CompressedVectorReader> vector_;
  std::string prefix_;  // names the file and scan in errors
  Layout layout_;
  uint32_t fields_ = 0;
  uint64_t next_record_ = 0;
  uint64_t record_count_ = 0;
  std::array<std::vector<double>, kColumns> columns_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<PointReader>> OpenE57Reader(std::unique_ptr<ByteSource> source) {
  absl::StatusOr<std::unique_ptr<PagedReader>> file = PagedReader::Open(source.get());
  if (!file.ok()) return file.status();
  absl::StatusOr<XmlSection> xml = ReadFileHeader(**file);
  if (!xml.ok()) return xml.status();
  absl::StatusOr<std::vector<E57Scan>> scans = ReadScans(**file, *xml);
  if (!scans.ok()) return scans.status();
  return std::make_unique<E57Reader>(std::move(source), *std::move(file), *std::move(scans));
}

}  // namespace scanforge
