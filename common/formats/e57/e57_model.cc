#include "common/formats/e57/e57_model.h"

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"

namespace scanforge::e57 {
namespace {

// Bytestream counts are 16-bit in data packets.
constexpr size_t kMaxPrototypeFields = 65535;

absl::Status Error(const XmlElement& at, absl::string_view message) {
  return absl::InvalidArgumentError(
      absl::StrCat("<", at.name, "> at XML line ", at.line, ": ", message));
}

absl::string_view TypeOf(const XmlElement& element) {
  const std::string* type = element.Attribute("type");
  return type == nullptr ? absl::string_view() : absl::string_view(*type);
}

// E57 numbers leave an empty element for zero.
absl::StatusOr<int64_t> ParseInteger(const XmlElement& at, absl::string_view text) {
  text = absl::StripAsciiWhitespace(text);
  int64_t value = 0;
  if (!text.empty() && !absl::SimpleAtoi(text, &value)) {
    return Error(at, absl::StrCat("\"", text, "\" is not a 64-bit integer"));
  }
  return value;
}

absl::StatusOr<double> ParseReal(const XmlElement& at, absl::string_view text) {
  text = absl::StripAsciiWhitespace(text);
  double value = 0;
  if (!text.empty() && !absl::SimpleAtod(text, &value)) {
    return Error(at, absl::StrCat("\"", text, "\" is not a number"));
  }
  return value;
}

absl::StatusOr<int64_t> IntegerAttribute(const XmlElement& at, absl::string_view name,
                                         int64_t absent) {
  const std::string* text = at.Attribute(name);
  if (text == nullptr) return absent;
  return ParseInteger(at, *text);
}

absl::StatusOr<double> RealAttribute(const XmlElement& at, absl::string_view name, double absent) {
  const std::string* text = at.Attribute(name);
  if (text == nullptr) return absent;
  return ParseReal(at, *text);
}

// The value of an Integer, ScaledInteger or Float element.
absl::StatusOr<double> NumberValue(const XmlElement& element) {
  const absl::string_view type = TypeOf(element);
  if (type == "Float") return ParseReal(element, element.text);
  if (type == "Integer") {
    absl::StatusOr<int64_t> v = ParseInteger(element, element.text);
    if (!v.ok()) return v.status();
    return static_cast<double>(*v);
  }
  if (type == "ScaledInteger") {
    absl::StatusOr<int64_t> raw = ParseInteger(element, element.text);
    absl::StatusOr<double> scale = RealAttribute(element, "scale", 1.0);
    absl::StatusOr<double> offset = RealAttribute(element, "offset", 0.0);
    if (!raw.ok()) return raw.status();
    if (!scale.ok()) return scale.status();
    if (!offset.ok()) return offset.status();
    return static_cast<double>(*raw) * *scale + *offset;
  }
  return Error(element, absl::StrCat("expected a number, found type \"", type, "\""));
}

// A child number that may be absent (then `absent`); a present one must be finite.
absl::StatusOr<double> ChildNumber(const XmlElement& parent, absl::string_view name,
                                   double absent) {
  const XmlElement* child = parent.Child(name);
  if (child == nullptr) return absent;
  absl::StatusOr<double> v = NumberValue(*child);
  if (v.ok() && !std::isfinite(*v)) return Error(*child, "not a finite number");
  return v;
}

std::string ChildString(const XmlElement& parent, absl::string_view name) {
  const XmlElement* child = parent.Child(name);
  return child == nullptr ? std::string() : child->text;
}

absl::Status ParsePose(const XmlElement& pose, Pose* out) {
  if (const XmlElement* r = pose.Child("rotation"); r != nullptr) {
    double q[4];
    const char* names[4] = {"w", "x", "y", "z"};
    for (int i = 0; i < 4; ++i) {
      absl::StatusOr<double> v = ChildNumber(*r, names[i], 0.0);
      if (!v.ok()) return v.status();
      q[i] = *v;
    }
    const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
    // Writers round; a rotation is what a non-zero quaternion means once normalised.
    if (!(rotation.norm() > 1e-9)) return Error(*r, "the rotation quaternion is zero");
    out->rotation = rotation.normalized();
  }
  if (const XmlElement* t = pose.Child("translation"); t != nullptr) {
    const char* names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      absl::StatusOr<double> v = ChildNumber(*t, names[i], 0.0);
      if (!v.ok()) return v.status();
      out->translation[i] = *v;
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<PrototypeField> ParseField(const XmlElement& element, std::string name) {
  PrototypeField field;
  field.name = std::move(name);
  field.extension = element.extension;
  const absl::string_view type = TypeOf(element);
  FieldCodec& codec = field.codec;
  if (type == "Integer" || type == "ScaledInteger") {
    codec.encoding = type == "Integer" ? Encoding::kInteger : Encoding::kScaledInteger;
    absl::StatusOr<int64_t> minimum =
        IntegerAttribute(element, "minimum", std::numeric_limits<int64_t>::min());
    absl::StatusOr<int64_t> maximum =
        IntegerAttribute(element, "maximum", std::numeric_limits<int64_t>::max());
    absl::StatusOr<double> scale = RealAttribute(element, "scale", 1.0);
    absl::StatusOr<double> offset = RealAttribute(element, "offset", 0.0);
    for (const absl::Status& s :
         {minimum.status(), maximum.status(), scale.status(), offset.status()}) {
      if (!s.ok()) return s;
    }
    if (*minimum > *maximum) {
      return Error(element, absl::StrCat("minimum ", *minimum, " is above maximum ", *maximum));
    }
    codec.minimum = *minimum;
    codec.maximum = *maximum;
    if (codec.encoding == Encoding::kScaledInteger) {
      if (!std::isfinite(*scale) || *scale == 0 || !std::isfinite(*offset)) {
        return Error(element, "scale must be finite and non-zero, offset finite");
      }
      codec.scale = *scale;
      codec.offset = *offset;
    }
    double lo = static_cast<double>(codec.minimum) * codec.scale + codec.offset;
    double hi = static_cast<double>(codec.maximum) * codec.scale + codec.offset;
    if (lo > hi) std::swap(lo, hi);
    field.declared = Range{lo, hi};
    return field;
  }
  if (type == "Float") {
    const std::string* precision = element.Attribute("precision");
    if (precision == nullptr || *precision == "double") {
      codec.encoding = Encoding::kDouble;
    } else if (*precision == "single") {
      codec.encoding = Encoding::kFloat;
    } else {
      return Error(element, absl::StrCat("unknown Float precision \"", *precision, "\""));
    }
    if (element.Attribute("minimum") != nullptr && element.Attribute("maximum") != nullptr) {
      absl::StatusOr<double> minimum = RealAttribute(element, "minimum", 0);
      absl::StatusOr<double> maximum = RealAttribute(element, "maximum", 0);
      if (!minimum.ok()) return minimum.status();
      if (!maximum.ok()) return maximum.status();
      field.declared = Range{*minimum, *maximum};
    }
    return field;
  }
  return Error(element, absl::StrCat("prototype fields of type \"", type,
                                     "\" are not supported (Integer, ScaledInteger, Float)"));
}

// Depth first, as the bytestreams are numbered.
absl::Status FlattenPrototype(const XmlElement& structure, const std::string& prefix,
                              std::vector<PrototypeField>* fields) {
  for (const XmlElement& child : structure.children) {
    const std::string name = prefix.empty() ? child.name : absl::StrCat(prefix, "/", child.name);
    if (TypeOf(child) == "Structure") {
      if (absl::Status s = FlattenPrototype(child, name, fields); !s.ok()) return s;
      continue;
    }
    absl::StatusOr<PrototypeField> field = ParseField(child, name);
    if (!field.ok()) return field.status();
    if (fields->size() == kMaxPrototypeFields) {
      return Error(child, absl::StrCat("more than ", kMaxPrototypeFields, " prototype fields"));
    }
    fields->push_back(*std::move(field));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::optional<Range>> ParseLimits(const XmlElement* limits,
                                                 absl::string_view minimum_name,
                                                 absl::string_view maximum_name) {
  if (limits == nullptr) return std::nullopt;
  const XmlElement* lo = limits->Child(minimum_name);
  const XmlElement* hi = limits->Child(maximum_name);
  if (lo == nullptr || hi == nullptr) return std::nullopt;
  absl::StatusOr<double> minimum = ChildNumber(*limits, minimum_name, 0);
  absl::StatusOr<double> maximum = ChildNumber(*limits, maximum_name, 0);
  if (!minimum.ok()) return minimum.status();
  if (!maximum.ok()) return maximum.status();
  return Range{*minimum, *maximum};
}

absl::StatusOr<uint64_t> UnsignedAttribute(const XmlElement& element, absl::string_view name) {
  const std::string* text = element.Attribute(name);
  uint64_t value = 0;
  if (text == nullptr || !absl::SimpleAtoi(*text, &value)) {
    return Error(element, absl::StrCat("needs an unsigned integer attribute ", name));
  }
  return value;
}

// The coordinate triple a reader uses must be complete and of one encoding.
absl::Status CheckCoordinates(const XmlElement& prototype, const E57Scan& scan) {
  for (const auto& names :
       {std::array<const char*, 3>{"cartesianX", "cartesianY", "cartesianZ"},
        std::array<const char*, 3>{"sphericalRange", "sphericalAzimuth", "sphericalElevation"}}) {
    int index[3];
    for (int i = 0; i < 3; ++i) index[i] = FindField(scan, names[i]);
    if (index[0] < 0 || index[1] < 0 || index[2] < 0) continue;
    const Encoding encoding = scan.prototype[index[0]].codec.encoding;
    for (int i = 1; i < 3; ++i) {
      if (scan.prototype[index[i]].codec.encoding != encoding) {
        return Error(prototype, absl::StrCat(names[0], " and ", names[i],
                                             " use different encodings, which is not supported"));
      }
    }
    return absl::OkStatus();
  }
  return Error(prototype,
               "needs cartesianX/Y/Z or sphericalRange/Azimuth/Elevation, all three of one");
}

absl::StatusOr<E57Scan> ParseScan(const XmlElement& element) {
  E57Scan scan;
  scan.guid = ChildString(element, "guid");
  scan.name = ChildString(element, "name");
  if (const XmlElement* pose = element.Child("pose"); pose != nullptr) {
    if (absl::Status s = ParsePose(*pose, &scan.pose); !s.ok()) return s;
  }
  const XmlElement* points = element.Child("points");
  if (points == nullptr || TypeOf(*points) != "CompressedVector") {
    return Error(element, "has no <points> CompressedVector");
  }
  absl::StatusOr<uint64_t> offset = UnsignedAttribute(*points, "fileOffset");
  if (!offset.ok()) return offset.status();
  absl::StatusOr<uint64_t> count = UnsignedAttribute(*points, "recordCount");
  if (!count.ok()) return count.status();
  scan.section_offset = *offset;
  scan.record_count = *count;

  const XmlElement* prototype = points->Child("prototype");
  if (prototype == nullptr) return Error(*points, "has no <prototype>");
  if (absl::Status s = FlattenPrototype(*prototype, "", &scan.prototype); !s.ok()) return s;
  if (scan.prototype.empty()) return Error(*prototype, "has no fields");
  if (absl::Status s = CheckCoordinates(*prototype, scan); !s.ok()) return s;
  if (const XmlElement* codecs = points->Child("codecs");
      codecs != nullptr && !codecs->children.empty()) {
    return absl::UnimplementedError(
        absl::StrCat("<codecs> at XML line ", codecs->line,
                     ": codecs other than the default bit-pack codec are not supported"));
  }

  absl::StatusOr<std::optional<Range>> intensity =
      ParseLimits(element.Child("intensityLimits"), "intensityMinimum", "intensityMaximum");
  if (!intensity.ok()) return intensity.status();
  scan.intensity_limits = *intensity;
  const char* channels[3] = {"Red", "Green", "Blue"};
  for (int c = 0; c < 3; ++c) {
    absl::StatusOr<std::optional<Range>> color =
        ParseLimits(element.Child("colorLimits"), absl::StrCat("color", channels[c], "Minimum"),
                    absl::StrCat("color", channels[c], "Maximum"));
    if (!color.ok()) return color.status();
    scan.color_limits[c] = *color;
  }
  if (const XmlElement* bounds = element.Child("indexBounds"); bounds != nullptr) {
    for (auto [name, out] : {std::pair{"rowMaximum", &scan.row_maximum},
                             std::pair{"columnMaximum", &scan.column_maximum}}) {
      if (const XmlElement* child = bounds->Child(name); child != nullptr) {
        absl::StatusOr<int64_t> v = ParseInteger(*child, child->text);
        if (!v.ok()) return v.status();
        *out = *v;
      }
    }
  }
  return scan;
}

}  // namespace

int FindField(const E57Scan& scan, absl::string_view name) {
  for (size_t i = 0; i < scan.prototype.size(); ++i) {
    if (!scan.prototype[i].extension && scan.prototype[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

absl::StatusOr<std::vector<E57Scan>> ParseE57Scans(const XmlElement& root) {
  if (root.extension || root.name != "e57Root") {
    return Error(root, "the XML root must be <e57Root>");
  }
  std::vector<E57Scan> scans;
  const XmlElement* data3d = root.Child("data3D");
  if (data3d == nullptr) return scans;
  for (const XmlElement& child : data3d->children) {
    if (child.extension) continue;
    absl::StatusOr<E57Scan> scan = ParseScan(child);
    if (!scan.ok()) {
      return absl::Status(scan.status().code(),
                          absl::StrCat("data3D[", scans.size(), "]: ", scan.status().message()));
    }
    scans.push_back(*std::move(scan));
  }
  return scans;
}

}  // namespace scanforge::e57
