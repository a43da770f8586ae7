// Unit tests of setplay::geometry: league profiles, shapes, named regions and
// start-message sizes.
//
// The tests compile only when the unit-test binary links setplay::geometry
// (which puts its headers on the include path): until then this file is an
// empty translation unit, so the glob in tests/CMakeLists.txt can pick it up
// without breaking the link.
#include <catch2/catch.hpp>

#if __has_include(<setplay/geometry/geometry.hpp>)

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/geometry/geometry.hpp"

namespace g = setplay::geometry;

namespace {

// Sample points of a box on a grid whose offsets avoid the band boundaries
// (which lie at rational fractions of the length and width).
std::vector<g::Vec2> samples(const g::Rect& r, int nx = 37, int ny = 29) {
  std::vector<g::Vec2> out;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double fx = (i + 0.5 + 0.0137 * std::sqrt(2.0)) / nx;
      const double fy = (j + 0.5 + 0.0119 * std::sqrt(3.0)) / ny;
      out.push_back({r.min.x + fx * (r.max.x - r.min.x), r.min.y + fy * (r.max.y - r.min.y)});
    }
  }
  return out;
}

g::Shape region(std::string_view name, const g::LeagueProfile& p) {
  const auto s = g::named_region(name, p);
  REQUIRE(s.has_value());
  return *s;
}

int count_containing(std::span<const std::string_view> names, const g::LeagueProfile& p, g::Vec2 point) {
  int n = 0;
  for (const std::string_view name : names) {
    if (g::contains(region(name, p), point)) ++n;
  }
  return n;
}

std::string slice_name(char side, int k) { return std::string("s") + side + "_" + std::to_string(k); }

}  // namespace

TEST_CASE("leagues parse from their keys and have sane profiles", "[geometry]") {
  CHECK(g::parse_league("2d") == g::League::sim2d);
  CHECK(g::parse_league("3d") == g::League::sim3d);
  CHECK(g::parse_league("msl") == g::League::msl);
  CHECK(g::parse_league("ssl") == g::League::ssl);
  CHECK(g::parse_league("spl") == g::League::spl);
  CHECK_FALSE(g::parse_league("2D").has_value());
  CHECK_FALSE(g::parse_league("").has_value());
  REQUIRE(g::all_leagues().size() == g::kLeagueCount);
  for (const g::League league : g::all_leagues()) {
    const g::LeagueProfile& p = g::profile(league);
    INFO(p.key);
    CHECK(p.league == league);
    CHECK(g::parse_league(p.key) == league);
    CHECK(g::key(league) == p.key);
    CHECK(p.field_length > p.field_width);
    CHECK(p.penalty_box_depth < p.field_length / 2);
    CHECK(p.penalty_box_width < p.field_width);
    CHECK(p.goal_width < p.penalty_box_width);
    CHECK(p.centre_circle_radius < p.field_width / 2);
    CHECK(p.outside_margin > 0);
    CHECK(p.seconds_per_time_unit > 0);
    CHECK_FALSE(p.source.empty());
    CHECK_FALSE(p.name.empty());
  }
  const g::LeagueProfile& p2 = g::profile(g::League::sim2d);
  CHECK(p2.field_length == 105.0);
  CHECK(p2.field_width == 68.0);
  CHECK(p2.message_budget == 10u);
  CHECK(p2.time_unit == g::TimeUnit::cycle);
  CHECK(p2.seconds_per_time_unit == Approx(0.1));
  CHECK(g::profile(g::League::sim3d).seconds_per_time_unit == Approx(0.02));
  CHECK_FALSE(g::profile(g::League::sim3d).message_spaces_allowed);
  CHECK_FALSE(g::profile(g::League::msl).message_budget.has_value());
  CHECK(g::our_goal(p2) == g::Vec2{-52.5, 0});
  CHECK(g::their_goal(p2) == g::Vec2{52.5, 0});
}

TEST_CASE("field containment honours the outside margin", "[geometry]") {
  const g::LeagueProfile& p = g::profile(g::League::sim2d);  // 105 x 68, margin 5
  CHECK(g::inside_field(p, {0, 0}));
  CHECK(g::inside_field(p, {52.5, 34}));  // the corner: lines belong to the field
  CHECK(g::inside_field(p, {-52.5, -34}));
  CHECK_FALSE(g::inside_field(p, {53, 0}));
  CHECK_FALSE(g::outside_field(p, {53, 0}));
  CHECK_FALSE(g::outside_field(p, {57.5, 39}));  // exactly at the margin
  CHECK(g::outside_field(p, {57.6, 0}));
  CHECK(g::outside_field(p, {0, -39.1}));
  CHECK(g::surface_rect(p) == g::Rect{{-57.5, -39}, {57.5, 39}});
  for (const g::League league : g::all_leagues()) {
    const g::LeagueProfile& q = g::profile(league);
    const double hl = q.field_length / 2;
    const double hw = q.field_width / 2;
    CHECK_FALSE(g::outside_field(q, {hl + q.outside_margin * 0.99, hw}));
    CHECK(g::outside_field(q, {hl + q.outside_margin * 1.01, 0}));
    CHECK(g::outside_field(q, {0, -hw - q.outside_margin * 1.01}));
  }
}

TEST_CASE("every named region exists in every league, inside the field", "[geometry]") {
  const auto names = g::named_region_names();
  CHECK(names.size() == 37);
  for (const std::string_view name : names) {
    CHECK(g::is_named_region(name));
    for (const g::League league : g::all_leagues()) {
      const g::LeagueProfile& p = g::profile(league);
      INFO(name << " in " << p.key);
      const auto s = g::named_region(name, p);
      REQUIRE(s.has_value());
      REQUIRE(std::holds_alternative<g::Polygon>(*s));
      const auto box = g::bounding_box(*s);
      REQUIRE(box.has_value());
      const g::Rect field = g::field_rect(p);
      CHECK(box->min.x >= field.min.x - 1e-9);
      CHECK(box->max.x <= field.max.x + 1e-9);
      CHECK(box->min.y >= field.min.y - 1e-9);
      CHECK(box->max.y <= field.max.y + 1e-9);
      CHECK(box->max.x - box->min.x > 0);
      CHECK(box->max.y - box->min.y > 0);
      CHECK(g::intersects(*s, field));
      CHECK(g::contains(*s, g::centre(*s)));
    }
  }
  CHECK_FALSE(g::named_region("sl_10", g::profile(g::League::sim2d)).has_value());
  CHECK_FALSE(g::named_region("centre", g::profile(g::League::sim2d)).has_value());
  CHECK_FALSE(g::is_named_region("Field"));
}

TEST_CASE("halves and bands partition the field", "[geometry]") {
  constexpr std::array<std::string_view, 2> halves = {"our_middle_field", "their_middle_field"};
  constexpr std::array<std::string_view, 2> sides = {"left", "right"};
  constexpr std::array<std::string_view, 6> across = {"our_back",    "our_middle",   "our_front",
                                                      "their_front", "their_middle", "their_back"};
  constexpr std::array<std::string_view, 6> along = {"far_left",     "mid_left",  "centre_left",
                                                     "centre_right", "mid_right", "far_right"};
  for (const g::League league : g::all_leagues()) {
    const g::LeagueProfile& p = g::profile(league);
    INFO(p.key);
    const g::Shape field = region("field", p);
    for (const g::Vec2 pt : samples(g::field_rect(p))) {
      REQUIRE(g::contains(field, pt));
      CHECK(count_containing(halves, p, pt) == 1);
      CHECK(count_containing(sides, p, pt) == 1);
      CHECK(count_containing(across, p, pt) == 1);
      CHECK(count_containing(along, p, pt) == 1);
    }
    for (const g::Vec2 pt : samples(g::expanded(g::field_rect(p), -1e-6), 5, 5)) {
      CHECK(g::contains(field, pt));
    }
    CHECK_FALSE(g::contains(field, {p.field_length / 2 + 0.01, 0}));
  }
  const g::LeagueProfile& p = g::profile(g::League::sim2d);
  // Bands in order: our goal line to theirs, left touch line to right.
  CHECK(g::contains(region("our_back", p), {-50, 0}));
  CHECK(g::contains(region("their_back", p), {50, 0}));
  CHECK(g::contains(region("our_front", p), {-1, 0}));
  CHECK(g::contains(region("their_front", p), {1, 0}));
  CHECK(g::contains(region("far_left", p), {0, -33}));
  CHECK(g::contains(region("far_right", p), {0, 33}));
  CHECK(g::contains(region("left", p), {0, -10}));
  CHECK(g::contains(region("right", p), {0, 10}));
  // A shared line belongs to both neighbours.
  CHECK(g::contains(region("our_middle_field", p), {0, 5}));
  CHECK(g::contains(region("their_middle_field", p), {0, 5}));
  CHECK(g::contains(region("our_back", p), {-52.5 + 17.5, 3}));
  CHECK(g::contains(region("our_middle", p), {-52.5 + 17.5, 3}));
}

TEST_CASE("penalty boxes sit on the goal lines", "[geometry]") {
  const g::LeagueProfile& p = g::profile(g::League::sim2d);
  const g::Shape ours = region("our_penalty_box", p);
  const g::Shape theirs = region("their_penalty_box", p);
  CHECK(g::contains(ours, {-52.5, 0}));
  CHECK(g::contains(ours, {-36, 20.16}));
  CHECK_FALSE(g::contains(ours, {-35.9, 0}));
  CHECK_FALSE(g::contains(ours, {-40, 20.2}));
  CHECK(g::contains(theirs, {52.5, -20.16}));
  CHECK(g::contains(theirs, {36, 0}));
  CHECK_FALSE(g::contains(theirs, {-40, 0}));
  CHECK(g::centre(ours).x == Approx(-52.5 + 16.5 / 2));
  CHECK(g::centre(ours).y == Approx(0).margin(1e-12));
}

TEST_CASE("slices fan out from their goal and tile the field", "[geometry]") {
  for (const g::League league : g::all_leagues()) {
    const g::LeagueProfile& p = g::profile(league);
    INFO(p.key);
    const double hl = p.field_length / 2;
    const double hw = p.field_width / 2;
    std::vector<std::string> names;
    for (int k = 1; k <= 9; ++k) names.push_back(slice_name('l', k));
    for (int k = 1; k <= 9; ++k) names.push_back(slice_name('r', k));
    std::vector<g::Shape> slices;
    for (const std::string& n : names) slices.push_back(region(n, p));

    // Every point of the field (our half, their flanks, everywhere) is in a
    // slice, and away from slice edges in exactly one.
    for (const g::Vec2 pt : samples(g::field_rect(p), 41, 31)) {
      int n = 0;
      for (const g::Shape& s : slices) n += g::contains(s, pt) ? 1 : 0;
      CHECK(n >= 1);
      CHECK(n <= 2);
    }
    // The corners and the ends of the path.
    CHECK(g::contains(region("sl_1", p), {hl, -hw}));
    CHECK(g::contains(region("sr_1", p), {hl, hw}));
    CHECK(g::contains(region("sl_9", p), {-hl, 0}));
    CHECK(g::contains(region("sr_9", p), {-hl, 0}));
    CHECK(g::contains(region("sl_9", p), {-hl, -0.01}));
    CHECK_FALSE(g::contains(region("sl_9", p), {-hl, 0.01}));
    CHECK(g::contains(region("sr_9", p), {-hl, 0.01}));
    // Our left corner belongs to the slice whose step turns it.
    int corner_owners = 0;
    for (int k = 1; k <= 9; ++k) corner_owners += g::contains(region(slice_name('l', k), p), {-hl, -hw}) ? 1 : 0;
    CHECK(corner_owners >= 1);
    CHECK_FALSE(g::contains(region("sl_5", p), {-hl + 0.01, hw - 0.01}));
    // Every slice touches the apex, the centre of their goal.
    for (const g::Shape& s : slices) CHECK(g::contains(s, g::their_goal(p)));
    // The 18 steps are equal: the slices' perimeter lengths add up.
    const double step = (2 * p.field_length + p.field_width) / 18;
    const g::Shape sl1_shape = region("sl_1", p);  // keep the shape alive: vertices refer into it
    const auto& sl1 = std::get<g::Polygon>(sl1_shape).vertices;
    CHECK(g::distance(sl1.at(1), sl1.back()) == Approx(step));
  }
  // 2D: the step is 278 / 18 = 15.44 m, so sl_7 turns our left corner.
  const g::LeagueProfile& p = g::profile(g::League::sim2d);
  CHECK(std::get<g::Polygon>(region("sl_7", p)).vertices.size() == 4);
  CHECK(std::get<g::Polygon>(region("sl_6", p)).vertices.size() == 3);
  CHECK(g::contains(region("sl_7", p), {-52.5, -34}));
  CHECK(g::contains(region("sr_7", p), {-52.5, 34}));
}

TEST_CASE("mirroring names is an involution that swaps left and right", "[geometry]") {
  for (const std::string_view name : g::named_region_names()) {
    CHECK(g::mirror_region_name(g::mirror_region_name(name)) == name);
    CHECK(g::is_named_region(g::mirror_region_name(name)));
  }
  for (int k = 1; k <= 9; ++k) {
    CHECK(g::mirror_region_name(slice_name('l', k)) == slice_name('r', k));
    CHECK(g::mirror_region_name(slice_name('r', k)) == slice_name('l', k));
  }
  CHECK(g::mirror_region_name("far_left") == "far_right");
  CHECK(g::mirror_region_name("mid_right") == "mid_left");
  CHECK(g::mirror_region_name("centre_left") == "centre_right");
  CHECK(g::mirror_region_name("left") == "right");
  CHECK(g::mirror_region_name("our_back") == "our_back");
  CHECK(g::mirror_region_name("their_penalty_box") == "their_penalty_box");
  CHECK(g::mirror_region_name("field") == "field");
  CHECK(g::mirror_region_name("my_own_region") == "my_own_region");
}

TEST_CASE("a mirrored name is the mirror image of the region", "[geometry]") {
  for (const g::League league : g::all_leagues()) {
    const g::LeagueProfile& p = g::profile(league);
    for (const std::string_view name : g::named_region_names()) {
      INFO(name << " in " << p.key);
      const g::Shape s = region(name, p);
      const g::Shape m = region(g::mirror_region_name(name), p);
      const g::Shape ms = g::mirror(s);
      for (const g::Vec2 pt : samples(g::field_rect(p), 17, 13)) {
        CHECK(g::contains(s, pt) == g::contains(m, g::mirror(pt)));
        CHECK(g::contains(ms, pt) == g::contains(m, pt));
      }
    }
  }
}

TEST_CASE("arcs: rings, sectors, unbounded radius, angle wrap-around", "[geometry]") {
  const g::Vec2 c{10, -5};
  const auto at = [&](double r, double deg) {
    const double rad = deg * 3.14159265358979323846 / 180;
    return g::Vec2{c.x + r * std::cos(rad), c.y + r * std::sin(rad)};
  };

  SECTION("a disc with the defaults") {
    const g::Shape disc = g::make_arc({.centre = c, .radius_large = 3});
    CHECK(g::contains(disc, c));
    CHECK(g::contains(disc, at(3, 123)));
    CHECK(g::contains(disc, at(2.999, -170)));
    CHECK_FALSE(g::contains(disc, at(3.001, 0)));
    CHECK(g::centre(disc) == c);
  }
  SECTION("a ring excludes its hole") {
    const g::Shape ring = g::make_arc({.centre = c, .radius_small = 1, .radius_large = 2});
    CHECK_FALSE(g::contains(ring, c));
    CHECK_FALSE(g::contains(ring, at(0.99, 40)));
    CHECK(g::contains(ring, at(1, 40)));
    CHECK(g::contains(ring, at(2, 40)));
    CHECK(g::centre(ring) == c);
  }
  SECTION("an unbounded radius") {
    const g::Shape beyond = g::make_arc({.centre = c, .radius_small = 5, .radius_large = -1});
    CHECK(g::contains(beyond, at(1e6, 77)));
    CHECK(g::contains(beyond, at(5, 77)));
    CHECK_FALSE(g::contains(beyond, at(4.9, 77)));
    const g::Shape cone =
        g::make_arc({.centre = c, .radius_large = -1, .angle_begin = -30, .angle_span = 60});
    CHECK(g::contains(cone, at(500, 29.9)));
    CHECK(g::contains(cone, at(500, -30)));
    CHECK_FALSE(g::contains(cone, at(500, 31)));
    CHECK(g::contains(cone, c));
    CHECK(g::centre(cone) == c);  // unbounded: radius_small along the bisector
    const auto box = g::bounding_box(cone);
    REQUIRE(box.has_value());
    CHECK(box->max.x == std::numeric_limits<double>::infinity());
    CHECK(box->max.y == std::numeric_limits<double>::infinity());
    CHECK(box->min.y == -std::numeric_limits<double>::infinity());
    CHECK(box->min.x == Approx(c.x));
  }
  SECTION("a sector across ±180 degrees") {
    const g::Shape back = g::make_arc({.centre = c, .radius_large = 4, .angle_begin = 170, .angle_span = 40});
    CHECK(g::contains(back, at(2, 175)));
    CHECK(g::contains(back, at(2, 180)));
    CHECK(g::contains(back, at(2, -175)));
    CHECK(g::contains(back, at(2, -150)));  // 170 + 40 = 210 = -150
    CHECK_FALSE(g::contains(back, at(2, -149)));
    CHECK_FALSE(g::contains(back, at(2, 169)));
    CHECK_FALSE(g::contains(back, at(2, 0)));
    const g::Vec2 mid = g::centre(back);  // the bisector, 190 degrees, at radius 2
    CHECK(mid.x == Approx(at(2, 190).x));
    CHECK(mid.y == Approx(at(2, 190).y));
    CHECK(g::contains(back, mid));
  }
  SECTION("begin at -180 and a full span") {
    const g::Shape half = g::make_arc({.centre = c, .radius_large = 1, .angle_begin = -180, .angle_span = 180});
    CHECK(g::contains(half, at(0.5, -90)));  // towards our left (y < 0)
    CHECK_FALSE(g::contains(half, at(0.5, 90)));
    const g::Shape full = g::make_arc({.centre = c, .radius_large = 1, .angle_begin = 90, .angle_span = 360});
    for (double deg = -180; deg <= 180; deg += 15) CHECK(g::contains(full, at(0.9, deg)));
  }
  SECTION("a zero span is a ray segment, an inverted radius is empty") {
    const g::Shape ray = g::make_arc({.centre = c, .radius_large = 3, .angle_begin = 45, .angle_span = 0});
    CHECK(g::contains(ray, at(2, 45)));
    CHECK_FALSE(g::contains(ray, at(2, 46)));
    const g::Shape none = g::make_arc({.centre = c, .radius_small = 3, .radius_large = 2});
    CHECK_FALSE(g::contains(none, at(2.5, 0)));
    CHECK_FALSE(g::bounding_box(none).has_value());
    CHECK_FALSE(g::intersects(none, g::Rect{{-100, -100}, {100, 100}}));
  }
  SECTION("mirroring an arc") {
    const g::Arc a{.centre = c, .radius_small = 1, .radius_large = 3, .angle_begin = 20, .angle_span = 50};
    const g::Shape m = g::mirror(g::make_arc(a));
    const auto& ma = std::get<g::Arc>(m);
    CHECK(ma.centre == g::Vec2{10, 5});
    CHECK(ma.angle_begin == Approx(-70));
    CHECK(ma.angle_span == Approx(50));
    CHECK(g::contains(m, g::mirror(at(2, 30))));
    CHECK_FALSE(g::contains(m, g::mirror(at(2, 10))));
  }
}

TEST_CASE("polygons: triangles, rectangles, degenerate ones", "[geometry]") {
  const g::Shape tri = g::make_triangle({0, 0}, {4, 0}, {0, 3});
  CHECK(g::contains(tri, {1, 1}));
  CHECK(g::contains(tri, {2, 0}));
  CHECK(g::contains(tri, {2, 1.5}));  // on the hypotenuse
  CHECK_FALSE(g::contains(tri, {2, 1.6}));
  CHECK_FALSE(g::contains(tri, {-0.1, 1}));
  const g::Shape cw = g::make_triangle({0, 0}, {0, 3}, {4, 0});  // other orientation
  CHECK(g::contains(cw, {1, 1}));
  CHECK_FALSE(g::contains(cw, {3, 3}));
  CHECK(g::centre(tri).x == Approx(4.0 / 3));
  CHECK(g::centre(tri).y == Approx(1.0));

  const g::Shape rec = g::make_rectangle({3, -1}, {-2, 4});  // corners in any order
  CHECK(g::contains(rec, {0, 0}));
  CHECK(g::contains(rec, {3, 4}));
  CHECK_FALSE(g::contains(rec, {3.01, 0}));
  CHECK(g::centre(rec) == g::Vec2{0.5, 1.5});
  CHECK(g::bounding_box(rec) == g::Rect{{-2, -1}, {3, 4}});

  const g::Shape flat = g::make_triangle({0, 0}, {2, 2}, {4, 4});
  CHECK(g::contains(flat, {3, 3}));
  CHECK_FALSE(g::contains(flat, {3, 3.01}));
  CHECK_FALSE(g::contains(flat, {5, 5}));
  CHECK(g::centre(flat) == g::Vec2{2, 2});

  const g::Shape pt = g::make_point({1, 2});
  CHECK(g::contains(pt, {1, 2}));
  CHECK_FALSE(g::contains(pt, {1, 2.001}));
  CHECK(g::centre(pt) == g::Vec2{1, 2});

  const g::Shape plane = g::make_plane();
  CHECK(g::contains(plane, {1e9, -1e9}));
  CHECK(g::centre(plane) == g::Vec2{0, 0});
  CHECK(g::intersects(plane, g::Rect{{0, 0}, {1, 1}}));
}

TEST_CASE("intersects with the field", "[geometry]") {
  const g::LeagueProfile& p = g::profile(g::League::sim2d);
  const g::Rect field = g::field_rect(p);  // [-52.5, 52.5] x [-34, 34]

  CHECK(g::intersects(g::make_point({0, 0}), field));
  CHECK(g::intersects(g::make_point({52.5, 34}), field));
  CHECK_FALSE(g::intersects(g::make_point({60, 0}), field));

  CHECK(g::intersects(g::make_rectangle({50, 30}, {70, 50}), field));     // overlaps a corner
  CHECK(g::intersects(g::make_rectangle({-100, -100}, {100, 100}), field));  // holds the field
  CHECK(g::intersects(g::make_rectangle({-1, -1}, {1, 1}), field));        // inside it
  CHECK_FALSE(g::intersects(g::make_rectangle({53, -10}, {60, 10}), field));
  CHECK(g::intersects(g::make_rectangle({52.5, -10}, {60, 10}), field));   // touches the goal line
  // A thin triangle whose bounding box overlaps the field but which does not.
  CHECK_FALSE(g::intersects(g::make_triangle({50, 40}, {70, 40}, {70, 20}), field));
  CHECK(g::intersects(g::make_triangle({40, 35}, {70, 35}, {70, 0}), field));

  // Discs and rings.
  CHECK(g::intersects(g::make_arc({.centre = {0, 0}, .radius_large = 1}), field));
  CHECK(g::intersects(g::make_arc({.centre = {60, 0}, .radius_large = 8}), field));
  CHECK_FALSE(g::intersects(g::make_arc({.centre = {60, 0}, .radius_large = 7}), field));
  // A disc near the corner: the box around it overlaps the field, the disc does not.
  CHECK_FALSE(g::intersects(g::make_arc({.centre = {56, 38}, .radius_large = 5}), field));
  CHECK(g::intersects(g::make_arc({.centre = {56, 38}, .radius_large = 5.4}), field));
  // A ring whose hole holds the whole field.
  CHECK_FALSE(g::intersects(g::make_arc({.centre = {0, 0}, .radius_small = 70, .radius_large = 80}), field));
  CHECK(g::intersects(g::make_arc({.centre = {0, 0}, .radius_small = 60, .radius_large = 80}), field));
  // A ring crossing the field without any corner inside it.
  CHECK(g::intersects(g::make_arc({.centre = {0, 0}, .radius_small = 40, .radius_large = 41}), field));

  // Sectors.
  const g::Vec2 outside{70, 0};
  CHECK(g::intersects(g::make_arc({.centre = outside, .radius_large = 30, .angle_begin = 170, .angle_span = 20}),
                      field));
  CHECK_FALSE(g::intersects(
      g::make_arc({.centre = outside, .radius_large = 30, .angle_begin = -10, .angle_span = 20}), field));
  CHECK_FALSE(g::intersects(
      g::make_arc({.centre = outside, .radius_large = 15, .angle_begin = 170, .angle_span = 20}), field));
  // Unbounded: far away, pointing at the field or away from it.
  CHECK(g::intersects(g::make_arc({.centre = {1000, 0}, .radius_large = -1, .angle_begin = 179, .angle_span = 2}),
                      field));
  CHECK_FALSE(g::intersects(
      g::make_arc({.centre = {1000, 0}, .radius_large = -1, .angle_begin = 90, .angle_span = 45}), field));
  CHECK_FALSE(g::intersects(
      g::make_arc({.centre = {0, 0}, .radius_small = 100, .radius_large = -1}), field));
  // A narrow wedge that passes between corners: only its radial edges cross.
  CHECK(g::intersects(g::make_arc({.centre = {0, 100}, .radius_large = -1, .angle_begin = -91, .angle_span = 2}),
                      field));
  // A zero-span ray through the field.
  CHECK(g::intersects(g::make_arc({.centre = {0, 100}, .radius_large = 200, .angle_begin = -90, .angle_span = 0}),
                      field));

  // Named regions always meet the field; the margin box as the linter uses it.
  const g::Rect surface = g::surface_rect(p);
  CHECK(g::intersects(g::make_point({55, 0}), surface));
  CHECK_FALSE(g::intersects(g::make_point({58, 0}), surface));
}

TEST_CASE("bounding boxes of arcs", "[geometry]") {
  const auto box = g::bounding_box(g::make_arc({.centre = {1, 2}, .radius_large = 3}));
  REQUIRE(box.has_value());
  CHECK(box->min.x == Approx(-2));
  CHECK(box->max.x == Approx(4));
  CHECK(box->min.y == Approx(-1));
  CHECK(box->max.y == Approx(5));
  // The quarter towards +x and +y (our right): [0, 90].
  const auto q = g::bounding_box(
      g::make_arc({.centre = {0, 0}, .radius_small = 1, .radius_large = 2, .angle_begin = 0, .angle_span = 90}));
  REQUIRE(q.has_value());
  CHECK(q->min.x == Approx(0).margin(1e-12));
  CHECK(q->min.y == Approx(0).margin(1e-12));
  CHECK(q->max.x == Approx(2));
  CHECK(q->max.y == Approx(2));
  const auto plane = g::bounding_box(g::make_plane());
  REQUIRE(plane.has_value());
  CHECK(plane->max.x == std::numeric_limits<double>::infinity());
}

TEST_CASE("start message sizes and spellings", "[geometry]") {
  const std::array<int, 3> jerseys = {10, 7, 11};
  CHECK(g::format_start_message(0, {}, jerseys) == "S0 10 7 11");
  CHECK(g::format_compact_start_message(0, jerseys) == "S000a7b");
  CHECK(g::format_compact_start_message(-7, std::array<int, 2>{1, 9}) == "S-0719");
  CHECK(g::format_compact_start_message(123, std::array<int, 1>{11}) == "S123b");
  CHECK_FALSE(g::format_compact_start_message(1000, jerseys).has_value());
  CHECK_FALSE(g::format_compact_start_message(-100, jerseys).has_value());
  CHECK_FALSE(g::format_compact_start_message(1, std::array<int, 1>{12}).has_value());
  CHECK_FALSE(g::format_compact_start_message(1, std::array<int, 1>{0}).has_value());
  for (int j = 1; j <= 11; ++j) CHECK(g::parse_compact_jersey(*g::compact_jersey(j)) == j);
  CHECK_FALSE(g::parse_compact_jersey('c').has_value());
  CHECK_FALSE(g::parse_compact_jersey('0').has_value());

  CHECK(g::format_decimal_argument(10.0) == "10");
  CHECK(g::format_decimal_argument(-52.5) == "-52.5");
  CHECK(g::format_decimal_argument(-0.01) == "0");
  CHECK(g::format_decimal_argument(3.14159) == "3.1");
  CHECK(g::format_point_argument({-52.5, 34}) == "-52.5 34");
  const std::array<std::string, 2> args = {g::format_integer_argument(3), g::format_point_argument({1, -2})};
  CHECK(g::format_start_message(4, args, std::array<int, 1>{6}) == "S4 3 1 -2 6");

  // No parameters, three roles: "S0 11 11 11" is 11 characters, one too many
  // for the 2D say budget, so 2D falls back to the compact form.
  const auto three = g::start_message_size(0, {}, 3);
  CHECK(three.full == 11);
  CHECK(three.compact == 7);
  CHECK(three.compact_id_fits);
  CHECK_FALSE(three.compact_drops_parameters);
  CHECK(g::choose_start_form(three, g::profile(g::League::sim2d)) == g::StartForm::compact);
  CHECK(g::choose_start_form(three, g::profile(g::League::sim3d)) == g::StartForm::compact);  // no spaces in 3D
  CHECK(g::choose_start_form(three, g::profile(g::League::spl)) == g::StartForm::full);
  CHECK(g::choose_start_form(three, g::profile(g::League::msl)) == g::StartForm::full);
  const auto two = g::start_message_size(5, {}, 2);
  CHECK(two.full == 8);
  CHECK(g::choose_start_form(two, g::profile(g::League::sim2d)) == g::StartForm::full);

  // Worst cases per parameter kind, and the worst-case example has the size.
  const std::array<g::ArgumentKind, 4> kinds = {g::ArgumentKind::integer, g::ArgumentKind::decimal,
                                                g::ArgumentKind::point, g::ArgumentKind::region};
  const auto all = g::start_message_size(-12, kinds, 4);
  CHECK(all.full == 4 + (1 + 2) + (1 + 6) + (1 + 13) + (1 + 18) + 4 * 3);
  CHECK(all.compact == 1 + 3 + 4);
  CHECK(all.compact_drops_parameters);
  CHECK(g::worst_case_start_message(-12, kinds, 4).size() == all.full);
  CHECK(g::worst_case_start_message(0, {}, 3) == "S0 11 11 11");
  CHECK(g::choose_start_form(all, g::profile(g::League::spl)) == g::StartForm::full);
  CHECK(g::choose_start_form(all, g::profile(g::League::sim2d)) == g::StartForm::compact);

  // 7..11 roles: the packed compact form, 9 characters for any count.
  for (std::size_t k = 7; k <= 11; ++k) {
    const auto packed = g::start_message_size(1, {}, k);
    CHECK(packed.compact_packed);
    CHECK(packed.compact == 9);
    CHECK(g::choose_start_form(packed, g::profile(g::League::sim2d)) == g::StartForm::compact);
  }
  CHECK_FALSE(g::start_message_size(1, {}, 6).compact_packed);
  CHECK(g::start_message_size(1, {}, 6).compact == 10);
  // More entries than a team has players: no packed form, and no 2D form at all.
  const auto crowd = g::start_message_size(1, {}, 12);
  CHECK_FALSE(crowd.compact_packed);
  CHECK(crowd.compact == 16);
  CHECK(g::choose_start_form(crowd, g::profile(g::League::sim2d)) == g::StartForm::none);
  CHECK(g::choose_start_form(crowd, g::profile(g::League::sim3d)) == g::StartForm::compact);
  // An id beyond three characters has no packed form either.
  CHECK_FALSE(g::start_message_size(1234, {}, 8).compact_packed);
  const auto big = g::start_message_size(1234, {}, 1);
  CHECK_FALSE(big.compact_id_fits);
  CHECK(big.full == 8);
  CHECK(g::choose_start_form(big, g::profile(g::League::sim2d)) == g::StartForm::full);
  CHECK(g::choose_start_form(g::start_message_size(1234, {}, 2), g::profile(g::League::sim2d)) ==
        g::StartForm::none);
}

#endif  // __has_include(<setplay/geometry/geometry.hpp>)
