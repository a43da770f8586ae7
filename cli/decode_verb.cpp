// setplaytool decode FILE.spb...: the canonical s-expression text of binary
// playbooks. A damaged file prints nothing but its diagnostic.
#include <iostream>

#include "binary_inputs.hpp"
#include "dialect.hpp"
#include "setplay/backends/libsetplay_writer.hpp"
#include "inputs.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/frontend/read_binary.hpp"
#include "verbs.hpp"

namespace setplay::cli {

int run_decode(int argc, char** argv) {
  CommonOptions common;
  std::string dialect;
  po::options_description options("decode options");
  po::positional_options_description positional;
  options.add_options()("dialect", po::value(&dialect)->value_name("libsetplay"), kDialectHelp);
  add_common_options(options, positional, common);
  if (int code = parse_verb_options("decode", "decode [options] FILE.spb...", argc, argv, options, positional);
      code >= 0) {
    return code;
  }
  if (int code = check_common_usage("decode", common); code >= 0) return code;
  const auto sexpr_options = sexpr_dialect("decode", dialect);
  if (!sexpr_options) return kUsageOrIo;

  DiagnosticPrinter printer(common);
  SourceManager sources;
  DiagnosticEngine diagnostics(common.max_errors);
  auto files = load_binaries(common.paths, sources, diagnostics);
  if (files) {
    // First every file is checked, its setplays dropped as they are decoded;
    // the text is made in a second pass, once nothing is wrong, and written
    // a setplay at a time, so that no playbook is held whole.
    LibsetplayCheck libsetplay;  // the files are written as one text: their ids are one set
    for (FileId file : *files) {
      const std::size_t errors = diagnostics.error_count();
      read_binary_each(sources, file, diagnostics, [](ir::Setplay&&) {});
      // A damaged file gives no setplays to check, as read_binary's empty playbook.
      if (sexpr_options->libsetplay && diagnostics.error_count() == errors) {
        DiagnosticEngine heard_before;
        read_binary_each(sources, file, heard_before, [&](ir::Setplay&& sp) { libsetplay.setplay(sp, file); });
      }
    }
    libsetplay.finish(diagnostics);
  }
  printer.flush(diagnostics, sources);
  if (!files) {
    printer.summary(diagnostics);
    return kUsageOrIo;
  }
  if (diagnostics.has_errors()) {
    printer.summary(diagnostics);
    return kInputErrors;
  }
  for (FileId file : *files) {
    SexprStreamWriter out(*sexpr_options);
    DiagnosticEngine heard_before;
    const ir::Comments trailing = read_binary_each(sources, file, heard_before, [&](ir::Setplay&& sp) {
      out.setplay(sp);
      std::cout << out.take_text();
    });
    std::cout << out.finish(trailing);
  }
  std::cout.flush();
  return kOk;
}

}  // namespace setplay::cli
