// The language table's columns beyond the rows (forms.def): the binary tags,
// the canonical key order and the XML attribute or element choice, as the
// writers and the binary codec take them.
#include <catch2/catch.hpp>

#include <string>

#include "form_tree.hpp"
#include "setplay/backends/markup_text.hpp"
#include "setplay/syntax/binary_tags.hpp"
#include "setplay/syntax/forms.hpp"

namespace {

using namespace setplay;
using syntax::FormId;
using syntax::Kind;

// The keyword names of a form-tree node, in order.
std::string keys_of(const writer::Node& n) {
  std::string out;
  for (const writer::Arg& a : n.args) {
    if (a.positional) continue;
    if (!out.empty()) out += ' ';
    out += a.key;
  }
  return out;
}

const writer::Arg& arg(const writer::Node& n, std::string_view key) {
  for (const writer::Arg& a : n.args) {
    if (a.key == key) return a;
  }
  FAIL("no argument " << key);
  return n.args.front();
}

ir::Setplay full_setplay() {
  ir::Setplay sp;
  sp.name = "s";
  sp.id = ir::Integer{3, {}};
  sp.invertible = true;
  sp.version = "v1";
  sp.comment = ir::FreeText{"c", {}};
  ir::Parameter param;
  param.name = "d";
  sp.parameters.push_back(param);
  ir::PlayerRef role;
  role.value = ir::RoleRef{"r", false, {}};
  sp.players.items.push_back(role);
  sp.abort_condition.emplace();
  sp.abort_condition->value = ir::CondTrue{};
  ir::Step step;
  step.id = ir::Integer{0, {}};
  step.wait_time = ir::Number{1, {}};
  step.abort_time = ir::Number{2, {}};
  ir::Participation part;
  part.player = role;
  step.participants.push_back(part);
  step.condition.emplace();
  step.condition->value = ir::CondFalse{};
  step.lead_player = role;
  sp.steps.push_back(std::move(step));
  return sp;
}

}  // namespace

TEST_CASE("every binary tag finds its row again", "[syntax]") {
  for (const syntax::BinaryTag& t : syntax::kBinaryTags) {
    const Kind kind = syntax::form(t.id).kind;
    for (unsigned tag = t.first; tag < t.first + t.count; ++tag) {
      INFO(syntax::form(t.id).head << " tag " << tag);
      CHECK(syntax::form_of_tag(kind, tag) == t.id);
    }
  }
  // Not a variant index: `pos` is action 0 and tag 1, `bto` takes eight.
  CHECK(syntax::binary_tag(FormId::pos) == spb::kActPos);
  CHECK(syntax::form_of_tag(Kind::action, spb::kActBtoPlayers + 3) == FormId::bto);
  CHECK(!syntax::form_of_tag(Kind::action, 0));
  CHECK(!syntax::form_of_tag(Kind::condition, 7));
}

TEST_CASE("the canonical writer puts keys in the table's order", "[syntax][writer]") {
  const writer::Node n = writer::build_setplay(full_setplay());
  CHECK(keys_of(n) == "name id invertible version comment parameters players abortCond steps");
  for (const writer::Arg& a : n.args) {
    CHECK(a.rank == syntax::write_rank(FormId::setplay, a.key));
  }
  const writer::Node& step = n.args.back().value.args.front().value;
  CHECK(keys_of(step) == "id waitTime abortTime participants condition leadPlayer transitions");
  // The rank is the row's key index unless a SETPLAY_WRITE_ORDER says otherwise.
  CHECK(syntax::write_rank(FormId::arc, "center") < syntax::write_rank(FormId::arc, "radius_large"));
  CHECK(syntax::write_rank(FormId::arc, "no_such_key") == syntax::form(FormId::arc).keys.size());
}

TEST_CASE("the XML spelling of a key comes from the table", "[syntax][writer]") {
  const writer::Node n = writer::build_setplay(full_setplay());
  CHECK(arg(n, "name").as == syntax::As::attribute);
  CHECK(arg(n, "comment").as == syntax::As::element);
  CHECK(arg(n, "players").as == syntax::As::element);
  CHECK(n.row == &syntax::form(FormId::setplay));
}

TEST_CASE("one markup escaper for pages and drawings", "[writer]") {
  CHECK(markup_text("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  CHECK(markup_text("one\ntwo\r\x01") == "one two  ");
  CHECK(markup_text("one\r\ntwo", "<br/>") == "one<br/>two");
  CHECK(markup_text("\xC3\xA9") == "\xC3\xA9");  // UTF-8 passes
}
