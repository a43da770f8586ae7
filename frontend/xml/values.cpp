// Values in attributes: names, numbers, integers, and the decimal and integer
// keywords that take a number, a bare parameter name or an inline parameter.
#include "../common/number_value.hpp"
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

namespace {
// An attribute's number: its value, or nothing once a refusal is reported.
template <typename IrValue, typename Check>
std::optional<IrValue> checked_number(Reader& r, const XMLElement* e, const XMLAttribute* a, const lexical::What& what,
                                      std::string_view expected, Check check) {
  std::string_view text = trim_xml_space(a->Value());
  Location at = r.loc_value(e, a);
  if (!is_setplay_number(text)) {
    if (looks_numeric(text)) {
      r.report(diag::malformed_number(at, shorten(text)));
    } else {
      r.report(diag::wrong_value_kind(at, fmt::format("{} for {}", expected, what.str()), fmt::format("`{}`", shorten(text))));
    }
    return std::nullopt;
  }
  auto checked = check(text, at);
  if (auto* d = std::get_if<Diagnostic>(&checked)) {
    r.report(std::move(*d));
    return std::nullopt;
  }
  return IrValue{std::get<0>(checked), at.range};
}
}  // namespace

std::optional<ir::Number> Reader::number(const XMLElement* e, const XMLAttribute* a, const lexical::What& what,
                                         bool non_negative) {
  return checked_number<ir::Number>(*this, e, a, what, "a number", [&](std::string_view text, const Location& at) {
    return lexical::number_value(text, at, what, non_negative);
  });
}

std::optional<ir::Integer> Reader::integer(const XMLElement* e, const XMLAttribute* a, const lexical::What& what,
                                           std::int64_t min, std::int64_t max) {
  return checked_number<ir::Integer>(*this, e, a, what, "an integer", [&](std::string_view text, const Location& at) {
    return lexical::integer_value(text, at, what, min, max);
  });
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
// The keyword's attribute (a number or a bare name) or its element holding
// `<HEAD name=.../>`.
template <typename Value, typename ReadNumber>
std::optional<Value> number_or_param(Reader& r, const XMLElement* e, const XMLAttribute* a, const XMLElement* holder,
                                     ir::ParamType type, std::string_view head, std::string_view article,
                                     const lexical::What& what, ReadNumber read_number) {
  if (a != nullptr) {
    std::string_view text = trim_xml_space(a->Value());
    if (is_setplay_name(text)) {
      SourceRange at = r.loc_value(e, a).range;
      return Value{ir::ParamRef{std::string(text), std::nullopt, at}, at};
    }
    auto n = read_number();
    if (!n) return std::nullopt;
    return Value{*n, n->range};
  }
  std::optional<Value> out;
  r.one(holder, [&](const XMLElement* v) {
    if (std::string_view(v->Name()) != head) {
      r.report(diag::wrong_value_kind(r.loc(v), fmt::format("{} `<{}>` parameter for {}", article, head, what.str()),
                                      r.found(v)));
      return false;
    }
    auto ref = r.param_form(v, type);
    if (ref) out = Value{*ref, ref->range};
    return ref.has_value();
  });
  return out;
}
}  // namespace

std::optional<ir::DecimalValue> Reader::decimal(const XMLElement* e, const XMLAttribute* a, const XMLElement* holder,
                                                const lexical::What& what) {
  return number_or_param<ir::DecimalValue>(*this, e, a, holder, ir::ParamType::decimal, "decimal", "a", what,
                                           [&] { return number(e, a, what, false); });
}

std::optional<ir::IntegerValue> Reader::integer_value(const XMLElement* e, const XMLAttribute* a,
                                                      const XMLElement* holder, const lexical::What& what) {
  return number_or_param<ir::IntegerValue>(*this, e, a, holder, ir::ParamType::integer, "integer", "an", what,
                                           [&] { return integer(e, a, what, 0, limits::kMaxPlayerCount); });
}

}  // namespace setplay::xml
