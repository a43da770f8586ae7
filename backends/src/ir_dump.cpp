#include "setplay/backends/ir_dump.hpp"

#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "setplay/ir/number_format.hpp"
#include "setplay/ir/visit.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay {

namespace {

using ir::Overload;

// The forms without arguments are named after their rows, which stand in
// variant order (ir/src/syntax.cpp): `receiveBall` dumps as ReceiveBall.
constexpr auto kActionHeads = syntax::own_heads<syntax::Kind::action>();
constexpr auto kConditionHeads = syntax::own_heads<syntax::Kind::condition>();
std::string capitalised(std::string_view head) {
  std::string out(head);
  if (!out.empty() && out[0] >= 'a' && out[0] <= 'z') out[0] = static_cast<char>(out[0] - 'a' + 'A');
  return out;
}

class Dumper {
 public:
  Dumper(const ir::Playbook& book, const SourceManager& sources) : book_(book), sources_(sources) {}

  std::string run() {
    line("Playbook {}", book_.file < sources_.size() ? sources_.file(book_.file).path() : "");
    Indent in(*this);
    for (const auto& sp : book_.setplays) setplay(sp);
    comments(book_.trailing_comments);
    return std::move(out_);
  }

 private:
  struct Indent {
    explicit Indent(Dumper& d) : d_(d) { d_.depth_ += 2; }
    ~Indent() { d_.depth_ -= 2; }
    Indent(const Indent&) = delete;
    Indent& operator=(const Indent&) = delete;
    Dumper& d_;
  };

  template <typename... Args>
  void line(fmt::format_string<Args...> format, Args&&... args) {
    out_.append(depth_, ' ');
    out_ += fmt::format(format, std::forward<Args>(args)...);
    out_ += '\n';
  }

  std::string pos(SourceRange r) const {
    if (book_.file >= sources_.size()) return fmt::format("@{}", r.begin);
    auto lc = sources_.file(book_.file).line_column(r.begin);
    return fmt::format("@{}:{}", lc.line, lc.column);
  }

  void comments(const ir::Comments& cs) {
    for (const auto& c : cs) line("Comment \"{}\"", c);
  }

  static std::string param(const ir::ParamRef& p) {
    return fmt::format("param {}{}", p.name, p.written_type ? fmt::format(" ({})", ir::name(*p.written_type)) : "");
  }
  static std::string decimal(const ir::DecimalValue& d) {
    return ir::visit(Overload{[](const ir::Number& n) { return ir::format_number(n.value); },
                               [](const ir::ParamRef& p) { return param(p); }},
                      d.value);
  }
  static std::string integer_value(const ir::IntegerValue& v) {
    return ir::visit(Overload{[](const ir::Integer& n) { return std::to_string(n.value); },
                               [](const ir::ParamRef& p) { return param(p); }},
                      v.value);
  }

  void player(const ir::PlayerRef& p) {
    ir::visit(Overload{[&](const ir::RoleRef& r) { line("Role {}{} {}", r.name, r.bare ? " (bare)" : "", pos(p.range)); },
                        [&](const ir::FixedPlayer& f) {
                          line("Player {} {}{} {}", ir::name(f.team), f.number, f.bare ? " (bare)" : "", pos(p.range));
                        }},
               p.value);
  }
  void players(std::string_view label, const ir::PlayerList& list) {
    line("{}{}", label, list.bare_single ? " (no list)" : "");
    Indent in(*this);
    for (const auto& p : list.items) player(p);
  }

  void point(const ir::Point& p) {
    ir::visit(Overload{[&](const ir::PtFixed& f) { line("Pt x={} y={} {}", decimal(f.x), decimal(f.y), pos(p.range)); },
                        [&](const ir::PtBall&) { line("PtBall {}", pos(p.range)); },
                        [&](const ir::PtPlayer& pl) {
                          line("PtPlayer {}", pos(p.range));
                          Indent in(*this);
                          player(pl.player);
                        },
                        [&](const ir::PtRel& r) {
                          line("PtRel x={} y={} {}", decimal(r.x), decimal(r.y), pos(p.range));
                          Indent in(*this);
                          point(*r.base);
                        },
                        [&](const ir::PtSum& s) {
                          line("PtSum {}", pos(p.range));
                          Indent in(*this);
                          point(*s.lhs);
                          point(*s.rhs);
                        },
                        [&](const ir::ParamRef& r) { line("Pt {} {}", param(r), pos(p.range)); }},
               p.value);
  }

  void region(const ir::Region& r) {
    ir::visit(Overload{[&](const ir::Point& p) { point(p); },
                        [&](const ir::RegNamed& n) { line("RegNamed {} {}", n.name, pos(r.range)); },
                        [&](const ir::Arc& a) {
                          line("Arc radius_small={} radius_large={} angle_begin={} angle_span={} {}",
                               a.radius_small ? decimal(*a.radius_small) : "-", decimal(a.radius_large),
                               a.angle_begin ? decimal(*a.angle_begin) : "-", a.angle_span ? decimal(*a.angle_span) : "-",
                               pos(r.range));
                          Indent in(*this);
                          point(a.center);
                        },
                        [&](const ir::Triang& t) {
                          line("Triang {}", pos(r.range));
                          Indent in(*this);
                          for (const auto& p : t.points) point(p);
                        },
                        [&](const ir::Rec& t) {
                          line("Rec {}", pos(r.range));
                          Indent in(*this);
                          for (const auto& p : t.points) point(p);
                        },
                        [&](const ir::ParamRef& p) { line("Region {} {}", param(p), pos(r.range)); }},
               r.value);
  }

  void players_or_region(const std::variant<ir::Region, ir::PlayerList>& v) {
    if (const auto* r = std::get_if<ir::Region>(&v)) {
      region(*r);
    } else {
      players("Players", std::get<ir::PlayerList>(v));
    }
  }

  void action(const ir::Action& a) {
    comments(a.comments);
    std::string at = pos(a.range);
    ir::visit(Overload{[&](const ir::ActPos& x) { line("Pos {}", at); Indent in(*this); region(x.region); },
                        [&](const ir::ActBto& x) {
                          line("Bto{} {}", x.type ? fmt::format(" type={}", ir::name(*x.type)) : "", at);
                          Indent in(*this);
                          ir::visit(Overload{[&](const ir::Region& r) { region(r); },
                                              [&](const ir::PlayerList& l) { players("Players", l); }},
                                     x.target);
                        },
                        [&](const ir::ActMark& x) { line("Mark {}", at); Indent in(*this); players("Players", x.players); },
                        [&](const ir::ActMarkLine& x) {
                          line("MarkLine {}", at);
                          Indent in(*this);
                          ir::visit(Overload{[&](const ir::Region& r) { region(r); },
                                              [&](const ir::PlayerList& l) { players("Players", l); }},
                                     x.target);
                        },
                        [&](const ir::ActOline& x) { line("Oline {}", at); Indent in(*this); region(x.region); },
                        [&](const ir::ActClear& x) { line("Clear {}", at); Indent in(*this); region(x.region); },
                        [&](const ir::ActDribble& x) { line("Dribble {}", at); Indent in(*this); region(x.region); },
                        // Shoot, Hold, ..., ReceiveBall: the table's head, capitalised
                        [&](const auto& x) requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> {
                          line("{} {}", capitalised(kActionHeads[a.value.index()]), at);
                        },
                        [&](const ir::ActTackle& x) { line("Tackle {}", at); Indent in(*this); players("Players", x.players); },
                        [&](const ir::ActAttentionTo& x) {
                          line("AttentionTo {}", at);
                          Indent in(*this);
                          ir::visit(Overload{[&](const ir::Region& r) { region(r); },
                                              [&](const ir::Object& o) {
                                                ir::visit(Overload{[&](const ir::ObjBall&) { line("Ball"); },
                                                                    [&](const ir::ObjOppGoal&) { line("OppGoal"); },
                                                                    [&](const ir::ObjOwnGoal&) { line("OwnGoal"); },
                                                                    [&](const ir::PlayerRef& p) { player(p); }},
                                                           o.value);
                                              }},
                                     x.target);
                        },
                        [&](const ir::ActMoveToOffsideLine& x) { line("MoveToOffSideLine y={} {}", decimal(x.y), at); },
                        [&](const ir::ActSeq& x) {
                          line("Seq {}", at);
                          Indent in(*this);
                          for (const auto& s : x.actions) action(s);
                        }},
               a.value);
  }

  void comparison(std::string_view what, const ir::Comparison& c, const std::string& at) {
    line("{} {} {} {}", what, ir::name(c.op), c.value.value, at);
  }

  void condition(const ir::Condition& c) {
    comments(c.comments);
    std::string at = pos(c.range);
    auto operands = [&](std::string_view what, const std::vector<ir::Condition>& cs) {
      line("{} {}", what, at);
      Indent in(*this);
      for (const auto& x : cs) condition(x);
    };
    ir::visit(Overload{// True, False
                        [&](const auto& x) requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> {
                          line("{} {}", capitalised(kConditionHeads[c.value.index()]), at);
                        },
                        [&](const ir::CondAnd& x) { operands("And", x.operands); },
                        [&](const ir::CondOr& x) { operands("Or", x.operands); },
                        [&](const ir::CondNot& x) {
                          line("Not {}", at);
                          Indent in(*this);
                          condition(*x.operand);
                        },
                        [&](const ir::CondPlayMode& x) { line("PlayMode {} {}", ir::name(x.mode), at); },
                        [&](const ir::CondBallPos& x) { line("BallPos {}", at); Indent in(*this); region(x.region); },
                        [&](const ir::CondPlayerPos& x) {
                          line("PlayerPos min={} max={} {}", x.min ? integer_value(*x.min) : "-",
                               x.max ? integer_value(*x.max) : "-", at);
                          Indent in(*this);
                          players("Players", x.players);
                          region(x.region);
                        },
                        [&](const ir::CondBallOwner& x) { line("BallOwner {}", at); Indent in(*this); players("Players", x.players); },
                        [&](const ir::CondCanShoot& x) { line("CanShoot {}", at); Indent in(*this); players("Players", x.players); },
                        [&](const ir::CondCanPassPlayer& x) {
                          line("CanPassPl {}", at);
                          Indent in(*this);
                          players("From", x.from);
                          players("To", x.to);
                        },
                        [&](const ir::CondCanPassRegion& x) {
                          line("CanPassReg {}", at);
                          Indent in(*this);
                          players("From", x.from);
                          region(x.to);
                        },
                        [&](const ir::CondNearOffsideLine& x) {
                          line("NearOffsideLine {}", at);
                          Indent in(*this);
                          players("Players", x.players);
                        },
                        [&](const ir::CondTime& x) { comparison("Time", x, at); },
                        [&](const ir::CondOurGoals& x) { comparison("OurGoals", x, at); },
                        [&](const ir::CondOppGoals& x) { comparison("OppGoals", x, at); },
                        [&](const ir::CondGoalDiff& x) { comparison("GoalDiff", x, at); }},
               c.value);
  }

  void directives(const std::optional<ir::DirectiveList>& list) {
    if (!list) return;
    line("Directives{}", list->bare_single ? " (no list)" : "");
    Indent in(*this);
    for (const auto& d : list->items) {
      comments(d.comments);
      line("{} {}", d.negated ? "Dont" : "Do", pos(d.range));
      Indent in2(*this);
      players("Players", d.players);
      line("Actions{}", d.actions.bare_single ? " (no list)" : "");
      Indent in3(*this);
      for (const auto& a : d.actions.items) action(a);
    }
  }

  void transition(const ir::Transition& t) {
    comments(t.comments);
    auto body = [&](const std::optional<ir::Condition>& c, const std::optional<ir::DirectiveList>& d) {
      Indent in(*this);
      if (c) condition(*c);
      directives(d);
    };
    ir::visit(Overload{[&](const ir::NextStep& n) {
                          line("NextStep {} {}", n.step.value, pos(t.range));
                          body(n.condition, n.directives);
                        },
                        [&](const ir::Finish& f) {
                          line("Finish {}", pos(t.range));
                          body(f.condition, f.directives);
                        },
                        [&](const ir::Abort& a) {
                          line("Abort {}", pos(t.range));
                          body(a.condition, a.directives);
                        }},
               t.value);
  }

  void step(const ir::Step& s) {
    comments(s.comments);
    line("Step {} waitTime={} abortTime={}{} {}", s.id.value, s.wait_time ? ir::format_number(s.wait_time->value) : "-",
         s.abort_time ? ir::format_number(s.abort_time->value) : "-", s.has_errors ? " (has errors)" : "", pos(s.range));
    Indent in(*this);
    line("Participants");
    {
      Indent in2(*this);
      for (const auto& p : s.participants) {
        comments(p.comments);
        line("Participation {}", pos(p.range));
        Indent in3(*this);
        player(p.player);
        if (p.at) region(*p.at);
      }
    }
    if (s.condition) {
      line("Condition");
      Indent in2(*this);
      condition(*s.condition);
    }
    line("LeadPlayer");
    {
      Indent in2(*this);
      player(s.lead_player);
    }
    line("Transitions");
    Indent in2(*this);
    for (const auto& t : s.transitions) transition(t);
  }

  void setplay(const ir::Setplay& sp) {
    comments(sp.comments);
    line("Setplay {} id={} invertible={}{} {}", sp.name, sp.id ? std::to_string(sp.id->value) : "-",
         sp.invertible ? (*sp.invertible ? "true" : "false") : "-", sp.has_errors ? " (has errors)" : "",
         pos(sp.range));
    Indent in(*this);
    if (sp.version) line("Version {}", *sp.version);
    if (sp.comment) line("FreeText \"{}\"", sp.comment->text);
    for (const auto& p : sp.parameters) {
      comments(p.comments);
      line("Parameter {} {} {}", ir::name(p.type), p.name, pos(p.range));
    }
    players("Players", sp.players);
    if (sp.abort_condition) {
      line("AbortCond");
      Indent in2(*this);
      condition(*sp.abort_condition);
    }
    for (const auto& s : sp.steps) step(s);
  }

  const ir::Playbook& book_;
  const SourceManager& sources_;
  std::string out_;
  std::size_t depth_ = 0;
};

}  // namespace

std::string dump_ir(const ir::Playbook& playbook, const SourceManager& sources) {
  return Dumper(playbook, sources).run();
}

}  // namespace setplay
