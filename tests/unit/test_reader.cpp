#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "setplay/frontend/read.hpp"

using namespace setplay;

namespace {
struct Read {
  SourceManager sources;
  DiagnosticEngine diags;
  ir::Playbook book;
  std::vector<std::string> codes() const {
    std::vector<std::string> out;
    for (const auto& d : diags.diagnostics()) out.emplace_back(d.code());
    return out;
  }
};

std::unique_ptr<Read> read(std::string_view text) {
  auto r = std::make_unique<Read>();
  r->book = read_buffer(text, "t.setplay", r->sources, r->diags);
  return r;
}

constexpr std::string_view kMinimal =
    "(setplay :name s :players (list (playerRole :roleName a))\n"
    " :steps (seq (step :id 0 :participants (list a) :leadPlayer a :transitions (list (finish)))))";
}  // namespace

TEST_CASE("every example loads with no diagnostic", "[reader]") {
  for (const auto& entry : std::filesystem::directory_iterator(SETPLAY_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".setplay") continue;
    INFO(entry.path());
    SourceManager sources;
    DiagnosticEngine diags;
    auto book = read_file(entry.path().string(), sources, diags);
    REQUIRE(book.has_value());
    CHECK(diags.diagnostics().empty());
    CHECK_FALSE(book->setplays.empty());
  }
}

TEST_CASE("a minimal setplay becomes the expected IR", "[reader]") {
  auto r = read(kMinimal);
  REQUIRE(r->codes().empty());
  REQUIRE(r->book.setplays.size() == 1);
  const ir::Setplay& sp = r->book.setplays[0];
  CHECK(sp.name == "s");
  CHECK_FALSE(sp.id.has_value());
  REQUIRE(sp.players.items.size() == 1);
  CHECK(std::get<ir::RoleRef>(sp.players.items[0].value).name == "a");
  CHECK_FALSE(std::get<ir::RoleRef>(sp.players.items[0].value).bare);
  REQUIRE(sp.steps.size() == 1);
  CHECK(sp.steps[0].id.value == 0);
  CHECK(std::holds_alternative<ir::Finish>(sp.steps[0].transitions.at(0).value));
  CHECK(sp.range.begin == 0);
}

TEST_CASE("keyword arguments in any order give the same IR", "[reader]") {
  auto a = read("(setplay :name s :id 3 :players 1 :steps (seq (step :id 0 :participants 1 :leadPlayer 1 "
                ":transitions (list))))");
  auto b = read("(setplay :steps (seq (step :transitions (list) :leadPlayer 1 :participants 1 :id 0)) "
                ":players 1 :id 3 :name s)");
  REQUIRE(a->codes().empty());
  REQUIRE(b->codes().empty());
  CHECK(b->book.setplays[0].id->value == 3);
  CHECK(b->book.setplays[0].steps[0].participants.size() == 1);
  // The order is recorded for `--compat libsetplay`.
  CHECK(a->book.setplays[0].spelling.size() == 2);  // two lists written without `(list`
  bool misordered = false;
  for (const auto& n : b->book.setplays[0].spelling) {
    misordered = misordered || n.kind == ir::SpellingNote::Kind::key_out_of_order;
  }
  CHECK(misordered);
}

TEST_CASE("a single element stands for a list", "[reader]") {
  auto r = read(
      "(setplay :name s :players (playerRole :roleName a) :steps (seq (step :id 0 :participants a "
      ":leadPlayer a :transitions (nextStep :id 0 :directives (do :players a :actions (shoot))))))");
  REQUIRE(r->codes().empty());
  const auto& sp = r->book.setplays[0];
  CHECK(sp.players.bare_single);
  const auto& next = std::get<ir::NextStep>(sp.steps[0].transitions.at(0).value);
  REQUIRE(next.directives.has_value());
  CHECK(next.directives->bare_single);
  CHECK(next.directives->items.at(0).actions.bare_single);
}

TEST_CASE("points, regions and parameters", "[reader]") {
  auto r = read(
      "(setplay :name s :parameters (list (decimal :name d) (ptVar :name p) (regVar :name r))\n"
      " :players (list (playerRole :roleName a))\n"
      " :steps (seq (step :id 0 :participants (list (at a (+ (pt :x d :y -3.5) (ptRel :x 1 :y 2 :pt (pt ball))))"
      " (at 7 r) (at (player :team our :number 6) (arc :center p :radius_large -1)))\n"
      " :leadPlayer a :transitions (list (finish :condition (bpos :region (regNamed :name sl_1)))))))");
  REQUIRE(r->codes().empty());
  const auto& sp = r->book.setplays[0];
  REQUIRE(sp.parameters.size() == 3);
  CHECK(sp.parameters[1].type == ir::ParamType::point);
  const auto& parts = sp.steps[0].participants;
  REQUIRE(parts.size() == 3);
  const auto& sum = std::get<ir::PtSum>(std::get<ir::Point>(parts[0].at->value).value);
  const auto& fixed = std::get<ir::PtFixed>(sum.lhs->value);
  CHECK(std::get<ir::Box<ir::ParamRef>>(fixed.x.value)->name == "d");
  CHECK(std::get<ir::Number>(fixed.y.value).value == -3.5);
  CHECK(std::holds_alternative<ir::PtBall>(std::get<ir::PtRel>(sum.rhs->value).base->value));
  CHECK(std::get<ir::FixedPlayer>(parts[1].player.value).bare);
  CHECK(std::get<ir::ParamRef>(parts[1].at->value).name == "r");
  const auto& arc = *std::get<ir::Box<ir::Arc>>(parts[2].at->value);
  CHECK(std::get<ir::Number>(arc.radius_large.value).value == -1);
  CHECK(std::get<ir::FixedPlayer>(parts[2].player.value).number == 6);
}

TEST_CASE("comments attach to the next form, or to the enclosing one", "[reader]") {
  auto r = read("; the play\n(setplay :name s\n ; roles\n :players 1\n :steps (seq\n ; kick\n (step :id 0 "
                ":participants 1 :leadPlayer 1 :transitions (list (finish)) ; inside\n)))\n; trailing\n");
  REQUIRE(r->codes().empty());
  const auto& sp = r->book.setplays[0];
  CHECK(sp.comments == ir::Comments{" the play", " roles"});
  CHECK(sp.steps[0].comments == ir::Comments{" kick", " inside"});
  CHECK(r->book.trailing_comments == ir::Comments{" trailing"});
}

TEST_CASE("several setplays per file, and an empty file", "[reader]") {
  std::string two = std::string(kMinimal) + "\n" + std::string(kMinimal);
  CHECK(read(two)->book.setplays.size() == 2);
  auto empty = read("  ; nothing here\n");
  CHECK(empty->codes().empty());
  CHECK(empty->book.setplays.empty());
}

TEST_CASE("every value error is reported with its code", "[reader]") {
  auto with = [](std::string_view from, std::string_view to) {
    std::string text(kMinimal);
    text.replace(text.find(from), from.size(), to);
    return read(text)->codes();
  };
  CHECK(with(":id 0", ":id -1") == std::vector<std::string>{"SP0201"});
  CHECK(with(":id 0", ":id 1.5") == std::vector<std::string>{"SP0202"});
  CHECK(with(":id 0", ":id 0 :waitTime -2") == std::vector<std::string>{"SP0201"});
  CHECK(with("(finish)", "(finish :condition (playm corner_our))") == std::vector<std::string>{"SP0203"});
  CHECK(with("(list a)", "(list (player :team ours :number 3))") == std::vector<std::string>{"SP0204"});
  CHECK(with("(list a)", "(list 12)") == std::vector<std::string>{"SP0201"});
  CHECK(with("(list a)", "(list)") == std::vector<std::string>{"SP0206"});
  CHECK(with("(finish)", "(finish :directives (do :players a :actions (bto :region (pt ball) :type medium)))") ==
        std::vector<std::string>{"SP0205"});
  CHECK(with("(finish)", "(finish :condition (bpos :region 5))") == std::vector<std::string>{"SP0110"});
  CHECK(with("(finish)", "(finish :condition (time ~ 5))") == std::vector<std::string>{"SP0003"});
  CHECK(with("(finish)", "(finish :condition (time =< 5))") == std::vector<std::string>{"SP0208"});
  CHECK(with(":name s", ":name s :name t") == std::vector<std::string>{"SP0107"});
  CHECK(with(":leadPlayer a", "") == std::vector<std::string>{"SP0106"});
  CHECK(with("(finish)", "(finish :condition (shoot))") == std::vector<std::string>{"SP0110"});
  CHECK(with("(finish)", "(finish :condition (bownr :players a))") == std::vector<std::string>{"SP0104"});
  CHECK(with("(finish)", "(finish :condition (not))") == std::vector<std::string>{"SP0112"});
  CHECK(with(":name s", ":name s :invertible yes") == std::vector<std::string>{"SP0207"});
  CHECK(with(":name s", ":name \"s\"") == std::vector<std::string>{"SP0004"});
  CHECK(with("(finish)", "(finish :directives (do :players a :actions (bto :region (pt ball) :players a)))") ==
        std::vector<std::string>{"SP0115"});
}
