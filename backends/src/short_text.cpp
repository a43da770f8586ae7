#include "short_text.hpp"

#include <type_traits>

#include "overload.hpp"
#include "setplay/ir/number_format.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay::shorttext {

namespace {

template <class List, class F>
std::string join(const List& items, std::string_view sep, F&& each) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += sep;
    out += each(item);
  }
  return out;
}

std::string integer(const ir::IntegerValue& v) {
  return ir::visit(Overload{[](const ir::Integer& i) { return std::to_string(i.value); },
                             [](const ir::ParamRef& p) { return p.name; }},
                    v.value);
}

// Operands of `and`/`or` that are themselves `and`/`or` get parentheses.
std::string operand(const ir::Condition& c) {
  bool compound = std::holds_alternative<ir::CondAnd>(c.value) || std::holds_alternative<ir::CondOr>(c.value);
  return compound ? "(" + condition(c) + ")" : condition(c);
}

std::string comparison(std::string_view subject, const ir::Comparison& c) {
  return std::string(subject) + " " + std::string(ir::name(c.op)) + " " + std::to_string(c.value.value);
}

std::string object(const ir::Object& o) {
  return ir::visit(Overload{[](const ir::ObjBall&) { return std::string("ball"); },
                             [](const ir::ObjOppGoal&) { return std::string("their goal"); },
                             [](const ir::ObjOwnGoal&) { return std::string("our goal"); },
                             [](const ir::PlayerRef& p) { return player(p); }},
                    o.value);
}

std::string kick_suffix(const std::optional<ir::KickType>& type) {
  if (!type || *type == ir::KickType::normal) return "";
  return " (" + std::string(ir::name(*type)) + ")";
}

}  // namespace

std::string decimal(const ir::DecimalValue& v) {
  return ir::visit(Overload{[](const ir::Number& n) { return ir::format_number(n.value); },
                             [](const ir::ParamRef& p) { return p.name; }},
                    v.value);
}

std::string player(const ir::PlayerRef& p) {
  return ir::visit(Overload{[](const ir::RoleRef& r) { return r.name; },
                             [](const ir::FixedPlayer& f) {
                               std::string team = f.team == ir::Team::our ? "" : std::string(ir::name(f.team)) + " ";
                               if (f.number == 0) return f.team == ir::Team::any ? std::string("any player") : team.empty() ? std::string("any of ours") : std::string("any opp");
                               return team + "#" + std::to_string(f.number);
                             }},
                    p.value);
}

std::string players(const ir::PlayerList& list) {
  return join(list.items, ",", [](const ir::PlayerRef& p) { return player(p); });
}

std::string point(const ir::Point& p) {
  return ir::visit(
      Overload{[](const ir::PtFixed& f) { return "(" + decimal(f.x) + "," + decimal(f.y) + ")"; },
               [](const ir::PtBall&) { return std::string("ball"); },
               [](const ir::PtPlayer& pl) { return "@" + player(pl.player); },
               [](const ir::PtRel& r) { return point(*r.base) + "+(" + decimal(r.x) + "," + decimal(r.y) + ")"; },
               [](const ir::PtSum& s) { return point(*s.lhs) + "+" + point(*s.rhs); },
               [](const ir::ParamRef& r) { return r.name; }},
      p.value);
}

std::string region(const ir::Region& r) {
  return ir::visit(
      Overload{[](const ir::Point& p) { return point(p); }, [](const ir::RegNamed& n) { return n.name; },
               [](const ir::Arc& a) {
                 std::string out = "arc(" + point(a.center) + " r";
                 if (a.radius_small) out += decimal(*a.radius_small) + "..";
                 out += decimal(a.radius_large);
                 if (a.angle_begin || a.angle_span) {
                   out += " " + (a.angle_begin ? decimal(*a.angle_begin) : std::string("0")) + "+" +
                          (a.angle_span ? decimal(*a.angle_span) : std::string("360")) + "deg";
                 }
                 return out + ")";
               },
               [](const ir::Triang& t) {
                 return "tri(" + point(t.points[0]) + " " + point(t.points[1]) + " " + point(t.points[2]) + ")";
               },
               [](const ir::Rec& rc) { return "rec(" + point(rc.points[0]) + " " + point(rc.points[1]) + ")"; },
               [](const ir::ParamRef& p) { return p.name; }},
      r.value);
}

// The rows stand in variant order (ir/src/syntax.cpp).
constexpr auto kActionHeads = syntax::own_heads<syntax::Kind::action>();
constexpr auto kConditionHeads = syntax::own_heads<syntax::Kind::condition>();

std::string condition(const ir::Condition& c) {
  return ir::visit(
      Overload{// true, false: the head alone
               [&](const auto& x) -> std::string requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> {
                 return std::string(kConditionHeads[c.value.index()]);
               },
               [](const ir::CondAnd& a) { return join(a.operands, " & ", operand); },
               [](const ir::CondOr& o) { return join(o.operands, " | ", operand); },
               [](const ir::CondNot& n) { return "!" + operand(*n.operand); },
               [](const ir::CondPlayMode& m) { return "playm " + std::string(ir::name(m.mode)); },
               [](const ir::CondBallPos& b) { return "ball in " + region(b.region); },
               [](const ir::CondPlayerPos& p) {
                 std::string count;
                 if (p.min || p.max) {
                   count = (p.min ? integer(*p.min) : std::string("1")) + ".." + (p.max ? integer(*p.max) : std::string("11")) + " of ";
                 }
                 return count + players(p.players) + " in " + region(p.region);
               },
               [](const ir::CondBallOwner& b) { return "owner " + players(b.players); },
               [](const ir::CondCanShoot& s) { return "canShoot " + players(s.players); },
               [](const ir::CondCanPassPlayer& p) { return "canPass " + players(p.from) + "->" + players(p.to); },
               [](const ir::CondCanPassRegion& p) { return "canPass " + players(p.from) + "->" + region(p.to); },
               [](const ir::CondNearOffsideLine& n) { return "nearOffside " + players(n.players); },
               [](const ir::CondTime& t) { return comparison("time", t); },
               [](const ir::CondOurGoals& t) { return comparison("our_goals", t); },
               [](const ir::CondOppGoals& t) { return comparison("opp_goals", t); },
               [](const ir::CondGoalDiff& t) { return comparison("goal_diff", t); }},
      c.value);
}

std::string action(const ir::Action& a) {
  return ir::visit(
      Overload{[](const ir::ActPos& p) { return "pos " + region(p.region); },
               [](const ir::ActBto& b) {
                 return ir::visit(Overload{[](const ir::Region& r) { return "kick->" + region(r); },
                                            [](const ir::PlayerList& pl) { return "pass->" + players(pl); }},
                                   b.target) +
                        kick_suffix(b.type);
               },
               [](const ir::ActMark& m) { return "mark " + players(m.players); },
               [](const ir::ActMarkLine& m) {
                 return "markl " + ir::visit(Overload{[](const ir::PlayerList& pl) { return players(pl); },
                                                       [](const ir::Region& r) { return region(r); }},
                                              m.target);
               },
               [](const ir::ActOline& o) { return "oline " + region(o.region); },
               [](const ir::ActClear& c) { return "clear " + region(c.region); },
               [](const ir::ActDribble& d) { return "dribble->" + region(d.region); },
               // shoot, hold, ...: the head alone (the table's row at the variant's index)
               [&](const auto& x) -> std::string requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> {
                 return std::string(kActionHeads[a.value.index()]);
               },
               [](const ir::ActTackle& t) { return "tackle " + players(t.players); },
               [](const ir::ActAttentionTo& t) {
                 return "look " + ir::visit(Overload{[](const ir::Region& r) { return region(r); },
                                                      [](const ir::Object& o) { return object(o); }},
                                             t.target);
               },
               [](const ir::ActMoveToOffsideLine& m) { return "to offside line y=" + decimal(m.y); },
               [](const ir::ActSeq& s) { return join(s.actions, " then ", [](const ir::Action& x) { return action(x); }); }},
      a.value);
}

std::string actions(const ir::ActionList& list) {
  return join(list.items, ", ", [](const ir::Action& a) { return action(a); });
}

std::string directive(const ir::Directive& d) {
  return players(d.players) + ": " + (d.negated ? "not " : "") + actions(d.actions);
}

}  // namespace setplay::shorttext
