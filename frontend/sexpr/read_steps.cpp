// Steps, participants, transitions and directives (docs/language.md §5).
#include "../common/value_limits.hpp"
#include "parser.hpp"

namespace setplay::sexpr {

std::optional<ir::Directive> Parser::directive() {
  ir::Directive d;
  d.comments = take_comments();
  CommentSink sink(*this, d.comments);
  auto head = expect_form(Items::directive);
  if (!head) return std::nullopt;
  d.negated = *head == "dont";
  auto form = open(Items::none, keys_of(FormId::do_));
  if (!form) return std::nullopt;
  KeywordArgs args(*this, *form, keys_of(FormId::do_));
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      auto players = player_list(":players");
      ok = ok && players.has_value();
      if (players) d.players = std::move(*players);
    } else {
      ok = list_of(Items::action, ":actions", false, d.actions.bare_single, d.actions.range, [&] {
             auto a = action();
             if (a) d.actions.items.push_back(std::move(*a));
             return a.has_value();
           }) && ok;
    }
  }
  d.range = form->range(args.finish());
  if (!ok || !args.seen(0) || !args.seen(1)) return std::nullopt;
  return d;
}

// `:directives` of a transition: one directive or a possibly empty list.
static bool read_directives(Parser& p, std::optional<ir::DirectiveList>& out) {
  ir::DirectiveList list;
  bool ok = p.list_of(Items::directive, ":directives", true, list.bare_single, list.range, [&] {
    auto d = p.directive();
    if (d) list.items.push_back(std::move(*d));
    return d.has_value();
  });
  out = std::move(list);
  return ok;
}

std::optional<ir::Transition> Parser::transition() {
  ir::Transition t;
  t.comments = take_comments();
  CommentSink sink(*this, t.comments);
  auto head = expect_form(Items::transition);
  if (!head) return std::nullopt;
  const bool next = *head == "nextStep";
  std::span<const KeySpec> keys = next ? std::span<const KeySpec>(keys_of(FormId::next_step)) : keys_of(FormId::finish);
  auto form = open(Items::none, keys);
  if (!form) return std::nullopt;
  KeywordArgs args(*this, *form, keys);
  std::optional<ir::Integer> target;
  std::optional<ir::Condition> cond;
  std::optional<ir::DirectiveList> directives;
  bool ok = true;
  while (auto key = args.next()) {
    std::string_view name = keys[*key].name;
    if (name == "id") {
      target = integer("a step id", 0, limits::kMaxId);
      ok = ok && target.has_value();
    } else if (name == "condition") {
      cond = condition();
      ok = ok && cond.has_value();
    } else {
      ok = read_directives(*this, directives) && ok;
    }
  }
  t.range = form->range(args.finish());
  if (!ok || (next && !target)) return std::nullopt;
  if (next) {
    t.value = ir::NextStep{*target, std::move(cond), std::move(directives)};
  } else if (*head == "finish") {
    t.value = ir::Finish{std::move(cond), std::move(directives)};
  } else {
    t.value = ir::Abort{std::move(cond), std::move(directives)};
  }
  return t;
}

std::optional<ir::Participation> Parser::participation() {
  ir::Participation part;
  part.comments = take_comments();
  CommentSink sink(*this, part.comments);
  SourceRange start = tok().range;
  if (kind() == TokenKind::lparen && peek_head() == "at") {
    auto form = open(Items::none);
    if (!form) return std::nullopt;
    std::optional<ir::PlayerRef> who;
    std::optional<ir::Region> where;
    std::size_t count = 0;
    if (more(*form)) {
      who = player_ref();
      ++count;
    }
    if (more(*form)) {
      where = region();
      ++count;
    }
    part.range = form->range(close_strict(*form, "argument"));
    if (count < 2) {
      report(diag::wrong_arity(loc(form->head_range), "at", "a player and a region", count));
      return std::nullopt;
    }
    if (!who || !where) return std::nullopt;
    part.player = std::move(*who);
    part.at = std::move(*where);
    return part;
  }
  if (kind() == TokenKind::lparen && !head_fits(Items::participation, peek_head())) {
    expect_form(Items::participation);  // reports
    return std::nullopt;
  }
  auto who = player_ref();
  if (!who) return std::nullopt;
  part.player = std::move(*who);
  part.range = {start.begin, tok().prev_end};
  return part;
}

std::optional<ir::Step> Parser::step() {
  ir::Step s;
  s.comments = take_comments();
  CommentSink sink(*this, s.comments);
  std::size_t errors_before = error_count();
  auto head = expect_form(Items::step);
  if (!head) return std::nullopt;
  auto form = open(Items::none, keys_of(FormId::step));
  if (!form) return std::nullopt;
  KeywordArgs args(*this, *form, keys_of(FormId::step));
  while (auto key = args.next()) {
    switch (*key) {
      case 0:
        if (auto id = integer("a step id", 0, limits::kMaxId)) s.id = *id;
        break;
      case 1:
        s.wait_time = number("`:waitTime`", true);
        break;
      case 2:
        s.abort_time = number("`:abortTime`", true);
        break;
      case 3: {
        SourceRange range;
        bool bare = false;
        list_of(Items::participation, ":participants", false, bare, range, [&] {
          auto p = participation();
          if (p) s.participants.push_back(std::move(*p));
          return p.has_value();
        });
        break;
      }
      case 4:
        s.condition = condition();
        break;
      case 5:
        if (auto lead = player_ref()) s.lead_player = std::move(*lead);
        break;
      default: {
        SourceRange range;
        bool bare = false;
        list_of(Items::transition, ":transitions", true, bare, range, [&] {
          auto t = transition();
          if (t) s.transitions.push_back(std::move(*t));
          return t.has_value();
        });
      }
    }
  }
  s.range = form->range(args.finish());
  s.has_errors = error_count() != errors_before;
  return s;
}

}  // namespace setplay::sexpr
