// constructs_used / all_constructs: which parts of the IR a playbook exercises.
// Variant alternatives are named by index ("Condition#4"), so that a new
// alternative in ir.hpp shows up here without anyone listing it.
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "ir_generator.hpp"
#include "setplay/ir/visit.hpp"

namespace setplay::testing {

namespace {

using ir::Overload;

template <typename V>
void alternatives(std::set<std::string>& out, std::string_view label) {
  for (std::size_t i = 0; i < std::variant_size_v<V>; ++i) out.insert(fmt::format("{}#{}", label, i));
}

void presence(std::set<std::string>& out, std::string_view field) {
  out.insert(fmt::format("{}=yes", field));
  out.insert(fmt::format("{}=no", field));
}

void enum_values(std::set<std::string>& out, std::string_view label, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out.insert(fmt::format("{}#{}", label, i));
}

class Coverage {
 public:
  std::set<std::string> used;

  template <typename V>
  void alt(std::string_view label, const V& v) {
    used.insert(fmt::format("{}#{}", label, v.index()));
  }
  template <typename T>
  void has(std::string_view field, const std::optional<T>& o) {
    used.insert(fmt::format("{}={}", field, o ? "yes" : "no"));
  }
  template <typename E>
  void value(std::string_view label, E e) {
    used.insert(fmt::format("{}#{}", label, static_cast<std::size_t>(e)));
  }
  void flag(std::string_view field, bool b) { used.insert(fmt::format("{}={}", field, b ? "yes" : "no")); }
  void comments(std::string_view where, const ir::Comments& c) { flag(fmt::format("{}.comments", where), !c.empty()); }

  void param(const ir::ParamRef& p) {
    has("ParamRef.written_type", p.written_type);
    if (p.written_type) value("ParamType", *p.written_type);
  }
  void decimal(const ir::DecimalValue& d) {
    alt("DecimalValue", d.value);
    if (const auto* p = ir::get_if<ir::ParamRef>(&d.value)) param(*p);
  }
  void integer_value(const ir::IntegerValue& v) {
    alt("IntegerValue", v.value);
    if (const auto* p = ir::get_if<ir::ParamRef>(&v.value)) param(*p);
  }
  void player(const ir::PlayerRef& p) {
    alt("PlayerRef", p.value);
    if (const auto* f = std::get_if<ir::FixedPlayer>(&p.value)) value("Team", f->team);
  }
  void players(const ir::PlayerList& l) {
    for (const auto& p : l.items) player(p);
  }
  void point(const ir::Point& p) {
    alt("Point", p.value);
    ir::visit(Overload{[&](const ir::PtFixed& f) { decimal(f.x); decimal(f.y); },
                        [&](const ir::PtBall&) {},
                        [&](const ir::PtPlayer& pl) { player(pl.player); },
                        [&](const ir::PtRel& r) { decimal(r.x); decimal(r.y); point(*r.base); },
                        [&](const ir::PtSum& s) { point(*s.lhs); point(*s.rhs); },
                        [&](const ir::ParamRef& r) { param(r); }},
               p.value);
  }
  void region(const ir::Region& r) {
    alt("Region", r.value);
    ir::visit(Overload{[&](const ir::Point& p) { point(p); },
                        [&](const ir::RegNamed&) {},
                        [&](const ir::Arc& a) {
                          point(a.center);
                          has("Arc.radius_small", a.radius_small);
                          has("Arc.angle_begin", a.angle_begin);
                          has("Arc.angle_span", a.angle_span);
                          for (const auto* d : {&a.radius_small, &a.angle_begin, &a.angle_span}) {
                            if (*d) decimal(**d);
                          }
                          decimal(a.radius_large);
                        },
                        [&](const ir::Triang& t) {
                          for (const auto& p : t.points) point(p);
                        },
                        [&](const ir::Rec& t) {
                          for (const auto& p : t.points) point(p);
                        },
                        [&](const ir::ParamRef& p) { param(p); }},
               r.value);
  }
  void action(const ir::Action& a) {
    alt("Action", a.value);
    comments("Action", a.comments);
    ir::visit(Overload{[&](const ir::ActBto& x) {
                          alt("ActBto.target", x.target);
                          has("ActBto.type", x.type);
                          if (x.type) value("KickType", *x.type);
                          if (const auto* r = std::get_if<ir::Region>(&x.target)) region(*r);
                          if (const auto* l = std::get_if<ir::PlayerList>(&x.target)) players(*l);
                        },
                        [&](const ir::ActMarkLine& x) {
                          alt("ActMarkLine.target", x.target);
                          if (const auto* r = std::get_if<ir::Region>(&x.target)) region(*r);
                          if (const auto* l = std::get_if<ir::PlayerList>(&x.target)) players(*l);
                        },
                        [&](const ir::ActAttentionTo& x) {
                          alt("ActAttentionTo.target", x.target);
                          if (const auto* r = std::get_if<ir::Region>(&x.target)) region(*r);
                          if (const auto* o = std::get_if<ir::Object>(&x.target)) {
                            alt("Object", o->value);
                            if (const auto* p = std::get_if<ir::PlayerRef>(&o->value)) player(*p);
                          }
                        },
                        [&](const ir::ActSeq& x) {
                          for (const auto& s : x.actions) action(s);
                        },
                        [&](const ir::ActMoveToOffsideLine& x) { decimal(x.y); },
                        [&](const auto& x) {
                          if constexpr (requires { x.region; }) region(x.region);
                          if constexpr (requires { x.players; }) players(x.players);
                        }},
               a.value);
  }
  void condition(const ir::Condition& c) {
    alt("Condition", c.value);
    comments("Condition", c.comments);
    ir::visit(Overload{[&](const ir::CondAnd& x) {
                          for (const auto& o : x.operands) condition(o);
                        },
                        [&](const ir::CondOr& x) {
                          for (const auto& o : x.operands) condition(o);
                        },
                        [&](const ir::CondNot& x) { condition(*x.operand); },
                        [&](const ir::CondPlayMode& x) { value("PlayMode", x.mode); },
                        [&](const ir::CondPlayerPos& x) {
                          players(x.players);
                          has("CondPlayerPos.min", x.min);
                          has("CondPlayerPos.max", x.max);
                          if (x.min) integer_value(*x.min);
                          if (x.max) integer_value(*x.max);
                          region(x.region);
                        },
                        [&](const ir::CondCanPassPlayer& x) { players(x.from); players(x.to); },
                        [&](const ir::CondCanPassRegion& x) { players(x.from); region(x.to); },
                        [&](const auto& x) {
                          if constexpr (std::is_base_of_v<ir::Comparison, std::decay_t<decltype(x)>>) {
                            value("CompareOp", x.op);
                          }
                          if constexpr (requires { x.region; }) region(x.region);
                          if constexpr (requires { x.players; }) players(x.players);
                        }},
               c.value);
  }
  void body(std::string_view what, const std::optional<ir::Condition>& c, const std::optional<ir::DirectiveList>& ds) {
    has(fmt::format("{}.condition", what), c);
    has(fmt::format("{}.directives", what), ds);
    if (c) condition(*c);
    if (!ds) return;
    flag("DirectiveList.empty", ds->items.empty());
    for (const auto& d : ds->items) {
      comments("Directive", d.comments);
      flag("Directive.negated", d.negated);
      players(d.players);
      for (const auto& a : d.actions.items) action(a);
    }
  }
  void step(const ir::Step& s) {
    comments("Step", s.comments);
    has("Step.wait_time", s.wait_time);
    has("Step.abort_time", s.abort_time);
    has("Step.condition", s.condition);
    flag("Step.transitions.empty", s.transitions.empty());
    for (const auto& p : s.participants) {
      comments("Participation", p.comments);
      has("Participation.at", p.at);
      player(p.player);
      if (p.at) region(*p.at);
    }
    if (s.condition) condition(*s.condition);
    player(s.lead_player);
    for (const auto& t : s.transitions) {
      alt("Transition", t.value);
      comments("Transition", t.comments);
      ir::visit(Overload{[&](const ir::NextStep& x) { body("NextStep", x.condition, x.directives); },
                          [&](const ir::Finish& x) { body("Finish", x.condition, x.directives); },
                          [&](const ir::Abort& x) { body("Abort", x.condition, x.directives); }},
                 t.value);
    }
  }
  void setplay(const ir::Setplay& sp) {
    comments("Setplay", sp.comments);
    has("Setplay.id", sp.id);
    has("Setplay.invertible", sp.invertible);
    if (sp.invertible) flag("Setplay.invertible.value", *sp.invertible);
    has("Setplay.version", sp.version);
    has("Setplay.comment", sp.comment);
    has("Setplay.abort_condition", sp.abort_condition);
    flag("Setplay.parameters.empty", sp.parameters.empty());
    for (const auto& p : sp.parameters) {
      comments("Parameter", p.comments);
      value("ParamType", p.type);
    }
    players(sp.players);
    if (sp.abort_condition) condition(*sp.abort_condition);
    for (const auto& s : sp.steps) step(s);
  }

};

}  // namespace

std::set<std::string> constructs_used(const ir::Playbook& playbook) {
  Coverage c;
  c.flag("Playbook.setplays.empty", playbook.setplays.empty());
  c.flag("Playbook.trailing_comments", !playbook.trailing_comments.empty());
  for (const auto& sp : playbook.setplays) c.setplay(sp);
  return std::move(c.used);
}

std::set<std::string> all_constructs() {
  std::set<std::string> all;
  alternatives<decltype(ir::DecimalValue::value)>(all, "DecimalValue");
  alternatives<decltype(ir::IntegerValue::value)>(all, "IntegerValue");
  alternatives<decltype(ir::PlayerRef::value)>(all, "PlayerRef");
  alternatives<decltype(ir::Point::value)>(all, "Point");
  alternatives<decltype(ir::Region::value)>(all, "Region");
  alternatives<decltype(ir::Object::value)>(all, "Object");
  alternatives<decltype(ir::Action::value)>(all, "Action");
  alternatives<decltype(ir::ActBto::target)>(all, "ActBto.target");
  alternatives<decltype(ir::ActMarkLine::target)>(all, "ActMarkLine.target");
  alternatives<decltype(ir::ActAttentionTo::target)>(all, "ActAttentionTo.target");
  alternatives<decltype(ir::Condition::value)>(all, "Condition");
  alternatives<decltype(ir::Transition::value)>(all, "Transition");
  enum_values(all, "ParamType", 4);
  enum_values(all, "Team", 3);
  enum_values(all, "KickType", 3);
  enum_values(all, "CompareOp", 6);
  enum_values(all, "PlayMode", ir::kPlayModeCount);
  for (auto f : {"ParamRef.written_type", "Arc.radius_small", "Arc.angle_begin", "Arc.angle_span", "ActBto.type",
                 "CondPlayerPos.min", "CondPlayerPos.max", "NextStep.condition", "NextStep.directives",
                 "Finish.condition", "Finish.directives", "Abort.condition", "Abort.directives",
                 "DirectiveList.empty", "Directive.negated", "Step.wait_time", "Step.abort_time", "Step.condition",
                 "Step.transitions.empty", "Participation.at", "Setplay.id", "Setplay.invertible",
                 "Setplay.invertible.value", "Setplay.version", "Setplay.comment", "Setplay.abort_condition",
                 "Setplay.parameters.empty", "Playbook.setplays.empty", "Playbook.trailing_comments"}) {
    presence(all, f);
  }
  for (auto w : {"Action", "Condition", "Directive", "Transition", "Participation", "Step", "Parameter", "Setplay"}) {
    presence(all, fmt::format("{}.comments", w));
  }
  return all;
}

}  // namespace setplay::testing
