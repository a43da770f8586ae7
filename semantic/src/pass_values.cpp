// Values the reader cannot judge alone: region names, arc radii and angles,
// `ppos` bounds.
#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "context.hpp"
#include "setplay/ir/number_format.hpp"
#include "setplay/diagnostics/suggest.hpp"
#include "setplay/geometry/regions.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

class ValueChecker : public Walker {
 public:
  explicit ValueChecker(const Context& cx) : cx_(cx) {
    for (auto n : geometry::named_region_names()) names_.push_back(n);
    for (const auto& n : cx.options.extra_regions) names_.push_back(n);
  }

 private:
  void on_region(const ir::Region& r) override {
    if (const auto* named = std::get_if<ir::RegNamed>(&r.value)) {
      if (std::find(names_.begin(), names_.end(), named->name) != names_.end()) return;
      auto d = diag::unknown_region(cx_.at(named->name_range), named->name);
      if (auto near = nearest(named->name, names_)) {
        d.message += fmt::format("; did you mean `{}`?", *near);
        d.fix(cx_.at(named->name_range), std::string(*near));
      }
      cx_.report(std::move(d));
    } else if (const auto* arc = ir::get_if<ir::Arc>(&r.value)) {
      check_arc(*arc);
    }
  }

  void check_arc(const ir::Arc& arc) {
    auto small = arc.radius_small ? literal(*arc.radius_small) : std::optional<double>(0);
    auto large = literal(arc.radius_large);
    if (arc.radius_small && small && *small < 0) {
      cx_.report(diag::bad_radius(cx_.at(arc.radius_small->range), "`:radius_small`", "", ir::format_number(*small)));
    }
    if (large && *large < 0 && *large != -1) {
      cx_.report(diag::bad_radius(cx_.at(arc.radius_large.range), "`:radius_large`", " (or -1 for unbounded)",
                                   ir::format_number(*large)));
    } else if (small && large && *large != -1 && *small > *large) {
      cx_.report(diag::arc_radii_reversed(cx_.at(arc.radius_small->range), ir::format_number(*small),
                                          ir::format_number(*large)));
    }
    if (arc.angle_begin) {
      if (auto v = literal(*arc.angle_begin); v && (*v < -180 || *v > 180)) {
        cx_.report(diag::angle_out_of_range(cx_.at(arc.angle_begin->range), "`:angle_begin`", "[-180, 180]",
                                            ir::format_number(*v)));
      }
    }
    if (arc.angle_span) {
      if (auto v = literal(*arc.angle_span); v && (*v < 0 || *v > 360)) {
        cx_.report(diag::angle_out_of_range(cx_.at(arc.angle_span->range), "`:angle_span`", "[0, 360]",
                                            ir::format_number(*v)));
      }
    }
  }

  void on_condition(const ir::Condition& c) override {
    const auto* ppos = ir::get_if<ir::CondPlayerPos>(&c.value);
    if (ppos == nullptr || !ppos->min || !ppos->max) return;
    const auto* lo = std::get_if<ir::Integer>(&ppos->min->value);
    const auto* hi = std::get_if<ir::Integer>(&ppos->max->value);
    if (lo != nullptr && hi != nullptr && lo->value > hi->value) {
      cx_.report(diag::ppos_min_above_max(cx_.at(lo->range), lo->value, hi->value));
    }
  }

  const Context& cx_;
  std::vector<std::string_view> names_;
};


class Values : public Pass {
 public:
  Values(const Context& cx, const ir::Setplay& sp) : checker_(cx) { checker_.walk_setplay(sp); }
  void step(std::size_t, const ir::Step& step) override { checker_.walk_step(step); }

 private:
  ValueChecker checker_;
};
}  // namespace

std::unique_ptr<Pass> values_pass(const Context& cx, const ir::Setplay& sp) { return std::make_unique<Values>(cx, sp); }

}  // namespace setplay::sema
