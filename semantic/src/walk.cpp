#include "walk.hpp"

#include <type_traits>

#include <algorithm>

namespace setplay::sema {

void Walker::players(const ir::PlayerList& list, PlayerUse use) {
  for (const auto& p : list.items) on_player(p, use);
}

void Walker::decimal(const ir::DecimalValue& value) {
  if (const auto* ref = ir::get_if<ir::ParamRef>(&value.value)) on_param(*ref, ir::ParamType::decimal);
}

void Walker::integer(const ir::IntegerValue& value) {
  if (const auto* ref = ir::get_if<ir::ParamRef>(&value.value)) on_param(*ref, ir::ParamType::integer);
}

void Walker::point(const ir::Point& p) {
  on_point(p);
  ir::visit(Overload{[&](const ir::PtFixed& f) {
                        decimal(f.x);
                        decimal(f.y);
                      },
                      [](const ir::PtBall&) {},
                      [&](const ir::PtPlayer& pl) { on_player(pl.player, PlayerUse::argument); },
                      [&](const ir::PtRel& r) {
                        decimal(r.x);
                        decimal(r.y);
                        point(*r.base);
                      },
                      [&](const ir::PtSum& s) {
                        point(*s.lhs);
                        point(*s.rhs);
                      },
                      [&](const ir::ParamRef& ref) { on_param(ref, ir::ParamType::point); }},
             p.value);
}

void Walker::region(const ir::Region& r) {
  on_region(r);
  ir::visit(Overload{[&](const ir::Point& p) { point(p); }, [](const ir::RegNamed&) {},
                      [&](const ir::Arc& a) {
                        point(a.center);
                        if (a.radius_small) decimal(*a.radius_small);
                        decimal(a.radius_large);
                        if (a.angle_begin) decimal(*a.angle_begin);
                        if (a.angle_span) decimal(*a.angle_span);
                      },
                      [&](const ir::Triang& t) {
                        for (const auto& p : t.points) point(p);
                      },
                      [&](const ir::Rec& t) {
                        for (const auto& p : t.points) point(p);
                      },
                      [&](const ir::ParamRef& ref) { on_param(ref, ir::ParamType::region); }},
             r.value);
}

void Walker::condition(const ir::Condition& c) {
  on_condition(c);
  auto who = [&](const ir::PlayerList& l) { players(l, PlayerUse::condition); };
  ir::visit(Overload{[](const auto& x) requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> {},  // true, false
                      [&](const ir::CondAnd& x) {
                        for (const auto& o : x.operands) condition(o);
                      },
                      [&](const ir::CondOr& x) {
                        for (const auto& o : x.operands) condition(o);
                      },
                      [&](const ir::CondNot& x) { condition(*x.operand); }, [](const ir::CondPlayMode&) {},
                      [&](const ir::CondBallPos& x) { region(x.region); },
                      [&](const ir::CondPlayerPos& x) {
                        who(x.players);
                        if (x.min) integer(*x.min);
                        if (x.max) integer(*x.max);
                        region(x.region);
                      },
                      [&](const ir::CondBallOwner& x) { who(x.players); },
                      [&](const ir::CondCanShoot& x) { who(x.players); },
                      [&](const ir::CondCanPassPlayer& x) {
                        who(x.from);
                        who(x.to);
                      },
                      [&](const ir::CondCanPassRegion& x) {
                        who(x.from);
                        region(x.to);
                      },
                      [&](const ir::CondNearOffsideLine& x) { who(x.players); }, [](const ir::CondTime&) {},
                      [](const ir::CondOurGoals&) {}, [](const ir::CondOppGoals&) {}, [](const ir::CondGoalDiff&) {}},
             c.value);
}

void Walker::action(const ir::Action& a) {
  on_action(a);
  auto arg = [&](const ir::PlayerList& l) { players(l, PlayerUse::argument); };
  auto target = [&](const std::variant<ir::Region, ir::PlayerList>& t) {
    if (const auto* r = std::get_if<ir::Region>(&t)) {
      region(*r);
    } else {
      arg(std::get<ir::PlayerList>(t));
    }
  };
  ir::visit(Overload{[&](const ir::ActPos& x) { region(x.region); }, [&](const ir::ActBto& x) { target(x.target); },
                      [&](const ir::ActMark& x) { arg(x.players); },
                      [&](const ir::ActMarkLine& x) {
                        if (const auto* l = std::get_if<ir::PlayerList>(&x.target)) {
                          arg(*l);
                        } else {
                          region(std::get<ir::Region>(x.target));
                        }
                      },
                      [&](const ir::ActOline& x) { region(x.region); }, [&](const ir::ActClear& x) { region(x.region); },
                      [&](const ir::ActDribble& x) { region(x.region); },
                      // shoot, hold, ...: nothing inside
                      [](const auto& x) requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> {},
                      [&](const ir::ActTackle& x) { arg(x.players); },
                      [&](const ir::ActAttentionTo& x) {
                        if (const auto* r = std::get_if<ir::Region>(&x.target)) {
                          region(*r);
                        } else if (const auto* p = std::get_if<ir::PlayerRef>(&std::get<ir::Object>(x.target).value)) {
                          on_player(*p, PlayerUse::argument);
                        }
                      },
                      [&](const ir::ActMoveToOffsideLine& x) { decimal(x.y); },
                      [&](const ir::ActSeq& x) {
                        for (const auto& s : x.actions) action(s);
                      }},
             a.value);
}

void Walker::directives(const std::optional<ir::DirectiveList>& list) {
  if (!list) return;
  for (const auto& d : list->items) {
    on_directive(d);
    players(d.players, PlayerUse::directive);
    for (const auto& a : d.actions.items) action(a);
  }
}

void Walker::transition(const ir::Transition& t) {
  transition_ = &t;
  ir::visit([&](const auto& x) {
    if (x.condition) condition(*x.condition);
    directives(x.directives);
  }, t.value);
  transition_ = nullptr;
}

void Walker::step(const ir::Step& s) {
  step_ = &s;
  for (const auto& p : s.participants) {
    on_player(p.player, PlayerUse::participant);
    if (p.at) region(*p.at);
  }
  if (s.condition) {
    in_step_condition_ = true;
    condition(*s.condition);
    in_step_condition_ = false;
  }
  on_player(s.lead_player, PlayerUse::lead);
  for (const auto& t : s.transitions) transition(t);
  step_ = nullptr;
}

void Walker::walk_setplay(const ir::Setplay& sp) {
  setplay_ = &sp;
  players(sp.players, PlayerUse::declaration);
  if (sp.abort_condition) condition(*sp.abort_condition);
}

void Walker::walk_step(const ir::Step& s) {
  if (!s.has_errors) step(s);
}

void Walker::walk(const ir::Setplay& sp) {
  walk_setplay(sp);
  for (const auto& s : sp.steps) walk_step(s);
  setplay_ = nullptr;
}

}  // namespace setplay::sema

namespace setplay::sema {

bool is_wildcard(const ir::PlayerRef& p) {
  const auto* f = std::get_if<ir::FixedPlayer>(&p.value);
  return f != nullptr && (f->number == 0 || f->team != ir::Team::our);
}

std::string describe(const ir::PlayerRef& p) {
  if (const auto* r = std::get_if<ir::RoleRef>(&p.value)) return r->name;
  const auto& f = std::get<ir::FixedPlayer>(p.value);
  return std::string(ir::name(f.team)) + " player " + std::to_string(f.number);
}

PlayerSet::PlayerSet(const std::vector<ir::PlayerRef>& players) {
  for (const auto& p : players) add(p);
}

namespace {
bool same_player(const ir::PlayerRef& a, const ir::PlayerRef& b) {
  const auto* ra = std::get_if<ir::RoleRef>(&a.value);
  const auto* rb = std::get_if<ir::RoleRef>(&b.value);
  if (ra != nullptr || rb != nullptr) return ra != nullptr && rb != nullptr && ra->name == rb->name;
  const auto& fa = std::get<ir::FixedPlayer>(a.value);
  const auto& fb = std::get<ir::FixedPlayer>(b.value);
  return fa.team == fb.team && fa.number == fb.number;
}
}  // namespace

void PlayerSet::hash(const ir::PlayerRef& p) {
  if (const auto* r = std::get_if<ir::RoleRef>(&p.value)) {
    hashed_->roles.insert(r->name);
  } else {
    const auto& f = std::get<ir::FixedPlayer>(p.value);
    hashed_->fixed.emplace(f.team, f.number);
  }
}

void PlayerSet::add(const ir::PlayerRef& p) {
  if (count_ < kInPlace) {
    in_place_[count_++] = &p;
    return;
  }
  if (!hashed_) {
    hashed_ = std::make_unique<Hashed>();
    for (const ir::PlayerRef* q : in_place_) hash(*q);
  }
  hash(p);
}

bool PlayerSet::contains(const ir::PlayerRef& p) const {
  if (!hashed_) {
    return std::any_of(in_place_.begin(), in_place_.begin() + static_cast<std::ptrdiff_t>(count_),
                       [&](const ir::PlayerRef* q) { return same_player(*q, p); });
  }
  if (const auto* r = std::get_if<ir::RoleRef>(&p.value)) return hashed_->roles.count(r->name) != 0;
  const auto& f = std::get<ir::FixedPlayer>(p.value);
  return hashed_->fixed.count({f.team, f.number}) != 0;
}

bool PlayerSet::contains_role(std::string_view name) const {
  if (hashed_) return hashed_->roles.count(name) != 0;
  return std::any_of(in_place_.begin(), in_place_.begin() + static_cast<std::ptrdiff_t>(count_), [&](const ir::PlayerRef* q) {
    const auto* r = std::get_if<ir::RoleRef>(&q->value);
    return r != nullptr && r->name == name;
  });
}

bool undeclared_role(const PlayerSet& declared, const ir::PlayerRef& p) {
  const auto* role = std::get_if<ir::RoleRef>(&p.value);
  return role != nullptr && !declared.contains_role(role->name);
}

std::optional<double> literal(const ir::DecimalValue& v) {
  if (const auto* n = std::get_if<ir::Number>(&v.value)) return n->value;
  return std::nullopt;
}

}  // namespace setplay::sema

namespace setplay::sema {

StepIndex::StepIndex(const ir::Setplay& sp) {
  const std::size_t n = sp.steps.size();
  std::int64_t max_id = -1;
  bool dense = true;
  for (const auto& s : sp.steps) {
    dense = dense && s.id.value >= 0 && static_cast<std::uint64_t>(s.id.value) < 4 * n + 16;
    max_id = std::max(max_id, s.id.value);
  }
  if (dense) {
    direct_.assign(static_cast<std::size_t>(max_id + 1), UINT32_MAX);
    for (std::size_t i = n; i-- > 0;) direct_[static_cast<std::size_t>(sp.steps[i].id.value)] = static_cast<std::uint32_t>(i);
    return;
  }
  sorted_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) sorted_.emplace_back(sp.steps[i].id.value, static_cast<std::uint32_t>(i));
  std::stable_sort(sorted_.begin(), sorted_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

std::size_t StepIndex::find(std::int64_t id) const {
  if (sorted_.empty()) {
    if (id < 0 || static_cast<std::uint64_t>(id) >= direct_.size() || direct_[static_cast<std::size_t>(id)] == UINT32_MAX) {
      return npos;
    }
    return direct_[static_cast<std::size_t>(id)];
  }
  auto it = std::lower_bound(sorted_.begin(), sorted_.end(), id, [](const auto& e, std::int64_t v) { return e.first < v; });
  return it != sorted_.end() && it->first == id ? it->second : npos;
}

}  // namespace setplay::sema
