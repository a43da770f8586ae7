// Points, regions and attention objects (docs/language.md §6, §7): points and
// regions are read by forms/read_geometry.hpp; here `<sum>`, `<pt>` and the
// elements that hold a point or a region.
#include "../forms/read_geometry.hpp"
#include "cursor.hpp"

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
  Cursor c(*this, e);
  return forms::read_point(c);
}

std::optional<ir::Region> Reader::region(const XMLElement* e) {
  Cursor c(*this, e);
  return forms::read_region(c);
}

std::optional<ir::Point> Reader::point_sum(const XMLElement* e) {
  SourceRange at = range(e);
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

// <pt x y/> | <pt><ball/></pt> | <pt><player>REF</player></pt>
std::optional<ir::Point> Reader::pt(const XMLElement* e) {
  SourceRange at = range(e);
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
