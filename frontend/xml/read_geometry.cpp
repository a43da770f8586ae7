// Points, regions and attention objects (docs/language.md §6, §7).
#include "reader.hpp"

namespace setplay::xml {

std::optional<ir::Point> Reader::point_in(const XMLElement* holder) {
  std::optional<ir::Point> out;
  one(holder, [&](const XMLElement* v) {
    out = point(v);
    return out.has_value();
  });
  return out;
}

std::optional<ir::Region> Reader::region_in(const XMLElement* holder) {
  std::optional<ir::Region> out;
  one(holder, [&](const XMLElement* v) {
    out = region(v);
    return out.has_value();
  });
  return out;
}

std::optional<ir::Point> Reader::point(const XMLElement* e) {
  flush_comments();
  std::string_view name = e->Name();
  if (!fits(Kind::point, name)) {
    reject(e, Kind::point);
    return std::nullopt;
  }
  SourceRange at = range(e);
  if (name == "param" || name == "ptVar") {
    auto ref = param_form(e, ir::ParamType::point);
    if (!ref) return std::nullopt;
    if (name == "param") ref->written_type.reset();  // a bare name in the s-expression syntax
    return ir::Point{*ref, at};
  }
  if (name == "sum") {
    no_attributes(e);
    std::optional<ir::Point> lhs, rhs;
    std::size_t count = 0;
    bool ok = true;
    Children children(*this, e);
    for (const XMLElement* c = children.next(); c != nullptr; c = children.next()) {
      if (++count > 2) {  // as the s-expression reader does for a third point
        flush_comments();
        report(diag::unexpected_argument(loc(c), what(c), "<sum>"));
        ok = false;
        continue;
      }
      (count == 1 ? lhs : rhs) = point(c);
      ok = ok && (count == 1 ? lhs : rhs).has_value();
    }
    flush_comments();
    if (count < 2) {
      report(diag::wrong_arity(loc(e), "<sum>", "2 points", count));
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    return ir::Point{ir::PtSum{std::move(*lhs), std::move(*rhs)}, at};
  }
  if (name == "ptRel") {
    XmlArgs args(*this, e, keys_of(FormId::pt_rel));
    std::optional<ir::DecimalValue> x, y;
    std::optional<ir::Point> base;
    while (auto key = args.next()) {
      if (*key == 0) x = decimal(e, args.attribute(), args.element(), "`x`");
      if (*key == 1) y = decimal(e, args.attribute(), args.element(), "`y`");
      if (*key == 2) base = point_in(args.element());
    }
    if (!args.finish() || !x || !y || !base) return std::nullopt;
    return ir::Point{ir::PtRel{std::move(*x), std::move(*y), std::move(*base)}, at};
  }
  // <pt x y/> | <pt><ball/></pt> | <pt><player>REF</player></pt>
  XmlArgs args(*this, e, keys_of(FormId::pt));
  std::optional<ir::DecimalValue> x, y;
  std::optional<ir::PlayerRef> player;
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) x = decimal(e, args.attribute(), args.element(), "`x`");
    if (*key == 1) y = decimal(e, args.attribute(), args.element(), "`y`");
    if (*key == 2) {
      one(args.element(), [&](const XMLElement* v) {
        player = player_ref(v);
        return player.has_value();
      });
    }
    if (*key == 3) ok = no_arguments(args.element()) && ok;
    ok = ok && ((*key == 0 && x) || (*key == 1 && y) || (*key == 2 && player) || *key == 3);
  }
  args.finish();
  const bool xy = args.seen(0) || args.seen(1);
  if (args.seen(3) && (xy || args.seen(2))) {
    report(diag::conflicting_keywords(args.key_location(3), "<pt>", "<ball>", xy ? "x/y" : "<player>"));
    return std::nullopt;
  }
  if (args.seen(2) && xy) {
    report(diag::conflicting_keywords(args.key_location(args.seen(0) ? 0 : 1), "<pt>", "<player>", "x/y"));
    return std::nullopt;
  }
  if (args.seen(3)) return ok ? std::optional<ir::Point>(ir::Point{ir::PtBall{}, at}) : std::nullopt;
  if (args.seen(2)) {
    if (!player) return std::nullopt;
    return ir::Point{ir::PtPlayer{std::move(*player)}, at};
  }
  if (!xy) {
    report(diag::missing_alternative(loc(e), "<pt>", "x y", "<player>` or `<ball>"));
    return std::nullopt;
  }
  if (!args.seen(0) || !args.seen(1)) {
    report(diag::missing_keyword(loc(e), "<pt>", args.seen(0) ? "y" : "x"));
    return std::nullopt;
  }
  if (!x || !y) return std::nullopt;
  return ir::Point{ir::PtFixed{std::move(*x), std::move(*y)}, at};
}

std::optional<ir::Region> Reader::region(const XMLElement* e) {
  flush_comments();
  std::string_view name = e->Name();
  if (!fits(Kind::region, name)) {
    reject(e, Kind::region);
    return std::nullopt;
  }
  SourceRange at = range(e);
  if (name == "param" || name == "regVar") {
    // A bare name where a region is expected is a region parameter.
    auto ref = param_form(e, ir::ParamType::region);
    if (!ref) return std::nullopt;
    if (name == "param") ref->written_type.reset();
    return ir::Region{*ref, at};
  }
  if (fits(Kind::point, name)) {
    auto p = point(e);
    if (!p) return std::nullopt;
    return ir::Region{std::move(*p), at};
  }
  if (name == "regNamed") {
    XmlArgs args(*this, e, keys_of(FormId::reg_named));
    std::optional<std::string> region_name;
    SourceRange name_range;
    while (args.next()) {
      name_range = loc_value(e, args.attribute()).range;
      region_name = name_value(e, args.attribute(), "a region name");
    }
    if (!args.finish() || !region_name) return std::nullopt;
    return ir::Region{ir::RegNamed{*region_name, name_range}, at};
  }
  if (name == "arc") {
    XmlArgs args(*this, e, keys_of(FormId::arc));
    std::optional<ir::Point> center;
    std::optional<ir::DecimalValue> values[4];
    bool ok = true;
    while (auto key = args.next()) {
      if (*key == 0) {
        center = point_in(args.element());
        ok = ok && center.has_value();
      } else {
        constexpr std::string_view what[] = {"`radius_small`", "`radius_large`", "`angle_begin`", "`angle_span`"};
        values[*key - 1] = decimal(e, args.attribute(), args.element(), what[*key - 1]);
        ok = ok && values[*key - 1].has_value();
      }
    }
    if (!args.finish() || !ok || !center || !values[1]) return std::nullopt;
    return ir::Region{ir::Arc{std::move(*center), std::move(values[0]), std::move(*values[1]), std::move(values[2]),
                              std::move(values[3])},
                      at};
  }
  // triang / rec: `<points>` with a fixed count
  const std::size_t want = name == "triang" ? 3 : 2;
  XmlArgs args(*this, e, keys_of(FormId::triang));
  std::vector<ir::Point> points;
  bool ok = true;
  while (args.next()) {
    std::size_t count = 0;
    list(args.element(), true, [&](const XMLElement* p) {
      auto pt = point(p);
      if (pt) points.push_back(std::move(*pt));
      ok = ok && pt.has_value();
      ++count;
      return pt.has_value();
    });
    if (count != want) {
      report(diag::wrong_arity(loc(args.element()), fmt::format("<{}>", name), fmt::format("{} points", want), count));
      ok = false;
    }
  }
  if (!args.finish() || !ok || points.size() != want) return std::nullopt;
  if (want == 3) return ir::Region{ir::Triang{{std::move(points[0]), std::move(points[1]), std::move(points[2])}}, at};
  return ir::Region{ir::Rec{{std::move(points[0]), std::move(points[1])}}, at};
}

std::optional<ir::Object> Reader::object(const XMLElement* e) {
  flush_comments();
  std::string_view name = e->Name();
  SourceRange at = range(e);
  if (name == "ball" || name == "oppGoal" || name == "ownGoal") {
    if (!no_arguments(e)) return std::nullopt;
    if (name == "ball") return ir::Object{ir::ObjBall{}, at};
    if (name == "oppGoal") return ir::Object{ir::ObjOppGoal{}, at};
    return ir::Object{ir::ObjOwnGoal{}, at};
  }
  if (!fits(Kind::player, name)) {
    reject(e, Kind::object);
    return std::nullopt;
  }
  auto p = player_ref(e);
  if (!p) return std::nullopt;
  return ir::Object{std::move(*p), at};
}

}  // namespace setplay::xml
