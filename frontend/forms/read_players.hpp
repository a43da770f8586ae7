// Player references (docs/language.md §4), read once for both syntaxes
// against a form cursor (cursor.hpp). Lists are the syntaxes' own: a
// `(list ...)` or a lone item, a holder element.
#pragma once

#include <string>
#include <utility>

#include "cursor.hpp"

namespace setplay::forms {

// `declaring`: inside a setplay's list of players.
template <typename C>
std::optional<ir::PlayerRef> read_player_ref(C& c, bool declaring) {
  std::optional<ir::PlayerRef> bare;
  if (c.bare_player(bare)) return bare;
  auto head = c.head(Kind::player);
  if (!head) return std::nullopt;
  if (*head == "playerRole") {
    SourceRange range;
    auto name = read_single(c, FormId::player_role, range, [](auto& args) { return args.name_value(); });
    if (!name) return std::nullopt;
    return ir::PlayerRef{ir::RoleRef{*name, c.role_form_is_bare(declaring), range}, range};
  }
  typename C::Keywords args(c, FormId::player);
  if (!args.opened()) return std::nullopt;
  std::optional<ir::Team> team;
  std::optional<ir::Integer> number;
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      team = args.word(
          named<ir::Team, 3>, [](Location at, std::string_view t) { return diag::unknown_team(at, t); },
          "a team (`our`, `opp` or `any`)");
      ok = ok && team.has_value();
    } else {
      number = args.player_number();
    }
  }
  bool complete = args.finish();
  SourceRange range = args.range();
  if (!complete || !ok || !team || !number) return std::nullopt;
  return ir::PlayerRef{ir::FixedPlayer{*team, number->value, false, range}, range};
}

}  // namespace setplay::forms
