#include "evaluate.hpp"

#include <cmath>

#include "setplay/geometry/regions.hpp"
#include "setplay/ir/visit.hpp"

namespace setplay::runtime {

namespace {

bool compare(double lhs, ir::CompareOp op, double rhs) {
  switch (op) {
    case ir::CompareOp::lt: return lhs < rhs;
    case ir::CompareOp::le: return lhs <= rhs;
    case ir::CompareOp::eq: return lhs == rhs;
    case ir::CompareOp::ne: return lhs != rhs;
    case ir::CompareOp::ge: return lhs >= rhs;
    case ir::CompareOp::gt: return lhs > rhs;
  }
  return false;
}

// Closed convex polygon test for up to 4 vertices, either orientation.
bool convex_contains(std::span<const geometry::Vec2> v, geometry::Vec2 p) {
  double area = 0;
  for (std::size_t i = 0; i < v.size(); ++i) area += geometry::cross(v[i], v[(i + 1) % v.size()]);
  if (std::abs(area) <= geometry::kTolerance) {  // degenerate: near one of its vertices only
    for (const auto& q : v) {
      if (geometry::distance(p, q) <= geometry::kTolerance) return true;
    }
    return false;
  }
  const double orientation = area > 0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const geometry::Vec2 a = v[i], b = v[(i + 1) % v.size()];
    const double len = geometry::distance(a, b);
    if (len <= geometry::kTolerance) continue;
    if (orientation * geometry::cross(b - a, p - a) / len < -geometry::kTolerance) return false;
  }
  return true;
}

}  // namespace

NamedRegions::NamedRegions(const geometry::LeagueProfile& league) {
  for (const std::string_view name : geometry::named_region_names()) {
    shapes_.push_back(geometry::named_region(name, league).value_or(geometry::make_plane()));
  }
}

const NamedRegions& named_regions(const geometry::LeagueProfile& league) {
  // One table per league; function-local statics are built once, thread-safely.
  switch (league.league) {
    case geometry::League::sim2d: { static const NamedRegions t(league); return t; }
    case geometry::League::sim3d: { static const NamedRegions t(league); return t; }
    case geometry::League::msl: { static const NamedRegions t(league); return t; }
    case geometry::League::ssl: { static const NamedRegions t(league); return t; }
    case geometry::League::spl: { static const NamedRegions t(league); return t; }
  }
  static const NamedRegions fallback(league);
  return fallback;
}

const geometry::Shape* NamedRegions::find(std::string_view name) const {
  const auto names = geometry::named_region_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return &shapes_[i];
  }
  return nullptr;
}

const geometry::Shape* NamedRegions::at(std::size_t index) const {
  return index < shapes_.size() ? &shapes_[index] : nullptr;
}

std::optional<std::size_t> role_index(const ir::Setplay& setplay, std::string_view role) {
  for (std::size_t i = 0; i < setplay.players.items.size(); ++i) {
    const auto* r = std::get_if<ir::RoleRef>(&setplay.players.items[i].value);
    if (r != nullptr && r->name == role) return i;
  }
  return std::nullopt;
}

const ParamValue* Evaluator::parameter(const ir::ParamRef& ref) const {
  for (std::size_t i = 0; i < setplay_.parameters.size() && i < kMaxParameters; ++i) {
    if (setplay_.parameters[i].name == ref.name) return ((bindings_.known >> i) & 1u) != 0 ? &bindings_.parameters[i] : nullptr;
  }
  return nullptr;
}

std::optional<double> Evaluator::decimal(const ir::DecimalValue& value) const {
  if (const auto* n = std::get_if<ir::Number>(&value.value)) return n->value;
  const ParamValue* p = parameter(*std::get<ir::Box<ir::ParamRef>>(value.value));
  if (p == nullptr) return std::nullopt;
  if (p->type == ir::ParamType::integer) return static_cast<double>(p->integer);
  if (p->type == ir::ParamType::decimal) return p->decimal;
  return std::nullopt;
}

std::optional<std::int64_t> Evaluator::integer(const ir::IntegerValue& value) const {
  if (const auto* n = std::get_if<ir::Integer>(&value.value)) return n->value;
  const ParamValue* p = parameter(*std::get<ir::Box<ir::ParamRef>>(value.value));
  if (p == nullptr || p->type != ir::ParamType::integer) return std::nullopt;
  return p->integer;
}

std::optional<PlayerId> Evaluator::player(const ir::PlayerRef& ref) const {
  if (const auto* role = std::get_if<ir::RoleRef>(&ref.value)) {
    const auto index = role_index(setplay_, role->name);
    if (!index || *index >= kMaxPlayers || bindings_.jerseys[*index] == 0) return std::nullopt;
    return PlayerId{ir::Team::our, bindings_.jerseys[*index]};
  }
  const auto& fixed = std::get<ir::FixedPlayer>(ref.value);
  if (fixed.number < 1 || fixed.number > kTeamSize || fixed.team == ir::Team::any) return std::nullopt;
  return PlayerId{fixed.team, static_cast<int>(fixed.number)};
}

template <typename F>
bool Evaluator::any_player(const ir::PlayerList& list, F&& f) const {
  for (const ir::PlayerRef& ref : list.items) {
    if (const auto* fixed = std::get_if<ir::FixedPlayer>(&ref.value)) {
      for (const ir::Team team : {ir::Team::our, ir::Team::opp}) {
        if (fixed->team != ir::Team::any && fixed->team != team) continue;
        if (fixed->number == 0) {
          for (int j = 1; j <= kTeamSize; ++j) {
            if (f(PlayerId{team, j})) return true;
          }
        } else if (fixed->number >= 1 && fixed->number <= kTeamSize) {
          if (f(PlayerId{team, static_cast<int>(fixed->number)})) return true;
        }
      }
    } else if (auto who = player(ref)) {
      if (f(*who)) return true;
    }
  }
  return false;
}

bool Evaluator::names(const ir::PlayerList& list, PlayerId who) const {
  return any_player(list, [&](PlayerId p) { return p == who; });
}

std::optional<geometry::Vec2> Evaluator::point(const ir::Point& p) const {
  return ir::visit(ir::Overload{
                       [&](const ir::PtFixed& f) -> std::optional<geometry::Vec2> {
                         auto x = decimal(f.x), y = decimal(f.y);
                         if (!x || !y) return std::nullopt;
                         return geometry::Vec2{*x, *y};
                       },
                       [&](const ir::PtBall&) -> std::optional<geometry::Vec2> { return world_.ball(); },
                       [&](const ir::PtPlayer& pl) -> std::optional<geometry::Vec2> {
                         auto who = player(pl.player);
                         if (!who) return std::nullopt;
                         return world_.position(*who);
                       },
                       [&](const ir::PtRel& r) -> std::optional<geometry::Vec2> {
                         auto base = point(*r.base);
                         auto x = decimal(r.x), y = decimal(r.y);
                         if (!base || !x || !y) return std::nullopt;
                         return *base + geometry::Vec2{*x, *y};
                       },
                       [&](const ir::PtSum& s) -> std::optional<geometry::Vec2> {
                         auto a = point(*s.lhs), b = point(*s.rhs);
                         if (!a || !b) return std::nullopt;
                         return *a + *b;
                       },
                       [&](const ir::ParamRef& ref) -> std::optional<geometry::Vec2> {
                         const ParamValue* v = parameter(ref);
                         if (v == nullptr || v->type != ir::ParamType::point) return std::nullopt;
                         return v->point;
                       },
                   },
                   p.value);
}

RegionNow Evaluator::region(const ir::Region& r) const {
  RegionNow out;
  ir::visit(ir::Overload{
                [&](const ir::Point& p) {
                  if (auto q = point(p)) {
                    out.kind = RegionNow::Kind::point;
                    out.point = *q;
                  }
                },
                [&](const ir::RegNamed& n) {
                  out.shape = regions_.find(n.name);
                  if (out.shape != nullptr) out.kind = RegionNow::Kind::shape;
                },
                [&](const ir::Arc& a) {
                  auto c = point(a.center);
                  auto large = decimal(a.radius_large);
                  auto small = a.radius_small ? decimal(*a.radius_small) : std::optional<double>(0.0);
                  auto begin = a.angle_begin ? decimal(*a.angle_begin) : std::optional<double>(0.0);
                  auto span = a.angle_span ? decimal(*a.angle_span) : std::optional<double>(360.0);
                  if (!c || !large || !small || !begin || !span) return;
                  out.kind = RegionNow::Kind::arc;
                  out.arc = geometry::Arc{*c, *small, *large, *begin, *span};
                },
                [&](const ir::Triang& t) {
                  for (std::size_t i = 0; i < 3; ++i) {
                    auto q = point(t.points[i]);
                    if (!q) return;
                    out.vertices[i] = *q;
                  }
                  out.vertex_count = 3;
                  out.kind = RegionNow::Kind::polygon;
                },
                [&](const ir::Rec& rec) {
                  auto a = point(rec.points[0]), b = point(rec.points[1]);
                  if (!a || !b) return;
                  const geometry::Rect box = geometry::make_rect(*a, *b);
                  out.vertices = {box.min, geometry::Vec2{box.max.x, box.min.y}, box.max, geometry::Vec2{box.min.x, box.max.y}};
                  out.vertex_count = 4;
                  out.kind = RegionNow::Kind::polygon;
                },
                [&](const ir::ParamRef& ref) {
                  const ParamValue* v = parameter(ref);
                  if (v == nullptr) return;
                  if (v->type == ir::ParamType::point) {
                    out.kind = RegionNow::Kind::point;
                    out.point = v->point;
                  } else if (v->type == ir::ParamType::region) {
                    out.shape = regions_.at(v->region);
                    if (out.shape != nullptr) out.kind = RegionNow::Kind::shape;
                  }
                },
            },
            r.value);
  return out;
}

bool Evaluator::contains(const RegionNow& r, geometry::Vec2 p) const {
  switch (r.kind) {
    case RegionNow::Kind::none: return false;
    case RegionNow::Kind::point: return geometry::distance(r.point, p) <= point_tolerance_;
    case RegionNow::Kind::shape: return geometry::contains(*r.shape, p);
    case RegionNow::Kind::arc: return geometry::contains(geometry::Shape{r.arc}, p);
    case RegionNow::Kind::polygon: return convex_contains({r.vertices.data(), r.vertex_count}, p);
  }
  return false;
}

std::optional<geometry::Vec2> Evaluator::centre(const ir::Region& region) const {
  const RegionNow r = this->region(region);
  switch (r.kind) {
    case RegionNow::Kind::none: return std::nullopt;
    case RegionNow::Kind::point: return r.point;
    case RegionNow::Kind::shape: return geometry::centre(*r.shape);
    case RegionNow::Kind::arc: return geometry::centre(geometry::Shape{r.arc});
    case RegionNow::Kind::polygon: {
      geometry::Vec2 sum;
      for (std::size_t i = 0; i < r.vertex_count; ++i) sum = sum + r.vertices[i];
      return (1.0 / static_cast<double>(r.vertex_count)) * sum;
    }
  }
  return std::nullopt;
}

bool Evaluator::holds(const ir::Condition& c) const {
  return ir::visit(
      ir::Overload{
          [](const ir::CondTrue&) { return true; },
          [](const ir::CondFalse&) { return false; },
          [&](const ir::CondAnd& a) {
            for (const auto& o : a.operands) {
              if (!holds(o)) return false;
            }
            return true;
          },
          [&](const ir::CondOr& a) {
            for (const auto& o : a.operands) {
              if (holds(o)) return true;
            }
            return false;
          },
          [&](const ir::CondNot& n) { return !holds(*n.operand); },
          [&](const ir::CondPlayMode& m) { return world_.play_mode() == m.mode; },
          [&](const ir::CondBallPos& b) { return contains(region(b.region), world_.ball()); },
          [&](const ir::CondPlayerPos& pp) {
            const RegionNow r = region(pp.region);
            std::int64_t count = 0;
            any_player(pp.players, [&](PlayerId who) {
              if (auto at = world_.position(who); at && contains(r, *at)) ++count;
              return false;
            });
            const auto lo = pp.min ? integer(*pp.min) : std::optional<std::int64_t>(1);
            const auto hi = pp.max ? integer(*pp.max) : std::optional<std::int64_t>(11);
            return lo && hi && count >= *lo && count <= *hi;
          },
          [&](const ir::CondBallOwner& b) {
            const auto owner = world_.ball_owner();
            return owner && names(b.players, *owner);
          },
          [&](const ir::CondCanShoot& s) { return any_player(s.players, [&](PlayerId p) { return world_.can_shoot(p); }); },
          [&](const ir::CondCanPassPlayer& pass) {
            return any_player(pass.from, [&](PlayerId from) {
              return any_player(pass.to, [&](PlayerId to) { return !(from == to) && world_.can_pass_player(from, to); });
            });
          },
          [&](const ir::CondCanPassRegion& pass) {
            const auto target = centre(pass.to);
            return target && any_player(pass.from, [&](PlayerId from) { return world_.can_pass_point(from, *target); });
          },
          [&](const ir::CondNearOffsideLine& n) {
            return any_player(n.players, [&](PlayerId p) { return world_.near_offside_line(p); });
          },
          [&](const ir::CondTime& t) { return compare(world_.time(), t.op, static_cast<double>(t.value.value)); },
          [&](const ir::CondOurGoals& g) { return compare(world_.our_goals(), g.op, static_cast<double>(g.value.value)); },
          [&](const ir::CondOppGoals& g) { return compare(world_.opp_goals(), g.op, static_cast<double>(g.value.value)); },
          [&](const ir::CondGoalDiff& g) {
            return compare(world_.our_goals() - world_.opp_goals(), g.op, static_cast<double>(g.value.value));
          },
      },
      c.value);
}

}  // namespace setplay::runtime
