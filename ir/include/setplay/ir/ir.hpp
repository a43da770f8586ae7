// The typed IR of a Setplay playbook: one node type per construct of
// docs/language.md §3-§9. Every frontend produces it, every pass and backend
// consumes it. Nodes are plain values; every node a diagnostic can blame
// carries its source range (byte offsets into the file the playbook came from).
//
// Names of roles and parameters stay names here: nothing binds them; the
// semantic passes look them up by name in the setplay's declarations. A node the reader could only partly build is kept and marked
// `has_errors`, so later passes skip it instead of reporting again.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "setplay/diagnostics/source.hpp"
#include "setplay/ir/box.hpp"
#include "setplay/ir/play_mode.hpp"
#include "setplay/ir/visit.hpp"

namespace setplay::ir {

// `;` line comments that stood before a node, without the `;`, one per line.
using Comments = std::vector<std::string>;

// ---------------------------------------------------------------- scalars

// A number as written. Its canonical spelling is the shortest text that reads
// back as the same double (see docs/language-decisions.md).
struct Number {
  double value = 0;
  SourceRange range;
};

// An integer-valued field (ids, jersey numbers, counts).
struct Integer {
  std::int64_t value = 0;
  SourceRange range;
};

enum class ParamType : std::uint8_t { integer, decimal, point, region };

// A use of a parameter: a bare name (`type` unknown until resolved) or the
// inline declaration form, e.g. `(decimal :name d)`.
struct ParamRef {
  std::string name;
  std::optional<ParamType> written_type;
  SourceRange range;
};

// A decimal or a decimal parameter. Numbers are far more common, so the
// parameter is boxed: a DecimalValue is 32 bytes instead of 64.
struct DecimalValue {
  std::variant<Number, Box<ParamRef>> value;
  SourceRange range;
};

// An integer or an integer parameter (`ppos :min/:max`).
struct IntegerValue {
  std::variant<Integer, Box<ParamRef>> value;
  SourceRange range;
};

// ---------------------------------------------------------------- players

enum class Team : std::uint8_t { our, opp, any };

// A role by name: `(playerRole :roleName R)` or the bare name `R`.
struct RoleRef {
  std::string name;
  bool bare = false;
  SourceRange range;
};

// `(player :team T :number N)` or a bare integer N (our player N). 0 = any.
struct FixedPlayer {
  Team team = Team::our;
  std::int64_t number = 0;
  bool bare = false;
  SourceRange range;
};

struct PlayerRef {
  std::variant<RoleRef, FixedPlayer> value;
  SourceRange range;
};

// One reference or `(list REF...)`; `bare_single` when written without `list`.
struct PlayerList {
  std::vector<PlayerRef> items;
  bool bare_single = false;
  SourceRange range;
};

// ---------------------------------------------------------------- points

struct Point;

struct PtFixed {  // (pt :x D :y D)
  DecimalValue x, y;
};
struct PtBall {};  // (pt ball)
struct PtPlayer {  // (pt :player REF)
  PlayerRef player;
};
struct PtRel {  // (ptRel :x D :y D :pt P)
  DecimalValue x, y;
  Box<Point> base;
};
struct PtSum {  // (+ P P)
  Box<Point> lhs, rhs;
};

struct Point {
  std::variant<PtFixed, PtBall, PtPlayer, PtRel, PtSum, ParamRef> value;
  SourceRange range;
};

// ---------------------------------------------------------------- regions

struct RegNamed {  // (regNamed :name N)
  std::string name;
  SourceRange name_range;
};
struct Arc {  // (arc :center P [:radius_small D] :radius_large D [:angle_begin D] [:angle_span D])
  Point center;
  std::optional<DecimalValue> radius_small;
  DecimalValue radius_large;
  std::optional<DecimalValue> angle_begin;
  std::optional<DecimalValue> angle_span;
};
struct Triang {  // (triang :points (list P P P))
  std::array<Point, 3> points;
};
struct Rec {  // (rec :points (list P P))
  std::array<Point, 2> points;
};

// A point is a region. A bare name or `(regVar :name N)` is a ParamRef here.
// The shapes made of several points are boxed, so that a Region is the size
// of a Point (visit them with ir::visit / ir::get_if, see visit.hpp).
struct Region {
  std::variant<Point, RegNamed, Box<Arc>, Box<Triang>, Box<Rec>, ParamRef> value;
  SourceRange range;
};

// ---------------------------------------------------------------- actions

struct Action;

enum class KickType : std::uint8_t { normal, fast, slow };

struct ActPos { Region region; };
struct ActBto {  // (bto :region R | :players PL [:type T])
  std::variant<Region, PlayerList> target;
  std::optional<KickType> type;
};
struct ActMark { PlayerList players; };
struct ActMarkLine { std::variant<PlayerList, Region> target; };  // markl
struct ActOline { Region region; };
struct ActClear { Region region; };
struct ActDribble { Region region; };
struct ActShoot {};
struct ActHold {};
struct ActIntercept {};
struct ActStop {};
struct ActMarkGoal {};
struct ActReceiveBall {};
struct ActTackle { PlayerList players; };

struct ObjBall {};
struct ObjOppGoal {};
struct ObjOwnGoal {};
struct Object {
  std::variant<ObjBall, ObjOppGoal, ObjOwnGoal, PlayerRef> value;
  SourceRange range;
};
struct ActAttentionTo { std::variant<Region, Object> target; };
struct ActMoveToOffsideLine { DecimalValue y; };  // moveToOffSideLine
struct ActSeq { std::vector<Action> actions; };

struct Action {
  std::variant<ActPos, ActBto, ActMark, ActMarkLine, ActOline, ActClear, ActDribble, ActShoot,
               ActHold, ActIntercept, ActStop, ActMarkGoal, ActReceiveBall, ActTackle,
               ActAttentionTo, ActMoveToOffsideLine, ActSeq>
      value;
  SourceRange range;
  Comments comments;
};

struct ActionList {
  std::vector<Action> items;
  bool bare_single = false;
  SourceRange range;
};

// ---------------------------------------------------------------- conditions

struct Condition;

enum class CompareOp : std::uint8_t { lt, le, eq, ne, ge, gt };

struct CondTrue {};
struct CondFalse {};
struct CondAnd { std::vector<Condition> operands; };
struct CondOr { std::vector<Condition> operands; };
struct CondNot { Box<Condition> operand; };
struct CondPlayMode {  // (playm MODE)
  PlayMode mode = PlayMode::play_on;
  SourceRange mode_range;
};
struct CondBallPos { Region region; };  // bpos
struct CondPlayerPos {                 // ppos
  PlayerList players;
  std::optional<IntegerValue> min, max;
  Region region;
};
struct CondBallOwner { PlayerList players; };  // bowner
struct CondCanShoot { PlayerList players; };
struct CondCanPassPlayer { PlayerList from, to; };  // canPassPl
struct CondCanPassRegion {                          // canPassReg
  PlayerList from;
  Region to;
};
struct CondNearOffsideLine { PlayerList players; };

// (time OP INT) and its siblings: one struct per subject, same shape.
struct Comparison {
  CompareOp op = CompareOp::eq;
  Integer value;
  SourceRange op_range;
};
struct CondTime : Comparison {};
struct CondOurGoals : Comparison {};
struct CondOppGoals : Comparison {};
struct CondGoalDiff : Comparison {};

// `ppos` and `canPassReg`, the two largest, are boxed.
struct Condition {
  std::variant<CondTrue, CondFalse, CondAnd, CondOr, CondNot, CondPlayMode, CondBallPos,
               Box<CondPlayerPos>, CondBallOwner, CondCanShoot, CondCanPassPlayer, Box<CondCanPassRegion>,
               CondNearOffsideLine, CondTime, CondOurGoals, CondOppGoals, CondGoalDiff>
      value;
  SourceRange range;
  Comments comments;
};

// ---------------------------------------------------------------- steps

struct Directive {  // (do ...) or (dont ...)
  bool negated = false;  // dont
  PlayerList players;
  ActionList actions;
  SourceRange range;
  Comments comments;
};

struct DirectiveList {
  std::vector<Directive> items;
  bool bare_single = false;
  SourceRange range;
};

struct NextStep {
  Integer step;
  std::optional<Condition> condition;
  std::optional<DirectiveList> directives;
};
struct Finish {
  std::optional<Condition> condition;
  std::optional<DirectiveList> directives;
};
struct Abort {
  std::optional<Condition> condition;
  std::optional<DirectiveList> directives;
};

struct Transition {
  std::variant<NextStep, Finish, Abort> value;
  SourceRange range;
  Comments comments;
};

// (at REF REGION), or a bare REF (takes part without positioning).
struct Participation {
  PlayerRef player;
  std::optional<Region> at;
  SourceRange range;
  Comments comments;
};

struct Step {
  Integer id;
  std::optional<Number> wait_time;
  std::optional<Number> abort_time;
  std::vector<Participation> participants;
  std::optional<Condition> condition;
  PlayerRef lead_player;
  std::vector<Transition> transitions;
  SourceRange range;
  Comments comments;
  bool has_errors = false;
};

// ---------------------------------------------------------------- setplay

struct Parameter {  // (integer|decimal|ptVar|regVar :name N)
  ParamType type = ParamType::decimal;
  std::string name;
  SourceRange range;
  SourceRange name_range;
  Comments comments;
};

// `:comment (free text)`: the text between the parentheses, verbatim.
struct FreeText {
  std::string text;
  SourceRange range;
};

// How something was spelt, where the spelling matters to a tool that cannot
// read every spelling (the original library, see `--compat libsetplay`).
struct SpellingNote {
  enum class Kind : std::uint8_t {
    key_out_of_order,  // keyword arguments not in the library's fixed order
    list_omitted,      // a single element where `(list ...)` is expected
    line_comment,      // a `;` comment
    space_after_paren, // `( step ...`
    space_before_paren,  // `(player :team our :number 6 )`
    // Found by the original library's spelling scan (frontend/common/libsetplay_spelling.cpp):
    line_join,           // a line break between two word characters: the library joins lines
    version_line_end,    // `:version V` ends a line and the next starts at column 1
    region_close_space,  // blank before the `)` of `(rec|triang :points (list ...))`
    plus_sign,           // `:id +18`: the library's unsigned integers take no sign
    unsigned_spelling,   // `:waitTime 2.5`, `1e1`: the library wants digits only
  };
  Kind kind;
  SourceRange range;
  std::string form;  // the form's head (key order), the keyword (list omitted, plus sign, unsigned spelling)
};

struct Setplay {
  std::string name;
  SourceRange name_range;
  bool name_invented = false;  // a stripped binary has no names: the reader numbers them (`setplay0`)
  std::optional<Integer> id;
  std::optional<bool> invertible;
  SourceRange invertible_range;
  std::optional<std::string> version;
  std::optional<FreeText> comment;
  std::vector<Parameter> parameters;
  PlayerList players;
  std::optional<Condition> abort_condition;
  std::vector<Step> steps;
  SourceRange range;
  Comments comments;
  std::vector<SpellingNote> spelling;
  bool has_errors = false;
};

// Everything read from one source: zero or more setplays.
struct Playbook {
  FileId file = kNoFile;
  std::vector<Setplay> setplays;
  Comments trailing_comments;  // comments after the last form
};

// ---------------------------------------------------------------- names

std::string_view name(ParamType type);   // "integer", "decimal", "ptVar", "regVar"
std::string_view name(Team team);        // "our", "opp", "any"
std::string_view name(KickType type);    // "normal", "fast", "slow"
std::string_view name(CompareOp op);     // "<", "<=", ...
std::optional<KickType> parse_kick_type(std::string_view text);
std::optional<CompareOp> parse_compare_op(std::string_view text);
// The operator meant by one from another language (`=` -> `==`, `ge` -> `>=`).
std::optional<std::string_view> suggest_compare_op(std::string_view text);

}  // namespace setplay::ir
