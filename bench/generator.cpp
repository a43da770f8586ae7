#include "generator.hpp"

#include <utility>

#include "ir_generator.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/backends/xml_writer.hpp"

namespace setplay::bench {

namespace {

// Plays of the size the examples have (two to six steps, shallow nesting),
// with comments, without the round-trip tests' awkward text.
testing::GeneratorOptions bench_options(bool warnings) {
  testing::GeneratorOptions options;
  options.max_steps = 6;
  options.max_depth = 2;
  options.comments = true;
  options.awkward_text = false;
  options.lint_clean = !warnings;
  return options;
}

}  // namespace

GeneratedPlaybook generate_playbook(std::uint64_t seed, std::size_t target_bytes, bool warnings) {
  const testing::GeneratorOptions options = bench_options(warnings);
  SexprStreamWriter sexpr;
  XmlStreamWriter xml;
  GeneratedPlaybook out;
  std::size_t bytes = 0;
  do {
    ir::Playbook one;
    one.setplays.push_back(testing::generate_setplay(seed, out.setplays, options));
    bytes += write_sexpr(one).size() + (out.setplays > 0 ? 1 : 0);  // a blank line between setplays
    sexpr.setplay(one.setplays.front());
    xml.setplay(one.setplays.front());
    ++out.setplays;
  } while (bytes < target_bytes);
  out.sexpr = sexpr.finish({});
  out.xml = xml.finish({});
  return out;
}

}  // namespace setplay::bench
