// Steps, transitions and directives (docs/language.md §5), read once for
// both syntaxes against a form cursor (cursor.hpp). Participants are the
// cursor's: a bare player is one in the s-expression syntax only.
#pragma once

#include <utility>

#include "../common/value_limits.hpp"
#include "cursor.hpp"
#include "read_geometry.hpp"
#include "read_players.hpp"

namespace setplay::forms {

// `(at PLAYER REGION)` / `<at>`, at a form the caller found to be one: fills
// `part`; false when it could not be read (reported).
template <typename C>
bool read_at(C& c, ir::Participation& part) {
  std::optional<ir::PlayerRef> who;
  std::optional<ir::Region> where;
  auto range = c.positional(Kind::none, 2, "a player and a region", [&](std::size_t i, C& item) {
    if (i == 0) {
      who = read_player_ref(item, false);
    } else {
      where = read_region(item);
    }
  });
  if (!range || !who || !where) return false;
  part.range = *range;
  part.player = std::move(*who);
  part.at = std::move(*where);
  return true;
}

template <typename C>
std::optional<ir::Directive> read_directive(C& c) {
  ir::Directive d;
  auto sink = c.attach(d.comments);
  auto head = c.head(Kind::directive);
  if (!head) return std::nullopt;
  d.negated = *head == "dont";
  typename C::Keywords args(c, FormId::do_);
  if (!args.opened()) return std::nullopt;
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      auto players = args.player_list();
      ok = ok && players.has_value();
      if (players) d.players = std::move(*players);
    } else {
      ok = args.list(Kind::action, false, d.actions.bare_single, d.actions.range,
                     append_read(d.actions.items, &C::action)) &&
           ok;
    }
  }
  bool complete = args.finish();
  d.range = args.range();
  if (!complete || !ok) return std::nullopt;
  return d;
}

template <typename C>
std::optional<ir::Transition> read_transition(C& c) {
  ir::Transition t;
  auto sink = c.attach(t.comments);
  auto head = c.head(Kind::transition);
  if (!head) return std::nullopt;
  const bool next = *head == "nextStep";
  const FormId id = next ? FormId::next_step : FormId::finish;
  const auto& keys = syntax::form(id).keys;
  typename C::Keywords args(c, id);
  if (!args.opened()) return std::nullopt;
  std::optional<ir::Integer> target;
  std::optional<ir::Condition> cond;
  std::optional<ir::DirectiveList> directives;
  bool ok = true;
  while (auto key = args.next()) {
    std::string_view name = keys[*key].name;
    if (name == "id") {
      target = args.integer("a step id", 0, limits::kMaxId);
      ok = ok && target.has_value();
    } else if (name == "condition") {
      cond = args.condition();
      ok = ok && cond.has_value();
    } else {
      ir::DirectiveList list;
      ok = args.list(Kind::directive, true, list.bare_single, list.range,
                     append_read(list.items, read_directive<C>)) &&
           ok;
      directives = std::move(list);
    }
  }
  bool complete = args.finish();
  t.range = args.range();
  if (!complete || !ok || (next && !target)) return std::nullopt;
  if (next) {
    t.value = ir::NextStep{*target, std::move(cond), std::move(directives)};
  } else if (*head == "finish") {
    t.value = ir::Finish{std::move(cond), std::move(directives)};
  } else {
    t.value = ir::Abort{std::move(cond), std::move(directives)};
  }
  return t;
}

template <typename C>
std::optional<ir::Step> read_step(C& c) {
  ir::Step s;
  auto sink = c.attach(s.comments);
  std::size_t errors_before = c.error_count();
  auto head = c.head(Kind::step);
  if (!head) return std::nullopt;
  typename C::Keywords args(c, FormId::step);
  if (!args.opened()) return std::nullopt;
  SourceRange list_range;
  bool bare = false;
  while (auto key = args.next()) {
    switch (*key) {
      case 0:
        if (auto id = args.integer("a step id", 0, limits::kMaxId)) s.id = *id;
        break;
      case 1:
        s.wait_time = args.number(true);
        break;
      case 2:
        s.abort_time = args.number(true);
        break;
      case 3:
        args.list(Kind::participation, false, bare, list_range, append_read(s.participants, &C::participation));
        break;
      case 4:
        s.condition = args.condition();
        break;
      case 5:
        if (auto lead = args.player()) s.lead_player = std::move(*lead);
        break;
      default:
        args.list(Kind::transition, true, bare, list_range, append_read(s.transitions, read_transition<C>));
    }
  }
  args.finish();
  s.range = args.range();
  s.has_errors = c.error_count() != errors_before;
  return s;
}

}  // namespace setplay::forms
