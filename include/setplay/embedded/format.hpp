// The constants of the binary playbook format (docs/binary-format.md), in one
// place for the encoder, the full decoder and the embedded reader. C++17,
// no includes beyond <stdint.h>, so that robot firmware (freestanding) can use it as is.
#pragma once

#include <stdint.h>

namespace setplay::spb {

// File header: magic, major, minor, flags (varint), payload length (varint).
inline constexpr uint8_t kMagic[4] = {0x89, 'S', 'P', 'B'};
inline constexpr uint8_t kMajor = 1;
inline constexpr uint8_t kMinor = 0;
inline constexpr uint64_t kFlagStripped = 1;  // comments, free text and setplay names dropped
inline constexpr uint64_t kKnownFlags = kFlagStripped;

// Limits every reader enforces (and the encoder refuses to exceed).
inline constexpr unsigned kMaxDepth = 64;                   // nested conditions/actions/points/regions
inline constexpr uint32_t kMaxFileSize = 0x7FFFFFFFu;  // offsets are 32-bit

// Sections, in this order; a reader skips ids it does not know.
inline constexpr uint8_t kSectionStrings = 1;
inline constexpr uint8_t kSectionSetplays = 2;
inline constexpr uint8_t kSectionTrailingComments = 3;  // optional

// In every position that holds a commentable node, this byte may come first:
// a comment list, then the node itself.
inline constexpr uint8_t kCommented = 0;

// Numbers start with one byte B:
//   B <  0xE8: the value (B - 112) / 2, i.e. -56 .. 59.5 in halves (one byte);
//   0xE8..0xEF: the integer 60 + ((B - 0xE8) << 8 | next byte), i.e. 60 .. 2107;
//   0xF0: an integer, zigzag varint;  0xF1: tenths, zigzag varint m, value m / 10;
//   0xF2: zigzag varint m, zigzag varint e, value m * 10^e (the canonical digits);
//   0xF3: an IEEE 754 double, 8 bytes little-endian, reserved for inf and NaN,
//         which no Setplay value is: never written, refused by both readers;
//   0xF4: a bare parameter name, STR;  0xF5..0xF8: an inline parameter
//   `(integer|decimal|ptVar|regVar :name N)`, STR.  0xF9..0xFF: invalid.
inline constexpr uint8_t kNumSmallLimit = 0xE8;
inline constexpr int kNumSmallBias = 112;
inline constexpr uint8_t kNumBig = 0xE8;  // 8 codes
inline constexpr int kNumBigBase = 60;
inline constexpr uint8_t kNumInteger = 0xF0;
inline constexpr uint8_t kNumTenths = 0xF1;
inline constexpr uint8_t kNumDecimal = 0xF2;
inline constexpr uint8_t kNumIeee = 0xF3;
inline constexpr uint8_t kNumParam = 0xF4;
inline constexpr uint8_t kNumParamTyped = 0xF5;  // + ParamType (0..3)
inline constexpr uint8_t kNumInvalid = 0xF9;

// A player list is one varint V: V odd = one player, PLAYER = V >> 1;
// V even = V >> 1 players follow.

// Points (tags 1-10) and regions (all of these; a point is a region).
enum PointTag : uint8_t {
  kPtFixed = 1,     // DEC x, DEC y
  kPtBall = 2,      //
  kPtPlayer = 3,    // PLAYER
  kPtRel = 4,       // DEC x, DEC y, POINT
  kPtSum = 5,       // POINT, POINT
  kPtParam = 6,     // STR (bare name)
  kPtParamTyped = 7,  // 7..10: inline `(integer|decimal|ptVar|regVar :name N)`, STR
  kRegNamed = 11,   // STR
  kRegTriang = 12,  // POINT x3
  kRegRec = 13,     // POINT x2
  kRegParam = 14,   // STR (bare name)
  kRegParamTyped = 15,  // 15..18, STR
  kRegArc = 0x20,   // | 1 radius_small, | 2 angle_begin, | 4 angle_span:
                    // POINT center, [DEC], DEC radius_large, [DEC], [DEC]
};

// Conditions.
enum CondTag : uint8_t {
  kCondTrue = 1, kCondFalse = 2,
  kCondAnd = 3, kCondOr = 4,  // count, COND...
  kCondNot = 5,               // COND
  kCondBallPos = 6,           // REGION
  kCondPlayerPos = 8,         // 8..11: | 1 min, | 2 max: PLIST, [INTV], [INTV], REGION
  kCondBallOwner = 12, kCondCanShoot = 13, kCondNearOffside = 14,  // PLIST
  kCondCanPassPl = 15,        // PLIST, PLIST
  kCondCanPassReg = 16,       // PLIST, REGION
  kCondCompare = 0x20,        // + subject*6 + op (0x20..0x37): SINT
  kCondPlayMode = 0x40,       // + mode (0x40..0x5F)
};
inline constexpr unsigned kCompareSubjects = 4;  // time, our_goals, opp_goals, goal_diff
inline constexpr unsigned kCompareOps = 6;       // < <= == != >= >
inline constexpr unsigned kPlayModes = 32;

// Actions.
enum ActTag : uint8_t {
  kActPos = 1,             // REGION
  kActBtoRegion = 2,       // 2..5: + 0 untyped, + 1 + kick type: REGION
  kActBtoPlayers = 6,      // 6..9: same, PLIST
  kActMark = 10,           // PLIST
  kActMarkLinePlayers = 11,  // PLIST
  kActMarkLineRegion = 12,   // REGION
  kActOline = 13, kActClear = 14, kActDribble = 15,  // REGION
  kActShoot = 16, kActHold = 17, kActIntercept = 18, kActStop = 19, kActMarkGoal = 20,
  kActReceiveBall = 21,
  kActTackle = 22,         // PLIST
  kActAttentionRegion = 23,  // REGION
  kActAttentionBall = 24, kActAttentionOppGoal = 25, kActAttentionOwnGoal = 26,
  kActAttentionPlayer = 27,  // PLAYER
  kActMoveToOffside = 28,  // DEC
  kActSeq = 29,            // count, ACTION...
};

// Transitions: a varint T = kind | 4 if a condition follows | (n + 1) << 3
// when n directives follow (0 << 3: no `:directives`). nextStep: UINT id first.
enum TransTag : uint8_t { kTransNext = 1, kTransFinish = 2, kTransAbort = 3 };
inline constexpr uint8_t kTransHasCondition = 4;
inline constexpr unsigned kTransDirectivesShift = 3;

// Directives: a varint ((action count << 1 | 1 for `dont`) + 1), PLIST, ACTION...
inline constexpr uint64_t kDirDont = 1;

// Step flags.
inline constexpr uint8_t kStepWait = 1, kStepAbort = 2, kStepCondition = 4, kStepComments = 8;

// Setplay flags (a varint).
inline constexpr unsigned kSpId = 1, kSpInvertible = 2, kSpInvertibleTrue = 4, kSpVersion = 8, kSpFreeText = 16,
                          kSpAbortCond = 32, kSpComments = 64;

// A player reference is one varint: even = role (string index << 1),
// odd = fixed player ((number << 2 | team) << 1 | 1), team 0 our, 1 opp, 2 any.
// Participation: varint ((PLAYER << 1 | has_region) + 1), then [REGION].
// Parameter: varint ((name << 2 | type) + 1).

}  // namespace setplay::spb
