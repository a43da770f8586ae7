// The reader's machinery: positions, comment routing, child iteration.
#include "reader.hpp"

namespace setplay::xml {

Reader::Reader(const SourceFile& source, FileId file, DiagnosticEngine& diagnostics)
    : source_(source), file_(file), diagnostics_(diagnostics) {}

// ------------------------------------------------------------ positions

const TagSpan* Reader::tag(const XMLElement* e) const { return static_cast<const TagSpan*>(e->GetUserData()); }

Location Reader::loc_line(int line) const {
  // Counted only when asked for: a document that reads cleanly never needs
  // a line of tinyxml2's, nor the source's index of lines.
  if (line > 0 && line_base_ < 0) line_base_ = static_cast<int>(source_.line_column(piece_start_).line) - 1;
  std::uint32_t n = line > 0 ? static_cast<std::uint32_t>(line + line_base_) : 1;
  std::uint32_t at = n <= source_.line_count() ? source_.line_start(n) : static_cast<std::uint32_t>(source_.text().size());
  return {file_, {at, at}, Precision::line};
}

Location Reader::loc(const XMLElement* e) const {
  if (const TagSpan* t = tag(e)) return {file_, {t->begin, t->name_end}, Precision::column};
  return loc_line(e->GetLineNum());
}

Location Reader::loc_tag_name(const XMLElement* e) const {
  if (const TagSpan* t = tag(e)) return {file_, {t->begin + 1, t->name_end}, Precision::column};
  return loc_line(e->GetLineNum());
}

void Reader::fix_tag_name(Diagnostic& d, const XMLElement* e, std::string_view name) const {
  d.fix(loc_tag_name(e), std::string(name));
  const TagSpan* t = tag(e);
  if (t == nullptr || t->close_begin == 0) return;
  const std::uint32_t begin = t->close_begin + 2;  // after `</`
  d.fix({file_, {begin, static_cast<std::uint32_t>(begin + t->name.size())}, Precision::column}, std::string(name));
}

namespace {
const AttributeSpan* find_attribute(const TagSpan* t, const XMLAttribute* a) {
  if (t == nullptr) return nullptr;
  for (const auto& span : t->attributes) {
    if (span.name == a->Name()) return &span;
  }
  return nullptr;
}
}  // namespace

Location Reader::loc_name(const XMLElement* e, const XMLAttribute* a) const {
  if (const AttributeSpan* s = find_attribute(tag(e), a)) {
    return {file_, {s->name_begin, static_cast<std::uint32_t>(s->name_begin + s->name.size())}, Precision::column};
  }
  return loc_line(a->GetLineNum());
}

Location Reader::loc_value(const XMLElement* e, const XMLAttribute* a) const {
  if (const AttributeSpan* s = find_attribute(tag(e), a)) {
    return {file_, {s->value_begin, std::max(s->value_end, s->value_begin + 1)}, Precision::column};
  }
  return loc_line(a->GetLineNum());
}

// ------------------------------------------------------------ comments

void Reader::collect(const tinyxml2::XMLComment* c) {
  for (auto& line : decode_comment(c->Value() != nullptr ? c->Value() : "")) {
    // Decoded bytes must still be text the s-expression syntax can hold.
    for (std::size_t i = 0; i < line.size();) {
      auto byte = static_cast<unsigned char>(line[i]);
      Utf8 u = byte == 0 ? Utf8{} : decode_utf8(line, i);
      if (u.length == 0) {
        report(byte == 0 ? diag::nul_byte(loc_line(c->GetLineNum())) : diag::invalid_utf8(loc_line(c->GetLineNum()), byte));
        line.clear();
        break;
      }
      i += u.length;
    }
    pending_.push_back(std::move(line));
  }
}

void Reader::flush_comments() {
  if (pending_.empty()) return;
  ir::Comments& sink = sinks_.empty() ? trailing_ : *sinks_.back();
  for (auto& c : pending_) sink.push_back(std::move(c));
  pending_.clear();
}

const XMLElement* Children::next() {
  for (; node_ != nullptr; node_ = node_->NextSibling()) {
    if (const auto* c = node_->ToComment()) {
      reader_.collect(c);
    } else if (const auto* t = node_->ToText()) {
      std::string_view text = t->Value() != nullptr ? t->Value() : "";
      if (!text_reported_ && !trim_xml_space(text).empty()) {
        text_reported_ = true;
        reader_.report(diag::xml_unexpected_text(reader_.loc_line(t->GetLineNum()), shorten(text), parent_->Name()));
      }
    } else if (const auto* e = node_->ToElement()) {
      node_ = node_->NextSibling();
      return e;
    }
    // Processing instructions inside elements mean nothing here.
  }
  return nullptr;
}

}  // namespace setplay::xml
