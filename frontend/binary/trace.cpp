#include "trace.hpp"

#include <iterator>
#include <variant>

#include <fmt/format.h>

#include "setplay/ir/ir.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay::binary {

namespace {

// The heads, in the order of the IR's variants.
constexpr std::string_view kPointNames[] = {"pt :x :y", "pt ball", "pt :player", "ptRel", "+", "parameter"};
constexpr std::string_view kRegionNames[] = {"point", "regNamed", "arc", "triang", "rec", "parameter"};
// Actions and conditions come from the language table, whose
// rows stand in variant order (checked in ir/src/syntax.cpp and here).
constexpr auto kActionNames = syntax::own_heads<syntax::Kind::action>();
constexpr auto kConditionNames = syntax::own_heads<syntax::Kind::condition>();
static_assert(std::size(kPointNames) == std::variant_size_v<decltype(ir::Point::value)>);
static_assert(std::size(kRegionNames) == std::variant_size_v<decltype(ir::Region::value)>);
static_assert(kActionNames.size() == std::variant_size_v<decltype(ir::Action::value)>);
static_assert(kConditionNames.size() == std::variant_size_v<decltype(ir::Condition::value)>);

template <typename Names>
std::string_view at(const Names& names, std::size_t i) {
  return i < std::size(names) ? names[i] : std::string_view("?");
}

}  // namespace

void Trace::field(std::size_t begin, std::size_t end, std::string_view what, std::string value) {
  if (sink_ == nullptr) return;
  sink_->push_back({static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end), depth_, label(what),
                    std::move(value)});
}

std::size_t Trace::last() const { return sink_ != nullptr && !sink_->empty() ? sink_->size() - 1 : 0; }

void Trace::extend(std::size_t index, std::size_t end) {
  if (sink_ != nullptr && !sink_->empty() && index == sink_->size() - 1) {
    (*sink_)[index].end = static_cast<std::uint32_t>(end);
  }
}

void Trace::describe(std::size_t index, std::string_view text) {
  if (sink_ != nullptr && index < sink_->size()) (*sink_)[index].value += fmt::format(" ({})", text);
}

std::string label(std::string_view what) {
  for (std::string_view article : {"a ", "an ", "the "}) {
    if (what.starts_with(article)) return std::string(what.substr(article.size()));
  }
  return std::string(what);
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7F) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string_view point_name(std::size_t alternative) { return at(kPointNames, alternative); }
std::string_view region_name(std::size_t alternative) { return at(kRegionNames, alternative); }
std::string_view action_name(std::size_t alternative) { return at(kActionNames, alternative); }
std::string_view condition_name(std::size_t alternative) { return at(kConditionNames, alternative); }

}  // namespace setplay::binary
