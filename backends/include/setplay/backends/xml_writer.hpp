// The XML syntax of a playbook (docs/xml-format.md, schemas/setplay.xsd): the
// canonical s-expression form mapped by fixed rules, so that canonical text ->
// XML -> text gives back the same bytes.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/ir/ir.hpp"
#include "setplay/syntax/xml.hpp"

namespace setplay {

// The document constants the reader checks (one definition, in the syntax layer).
inline constexpr std::string_view kXmlWriterNamespace = syntax::kNamespace;
inline constexpr std::string_view kXmlWriterFormatVersion = syntax::kFormatVersion;
// tinyxml2 (9.0, as Debian ships it) refuses deeper documents.
inline constexpr std::size_t kXmlWriterMaxDepth = 98;

// Reports what XML cannot hold: `:comment` text with a character XML 1.0 does
// not allow (control characters other than tab, newline and CR; U+FFFE,
// U+FFFF), and nesting deeper than kXmlWriterMaxDepth elements. `;` comments
// can always be written (they are escaped). True when all is representable.
bool check_xml(const ir::Playbook& playbook, DiagnosticEngine& diagnostics);
// The same for one setplay read from `file`.
bool check_xml(const ir::Setplay& setplay, FileId file, DiagnosticEngine& diagnostics);

// The XML document; never reads source ranges. Call check_xml first: a
// character XML cannot hold is written as U+FFFD.
std::string write_xml(const ir::Playbook& playbook);

// write_xml one setplay at a time, for a reader that hands them over one by
// one (read_source_each): the same document, without holding the playbook.
class XmlStreamWriter {
 public:
  XmlStreamWriter();
  ~XmlStreamWriter();
  XmlStreamWriter(const XmlStreamWriter&) = delete;
  XmlStreamWriter& operator=(const XmlStreamWriter&) = delete;

  void setplay(const ir::Setplay& setplay);
  // The text made since the last call, handed over (a caller that writes as
  // it goes); finish() then returns only the rest.
  std::string take_text();
  // Adds the comments after the last setplay and returns the document.
  std::string finish(const ir::Comments& trailing_comments);

 private:
  struct Impl;  // the layout, in xml_writer.cpp
  std::unique_ptr<Impl> impl_;
};

}  // namespace setplay
