// The message codecs (docs/runtime.md §7): round trips, agreement with
// geometry's start-message sizes, and hostile input.
#include <catch2/catch.hpp>

#include <random>

#include "../runtime/support.hpp"
#include "setplay/geometry/messages.hpp"
#include "setplay/runtime/message.hpp"

using namespace setplay;
using runtime::Message;
using runtime::MessageKind;

namespace {

runtime::ParamValue decimal(double d) {
  runtime::ParamValue v;
  v.type = ir::ParamType::decimal;
  v.decimal = d;
  return v;
}

}  // namespace

TEST_CASE("the text form writes the paper's messages", "[runtime][codec]") {
  const std::uint8_t fig10[] = {10, 7, 11};
  CHECK(runtime::encode_text(runtime::start_message(0, fig10, {}))->view() == "S0 10 7 11");
  CHECK(runtime::encode_text(runtime::step_message(1, 2))->view() == "1 2");
  CHECK(runtime::encode_text(runtime::step_message(3, -1))->view() == "3 -1");
  CHECK(runtime::encode_text(runtime::end_message(true))->view() == "-1 1");
  CHECK(runtime::encode_text(runtime::end_message(false))->view() == "-1 -1");
}

TEST_CASE("text messages round-trip, parameters losslessly", "[runtime][codec]") {
  const ir::ParamType types[] = {ir::ParamType::decimal, ir::ParamType::integer, ir::ParamType::point,
                                 ir::ParamType::region};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-60, 60);
  for (int i = 0; i < 500; ++i) {
    runtime::ParamValue p[4];
    p[0] = decimal(coordinate(rng));
    p[1].type = ir::ParamType::integer;
    p[1].integer = static_cast<std::int64_t>(rng() % 23) - 11;
    p[2].type = ir::ParamType::point;
    p[2].point = {coordinate(rng), coordinate(rng)};
    p[3].type = ir::ParamType::region;
    p[3].region = static_cast<std::uint8_t>(rng() % 37);
    const std::uint8_t jerseys[] = {static_cast<std::uint8_t>(1 + rng() % 11), 5, 3};
    const Message m = runtime::start_message(-40, jerseys, p);
    const auto text = runtime::encode_text(m);
    REQUIRE(text);
    const runtime::Signature sig{-40, types, 3};
    const auto back = runtime::decode_text(text->view(), sig);
    REQUIRE(back);
    CHECK(back->kind == MessageKind::start);
    CHECK(back->jerseys == m.jerseys);
    for (int k = 0; k < 4; ++k) CHECK(back->parameters[static_cast<std::size_t>(k)] == p[k]);  // bit for bit
  }
  const auto tenth = runtime::encode_text(runtime::start_message(0, {}, std::vector{decimal(0.1)}));
  CHECK(tenth->view() == "S0 0.1");  // not rounded to an integer (LANGUAGE.md §12)
  for (const auto& [a, b] : {std::pair{0, 1}, {12, -1}, {999, 3}}) {
    const auto text = runtime::encode_text(runtime::step_message(a, b));
    const auto back = runtime::decode_text(text->view(), {});
    REQUIRE(back);
    CHECK(back->current == a);
    CHECK(back->next == b);
  }
}

TEST_CASE("the compact start agrees with geometry byte for byte", "[runtime][codec]") {
  // Every example setplay, every id the compact form can carry at its edges.
  for (const char* file : {"fig10-simpleCorner.setplay", "fig11-playOnCambadaLeft.setplay", "playon-one-two.setplay",
                           "corner-short.setplay", "kickoff-wing-switch.setplay", "defend-opp-corner.setplay"}) {
    const ir::Setplay sp = test::load_setplay(file);
    const std::size_t entries = sp.players.items.size();
    std::vector<int> jerseys;
    std::vector<std::uint8_t> bytes;
    for (std::size_t i = 0; i < entries; ++i) {
      jerseys.push_back(static_cast<int>(2 + i));
      bytes.push_back(static_cast<std::uint8_t>(2 + i));
    }
    for (const std::int64_t id : {std::int64_t{0}, std::int64_t{7}, std::int64_t{-7}, std::int64_t{999}, std::int64_t{-99},
                                  sp.id ? sp.id->value : 0}) {
      INFO(file << " id " << id);
      if (entries > 6) {
        // 7..11 entries: packed into 9 characters, the size geometry counts (docs/runtime.md §7.2).
        CHECK(geometry::start_message_size(id, {}, entries).compact_packed);
        CHECK(runtime::encode_compact_start(id, bytes)->size == geometry::start_message_size(id, {}, entries).compact);
        continue;
      }
      const auto ours = runtime::encode_compact_start(id, bytes);
      const auto theirs = geometry::format_compact_start_message(id, jerseys);
      REQUIRE(ours);
      REQUIRE(theirs);
      CHECK(ours->view() == *theirs);
      CHECK(ours->size == geometry::start_message_size(id, {}, entries).compact);
      // And the full form: geometry's spelling, within its worst case.
      const auto full = runtime::encode_text(runtime::start_message(id, bytes, {}));
      std::vector<std::string> none;
      CHECK(full->view() == geometry::format_start_message(id, none, jerseys));
      CHECK(full->size <= geometry::start_message_size(id, {}, entries).full);
    }
  }
}

TEST_CASE("the compact start packs up to 11 roles into 10 characters", "[runtime][codec]") {
  std::mt19937_64 rng(11);
  for (std::size_t k = 0; k <= 11; ++k) {
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<std::uint8_t> all = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
      std::shuffle(all.begin(), all.end(), rng);
      const std::vector<std::uint8_t> jerseys(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k));
      const auto text = runtime::encode_compact_start(123, jerseys);
      REQUIRE(text);
      CHECK(text->size <= 10);
      CHECK(text->size == geometry::start_message_size(123, {}, k).compact);  // lint's budget check counts the same
      for (const char c : text->view()) CHECK(std::isalnum(static_cast<unsigned char>(c)));
      const auto back = runtime::decode_compact(text->view(), runtime::Signature{123, {}, k});
      REQUIRE(back);
      CHECK(std::equal(jerseys.begin(), jerseys.end(), back->jerseys.begin()));
    }
  }
  // The largest rank, 11 jerseys in reverse order, still fits 5 digits.
  const std::vector<std::uint8_t> reverse = {11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  CHECK(runtime::encode_compact_start(0, reverse)->size == 9);
}

TEST_CASE("compact parameters go in as many messages as they need", "[runtime][codec]") {
  const ir::ParamType types[] = {ir::ParamType::point, ir::ParamType::decimal};
  runtime::ParamValue point;
  point.type = ir::ParamType::point;
  point.point = {-52.5, 33.123456789};
  std::array<runtime::MessageText, 10> out{};
  const std::size_t n = runtime::encode_compact_parameter(0, point, out);
  CHECK(n == 3);  // "-52.5 33.123456789" is 18 characters, 6 a message
  std::string assembled;
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(out[i].size <= 10);
    const auto m = runtime::decode_compact(out[i].view(), runtime::Signature{0, types, 2});
    REQUIRE(m);
    CHECK(m->kind == MessageKind::parameter);
    CHECK(m->chunk == i);
    CHECK(m->chunks == n);
    assembled += std::string(m->chunk_text.view());
  }
  CHECK(runtime::parse_value(assembled, ir::ParamType::point) == point);
  CHECK(runtime::encode_compact_parameter(1, decimal(-52.5), out) == 1);
  CHECK(out[0].view() == "A101-52.5");
}

TEST_CASE("hostile messages decode to nothing, never crash", "[runtime][codec][hostile]") {
  const ir::ParamType types[] = {ir::ParamType::decimal};
  const runtime::Signature sig{5, types, 3};
  for (const std::string_view bad :
       {"", " ", "S", "S5", "S5 1 2 3", "S5 1.5 2 3 12", "S5 1.5 2 3 0", "S5 nan 2 3 4", "S5 inf 2 3 4", "S5 1e999 2 3 4",
        "S6 1.5 2 3 4", "S5  1.5 2 3 4", "S5 1.5 2 3 4 ", "1", "1 2 3", "-1 0", "-1 2", "-2 1", "1 -2", "a b", "1 2x",
        "99999999999999999999 1", "1 99999999999999999999", "A", "A0", "A00", "A0101234567", "AZ01x", "A011x", "P005",
        "P005zzzzz", "P005ZZZZZ", "S0051c3", "S0051234", "\x01\x02", "1\t2", "1\n2", "S5 0x10 2 3 4"}) {
    INFO(bad);
    CHECK_FALSE(runtime::decode_compact(bad, sig));
    CHECK_FALSE(runtime::decode_text(bad, sig));
  }
  CHECK_FALSE(runtime::decode_text(std::string(256, '1'), sig));
  CHECK_FALSE(runtime::decode_text("-0 1", sig));
  CHECK_FALSE(runtime::decode_text("01 2", sig));
  const std::string nul("1\0 2", 4);
  CHECK_FALSE(runtime::decode_compact(nul, sig));
  CHECK(runtime::is_start_of_other("S6 1.5 2 3 4", 5));
  CHECK_FALSE(runtime::is_start_of_other("S5 1.5 2 3 4", 5));
}
