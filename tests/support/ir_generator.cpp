#include "ir_generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <span>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "setplay/syntax/empty_forms.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay::testing {

namespace {

// splitmix64: tiny, fast and the same everywhere.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // 0 <= result < n (n > 0); the modulo bias is irrelevant here.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
  std::int64_t between(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(unsigned percent) { return below(100) < percent; }
  template <typename T, std::size_t N>
  const T& pick(const std::array<T, N>& items) {
    return items[below(N)];
  }
  template <typename T>
  const T& pick(const std::vector<T>& items) {
    return items[below(items.size())];
  }

 private:
  std::uint64_t state_;
};

constexpr std::array<std::string_view, 37> kRegionNames = {
    "field",        "our_middle_field", "their_middle_field", "left",       "right",       "our_back",
    "our_middle",   "our_front",        "their_front",        "their_middle", "their_back", "far_left",
    "mid_left",     "centre_left",      "centre_right",       "mid_right",  "far_right",   "our_penalty_box",
    "their_penalty_box", "sl_1", "sl_2", "sl_3", "sl_4", "sl_5", "sl_6", "sl_7", "sl_8", "sl_9",
    "sr_1", "sr_2", "sr_3", "sr_4", "sr_5", "sr_6", "sr_7", "sr_8", "sr_9"};

// Doubles whose shortest spelling takes every shape: integers, one decimal,
// long fractions, exponents both ways, negatives.
double any_number(Random& rng) {
  switch (rng.below(8)) {
    case 0: return static_cast<double>(rng.between(-60, 60));
    case 1: return static_cast<double>(rng.between(-1200, 1200)) / 10.0;
    case 2: return static_cast<double>(rng.between(-99999, 99999)) / 1000.0;
    case 3: return 0.1 * static_cast<double>(rng.between(1, 9)) + 0.2;  // 0.30000000000000004 and friends
    case 4: return static_cast<double>(rng.between(1, 999)) * 1e17;     // exponent form
    case 5: return static_cast<double>(rng.between(1, 999)) * 1e-9;     // tiny
    case 6: return -static_cast<double>(rng.between(1, 99)) / 4.0;
    default: return static_cast<double>(rng.between(0, 52));
  }
}

double non_negative(Random& rng) { return std::abs(any_number(rng)); }

// The vocabulary is the language table's: a form is drawn by its row, and a
// row without arguments (`shoot`, `true`) needs no code here.
constexpr auto kActionForms = syntax::own_ids<syntax::Kind::action>();
constexpr auto kConditionForms = syntax::own_ids<syntax::Kind::condition>();

constexpr std::size_t place_of(std::span<const syntax::FormId> ids, syntax::FormId id) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == id) return i;
  }
  return ids.size();
}
// `seq` nests actions, the last row; it is left out deep down.
static_assert(place_of(kActionForms, syntax::FormId::seq) + 1 == kActionForms.size());
// and, or, not stand before the leaf conditions; true and false are rarer.
constexpr std::size_t kFirstLeafCondition = place_of(kConditionForms, syntax::FormId::playm);
static_assert(place_of(kConditionForms, syntax::FormId::cond_not) + 1 == kFirstLeafCondition);
static_assert(place_of(kConditionForms, syntax::FormId::cond_false) == 1);

class Generator {
 public:
  Generator(std::uint64_t seed, const GeneratorOptions& options) : rng_(seed), options_(options) {}

  ir::Setplay one(std::size_t index) { return setplay(index); }

  ir::Playbook playbook() {
    ir::Playbook book;
    std::size_t count = rng_.below(options_.max_setplays + 1);  // 0 setplays happens too
    for (std::size_t i = 0; i < count; ++i) book.setplays.push_back(setplay(i));
    book.trailing_comments = comments(20);
    return book;
  }

 private:
  // ------------------------------------------------------------ text

  std::string name(std::string_view prefix) {
    static constexpr std::string_view kFirst = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_";
    static constexpr std::string_view kRest = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-";
    for (;;) {
      std::string n(prefix);
      if (n.empty()) n += kFirst[rng_.below(kFirst.size())];
      std::size_t extra = rng_.below(8);
      for (std::size_t i = 0; i < extra; ++i) n += kRest[rng_.below(kRest.size())];
      if (used_names_.insert(n).second) return n;
    }
  }

  // A piece of text: mostly words, with awkward bits when asked for.
  std::string text(bool free_text) {
    static constexpr std::array<std::string_view, 12> kWords = {
        "pass", "to the", "far post", "shooter", "x=4.5", "keep", "left", "2 m", "cycle", ",", ".", "!"};
    static constexpr std::array<std::string_view, 16> kAwkward = {
        "--", "-", "\\", "\\x41", "<", ">", "&", "&amp;", "]]>", "\t", "\xC3\xA9", "\xE6\x97\xA5",
        "\xF0\x9F\x98\x80", "\"", "'", "\\-"};
    std::string t;
    std::size_t parts = rng_.below(6);
    for (std::size_t i = 0; i < parts; ++i) {
      if (options_.awkward_text && rng_.chance(30)) {
        t += rng_.pick(kAwkward);
      } else {
        if (!t.empty() && rng_.chance(70)) t += ' ';
        t += rng_.pick(kWords);
      }
      if (options_.awkward_text && rng_.chance(5)) t += '\r';  // a CR inside the text
      if (options_.awkward_text && !free_text && rng_.chance(3)) t += "\x01\x1B";
      if (options_.awkward_text && !free_text && rng_.chance(3)) t += "\xEF\xBF\xBE";  // U+FFFE
      if (free_text && rng_.chance(10)) t += '\n';
      if (free_text && rng_.chance(10)) t += ";not a comment";
      if (free_text && rng_.chance(10)) t += "(nested (parens))";
    }
    return t;
  }

  // `;` comment bodies (the text after `;`): no newline, and no CR at the end,
  // which the s-expression reader drops.
  ir::Comments comments(unsigned percent) {
    ir::Comments cs;
    if (!options_.comments || !rng_.chance(percent)) return cs;
    std::size_t n = 1 + rng_.below(2);
    for (std::size_t i = 0; i < n; ++i) {
      std::string c = (rng_.chance(80) ? " " : "") + text(false);
      while (!c.empty() && c.back() == '\r') c.pop_back();
      cs.push_back(std::move(c));
    }
    return cs;
  }

  std::string free_text() {
    std::string t = text(true);
    switch (rng_.below(8)) {
      case 0: return "";
      case 1: return " \n\t ";  // white space only
      case 2: return "\n  " + t + "\n  more";
      default: return t;
    }
  }

  // ------------------------------------------------------------ scalars

  ir::Number number(double value) { return ir::Number{value == 0 ? 0.0 : value, {}}; }
  ir::Integer integer(std::int64_t value) { return ir::Integer{value, {}}; }

  // A parameter of `type` if one is declared, by bare name or inline.
  std::optional<ir::ParamRef> param(ir::ParamType type) {
    if (no_bindings_) return std::nullopt;
    const auto& names = params_[static_cast<std::size_t>(type)];
    if (names.empty() || !rng_.chance(25)) return std::nullopt;
    ir::ParamRef ref;
    ref.name = rng_.pick(names);
    used_params_.insert(ref.name);
    if (rng_.chance(50)) ref.written_type = type;
    return ref;
  }

  ir::DecimalValue decimal(double value) {
    if (auto p = param(ir::ParamType::decimal)) return ir::DecimalValue{*p, {}};
    return ir::DecimalValue{number(value), {}};
  }

  ir::IntegerValue count(std::int64_t value) {
    if (auto p = param(ir::ParamType::integer)) return ir::IntegerValue{*p, {}};
    return ir::IntegerValue{integer(value), {}};
  }

  // ------------------------------------------------------------ players

  ir::PlayerRef fixed_player() {
    ir::FixedPlayer f;
    f.team = static_cast<ir::Team>(rng_.below(3));
    f.number = rng_.between(0, 11);
    return ir::PlayerRef{f, {}};
  }

  ir::PlayerRef role(const std::string& n, bool declaring) { return ir::PlayerRef{ir::RoleRef{n, !declaring, {}}, {}}; }

  ir::PlayerRef player() {
    if (!no_bindings_ && !roles_.empty() && rng_.chance(70)) {
      const std::string& r = rng_.pick(roles_);
      used_roles_.insert(r);
      return role(r, false);
    }
    if (!fixed_.empty() && rng_.chance(50)) return rng_.pick(fixed_);
    return fixed_player();
  }

  ir::PlayerList players() {
    ir::PlayerList list;
    std::size_t n = 1 + rng_.below(2);
    for (std::size_t i = 0; i < n; ++i) list.items.push_back(player());
    return list;
  }

  // Whom a directive addresses: anyone, or (lint_clean) the step's participants.
  ir::PlayerList addressees() {
    if (!options_.lint_clean) return players();
    ir::PlayerList list;
    std::size_t n = 1 + rng_.below(2);
    for (std::size_t i = 0; i < n; ++i) list.items.push_back(rng_.pick(participants_));
    return list;
  }

  // ------------------------------------------------------------ geometry

  ir::Point point(std::size_t depth) {
    bool leaf = depth >= options_.max_depth;
    ir::Point p;
    switch (rng_.below(leaf ? 3 : 6)) {
      case 0: p.value = ir::PtFixed{decimal(any_number(rng_)), decimal(any_number(rng_))}; break;
      case 1: p.value = ir::PtBall{}; break;
      case 2: p.value = ir::PtPlayer{player()}; break;
      case 3: p.value = ir::PtRel{decimal(any_number(rng_)), decimal(any_number(rng_)), point(depth + 1)}; break;
      case 4: p.value = ir::PtSum{point(depth + 1), point(depth + 1)}; break;
      default:
        if (auto ref = param(ir::ParamType::point)) {
          p.value = *ref;
        } else {
          p.value = ir::PtBall{};
        }
    }
    return p;
  }

  // A point standing as a region: a bare name there reads as a region
  // parameter, so a point parameter is written inline.
  ir::Point region_point(std::size_t depth) {
    ir::Point p = point(depth);
    if (auto* ref = std::get_if<ir::ParamRef>(&p.value)) ref->written_type = ir::ParamType::point;
    return p;
  }

  ir::Region region(std::size_t depth) {
    ir::Region r;
    switch (rng_.below(6)) {
      case 0: r.value = region_point(depth); break;
      case 1: r.value = ir::RegNamed{std::string(rng_.pick(kRegionNames)), {}}; break;
      case 2: {
        ir::Arc arc;
        arc.center = point(depth + 1);
        double small = static_cast<double>(rng_.between(0, 10));
        if (rng_.chance(50)) arc.radius_small = decimal(small);
        // -1 is "unbounded", meaningful without an inner radius only.
        arc.radius_large = !arc.radius_small && rng_.chance(15) ? decimal(-1) : decimal(small + non_negative(rng_));
        if (rng_.chance(50)) arc.angle_begin = decimal(static_cast<double>(rng_.between(-360, 360)) / 2.0);
        if (rng_.chance(50)) arc.angle_span = decimal(static_cast<double>(rng_.between(0, 720)) / 2.0);
        r.value = std::move(arc);
        break;
      }
      case 3: r.value = ir::Triang{{point(depth + 1), point(depth + 1), point(depth + 1)}}; break;
      case 4: r.value = ir::Rec{{point(depth + 1), point(depth + 1)}}; break;
      default:
        if (auto ref = param(ir::ParamType::region)) {
          r.value = *ref;
        } else {
          r.value = ir::RegNamed{"field", {}};
        }
    }
    return r;
  }

  // ------------------------------------------------------------ actions

  ir::Object object() {
    ir::Object o;
    switch (rng_.below(4)) {
      case 0: o.value = ir::ObjBall{}; break;
      case 1: o.value = ir::ObjOppGoal{}; break;
      case 2: o.value = ir::ObjOwnGoal{}; break;
      default: o.value = player();
    }
    return o;
  }

  ir::Action action(std::size_t depth) {
    ir::Action a;
    a.comments = comments(8);
    const std::size_t kind = rng_.below(depth >= 2 ? kActionForms.size() - 1 : kActionForms.size());
    if (syntax::emplace_empty(a.value, kind)) return a;
    using F = syntax::FormId;
    switch (kActionForms[kind]) {
      case F::pos: a.value = ir::ActPos{region(depth)}; break;
      case F::bto: {
        ir::ActBto bto;
        if (rng_.chance(50)) {
          bto.target = region(depth);
        } else {
          bto.target = players();
        }
        if (rng_.chance(60)) bto.type = static_cast<ir::KickType>(rng_.below(3));
        a.value = std::move(bto);
        break;
      }
      case F::mark: a.value = ir::ActMark{players()}; break;
      case F::markl: {
        ir::ActMarkLine m;
        if (rng_.chance(50)) {
          m.target = players();
        } else {
          m.target = region(depth);
        }
        a.value = std::move(m);
        break;
      }
      case F::oline: a.value = ir::ActOline{region(depth)}; break;
      case F::clear: a.value = ir::ActClear{region(depth)}; break;
      case F::dribble: a.value = ir::ActDribble{region(depth)}; break;
      case F::tackle: a.value = ir::ActTackle{players()}; break;
      case F::attention_to: {
        ir::ActAttentionTo att;
        if (rng_.chance(50)) {
          att.target = region(depth);
        } else {
          att.target = object();
        }
        a.value = std::move(att);
        break;
      }
      case F::move_to_offside_line: a.value = ir::ActMoveToOffsideLine{decimal(any_number(rng_))}; break;
      case F::seq: {
        ir::ActSeq seq;
        std::size_t n = 1 + rng_.below(2);
        for (std::size_t i = 0; i < n; ++i) seq.actions.push_back(action(depth + 1));
        a.value = std::move(seq);
        break;
      }
      default: throw std::logic_error(fmt::format("ir_generator: no arguments for the action `{}`",
                                                  syntax::form(kActionForms[kind]).head));
    }
    return a;
  }

  // ------------------------------------------------------------ conditions

  ir::Comparison comparison(bool signed_value) {
    ir::Comparison c;
    c.op = static_cast<ir::CompareOp>(rng_.below(6));
    std::int64_t max = rng_.chance(10) ? 2147483647 : 100;
    c.value = integer(rng_.between(signed_value ? -max : 0, max));
    return c;
  }

  ir::Condition condition(std::size_t depth) {
    ir::Condition c;
    c.comments = comments(8);
    bool leaf = depth >= options_.max_depth;
    const std::size_t rows = kConditionForms.size();
    std::size_t kind = leaf ? kFirstLeafCondition + rng_.below(rows - kFirstLeafCondition) : rng_.below(rows);
    // Constants are rare in real plays; lint_clean has none (`(false)` never holds).
    if (kind < 2 && (rng_.chance(50) || options_.lint_clean)) kind = kFirstLeafCondition;
    auto operands = [&] {
      std::vector<ir::Condition> cs;
      std::size_t n = 1 + rng_.below(2);
      for (std::size_t i = 0; i < n; ++i) cs.push_back(condition(depth + 1));
      if (options_.lint_clean) one_play_mode(cs);
      return cs;
    };
    if (syntax::emplace_empty(c.value, kind)) return c;
    using F = syntax::FormId;
    switch (kConditionForms[kind]) {
      case F::cond_and: c.value = ir::CondAnd{operands()}; break;
      case F::cond_or: c.value = ir::CondOr{operands()}; break;
      case F::cond_not: c.value = ir::CondNot{condition(depth + 1)}; break;
      case F::playm: c.value = ir::CondPlayMode{static_cast<ir::PlayMode>(rng_.below(ir::kPlayModeCount)), {}}; break;
      case F::bpos: c.value = ir::CondBallPos{region(depth)}; break;
      case F::ppos: {
        ir::CondPlayerPos ppos;
        ppos.players = players();
        std::int64_t lo = rng_.between(0, 5);
        if (rng_.chance(50)) ppos.min = count(lo);
        if (rng_.chance(50)) ppos.max = count(rng_.between(lo, 11));
        ppos.region = region(depth);
        c.value = std::move(ppos);
        break;
      }
      case F::bowner: c.value = ir::CondBallOwner{players()}; break;
      case F::can_shoot: c.value = ir::CondCanShoot{players()}; break;
      case F::can_pass_pl: c.value = ir::CondCanPassPlayer{players(), players()}; break;
      case F::can_pass_reg: c.value = ir::CondCanPassRegion{players(), region(depth)}; break;
      case F::near_offside_line: c.value = ir::CondNearOffsideLine{players()}; break;
      case F::time: c.value = ir::CondTime{comparison(false)}; break;
      case F::our_goals: c.value = ir::CondOurGoals{comparison(false)}; break;
      case F::opp_goals: c.value = ir::CondOppGoals{comparison(false)}; break;
      case F::goal_diff: c.value = ir::CondGoalDiff{comparison(true)}; break;
      default: throw std::logic_error(fmt::format("ir_generator: no arguments for the condition `{}`",
                                                  syntax::form(kConditionForms[kind]).head));
    }
    return c;
  }

  // An `and` of two play modes never holds: lint_clean gives them all the first one's.
  static void one_play_mode(std::vector<ir::Condition>& operands) {
    const ir::CondPlayMode* first = nullptr;
    for (auto& o : operands) {
      auto* m = std::get_if<ir::CondPlayMode>(&o.value);
      if (m == nullptr) continue;
      if (first == nullptr) {
        first = m;
      } else {
        m->mode = first->mode;
      }
    }
  }

  // ------------------------------------------------------------ steps

  ir::Directive directive() {
    ir::Directive d;
    d.comments = comments(8);
    d.negated = rng_.chance(25);
    d.players = addressees();
    std::size_t n = 1 + rng_.below(2);
    for (std::size_t i = 0; i < n; ++i) d.actions.items.push_back(action(0));
    return d;
  }

  std::optional<ir::DirectiveList> directives() {
    if (rng_.chance(25)) return std::nullopt;
    ir::DirectiveList list;
    std::size_t n = rng_.below(3);  // `(list)` is allowed here
    for (std::size_t i = 0; i < n; ++i) list.items.push_back(directive());
    return list;
  }

  std::optional<ir::Condition> maybe_condition(bool required) {
    if (rng_.chance(40) && !required) return std::nullopt;
    return condition(0);
  }

  // A transition of any kind; `conditional` (lint_clean, all but a step's last
  // one) gives it a condition, so that none hides the ones after it.
  ir::Transition transition(const std::vector<std::int64_t>& ids, bool conditional) {
    ir::Transition t;
    t.comments = comments(10);
    switch (rng_.below(3)) {
      case 0: {
        ir::NextStep n;
        n.step = integer(rng_.pick(ids));
        n.condition = maybe_condition(conditional);
        n.directives = directives();
        t.value = std::move(n);
        break;
      }
      case 1: {
        ir::Finish f;
        f.condition = maybe_condition(conditional);
        f.directives = directives();
        t.value = std::move(f);
        break;
      }
      default: {
        ir::Abort a;
        a.condition = maybe_condition(conditional);
        a.directives = directives();
        t.value = std::move(a);
      }
    }
    return t;
  }

  // lint_clean's last transition of a step: on to the next step id, the last
  // step finishes. Every step is then reachable from step 0 and reaches a `finish`.
  ir::Transition onward(std::int64_t id, const std::vector<std::int64_t>& ids) {
    ir::Transition t;
    t.comments = comments(10);
    auto next = std::upper_bound(ids.begin(), ids.end(), id);
    if (next == ids.end()) {
      ir::Finish f;
      f.condition = maybe_condition(false);
      f.directives = directives();
      t.value = std::move(f);
    } else {
      ir::NextStep n;
      n.step = integer(*next);
      n.condition = maybe_condition(false);
      n.directives = directives();
      t.value = std::move(n);
    }
    return t;
  }

  ir::Step step(std::int64_t id, const std::vector<std::int64_t>& ids) {
    ir::Step s;
    s.comments = comments(15);
    s.id = integer(id);
    if (rng_.chance(50)) s.wait_time = number(static_cast<double>(rng_.between(0, 30)));
    if (rng_.chance(60)) s.abort_time = number(rng_.chance(80) ? static_cast<double>(rng_.between(31, 200)) : 45.5);
    std::size_t n = 1 + rng_.below(2);
    for (std::size_t i = 0; i < n; ++i) {
      ir::Participation p;
      p.comments = comments(8);
      p.player = player();
      if (rng_.chance(60) || options_.lint_clean) p.at = region(0);  // lint_clean: no idle role
      s.participants.push_back(std::move(p));
    }
    // Step 0's condition is tested before roles and parameters are bound.
    no_bindings_ = options_.lint_clean && id == 0;
    if (rng_.chance(70)) s.condition = condition(0);
    no_bindings_ = false;
    s.lead_player = rng_.pick(s.participants).player;
    participants_.clear();
    for (const auto& p : s.participants) participants_.push_back(p.player);
    std::size_t transitions = rng_.below(3);
    for (std::size_t i = 0; i < transitions; ++i) s.transitions.push_back(transition(ids, options_.lint_clean));
    if (options_.lint_clean) s.transitions.push_back(onward(id, ids));
    return s;
  }

  // ------------------------------------------------------------ setplay

  ir::Setplay setplay(std::size_t index) {
    used_names_.clear();
    used_roles_.clear();
    used_params_.clear();
    roles_.clear();
    fixed_.clear();
    for (auto& p : params_) p.clear();

    ir::Setplay sp;
    sp.comments = comments(30);
    sp.name = fmt::format("{}{}", name(""), index);  // unique in the playbook
    if (rng_.chance(80) || options_.lint_clean) sp.id = integer(static_cast<std::int64_t>(index) * 1000 + rng_.between(1, 999));
    // Ids near the top of the range; past the eleventh setplay they would leave it.
    if (rng_.chance(10) && index <= 10) sp.id = integer(static_cast<std::int64_t>(index) + 2147483647 - 10);
    if (rng_.chance(40)) sp.invertible = sp.id.has_value() && rng_.chance(50);
    if (rng_.chance(30)) {
      static constexpr std::array<std::string_view, 6> kVersions = {"v3", "1", "2.50", "-1", "1e5", "draft_2"};
      sp.version = std::string(rng_.pick(kVersions));
    }
    if (rng_.chance(40)) sp.comment = ir::FreeText{free_text(), {}};

    if (rng_.chance(40)) {
      std::size_t n = 1 + rng_.below(4);
      for (std::size_t i = 0; i < n; ++i) {
        ir::Parameter p;
        p.comments = comments(10);
        p.type = static_cast<ir::ParamType>(rng_.below(4));
        p.name = name("p");
        params_[static_cast<std::size_t>(p.type)].push_back(p.name);
        sp.parameters.push_back(std::move(p));
      }
    }
    std::size_t n = 1 + rng_.below(3);
    for (std::size_t i = 0; i < n; ++i) {
      if (rng_.chance(75)) {
        roles_.push_back(name("r"));
        sp.players.items.push_back(role(roles_.back(), true));
      } else {
        ir::PlayerRef f = fixed_player();
        const auto& fp = std::get<ir::FixedPlayer>(f.value);
        bool known = std::any_of(fixed_.begin(), fixed_.end(), [&](const ir::PlayerRef& g) {
          const auto& gp = std::get<ir::FixedPlayer>(g.value);
          return gp.team == fp.team && gp.number == fp.number;
        });
        if (known) continue;
        fixed_.push_back(f);
        sp.players.items.push_back(f);
      }
    }
    if (rng_.chance(50)) sp.abort_condition = condition(0);

    std::vector<std::int64_t> ids = {0};
    std::size_t steps = 1 + rng_.below(options_.max_steps);
    for (std::size_t i = 1; i < steps; ++i) ids.push_back(ids.back() + rng_.between(1, 3));
    std::vector<std::int64_t> order = ids;
    if (rng_.chance(30)) std::reverse(order.begin() + 1, order.end());  // step 0 need not come first
    if (rng_.chance(20)) std::swap(order.front(), order.back());
    for (std::int64_t id : order) sp.steps.push_back(step(id, ids));
    if (options_.lint_clean) use_declarations(sp);
    return sp;
  }

  // lint_clean: a role nothing refers to takes part in step 0 at a place; a
  // parameter nothing refers to is not declared.
  void use_declarations(ir::Setplay& sp) {
    auto first = std::find_if(sp.steps.begin(), sp.steps.end(), [](const ir::Step& s) { return s.id.value == 0; });
    for (const auto& declared : sp.players.items) {
      const auto* r = std::get_if<ir::RoleRef>(&declared.value);
      if (r == nullptr || used_roles_.count(r->name) != 0) continue;
      ir::Participation p;
      p.player = role(r->name, false);
      p.at = region(0);
      first->participants.push_back(std::move(p));
    }
    auto unused = [&](const ir::Parameter& p) { return used_params_.count(p.name) == 0; };
    sp.parameters.erase(std::remove_if(sp.parameters.begin(), sp.parameters.end(), unused), sp.parameters.end());
  }

  Random rng_;
  GeneratorOptions options_;
  std::set<std::string> used_names_;
  std::set<std::string> used_roles_, used_params_;  // referred to (lint_clean drops or uses the rest)
  std::vector<ir::PlayerRef> participants_;         // of the step being made
  bool no_bindings_ = false;                        // no role or parameter here (step 0's condition)
  std::vector<std::string> roles_;
  std::vector<ir::PlayerRef> fixed_;
  std::array<std::vector<std::string>, 4> params_;
};

}  // namespace

ir::Playbook generate_playbook(std::uint64_t seed, const GeneratorOptions& options) {
  return Generator(seed, options).playbook();
}

ir::Setplay generate_setplay(std::uint64_t seed, std::size_t index, const GeneratorOptions& options) {
  // A stream of its own per setplay: setplay i does not depend on the others.
  return Generator(seed * 0x9E3779B97F4A7C15ull + index, options).one(index);
}

}  // namespace setplay::testing
