#ifndef SCANFORGE_TOOLS_SIMULATE_JSON_WRITER_H_
#define SCANFORGE_TOOLS_SIMULATE_JSON_WRITER_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/strings/string_view.h"

namespace scanforge::simulate {

// Writes JSON text front to back, placing commas and escaping strings, for the ground-truth
// files (none needs more). The outer two levels go one element a line, deeper ones (points,
// polygons) stay on one line so files remain readable and diffable.
class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(absl::string_view key);
  JsonWriter& String(absl::string_view value);
  JsonWriter& Number(double value);  // NaN and infinities as null
  JsonWriter& Int(int64_t value);
  JsonWriter& Bool(bool value);
  JsonWriter& Point(const Eigen::Vector2d& p);
  JsonWriter& Point(const Eigen::Vector3d& p);
  JsonWriter& Points(const std::vector<Eigen::Vector2d>& points);

  // The text, with a final newline, once every object and array is closed.
  std::string Finish() const { return out_ + "\n"; }

 private:
  void BeforeValue();
  JsonWriter& Close(char bracket);

  std::string out_;
  std::vector<bool> has_elements_;  // per open container
  bool after_key_ = false;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_JSON_WRITER_H_
