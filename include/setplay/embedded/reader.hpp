// A reader of binary playbooks (docs/binary-format.md) for robot firmware:
// header-only C++17 that works on the bytes in place. No heap, no
// exceptions, no RTTI, no iostreams; nesting is bounded by kMaxDepth and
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

#include <stddef.h>
#include <stdint.h>

#include "setplay/embedded/crc32.hpp"
#include "setplay/embedded/format.hpp"

namespace setplay::embedded {

enum class Error : uint8_t { none, bad_magic, version, flags, truncated, checksum, bad_tag, bad_value, too_deep, trailing };

struct Status {
  Error error = Error::none;
  uint32_t offset = 0;  // where in the file
  uint32_t strings = 0;  // the string table's size, to check indices against
};

// What every cursor of one playbook shares: the bytes and the sticky status.
// Cursors point at it rather than carry both, so that a cursor is two
// offsets and a pointer (the many copies of cursors are most of the code).
struct Shared {
  const uint8_t* data = nullptr;
  Status status;
};

// A bounds-checked cursor over [pos, end) of the shared bytes.
class Cursor {
 public:
  Cursor() = default;
  Cursor(Shared* shared, uint32_t pos, uint32_t end) : shared_(shared), pos_(pos), end_(end) {}

  bool ok() const { return shared_ != nullptr && shared_->status.error == Error::none; }
  uint32_t pos() const { return pos_; }
  uint32_t end() const { return end_; }
  bool at_end() const { return pos_ >= end_; }

  void fail(Error e, uint32_t at) {
    if (ok()) shared_->status = Status{e, at};
    pos_ = end_;
  }
  uint8_t byte() {
    if (!ok() || pos_ >= end_) {
      fail(Error::truncated, pos_);
      return 0;
    }
    return shared_->data[pos_++];
  }
  uint64_t varint() {
    const uint32_t start = pos_;
    uint64_t v = 0;
    for (unsigned shift = 0; shift < 64; shift += 7) {
      uint8_t b = byte();
      if (shift == 63 && b > 1) break;
      v |= static_cast<uint64_t>(b & 0x7F) << shift;
      if ((b & 0x80) == 0) return v;
    }
    fail(Error::bad_value, start);
    return 0;
  }
  // A count of elements of at least one byte each; more than is left fails.
  uint32_t count() {
    const uint32_t start = pos_;
    uint64_t n = varint();
    if (n > end_ - pos_) {
      fail(Error::truncated, start);
      return 0;
    }
    return static_cast<uint32_t>(n);
  }
  // A string index, checked against the table.
  uint32_t index() {
    const uint32_t start = pos_;
    uint64_t v = varint();
    if (v >= strings()) fail(Error::bad_value, start);  // after an error, fail() keeps the first
    return static_cast<uint32_t>(v);
  }
  // The next `size`-prefixed block (a string, a section, a step) as its own
  // cursor; this one moves past it. A size past the end fails, as a count does.
  Cursor block() {
    const uint32_t size = count();
    Cursor inner(shared_, pos_, pos_ + size);
    pos_ += size;
    return inner;
  }
  // A block must be read to its end: bytes left over are an error.
  void expect_end() {
    if (!at_end()) fail(Error::trailing, pos_);
  }
  const uint8_t* data() const { return shared_ != nullptr ? shared_->data : nullptr; }
  // The string table's size (0 before it is read, and after an error).
  uint32_t strings() const { return shared_ != nullptr ? shared_->status.strings : 0; }

 private:
  Shared* shared_ = nullptr;
  uint32_t pos_ = 0;
  uint32_t end_ = 0;
};

// What a value slot holds: the node's first byte (a tag) and where it is.
struct Node {
  uint8_t tag = 0;
  uint32_t offset = 0;
};

struct Player {
  bool is_role = false;
  uint32_t role = 0;   // string index of the role name
  uint8_t team = 0;    // 0 our, 1 opp, 2 any
  uint32_t number = 0;
};

// A number as stored: `mantissa * 10^exponent`, or a parameter (string index).
struct Number {
  int64_t mantissa = 0;
  int32_t exponent = 0;
  bool is_param = false;
  uint8_t form = 0;  // the first byte as stored (spb::kNum*), which says how it was written
  uint32_t param = 0;
  // Good enough for a robot (not the correctly rounded double the decoder gives).
  double approx() const {
    double v = static_cast<double>(mantissa);
    for (int32_t e = exponent; e > 0; --e) v *= 10;
    for (int32_t e = exponent; e < 0; ++e) v /= 10;
    return v;
  }
};

namespace detail {

inline int64_t unzigzag(uint64_t v) {
  return static_cast<int64_t>(v >> 1) ^ -static_cast<int64_t>(v & 1);
}

// Value kinds for the table-driven skipper.
enum Kind : uint8_t { kEnd, kDec, kPoint, kRegion, kPlist, kPlayer, kStr, kCond, kAct, kConds, kActs, kSint, kInt };

inline Number number(Cursor& c) {
  Number n;
  const uint8_t b = c.byte();
  n.form = b;
  if (b < spb::kNumSmallLimit) {  // halves: an even `twice` is an integer, an odd one ends in .5
    const int twice = b - spb::kNumSmallBias;
    n.exponent = -(twice & 1);
    n.mantissa = (twice & 1) != 0 ? twice * 5 : twice >> 1;  // exact: `twice` is even
  } else if (b < spb::kNumInteger) {
    n.mantissa = spb::kNumBigBase + ((b - spb::kNumBig) << 8 | c.byte());
  } else if (b <= spb::kNumDecimal) {  // an integer, tenths or digits: a zigzag mantissa first
    n.mantissa = unzigzag(c.varint());
    n.exponent = b == spb::kNumTenths ? -1 : 0;
    if (b == spb::kNumDecimal) {
      int64_t e = unzigzag(c.varint());
      if (e < -400 || e > 400) c.fail(Error::bad_value, c.pos());
      n.exponent = static_cast<int32_t>(e);
    }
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

inline Player player_of(uint64_t v, Cursor& c, uint32_t at) {
  Player p;
  p.is_role = (v & 1) == 0;
  if (p.is_role) {
    p.role = static_cast<uint32_t>(v >> 1);
    if (p.role >= c.strings()) c.fail(Error::bad_value, at);
    return p;
  }
  p.team = static_cast<uint8_t>((v >> 1) & 3);
  p.number = static_cast<uint32_t>(v >> 3);
  if (p.team == 3) c.fail(Error::bad_value, at);
  return p;
}

// The children of a tagged node, as a string of Kinds ending in kEnd: every
// node shape of the format, once. The tables below map a tag to the offset
// of its shape here (kNoShape: the tag is invalid); a table and a loop are
// much smaller code than a switch per node family.
// Offsets into kShapes.
inline constexpr uint8_t kShNone = 0;
inline constexpr uint8_t kShDecDec = 1;
inline constexpr uint8_t kShPlayer = 4;
inline constexpr uint8_t kShDecDecPoint = 6;
inline constexpr uint8_t kShPointPoint = 10;
inline constexpr uint8_t kShStr = 13;
inline constexpr uint8_t kShPoint3 = 16;
inline constexpr uint8_t kShConds = 20;
inline constexpr uint8_t kShCond = 22;
inline constexpr uint8_t kShRegion = 24;
inline constexpr uint8_t kShPlist = 26;
inline constexpr uint8_t kShPlist2 = 28;
inline constexpr uint8_t kShPlistRegion = 31;
inline constexpr uint8_t kShSint = 34;
inline constexpr uint8_t kShPpos = 36;
inline constexpr uint8_t kShPposMinMax = 40;
inline constexpr uint8_t kShActs = 45;
inline constexpr uint8_t kShDec = 47;
inline constexpr uint8_t kNoShape = 0xFF;
inline constexpr uint8_t kShapes[] = {
    kEnd,                                    // kShNone
    kDec, kDec, kEnd,                        // kShDecDec
    kPlayer, kEnd,                           // kShPlayer
    kDec, kDec, kPoint, kEnd,                // kShDecDecPoint
    kPoint, kPoint, kEnd,                    // kShPointPoint (also rec)
    kStr, kEnd, kEnd,                        // kShStr (padding)
    kPoint, kPoint, kPoint, kEnd,            // kShPoint3 (triang)
    kConds, kEnd,                            // kShConds
    kCond, kEnd,                             // kShCond
    kRegion, kEnd,                           // kShRegion
    kPlist, kEnd,                            // kShPlist
    kPlist, kPlist, kEnd,                    // kShPlist2
    kPlist, kRegion, kEnd,                   // kShPlistRegion
    kSint, kEnd,                             // kShSint
    kPlist, kInt, kRegion, kEnd,             // kShPpos (min or max)
    kPlist, kInt, kInt, kRegion, kEnd,       // kShPposMinMax
    kActs, kEnd,                             // kShActs
    kDec, kEnd,                              // kShDec
};
// Points and regions by tag (0 .. kRegParamTyped + 3); arcs are handled by the caller.
inline constexpr uint8_t kRegionShapes[] = {
    kNoShape, kShDecDec, kShNone, kShPlayer, kShDecDecPoint, kShPointPoint, kShStr, kShStr, kShStr, kShStr, kShStr,
    kShStr, kShPoint3, kShPointPoint, kShStr, kShStr, kShStr, kShStr, kShStr,
};
// Conditions by tag (0 .. kCondCanPassReg); comparisons and play modes are ranges.
inline constexpr uint8_t kConditionShapes[] = {
    kNoShape, kShNone, kShNone, kShConds, kShConds, kShCond, kShRegion, kNoShape, kShPlistRegion, kShPpos, kShPpos,
    kShPposMinMax, kShPlist, kShPlist, kShPlist, kShPlist2, kShPlistRegion,
};
// Actions by tag (0 .. kActSeq).
inline constexpr uint8_t kActionShapes[] = {
    kNoShape, kShRegion, kShRegion, kShRegion, kShRegion, kShRegion, kShPlist, kShPlist, kShPlist, kShPlist,
    kShPlist, kShPlist, kShRegion, kShRegion, kShRegion, kShRegion, kShNone, kShNone, kShNone, kShNone,
    kShNone, kShNone, kShPlist, kShRegion, kShNone, kShNone, kShNone, kShPlayer, kShDec, kShActs,
};

// Each offset names the row it should (a shifted row would misread every file).
static_assert(kShapes[kShDecDec + 2] == kEnd && kShapes[kShPlayer] == kPlayer && kShapes[kShDecDecPoint + 2] == kPoint &&
                  kShapes[kShPointPoint + 2] == kEnd && kShapes[kShStr] == kStr && kShapes[kShPoint3 + 3] == kEnd &&
                  kShapes[kShConds] == kConds && kShapes[kShCond] == kCond && kShapes[kShRegion] == kRegion &&
                  kShapes[kShPlist + 1] == kEnd && kShapes[kShPlist2 + 1] == kPlist &&
                  kShapes[kShPlistRegion + 1] == kRegion && kShapes[kShSint] == kSint && kShapes[kShPpos + 1] == kInt &&
                  kShapes[kShPposMinMax + 2] == kInt && kShapes[kShActs] == kActs && kShapes[kShDec + 1] == kEnd &&
                  sizeof kShapes == kShDec + 2,
              "a shape offset does not name its row of kShapes");
static_assert(sizeof kRegionShapes == spb::kRegParamTyped + 4 && sizeof kConditionShapes == spb::kCondCanPassReg + 1 &&
                  sizeof kActionShapes == spb::kActSeq + 1,
              "a tag table does not cover its tags");

// The shape of a node of `kind` (kPoint, kRegion, kCond, kAct) with tag `t`.
inline uint8_t shape_of(uint8_t kind, uint8_t t) {
  if (kind == kCond) {
    if (t >= spb::kCondPlayMode) return t < spb::kCondPlayMode + spb::kPlayModes ? kShNone : kNoShape;
    if (t >= spb::kCondCompare) return t < spb::kCondCompare + spb::kCompareSubjects * spb::kCompareOps ? kShSint : kNoShape;
    return t < sizeof kConditionShapes ? kConditionShapes[t] : kNoShape;
  }
  if (kind == kAct) return t < sizeof kActionShapes ? kActionShapes[t] : kNoShape;
  const uint8_t limit = kind == kPoint ? spb::kPtParamTyped + 4 : sizeof kRegionShapes;
  return t < limit ? kRegionShapes[t] : kNoShape;
}

inline void skip_comments(Cursor& c) {
  for (uint32_t n = c.count(); n > 0 && c.ok(); --n) c.index();
}

// The varint that heads a directive, transition, participant or parameter,
// after the comment list that may come first.
inline uint64_t head_varint(Cursor& c) {
  uint64_t v = c.varint();
  if (v == spb::kCommented) {
    skip_comments(c);
    v = c.varint();
  }
  return v;
}

// Skips one value of `kind`. The walk is a loop over an explicit stack of the
// nodes still open, not a recursion: the worst case (kMaxDepth nested nodes)
// costs 65 small frames instead of 65 calls' worth of registers and locals,
// which matters on a robot with a few KiB of stack.
inline void skip(Cursor& c, uint8_t kind) {
  struct Open {
    uint32_t left;  // a list: `left` more of `kind`
    uint8_t kind;   // kEnd for a node: `next` is where its shape goes on in kShapes
    uint8_t next;
  };
  Open open[spb::kMaxDepth + 1];
  unsigned depth = 0;  // nodes open above the value being skipped
  for (;;) {
    if (!c.ok()) return;
    if (kind == kDec) {
      number(c);
    } else if (kind == kSint) {
      c.varint();
    } else if (kind == kStr) {
      c.index();
    } else if (kind == kPlayer) {
      const uint32_t at = c.pos();
      player_of(c.varint(), c, at);
    } else if (kind == kInt) {
      // An integer or a parameter: tenths (exponent -1), digits and halves with a .5 are not.
      const uint32_t at = c.pos();
      const Number n = number(c);
      if (!n.is_param && (n.exponent != 0 || n.form == spb::kNumDecimal)) return c.fail(Error::bad_value, at);
    } else if (kind == kPlist) {
      const uint32_t at = c.pos();
      const uint64_t v = c.varint();
      if ((v & 1) != 0) {
        player_of(v >> 1, c, at);
      } else {
        if ((v >> 1) > c.end() - c.pos()) return c.fail(Error::truncated, at);
        for (uint64_t i = 0; i < v >> 1 && c.ok(); ++i) player_of(c.varint(), c, at);
      }
    } else if (kind == kConds || kind == kActs) {
      // The last kind of its node's shape (and/or, seq): the list takes the node's frame.
      open[depth - 1] = Open{c.count(), kind == kConds ? kCond : kAct, 0};
    } else {  // a tagged node: a point, a region, a condition or an action
      if (depth >= spb::kMaxDepth) return c.fail(Error::too_deep, c.pos());
      uint8_t t = c.byte();
      if ((kind == kCond || kind == kAct) && t == spb::kCommented) {
        skip_comments(c);
        t = c.byte();
        if (t == spb::kCommented) return c.fail(Error::bad_tag, c.pos() - 1);
      }
      const uint32_t tag_at = c.pos() - 1;
      if (kind == kRegion && (t & ~7u) == spb::kRegArc) {  // center, [small], large, [begin], [span]
        uint32_t numbers = 1 + (t & 1) + ((t >> 1) & 1) + ((t >> 2) & 1);
        open[depth++] = Open{numbers, kDec, 0};
        kind = kPoint;
        continue;
      }
      const uint8_t shape = shape_of(kind, t);
      if (shape == kNoShape) return c.fail(Error::bad_tag, tag_at);
      open[depth++] = Open{0, kEnd, shape};
    }
    // The next value: the innermost open node's next kind; a finished node closes.
    for (;;) {
      if (depth == 0 || !c.ok()) return;
      Open& top = open[depth - 1];
      if (top.kind == kEnd && kShapes[top.next] != kEnd) {
        kind = kShapes[top.next++];
        break;
      }
      if (top.kind != kEnd && top.left > 0) {
        --top.left;
        kind = top.kind;
        break;
      }
      --depth;
    }
  }
}

}  // namespace detail

// A list of elements read one by one with next().
template <typename T>
class List {
 public:
  List() = default;
  List(Cursor c, uint32_t n) : cursor_(c), left_(n) {}
  uint32_t size_left() const { return left_; }
  bool next(T& out) {
    if (left_ == 0 || !cursor_.ok()) return false;
    --left_;
    out.read(cursor_);
    return cursor_.ok();
  }

 private:
  Cursor cursor_;
  uint32_t left_ = 0;
};

// A condition, action, point or region: its tag and where its body starts.
// The tags are those of format.hpp; children are read with a Cursor from
// body() and the detail:: functions, or skipped.
struct Tagged {
  uint8_t tag = 0;
  Cursor body_;
  void read_tagged(Cursor& c, uint8_t kind) {
    Cursor probe = c;
    uint8_t t = probe.byte();
    if (t == spb::kCommented) {
      detail::skip_comments(probe);
      t = probe.byte();
    }
    tag = t;
    body_ = probe;
    detail::skip(c, kind);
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
  uint32_t action_count = 0;
  Cursor actions_;
  void read(Cursor& c) {
    *this = Directive{};  // nothing stale from the previous element
    uint64_t v = detail::head_varint(c);
    if (v == 0) return c.fail(Error::bad_value, c.pos() - 1);
    --v;
    negated = (v & 1) != 0;
    if ((v >> 1) > c.end() - c.pos()) return c.fail(Error::truncated, c.pos());
    action_count = static_cast<uint32_t>(v >> 1);
    players_ = c;
    detail::skip(c, detail::kPlist);
    actions_ = c;
    for (uint32_t i = 0; i < action_count && c.ok(); ++i) detail::skip(c, detail::kAct);
  }
  List<Action> actions() const { return List<Action>(actions_, action_count); }
};

struct Transition {
  uint8_t kind = 0;  // spb::kTransNext, kTransFinish, kTransAbort
  uint32_t next_step = 0;
  bool has_condition = false;
  bool has_directives = false;
  Condition condition;
  uint32_t directive_count = 0;
  Cursor directives_;
  void read(Cursor& c) {
    *this = Transition{};  // nothing stale from the previous element
    uint64_t v = detail::head_varint(c);
    kind = static_cast<uint8_t>(v & 3);
    if (kind == 0) return c.fail(Error::bad_tag, c.pos() - 1);
    has_condition = (v & spb::kTransHasCondition) != 0;
    uint64_t dirs = v >> spb::kTransDirectivesShift;
    has_directives = dirs != 0;
    if (dirs > c.end() - c.pos() + 1) return c.fail(Error::truncated, c.pos());
    directive_count = has_directives ? static_cast<uint32_t>(dirs - 1) : 0;
    if (kind == spb::kTransNext) next_step = static_cast<uint32_t>(c.varint());
    if (has_condition) condition.read(c);
    directives_ = c;
    Directive d;
    for (uint32_t i = 0; i < directive_count && c.ok(); ++i) d.read(c);
  }
  List<Directive> directives() const { return List<Directive>(directives_, directive_count); }
};

struct Participant {
  Player player;
  bool has_region = false;
  Tagged region;
  void read(Cursor& c) {
    *this = Participant{};  // nothing stale from the previous element
    const uint32_t at = c.pos();
    uint64_t v = detail::head_varint(c);
    if (v == 0) return c.fail(Error::bad_value, at);
    --v;
    player = detail::player_of(v >> 1, c, at);
    has_region = (v & 1) != 0;
    if (has_region) region.read_tagged(c, detail::kRegion);
  }
};

struct Step {
  uint32_t id = 0;
  bool has_wait = false, has_abort = false, has_condition = false;
  Number wait_time, abort_time;
  Condition condition;
  Player lead;
  uint32_t participant_count = 0, transition_count = 0;
  Cursor participants_, transitions_;

  void read(Cursor& outer) {
    *this = Step{};  // nothing stale from the previous element
    Cursor c = outer.block();
    uint8_t flags = c.byte();
    if ((flags & ~15u) != 0) return c.fail(Error::bad_value, c.pos() - 1);
    if ((flags & spb::kStepComments) != 0) detail::skip_comments(c);
    id = static_cast<uint32_t>(c.varint());
    has_wait = (flags & spb::kStepWait) != 0;
    has_abort = (flags & spb::kStepAbort) != 0;
    has_condition = (flags & spb::kStepCondition) != 0;
    if (has_wait) wait_time = detail::number(c);
    if (has_abort) abort_time = detail::number(c);
    if (wait_time.is_param || abort_time.is_param) return c.fail(Error::bad_value, c.pos());
    participant_count = c.count();
    participants_ = c;
    Participant p;
    for (uint32_t i = 0; i < participant_count && c.ok(); ++i) p.read(c);
    if (has_condition) condition.read(c);
    const uint32_t at = c.pos();
    lead = detail::player_of(c.varint(), c, at);
    transition_count = c.count();
    transitions_ = c;
    Transition t;
    for (uint32_t i = 0; i < transition_count && c.ok(); ++i) t.read(c);
    c.expect_end();
  }
  List<Participant> participants() const { return List<Participant>(participants_, participant_count); }
  List<Transition> transitions() const { return List<Transition>(transitions_, transition_count); }
};

struct Setplay {
  bool has_id = false, invertible = false, has_abort_condition = false;
  uint32_t id = 0;
  uint32_t parameter_count = 0, role_count = 0, step_count = 0;
  Cursor players_, steps_;
  Condition abort_condition;
  uint8_t stripped = 0;  // set by the playbook before read()

  void read(Cursor& outer) {
    const uint8_t keep = stripped;
    *this = Setplay{};
    stripped = keep;
    Cursor c = outer.block();
    const uint32_t at = c.pos();
    uint64_t flags = c.varint();
    if (flags >= 128 || (stripped != 0 && (flags & (spb::kSpComments | spb::kSpFreeText)) != 0)) {
      return c.fail(Error::bad_value, at);
    }
    if ((flags & spb::kSpComments) != 0) detail::skip_comments(c);
    if (stripped == 0) c.index();  // name
    has_id = (flags & spb::kSpId) != 0;
    invertible = (flags & spb::kSpInvertibleTrue) != 0;
    if (has_id) id = static_cast<uint32_t>(c.varint());
    if ((flags & spb::kSpVersion) != 0) c.index();
    if ((flags & spb::kSpFreeText) != 0) c.index();
    parameter_count = c.count();
    for (uint32_t i = 0; i < parameter_count && c.ok(); ++i) {
      const uint32_t p_at = c.pos();
      const uint64_t v = detail::head_varint(c);
      if (v == 0 || ((v - 1) >> 2) >= c.strings()) c.fail(Error::bad_value, p_at);
    }
    players_ = c;
    detail::skip(c, detail::kPlist);
    has_abort_condition = (flags & spb::kSpAbortCond) != 0;
    if (has_abort_condition) abort_condition.read(c);
    step_count = c.count();
    steps_ = c;
    Step s;
    for (uint32_t i = 0; i < step_count && c.ok(); ++i) s.read(c);
    c.expect_end();
  }
  List<Step> steps() const { return List<Step>(steps_, step_count); }
};

class Playbook {
 public:
  Playbook() = default;
  // Cursors point at this object's status: it stays where it was opened.
  Playbook(const Playbook&) = delete;
  Playbook& operator=(const Playbook&) = delete;

  // Checks the header, the CRC and the whole structure. False on any problem;
  // error() says what and where.
  bool open(const uint8_t* data, size_t size) {
    shared_ = Shared{data, Status{}};
    have_strings_ = have_setplays_ = false;
    string_count_ = setplay_count_ = 0;
    if (size < 4 || size > spb::kMaxFileSize || data[0] != spb::kMagic[0] || data[1] != spb::kMagic[1] ||
        data[2] != spb::kMagic[2] || data[3] != spb::kMagic[3]) {
      shared_.status = Status{Error::bad_magic, 0};
      return false;
    }
    const auto n = static_cast<uint32_t>(size);
    Cursor c(&shared_, 4, n);
    if (c.byte() != spb::kMajor) {
      c.fail(Error::version, 4);
      return false;
    }
    c.byte();  // minor: newer minors only add sections, which are skipped
    const uint32_t flags_at = c.pos();
    uint64_t flags = c.varint();
    if ((flags & ~spb::kKnownFlags) != 0) c.fail(Error::flags, flags_at);
    stripped_ = static_cast<uint8_t>(flags & spb::kFlagStripped);
    uint64_t length = c.varint();
    if (!c.ok()) return false;
    if (length > n - c.pos() || n - c.pos() - length < 4) {
      c.fail(Error::truncated, n);
      return false;
    }
    const uint32_t payload_end = c.pos() + static_cast<uint32_t>(length);
    if (n > payload_end + 4) {
      c.fail(Error::trailing, payload_end + 4);
      return false;
    }
    uint32_t stored = 0;
    for (int i = 0; i < 4; ++i) stored |= static_cast<uint32_t>(data[payload_end + i]) << (8 * i);
    if (stored != spb::crc32(data + 4, payload_end - 4)) {
      c.fail(Error::checksum, payload_end);
      return false;
    }
    Cursor payload(&shared_, c.pos(), payload_end);
    unsigned last = 0;
    while (!payload.at_end() && payload.ok()) {
      const uint32_t id_at = payload.pos();
      uint8_t id = payload.byte();
      Cursor section = payload.block();
      if (id <= last) payload.fail(Error::bad_value, id_at);
      last = id;
      if (id == spb::kSectionStrings) {
        strings_ = section;
        string_count_ = section.count();
        shared_.status.strings = string_count_;
        have_strings_ = true;
        for (uint32_t i = 0; i < string_count_ && section.ok(); ++i) section.block();
        section.expect_end();
      } else if (id == spb::kSectionSetplays) {
        if (!have_strings_) payload.fail(Error::bad_value, id_at);
        setplay_count_ = section.count();
        setplays_ = section;
        Setplay sp;
        for (uint32_t i = 0; i < setplay_count_ && section.ok(); ++i) {
          sp.stripped = stripped_;
          sp.read(section);
        }
        section.expect_end();
        have_setplays_ = true;
      } else if (id == spb::kSectionTrailingComments) {
        detail::skip_comments(section);
        section.expect_end();
      }
    }
    if (ok() && !have_setplays_) shared_.status = Status{Error::bad_value, payload_end};
    return ok();
  }

  bool ok() const { return shared_.status.error == Error::none; }
  Status error() const { return shared_.status; }
  bool stripped() const { return stripped_ != 0; }
  uint32_t setplay_count() const { return setplay_count_; }
  uint32_t string_count() const { return string_count_; }

  class Setplays {
   public:
    Setplays(Cursor c, uint32_t n, uint8_t stripped) : list_(c, n), stripped_(stripped) {}
    bool next(Setplay& sp) {
      sp.stripped = stripped_;
      return list_.next(sp);
    }

   private:
    List<Setplay> list_;
    uint8_t stripped_;
  };
  Setplays setplays() const { return Setplays(setplays_, ok() ? setplay_count_ : 0, stripped_); }

  // The setplay with `:id id`; false when there is none.
  bool find(uint32_t id, Setplay& out) const {
    for (Setplays it = setplays(); it.next(out);) {
      if (out.has_id && out.id == id) return true;
    }
    return false;
  }

  // String number `index` (role, parameter and region names); false when out of range.
  bool string(uint32_t index, const char*& text, uint32_t& size) const {
    if (!ok() || index >= string_count_) return false;
    Cursor c = strings_;
    c.count();
    for (uint32_t i = 0; i < index; ++i) c.block();
    const Cursor s = c.block();
    size = s.end() - s.pos();
    text = reinterpret_cast<const char*>(shared_.data + s.pos());
    return c.ok();
  }

 private:
  Shared shared_;  // mutable through the cursors, which point at it
  Cursor strings_, setplays_;
  uint32_t string_count_ = 0, setplay_count_ = 0;
  uint8_t stripped_ = 0;
  bool have_strings_ = false;
  bool have_setplays_ = false;
};

}  // namespace setplay::embedded
