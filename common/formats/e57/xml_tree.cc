#include "common/formats/e57/xml_tree.h"

#include <expat.h>

#include <algorithm>

#include "absl/strings/str_cat.h"

namespace scanforge::e57 {
namespace {

// Expat joins a name's namespace URI and local part with this; names cannot contain it.
constexpr char kNamespaceSeparator = '|';

}  // namespace

const XmlElement* XmlElement::Child(absl::string_view child_name) const {
  for (const XmlElement& child : children) {
    if (!child.extension && child.name == child_name) return &child;
  }
  return nullptr;
}

const std::string* XmlElement::Attribute(absl::string_view attribute_name) const {
  for (const auto& [key, value] : attributes) {
    if (key == attribute_name) return &value;
  }
  return nullptr;
}

struct XmlTreeParser::Impl {
  XML_Parser parser = nullptr;
  std::vector<std::string> keep;
  XmlElement root;
  bool have_root = false;
  std::vector<XmlElement*> open;  // kept elements not yet closed, innermost last
  int depth = 0;                  // all elements not yet closed
  int skipping_from = 0;          // depth of the unkept subtree we are in, 0 when none
  size_t kept = 0;
  absl::Status error;

  void Fail(absl::Status status) {
    if (error.ok()) error = std::move(status);
    XML_StopParser(parser, XML_FALSE);
  }
  absl::Status Located(absl::string_view message) const {
    return absl::InvalidArgumentError(
        absl::StrCat("XML line ", XML_GetCurrentLineNumber(parser), ": ", message));
  }

  void Start(const XML_Char* qualified, const XML_Char** attributes) {
    ++depth;
    if (depth > kMaxDepth) return Fail(Located(absl::StrCat("nested deeper than ", kMaxDepth)));
    if (skipping_from > 0) return;
    XmlElement element;
    const absl::string_view full(qualified);
    const size_t split = full.rfind(kNamespaceSeparator);
    // Unqualified names are read as E57's: some writers omit the default namespace.
    if (split == absl::string_view::npos) {
      element.name = std::string(full);
    } else {
      element.name = std::string(full.substr(split + 1));
      element.extension = full.substr(0, split) != kE57Namespace;
    }
    if (depth == 2 &&
        (element.extension || std::find(keep.begin(), keep.end(), element.name) == keep.end())) {
      skipping_from = depth;
      return;
    }
    if (++kept > kMaxKeptElements) {
      return Fail(Located(absl::StrCat("more than ", kMaxKeptElements, " elements")));
    }
    for (const XML_Char** a = attributes; a[0] != nullptr; a += 2) {
      if (absl::string_view(a[0]).find(kNamespaceSeparator) == absl::string_view::npos) {
        element.attributes.emplace_back(a[0], a[1]);
      }
    }
    element.line = static_cast<int64_t>(XML_GetCurrentLineNumber(parser));
    if (!have_root) {
      root = std::move(element);
      have_root = true;
      open.push_back(&root);
      return;
    }
    XmlElement* parent = open.back();
    parent->text.clear();  // the whitespace between a structure's children means nothing
    parent->children.push_back(std::move(element));
    open.push_back(&parent->children.back());
  }

  void End() {
    if (skipping_from > 0) {
      if (depth == skipping_from) skipping_from = 0;
    } else {
      open.pop_back();
    }
    --depth;
  }

  void Text(const XML_Char* data, int length) {
    if (skipping_from > 0 || open.empty()) return;
    std::string& text = open.back()->text;
    if (text.size() + static_cast<size_t>(length) > kMaxTextBytes) {
      return Fail(Located(absl::StrCat("element text longer than ", kMaxTextBytes, " bytes")));
    }
    text.append(data, static_cast<size_t>(length));
  }
};

XmlTreeParser::XmlTreeParser(std::vector<std::string> keep_root_children)
    : impl_(std::make_unique<Impl>()) {
  impl_->keep = std::move(keep_root_children);
  impl_->parser = XML_ParserCreateNS("UTF-8", kNamespaceSeparator);
  XML_SetUserData(impl_->parser, impl_.get());
  XML_SetElementHandler(
      impl_->parser,
      [](void* self, const XML_Char* name, const XML_Char** attributes) {
        static_cast<Impl*>(self)->Start(name, attributes);
      },
      [](void* self, const XML_Char*) { static_cast<Impl*>(self)->End(); });
  XML_SetCharacterDataHandler(impl_->parser, [](void* self, const XML_Char* data, int length) {
    static_cast<Impl*>(self)->Text(data, length);
  });
  // E57 has no use for a DTD; refusing one rules out entity-expansion bombs.
  XML_SetStartDoctypeDeclHandler(
      impl_->parser, [](void* self, const XML_Char*, const XML_Char*, const XML_Char*, int) {
        auto* impl = static_cast<Impl*>(self);
        impl->Fail(impl->Located("a DOCTYPE is not allowed in E57 XML"));
      });
}

XmlTreeParser::~XmlTreeParser() {
  if (impl_->parser != nullptr) XML_ParserFree(impl_->parser);
}

absl::Status XmlTreeParser::Feed(absl::string_view data, bool last) {
  if (!impl_->error.ok()) return impl_->error;
  if (XML_Parse(impl_->parser, data.data(), static_cast<int>(data.size()), last ? 1 : 0) ==
      XML_STATUS_OK) {
    return absl::OkStatus();
  }
  if (!impl_->error.ok()) return impl_->error;
  impl_->error = absl::InvalidArgumentError(
      absl::StrCat("XML line ", XML_GetCurrentLineNumber(impl_->parser), " column ",
                   XML_GetCurrentColumnNumber(impl_->parser), ": ",
                   XML_ErrorString(XML_GetErrorCode(impl_->parser))));
  return impl_->error;
}

absl::StatusOr<XmlElement> XmlTreeParser::TakeRoot() {
  if (!impl_->error.ok()) return impl_->error;
  if (!impl_->have_root) return absl::InvalidArgumentError("XML has no root element");
  impl_->have_root = false;
  return std::move(impl_->root);
}

}  // namespace scanforge::e57
