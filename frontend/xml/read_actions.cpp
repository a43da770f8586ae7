// Actions (docs/language.md §6).
#include "../common/assemble.hpp"
#include "reader.hpp"

namespace setplay::xml {

std::optional<ir::Action> Reader::action(const XMLElement* e) {
  ir::Action act;
  act.comments = take_comments();
  CommentSink sink(*this, act.comments);
  const std::string_view h = e->Name();
  if (!fits(Kind::action, h)) {
    reject(e, Kind::action);
    return std::nullopt;
  }
  act.range = range(e);

  if (assemble::is_plain_action(h)) {
    if (!no_arguments(e)) return std::nullopt;
    act.value = assemble::plain_action(h);
    return act;
  }
  if (h == "seq") {
    no_attributes(e);
    ir::ActSeq seq;
    bool ok = true;
    Children children(*this, e);
    for (const XMLElement* c = children.next(); c != nullptr; c = children.next()) {
      auto a = action(c);
      ok = ok && a.has_value();
      if (a) seq.actions.push_back(std::move(*a));
    }
    if (ok && seq.actions.empty()) {
      report(diag::wrong_arity(loc(e), "<seq>", "at least 1 action", 0));
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    act.value = std::move(seq);
    return act;
  }
  if (assemble::is_region_action(h)) {
    XmlArgs args(*this, e, keys_of(FormId::pos));
    std::optional<ir::Region> r;
    while (args.next()) r = region_in(args.element());
    if (!args.finish() || !r) return std::nullopt;
    act.value = assemble::region_action(h, std::move(*r));
    return act;
  }
  if (assemble::is_players_action(h)) {
    XmlArgs args(*this, e, keys_of(FormId::mark));
    std::optional<ir::PlayerList> players;
    while (args.next()) players = player_list(args.element());
    if (!args.finish() || !players) return std::nullopt;
    act.value = assemble::players_action(h, std::move(*players));
    return act;
  }
  if (h == "moveToOffSideLine") {
    XmlArgs args(*this, e, keys_of(FormId::move_to_offside_line));
    std::optional<ir::DecimalValue> y;
    while (args.next()) y = decimal(e, args.attribute(), args.element(), "`y`");
    if (!args.finish() || !y) return std::nullopt;
    act.value = ir::ActMoveToOffsideLine{std::move(*y)};
    return act;
  }

  // bto, markl, attentionTo: exactly one of two targets.
  std::span<const XKey> keys = h == "bto" ? std::span<const XKey>(keys_of(FormId::bto))
                               : h == "markl" ? std::span<const XKey>(keys_of(FormId::markl))
                                              : std::span<const XKey>(keys_of(FormId::attention_to));
  XmlArgs args(*this, e, keys);
  std::optional<ir::Region> r;
  std::optional<ir::PlayerList> players;
  std::optional<ir::Object> object_value;
  std::optional<ir::KickType> type;
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      r = region_in(args.element());
      ok = ok && r.has_value();
    } else if (*key == 1 && h != "attentionTo") {
      players = player_list(args.element());
      ok = ok && players.has_value();
    } else if (*key == 1) {
      one(args.element(), [&](const XMLElement* v) {
        object_value = object(v);
        return object_value.has_value();
      });
      ok = ok && object_value.has_value();
    } else {
      std::string_view t = trim_xml_space(args.attribute()->Value());
      type = ir::parse_kick_type(t);
      if (!type) {
        report(diag::unknown_kick_type(loc_value(e, args.attribute()), t));
        ok = false;
      }
    }
  }
  args.finish();
  std::string form = fmt::format("<{}>", h);
  std::string second = fmt::format("<{}>", keys[1].name);
  if (args.seen(0) && args.seen(1)) {
    report(diag::conflicting_keywords(args.key_location(1), form, "<region>", second));
    return std::nullopt;
  }
  if (!args.seen(0) && !args.seen(1)) {
    report(diag::missing_alternative(loc(e), form, "<region>", second));
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  auto value = assemble::targeted_action(h, std::move(r), std::move(players), std::move(object_value), type);
  if (!value) return std::nullopt;
  act.value = std::move(*value);
  return act;
}

}  // namespace setplay::xml
