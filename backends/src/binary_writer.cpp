// The binary encoder (docs/binary-format.md). Two passes over the IR: the
// first counts how often each string is used, so that the most frequent get
// the one-byte indices; the second writes. Setplays and steps are written
// into their own buffer first, because they are prefixed by their size.
#include "setplay/backends/binary_writer.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <type_traits>
#include <string_view>
#include <unordered_map>

#include "overload.hpp"
#include "setplay/embedded/crc32.hpp"
#include "setplay/embedded/format.hpp"
#include "setplay/ir/number_format.hpp"
#include "setplay/syntax/binary_tags.hpp"

namespace setplay {

namespace {

using Bytes = std::string;

void put_varint(Bytes& out, std::uint64_t v) {
  while (v >= 0x80) {
    out += static_cast<char>((v & 0x7F) | 0x80);
    v >>= 7;
  }
  out += static_cast<char>(v);
}

std::uint64_t zigzag(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}

// `m * 10^e` with the fewest digits in m, read off the canonical spelling,
// so that decoding gives the same double and thus the same text.
struct Decimal {
  std::int64_t mantissa = 0;
  std::int64_t exponent = 0;
};
Decimal decompose(double value) {
  std::string text = ir::format_number(value);
  Decimal d;
  bool negative = false;
  std::int64_t fraction_digits = 0;
  bool in_fraction = false;
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) negative = text[i++] == '-';
  std::uint64_t m = 0;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] == '.') {
      in_fraction = true;
      continue;
    }
    m = m * 10 + static_cast<std::uint64_t>(text[i] - '0');  // <= 17 significant digits: fits
    if (in_fraction) ++fraction_digits;
  }
  std::int64_t exp = i < text.size() ? std::stoll(text.substr(i + 1)) : 0;
  exp -= fraction_digits;
  while (m != 0 && m % 10 == 0) {
    m /= 10;
    ++exp;
  }
  d.mantissa = negative ? -static_cast<std::int64_t>(m) : static_cast<std::int64_t>(m);
  d.exponent = m == 0 ? 0 : exp;
  return d;
}

// A row's tags by IR alternative: the actions, conditions and transitions
// stand in the table in variant order (ir/src/syntax.cpp).
constexpr auto kActionRows = syntax::own_ids<syntax::Kind::action>();
constexpr auto kConditionRows = syntax::own_ids<syntax::Kind::condition>();
constexpr auto kTransitionRows = syntax::own_ids<syntax::Kind::transition>();
// `bto` to players follows the four tags of `bto` to a region.
constexpr unsigned kBtoPlayers = spb::kActBtoPlayers - spb::kActBtoRegion;
static_assert(kBtoPlayers == 4);

class Encoder {
 public:
  Encoder(DiagnosticEngine& diagnostics, bool strip) : diagnostics_(diagnostics), strip_(strip) {}

  // First pass: only string uses are recorded, setplay by setplay and then
  // the comments after the last one.
  void count_setplay(const ir::Setplay& sp) {
    counting_ = true;
    Bytes scratch;
    setplay(scratch, sp);
    counting_ = false;
    ++counted_;
  }

  void count_trailing(const ir::Comments& trailing) {
    if (strip_) return;
    counting_ = true;
    Bytes scratch;
    comments(scratch, trailing);
    counting_ = false;
  }

  // The table: most used first, ties in order of first use.
  void rank() {
    std::vector<std::size_t> order(strings_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return uses_[a] > uses_[b]; });
    rank_.assign(order.size(), 0);
    for (std::size_t rank = 0; rank < order.size(); ++rank) rank_[order[rank]] = rank;
    sorted_ = std::move(order);
  }

  // Second pass: the setplays counted, in the same order.
  void write_setplay(const ir::Setplay& sp) {
    Bytes body;
    setplay(body, sp);
    put_varint(setplays_, body.size());
    setplays_ += body;
  }

  std::optional<Bytes> file(const ir::Comments& trailing_comments) {
    if (failed_) return std::nullopt;
    Bytes strings;
    put_varint(strings, sorted_.size());
    for (std::size_t i : sorted_) {
      const std::string& s = strings_[i];
      put_varint(strings, s.size());
      strings += s;
    }
    Bytes setplays;
    put_varint(setplays, counted_);
    setplays += setplays_;
    setplays_.clear();
    setplays_.shrink_to_fit();

    Bytes payload;
    section(payload, spb::kSectionStrings, strings);
    section(payload, spb::kSectionSetplays, setplays);
    if (!strip_ && !trailing_comments.empty()) {
      Bytes trailing;
      comments(trailing, trailing_comments);
      section(payload, spb::kSectionTrailingComments, trailing);
    }
    Bytes out(reinterpret_cast<const char*>(spb::kMagic), 4);
    out += static_cast<char>(spb::kMajor);
    out += static_cast<char>(spb::kMinor);
    put_varint(out, strip_ ? spb::kFlagStripped : 0);
    put_varint(out, payload.size());
    out += payload;
    std::uint32_t crc = spb::crc32(reinterpret_cast<const std::uint8_t*>(out.data()) + 4, out.size() - 4);
    for (int i = 0; i < 4; ++i) out += static_cast<char>((crc >> (8 * i)) & 0xFF);
    return out;
  }

 private:
  static void section(Bytes& out, std::uint8_t id, const Bytes& content) {
    out += static_cast<char>(id);
    put_varint(out, content.size());
    out += content;
  }

  // Reported by the writing pass only; the counting pass sees the same
  // problem first and must not swallow it.
  void fail(std::string what, std::string why) {
    if (counting_) return;
    if (!failed_) diagnostics_.report(diag::binary_unencodable(Location{}, what, why));
    failed_ = true;
  }

  void str(Bytes& out, const std::string& s) {
    if (counting_) {
      auto it = first_.find(s);
      if (it == first_.end()) {
        strings_.push_back(s);
        uses_.push_back(0);
        it = first_.emplace(strings_.back(), strings_.size() - 1).first;
      }
      ++uses_[it->second];
      return;
    }
    put_varint(out, index_of(s));
  }

  std::uint64_t index_of(const std::string& s) const { return rank_[first_.at(s)]; }

  void uint(Bytes& out, std::int64_t v, const char* what) {
    if (v < 0) fail(what, "it is negative");
    put_varint(out, static_cast<std::uint64_t>(v));
  }

  void comments(Bytes& out, const ir::Comments& cs) {
    put_varint(out, cs.size());
    for (const auto& c : cs) str(out, c);
  }

  // The optional comment prefix of a commentable node in a list or slot.
  void prefix(Bytes& out, const ir::Comments& cs) {
    if (strip_ || cs.empty()) return;
    out += static_cast<char>(spb::kCommented);
    comments(out, cs);
  }

  // Integers take one byte from -56 to 59, two up to 2107.
  static bool small_or_big(Bytes& out, std::int64_t v) {
    if (v >= -spb::kNumSmallBias / 2 && v < (spb::kNumSmallLimit - spb::kNumSmallBias) / 2) {
      out += static_cast<char>(2 * v + spb::kNumSmallBias);
      return true;
    }
    if (v >= spb::kNumBigBase && v < spb::kNumBigBase + (8 << 8)) {
      const std::int64_t w = v - spb::kNumBigBase;
      out += static_cast<char>(spb::kNumBig + (w >> 8));
      out += static_cast<char>(w & 0xFF);
      return true;
    }
    return false;
  }

  void integer(Bytes& out, std::int64_t v) {
    if (small_or_big(out, v)) return;
    out += static_cast<char>(spb::kNumInteger);
    put_varint(out, zigzag(v));
  }

  void number(Bytes& out, double v) {
    // No reader produces NaN or an infinity (the text has no spelling for
    // them), so a file holding one could not be decoded or written as text.
    if (!std::isfinite(v)) {
      fail("a number", "NaN and infinities are not Setplay numbers");
      return;
    }
    if (v == std::floor(v) && std::fabs(v) < 9007199254740992.0) return integer(out, static_cast<std::int64_t>(v));
    if (v * 2 == std::floor(v * 2) && v > -spb::kNumSmallBias / 2 && 2 * v + spb::kNumSmallBias < spb::kNumSmallLimit) {
      out += static_cast<char>(static_cast<int>(2 * v) + spb::kNumSmallBias);
      return;
    }
    Decimal d = decompose(v);
    if (d.exponent == -1) {
      out += static_cast<char>(spb::kNumTenths);
      put_varint(out, zigzag(d.mantissa));
      return;
    }
    out += static_cast<char>(spb::kNumDecimal);
    put_varint(out, zigzag(d.mantissa));
    put_varint(out, zigzag(d.exponent));
  }

  void param(Bytes& out, const ir::ParamRef& p) {
    out += static_cast<char>(p.written_type ? spb::kNumParamTyped + static_cast<unsigned>(*p.written_type)
                                            : spb::kNumParam);
    str(out, p.name);
  }

  void decimal(Bytes& out, const ir::DecimalValue& d) {
    ir::visit(Overload{[&](const ir::Number& n) { number(out, n.value); },
                        [&](const ir::ParamRef& p) { param(out, p); }},
               d.value);
  }

  void integer_value(Bytes& out, const ir::IntegerValue& v) {
    ir::visit(Overload{[&](const ir::Integer& n) { integer(out, n.value); },
                        [&](const ir::ParamRef& p) { param(out, p); }},
               v.value);
  }

  std::uint64_t player_code(const ir::PlayerRef& p) {
    if (const auto* r = std::get_if<ir::RoleRef>(&p.value)) {
      if (counting_) {
        Bytes scratch;
        str(scratch, r->name);
        return 0;
      }
      return index_of(r->name) << 1;
    }
    const auto& f = std::get<ir::FixedPlayer>(p.value);
    if (f.number < 0 || f.number > (std::int64_t{1} << 59)) fail("a player number", "it is out of range");
    return (static_cast<std::uint64_t>(f.number) << 2 | static_cast<std::uint64_t>(f.team)) << 1 | 1;
  }

  void player(Bytes& out, const ir::PlayerRef& p) { put_varint(out, player_code(p)); }

  // One player, the common case, is a single varint with the low bit set.
  void players(Bytes& out, const ir::PlayerList& l) {
    if (l.items.size() == 1) {
      put_varint(out, player_code(l.items.front()) << 1 | 1);
      return;
    }
    put_varint(out, l.items.size() << 1);
    for (const auto& p : l.items) player(out, p);
  }

  bool enter() {
    if (depth_ >= spb::kMaxDepth) {
      fail("the playbook", "it nests conditions, actions, points or regions deeper than 64 levels");
      return false;
    }
    ++depth_;
    return true;
  }

  void tag(Bytes& out, unsigned t) { out += static_cast<char>(t); }

  void point(Bytes& out, const ir::Point& p) {
    if (!enter()) return;
    ir::visit(Overload{[&](const ir::PtFixed& f) {
                          tag(out, spb::kPtFixed);
                          decimal(out, f.x);
                          decimal(out, f.y);
                        },
                        [&](const ir::PtBall&) { tag(out, spb::kPtBall); },
                        [&](const ir::PtPlayer& pl) {
                          tag(out, spb::kPtPlayer);
                          player(out, pl.player);
                        },
                        [&](const ir::PtRel& r) {
                          tag(out, spb::kPtRel);
                          decimal(out, r.x);
                          decimal(out, r.y);
                          point(out, *r.base);
                        },
                        [&](const ir::PtSum& s) {
                          tag(out, spb::kPtSum);
                          point(out, *s.lhs);
                          point(out, *s.rhs);
                        },
                        [&](const ir::ParamRef& r) {
                          tag(out, r.written_type ? spb::kPtParamTyped + static_cast<unsigned>(*r.written_type)
                                                  : static_cast<unsigned>(spb::kPtParam));
                          str(out, r.name);
                        }},
               p.value);
    --depth_;
  }

  void region(Bytes& out, const ir::Region& r) {
    // A point standing for a region is one level, not two.
    if (const auto* p = std::get_if<ir::Point>(&r.value)) return point(out, *p);
    if (!enter()) return;
    ir::visit(Overload{[&](const ir::Point&) {},
                        [&](const ir::RegNamed& n) {
                          tag(out, spb::kRegNamed);
                          str(out, n.name);
                        },
                        [&](const ir::Arc& a) {
                          tag(out, spb::kRegArc | (a.radius_small ? 1 : 0) | (a.angle_begin ? 2 : 0) |
                                       (a.angle_span ? 4 : 0));
                          point(out, a.center);
                          if (a.radius_small) decimal(out, *a.radius_small);
                          decimal(out, a.radius_large);
                          if (a.angle_begin) decimal(out, *a.angle_begin);
                          if (a.angle_span) decimal(out, *a.angle_span);
                        },
                        [&](const ir::Triang& t) {
                          tag(out, spb::kRegTriang);
                          for (const auto& p : t.points) point(out, p);
                        },
                        [&](const ir::Rec& t) {
                          tag(out, spb::kRegRec);
                          for (const auto& p : t.points) point(out, p);
                        },
                        [&](const ir::ParamRef& p) {
                          tag(out, p.written_type ? spb::kRegParamTyped + static_cast<unsigned>(*p.written_type)
                                                  : static_cast<unsigned>(spb::kRegParam));
                          str(out, p.name);
                        }},
               r.value);
    --depth_;
  }

  void action(Bytes& out, const ir::Action& a) {
    if (!enter()) return;
    prefix(out, a.comments);
    // The row's first tag (forms.def); forms with variants add to it.
    const unsigned base = syntax::binary_tag(kActionRows[a.value.index()]);
    ir::visit(
        Overload{[&](const ir::ActPos& x) { tag(out, base), region(out, x.region); },
                 [&](const ir::ActBto& x) {
                   unsigned type = x.type ? 1 + static_cast<unsigned>(*x.type) : 0;
                   if (const auto* r = std::get_if<ir::Region>(&x.target)) {
                     tag(out, base + type);
                     region(out, *r);
                   } else {
                     tag(out, base + kBtoPlayers + type);
                     players(out, std::get<ir::PlayerList>(x.target));
                   }
                 },
                 [&](const ir::ActMark& x) { tag(out, base), players(out, x.players); },
                 [&](const ir::ActMarkLine& x) {
                   if (const auto* pl = std::get_if<ir::PlayerList>(&x.target)) {
                     tag(out, base);
                     players(out, *pl);
                   } else {
                     tag(out, base + 1);
                     region(out, std::get<ir::Region>(x.target));
                   }
                 },
                 [&](const ir::ActOline& x) { tag(out, base), region(out, x.region); },
                 [&](const ir::ActClear& x) { tag(out, base), region(out, x.region); },
                 [&](const ir::ActDribble& x) { tag(out, base), region(out, x.region); },
                 // shoot, hold, intercept, stop, markGoal, receiveBall: the tag alone.
                 [&](const auto& x) requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> { tag(out, base); },
                 [&](const ir::ActTackle& x) { tag(out, base), players(out, x.players); },
                 [&](const ir::ActAttentionTo& x) {
                   if (const auto* r = std::get_if<ir::Region>(&x.target)) {
                     tag(out, base);
                     region(out, *r);
                     return;
                   }
                   ir::visit(Overload{[&](const ir::ObjBall&) { tag(out, base + 1); },
                                       [&](const ir::ObjOppGoal&) { tag(out, base + 2); },
                                       [&](const ir::ObjOwnGoal&) { tag(out, base + 3); },
                                       [&](const ir::PlayerRef& p) {
                                         tag(out, base + 4);
                                         player(out, p);
                                       }},
                              std::get<ir::Object>(x.target).value);
                 },
                 [&](const ir::ActMoveToOffsideLine& x) { tag(out, base), decimal(out, x.y); },
                 [&](const ir::ActSeq& x) {
                   tag(out, base);
                   put_varint(out, x.actions.size());
                   for (const auto& s : x.actions) action(out, s);
                 }},
        a.value);
    --depth_;
  }

  void compare(Bytes& out, unsigned base, const ir::Comparison& c) {
    tag(out, base + static_cast<unsigned>(c.op));
    put_varint(out, zigzag(c.value.value));
  }

  void condition(Bytes& out, const ir::Condition& c) {
    if (!enter()) return;
    prefix(out, c.comments);
    const unsigned base = syntax::binary_tag(kConditionRows[c.value.index()]);
    auto operands = [&](const std::vector<ir::Condition>& cs) {
      tag(out, base);
      put_varint(out, cs.size());
      for (const auto& o : cs) condition(out, o);
    };
    // true, false: the tag alone.
    ir::visit(Overload{[&](const auto& x) requires std::is_empty_v<std::remove_cvref_t<decltype(x)>> { tag(out, base); },
                        [&](const ir::CondAnd& x) { operands(x.operands); },
                        [&](const ir::CondOr& x) { operands(x.operands); },
                        [&](const ir::CondNot& x) { tag(out, base), condition(out, *x.operand); },
                        [&](const ir::CondPlayMode& x) { tag(out, base + static_cast<unsigned>(x.mode)); },
                        [&](const ir::CondBallPos& x) { tag(out, base), region(out, x.region); },
                        [&](const ir::CondPlayerPos& x) {
                          tag(out, base | (x.min ? 1 : 0) | (x.max ? 2 : 0));
                          players(out, x.players);
                          if (x.min) integer_value(out, *x.min);
                          if (x.max) integer_value(out, *x.max);
                          region(out, x.region);
                        },
                        [&](const ir::CondBallOwner& x) { tag(out, base), players(out, x.players); },
                        [&](const ir::CondCanShoot& x) { tag(out, base), players(out, x.players); },
                        [&](const ir::CondCanPassPlayer& x) {
                          tag(out, base);
                          players(out, x.from);
                          players(out, x.to);
                        },
                        [&](const ir::CondCanPassRegion& x) {
                          tag(out, base);
                          players(out, x.from);
                          region(out, x.to);
                        },
                        [&](const ir::CondNearOffsideLine& x) {
                          tag(out, base), players(out, x.players);
                        },
                        [&](const ir::CondTime& x) { compare(out, base, x); },
                        [&](const ir::CondOurGoals& x) { compare(out, base, x); },
                        [&](const ir::CondOppGoals& x) { compare(out, base, x); },
                        [&](const ir::CondGoalDiff& x) { compare(out, base, x); }},
               c.value);
    --depth_;
  }

  void directive(Bytes& out, const ir::Directive& d) {
    prefix(out, d.comments);
    put_varint(out, (d.actions.items.size() << 1 | (d.negated ? spb::kDirDont : 0)) + 1);
    players(out, d.players);
    for (const auto& a : d.actions.items) action(out, a);
  }

  void transition(Bytes& out, const ir::Transition& t) {
    prefix(out, t.comments);
    const unsigned kind = syntax::binary_tag(kTransitionRows[t.value.index()]);
    auto body = [&](const std::optional<ir::Condition>& c, const std::optional<ir::DirectiveList>& ds,
                    const ir::Integer* next) {
      const std::uint64_t dirs = ds ? ds->items.size() + 1 : 0;
      put_varint(out, kind | (c ? spb::kTransHasCondition : 0u) | dirs << spb::kTransDirectivesShift);
      if (next != nullptr) uint(out, next->value, "a `nextStep` id");
      if (c) condition(out, *c);
      if (ds) {
        for (const auto& d : ds->items) directive(out, d);
      }
    };
    ir::visit(Overload{[&](const ir::NextStep& x) { body(x.condition, x.directives, &x.step); },
                        [&](const ir::Finish& x) { body(x.condition, x.directives, nullptr); },
                        [&](const ir::Abort& x) { body(x.condition, x.directives, nullptr); }},
               t.value);
  }

  void step(Bytes& out, const ir::Step& s) {
    const bool commented = !strip_ && !s.comments.empty();
    tag(out, (s.wait_time ? spb::kStepWait : 0) | (s.abort_time ? spb::kStepAbort : 0) |
                 (s.condition ? spb::kStepCondition : 0) | (commented ? spb::kStepComments : 0));
    if (commented) comments(out, s.comments);
    uint(out, s.id.value, "a step id");
    if (s.wait_time) number(out, s.wait_time->value);
    if (s.abort_time) number(out, s.abort_time->value);
    put_varint(out, s.participants.size());
    for (const auto& p : s.participants) {
      prefix(out, p.comments);
      put_varint(out, ((player_code(p.player) << 1) | (p.at ? 1 : 0)) + 1);
      if (p.at) region(out, *p.at);
    }
    if (s.condition) condition(out, *s.condition);
    player(out, s.lead_player);
    put_varint(out, s.transitions.size());
    for (const auto& t : s.transitions) transition(out, t);
  }

  void setplay(Bytes& out, const ir::Setplay& sp) {
    const bool commented = !strip_ && !sp.comments.empty();
    const bool free_text = !strip_ && sp.comment.has_value();
    unsigned flags = (sp.id ? spb::kSpId : 0) | (sp.invertible ? spb::kSpInvertible : 0) |
                     (sp.invertible.value_or(false) ? spb::kSpInvertibleTrue : 0) |
                     (sp.version ? spb::kSpVersion : 0) | (free_text ? spb::kSpFreeText : 0) |
                     (sp.abort_condition ? spb::kSpAbortCond : 0) | (commented ? spb::kSpComments : 0);
    put_varint(out, flags);
    if (commented) comments(out, sp.comments);
    if (!strip_) str(out, sp.name);
    if (sp.id) uint(out, sp.id->value, "a setplay id");
    if (sp.version) str(out, *sp.version);
    if (free_text) str(out, sp.comment->text);
    put_varint(out, sp.parameters.size());
    for (const auto& p : sp.parameters) {
      prefix(out, p.comments);
      std::uint64_t name = 0;
      if (counting_) {
        str(out, p.name);
      } else {
        name = index_of(p.name);
      }
      put_varint(out, ((name << 2) | static_cast<std::uint64_t>(p.type)) + 1);
    }
    players(out, sp.players);
    if (sp.abort_condition) condition(out, *sp.abort_condition);
    put_varint(out, sp.steps.size());
    for (const auto& s : sp.steps) {
      Bytes body;
      step(body, s);
      put_varint(out, body.size());
      out += body;
    }
  }

  DiagnosticEngine& diagnostics_;
  bool strip_;
  bool counting_ = false;
  bool failed_ = false;
  unsigned depth_ = 0;
  std::size_t counted_ = 0;  // setplays
  Bytes setplays_;           // the written setplays, each after its size
  // Each string once (a deque: its elements never move, so the map's views
  // stay good), in order of first use; the rest are numbers about it.
  std::deque<std::string> strings_;
  std::vector<std::size_t> uses_;
  std::unordered_map<std::string_view, std::size_t> first_;  // into strings_
  std::vector<std::size_t> sorted_;  // the table, most used first: indices into strings_
  std::vector<std::uint64_t> rank_;  // by index into strings_: the place in the table
};

}  // namespace

std::optional<std::string> write_binary(const ir::Playbook& playbook, DiagnosticEngine& diagnostics,
                                        const BinaryWriteOptions& options) {
  BinaryStreamWriter out(diagnostics, options);
  for (const ir::Setplay& sp : playbook.setplays) out.count(sp);
  out.count_trailing(playbook.trailing_comments);
  for (const ir::Setplay& sp : playbook.setplays) out.write(sp);
  return out.finish(playbook.trailing_comments);
}

struct BinaryStreamWriter::Impl : Encoder {
  using Encoder::Encoder;
  bool ranked = false;
};

BinaryStreamWriter::BinaryStreamWriter(DiagnosticEngine& diagnostics, const BinaryWriteOptions& options)
    : impl_(std::make_unique<Impl>(diagnostics, options.strip)) {}
BinaryStreamWriter::~BinaryStreamWriter() = default;
void BinaryStreamWriter::count(const ir::Setplay& sp) { impl_->count_setplay(sp); }
void BinaryStreamWriter::count_trailing(const ir::Comments& trailing) { impl_->count_trailing(trailing); }
void BinaryStreamWriter::write(const ir::Setplay& sp) {
  if (!impl_->ranked) impl_->rank();
  impl_->ranked = true;
  impl_->write_setplay(sp);
}
std::optional<std::string> BinaryStreamWriter::finish(const ir::Comments& trailing) {
  if (!impl_->ranked) impl_->rank();
  impl_->ranked = true;
  return impl_->file(trailing);
}

}  // namespace setplay
