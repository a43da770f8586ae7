// A team's tool on the installed library: lints a playbook with the driver
// (what `setplaytool lint` does, without the CLI), lints a broken text, then
// reads the playbook and prints the library's version and what it found.
#include <iostream>

#include "setplay/driver/consumer.hpp"
#include "setplay/driver/lint.hpp"
#include "setplay/frontend/read.hpp"
#include "setplay/version.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  setplay::SourceManager sources;
  setplay::driver::LintResult lint = setplay::driver::lint({argv[1]}, {}, sources);
  setplay::driver::TextConsumer text(std::cerr, {}, false);
  setplay::driver::report(lint, sources, text);
  if (lint.io_failed || lint.has_errors()) return 1;
  std::cout << "setplay " << SETPLAY_VERSION_STRING << '\n';
  std::cout << "lint: " << lint.summary.files << " file, " << lint.summary.warnings << " warnings\n";

  auto broken = setplay::driver::lint_text("broken.setplay", "(setplay :name broken :bogus 1)\n", {});
  if (broken.empty()) return 1;
  std::cout << "broken: " << broken.front().code() << '\n';

  setplay::DiagnosticEngine diagnostics;
  auto playbook = setplay::read_file(argv[1], sources, diagnostics);
  if (!playbook || diagnostics.has_errors()) return 1;
  for (const auto& sp : playbook->setplays) std::cout << sp.name << ": " << sp.steps.size() << " steps\n";
  return 0;
}
