// Player references and lists (docs/language.md §4).
#include "../common/value_limits.hpp"
#include "parser.hpp"

namespace setplay::sexpr {

std::optional<ir::PlayerRef> Parser::player_ref(bool in_players_list) {
  (void)in_players_list;  // bare names in `:players` are a semantic error, not a syntax one
  SourceRange start = tok().range;
  if (kind() == TokenKind::name) {
    ir::RoleRef role{std::string(tok().text), true, start};
    advance();
    return ir::PlayerRef{std::move(role), start};
  }
  if (kind() == TokenKind::number) {
    auto n = integer("a player number", 0, limits::kMaxJersey);
    if (!n) return std::nullopt;
    return ir::PlayerRef{ir::FixedPlayer{ir::Team::our, n->value, true, start}, start};
  }
  auto head = expect_form(Items::player);
  if (!head) return std::nullopt;
  if (*head == "playerRole") {
    auto form = open(Items::none, keys_of(FormId::player_role));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::player_role));
    std::optional<std::string> name;
    while (args.next()) name = name_value("`:roleName`");
    SourceRange range = form->range(args.finish());
    if (!name) return std::nullopt;
    return ir::PlayerRef{ir::RoleRef{*name, false, range}, range};
  }
  auto form = open(Items::none, keys_of(FormId::player));
  if (!form) return std::nullopt;
  KeywordArgs args(*this, *form, keys_of(FormId::player));
  std::optional<ir::Team> team;
  std::optional<ir::Integer> number;
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      if (kind() == TokenKind::name && (tok().text == "our" || tok().text == "opp" || tok().text == "any")) {
        team = tok().text == "our" ? ir::Team::our : tok().text == "opp" ? ir::Team::opp : ir::Team::any;
        advance();
      } else if (kind() == TokenKind::name || kind() == TokenKind::number) {
        report(diag::unknown_team(loc(tok().range), tok().text));
        advance();
        ok = false;
      } else {
        reject("a team (`our`, `opp` or `any`)");
        ok = false;
      }
    } else {
      number = integer("a player number", 0, limits::kMaxJersey);
      if (number && kind() == TokenKind::rparen && tok().range.begin > number->range.end) {
        note_spelling(ir::SpellingNote::Kind::space_before_paren, {number->range.end, tok().range.begin});
      }
    }
  }
  SourceRange range = form->range(args.finish());
  if (!ok || !team || !number) return std::nullopt;
  return ir::PlayerRef{ir::FixedPlayer{*team, number->value, false, range}, range};
}

std::optional<ir::PlayerList> Parser::player_list(std::string_view key, bool in_players_list) {
  ir::PlayerList list;
  bool ok = list_of(Items::player, key, false, list.bare_single, list.range, [&] {
    auto p = player_ref(in_players_list);
    if (p) list.items.push_back(std::move(*p));
    return p.has_value();
  });
  if (!ok && list.items.empty()) return std::nullopt;
  return list;
}

}  // namespace setplay::sexpr
