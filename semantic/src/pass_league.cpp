// League profile checks (`--league`): points beyond the field, positioning
// regions off the field, and the start message against the message budget.
#include <vector>

#include <fmt/format.h>

#include "context.hpp"
#include "setplay/ir/number_format.hpp"
#include "setplay/geometry/messages.hpp"
#include "setplay/semantic/static_geometry.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

class FieldChecker : public Walker {
 public:
  FieldChecker(const Context& cx, const geometry::LeagueProfile& league) : cx_(cx), league_(league) {}

 private:
  void on_point(const ir::Point& p) override {
    // A point built from others (`ptRel`, `+`) is judged by its result, and
    // the points inside it are not judged at all.
    if (p.range.begin < inside_until_) return;
    if (!std::holds_alternative<ir::PtFixed>(p.value)) inside_until_ = p.range.end;
    auto v = static_point(p);
    if (!v || !geometry::outside_field(league_, *v)) return;
    cx_.report(diag::point_outside_field(cx_.at(p.range), ir::format_number(v->x), ir::format_number(v->y), league_.key,
                                         ir::format_number(league_.field_length), ir::format_number(league_.field_width),
                                         ir::format_number(league_.outside_margin)));
  }

  const Context& cx_;
  const geometry::LeagueProfile& league_;
  std::uint32_t inside_until_ = 0;
};

geometry::ArgumentKind argument_kind(ir::ParamType t) {
  switch (t) {
    case ir::ParamType::integer: return geometry::ArgumentKind::integer;
    case ir::ParamType::decimal: return geometry::ArgumentKind::decimal;
    case ir::ParamType::point: return geometry::ArgumentKind::point;
    case ir::ParamType::region: return geometry::ArgumentKind::region;
  }
  return geometry::ArgumentKind::decimal;
}

void check_start_message(const Context& cx, const ir::Setplay& sp, const geometry::LeagueProfile& league) {
  if (!sp.id || !league.message_budget) return;
  std::vector<geometry::ArgumentKind> params;
  for (const auto& p : sp.parameters) params.push_back(argument_kind(p.type));
  // One jersey per :players entry, fixed players too (`S0 6 5 3`: the coach 6 is fixed).
  const std::size_t roles = sp.players.items.size();
  // An invertible setplay also runs as its mirror, numbered -id.
  std::int64_t id = sp.id->value;
  auto size = geometry::start_message_size(id, params, roles);
  if (geometry::choose_start_form(size, league) != geometry::StartForm::none && sp.invertible.value_or(false)) {
    id = -sp.id->value;
    size = geometry::start_message_size(id, params, roles);
  }
  if (geometry::choose_start_form(size, league) != geometry::StartForm::none) return;
  std::string who = id < 0 ? fmt::format("INV_{}", sp.name) : sp.name;
  auto d = diag::start_message_too_long(cx.at(sp.name_range), who, size.full, league.key, *league.message_budget);
  d.note(cx.at(sp.name_range), fmt::format("worst case: `{}`", geometry::worst_case_start_message(id, params, roles)));
  if (size.compact_id_fits) {
    d.note(cx.at(sp.name_range), fmt::format("the compact form (`S`, 3-character id, one character per player) takes {}{}",
                                             size.compact, size.compact_drops_parameters ? " and drops the parameters" : ""));
  } else {
    d.note(cx.at(sp.id->range), "the id does not fit the compact form's 3 characters");
  }
  cx.report(std::move(d));
}

}  // namespace

void check_league(const Context& cx, const ir::Setplay& sp) {
  const auto& league = geometry::profile(*cx.options.league);
  FieldChecker(cx, league).walk(sp);
  const auto surface = geometry::surface_rect(league);
  for (const ir::Step& step : sp.steps) {
    for (const auto& part : step.participants) {
      if (!part.at) continue;
      if (auto shape = static_shape(*part.at, league); shape && !geometry::intersects(*shape, surface)) {
        // A lone point outside is reported once, as a point.
        if (!std::holds_alternative<geometry::Vec2>(*shape)) {
          cx.report(diag::region_outside_field(cx.at(part.at->range), league.key));
        }
      }
    }
  }
  check_start_message(cx, sp, league);
}

}  // namespace setplay::sema
