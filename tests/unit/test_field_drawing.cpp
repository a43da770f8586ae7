// The field drawings (`render`): positions carried from step to step, the
// league's markings to scale, and clipping at the edge of the surface.
#include <cmath>
#include <regex>
#include <string>

#include <catch2/catch.hpp>

#include "field_scene.hpp"
#include "setplay/backends/svg_field_writer.hpp"
#include "setplay/frontend/read.hpp"

using namespace setplay;

namespace {

ir::Playbook read_text(const std::string& text) {
  SourceManager sources;
  DiagnosticEngine diags;
  auto book = read_buffer(text, "t", sources, diags);
  REQUIRE_FALSE(diags.has_errors());
  return book;
}

const field::PlacedPlayer& player(const field::Scene& scene, const std::string& name) {
  for (const auto& p : scene.players) {
    if (p.name == name) return p;
  }
  FAIL("no player " << name);
  return scene.players.front();
}

// Step 0 passes from a to b and sends c to (30, -10); step 1 has b dribble
// to a rectangle; steps 1 and 2 place nobody themselves.
const char* kPassAndMove = R"((setplay :name carry
  :players (list (playerRole :roleName a) (playerRole :roleName b) (playerRole :roleName c))
  :steps (seq
    (step :id 0 :participants (list (at a (pt :x 10 :y 0)) (at b (pt :x 20 :y 5)) (at c (pt :x 0 :y -10)))
      :leadPlayer a
      :transitions (list (nextStep :id 1 :directives (list
        (do :players a :actions (bto :players b))
        (do :players c :actions (pos :region (pt :x 30 :y -10)))))))
    (step :id 1 :participants (list a b c) :leadPlayer b
      :transitions (list (nextStep :id 2 :directives (list
        (do :players b :actions (dribble :region (rec :points (list (pt :x 36 :y 0) (pt :x 40 :y 4)))))))))
    (step :id 2 :participants (list a b c) :leadPlayer b :transitions (list (finish)))))
)";

}  // namespace

TEST_CASE("a pass gives the receiver the ball; a move and a dribble carry players forward", "[field]") {
  const auto book = read_text(kPassAndMove);
  const auto scenes = field::build_scenes(book.setplays.front(), geometry::profile(geometry::League::sim2d));
  REQUIRE(scenes.size() == 3);

  const field::Scene& one = scenes[1];
  // The receiver of the pass owns the ball; the passer stays where it was.
  REQUIRE(one.ball);
  CHECK(one.ball->x == Approx(20));
  CHECK(one.ball->y == Approx(5));
  CHECK(player(one, "a").at.x == Approx(10));
  CHECK_FALSE(player(one, "a").came_from);
  // c went to the target of its `pos`, with a trail from where it stood.
  const auto& c = player(one, "c");
  CHECK(c.at.x == Approx(30));
  CHECK(c.at.y == Approx(-10));
  CHECK(c.estimated);
  REQUIRE(c.came_from);
  CHECK(c.came_from->x == Approx(0));
  CHECK(c.came_from->y == Approx(-10));

  const field::Scene& two = scenes[2];
  // b dribbled to the rectangle's centre, and the ball went with it.
  const auto& b = player(two, "b");
  CHECK(b.at.x == Approx(38));
  CHECK(b.at.y == Approx(2));
  REQUIRE(b.came_from);
  CHECK(b.came_from->x == Approx(20));
  REQUIRE(two.ball);
  CHECK(two.ball->x == Approx(38));
  // c did not move again: it stays at (30, -10) with no new trail.
  CHECK(player(two, "c").at.x == Approx(30));
  CHECK_FALSE(player(two, "c").came_from);
}

TEST_CASE("what lies beyond the surface is clipped, with the range that placed it", "[field]") {
  const std::string text = R"((setplay :name clip :players (list (playerRole :roleName a) (playerRole :roleName b))
    :steps (seq (step :id 0 :participants (list (at a (pt :x 3 :y 1)) (at b (pt :x 52 :y 34))) :leadPlayer a
      :transitions (list (nextStep :id 1 :directives (do :players a :actions (bto :players b)))))
    (step :id 1 :participants (list a b) :leadPlayer b :transitions (list (finish)))))
)";
  const auto book = read_text(text);
  const auto& spl = geometry::profile(geometry::League::spl);
  const auto scenes = field::build_scenes(book.setplays.front(), spl);
  REQUIRE(scenes.size() == 2);
  // a (3, 1) is on the 9 x 6 m field; b (52, 34) is not, nor the pass to it.
  REQUIRE(scenes[0].players.size() == 1);
  CHECK(scenes[0].players[0].name == "a");
  CHECK(scenes[0].arrows.empty());
  REQUIRE(scenes[0].clipped.size() == 2);
  CHECK(scenes[0].clipped[0].what == "`b` at (52, 34)");
  CHECK(text.substr(scenes[0].clipped[0].range.begin, scenes[0].clipped[0].range.end - scenes[0].clipped[0].range.begin) ==
        "(pt :x 52 :y 34)");
  // The report names each source element once, over both steps.
  FieldDrawReport report;
  FieldDrawOptions options;
  options.league = geometry::League::spl;
  write_field_svg(book, options, &report);
  CHECK(report.clipped.size() == 2);
  CHECK(report.drawn == 2);  // a, twice
  // On the 2D field nothing is clipped.
  report = {};
  write_field_svg(book, {}, &report);
  CHECK(report.clipped.empty());
}

namespace {

double attr(const std::string& element, const std::string& name) {
  std::smatch m;
  REQUIRE(std::regex_search(element, m, std::regex(" " + name + "=\"([-0-9.]+)\"")));
  return std::stod(m[1]);
}

std::vector<std::string> elements(const std::string& svg, const std::string& cls) {
  std::vector<std::string> out;
  const std::regex re("<[a-z]+ class=\"" + cls + "\"[^>]*>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) out.push_back(it->str());
  return out;
}

}  // namespace

TEST_CASE("every league's markings are drawn to its numbers", "[field]") {
  const auto book = read_text(
      "(setplay :name m :players (playerRole :roleName a) :steps (seq (step :id 0 :participants a :leadPlayer a "
      ":transitions (list (finish)))))");
  for (geometry::League league : geometry::all_leagues()) {
    const auto& p = geometry::profile(league);
    CAPTURE(p.key);
    FieldDrawOptions options;
    options.league = league;
    options.full_field = true;
    const std::string svg = write_field_svg(book, options);
    // The touch lines give the scale and where the field is.
    const auto touch = elements(svg, "touch-lines");
    REQUIRE(touch.size() == 1);
    const double scale = attr(touch[0], "width") / p.field_length;
    const double left = attr(touch[0], "x"), top = attr(touch[0], "y");
    CHECK(attr(touch[0], "height") == Approx(p.field_width * scale).margin(0.02));
    const double mid_y = top + p.field_width / 2 * scale, right = left + p.field_length * scale;
    const double tol = 0.02;  // the SVG has two decimals

    const auto circle = elements(svg, "centre-circle");
    REQUIRE(circle.size() == 1);
    CHECK(attr(circle[0], "r") == Approx(p.centre_circle_radius * scale).margin(tol));

    auto boxes = [&](const std::string& cls, double depth, double width) {
      const auto found = elements(svg, cls);
      if (depth == 0) {
        CHECK(found.empty());
        return;
      }
      REQUIRE(found.size() == 2);
      for (const auto& e : found) {
        CHECK(attr(e, "width") == Approx(depth * scale).margin(tol));
        CHECK(attr(e, "height") == Approx(width * scale).margin(tol));
        CHECK(attr(e, "y") + attr(e, "height") / 2 == Approx(mid_y).margin(tol));
      }
      // One on each goal line.
      CHECK(attr(found[0], "x") == Approx(left).margin(tol));
      CHECK(attr(found[1], "x") + attr(found[1], "width") == Approx(right).margin(tol));
    };
    boxes("penalty-box", p.penalty_box_depth, p.penalty_box_width);
    boxes("goal-area", p.goal_area_depth, p.goal_area_width);
    const auto goals = elements(svg, "goal");
    REQUIRE(goals.size() == 2);
    for (const auto& g : goals) CHECK(attr(g, "height") == Approx(p.goal_width * scale).margin(tol));

    const auto spots = elements(svg, "penalty-spot");
    if (p.penalty_spot_distance == 0) {
      CHECK(spots.empty());
    } else {
      REQUIRE(spots.size() == 2);
      CHECK(attr(spots[0], "cx") - left == Approx(p.penalty_spot_distance * scale).margin(tol));
      CHECK(right - attr(spots[1], "cx") == Approx(p.penalty_spot_distance * scale).margin(tol));
      CHECK(attr(spots[0], "cy") == Approx(mid_y).margin(tol));
    }

    const auto arcs = elements(svg, "penalty-arc");
    if (p.penalty_arc_radius == 0) {
      CHECK(arcs.empty());
    } else {
      REQUIRE(arcs.size() == 2);
      // Each arc ends on the penalty box's line, its radius from the spot.
      std::smatch m;
      REQUIRE(std::regex_search(arcs[0], m, std::regex("d=\"M([-0-9.]+),([-0-9.]+) A([-0-9.]+)")));
      const double x = std::stod(m[1]), y = std::stod(m[2]);
      CHECK(std::stod(m[3]) == Approx(p.penalty_arc_radius * scale).margin(tol));
      CHECK(x - left == Approx(p.penalty_box_depth * scale).margin(tol));
      CHECK(std::hypot(x - attr(spots[0], "cx"), y - mid_y) == Approx(p.penalty_arc_radius * scale).margin(0.05));
    }

    const auto corners = elements(svg, "corner-arc");
    if (p.corner_arc_radius == 0) {
      CHECK(corners.empty());
    } else {
      REQUIRE(corners.size() == 4);
      for (const auto& c : corners) {
        std::smatch m;
        REQUIRE(std::regex_search(c, m, std::regex("d=\"M([-0-9.]+),([-0-9.]+) A([-0-9.]+)")));
        CHECK(std::stod(m[3]) == Approx(p.corner_arc_radius * scale).margin(tol));
        // Starts on a goal line, the radius from a corner.
        const double x = std::stod(m[1]), y = std::stod(m[2]);
        CHECK((std::abs(x - left) < tol || std::abs(x - right) < tol));
        const double from_corner = std::min(std::abs(y - top), std::abs(y - (top + p.field_width * scale)));
        CHECK(from_corner == Approx(p.corner_arc_radius * scale).margin(tol));
      }
    }
  }
}

TEST_CASE("opponents a condition places are drawn there; the others are listed", "[field]") {
  const auto book = read_text(R"((setplay :name opp :players (list (playerRole :roleName a))
    :steps (seq (step :id 0 :participants (list (at a (pt :x 30 :y 0))) :leadPlayer a
      :condition (and
        (ppos :players (player :team opp :number 0) :min 2 :max 3 :region (arc :center (pt :x 40 :y 10) :radius_large 3))
        (not (ppos :players (player :team opp :number 7) :min 1 :region (regNamed :name their_penalty_box)))
        (ppos :players (player :team opp :number 0) :max 1 :region (pt :x 20 :y 0)))
      :transitions (list (finish :directives (do :players a :actions (mark :players (player :team opp :number 9)))))))))");
  const auto scenes = field::build_scenes(book.setplays.front(), geometry::profile(geometry::League::sim2d));
  REQUIRE(scenes.size() == 1);
  const field::Scene& s = scenes[0];
  // `:min 2` of any opponent: two markers, within the arc.
  REQUIRE(s.opponents.size() == 2);
  for (const auto& o : s.opponents) {
    CHECK(o.name == "any opp");
    CHECK(std::hypot(o.at.x - 40, o.at.y - 10) <= 3);
  }
  CHECK(s.opponents[0].at.x != Approx(s.opponents[1].at.x));
  const std::vector<std::string> listed = {"not opp #7: 1 or more in their_penalty_box", "any opp: 0..1 in (20,0)",
                                           "opp #9: marked by a"};
  CHECK(s.opponents_listed == listed);
}
