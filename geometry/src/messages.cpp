#include "setplay/geometry/messages.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace setplay::geometry {

namespace {

std::string worst_case_argument(ArgumentKind kind) {
  switch (kind) {
    case ArgumentKind::integer: return "11";
    case ArgumentKind::decimal: return "-180.5";
    case ArgumentKind::point: return "-180.5 -180.5";
    case ArgumentKind::region: return "their_middle_field";
  }
  return {};
}

bool compact_id_fits(std::int64_t id) { return id >= kCompactIdMin && id <= kCompactIdMax; }

// The id in exactly 3 characters: 7 -> "007", -7 -> "-07".
std::string compact_id(std::int64_t id) {
  const bool negative = id < 0;
  std::string digits = std::to_string(negative ? -id : id);
  const std::size_t width = negative ? 2 : 3;
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return negative ? "-" + digits : digits;
}

}  // namespace

std::size_t worst_case_width(ArgumentKind kind) {
  switch (kind) {
    case ArgumentKind::integer: return kIntegerArgumentWidth;
    case ArgumentKind::decimal: return kDecimalArgumentWidth;
    case ArgumentKind::point: return kPointArgumentWidth;
    case ArgumentKind::region: return kRegionArgumentWidth;
  }
  return 0;
}

StartMessageSize start_message_size(std::int64_t setplay_id, std::span<const ArgumentKind> parameters,
                                    std::size_t role_count) {
  StartMessageSize size;
  const std::size_t id_width = std::to_string(setplay_id).size();
  size.full = 1 + id_width;
  for (const ArgumentKind kind : parameters) size.full += 1 + worst_case_width(kind);
  size.full += role_count * (1 + kRoleArgumentWidth);
  size.full_has_spaces = !parameters.empty() || role_count > 0;
  size.compact_id_fits = compact_id_fits(setplay_id);
  size.compact_packed = size.compact_id_fits && role_count > kCompactPlainRoles && role_count <= kCompactPackedRoles;
  size.compact = size.compact_packed ? kCompactPackedSize : 1 + (size.compact_id_fits ? 3 : id_width) + role_count;
  size.compact_drops_parameters = !parameters.empty();
  return size;
}

StartForm choose_start_form(const StartMessageSize& size, const LeagueProfile& league) {
  if (!league.message_budget) return StartForm::full;
  const std::size_t budget = *league.message_budget;
  if (size.full <= budget && (league.message_spaces_allowed || !size.full_has_spaces)) return StartForm::full;
  if (size.compact_id_fits && size.compact <= budget) return StartForm::compact;
  return StartForm::none;
}

std::string format_integer_argument(std::int64_t value) { return std::to_string(value); }

std::string format_decimal_argument(double value) {
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                       std::chars_format::fixed, 1);
  if (ec != std::errc{}) return "nan";
  std::string text(buffer.data(), end);
  if (text.size() >= 2 && text.ends_with(".0")) text.resize(text.size() - 2);
  if (text == "-0") text = "0";
  return text;
}

std::string format_point_argument(Vec2 p) { return format_decimal_argument(p.x) + " " + format_decimal_argument(p.y); }

std::string format_start_message(std::int64_t setplay_id, std::span<const std::string> arguments,
                                 std::span<const int> jerseys) {
  std::string text = "S" + std::to_string(setplay_id);
  for (const std::string& argument : arguments) text += " " + argument;
  for (const int jersey : jerseys) text += " " + std::to_string(jersey);
  return text;
}

std::optional<std::string> format_compact_start_message(std::int64_t setplay_id, std::span<const int> jerseys) {
  if (!compact_id_fits(setplay_id)) return std::nullopt;
  std::string text = "S" + compact_id(setplay_id);
  for (const int jersey : jerseys) {
    const auto c = compact_jersey(jersey);
    if (!c) return std::nullopt;
    text += *c;
  }
  return text;
}

std::string worst_case_start_message(std::int64_t setplay_id, std::span<const ArgumentKind> parameters,
                                     std::size_t role_count) {
  std::string text = "S" + std::to_string(setplay_id);
  for (const ArgumentKind kind : parameters) text += " " + worst_case_argument(kind);
  for (std::size_t i = 0; i < role_count; ++i) text += " 11";
  return text;
}

std::optional<char> compact_jersey(int jersey) {
  if (jersey >= 1 && jersey <= 9) return static_cast<char>('0' + jersey);
  if (jersey == 10) return 'a';
  if (jersey == 11) return 'b';
  return std::nullopt;
}

std::optional<int> parse_compact_jersey(char c) {
  if (c >= '1' && c <= '9') return c - '0';
  if (c == 'a') return 10;
  if (c == 'b') return 11;
  return std::nullopt;
}

}  // namespace setplay::geometry
