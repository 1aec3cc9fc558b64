// RenderE57Xml: the writer's half of the XML model.

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/formats/e57/e57_model.h"

namespace scanforge::e57 {
namespace {

// Length of the well-formed UTF-8 sequence of an XML character at s[0], or 0.
size_t XmlCharLength(absl::string_view s) {
  const auto b = [&](size_t i) { return static_cast<uint8_t>(s[i]); };
  const uint8_t lead = b(0);
  if (lead < 0x80) return lead >= 0x20 || lead == '\t' || lead == '\n' || lead == '\r' ? 1 : 0;
  size_t length;
  uint8_t lo = 0x80, hi = 0xbf;  // the range of the second byte
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) lo = 0xa0;
    if (lead == 0xed) hi = 0x9f;  // no surrogates
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) lo = 0x90;
    if (lead == 0xf4) hi = 0x8f;
  } else {
    return 0;
  }
  if (s.size() < length || b(1) < lo || b(1) > hi) return 0;
  for (size_t i = 2; i < length; ++i) {
    if (b(i) < 0x80 || b(i) > 0xbf) return 0;
  }
  // U+FFFE and U+FFFF are not XML characters.
  if (lead == 0xef && b(1) == 0xbf && b(2) >= 0xbe) return 0;
  return length;
}

// Names come from other formats, in any encoding: what is not well-formed UTF-8 text becomes '?'
// so that the file always parses.
std::string XmlText(absl::string_view s) {
  std::string out;
  while (!s.empty()) {
    const size_t n = XmlCharLength(s);
    if (n == 0) {
      out += '?';
      s.remove_prefix(1);
      continue;
    }
    if (s[0] == '&') {
      out += "&amp;";
    } else if (s[0] == '<') {
      out += "&lt;";
    } else if (s[0] == '>') {
      out += "&gt;";
    } else {
      out.append(s.data(), n);
    }
    s.remove_prefix(n);
  }
  return out;
}

// Shortest text that reads back as the same double.
std::string Real(double v) {
  for (int precision = 15; precision < 17; ++precision) {
    std::string text = absl::StrFormat("%.*g", precision, v);
    if (std::strtod(text.c_str(), nullptr) == v) return text;
  }
  return absl::StrFormat("%.17g", v);
}

void Element(std::string* out, int indent, absl::string_view name, absl::string_view type,
             absl::string_view value) {
  absl::StrAppend(out, std::string(indent, ' '), "<", name, " type=\"", type, "\">", value, "</",
                  name, ">\n");
}
void Open(std::string* out, int indent, absl::string_view name, absl::string_view type,
          absl::string_view attributes = "") {
  absl::StrAppend(out, std::string(indent, ' '), "<", name, " type=\"", type, "\"", attributes,
                  ">\n");
}
void Close(std::string* out, int indent, absl::string_view name) {
  absl::StrAppend(out, std::string(indent, ' '), "</", name, ">\n");
}

void RenderField(std::string* out, int indent, const PrototypeField& field) {
  const FieldCodec& c = field.codec;
  std::string attributes;
  switch (c.encoding) {
    case Encoding::kInteger:
      attributes =
          absl::StrCat(" type=\"Integer\" minimum=\"", c.minimum, "\" maximum=\"", c.maximum, "\"");
      break;
    case Encoding::kScaledInteger:
      attributes =
          absl::StrCat(" type=\"ScaledInteger\" minimum=\"", c.minimum, "\" maximum=\"", c.maximum,
                       "\" scale=\"", Real(c.scale), "\" offset=\"", Real(c.offset), "\"");
      break;
    case Encoding::kFloat:
    case Encoding::kDouble:
      attributes = absl::StrCat(" type=\"Float\" precision=\"",
                                c.encoding == Encoding::kFloat ? "single" : "double", "\"");
      if (field.declared.has_value()) {
        absl::StrAppend(&attributes, " minimum=\"", Real(field.declared->minimum), "\" maximum=\"",
                        Real(field.declared->maximum), "\"");
      }
      break;
  }
  absl::StrAppend(out, std::string(indent, ' '), "<", field.name, attributes, "/>\n");
}

// A limit in the type of the field it limits.
void Limit(std::string* out, int indent, absl::string_view name, const PrototypeField& field,
           double value) {
  if (field.codec.encoding == Encoding::kInteger) {
    Element(out, indent, name, "Integer", absl::StrCat(static_cast<int64_t>(value)));
  } else {
    Element(out, indent, name, "Float", Real(value));
  }
}

void RenderScan(std::string* out, const E57Scan& scan) {
  constexpr int kIndent = 6;
  Open(out, 4, "vectorChild", "Structure");
  Element(out, kIndent, "guid", "String", XmlText(scan.guid));
  Element(out, kIndent, "name", "String", XmlText(scan.name));

  Open(out, kIndent, "pose", "Structure");
  Open(out, kIndent + 2, "rotation", "Structure");
  const Eigen::Quaterniond& q = scan.pose.rotation;
  for (auto [name, v] : {std::pair{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}}) {
    Element(out, kIndent + 4, name, "Float", Real(v));
  }
  Close(out, kIndent + 2, "rotation");
  Open(out, kIndent + 2, "translation", "Structure");
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    Element(out, kIndent + 4, axes[i], "Float", Real(scan.pose.translation[i]));
  }
  Close(out, kIndent + 2, "translation");
  Close(out, kIndent, "pose");

  if (scan.cartesian_bounds.has_value()) {
    Open(out, kIndent, "cartesianBounds", "Structure");
    for (int i = 0; i < 3; ++i) {
      Element(out, kIndent + 2, absl::StrCat(axes[i], "Minimum"), "Float",
              Real((*scan.cartesian_bounds)[i].minimum));
      Element(out, kIndent + 2, absl::StrCat(axes[i], "Maximum"), "Float",
              Real((*scan.cartesian_bounds)[i].maximum));
    }
    Close(out, kIndent, "cartesianBounds");
  }
  if (const int f = FindField(scan, "intensity"); f >= 0 && scan.intensity_limits.has_value()) {
    Open(out, kIndent, "intensityLimits", "Structure");
    Limit(out, kIndent + 2, "intensityMinimum", scan.prototype[f], scan.intensity_limits->minimum);
    Limit(out, kIndent + 2, "intensityMaximum", scan.prototype[f], scan.intensity_limits->maximum);
    Close(out, kIndent, "intensityLimits");
  }
  const char* channels[3] = {"Red", "Green", "Blue"};
  if (FindField(scan, "colorRed") >= 0 && scan.color_limits[0].has_value()) {
    Open(out, kIndent, "colorLimits", "Structure");
    for (int c = 0; c < 3; ++c) {
      const PrototypeField& field =
          scan.prototype[FindField(scan, absl::StrCat("color", channels[c]))];
      Limit(out, kIndent + 2, absl::StrCat("color", channels[c], "Minimum"), field,
            scan.color_limits[c]->minimum);
      Limit(out, kIndent + 2, absl::StrCat("color", channels[c], "Maximum"), field,
            scan.color_limits[c]->maximum);
    }
    Close(out, kIndent, "colorLimits");
  }
  if (scan.row_maximum.has_value() && scan.column_maximum.has_value()) {
    Open(out, kIndent, "indexBounds", "Structure");
    Element(out, kIndent + 2, "rowMinimum", "Integer", "0");
    Element(out, kIndent + 2, "rowMaximum", "Integer", absl::StrCat(*scan.row_maximum));
    Element(out, kIndent + 2, "columnMinimum", "Integer", "0");
    Element(out, kIndent + 2, "columnMaximum", "Integer", absl::StrCat(*scan.column_maximum));
    Close(out, kIndent, "indexBounds");
  }

  Open(out, kIndent, "points", "CompressedVector",
       absl::StrCat(" fileOffset=\"", scan.section_offset, "\" recordCount=\"", scan.record_count,
                    "\""));
  Open(out, kIndent + 2, "prototype", "Structure");
  for (const PrototypeField& field : scan.prototype) RenderField(out, kIndent + 4, field);
  Close(out, kIndent + 2, "prototype");
  Open(out, kIndent + 2, "codecs", "Vector", " allowHeterogeneousChildren=\"1\"");
  Close(out, kIndent + 2, "codecs");
  Close(out, kIndent, "points");
  Close(out, 4, "vectorChild");
}

}  // namespace

std::string RenderE57Xml(absl::Span<const E57Scan> scans, absl::string_view file_guid,
                         double creation_gps_seconds) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  absl::StrAppend(&out, "<e57Root type=\"Structure\" xmlns=\"", kE57Namespace, "\">\n");
  Element(&out, 2, "formatName", "String", "ASTM E57 3D Imaging Data File");
  Element(&out, 2, "guid", "String", XmlText(file_guid));
  Element(&out, 2, "versionMajor", "Integer", "1");
  Element(&out, 2, "versionMinor", "Integer", "0");
  Element(&out, 2, "e57LibraryVersion", "String", "scanforge");
  Element(&out, 2, "coordinateMetadata", "String", "");
  Open(&out, 2, "creationDateTime", "Structure");
  Element(&out, 4, "dateTimeValue", "Float", Real(creation_gps_seconds));
  Element(&out, 4, "isAtomicClockReferenced", "Integer", "0");
  Close(&out, 2, "creationDateTime");
  Open(&out, 2, "data3D", "Vector", " allowHeterogeneousChildren=\"1\"");
  for (const E57Scan& scan : scans) RenderScan(&out, scan);
  Close(&out, 2, "data3D");
  // Readers (the Rust e57 crate among them) require images2D even when there are no images.
  Open(&out, 2, "images2D", "Vector", " allowHeterogeneousChildren=\"1\"");
  Close(&out, 2, "images2D");
  Close(&out, 0, "e57Root");
  return out;
}

}  // namespace scanforge::e57
