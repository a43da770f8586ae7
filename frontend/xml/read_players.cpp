// Player references and lists (docs/language.md §4).
#include "../common/value_limits.hpp"
#include "reader.hpp"

namespace setplay::xml {

// `declaring`: inside `<players>` of a setplay, where the s-expression form
// `(playerRole :roleName R)` declares; elsewhere a role is a bare name.
std::optional<ir::PlayerRef> Reader::player_ref(const XMLElement* e, bool declaring) {
  flush_comments();
  std::string_view name = e->Name();
  if (!fits(Kind::player, name)) {
    reject(e, Kind::player);
    return std::nullopt;
  }
  SourceRange at = range(e);
  if (name == "playerRole") {
    XmlArgs args(*this, e, keys_of(FormId::player_role));
    std::optional<std::string> role;
    while (args.next()) role = name_value(e, args.attribute(), "`roleName`");
    if (!args.finish() || !role) return std::nullopt;
    return ir::PlayerRef{ir::RoleRef{*role, !declaring, at}, at};
  }
  XmlArgs args(*this, e, keys_of(FormId::player));
  std::optional<ir::Team> team;
  std::optional<ir::Integer> number;
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      std::string_view t = trim_xml_space(args.attribute()->Value());
      if (t == "our" || t == "opp" || t == "any") {
        team = t == "our" ? ir::Team::our : t == "opp" ? ir::Team::opp : ir::Team::any;
      } else {
        report(diag::unknown_team(loc_value(e, args.attribute()), t));
        ok = false;
      }
    } else {
      number = integer(e, args.attribute(), "a player number", 0, limits::kMaxJersey);
    }
  }
  if (!args.finish() || !ok || !team || !number) return std::nullopt;
  return ir::PlayerRef{ir::FixedPlayer{*team, number->value, false, at}, at};
}

std::optional<ir::PlayerList> Reader::player_list(const XMLElement* holder, bool declaring) {
  ir::PlayerList players;
  players.range = range(holder);
  bool ok = list(holder, false, [&](const XMLElement* item) {
    auto p = player_ref(item, declaring);
    if (p) players.items.push_back(std::move(*p));
    return p.has_value();
  });
  if (!ok && players.items.empty()) return std::nullopt;
  return players;
}

}  // namespace setplay::xml
