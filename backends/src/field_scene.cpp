#include "field_scene.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "overload.hpp"
#include "setplay/ir/number_format.hpp"
#include "setplay/geometry/regions.hpp"
#include "setplay/semantic/static_geometry.hpp"
#include "short_text.hpp"

namespace setplay::field {

namespace {

using geometry::Vec2;

struct Resolved {
  Resolved() = default;
  Resolved(Vec2 at_, bool estimated_, SourceRange range_ = {}, std::optional<Vec2> moved_from_ = {})
      : at(at_), estimated(estimated_), range(range_), moved_from(moved_from_) {}
  Vec2 at;
  bool estimated = false;
  SourceRange range;               // what put it there, for the clipping warning
  std::optional<Vec2> moved_from;  // set when the transition into this step moved it
};

struct ResolvedShape {
  geometry::Shape shape;
  bool estimated = false;
};

// Positions known when a point is evaluated.
struct Env {
  std::map<std::string, Resolved> players;
  std::optional<Vec2> ball;
};

// The estimated positions as the shared evaluator's environment.
GeometryEnvironment environment(const Env& env) {
  return {env.ball, [&env](const ir::PlayerRef& p) -> std::optional<Vec2> {
            auto it = env.players.find(shorttext::player(p));
            if (it == env.players.end()) return std::nullopt;
            return it->second.at;
          }};
}

// Why a region cannot be drawn, for the note under the field.
std::string unresolved_reason(const ir::Region& r) {
  if (const auto* n = std::get_if<ir::RegNamed>(&r.value)) {
    if (!geometry::is_named_region(n->name)) return "not a canonical region name";
  }
  if (std::holds_alternative<ir::ParamRef>(r.value)) return "a parameter";
  return "dynamic or parametric, not known here";
}

std::optional<ResolvedShape> resolve(const ir::Region& r, const Env& env, const geometry::LeagueProfile& league) {
  auto v = evaluate_shape(r, environment(env), league);
  if (!v) return std::nullopt;
  return ResolvedShape{std::move(v->shape), v->estimated};
}

std::string transition_label(const ir::Transition& t) {
  return ir::visit(Overload{[](const ir::NextStep& n) { return "to " + std::to_string(n.step.value); },
                             [](const ir::Finish&) { return std::string("finish"); },
                             [](const ir::Abort&) { return std::string("abort"); }},
                    t.value);
}

const std::optional<ir::DirectiveList>& directives_of(const ir::Transition& t) {
  return ir::visit([](const auto& x) -> const std::optional<ir::DirectiveList>& { return x.directives; }, t.value);
}

const std::optional<ir::Condition>& condition_of(const ir::Transition& t) {
  return ir::visit([](const auto& x) -> const std::optional<ir::Condition>& { return x.condition; }, t.value);
}

class SceneBuilder {
 public:
  SceneBuilder(const ir::Step& step, const Env& previous, const geometry::LeagueProfile& league)
      : previous_(previous), league_(league) {
    scene_.step = &step;
    // With no step before (step 0), the step's own `bpos` says where the ball is.
    if (!previous_.ball && step.condition) previous_.ball = ball_from(*step.condition);
    current_.ball = previous_.ball;
    scene_.ball = previous_.ball;
  }

  Scene run() {
    const ir::Step& step = *scene_.step;
    place_participants(step);
    trace_players();
    if (step.condition) condition(*step.condition);
    for (const ir::Transition& t : step.transitions) {
      if (const auto& c = condition_of(t)) condition(*c);
      if (const auto& d = directives_of(t)) {
        for (const ir::Directive& directive : d->items) this->directive(directive, transition_label(t));
      }
    }
    clip();
    return std::move(scene_);
  }

  // Where the players stand in this step: the next step's "previous".
  const Env& positions() const { return current_; }

 private:
  // The first `(bpos ...)` among the conjuncts of `c` with a known region.
  std::optional<Vec2> ball_from(const ir::Condition& c) const {
    if (const auto* b = std::get_if<ir::CondBallPos>(&c.value)) {
      if (auto shape = resolve(b->region, Env{}, league_)) return geometry::centre(shape->shape);
    }
    if (const auto* a = std::get_if<ir::CondAnd>(&c.value)) {
      for (const ir::Condition& o : a->operands) {
        if (auto v = ball_from(o)) return v;
      }
    }
    return std::nullopt;
  }

  void note(std::string text) {
    if (noted_.insert(text).second) scene_.notes.push_back(std::move(text));
  }

  void place_participants(const ir::Step& step) {
    // A participant without `(at ...)` stays where the previous step put it.
    current_.players = previous_.players;
    for (auto& [name, p] : current_.players) p.estimated = true;
    std::vector<std::string> here;
    for (const ir::Participation& p : step.participants) {
      std::string name = shorttext::player(p.player);
      here.push_back(name);
      if (!p.at) {
        if (!current_.players.count(name)) note(name + ": takes part, position not given");
        continue;
      }
      // `(at R REGION)` points are evaluated with the previous step's positions.
      auto shape = resolve(*p.at, previous_, league_);
      if (!shape) {
        current_.players.erase(name);
        note(name + " at " + shorttext::region(*p.at) + ": " + unresolved_reason(*p.at) + ", not drawn");
        continue;
      }
      if (!std::holds_alternative<Vec2>(shape->shape)) {
        add_region(shape->shape, shorttext::region(*p.at), RegionUse::position, shape->estimated, p.at->range);
      }
      current_.players[name] = Resolved{geometry::centre(shape->shape), shape->estimated, p.at->range};
    }
    const std::string lead = shorttext::player(step.lead_player);
    std::unordered_set<std::string> drawn;  // a set, not a scan: many participants stay linear
    for (const std::string& name : here) {
      auto it = current_.players.find(name);
      if (it == current_.players.end()) continue;
      if (!drawn.insert(name).second) continue;
      scene_.players.push_back({name, it->second.at, it->second.estimated, name == lead});
    }
    if (std::find(here.begin(), here.end(), lead) == here.end()) note("lead " + lead + " is not a participant");
  }

  // Where each drawn player came from, and what placed it.
  void trace_players() {
    for (PlacedPlayer& p : scene_.players) {
      const Resolved& now = current_.players.at(p.name);
      p.range = now.range;
      auto before = previous_.players.find(p.name);
      if (now.moved_from) {
        p.came_from = now.moved_from;
      } else if (before != previous_.players.end() && geometry::distance(before->second.at, now.at) > 1e-6) {
        p.came_from = before->second.at;
      }
    }
  }

  // Leaves out what lies beyond the field and its outside margin: drawn, it
  // would fall outside the picture or stretch it.
  void clip() {
    const auto surface = geometry::surface_rect(league_);
    auto off = [&](Vec2 v) { return geometry::outside_field(league_, v); };
    auto xy = [](Vec2 v) { return "(" + ir::format_number(v.x) + ", " + ir::format_number(v.y) + ")"; };
    std::erase_if(scene_.players, [&](const PlacedPlayer& p) {
      if (!off(p.at)) return false;
      scene_.clipped.push_back({"`" + p.name + "` at " + xy(p.at), p.range});
      return true;
    });
    std::erase_if(scene_.regions, [&](const DrawnRegion& r) {
      if (geometry::intersects(r.shape, surface)) return false;
      scene_.clipped.push_back({"region `" + r.label + "`", r.range});
      return true;
    });
    std::erase_if(scene_.arrows, [&](const Arrow& a) {
      if (!off(a.from) && !off(a.to)) return false;
      scene_.clipped.push_back({"the arrow from " + xy(a.from) + " to " + xy(a.to), a.range});
      return true;
    });
    std::erase_if(scene_.opponents, [&](const PlacedOpponent& o) {
      if (!off(o.at)) return false;
      scene_.clipped.push_back({"opponent `" + o.name + "` at " + xy(o.at), o.range});
      return true;
    });
    if (scene_.ball && off(*scene_.ball)) scene_.ball.reset();
  }

  void add_region(const geometry::Shape& shape, std::string label, RegionUse use, bool estimated, SourceRange range) {
    if (!region_labels_.insert(label).second) return;
    scene_.regions.push_back({shape, std::move(label), use, estimated, range});
  }

  std::optional<ResolvedShape> region(const ir::Region& r, RegionUse use) {
    auto shape = resolve(r, current_, league_);
    if (!shape) {
      note("region " + shorttext::region(r) + ": " + unresolved_reason(r) + ", not drawn");
      return std::nullopt;
    }
    if (!std::holds_alternative<Vec2>(shape->shape)) {
      add_region(shape->shape, shorttext::region(r), use, shape->estimated, r.range);
    }
    return shape;
  }

  void condition(const ir::Condition& c) {
    ir::visit(Overload{[&](const ir::CondAnd& a) { for (const auto& o : a.operands) condition(o); },
                        [&](const ir::CondOr& o) { for (const auto& x : o.operands) condition(x); },
                        [&](const ir::CondNot& n) {
                          ++negations_;
                          condition(*n.operand);
                          --negations_;
                        },
                        [&](const ir::CondBallPos& b) { region(b.region, RegionUse::condition); },
                        [&](const ir::CondPlayerPos& p) {
                          auto shape = region(p.region, RegionUse::condition);
                          opponents_in(p, shape ? std::optional<Vec2>(geometry::centre(shape->shape)) : std::nullopt);
                        },
                        [&](const ir::CondBallOwner& b) {
                          for (const ir::PlayerRef& who : b.players.items) {
                            if (is_opponent(who)) list_opponent(shorttext::player(who) + ": owns the ball");
                          }
                        },
                        [&](const ir::CondCanPassRegion& p) { region(p.to, RegionUse::condition); },
                        [](const auto&) {}},
               c.value);
  }

  static bool is_opponent(const ir::PlayerRef& p) {
    const auto* f = std::get_if<ir::FixedPlayer>(&p.value);
    return f && f->team == ir::Team::opp;
  }

  void list_opponent(std::string text) {
    if (opponents_seen_.insert(text).second) scene_.opponents_listed.push_back(std::move(text));
  }

  // The opponents a `ppos` needs in its region: `:min` of them, spread
  // around the region's centre; with no `:min` (at most so many there) or no
  // known place, they are listed.
  void opponents_in(const ir::CondPlayerPos& p, std::optional<Vec2> centre) {
    std::int64_t min = 0;
    if (p.min) {
      if (const auto* n = std::get_if<ir::Integer>(&p.min->value)) min = n->value;
    }
    std::int64_t max = -1;
    if (p.max) {
      if (const auto* n = std::get_if<ir::Integer>(&p.max->value)) max = n->value;
    }
    const std::string where = shorttext::region(p.region);
    for (const ir::PlayerRef& who : p.players.items) {
      if (!is_opponent(who)) continue;
      const std::string name = shorttext::player(who);
      // Under a `not` the condition says where they are not: listed too.
      if (min < 1 || !centre || negations_ % 2 == 1) {
        list_opponent(std::string(negations_ % 2 == 1 ? "not " : "") + name + ": " +
                      (max >= 0 ? fmt::format("{}..{}", min, max) : fmt::format("{} or more", min)) + " in " + where);
        continue;
      }
      // A fixed opponent is one player; `any opp` stands for `:min` of them.
      const std::int64_t count = std::get<ir::FixedPlayer>(who.value).number == 0 ? std::min<std::int64_t>(min, 5) : 1;
      for (std::int64_t k = 0; k < count; ++k) {
        const double angle = 2 * 3.14159265358979 * static_cast<double>(k) / static_cast<double>(count);
        const double spread = count > 1 ? 0.012 * league_.field_length : 0;
        scene_.opponents.push_back({name, *centre + Vec2{spread * std::cos(angle), spread * std::sin(angle)}, p.region.range});
      }
    }
  }

  std::optional<Resolved> where(const ir::PlayerRef& p) const {
    auto it = current_.players.find(shorttext::player(p));
    if (it == current_.players.end()) return std::nullopt;
    return it->second;
  }

  void arrow(const std::optional<Resolved>& from, const std::optional<Resolved>& to, bool to_estimated, ArrowKind kind,
             const std::string& label, const std::string& what, SourceRange range) {
    if (!from || !to) {
      note(what + ": " + (from ? "target" : "player") + " position not known, no arrow");
      return;
    }
    scene_.arrows.push_back({from->at, to->at, kind, label, from->estimated || to->estimated || to_estimated, range});
  }

  void action(const ir::Action& a, const ir::PlayerRef& who, const std::string& label) {
    const std::string what = shorttext::player(who) + ": " + shorttext::action(a);
    auto from = where(who);
    auto to_region = [&](const ir::Region& r, ArrowKind kind) {
      auto shape = region(r, RegionUse::action);
      if (!shape) return;
      arrow(from, Resolved{geometry::centre(shape->shape), shape->estimated}, false, kind, label, what, a.range);
    };
    ir::visit(Overload{[&](const ir::ActPos& p) { to_region(p.region, ArrowKind::move); },
                        [&](const ir::ActDribble& d) { to_region(d.region, ArrowKind::dribble); },
                        [&](const ir::ActBto& b) {
                          if (const auto* r = std::get_if<ir::Region>(&b.target)) return to_region(*r, ArrowKind::kick);
                          for (const ir::PlayerRef& to : std::get<ir::PlayerList>(b.target).items) {
                            arrow(from, where(to), false, ArrowKind::pass, label, what, a.range);
                          }
                        },
                        [&](const ir::ActShoot&) {
                          arrow(from, Resolved{geometry::their_goal(league_), false}, false, ArrowKind::shoot, label, what,
                                a.range);
                        },
                        [&](const ir::ActClear& c) { region(c.region, RegionUse::action); },
                        [&](const ir::ActOline& o) { region(o.region, RegionUse::action); },
                        [&](const ir::ActMark& m) {
                          for (const ir::PlayerRef& o : m.players.items) {
                            if (is_opponent(o)) list_opponent(shorttext::player(o) + ": marked by " + shorttext::player(who));
                          }
                        },
                        [&](const ir::ActTackle& t) {
                          for (const ir::PlayerRef& o : t.players.items) {
                            if (is_opponent(o)) list_opponent(shorttext::player(o) + ": tackled by " + shorttext::player(who));
                          }
                        },
                        [&](const ir::ActMarkLine& m) {
                          if (const auto* r = std::get_if<ir::Region>(&m.target)) region(*r, RegionUse::action);
                        },
                        [&](const ir::ActAttentionTo& t) {
                          if (const auto* r = std::get_if<ir::Region>(&t.target)) region(*r, RegionUse::action);
                        },
                        [&](const ir::ActSeq& s) {
                          for (const ir::Action& x : s.actions) action(x, who, label);
                        },
                        [](const auto&) {}},
               a.value);
  }

  void directive(const ir::Directive& d, const std::string& label) {
    if (d.negated) return;  // a `dont` has nowhere to point
    for (const ir::PlayerRef& who : d.players.items) {
      for (const ir::Action& a : d.actions.items) action(a, who, label);
    }
  }

  Env previous_;
  std::set<std::string> opponents_seen_;  // what opponents_listed holds
  int negations_ = 0;                     // `not`s around the condition being read
  const geometry::LeagueProfile& league_;
  Env current_;
  Scene scene_;
  // What the scene already has, so that many participants stay linear.
  std::unordered_set<std::string> noted_, region_labels_;
};

// Where the transition `t` out of a step leaves the ball: at the receiver of
// a pass, the target of a kick or dribble; otherwise where it was.
std::optional<Vec2> ball_after(const ir::Transition& t, const Env& at, const geometry::LeagueProfile& league) {
  std::optional<Vec2> ball = at.ball;
  const auto& d = directives_of(t);
  if (!d) return ball;
  auto visit = [&](auto& self, const ir::Action& a) -> void {
    ir::visit(Overload{[&](const ir::ActBto& b) {
                          if (const auto* r = std::get_if<ir::Region>(&b.target)) {
                            if (auto s = resolve(*r, at, league)) ball = geometry::centre(s->shape);
                          } else if (const auto& pl = std::get<ir::PlayerList>(b.target); !pl.items.empty()) {
                            auto it = at.players.find(shorttext::player(pl.items.front()));
                            if (it != at.players.end()) ball = it->second.at;
                          }
                        },
                        [&](const ir::ActDribble& dr) {
                          if (auto s = resolve(dr.region, at, league)) ball = geometry::centre(s->shape);
                        },
                        [&](const ir::ActSeq& s) { for (const ir::Action& x : s.actions) self(self, x); },
                        [](const auto&) {}},
               a.value);
  };
  for (const ir::Directive& directive : d->items) {
    if (directive.negated) continue;
    for (const ir::Action& a : directive.actions.items) visit(visit, a);
  }
  return ball;
}

// Moves the players the transition `t` sends somewhere, in `next` (the
// positions the next step starts from; `at` is where they stood): the target
// of a `pos` or a dribble, and, after a kick to a region, the interceptor
// goes where the ball went. Targets are evaluated with the positions `at`.
void carry_moves(const ir::Transition& t, const Env& at, Env& next, const geometry::LeagueProfile& league) {
  for (auto& [name, p] : next.players) p.moved_from.reset();
  const auto& d = directives_of(t);
  if (!d) return;
  bool kicked_to_region = false;
  auto kicks = [&](auto& self, const ir::Action& a) -> void {
    if (const auto* b = std::get_if<ir::ActBto>(&a.value); b && std::holds_alternative<ir::Region>(b->target)) {
      kicked_to_region = true;
    } else if (const auto* s = std::get_if<ir::ActSeq>(&a.value)) {
      for (const ir::Action& x : s->actions) self(self, x);
    }
  };
  for (const ir::Directive& directive : d->items) {
    for (const ir::Action& a : directive.actions.items) kicks(kicks, a);
  }
  auto move = [&](const std::string& who, Vec2 to, SourceRange range) {
    auto it = next.players.find(who);
    std::optional<Vec2> from;
    if (it != next.players.end()) from = it->second.moved_from ? it->second.moved_from : it->second.at;
    next.players[who] = Resolved{to, true, range, from};
  };
  auto visit = [&](auto& self, const std::string& who, const ir::Action& a) -> void {
    auto to_region = [&](const ir::Region& r) {
      if (auto s = resolve(r, at, league)) move(who, geometry::centre(s->shape), r.range);
    };
    ir::visit(Overload{[&](const ir::ActPos& p) { to_region(p.region); },
                        [&](const ir::ActDribble& dr) { to_region(dr.region); },
                        [&](const ir::ActIntercept&) {
                          if (kicked_to_region && next.ball) move(who, *next.ball, a.range);
                        },
                        [&](const ir::ActReceiveBall&) {
                          if (kicked_to_region && next.ball) move(who, *next.ball, a.range);
                        },
                        [&](const ir::ActSeq& s) { for (const ir::Action& x : s.actions) self(self, who, x); },
                        [](const auto&) {}},
               a.value);
  };
  for (const ir::Directive& directive : d->items) {
    if (directive.negated) continue;
    for (const ir::PlayerRef& who : directive.players.items) {
      for (const ir::Action& a : directive.actions.items) visit(visit, shorttext::player(who), a);
    }
  }
}

}  // namespace

std::vector<Scene> build_scenes(const ir::Setplay& sp, const geometry::LeagueProfile& league) {
  const std::size_t n = sp.steps.size();
  // Step id -> index of the first step with it, built once: a scan per
  // nextStep made render quadratic in the steps.
  std::unordered_map<std::int64_t, std::size_t> index_by_id;
  index_by_id.reserve(n);
  for (std::size_t i = 0; i < n; ++i) index_by_id.try_emplace(sp.steps[i].id.value, i);
  auto index_of = [&](std::int64_t id) -> std::optional<std::size_t> {
    if (auto it = index_by_id.find(id); it != index_by_id.end()) return it->second;
    return std::nullopt;
  };
  std::vector<std::optional<Scene>> scenes(n);
  std::vector<Env> entry(n);  // positions a step starts from
  std::vector<std::optional<std::int64_t>> previous(n);
  std::vector<bool> queued(n);
  std::deque<std::size_t> queue;
  // Breadth first from step 0, then the steps it never reaches, so that each
  // step is built after the predecessor it takes its positions from.
  auto visit_from = [&](std::size_t root) {
    queued[root] = true;
    queue.push_back(root);
    while (!queue.empty()) {
      std::size_t i = queue.front();
      queue.pop_front();
      SceneBuilder builder(sp.steps[i], entry[i], league);
      scenes[i] = builder.run();
      scenes[i]->previous = previous[i];
      const Env& here = builder.positions();
      for (const ir::Transition& t : sp.steps[i].transitions) {
        const auto* next = std::get_if<ir::NextStep>(&t.value);
        if (!next) continue;
        auto j = index_of(next->step.value);
        if (!j || queued[*j]) continue;
        queued[*j] = true;
        entry[*j].players = here.players;
        entry[*j].ball = ball_after(t, here, league);
        carry_moves(t, here, entry[*j], league);
        previous[*j] = sp.steps[i].id.value;
        queue.push_back(*j);
      }
    }
  };
  if (auto start = index_of(0)) visit_from(*start);
  for (std::size_t i = 0; i < n; ++i) {
    if (!queued[i]) visit_from(i);
  }
  std::vector<Scene> out;
  out.reserve(n);
  for (auto& s : scenes) out.push_back(std::move(*s));
  return out;
}

}  // namespace setplay::field
