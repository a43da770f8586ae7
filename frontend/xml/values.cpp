// Values in attributes: names, numbers, integers, and the decimal and integer
// keywords that take a number, a bare parameter name or an inline parameter.
#include <charconv>

#include "../common/value_limits.hpp"
#include "reader.hpp"

namespace setplay::xml {

std::optional<std::string> Reader::name_value(const XMLElement* e, const XMLAttribute* a, const lexical::What& what) {
  std::string_view text = trim_xml_space(a->Value());
  if (!is_setplay_name(text)) {
    report(diag::wrong_value_kind(loc_value(e, a), fmt::format("a name for {}", what.str()), fmt::format("`{}`", shorten(text))));
    return std::nullopt;
  }
  return std::string(text);
}

std::optional<ir::Number> Reader::number(const XMLElement* e, const XMLAttribute* a, const lexical::What& what,
                                         bool non_negative) {
  std::string_view text = trim_xml_space(a->Value());
  Location at = loc_value(e, a);
  if (!is_setplay_number(text)) {
    if (looks_numeric(text)) {
      report(diag::malformed_number(at, shorten(text)));
    } else {
      report(diag::wrong_value_kind(at, fmt::format("a number for {}", what.str()), fmt::format("`{}`", shorten(text))));
    }
    return std::nullopt;
  }
  ir::Number n{0, at.range};
  std::string_view digits = text.front() == '+' ? text.substr(1) : text;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n.value);
  (void)ptr;
  if (ec != std::errc()) {
    report(diag::number_out_of_range(at, what.str(), "representable as a 64-bit floating-point number", shorten(text)));
    return std::nullopt;
  }
  if (non_negative && n.value < 0) {
    report(diag::number_out_of_range(at, what.str(), "non-negative", text));
    return std::nullopt;
  }
  if (n.value == 0) n.value = 0;  // no negative zero in the IR
  return n;
}

std::optional<ir::Integer> Reader::integer(const XMLElement* e, const XMLAttribute* a, const lexical::What& what,
                                           std::int64_t min, std::int64_t max) {
  std::string_view text = trim_xml_space(a->Value());
  Location at = loc_value(e, a);
  if (!is_setplay_number(text)) {
    if (looks_numeric(text)) {
      report(diag::malformed_number(at, shorten(text)));
    } else {
      report(diag::wrong_value_kind(at, fmt::format("an integer for {}", what.str()), fmt::format("`{}`", shorten(text))));
    }
    return std::nullopt;
  }
  if (text.find_first_of(".eE") != std::string_view::npos) {
    report(diag::expected_integer(at, what.str(), text));
    return std::nullopt;
  }
  std::string_view digits = text.front() == '+' ? text.substr(1) : text;
  ir::Integer n{0, at.range};
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n.value);
  (void)ptr;
  if (ec != std::errc() || n.value < min || n.value > max) {
    report(diag::number_out_of_range(at, what.str(), fmt::format("in {}..{}", min, max), shorten(text)));
    return std::nullopt;
  }
  return n;
}

std::optional<ir::ParamRef> Reader::param_form(const XMLElement* e, ir::ParamType type) {
  flush_comments();
  static constexpr std::span<const XKey> kKeys = syntax::xml_keys(syntax::FormId::param_ref);
  XmlArgs args(*this, e, kKeys);
  std::optional<std::string> name;
  while (args.next()) name = name_value(e, args.attribute(), "a parameter name");
  if (!args.finish() || !name) return std::nullopt;
  return ir::ParamRef{*name, type, range(e)};
}

namespace {
// An attribute holding a number or a bare parameter name.
template <typename Value, typename NumberRead>
std::optional<Value> number_or_name(Reader& r, const XMLElement* e, const XMLAttribute* a, NumberRead read_number) {
  std::string_view text = trim_xml_space(a->Value());
  if (is_setplay_name(text)) {
    SourceRange at = r.loc_value(e, a).range;
    return Value{ir::ParamRef{std::string(text), std::nullopt, at}, at};
  }
  auto n = read_number();
  if (!n) return std::nullopt;
  SourceRange at = n->range;
  return Value{*n, at};
}
}  // namespace

std::optional<ir::DecimalValue> Reader::decimal(const XMLElement* e, const XMLAttribute* a, const XMLElement* holder,
                                                const lexical::What& what) {
  if (a != nullptr) {
    return number_or_name<ir::DecimalValue>(*this, e, a, [&] { return number(e, a, what, false); });
  }
  std::optional<ir::DecimalValue> out;
  one(holder, [&](const XMLElement* v) {
    if (std::string_view(v->Name()) != "decimal") {
      report(diag::wrong_value_kind(loc(v), fmt::format("a `<decimal>` parameter for {}", what.str()), found(v)));
      return false;
    }
    auto ref = param_form(v, ir::ParamType::decimal);
    if (ref) out = ir::DecimalValue{*ref, ref->range};
    return ref.has_value();
  });
  return out;
}

std::optional<ir::IntegerValue> Reader::integer_value(const XMLElement* e, const XMLAttribute* a,
                                                      const XMLElement* holder, const lexical::What& what) {
  if (a != nullptr) {
    return number_or_name<ir::IntegerValue>(*this, e, a, [&] { return integer(e, a, what, 0, limits::kMaxPlayerCount); });
  }
  std::optional<ir::IntegerValue> out;
  one(holder, [&](const XMLElement* v) {
    if (std::string_view(v->Name()) != "integer") {
      report(diag::wrong_value_kind(loc(v), fmt::format("an `<integer>` parameter for {}", what.str()), found(v)));
      return false;
    }
    auto ref = param_form(v, ir::ParamType::integer);
    if (ref) out = ir::IntegerValue{*ref, ref->range};
    return ref.has_value();
  });
  return out;
}

}  // namespace setplay::xml
