#include "tools/simulate/json_writer.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace scanforge::simulate {
namespace {

constexpr size_t kLineDepth = 2;

}  // namespace

void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (has_elements_.empty()) return;
  if (has_elements_.back()) out_ += ",";
  has_elements_.back() = true;
  if (has_elements_.size() <= kLineDepth) {
    absl::StrAppend(&out_, "\n", std::string(2 * has_elements_.size(), ' '));
  } else if (out_.back() == ',') {
    out_ += " ";
  }
}

JsonWriter& JsonWriter::BeginObject() {
  BeforeValue();
  out_ += "{";
  has_elements_.push_back(false);
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  BeforeValue();
  out_ += "[";
  has_elements_.push_back(false);
  return *this;
}

JsonWriter& JsonWriter::Close(char bracket) {
  const bool had = has_elements_.back();
  has_elements_.pop_back();
  if (had && has_elements_.size() < kLineDepth) {
    absl::StrAppend(&out_, "\n", std::string(2 * has_elements_.size(), ' '));
  }
  out_ += bracket;
  return *this;
}

JsonWriter& JsonWriter::EndObject() { return Close('}'); }
JsonWriter& JsonWriter::EndArray() { return Close(']'); }

JsonWriter& JsonWriter::Key(absl::string_view key) {
  String(key);
  out_ += ": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::String(absl::string_view value) {
  BeforeValue();
  out_ += '"';
  for (const char c : value) {
    if (c == '"' || c == '\\') {
      out_ += '\\';
      out_ += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      absl::StrAppendFormat(&out_, "\\u%04x", c);
    } else {
      out_ += c;
    }
  }
  out_ += '"';
  return *this;
}

JsonWriter& JsonWriter::Number(double value) {
  BeforeValue();
  // 10 significant digits: 0.1 um at 1 km, and round-trips everything the simulator computes
  // to far better than the range noise.
  out_ += std::isfinite(value) ? absl::StrFormat("%.10g", value) : "null";
  return *this;
}

JsonWriter& JsonWriter::Int(int64_t value) {
  BeforeValue();
  absl::StrAppend(&out_, value);
  return *this;
}

JsonWriter& JsonWriter::Bool(bool value) {
  BeforeValue();
  out_ += value ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::Point(const Eigen::Vector2d& p) {
  return BeginArray().Number(p.x()).Number(p.y()).EndArray();
}

JsonWriter& JsonWriter::Point(const Eigen::Vector3d& p) {
  return BeginArray().Number(p.x()).Number(p.y()).Number(p.z()).EndArray();
}

JsonWriter& JsonWriter::Points(const std::vector<Eigen::Vector2d>& points) {
  BeginArray();
  for (const Eigen::Vector2d& p : points) Point(p);
  return EndArray();
}

}  // namespace scanforge::simulate
