// setplaytool convert --to sexpr|xml|binary|dot [--from sexpr|xml|binary] [-o OUT|-] PATH...:
// one playbook from all inputs, in the other syntax. Comments come along.
// When any input has errors nothing is written; -o replaces OUT atomically.
#include <iostream>
#include <optional>
#include <string_view>

#include "atomic_write.hpp"
#include "common.hpp"
#include "dialect.hpp"
#include "inputs.hpp"
#include "verbs.hpp"
#include "verify_model.hpp"

namespace setplay::cli {

namespace {

std::optional<InputFormat> format_named(const std::string& name) {
  if (name == "sexpr") return InputFormat::sexpr;
  if (name == "xml") return InputFormat::xml;
  if (name == "binary") return InputFormat::binary;
  return std::nullopt;
}

driver::Target target_of(InputFormat format) {
  switch (format) {
    case InputFormat::sexpr: return driver::Target::sexpr;
    case InputFormat::xml: return driver::Target::xml;
    case InputFormat::binary: return driver::Target::binary;
  }
  return driver::Target::sexpr;
}

}  // namespace

int run_convert(int argc, char** argv) {
  CommonOptions common;
  std::string to, from, output = "-", setplay_name, dialect;
  bool strip = false;
  WriteOptions write;
  po::options_description options("convert options");
  po::positional_options_description positional;
  options.add_options()
      ("to", po::value(&to)->value_name("sexpr|xml|binary|dot|promela"),
       "what to write (required): a syntax, the binary form for robots, the Graphviz state diagram, or the SPIN model of the team (docs/verification.md)")
      ("from", po::value(&from)->value_name("sexpr|xml|binary"), "the syntax of the inputs (default: from their content)")
      ("strip", po::bool_switch(&strip), "with --to binary: drop comments, `:comment` text and names")
      ("output,o", po::value(&output)->value_name("FILE"), "write to FILE, atomically (default `-`: standard output)")
      ("break-links", po::bool_switch(&write.break_links), kBreakLinksHelp)
      ("setplay", po::value(&setplay_name)->value_name("NAME"), "with --to promela: the setplay to model")
      ("dialect", po::value(&dialect)->value_name("libsetplay"), kDialectHelp);
  add_common_options(options, positional, common);
  if (int code = parse_verb_options("convert", "convert --to sexpr|xml|binary|dot|promela [options] PATH...", argc, argv, options,
                                    positional);
      code >= 0) {
    return code;
  }
  if (int code = check_common_usage("convert", common); code >= 0) return code;
  if (to == "promela") return convert_to_promela(common, setplay_name, output);  // docs/verification.md
  const bool to_dot = to == "dot";
  auto target = to_dot ? std::optional(InputFormat::sexpr) : format_named(to);
  if (!target) {
    std::cerr << "setplaytool convert: error: "
              << (to.empty() ? "give what to write: `--to sexpr`, `xml`, `binary` or `dot`"
                             : "--to must be sexpr, xml, binary or dot")
              << '\n';
    return kUsageOrIo;
  }
  const auto sexpr_options = sexpr_dialect("convert", dialect);
  if (!sexpr_options) return kUsageOrIo;
  if (!dialect.empty() && (*target != InputFormat::sexpr || to_dot)) {
    std::cerr << "setplaytool convert: error: --dialect only applies to --to sexpr\n";
    return kUsageOrIo;
  }
  if (strip && *target != InputFormat::binary) {
    std::cerr << "setplaytool convert: error: --strip only applies to --to binary\n";
    return kUsageOrIo;
  }
  std::optional<InputFormat> source;
  if (!from.empty()) {
    source = format_named(from);
    if (!source) {
      std::cerr << "setplaytool convert: error: --from must be sexpr, xml or binary\n";
      return kUsageOrIo;
    }
  }
  if (*target == InputFormat::binary && !to_dot) {
    if (int code = check_binary_stdout("convert", output); code >= 0) return code;
  }

  DiagnosticPrinter printer(common);
  driver::TextConsumer consumer = printer.consumer();
  SourceManager sources;
  driver::ConvertOptions convert_options;
  convert_options.to = to_dot ? driver::Target::dot : target_of(*target);
  convert_options.from = source;
  convert_options.strip = strip;
  convert_options.max_errors = common.max_errors;
  convert_options.writer.sexpr = *sexpr_options;
  convert_options.output_file = output;
  // A file gets the text as it is made (nothing is in place until commit).
  std::optional<AtomicFileWriter> file;
  if (output != "-") {
    file.emplace(output, write);
    if (convert_options.to != driver::Target::binary) {
      convert_options.sink = [&](std::string_view piece) { file->write(piece); };
    }
  }
  driver::ConvertResult converted = driver::convert(common.paths, convert_options, sources, consumer);
  if (converted.outcome == driver::Outcome::output_is_input) {
    return output_is_input("convert", output, converted.output_is_input);
  }
  if (int code = exit_code_of(converted.outcome); code >= 0) return code;
  const std::string& text = converted.output;
  if (output == "-") {
    std::cout << text;
    std::cout.flush();
    return kOk;
  }
  file->write(text);  // the binary form; the text targets have had theirs
  if (auto error = file->commit()) {
    std::cerr << "setplaytool convert: error: " << *error << '\n';
    return kUsageOrIo;
  }
  return kOk;
}

}  // namespace setplay::cli
