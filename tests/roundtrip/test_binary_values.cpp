// The binary decoder refuses the values the text readers refuse
// (frontend/common/value_limits.hpp), so that every file it accepts has a
// canonical text that reads back. Each case takes a valid playbook, breaks one
// rule in its IR, and checks both sides of the promise: the text of that IR is
// refused by the s-expression reader, and its binary (the encoder does not
// check these rules) is refused by the decoder with SP0406 and a message
// naming the value.
#include <catch2/catch.hpp>

#include <cstdint>
#include <functional>
#include <limits>

#include "roundtrip_support.hpp"
#include "setplay/backends/binary_writer.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/embedded/reader.hpp"
#include "setplay/frontend/read_binary.hpp"

using namespace setplay;
using namespace setplay::testing;

namespace {

// One step, one role; a `finish` guarded by `(and (time > 5) (ppos ...))`
// that tells `a` to `(seq (shoot))`.
constexpr const char* kBase = R"((setplay :name t :id 3 :players (list (playerRole :roleName a))
  :steps (seq (step :id 0 :waitTime 3 :abortTime 9 :leadPlayer a :participants (list (at a (pt :x 5 :y 7)))
    :transitions (list
      (nextStep :id 0 :condition (and (time > 5) (ppos :players (list a) :min 1 :max 2 :region (pt ball))))
      (finish :condition (goal_diff > -2)
        :directives (list (do :players (list a) :actions (list (seq (shoot)))))))))))";

ir::Setplay& setplay_of(ir::Playbook& pb) { return pb.setplays.at(0); }
ir::Step& step_of(ir::Playbook& pb) { return setplay_of(pb).steps.at(0); }
ir::NextStep& next_of(ir::Playbook& pb) { return std::get<ir::NextStep>(step_of(pb).transitions.at(0).value); }
ir::Finish& finish_of(ir::Playbook& pb) { return std::get<ir::Finish>(step_of(pb).transitions.at(1).value); }
ir::CondAnd& and_of(ir::Playbook& pb) { return std::get<ir::CondAnd>(next_of(pb).condition->value); }
ir::CondPlayerPos& ppos_of(ir::Playbook& pb) {
  return *std::get<ir::Box<ir::CondPlayerPos>>(and_of(pb).operands.at(1).value);
}
ir::Directive& directive_of(ir::Playbook& pb) { return finish_of(pb).directives->items.at(0); }

struct Case {
  const char* rule;
  std::function<void(ir::Playbook&)> breaks;
  const char* message;  // what the decoder says
};

const Case kCases[] = {
    {"setplay id above 2^31-1", [](ir::Playbook& pb) { setplay_of(pb).id->value = std::int64_t{1} << 31; },
     "invalid setplay id: 2147483648 is not in 0..2147483647"},
    {"step id above 2^31-1", [](ir::Playbook& pb) { step_of(pb).id.value = std::int64_t{1} << 31; },
     "invalid step id: 2147483648 is not in 0..2147483647"},
    {"nextStep target above 2^31-1", [](ir::Playbook& pb) { next_of(pb).step.value = std::int64_t{1} << 40; },
     "invalid `nextStep` id: 1099511627776 is not in 0..2147483647"},
    {"negative waitTime", [](ir::Playbook& pb) { step_of(pb).wait_time->value = -1.5; },
     "invalid `:waitTime`: -1.5 is negative"},
    {"negative abortTime", [](ir::Playbook& pb) { step_of(pb).abort_time->value = -0.1; },
     "invalid `:abortTime`: -0.1 is negative"},
    {"jersey number 12",
     [](ir::Playbook& pb) { step_of(pb).lead_player.value = ir::FixedPlayer{ir::Team::opp, 12, false, {}}; },
     "invalid player: number 12 is not in 0..11"},
    {"ppos :min 12", [](ir::Playbook& pb) { std::get<ir::Integer>(ppos_of(pb).min->value).value = 12; },
     "invalid `ppos :min`: 12 is not in 0..11"},
    {"ppos :max -1", [](ir::Playbook& pb) { std::get<ir::Integer>(ppos_of(pb).max->value).value = -1; },
     "invalid `ppos :max`: -1 is not in 0..11"},
    // A negative time is legal (the original library reads any int there;
    // docs/language-decisions.md): past 32 bits it is not.
    {"time past 2^31-1",
     [](ir::Playbook& pb) { std::get<ir::CondTime>(and_of(pb).operands.at(0).value).value.value = std::int64_t{1} << 31; },
     "invalid `time` value: 2147483648 is not in -2147483648..2147483647"},
    {"goal_diff below -2^31",
     [](ir::Playbook& pb) {
       std::get<ir::CondGoalDiff>(finish_of(pb).condition->value).value.value = -(std::int64_t{1} << 31) - 1;
     },
     "invalid `goal_diff` value: -2147483649 is not in -2147483648..2147483647"},
    {"empty setplay players", [](ir::Playbook& pb) { setplay_of(pb).players.items.clear(); },
     "invalid player list: it is empty"},
    {"empty directive players", [](ir::Playbook& pb) { directive_of(pb).players.items.clear(); },
     "invalid player list: it is empty"},
    {"no steps", [](ir::Playbook& pb) { setplay_of(pb).steps.clear(); }, "invalid step list: it is empty"},
    {"no participants", [](ir::Playbook& pb) { step_of(pb).participants.clear(); },
     "invalid participant list: it is empty"},
    {"a directive without actions", [](ir::Playbook& pb) { directive_of(pb).actions.items.clear(); },
     "invalid directive: its action list is empty"},
    {"an empty seq",
     [](ir::Playbook& pb) { std::get<ir::ActSeq>(directive_of(pb).actions.items.at(0).value).actions.clear(); },
     "invalid `seq` action: it is empty"},
    {"an empty and", [](ir::Playbook& pb) { and_of(pb).operands.clear(); },
     "invalid `and`/`or` condition: it is empty"},
};

std::vector<Diagnostic> decode_diagnostics(const std::string& bytes) {
  SourceManager sources;
  DiagnosticEngine engine;
  FileId file = sources.add("test.spb", bytes);
  (void)read_binary(sources, file, engine);
  return engine.diagnostics();
}

std::string encode(const ir::Playbook& pb) {
  DiagnosticEngine engine;
  auto bytes = write_binary(pb, engine, BinaryWriteOptions{});
  INFO((engine.diagnostics().empty() ? std::string() : engine.diagnostics()[0].message));
  REQUIRE(bytes.has_value());
  return *bytes;
}

}  // namespace

TEST_CASE("the base playbook of the value-rule cases decodes clean", "[binary][values]") {
  ReadResult base = read_text(kBase, "base.setplay");
  REQUIRE(base.diagnostics.empty());
  CHECK(decode_diagnostics(encode(base.playbook)).empty());
}

TEST_CASE("the decoder refuses every value the text reader refuses", "[binary][values]") {
  for (const Case& c : kCases) {
    INFO(c.rule);
    ReadResult base = read_text(kBase, "base.setplay");
    REQUIRE(base.diagnostics.empty());
    ir::Playbook broken = std::move(base.playbook);
    c.breaks(broken);

    ReadResult text = read_text(write_sexpr(broken), "broken.setplay");
    CHECK(!text.diagnostics.empty());  // the rule is the text reader's

    std::vector<Diagnostic> ds = decode_diagnostics(encode(broken));
    REQUIRE(ds.size() == 1);
    CHECK(ds[0].code() == "SP0406");
    CHECK(ds[0].message == c.message);
    CHECK(ds[0].location.precision == Precision::byte_offset);
  }
}

TEST_CASE("the encoder refuses NaN and infinities", "[binary][values]") {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    ReadResult base = read_text(kBase, "base.setplay");
    REQUIRE(base.diagnostics.empty());
    step_of(base.playbook).wait_time->value = bad;
    DiagnosticEngine engine;
    CHECK(!write_binary(base.playbook, engine, BinaryWriteOptions{}).has_value());
    REQUIRE(engine.diagnostics().size() == 1);
    CHECK(engine.diagnostics()[0].code() == "SP0409");
    CHECK(engine.diagnostics()[0].message ==
          "cannot encode a number in the binary format: NaN and infinities are not Setplay numbers");
  }
}

TEST_CASE("both readers refuse a NaN in the file", "[binary][values][embedded]") {
  // One setplay whose participant stands at (pt :x NaN :y 7): tag F3 at 0x1f.
  const std::uint8_t nan_file[] = {
      0x89, 0x53, 0x50, 0x42, 0x01, 0x00, 0x00, 0x24, 0x01, 0x05, 0x02, 0x01, 0x61, 0x01, 0x74, 0x02,
      0x1b, 0x01, 0x19, 0x00, 0x01, 0x00, 0x01, 0x01, 0x13, 0x01, 0x00, 0x76, 0x01, 0x02, 0x01, 0xf3,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf8, 0x7f, 0x7e, 0x00, 0x01, 0x02, 0x42, 0x12, 0x8f, 0xbd};
  std::string bytes(reinterpret_cast<const char*>(nan_file), sizeof nan_file);
  std::vector<Diagnostic> ds = decode_diagnostics(bytes);
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].message == "invalid number: nan is not a Setplay number");
  CHECK(ds[0].location.range.begin == 0x1f);

  embedded::Playbook pb;
  CHECK(!pb.open(nan_file, sizeof nan_file));
  CHECK(pb.error().error == embedded::Error::bad_value);
  CHECK(pb.error().offset == 0x1f);
}
