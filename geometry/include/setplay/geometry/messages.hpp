// Sizes and spelling of the start message of docs/language.md §10.
//
// Full form: `S<id>`, then one space-separated argument per parameter (in
// declaration order), then one per role (in `:players` order, the jersey
// number of the player chosen):   S0 10 7 11
//
// Compact form (the 2D team's, for the 10-character say budget): `S`, the id
// in exactly 3 characters, one character per role: `1`-`9`, `a` = 10,
// `b` = 11. Parameters are not sent.   S000a7b
// With 7 to 11 roles that would not fit 10 characters, so the engine packs
// them (docs/runtime.md §7.2): `P`, the id in 3 characters, the rank of the
// arrangement of jerseys in 5 base-62 digits, 9 characters for any count.
// The sizes below count that packed form; format_compact_start_message
// spells only the one-character-per-role form (runtime's codec spells both).
//
// Sizes are worst cases, so a check made before the game holds for any
// instantiation. The widths we assume (docs/leagues.md, "Start messages"):
//   integer parameter  2   ppos counts are 0..11
//   decimal parameter  6   one fractional digit, |value| < 1000: "-180.5"
//   point parameter   13   two decimals and a space: "-52.5 -34.0"
//   region parameter  18   a named region, by name; the longest is
//                          "their_middle_field". Other shapes cannot be sent.
//   role               2   jersey numbers 1..11
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "setplay/geometry/league.hpp"
#include "setplay/geometry/shape.hpp"

namespace setplay::geometry {

enum class ArgumentKind : unsigned char { integer, decimal, point, region };

inline constexpr std::size_t kIntegerArgumentWidth = 2;
inline constexpr std::size_t kDecimalArgumentWidth = 6;
inline constexpr std::size_t kPointArgumentWidth = 2 * kDecimalArgumentWidth + 1;
inline constexpr std::size_t kRegionArgumentWidth = 18;
inline constexpr std::size_t kRoleArgumentWidth = 2;
// The compact id field: 3 characters, so ids -99..999.
inline constexpr std::int64_t kCompactIdMin = -99;
inline constexpr std::int64_t kCompactIdMax = 999;
// One character per role up to 6 roles (S + 3 + 6 = 10); 7..11 roles packed in 9.
inline constexpr std::size_t kCompactPlainRoles = 6;
inline constexpr std::size_t kCompactPackedRoles = 11;
inline constexpr std::size_t kCompactPackedSize = 1 + 3 + 5;

std::size_t worst_case_width(ArgumentKind kind);

struct StartMessageSize {
  std::size_t full = 0;          // worst case of the full form
  bool full_has_spaces = false;  // it has at least one argument
  std::size_t compact = 0;       // the compact form (exact: fixed widths)
  bool compact_packed = false;   // 7..11 roles: the packed form (`P...`, 9 characters)
  bool compact_id_fits = true;   // the id is in kCompactIdMin..kCompactIdMax
  bool compact_drops_parameters = false;  // the setplay has parameters
};

StartMessageSize start_message_size(std::int64_t setplay_id, std::span<const ArgumentKind> parameters,
                                    std::size_t role_count);

enum class StartForm : unsigned char { full, compact, none };

// The form a team in this league can send: the full form if it fits the
// budget (and the league allows spaces), else the compact form if its id fits
// and it fits the budget, else none. A league without a budget always gets
// the full form. The compact form loses the parameters: check
// `compact_drops_parameters`.
StartForm choose_start_form(const StartMessageSize& size, const LeagueProfile& league);

// Argument spelling.
std::string format_integer_argument(std::int64_t value);
// At most one fractional digit, "-0" and a trailing ".0" dropped: 10, -52.5.
std::string format_decimal_argument(double value);
std::string format_point_argument(Vec2 p);  // "x y"

// The full form from already-spelt arguments and the chosen jersey numbers.
std::string format_start_message(std::int64_t setplay_id, std::span<const std::string> arguments,
                                 std::span<const int> jerseys);
// The compact form; nullopt when the id does not fit 3 characters or a jersey
// is not 1..11. Ids are zero-padded: 7 -> "007", -7 -> "-07".
std::optional<std::string> format_compact_start_message(std::int64_t setplay_id, std::span<const int> jerseys);
// A full-form message of exactly the worst-case size, for diagnostics and
// drawings: "S12 -180.5 11 11".
std::string worst_case_start_message(std::int64_t setplay_id, std::span<const ArgumentKind> parameters,
                                     std::size_t role_count);

// One compact role character: 1..9 -> '1'..'9', 10 -> 'a', 11 -> 'b'.
std::optional<char> compact_jersey(int jersey);
std::optional<int> parse_compact_jersey(char c);

}  // namespace setplay::geometry
