// A reader of binary playbooks (docs/binary-format.md) for robot firmware:
// header-only C++17 that works on the bytes in place. No heap, no
// exceptions, no RTTI, no iostreams; recursion is bounded by kMaxDepth and
// every read is bounds-checked. The first problem sets a sticky error with
// its byte offset; after that every read returns 0 and every list is empty.
//
//   setplay::embedded::Playbook pb;
//   if (!pb.open(data, size)) { report(pb.error().offset); return; }
//   setplay::embedded::Setplay sp;
//   for (auto it = pb.setplays(); it.next(sp);) {
//     setplay::embedded::Step st;
//     for (auto steps = sp.steps(); steps.next(st);) { ... }
//   }
//
// open() checks the header and the CRC and walks the whole file once, so a
// playbook that opened cleanly is known to be well formed; iterating it
// later still checks every read, but cannot fail.
#pragma once

#include <cstddef>
#include <cstdint>

#include "setplay/embedded/crc32.hpp"
#include "setplay/embedded/format.hpp"

namespace setplay::embedded {

enum class Error : std::uint8_t { none, bad_magic, version, flags, truncated, checksum, bad_tag, bad_value, too_deep, trailing };

struct Status {
  Error error = Error::none;
  std::uint32_t offset = 0;  // where in the file
  std::uint32_t strings = 0;  // the string table's size, to check indices against
};

// A bounds-checked cursor over [pos, end) that shares one Status.
class Cursor {
 public:
  Cursor() = default;
  Cursor(const std::uint8_t* data, std::uint32_t pos, std::uint32_t end, Status* status)
      : data_(data), pos_(pos), end_(end), status_(status) {}

  bool ok() const { return status_ != nullptr && status_->error == Error::none; }
  std::uint32_t pos() const { return pos_; }
  std::uint32_t end() const { return end_; }
  bool at_end() const { return pos_ >= end_; }

  void fail(Error e, std::uint32_t at) {
    if (ok()) *status_ = Status{e, at};
    pos_ = end_;
  }
  std::uint8_t byte() {
    if (!ok() || pos_ >= end_) {
      fail(Error::truncated, pos_);
      return 0;
    }
    return data_[pos_++];
  }
  std::uint64_t varint() {
    const std::uint32_t start = pos_;
    std::uint64_t v = 0;
    for (unsigned shift = 0; shift < 64; shift += 7) {
      std::uint8_t b = byte();
      if (shift == 63 && b > 1) break;
      v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
      if ((b & 0x80) == 0) return v;
    }
    fail(Error::bad_value, start);
    return 0;
  }
  // A count of elements of at least one byte each; more than is left fails.
  std::uint32_t count() {
    const std::uint32_t start = pos_;
    std::uint64_t n = varint();
    if (n > end_ - pos_) {
      fail(Error::truncated, start);
      return 0;
    }
    return static_cast<std::uint32_t>(n);
  }
  // A string index, checked against the table.
  std::uint32_t index() {
    const std::uint32_t start = pos_;
    std::uint64_t v = varint();
    if (ok() && v >= status_->strings) fail(Error::bad_value, start);
    return static_cast<std::uint32_t>(v);
  }
  void skip(std::uint64_t n) {
    if (n > end_ - pos_) {
      fail(Error::truncated, pos_);
      return;
    }
    pos_ += static_cast<std::uint32_t>(n);
  }
  // The next `size`-prefixed block as its own cursor; this one moves past it.
  Cursor block() {
    const std::uint32_t start = pos_;
    std::uint64_t size = varint();
    if (size > end_ - pos_) {
      fail(Error::truncated, start);
      return Cursor(data_, end_, end_, status_);
    }
    Cursor inner(data_, pos_, pos_ + static_cast<std::uint32_t>(size), status_);
    pos_ += static_cast<std::uint32_t>(size);
    return inner;
  }
  const std::uint8_t* data() const { return data_; }
  Status* status() const { return status_; }

 private:
  const std::uint8_t* data_ = nullptr;
  std::uint32_t pos_ = 0;
  std::uint32_t end_ = 0;
  Status* status_ = nullptr;
};

// What a value slot holds: the node's first byte (a tag) and where it is.
struct Node {
  std::uint8_t tag = 0;
  std::uint32_t offset = 0;
};

struct Player {
  bool is_role = false;
  std::uint32_t role = 0;   // string index of the role name
  std::uint8_t team = 0;    // 0 our, 1 opp, 2 any
  std::uint32_t number = 0;
};

// A number as stored: `mantissa * 10^exponent`, or a parameter (string index).
struct Number {
  std::int64_t mantissa = 0;
  std::int32_t exponent = 0;
  bool is_param = false;
  std::uint32_t param = 0;
  // Good enough for a robot (not the correctly rounded double the decoder gives).
  double approx() const {
    double v = static_cast<double>(mantissa);
    for (std::int32_t e = exponent; e > 0; --e) v *= 10;
    for (std::int32_t e = exponent; e < 0; ++e) v /= 10;
    return v;
  }
};

namespace detail {

inline std::int64_t unzigzag(std::uint64_t v) {
  return static_cast<std::int64_t>(v >> 1) ^ -static_cast<std::int64_t>(v & 1);
}

// Value kinds for the table-driven skipper.
enum Kind : std::uint8_t { kEnd, kDec, kPoint, kRegion, kPlist, kPlayer, kStr, kCond, kAct, kConds, kActs, kSint, kInt };

inline Number number(Cursor& c) {
  Number n;
  std::uint8_t b = c.byte();
  if (b < spb::kNumSmallLimit) {
    int twice = b - spb::kNumSmallBias;
    n.mantissa = twice % 2 == 0 ? twice / 2 : twice * 5;
    n.exponent = twice % 2 == 0 ? 0 : -1;
  } else if (b < spb::kNumInteger) {
    n.mantissa = spb::kNumBigBase + ((b - spb::kNumBig) << 8 | c.byte());
  } else if (b == spb::kNumInteger) {
    n.mantissa = unzigzag(c.varint());
  } else if (b == spb::kNumTenths) {
    n.mantissa = unzigzag(c.varint());
    n.exponent = -1;
  } else if (b == spb::kNumDecimal) {
    n.mantissa = unzigzag(c.varint());
    std::int64_t e = unzigzag(c.varint());
    if (e < -400 || e > 400) c.fail(Error::bad_value, c.pos());
    n.exponent = static_cast<std::int32_t>(e);
  } else if (b == spb::kNumIeee) {
    c.fail(Error::bad_value, c.pos() - 1);  // inf or NaN: no Setplay value is one
  } else if (b < spb::kNumInvalid) {
    n.is_param = true;
    n.param = c.index();
  } else {
    c.fail(Error::bad_tag, c.pos() - 1);
  }
  return n;
}

inline Player player_of(std::uint64_t v, Cursor& c, std::uint32_t at) {
  Player p;
  p.is_role = (v & 1) == 0;
  if (p.is_role) {
    p.role = static_cast<std::uint32_t>(v >> 1);
    if (c.ok() && c.status() != nullptr && p.role >= c.status()->strings) c.fail(Error::bad_value, at);
    return p;
  }
  p.team = static_cast<std::uint8_t>((v >> 1) & 3);
  p.number = static_cast<std::uint32_t>(v >> 3);
  if (p.team == 3) c.fail(Error::bad_value, at);
  return p;
}

// The children of a tagged node, as a string of Kinds, or nullptr for an
// unknown tag. One table per node family keeps the walking code small.
inline const std::uint8_t* point_shape(std::uint8_t t) {
  static const std::uint8_t shapes[][4] = {
      {kDec, kDec, kEnd}, {kEnd}, {kPlayer, kEnd}, {kDec, kDec, kPoint, kEnd}, {kPoint, kPoint, kEnd}, {kStr, kEnd},
  };
  if (t < spb::kPtFixed || t >= spb::kPtParamTyped + 4) return nullptr;
  return shapes[t < spb::kPtParam ? t - 1 : 5];
}

inline const std::uint8_t* region_shape(std::uint8_t t) {
  static const std::uint8_t named[] = {kStr, kEnd}, triang[] = {kPoint, kPoint, kPoint, kEnd},
                            rec[] = {kPoint, kPoint, kEnd};
  if (t < spb::kRegNamed) return point_shape(t);
  if (t == spb::kRegNamed || (t >= spb::kRegParam && t < spb::kRegParamTyped + 4)) return named;
  if (t == spb::kRegTriang) return triang;
  if (t == spb::kRegRec) return rec;
  return nullptr;  // arcs are handled by the caller (optional fields)
}

inline const std::uint8_t* condition_shape(std::uint8_t t) {
  static const std::uint8_t none[] = {kEnd}, conds[] = {kConds, kEnd}, cond[] = {kCond, kEnd},
                            region[] = {kRegion, kEnd}, plist[] = {kPlist, kEnd}, pl2[] = {kPlist, kPlist, kEnd},
                            plreg[] = {kPlist, kRegion, kEnd}, sint[] = {kSint, kEnd},
                            ppos[4][5] = {{kPlist, kRegion, kEnd},
                                          {kPlist, kInt, kRegion, kEnd},
                                          {kPlist, kInt, kRegion, kEnd},
                                          {kPlist, kInt, kInt, kRegion, kEnd}};
  if (t >= spb::kCondPlayMode) return t < spb::kCondPlayMode + spb::kPlayModes ? none : nullptr;
  if (t >= spb::kCondCompare) return t < spb::kCondCompare + spb::kCompareSubjects * spb::kCompareOps ? sint : nullptr;
  switch (t) {
    case spb::kCondTrue: case spb::kCondFalse: return none;
    case spb::kCondAnd: case spb::kCondOr: return conds;
    case spb::kCondNot: return cond;
    case spb::kCondBallPos: return region;
    case spb::kCondBallOwner: case spb::kCondCanShoot: case spb::kCondNearOffside: return plist;
    case spb::kCondCanPassPl: return pl2;
    case spb::kCondCanPassReg: return plreg;
    default: return t >= spb::kCondPlayerPos && t < spb::kCondPlayerPos + 4 ? ppos[t - spb::kCondPlayerPos] : nullptr;
  }
}

inline const std::uint8_t* action_shape(std::uint8_t t) {
  static const std::uint8_t none[] = {kEnd}, region[] = {kRegion, kEnd}, plist[] = {kPlist, kEnd},
                            player[] = {kPlayer, kEnd}, dec[] = {kDec, kEnd}, acts[] = {kActs, kEnd};
  if (t >= spb::kActBtoRegion && t < spb::kActBtoPlayers) return region;
  if (t >= spb::kActBtoPlayers && t < spb::kActBtoPlayers + 4) return plist;
  switch (t) {
    case spb::kActPos: case spb::kActMarkLineRegion: case spb::kActOline: case spb::kActClear:
    case spb::kActDribble: case spb::kActAttentionRegion: return region;
    case spb::kActMark: case spb::kActMarkLinePlayers: case spb::kActTackle: return plist;
    case spb::kActAttentionPlayer: return player;
    case spb::kActMoveToOffside: return dec;
    case spb::kActSeq: return acts;
    default: return t >= spb::kActShoot && t <= spb::kActAttentionOwnGoal && t != spb::kActTackle &&
                            t != spb::kActAttentionRegion ? none : nullptr;
  }
}

inline void skip_comments(Cursor& c) {
  for (std::uint32_t n = c.count(); n > 0 && c.ok(); --n) c.index();
}

// Skips one value of `kind`; `depth` bounds the recursion.
inline void skip(Cursor& c, std::uint8_t kind, unsigned depth);

inline void skip_shape(Cursor& c, const std::uint8_t* shape, unsigned depth, std::uint32_t tag_at) {
  if (shape == nullptr) return c.fail(Error::bad_tag, tag_at);
  for (; *shape != kEnd && c.ok(); ++shape) skip(c, *shape, depth);
}

inline void skip(Cursor& c, std::uint8_t kind, unsigned depth) {
  if (!c.ok()) return;
  const bool nested = kind == kPoint || kind == kRegion || kind == kCond || kind == kAct;
  if (nested && depth >= spb::kMaxDepth) return c.fail(Error::too_deep, c.pos());
  const std::uint32_t at = c.pos();
  switch (kind) {
    case kDec: number(c); return;
    case kSint: c.varint(); return;
    case kStr: c.index(); return;
    case kPlayer: player_of(c.varint(), c, at); return;
    case kInt: {
      Cursor peek = c;
      std::uint8_t b = peek.byte();
      if (b == spb::kNumTenths || b == spb::kNumDecimal || b == spb::kNumIeee) return c.fail(Error::bad_value, at);
      Number n = number(c);
      if (!n.is_param && n.exponent != 0) c.fail(Error::bad_value, at);
      return;
    }
    case kPlist: {
      std::uint64_t v = c.varint();
      if ((v & 1) != 0) return (void)player_of(v >> 1, c, at);
      if ((v >> 1) > c.end() - c.pos()) return c.fail(Error::truncated, at);
      for (std::uint64_t i = 0; i < v >> 1 && c.ok(); ++i) player_of(c.varint(), c, at);
      return;
    }
    case kConds: case kActs: {
      for (std::uint32_t n = c.count(); n > 0 && c.ok(); --n) skip(c, kind == kConds ? kCond : kAct, depth);
      return;
    }
    default: break;
  }
  std::uint8_t t = c.byte();
  if ((kind == kCond || kind == kAct) && t == spb::kCommented) {
    skip_comments(c);
    t = c.byte();
    if (t == spb::kCommented) return c.fail(Error::bad_tag, c.pos() - 1);
  }
  const std::uint32_t tag_at = c.pos() - 1;
  if (kind == kPoint) return skip_shape(c, point_shape(t), depth + 1, tag_at);
  if (kind == kCond) return skip_shape(c, condition_shape(t), depth + 1, tag_at);
  if (kind == kAct) return skip_shape(c, action_shape(t), depth + 1, tag_at);
  if ((t & ~7u) == spb::kRegArc) {  // center, [small], large, [begin], [span]
    skip(c, kPoint, depth + 1);
    for (unsigned bit = 0; bit < 4 && c.ok(); ++bit) {
      if (bit == 1 || ((t >> (bit == 0 ? 0 : bit - 1)) & 1) != 0) number(c);
    }
    return;
  }
  skip_shape(c, region_shape(t), depth + 1, tag_at);
}

}  // namespace detail

// A list of elements read one by one with next().
template <typename T>
class List {
 public:
  List() = default;
  List(Cursor c, std::uint32_t n) : cursor_(c), left_(n) {}
  std::uint32_t size_left() const { return left_; }
  bool next(T& out) {
    if (left_ == 0 || !cursor_.ok()) return false;
    --left_;
    out.read(cursor_);
    return cursor_.ok();
  }

 private:
  Cursor cursor_;
  std::uint32_t left_ = 0;
};

// A condition, action, point or region: its tag and where its body starts.
// The tags are those of format.hpp; children are read with a Cursor from
// body() and the detail:: functions, or skipped.
struct Tagged {
  std::uint8_t tag = 0;
  Cursor body_;
  void read_tagged(Cursor& c, std::uint8_t kind) {
    Cursor probe = c;
    std::uint8_t t = probe.byte();
    if (t == spb::kCommented) {
      detail::skip_comments(probe);
      t = probe.byte();
    }
    tag = t;
    body_ = probe;
    detail::skip(c, kind, 0);
  }
  Cursor body() const { return body_; }
};
struct Condition : Tagged {
  void read(Cursor& c) { read_tagged(c, detail::kCond); }
};
struct Action : Tagged {
  void read(Cursor& c) { read_tagged(c, detail::kAct); }
};

struct Directive {
  bool negated = false;
  Cursor players_;  // a PLIST
  std::uint32_t action_count = 0;
  Cursor actions_;
  void read(Cursor& c) {
    *this = Directive{};  // nothing stale from the previous element
    std::uint64_t v = c.varint();
    if (v == spb::kCommented) {
      detail::skip_comments(c);
      v = c.varint();
    }
    if (v == 0) return c.fail(Error::bad_value, c.pos() - 1);
    --v;
    negated = (v & 1) != 0;
    if ((v >> 1) > c.end() - c.pos()) return c.fail(Error::truncated, c.pos());
    action_count = static_cast<std::uint32_t>(v >> 1);
    players_ = c;
    detail::skip(c, detail::kPlist, 0);
    actions_ = c;
    for (std::uint32_t i = 0; i < action_count && c.ok(); ++i) detail::skip(c, detail::kAct, 0);
  }
  List<Action> actions() const { return List<Action>(actions_, action_count); }
};

struct Transition {
  std::uint8_t kind = 0;  // spb::kTransNext, kTransFinish, kTransAbort
  std::uint32_t next_step = 0;
  bool has_condition = false;
  bool has_directives = false;
  Condition condition;
  std::uint32_t directive_count = 0;
  Cursor directives_;
  void read(Cursor& c) {
    *this = Transition{};  // nothing stale from the previous element
    std::uint64_t v = c.varint();
    if (v == spb::kCommented) {
      detail::skip_comments(c);
      v = c.varint();
    }
    kind = static_cast<std::uint8_t>(v & 3);
    if (kind == 0) return c.fail(Error::bad_tag, c.pos() - 1);
    has_condition = (v & spb::kTransHasCondition) != 0;
    std::uint64_t dirs = v >> spb::kTransDirectivesShift;
    has_directives = dirs != 0;
    if (dirs > c.end() - c.pos() + 1) return c.fail(Error::truncated, c.pos());
    directive_count = has_directives ? static_cast<std::uint32_t>(dirs - 1) : 0;
    if (kind == spb::kTransNext) next_step = static_cast<std::uint32_t>(c.varint());
    if (has_condition) condition.read(c);
    directives_ = c;
    Directive d;
    for (std::uint32_t i = 0; i < directive_count && c.ok(); ++i) d.read(c);
  }
  List<Directive> directives() const { return List<Directive>(directives_, directive_count); }
};

struct Participant {
  Player player;
  bool has_region = false;
  Tagged region;
  void read(Cursor& c) {
    *this = Participant{};  // nothing stale from the previous element
    const std::uint32_t at = c.pos();
    std::uint64_t v = c.varint();
    if (v == spb::kCommented) {
      detail::skip_comments(c);
      v = c.varint();
    }
    if (v == 0) return c.fail(Error::bad_value, at);
    --v;
    player = detail::player_of(v >> 1, c, at);
    has_region = (v & 1) != 0;
    if (has_region) region.read_tagged(c, detail::kRegion);
  }
};

struct Step {
  std::uint32_t id = 0;
  bool has_wait = false, has_abort = false, has_condition = false;
  Number wait_time, abort_time;
  Condition condition;
  Player lead;
  std::uint32_t participant_count = 0, transition_count = 0;
  Cursor participants_, transitions_;

  void read(Cursor& outer) {
    *this = Step{};  // nothing stale from the previous element
    Cursor c = outer.block();
    std::uint8_t flags = c.byte();
    if ((flags & ~15u) != 0) return c.fail(Error::bad_value, c.pos() - 1);
    if ((flags & spb::kStepComments) != 0) detail::skip_comments(c);
    id = static_cast<std::uint32_t>(c.varint());
    has_wait = (flags & spb::kStepWait) != 0;
    has_abort = (flags & spb::kStepAbort) != 0;
    has_condition = (flags & spb::kStepCondition) != 0;
    if (has_wait) wait_time = detail::number(c);
    if (has_abort) abort_time = detail::number(c);
    if (wait_time.is_param || abort_time.is_param) return c.fail(Error::bad_value, c.pos());
    participant_count = c.count();
    participants_ = c;
    Participant p;
    for (std::uint32_t i = 0; i < participant_count && c.ok(); ++i) p.read(c);
    if (has_condition) condition.read(c);
    const std::uint32_t at = c.pos();
    lead = detail::player_of(c.varint(), c, at);
    transition_count = c.count();
    transitions_ = c;
    Transition t;
    for (std::uint32_t i = 0; i < transition_count && c.ok(); ++i) t.read(c);
    if (c.ok() && !c.at_end()) c.fail(Error::trailing, c.pos());
  }
  List<Participant> participants() const { return List<Participant>(participants_, participant_count); }
  List<Transition> transitions() const { return List<Transition>(transitions_, transition_count); }
};

struct Setplay {
  bool has_id = false, invertible = false, has_abort_condition = false;
  std::uint32_t id = 0;
  std::uint32_t parameter_count = 0, role_count = 0, step_count = 0;
  Cursor players_, steps_;
  Condition abort_condition;
  std::uint8_t stripped = 0;  // set by the playbook before read()

  void read(Cursor& outer) {
    const std::uint8_t keep = stripped;
    *this = Setplay{};
    stripped = keep;
    Cursor c = outer.block();
    const std::uint32_t at = c.pos();
    std::uint64_t flags = c.varint();
    if (flags >= 128 || (stripped != 0 && (flags & (spb::kSpComments | spb::kSpFreeText)) != 0)) {
      return c.fail(Error::bad_value, at);
    }
    if ((flags & spb::kSpComments) != 0) detail::skip_comments(c);
    if (stripped == 0) c.index();  // name
    has_id = (flags & spb::kSpId) != 0;
    invertible = (flags & spb::kSpInvertibleTrue) != 0;
    if (has_id) id = static_cast<std::uint32_t>(c.varint());
    if ((flags & spb::kSpVersion) != 0) c.index();
    if ((flags & spb::kSpFreeText) != 0) c.index();
    parameter_count = c.count();
    for (std::uint32_t i = 0; i < parameter_count && c.ok(); ++i) {
      const std::uint32_t p_at = c.pos();
      std::uint64_t v = c.varint();
      if (v == spb::kCommented) {
        detail::skip_comments(c);
        v = c.varint();
      }
      if (c.ok() && (v == 0 || ((v - 1) >> 2) >= status_strings(c))) c.fail(Error::bad_value, p_at);
    }
    players_ = c;
    detail::skip(c, detail::kPlist, 0);
    has_abort_condition = (flags & spb::kSpAbortCond) != 0;
    if (has_abort_condition) abort_condition.read(c);
    step_count = c.count();
    steps_ = c;
    Step s;
    for (std::uint32_t i = 0; i < step_count && c.ok(); ++i) s.read(c);
    if (c.ok() && !c.at_end()) c.fail(Error::trailing, c.pos());
  }
  List<Step> steps() const { return List<Step>(steps_, step_count); }
  static std::uint32_t status_strings(const Cursor& c) { return c.status()->strings; }
};

class Playbook {
 public:
  Playbook() = default;
  // Cursors point at this object's status: it stays where it was opened.
  Playbook(const Playbook&) = delete;
  Playbook& operator=(const Playbook&) = delete;

  // Checks the header, the CRC and the whole structure. False on any problem;
  // error() says what and where.
  bool open(const std::uint8_t* data, std::size_t size) {
    status_ = Status{};
    data_ = data;
    have_strings_ = have_setplays_ = false;
    string_count_ = setplay_count_ = 0;
    if (size < 4 || size > spb::kMaxFileSize || data[0] != spb::kMagic[0] || data[1] != spb::kMagic[1] ||
        data[2] != spb::kMagic[2] || data[3] != spb::kMagic[3]) {
      status_ = Status{Error::bad_magic, 0};
      return false;
    }
    const auto n = static_cast<std::uint32_t>(size);
    Cursor c(data, 4, n, &status_);
    if (c.byte() != spb::kMajor) {
      c.fail(Error::version, 4);
      return false;
    }
    c.byte();  // minor: newer minors only add sections, which are skipped
    const std::uint32_t flags_at = c.pos();
    std::uint64_t flags = c.varint();
    if ((flags & ~spb::kKnownFlags) != 0) c.fail(Error::flags, flags_at);
    stripped_ = static_cast<std::uint8_t>(flags & spb::kFlagStripped);
    std::uint64_t length = c.varint();
    if (!c.ok()) return false;
    if (length > n - c.pos() || n - c.pos() - length < 4) {
      c.fail(Error::truncated, n);
      return false;
    }
    const std::uint32_t payload_end = c.pos() + static_cast<std::uint32_t>(length);
    if (n > payload_end + 4) {
      c.fail(Error::trailing, payload_end + 4);
      return false;
    }
    std::uint32_t stored = 0;
    for (int i = 0; i < 4; ++i) stored |= static_cast<std::uint32_t>(data[payload_end + i]) << (8 * i);
    if (stored != spb::crc32(data + 4, payload_end - 4)) {
      c.fail(Error::checksum, payload_end);
      return false;
    }
    Cursor payload(data, c.pos(), payload_end, &status_);
    unsigned last = 0;
    while (!payload.at_end() && payload.ok()) {
      const std::uint32_t id_at = payload.pos();
      std::uint8_t id = payload.byte();
      Cursor section = payload.block();
      if (id <= last) payload.fail(Error::bad_value, id_at);
      last = id;
      if (id == spb::kSectionStrings) {
        strings_ = section;
        string_count_ = section.count();
        status_.strings = string_count_;
        have_strings_ = true;
        for (std::uint32_t i = 0; i < string_count_ && section.ok(); ++i) section.skip(section.varint());
        if (section.ok() && !section.at_end()) section.fail(Error::trailing, section.pos());
      } else if (id == spb::kSectionSetplays) {
        if (!have_strings_) payload.fail(Error::bad_value, id_at);
        setplay_count_ = section.count();
        setplays_ = section;
        Setplay sp;
        for (std::uint32_t i = 0; i < setplay_count_ && section.ok(); ++i) {
          sp.stripped = stripped_;
          sp.read(section);
        }
        if (section.ok() && !section.at_end()) section.fail(Error::trailing, section.pos());
        have_setplays_ = true;
      } else if (id == spb::kSectionTrailingComments) {
        detail::skip_comments(section);
        if (section.ok() && !section.at_end()) section.fail(Error::trailing, section.pos());
      }
    }
    if (ok() && !have_setplays_) status_ = Status{Error::bad_value, payload_end};
    return ok();
  }

  bool ok() const { return status_.error == Error::none; }
  Status error() const { return status_; }
  bool stripped() const { return stripped_ != 0; }
  std::uint32_t setplay_count() const { return setplay_count_; }
  std::uint32_t string_count() const { return string_count_; }

  class Setplays {
   public:
    Setplays(Cursor c, std::uint32_t n, std::uint8_t stripped) : list_(c, n), stripped_(stripped) {}
    bool next(Setplay& sp) {
      sp.stripped = stripped_;
      return list_.next(sp);
    }

   private:
    List<Setplay> list_;
    std::uint8_t stripped_;
  };
  Setplays setplays() const { return Setplays(setplays_, ok() ? setplay_count_ : 0, stripped_); }

  // The setplay with `:id id`; false when there is none.
  bool find(std::uint32_t id, Setplay& out) const {
    for (Setplays it = setplays(); it.next(out);) {
      if (out.has_id && out.id == id) return true;
    }
    return false;
  }

  // String number `index` (role, parameter and region names); false when out of range.
  bool string(std::uint32_t index, const char*& text, std::uint32_t& size) const {
    if (!ok() || index >= string_count_) return false;
    Cursor c = strings_;
    c.count();
    for (std::uint32_t i = 0; i < index; ++i) c.skip(c.varint());
    size = static_cast<std::uint32_t>(c.varint());
    text = reinterpret_cast<const char*>(data_ + c.pos());
    return c.ok() && size <= c.end() - c.pos();
  }

 private:
  const std::uint8_t* data_ = nullptr;
  Status status_;
  Cursor strings_, setplays_;
  std::uint32_t string_count_ = 0, setplay_count_ = 0;
  std::uint8_t stripped_ = 0;
  bool have_strings_ = false;
  bool have_setplays_ = false;
};

}  // namespace setplay::embedded
