// Points, regions and attention objects (docs/language.md §6, §7): points and
// regions are read by forms/read_geometry.hpp; here `<sum>`, `<pt>` and the
// attention objects.
#include "../forms/read_geometry.hpp"
#include "cursor.hpp"

namespace setplay::xml {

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
    if (*key == 2) player = one_form(args.element(), [](Reader& r, const XMLElement* v) { return r.player_ref(v); });
    if (*key == 3) ok = no_arguments(args.element()) && ok;
    ok = ok && ((*key == 0 && x) || (*key == 1 && y) || (*key == 2 && player) || *key == 3);
  }
  args.finish();
  const bool xy = args.seen(0) || args.seen(1);
  if (args.seen(3) && (xy || args.seen(2))) {
    report(diag::conflicting_keywords(args.key_location(3), "<pt>", "<ball>", xy ? "x/y" : "<player>"));
    return std::nullopt;
  }
  if (args.seen(3)) return ok ? std::optional<ir::Point>(ir::Point{ir::PtBall{}, at}) : std::nullopt;
  Cursor c(*this, e);
  const bool seen[3] = {args.seen(0), args.seen(1), args.seen(2)};
  return forms::finish_pt(c, seen, args.key_location(seen[0] ? 0 : 1), loc(e), "<ball>", x, y, player, at);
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
