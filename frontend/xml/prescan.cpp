#include "prescan.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include <fmt/format.h>

#include "reader.hpp"
#include "xml_text.hpp"

namespace setplay::xml {

namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

constexpr bool name_start(char c) {
  auto u = static_cast<unsigned char>(c);
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' || u >= 0x80;
}
constexpr bool name_char(char c) { return name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

// All eight bytes in [0x20, 0x80). No byte borrows in `w - 0x20...` unless
// one is below 0x20, and the lowest that is then gets its high bit set.
bool printable_ascii(const char* p) {
  std::uint64_t w;
  std::memcpy(&w, p, sizeof w);
  constexpr std::uint64_t k20 = 0x2020202020202020, k80 = 0x8080808080808080;
  return ((w | (w - k20)) & k80) == 0;
}

// Where the scans spend their time: name_char as a table.
constexpr auto kNameChar = [] {
  std::array<bool, 256> table{};
  for (int c = 0; c < 256; ++c) table[static_cast<std::size_t>(c)] = name_char(static_cast<char>(c));
  return table;
}();

inline std::size_t name_end_from(std::string_view t, std::size_t i) {
  if (i >= t.size() || !name_start(t[i])) return i;
  while (i < t.size() && kNameChar[static_cast<unsigned char>(t[i])]) ++i;
  return i;
}

inline std::size_t skip_space_from(std::string_view t, std::size_t i) {
  while (i < t.size() && is_xml_space(t[i])) ++i;
  return i;
}

class Scanner {
 public:
  Scanner(std::string_view text, FileId file, std::size_t max_depth, DiagnosticEngine& diagnostics, Record record)
      : t_(text), file_(file), max_depth_(max_depth), diagnostics_(diagnostics), record_(record) {}

  PrescanResult run() {
    check_bytes();
    if (t_.starts_with(kBom)) pos_ = kBom.size();
    start_ = pos_;
    while (pos_ < t_.size() && !fatal_) {
      std::size_t lt = t_.find('<', pos_);
      std::size_t text_end = lt == std::string_view::npos ? t_.size() : lt;
      text(pos_, text_end);
      if (lt == std::string_view::npos || fatal_) break;
      pos_ = lt;
      markup();
    }
    if (!fatal_) finish();
    result_.ok = ok_;
    return std::move(result_);
  }

 private:
  Location at(std::size_t begin, std::size_t end) const {
    return {file_, {static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)}, Precision::column};
  }

  void report(Diagnostic d) {
    diagnostics_.report(std::move(d));
    ok_ = false;
  }

  // A structural error: nothing after it can be trusted, so the scan stops.
  void malformed(std::size_t begin, std::size_t end, std::string message) {
    report(diag::xml_malformed(at(begin, end), std::move(message)));
    fatal_ = true;
  }

  // Bytes first: NUL, broken UTF-8 and characters XML does not have, one
  // report per run of bad bytes, as the s-expression lexer does.
  void check_bytes() {
    bool in_bad_run = false;
    for (std::size_t i = 0; i < t_.size();) {
      if (i + 8 <= t_.size() && printable_ascii(t_.data() + i)) {  // eight at a time
        in_bad_run = false;
        i += 8;
        continue;
      }
      auto c = static_cast<unsigned char>(t_[i]);
      if ((c >= 0x20 && c < 0x80) || c == '\n' || c == '\t' || c == '\r') {  // the common case, quickly
        in_bad_run = false;
        ++i;
        continue;
      }
      Utf8 u = c == 0 ? Utf8{} : decode_utf8(t_, i);
      if (u.length != 0 && is_xml_char(u.code)) {
        in_bad_run = false;
        i += u.length;
        continue;
      }
      std::size_t length = u.length == 0 ? 1 : u.length;
      if (!in_bad_run) {
        if (c == 0) {
          report(diag::nul_byte(at(i, i + 1)));
        } else if (u.length == 0) {
          report(diag::invalid_utf8(at(i, i + 1), c));
        } else {
          report(diag::xml_malformed(at(i, i + length), fmt::format("XML 1.0 does not allow the character U+{:04X}", u.code)));
        }
      }
      in_bad_run = true;
      i += length;
    }
  }

  std::size_t skip_space(std::size_t i) const { return skip_space_from(t_, i); }
  std::size_t scan_name(std::size_t i) const { return name_end_from(t_, i); }

  // `&...;` at i, inside [i, end). Returns where the reference ends.
  std::size_t reference(std::size_t i, std::size_t end) {
    std::size_t stop = std::min(end, i + 16);
    std::size_t semi = find_in(";", i, stop);
    if (semi >= stop) {
      malformed(i, i + 1, "a literal `&` must be written `&amp;`");
      return end;
    }
    std::string_view name = t_.substr(i + 1, semi - i - 1);
    if (name == "lt" || name == "gt" || name == "amp" || name == "quot" || name == "apos") return semi + 1;
    if (name.starts_with('#')) {
      bool hex = name.size() > 1 && name[1] == 'x';
      std::string_view digits = name.substr(hex ? 2 : 1);
      std::uint64_t code = 0;
      bool ok = !digits.empty() && digits.size() <= 8;
      for (char d : digits) {
        int v = d >= '0' && d <= '9' ? d - '0' : hex && d >= 'a' && d <= 'f' ? d - 'a' + 10
                                               : hex && d >= 'A' && d <= 'F' ? d - 'A' + 10 : -1;
        if (v < 0) ok = false;
        code = code * (hex ? 16 : 10) + static_cast<std::uint64_t>(std::max(v, 0));
      }
      if (!ok || code > 0x10FFFF || !is_xml_char(static_cast<std::uint32_t>(code))) {
        malformed(i, semi + 1, fmt::format("`&{};` does not name an XML character", name));
        return end;
      }
      return semi + 1;
    }
    malformed(i, semi + 1,
              fmt::format("unknown entity `&{};`: without a DTD only `&lt;`, `&gt;`, `&amp;`, `&quot;`, `&apos;` and "
                          "character references exist",
                          name));
    return end;
  }

  // Searches only [begin, end): searching the rest of the document from every
  // text node made reading quadratic in the file size.
  std::size_t find_in(std::string_view what, std::size_t begin, std::size_t end) const {
    std::size_t at = t_.substr(0, end).find(what, begin);
    return at == std::string_view::npos ? end : at;
  }

  void references(std::size_t begin, std::size_t end) {
    for (std::size_t i = find_in("&", begin, end); i < end && !fatal_; i = find_in("&", i, end)) i = reference(i, end);
  }

  void text(std::size_t begin, std::size_t end) {
    if (open_.size() == 1 && skip_space(begin) < end) result_.outline.sliceable = false;
    if (open_.empty()) {
      std::size_t first = skip_space(begin);
      if (first < end) {
        malformed(first, first + 1, root_seen_ ? "text after the root element" : "text before the root element");
      }
      return;
    }
    references(begin, end);
    if (std::size_t cdata_end = find_in("]]>", begin, end); cdata_end < end && !fatal_) {
      malformed(cdata_end, cdata_end + 3, "`]]>` is not allowed in text: write `]]&gt;`");
    }
  }

  void markup() {
    std::string_view rest = t_.substr(pos_);
    if (rest.starts_with("<!--")) return comment();
    if (rest.starts_with("<![CDATA[")) return cdata();
    if (rest.starts_with("<!DOCTYPE")) {
      report(diag::xml_doctype(at(pos_, pos_ + 9)));
      fatal_ = true;
      return;
    }
    if (rest.starts_with("<!")) return malformed(pos_, pos_ + 2, "unexpected `<!` markup: only comments and CDATA sections");
    if (rest.starts_with("<?")) return instruction();
    if (rest.starts_with("</")) return end_tag();
    start_tag();
  }

  void comment() {
    std::size_t end = t_.find("-->", pos_ + 4);
    if (end == std::string_view::npos) return malformed(pos_, pos_ + 4, "this comment is never closed with `-->`");
    std::size_t dashes = t_.find("--", pos_ + 4);
    if (dashes < end || t_[end - 1] == '-') {
      std::size_t where = dashes < end ? dashes : end - 1;
      return malformed(where, where + 2, "`--` is not allowed inside an XML comment");
    }
    pos_ = end + 3;
  }

  void cdata() {
    if (open_.empty()) return malformed(pos_, pos_ + 9, "a CDATA section outside the root element");
    if (open_.size() == 1) result_.outline.sliceable = false;
    std::size_t end = t_.find("]]>", pos_ + 9);
    if (end == std::string_view::npos) return malformed(pos_, pos_ + 9, "this CDATA section is never closed with `]]>`");
    pos_ = end + 3;
  }

  void instruction() {
    std::size_t end = t_.find("?>", pos_ + 2);
    if (end == std::string_view::npos) return malformed(pos_, pos_ + 2, "this `<?` is never closed with `?>`");
    std::size_t target_end = scan_name(pos_ + 2);
    std::string_view target = t_.substr(pos_ + 2, target_end - pos_ - 2);
    if (!open_.empty()) {
      // tinyxml2 takes any `<?` for a declaration and, inside an element,
      // fails with "a declaration here is not well-formed".
      report(diag::xml_processing_instruction(at(pos_, target_end), target));
      fatal_ = true;
      return;
    }
    if (target == "xml") {
      if (pos_ != start_) {
        return malformed(pos_, target_end, "the XML declaration `<?xml ...?>` must be at the very start of the file");
      }
      encoding(target_end, end);
    }
    pos_ = end + 2;
  }

  // `encoding="..."` in the XML declaration, if there.
  void encoding(std::size_t begin, std::size_t end) {
    std::string_view decl = t_.substr(begin, end - begin);
    std::size_t key = decl.find("encoding");
    if (key == std::string_view::npos) return;
    std::size_t q = decl.find_first_of("\"'", key);
    if (q == std::string_view::npos) return;
    std::size_t close = decl.find(decl[q], q + 1);
    if (close == std::string_view::npos) return;
    std::string_view value = decl.substr(q + 1, close - q - 1);
    std::string lower;
    for (char c : value) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (lower != "utf-8" && lower != "utf8") report(diag::xml_encoding(at(begin + q + 1, begin + close), value));
  }

  void end_tag() {
    std::size_t name_end = scan_name(pos_ + 2);
    if (name_end == pos_ + 2) return malformed(pos_, pos_ + 2, "`</` must be followed by an element name");
    std::string_view name = t_.substr(pos_ + 2, name_end - pos_ - 2);
    std::size_t gt = skip_space(name_end);
    if (gt >= t_.size() || t_[gt] != '>') {
      return malformed(pos_, name_end, fmt::format("`</{}` must end with `>`", name));
    }
    if (open_.empty()) return malformed(pos_, gt + 1, fmt::format("`</{}>` closes no element", name));
    const Open& top = open_.back();
    if (top.name != name) {
      report(diag::xml_malformed(at(pos_, gt + 1), fmt::format("`</{}>` does not close `<{}>`", name, top.name))
                 .note(at(top.begin, top.name_end), fmt::format("`<{}>` is opened here", top.name)));
      fatal_ = true;
      return;
    }
    if (top.tag != kNoTag) result_.tags[top.tag].close_begin = static_cast<std::uint32_t>(pos_);
    bindings_.resize(top.scope);
    open_.pop_back();
    if (record_ == Record::outline) {
      if (open_.empty()) {
        result_.outline.content_end = static_cast<std::uint32_t>(pos_);
        result_.outline.after_root = static_cast<std::uint32_t>(gt + 1);
      } else if (open_.size() == 1) {
        result_.outline.cuts.push_back(static_cast<std::uint32_t>(gt + 1));
      }
    }
    pos_ = gt + 1;
  }

  void start_tag() {
    std::size_t name_end = scan_name(pos_ + 1);
    if (name_end == pos_ + 1) return malformed(pos_, pos_ + 1, "`<` must start a tag: write `&lt;` for a literal `<`");
    std::string_view name = t_.substr(pos_ + 1, name_end - pos_ - 1);
    if (open_.empty() && root_seen_) {
      return malformed(pos_, name_end, fmt::format("a second root element `<{}>`: a document has one", name));
    }
    // One TagSpan reused: its attributes keep their capacity, so a tag
    // costs no allocation unless it is kept.
    TagSpan& tag = scratch_;
    tag.name = name;
    tag.begin = static_cast<std::uint32_t>(pos_);
    tag.name_end = static_cast<std::uint32_t>(name_end);
    tag.close_begin = 0;
    tag.attributes.clear();
    std::size_t i = name_end;
    bool empty = false;
    for (;;) {
      std::size_t before = i;
      i = skip_space(i);
      if (i >= t_.size()) return malformed(pos_, name_end, fmt::format("the tag `<{}` is never closed with `>`", name));
      if (t_[i] == '>') {
        ++i;
        break;
      }
      if (t_[i] == '/' && i + 1 < t_.size() && t_[i + 1] == '>') {
        i += 2;
        empty = true;
        break;
      }
      std::size_t attr_end = scan_name(i);
      if (attr_end == i || i == before) {
        return malformed(i, i + 1, fmt::format("unexpected `{}` in the tag `<{}`", t_.substr(i, 1), name));
      }
      if (tag.attributes.size() == kMaxAttributes) {
        report(diag::xml_too_many_attributes(at(pos_, name_end), name, kMaxAttributes)
                   .note(at(i, attr_end), "this is one too many"));
        fatal_ = true;
        return;
      }
      if (i - pos_ > kMaxTagLength) {
        report(diag::xml_tag_too_long(at(pos_, name_end), name, kMaxTagLength));
        fatal_ = true;
        return;
      }
      if (!attribute(tag, i, attr_end, i)) return;
    }
    if (i - pos_ > kMaxTagLength) {
      report(diag::xml_tag_too_long(at(pos_, name_end), name, kMaxTagLength));
      fatal_ = true;
      return;
    }
    std::size_t scope = bindings_.size();
    if (!namespaces(tag)) return;
    std::size_t depth = open_.size() + 1;
    if (depth > max_depth_) {
      report(diag::nesting_too_deep(at(pos_, name_end), max_depth_).note(Location{}, limit_note()));
      fatal_ = true;
      return;
    }
    root_seen_ = true;
    const bool is_root = open_.empty();
    if (empty) {
      bindings_.resize(scope);
    } else {
      open_.push_back({name, tag.begin, tag.name_end, scope, record_ == Record::tags ? result_.tags.size() : kNoTag});
    }
    if (record_ == Record::tags) {
      result_.tags.push_back(tag);
    } else if (is_root) {
      Outline& o = result_.outline;
      o.root = tag;
      o.root_end = static_cast<std::uint32_t>(i);
      if (empty) o.content_end = o.after_root = o.root_end;
    } else if (empty && open_.size() == 1) {
      result_.outline.cuts.push_back(static_cast<std::uint32_t>(i));
    }
    pos_ = i;
  }

  std::string limit_note() const {
    if (max_depth_ < kTinyxml2MaxDepth) {
      return fmt::format("the XML reader's nesting limit is {} elements (`ReadOptions::max_depth`)", max_depth_);
    }
    return fmt::format("the XML reader's nesting limit is {} elements, tinyxml2's own limit", max_depth_);
  }

  // `name = "value"` from `begin`; `next` is set after the closing quote.
  bool attribute(TagSpan& tag, std::size_t begin, std::size_t name_end, std::size_t& next) {
    std::string_view name = t_.substr(begin, name_end - begin);
    std::size_t eq = skip_space(name_end);
    if (eq >= t_.size() || t_[eq] != '=') {
      malformed(begin, name_end, fmt::format("attribute `{}` needs a value: `{}=\"...\"`", name, name));
      return false;
    }
    std::size_t q = skip_space(eq + 1);
    if (q >= t_.size() || (t_[q] != '"' && t_[q] != '\'')) {
      malformed(begin, name_end, fmt::format("the value of attribute `{}` must be quoted", name));
      return false;
    }
    std::size_t close = t_.find(t_[q], q + 1);
    if (close == std::string_view::npos) {
      malformed(q, q + 1, fmt::format("the value of attribute `{}` is never closed", name));
      return false;
    }
    if (std::size_t lt = t_.find('<', q + 1); lt < close) {
      malformed(lt, lt + 1, "`<` is not allowed in an attribute value: write `&lt;`");
      return false;
    }
    references(q + 1, close);
    if (fatal_) return false;
    auto same = std::find_if(tag.attributes.begin(), tag.attributes.end(),
                             [&](const AttributeSpan& a) { return a.name == name; });
    if (same != tag.attributes.end()) {
      // tinyxml2 refuses this too, but without saying which attribute.
      report(diag::repeated_keyword(at(begin, name_end), name, fmt::format("<{}>", tag.name))
                 .note(at(same->name_begin, same->name_begin + same->name.size()), "first given here"));
    }
    tag.attributes.push_back({name, static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(q + 1),
                              static_cast<std::uint32_t>(close)});
    next = close + 1;
    return true;
  }

  void finish() {
    if (!open_.empty()) {
      const Open& innermost = open_.back();
      auto d = diag::xml_malformed(at(innermost.begin, innermost.name_end),
                                   fmt::format("`<{}>` is never closed", innermost.name));
      d.note(at(t_.size(), t_.size()), "the file ends here");
      std::string closing;
      for (auto it = open_.rbegin(); it != open_.rend(); ++it) closing += fmt::format("</{}>", it->name);
      d.fix(at(t_.size(), t_.size()), closing);
      report(std::move(d));
    } else if (!root_seen_) {
      report(diag::xml_malformed(at(start_, start_), "the document has no root element: expected `<playbook>`"));
    }
  }

  static constexpr std::size_t kNoTag = static_cast<std::size_t>(-1);

  struct Open {
    std::string_view name;
    std::uint32_t begin = 0;
    std::uint32_t name_end = 0;
    std::size_t scope = 0;  // bindings_ before this element's declarations
    std::size_t tag = 0;    // its TagSpan in result_.tags, or kNoTag
  };

  // The namespace declarations in scope, innermost last: a default
  // namespace has an empty prefix.
  struct Binding {
    std::string_view prefix;
    std::string_view uri;
    std::uint32_t begin = 0, end = 0;  // the declaration's value
  };

  // tinyxml2 knows nothing of namespaces, so the reader matches names only:
  // an element moved into another vocabulary (`<steps xmlns="urn:other">`,
  // `<o:step>`) would be read as ours. The root's own declaration is the
  // reader's to check (SP0304 at `<playbook>`).
  bool namespaces(const TagSpan& tag) {
    for (const AttributeSpan& a : tag.attributes) {
      if (a.name == "xmlns" || a.name.starts_with("xmlns:")) {
        std::string_view prefix = a.name == "xmlns" ? std::string_view() : a.name.substr(6);
        bindings_.push_back({prefix, t_.substr(a.value_begin, a.value_end - a.value_begin), a.value_begin, a.value_end});
      }
    }
    if (open_.empty()) {
      root_scope_ = bindings_.size();
      return true;
    }
    std::size_t colon = tag.name.find(':');
    std::string_view prefix = colon == std::string_view::npos ? std::string_view() : tag.name.substr(0, colon);
    auto it = std::find_if(bindings_.rbegin(), bindings_.rend(), [&](const Binding& b) { return b.prefix == prefix; });
    if (it == bindings_.rend()) {
      if (prefix.empty()) return true;  // the root's namespace, checked by the reader
      report(diag::xml_wrong_namespace(at(tag.begin + 1, tag.name_end), tag.name, kNamespace,
                                       fmt::format("the undeclared prefix `{}`", prefix)));
      fatal_ = true;
      return false;
    }
    bool roots = static_cast<std::size_t>(bindings_.rend() - it) <= root_scope_;
    if (it->uri == kNamespace || (prefix.empty() && roots)) return true;
    report(diag::xml_wrong_namespace(at(it->begin, it->end), tag.name, kNamespace,
                                     it->uri.empty() ? std::string("no namespace") : fmt::format("`{}`", it->uri)));
    fatal_ = true;
    return false;
  }

  std::string_view t_;
  FileId file_;
  std::size_t max_depth_;
  DiagnosticEngine& diagnostics_;
  Record record_;
  TagSpan scratch_;  // the start tag being scanned
  std::size_t pos_ = 0;
  std::size_t start_ = 0;  // after a byte order mark
  bool ok_ = true;
  bool fatal_ = false;
  bool root_seen_ = false;
  std::vector<Open> open_;
  std::vector<Binding> bindings_;
  std::size_t root_scope_ = 0;  // how many of bindings_ the root declares
  PrescanResult result_;
};

}  // namespace

PrescanResult prescan(std::string_view text, FileId file, std::size_t max_depth, DiagnosticEngine& diagnostics,
                      Record record) {
  return Scanner(text, file, max_depth, diagnostics, record).run();
}

// Only where the tags are: in a document the scan found clean, text holds no
// `<` and every markup ends where the scan found it ending, so each `<`
// starts a comment, a CDATA section, an end tag or a start tag, and nothing
// needs checking again. Anything else (which cannot be) returns ok false.
PrescanResult prescan_tags(std::string_view t, std::size_t begin, std::size_t end) {
  PrescanResult out;
  std::vector<std::size_t> open;  // in out.tags
  std::size_t i = begin;
  auto fail = [&] {
    out.ok = false;
    return std::move(out);
  };
  while (i < end) {
    const auto* lt = static_cast<const char*>(std::memchr(t.data() + i, '<', end - i));
    if (lt == nullptr) break;
    i = static_cast<std::size_t>(lt - t.data());
    std::string_view rest = t.substr(i, 9);
    std::size_t next = std::string_view::npos;
    if (rest.starts_with("<!--")) {
      if ((next = t.find("-->", i + 4)) == std::string_view::npos) return fail();
      i = next + 3;
    } else if (rest.starts_with("<![CDATA[")) {
      if ((next = t.find("]]>", i + 9)) == std::string_view::npos) return fail();
      i = next + 3;
    } else if (rest.starts_with("</")) {
      if (open.empty() || (next = t.find('>', i)) == std::string_view::npos) return fail();
      out.tags[open.back()].close_begin = static_cast<std::uint32_t>(i);
      open.pop_back();
      i = next + 1;
    } else {
      std::size_t name_end = name_end_from(t, i + 1);
      TagSpan tag{t.substr(i + 1, name_end - i - 1), static_cast<std::uint32_t>(i),
                  static_cast<std::uint32_t>(name_end), 0, {}};
      std::size_t j = skip_space_from(t, name_end);
      while (j < end && t[j] != '>' && t[j] != '/') {
        std::size_t attr_end = name_end_from(t, j);
        std::size_t q = skip_space_from(t, skip_space_from(t, attr_end) + 1);  // after the `=`
        if (attr_end == j || q >= end) return fail();
        std::size_t close = t.find(t[q], q + 1);
        if (close >= end) return fail();
        tag.attributes.push_back({t.substr(j, attr_end - j), static_cast<std::uint32_t>(j),
                                  static_cast<std::uint32_t>(q + 1), static_cast<std::uint32_t>(close)});
        j = skip_space_from(t, close + 1);
      }
      if (j >= end) return fail();
      if (t[j] == '>') {
        open.push_back(out.tags.size());
        i = j + 1;
      } else {
        i = j + 2;  // `/>`
      }
      out.tags.push_back(std::move(tag));
    }
  }
  out.ok = open.empty();
  return out;
}

}  // namespace setplay::xml
