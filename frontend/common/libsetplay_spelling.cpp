#include "libsetplay_spelling.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace setplay::lexical {

namespace {

using Kind = ir::SpellingNote::Kind;

bool is_word(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.' || c == '+';
}
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

class Scan {
 public:
  Scan(std::string_view text, ir::Setplay& sp) : text_(text), sp_(sp) {
    begin_ = std::min<std::size_t>(sp.range.begin, text.size());
    end_ = std::min<std::size_t>(std::max(sp.range.end, sp.range.begin), text.size());
    if (sp.comment) {
      skip_begin_ = sp.comment->range.begin;
      skip_end_ = sp.comment->range.end;
    }
  }

  void run() {
    raw_text();
    numbers();
    trailing_comment();
  }

 private:
  void note(Kind kind, std::size_t b, std::size_t e, std::string form = {}) {
    sp_.spelling.push_back({kind, {static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)}, std::move(form)});
  }

  // One pass over the characters outside `;` comments and `:comment` text.
  void raw_text() {
    for (std::size_t i = begin_; i < end_; ++i) {
      if (i >= skip_begin_ && i < skip_end_) {
        i = skip_end_ - 1;
        continue;
      }
      const char c = text_[i];
      if (c == ';') {
        while (i + 1 < end_ && text_[i + 1] != '\n') ++i;
      } else if (c == '\n') {
        if (i > begin_ && i + 1 < end_ && is_word(text_[i - 1]) && is_word(text_[i + 1])) line_join(i);
      } else if (c == ':' && text_.substr(i, 8) == ":version" && !is_word(at(i + 8))) {
        version(i + 8);
      } else if (c == ':' && text_.substr(i, 7) == ":number" && !is_word(at(i + 7))) {
        player_number(i + 7);
      } else if (c == '(' && (head_is(i, "rec") || head_is(i, "triang"))) {
        region_points(i);
      }
    }
  }

  void line_join(std::size_t nl) {
    std::size_t b = nl, e = nl + 1;
    while (b > begin_ && is_word(text_[b - 1])) --b;
    while (e < end_ && is_word(text_[e])) ++e;
    std::string joined(text_.substr(b, nl - b));
    joined += text_.substr(nl + 1, e - nl - 1);
    note(Kind::line_join, nl - 1, nl, std::move(joined));
  }

  // `;` comments after the last setplay of a file: the reader keeps them for
  // the playbook, where no setplay's check sees them.
  void trailing_comment() {
    std::size_t i = text_.find_first_not_of(" \t\r\n", end_);
    if (i == std::string_view::npos || text_[i] != ';' || text_.find('(', i) != std::string_view::npos) return;
    note(Kind::line_comment, i, std::min(text_.find('\n', i), text_.size()));
  }

  char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }
  bool head_is(std::size_t open, std::string_view head) const {
    return text_.substr(open + 1, head.size()) == head && !is_word(at(open + 1 + head.size()));
  }

  // `:version V⏎X`: the library reads V up to a blank, so it runs into X.
  void version(std::size_t i) {
    while (i < end_ && (text_[i] == ' ' || text_[i] == '\t')) ++i;
    const std::size_t token = i;
    while (i < end_ && !is_blank(text_[i]) && text_[i] != '(' && text_[i] != ')') ++i;
    if (i == token) return;
    std::size_t nl = i;
    if (at(nl) == '\r') ++nl;
    if (at(nl) == '\n' && nl + 1 < end_ && !is_blank(text_[nl + 1])) note(Kind::version_line_end, token, i);
  }

  // `(rec :points (list P P))`: a blank before the list's `)` is one `)` the
  // library leaves unread.
  void region_points(std::size_t open) {
    std::size_t list = text_.find("(list", open);
    if (list == std::string_view::npos || list >= end_) return;
    int depth = 0;
    for (std::size_t i = list; i < end_; ++i) {
      if (text_[i] == ';') {
        while (i + 1 < end_ && text_[i + 1] != '\n') ++i;
      } else if (text_[i] == '(') {
        ++depth;
      } else if (text_[i] == ')' && --depth == 0) {
        std::size_t b = i;
        while (b > list && is_blank(text_[b - 1])) --b;
        if (b != i) note(Kind::region_close_space, b, i + 1, head_is(open, "rec") ? "rec" : "triang");
        return;
      } else if (depth > 2 && text_[i] == ':' && text_.substr(i, 7) == ":points") {
        return;  // malformed: the reader reported it
      }
    }
  }

  // Where the library wants an unsigned integer: digits only.
  void unsigned_at(SourceRange r, const char* key) {
    if (r.end <= r.begin || r.end > text_.size()) return;
    std::string_view spelt = text_.substr(r.begin, r.end - r.begin);
    if (spelt.front() == '+') {
      note(Kind::plus_sign, r.begin, r.end, key);
      spelt.remove_prefix(1);
    }
    if (!std::all_of(spelt.begin(), spelt.end(), is_digit)) note(Kind::unsigned_spelling, r.begin, r.end, key);
  }

  // `(player :team T :number N)`: N is an unsigned integer to the library
  // (a bare jersey number is not), so `+7` and `-0` fail there.
  void player_number(std::size_t i) {
    while (i < end_ && is_blank(text_[i])) ++i;
    std::size_t e = i;
    while (e < end_ && is_word(text_[e])) ++e;
    if (e - i < 2 || (text_[i] != '+' && text_[i] != '-')) return;
    if (!std::all_of(text_.begin() + i + 1, text_.begin() + e, is_digit)) return;  // not a number: the reader reported it
    note(text_[i] == '+' ? Kind::plus_sign : Kind::unsigned_spelling, i, e, ":number");
  }

  void numbers() {
    if (sp_.id) unsigned_at(sp_.id->range, ":id");
    for (const ir::Step& step : sp_.steps) {
      unsigned_at(step.id.range, ":id");
      if (step.wait_time) unsigned_at(step.wait_time->range, ":waitTime");
      if (step.abort_time) unsigned_at(step.abort_time->range, ":abortTime");
      for (const ir::Transition& t : step.transitions) {
        if (const auto* next = std::get_if<ir::NextStep>(&t.value)) unsigned_at(next->step.range, ":id");
      }
    }
  }

  std::string_view text_;
  ir::Setplay& sp_;
  std::size_t begin_ = 0, end_ = 0;
  std::size_t skip_begin_ = 0, skip_end_ = 0;
};

}  // namespace

void note_libsetplay_spelling(std::string_view text, ir::Setplay& sp) { Scan(text, sp).run(); }

}  // namespace setplay::lexical
