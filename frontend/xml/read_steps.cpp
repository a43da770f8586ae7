// Steps, participants, transitions and directives (docs/language.md §5).
#include "../common/value_limits.hpp"
#include "reader.hpp"

namespace setplay::xml {

std::optional<ir::Directive> Reader::directive(const XMLElement* e) {
  ir::Directive d;
  d.comments = take_comments();
  CommentSink sink(*this, d.comments);
  const std::string_view h = e->Name();
  if (!fits(Kind::directive, h)) {
    reject(e, Kind::directive);
    return std::nullopt;
  }
  d.negated = h == "dont";
  d.range = range(e);
  XmlArgs args(*this, e, keys_of(FormId::do_));
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      auto players = player_list(args.element());
      ok = ok && players.has_value();
      if (players) d.players = std::move(*players);
    } else {
      d.actions.range = range(args.element());
      ok = list(args.element(), false, [&](const XMLElement* item) {
             auto a = action(item);
             if (a) d.actions.items.push_back(std::move(*a));
             return a.has_value();
           }) && ok;
    }
  }
  if (!args.finish() || !ok) return std::nullopt;
  return d;
}

std::optional<ir::Transition> Reader::transition(const XMLElement* e) {
  ir::Transition t;
  t.comments = take_comments();
  CommentSink sink(*this, t.comments);
  const std::string_view h = e->Name();
  if (!fits(Kind::transition, h)) {
    reject(e, Kind::transition);
    return std::nullopt;
  }
  t.range = range(e);
  const bool next = h == "nextStep";
  std::span<const XKey> keys = next ? std::span<const XKey>(keys_of(FormId::next_step)) : std::span<const XKey>(keys_of(FormId::finish));
  XmlArgs args(*this, e, keys);
  std::optional<ir::Integer> target;
  std::optional<ir::Condition> cond;
  std::optional<ir::DirectiveList> directives;
  bool ok = true;
  while (auto key = args.next()) {
    std::string_view name = keys[*key].name;
    if (name == "id") {
      target = integer(e, args.attribute(), "a step id", 0, limits::kMaxId);
      ok = ok && target.has_value();
    } else if (name == "condition") {
      cond = condition_in(args.element());
      ok = ok && cond.has_value();
    } else {
      ir::DirectiveList list_value;
      list_value.range = range(args.element());
      ok = list(args.element(), true, [&](const XMLElement* item) {
             auto d = directive(item);
             if (d) list_value.items.push_back(std::move(*d));
             return d.has_value();
           }) && ok;
      directives = std::move(list_value);
    }
  }
  if (!args.finish() || !ok || (next && !target)) return std::nullopt;
  if (next) {
    t.value = ir::NextStep{*target, std::move(cond), std::move(directives)};
  } else if (h == "finish") {
    t.value = ir::Finish{std::move(cond), std::move(directives)};
  } else {
    t.value = ir::Abort{std::move(cond), std::move(directives)};
  }
  return t;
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
  no_attributes(e);
  std::optional<ir::PlayerRef> who;
  std::optional<ir::Region> where;
  std::size_t count = 0;
  Children children(*this, e);
  for (const XMLElement* c = children.next(); c != nullptr; c = children.next()) {
    ++count;
    if (count == 1) {
      who = player_ref(c);
    } else if (count == 2) {
      where = region(c);
    } else {
      flush_comments();
      report(diag::unexpected_argument(loc(c), what(c), "<at>"));
    }
  }
  if (count < 2) {
    report(diag::wrong_arity(loc(e), "<at>", "a player and a region", count));
    return std::nullopt;
  }
  if (!who || !where || count > 2) return std::nullopt;
  part.player = std::move(*who);
  part.at = std::move(*where);
  return part;
}

std::optional<ir::Step> Reader::step(const XMLElement* e) {
  ir::Step s;
  s.comments = take_comments();
  CommentSink sink(*this, s.comments);
  std::size_t errors_before = error_count();
  if (std::string_view(e->Name()) != "step") {
    reject(e, Kind::step);
    return std::nullopt;
  }
  s.range = range(e);
  XmlArgs args(*this, e, keys_of(FormId::step));
  while (auto key = args.next()) {
    const XMLAttribute* a = args.attribute();
    const XMLElement* holder = args.element();
    switch (*key) {
      case 0:
        if (auto id = integer(e, a, "a step id", 0, limits::kMaxId)) s.id = *id;
        break;
      case 1:
        s.wait_time = number(e, a, "`waitTime`", true);
        break;
      case 2:
        s.abort_time = number(e, a, "`abortTime`", true);
        break;
      case 3:
        list(holder, false, [&](const XMLElement* item) {
          auto p = participation(item);
          if (p) s.participants.push_back(std::move(*p));
          return p.has_value();
        });
        break;
      case 4:
        s.condition = condition_in(holder);
        break;
      case 5:
        one(holder, [&](const XMLElement* v) {
          auto lead = player_ref(v);
          if (lead) s.lead_player = std::move(*lead);
          return lead.has_value();
        });
        break;
      default:
        list(holder, true, [&](const XMLElement* item) {
          auto t = transition(item);
          if (t) s.transitions.push_back(std::move(*t));
          return t.has_value();
        });
    }
  }
  args.finish();
  s.has_errors = error_count() != errors_before;
  return s;
}

}  // namespace setplay::xml
