// IR -> canonical form tree. The canonical spelling decisions live here, once
// for both writers (docs/formatting.md): docs/language.md's key order, `(list ...)`
// where the original library needs it, roles declared as `(playerRole :roleName R)` and referenced by
// bare name, fixed players always in full, parameters as written, absent
// optional values left out.
#include "form_tree.hpp"

#include <algorithm>
#include <span>
#include <type_traits>

#include <fmt/format.h>

#include "overload.hpp"
#include "setplay/ir/number_format.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay::writer {

namespace {

Node atom(std::string text, AtomKind kind = AtomKind::scalar) {
  Node n;
  n.atom = kind;
  n.text = std::move(text);
  return n;
}

Node form(std::string_view head, SourceRange range = {}) {
  Node n;
  n.args.reserve(4);  // most forms have up to four arguments; fewer reallocations
  n.is_form = true;
  n.text = std::string(head);
  n.range = range;
  return n;
}

// A form named by its row in the language table, in both spellings (an
// attention object has no s-expression head: it is written by its XML name).
Node form(syntax::FormId id, SourceRange range = {}) {
  const syntax::Form& row = syntax::form(id);
  Node n = form(row.head.empty() ? row.xml : row.head, range);
  if (!row.head.empty() && row.xml != row.head) n.xml_head = row.xml;
  n.row = &row;
  return n;
}

syntax::As xml_as(const syntax::Form* row, std::string_view name) {
  if (row == nullptr || name.empty()) return syntax::As::either;
  auto i = syntax::key_index(row->id, name);
  return i ? row->keys[*i].as : syntax::As::either;
}

Node list_form(std::string_view head = "list") {
  Node n = form(head);
  n.is_list = true;
  return n;
}

// Players, participants, parameters and points: short items that fill lines.
Node filled_list() {
  Node n = list_form();
  n.fills = true;
  return n;
}

// A keyword argument goes to its place in the table's write order, whatever
// the order of the calls; its XML spelling comes from the row.
void key(Node& f, std::string_view k, Node&& value) {
  Arg a{k, false, std::move(value), xml_as(f.row, k), f.row != nullptr ? syntax::write_rank(f.row->id, k) : 0};
  auto later = std::find_if(f.args.begin(), f.args.end(), [&](const Arg& b) { return !b.positional && b.rank > a.rank; });
  f.args.insert(later, std::move(a));
}
void item(Node& f, Node&& value, std::string_view xml_name = {}) {
  f.args.push_back(Arg{xml_name, true, std::move(value), xml_as(f.row, xml_name), 0});
}

Node number(double value) { return atom(ir::format_number(value)); }
Node integer(std::int64_t value) { return atom(fmt::to_string(value)); }

Node with_comments(Node n, const ir::Comments& comments) {
  n.comments = &comments;
  return n;
}

// The declaration row of a parameter type: `(decimal :name N)` and its siblings.
syntax::FormId param_row(ir::ParamType t) {
  switch (t) {
    case ir::ParamType::integer: return syntax::FormId::param_integer;
    case ir::ParamType::decimal: return syntax::FormId::param_decimal;
    case ir::ParamType::point: return syntax::FormId::param_point;
    case ir::ParamType::region: return syntax::FormId::param_region;
  }
  return syntax::FormId::param_decimal;
}

Node param_form(const ir::ParamRef& p) {
  Node f = form(param_row(*p.written_type), p.range);
  key(f, "name", atom(p.name));
  return f;
}

// A parameter use: the inline form if it was written so, else the bare name,
// which XML writes as an attribute value (numbers) or a `<param>` (points, regions).
Node param_use(const ir::ParamRef& p, AtomKind bare) {
  if (p.written_type) return param_form(p);
  Node n = atom(p.name, bare);
  n.range = p.range;
  return n;
}

Node decimal(const ir::DecimalValue& d) {
  return ir::visit(Overload{[](const ir::Number& n) { return number(n.value); },
                             [](const ir::ParamRef& p) { return param_use(p, AtomKind::scalar); }},
                    d.value);
}

Node integer_value(const ir::IntegerValue& v) {
  return ir::visit(Overload{[](const ir::Integer& n) { return integer(n.value); },
                             [](const ir::ParamRef& p) { return param_use(p, AtomKind::scalar); }},
                    v.value);
}

// Inside `:players` roles are declared in full; elsewhere they are named bare.
Node player(const ir::PlayerRef& p, bool declaring = false) {
  return ir::visit(Overload{[&](const ir::RoleRef& r) {
                               if (!declaring) return atom(r.name, AtomKind::role);
                               Node f = form(syntax::FormId::player_role, p.range);
                               key(f, "roleName", atom(r.name));
                               return f;
                             },
                             [&](const ir::FixedPlayer& fp) {
                               Node f = form(syntax::FormId::player, p.range);
                               key(f, "team", atom(std::string(ir::name(fp.team))));
                               key(f, "number", integer(fp.number));
                               return f;
                             }},
                    p.value);
}

Node player_list(const ir::PlayerList& list, bool declaring = false) {
  Node l = filled_list();
  l.bare_if_single = true;
  for (const auto& p : list.items) item(l, player(p, declaring));
  return l;
}

Node point(const ir::Point& p);

Node point_fixed(const ir::PtFixed& f, SourceRange range) {
  Node n = form(syntax::FormId::pt, range);
  key(n, "x", decimal(f.x));
  key(n, "y", decimal(f.y));
  return n;
}

Node point(const ir::Point& p) {
  return ir::visit(Overload{[&](const ir::PtFixed& f) { return point_fixed(f, p.range); },
                             [&](const ir::PtBall&) {
                               Node n = form(syntax::FormId::pt, p.range);
                               item(n, atom("ball", AtomKind::marker), "ball");
                               return n;
                             },
                             [&](const ir::PtPlayer& pl) {
                               Node n = form(syntax::FormId::pt, p.range);
                               key(n, "player", player(pl.player));
                               return n;
                             },
                             [&](const ir::PtRel& r) {
                               Node n = form(syntax::FormId::pt_rel, p.range);
                               key(n, "x", decimal(r.x));
                               key(n, "y", decimal(r.y));
                               key(n, "pt", point(*r.base));
                               return n;
                             },
                             [&](const ir::PtSum& s) {
                               Node n = form(syntax::FormId::pt_sum, p.range);
                               item(n, point(*s.lhs));
                               item(n, point(*s.rhs));
                               return n;
                             },
                             [&](const ir::ParamRef& r) { return param_use(r, AtomKind::param); }},
                    p.value);
}

Node points(std::span<const ir::Point> ps) {
  Node l = filled_list();
  for (const auto& p : ps) item(l, point(p));
  return l;
}

Node region(const ir::Region& r) {
  return ir::visit(Overload{[&](const ir::Point& p) { return point(p); },
                             [&](const ir::RegNamed& n) {
                               Node f = form(syntax::FormId::reg_named, r.range);
                               key(f, "name", atom(n.name));
                               return f;
                             },
                             [&](const ir::Arc& a) {
                               Node f = form(syntax::FormId::arc, r.range);
                               key(f, "center", point(a.center));
                               if (a.radius_small) key(f, "radius_small", decimal(*a.radius_small));
                               key(f, "radius_large", decimal(a.radius_large));
                               if (a.angle_begin) key(f, "angle_begin", decimal(*a.angle_begin));
                               if (a.angle_span) key(f, "angle_span", decimal(*a.angle_span));
                               return f;
                             },
                             [&](const ir::Triang& t) {
                               Node f = form(syntax::FormId::triang, r.range);
                               key(f, "points", points(t.points));
                               return f;
                             },
                             [&](const ir::Rec& t) {
                               Node f = form(syntax::FormId::rec, r.range);
                               key(f, "points", points(t.points));
                               return f;
                             },
                             [&](const ir::ParamRef& p) { return param_use(p, AtomKind::param); }},
                    r.value);
}

Node object(const ir::Object& o) {
  return ir::visit(Overload{[&](const ir::ObjBall&) { return form(syntax::FormId::ball, o.range); },
                             [&](const ir::ObjOppGoal&) { return form(syntax::FormId::opp_goal, o.range); },
                             [&](const ir::ObjOwnGoal&) { return form(syntax::FormId::own_goal, o.range); },
                             [&](const ir::PlayerRef& p) { return player(p); }},
                    o.value);
}

Node action(const ir::Action& a);

Node region_action(syntax::FormId head, const ir::Region& r, SourceRange range) {
  Node f = form(head, range);
  key(f, "region", region(r));
  return f;
}

Node players_action(syntax::FormId head, const ir::PlayerList& pl, SourceRange range) {
  Node f = form(head, range);
  key(f, "players", player_list(pl));
  return f;
}

constexpr auto kActionIds = syntax::own_ids<syntax::Kind::action>();

Node action(const ir::Action& a) {
  const SourceRange at = a.range;
  Node n = ir::visit(
      Overload{[&](const ir::ActPos& x) { return region_action(syntax::FormId::pos, x.region, at); },
               [&](const ir::ActBto& x) {
                 Node f = form(syntax::FormId::bto, at);
                 if (const auto* r = std::get_if<ir::Region>(&x.target)) {
                   key(f, "region", region(*r));
                 } else {
                   key(f, "players", player_list(std::get<ir::PlayerList>(x.target)));
                 }
                 if (x.type) key(f, "type", atom(std::string(ir::name(*x.type))));
                 return f;
               },
               [&](const ir::ActMark& x) { return players_action(syntax::FormId::mark, x.players, at); },
               [&](const ir::ActMarkLine& x) {
                 Node f = form(syntax::FormId::markl, at);
                 if (const auto* pl = std::get_if<ir::PlayerList>(&x.target)) {
                   key(f, "players", player_list(*pl));
                 } else {
                   key(f, "region", region(std::get<ir::Region>(x.target)));
                 }
                 return f;
               },
               [&](const ir::ActOline& x) { return region_action(syntax::FormId::oline, x.region, at); },
               [&](const ir::ActClear& x) { return region_action(syntax::FormId::clear, x.region, at); },
               [&](const ir::ActDribble& x) { return region_action(syntax::FormId::dribble, x.region, at); },
               // shoot, hold, intercept, stop, markGoal, receiveBall: the head alone,
               // the table's row at the variant's index.
               [&](const auto& x) -> Node requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> {
                 return form(kActionIds[a.value.index()], at);
               },
               [&](const ir::ActTackle& x) { return players_action(syntax::FormId::tackle, x.players, at); },
               [&](const ir::ActAttentionTo& x) {
                 Node f = form(syntax::FormId::attention_to, at);
                 if (const auto* r = std::get_if<ir::Region>(&x.target)) {
                   key(f, "region", region(*r));
                 } else {
                   key(f, "object", object(std::get<ir::Object>(x.target)));
                 }
                 return f;
               },
               [&](const ir::ActMoveToOffsideLine& x) {
                 Node f = form(syntax::FormId::move_to_offside_line, at);
                 key(f, "y", decimal(x.y));
                 return f;
               },
               [&](const ir::ActSeq& x) {
                 Node f = form(syntax::FormId::seq, at);
                 for (const auto& s : x.actions) item(f, action(s));
                 return f;
               }},
      a.value);
  return with_comments(std::move(n), a.comments);
}

Node condition(const ir::Condition& c);

Node operands(syntax::FormId head, const std::vector<ir::Condition>& cs, SourceRange range) {
  Node f = form(head, range);
  for (const auto& c : cs) item(f, condition(c));
  return f;
}

Node comparison(syntax::FormId head, const ir::Comparison& cmp, SourceRange range) {
  Node f = form(head, range);
  item(f, atom(std::string(ir::name(cmp.op))), "op");
  item(f, integer(cmp.value.value), "value");
  return f;
}

constexpr auto kConditionIds = syntax::own_ids<syntax::Kind::condition>();

Node condition(const ir::Condition& c) {
  const SourceRange at = c.range;
  Node n = ir::visit(
      Overload{// true, false: the head alone, the table's row at the variant's index.
               [&](const auto& x) -> Node requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> {
                 return form(kConditionIds[c.value.index()], at);
               },
               [&](const ir::CondAnd& x) { return operands(syntax::FormId::cond_and, x.operands, at); },
               [&](const ir::CondOr& x) { return operands(syntax::FormId::cond_or, x.operands, at); },
               [&](const ir::CondNot& x) {
                 Node f = form(syntax::FormId::cond_not, at);
                 item(f, condition(*x.operand));
                 return f;
               },
               [&](const ir::CondPlayMode& x) {
                 Node f = form(syntax::FormId::playm, at);
                 item(f, atom(std::string(ir::name(x.mode))), "mode");
                 return f;
               },
               [&](const ir::CondBallPos& x) { return region_action(syntax::FormId::bpos, x.region, at); },
               [&](const ir::CondPlayerPos& x) {
                 Node f = form(syntax::FormId::ppos, at);
                 key(f, "players", player_list(x.players));
                 if (x.min) key(f, "min", integer_value(*x.min));
                 if (x.max) key(f, "max", integer_value(*x.max));
                 key(f, "region", region(x.region));
                 return f;
               },
               [&](const ir::CondBallOwner& x) { return players_action(syntax::FormId::bowner, x.players, at); },
               [&](const ir::CondCanShoot& x) { return players_action(syntax::FormId::can_shoot, x.players, at); },
               [&](const ir::CondCanPassPlayer& x) {
                 Node f = form(syntax::FormId::can_pass_pl, at);
                 key(f, "from", player_list(x.from));
                 key(f, "to", player_list(x.to));
                 return f;
               },
               [&](const ir::CondCanPassRegion& x) {
                 Node f = form(syntax::FormId::can_pass_reg, at);
                 key(f, "from", player_list(x.from));
                 key(f, "to", region(x.to));
                 return f;
               },
               [&](const ir::CondNearOffsideLine& x) { return players_action(syntax::FormId::near_offside_line, x.players, at); },
               [&](const ir::CondTime& x) { return comparison(syntax::FormId::time, x, at); },
               [&](const ir::CondOurGoals& x) { return comparison(syntax::FormId::our_goals, x, at); },
               [&](const ir::CondOppGoals& x) { return comparison(syntax::FormId::opp_goals, x, at); },
               [&](const ir::CondGoalDiff& x) { return comparison(syntax::FormId::goal_diff, x, at); }},
      c.value);
  return with_comments(std::move(n), c.comments);
}

Node directive(const ir::Directive& d) {
  Node f = form(d.negated ? syntax::FormId::dont : syntax::FormId::do_, d.range);
  key(f, "players", player_list(d.players));
  Node actions = list_form();
  actions.bare_if_single = true;
  for (const auto& a : d.actions.items) item(actions, action(a));
  key(f, "actions", std::move(actions));
  return with_comments(std::move(f), d.comments);
}

void transition_body(Node& f, const std::optional<ir::Condition>& c, const std::optional<ir::DirectiveList>& ds) {
  if (c) key(f, "condition", condition(*c));
  if (ds) {
    Node l = list_form();
    for (const auto& d : ds->items) item(l, directive(d));
    key(f, "directives", std::move(l));
  }
}

Node transition(const ir::Transition& t) {
  Node n = ir::visit(Overload{[&](const ir::NextStep& x) {
                                 Node f = form(syntax::FormId::next_step, t.range);
                                 key(f, "id", integer(x.step.value));
                                 transition_body(f, x.condition, x.directives);
                                 return f;
                               },
                               [&](const ir::Finish& x) {
                                 Node f = form(syntax::FormId::finish, t.range);
                                 transition_body(f, x.condition, x.directives);
                                 return f;
                               },
                               [&](const ir::Abort& x) {
                                 Node f = form(syntax::FormId::abort, t.range);
                                 transition_body(f, x.condition, x.directives);
                                 return f;
                               }},
                      t.value);
  return with_comments(std::move(n), t.comments);
}

Node participation(const ir::Participation& p) {
  if (!p.at) return with_comments(player(p.player), p.comments);
  Node f = form(syntax::FormId::at, p.range);
  item(f, player(p.player));
  item(f, region(*p.at));
  return with_comments(std::move(f), p.comments);
}

Node step(const ir::Step& s) {
  Node f = form(syntax::FormId::step, s.range);
  key(f, "id", integer(s.id.value));
  if (s.wait_time) key(f, "waitTime", number(s.wait_time->value));
  if (s.abort_time) key(f, "abortTime", number(s.abort_time->value));
  Node parts = filled_list();
  for (const auto& p : s.participants) item(parts, participation(p));
  key(f, "participants", std::move(parts));
  if (s.condition) key(f, "condition", condition(*s.condition));
  key(f, "leadPlayer", player(s.lead_player));
  Node ts = list_form();
  for (const auto& t : s.transitions) item(ts, transition(t));
  key(f, "transitions", std::move(ts));
  return with_comments(std::move(f), s.comments);
}

Node parameter(const ir::Parameter& p) {
  Node f = form(param_row(p.type), p.range);
  key(f, "name", atom(p.name));
  return with_comments(std::move(f), p.comments);
}

Node setplay(const ir::Setplay& sp) {
  Node f = form(syntax::FormId::setplay, sp.range);
  key(f, "name", atom(sp.name));
  if (sp.id) key(f, "id", integer(sp.id->value));
  if (sp.invertible) key(f, "invertible", atom(*sp.invertible ? "true" : "false"));
  if (sp.version) key(f, "version", atom(*sp.version));
  if (sp.comment) {
    Node text = atom(sp.comment->text, AtomKind::free_text);
    text.range = sp.comment->range;
    key(f, "comment", std::move(text));
  }
  if (!sp.parameters.empty()) {
    Node l = filled_list();
    for (const auto& p : sp.parameters) item(l, parameter(p));
    key(f, "parameters", std::move(l));
  }
  key(f, "players", player_list(sp.players, true));
  if (sp.abort_condition) key(f, "abortCond", condition(*sp.abort_condition));
  Node steps = list_form("seq");
  for (const auto& s : sp.steps) item(steps, step(s));
  key(f, "steps", std::move(steps));
  return with_comments(std::move(f), sp.comments);
}

}  // namespace

Node build_setplay(const ir::Setplay& sp) { return setplay(sp); }

}  // namespace setplay::writer
