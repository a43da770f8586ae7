// The construct readers (forms/read_*.hpp) over elements: their entry
// points, and what is spelled in the DOM rather than in keywords: the
// setplay's `version` and `<comment>`, participants, play modes and
// comparisons (attributes), and the elements that hold a list of players, a
// player or a condition.
#include "../common/lexical.hpp"
#include "../common/value_limits.hpp"
#include "../forms/read_actions.hpp"
#include "../forms/read_conditions.hpp"
#include "../forms/read_players.hpp"
#include "../forms/read_setplay.hpp"
#include "cursor.hpp"

namespace setplay::xml {

std::optional<ir::Setplay> Reader::setplay(const XMLElement* e) {
  Cursor c(*this, e);
  return forms::read_setplay(c);
}

std::optional<std::string> Cursor::Keywords::version() {
  std::string_view text = trim_xml_space(args_.attribute()->Value());
  if (lexical::is_version_token(text)) return std::string(text);
  r_.report(diag::wrong_value_kind(r_.loc_value(e_, args_.attribute()), "a version token (no blanks or parentheses)",
                                   fmt::format("`{}`", text)));
  return std::nullopt;
}

// `<comment>free text</comment>`: all its text, verbatim.
std::optional<ir::FreeText> Reader::free_text(const XMLElement* holder) {
  no_attributes(holder);
  std::string text;
  for (const XMLNode* n = holder->FirstChild(); n != nullptr; n = n->NextSibling()) {
    if (const auto* t = n->ToText()) {
      text += t->Value() != nullptr ? t->Value() : "";
    } else if (const auto* c = n->ToComment()) {
      collect(c);
    } else if (const auto* child = n->ToElement()) {
      flush_comments();
      report(diag::unexpected_argument(loc(child), what(child), "<comment>"));
      return std::nullopt;
    }
  }
  flush_comments();
  if (auto why = lexical::paren_imbalance(text)) {
    report(diag::xml_unbalanced_free_text(loc(holder), *why));
    return std::nullopt;
  }
  return ir::FreeText{std::move(text), range(holder)};
}

std::optional<ir::Participation> Reader::participation(const XMLElement* e) {
  ir::Participation part;
  part.comments = take_comments();
  CommentSink sink(*this, part.comments);
  const std::string_view h = e->Name();
  if (!fits(Kind::participation, h)) {
    reject(e, Kind::participation);
    return std::nullopt;
  }
  part.range = range(e);
  if (h != "at") {
    auto who = player_ref(e);
    if (!who) return std::nullopt;
    part.player = std::move(*who);
    return part;
  }
  Cursor c(*this, e);
  if (!forms::read_at(c, part)) return std::nullopt;
  return part;
}

std::optional<ir::Action> Cursor::action() { return forms::read_action(*this); }

std::string Cursor::word_fix(std::string_view word) {
  std::string out;
  for (char c : word) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else {
      out += c;
    }
  }
  return out;
}

std::optional<ir::CondPlayMode> Cursor::play_mode(SourceRange& range) {
  range = r_.range(e_);
  XmlArgs args(r_, e_, keys_of(FormId::playm));
  std::optional<ir::PlayMode> mode;
  SourceRange mode_range;
  while (args.next()) {
    Location at = r_.loc_value(e_, args.attribute());
    mode_range = at.range;
    mode = forms::play_mode_word(*this, trim_xml_space(args.attribute()->Value()), at);
  }
  if (!args.finish() || !mode) return std::nullopt;
  return ir::CondPlayMode{*mode, mode_range};
}

std::optional<ir::Comparison> Cursor::comparison(std::string_view head, SourceRange& range) {
  range = r_.range(e_);
  XmlArgs args(r_, e_, keys_of(FormId::time));
  ir::Comparison cmp;
  bool ok = true;
  while (auto key = args.next()) {
    const XMLAttribute* a = args.attribute();
    if (*key == 0) {
      cmp.op_range = r_.loc_value(e_, a).range;
      auto op = forms::compare_op_word(*this, trim_xml_space(a->Value()), r_.loc_value(e_, a));
      if (op) cmp.op = *op;
      ok = ok && op.has_value();
    } else if (auto value = r_.integer(e_, a, lexical::What(head, lexical::What::Style::element_value_of), limits::comparison_minimum(head),
                                       limits::kMaxCount)) {
      cmp.value = *value;
    } else {
      ok = false;
    }
  }
  if (!args.finish() || !ok) return std::nullopt;
  return cmp;
}

std::optional<ir::PlayerRef> Reader::player_ref(const XMLElement* e, bool declaring) {
  Cursor c(*this, e);
  return forms::read_player_ref(c, declaring);
}

std::optional<ir::PlayerList> Reader::player_list(const XMLElement* holder, bool declaring) {
  ir::PlayerList players;
  players.range = range(holder);
  bool ok = list(holder, false,
                 forms::append_read(players.items, [&](const XMLElement* item) { return player_ref(item, declaring); }));
  if (!ok && players.items.empty()) return std::nullopt;
  return players;
}

}  // namespace setplay::xml
