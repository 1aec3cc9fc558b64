#ifndef SCANFORGE_COMMON_FORMATS_E57_XML_TREE_H_
#define SCANFORGE_COMMON_FORMATS_E57_XML_TREE_H_

// The XML section of an E57 file parsed (with expat) into a tree of elements. Only the E57 root
// and the subtrees a reader asks for are kept, so a file with large image metadata or extension
// data costs no memory for them.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace scanforge::e57 {

inline constexpr absl::string_view kE57Namespace = "http://www.astm.org/COMMIT/E57/2010-e57-v1.0";

struct XmlElement {
  std::string name;                                             // local name
  bool extension = false;                                       // in a namespace other than E57's
  std::vector<std::pair<std::string, std::string>> attributes;  // unqualified ones only
  std::string text;
  std::vector<XmlElement> children;
  int64_t line = 0;  // where it starts, for error messages

  // The first child of the E57 namespace with this name, or null.
  const XmlElement* Child(absl::string_view child_name) const;
  const std::string* Attribute(absl::string_view attribute_name) const;
};

// Parses a document fed in pieces. Children of the root are kept only when `keep_root_child`
// names them; everything below a kept child is kept.
class XmlTreeParser {
 public:
  explicit XmlTreeParser(std::vector<std::string> keep_root_children);
  ~XmlTreeParser();
  XmlTreeParser(const XmlTreeParser&) = delete;
  XmlTreeParser& operator=(const XmlTreeParser&) = delete;

  absl::Status Feed(absl::string_view data, bool last);
  // The root element, once the last piece was fed.
  absl::StatusOr<XmlElement> TakeRoot();

  // Limits on what a hostile file can make us allocate or recurse into.
  static constexpr int kMaxDepth = 64;
  static constexpr size_t kMaxKeptElements = size_t{1} << 20;
  static constexpr size_t kMaxTextBytes = size_t{1} << 24;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scanforge::e57

#endif  // SCANFORGE_COMMON_FORMATS_E57_XML_TREE_H_
