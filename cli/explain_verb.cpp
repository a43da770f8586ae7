// setplaytool explain CODE: the page of docs/rules.md for a rule, or the
// registry entry for a reader diagnostic. `--list` lists every code.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "common.hpp"
#include "verbs.hpp"

namespace setplay::cli {

std::string_view rules_text();  // docs/rules.md, embedded at build time

namespace {

// The `## SPxxxx name` section of docs/rules.md, up to the next `## `.
std::string_view section(std::string_view rules, std::string_view code) {
  std::string heading = fmt::format("\n## {} ", code);
  auto begin = rules.find(heading);
  if (begin == std::string_view::npos) return {};
  begin += 1;
  auto end = rules.find("\n## ", begin + heading.size());
  return rules.substr(begin, end == std::string_view::npos ? std::string_view::npos : end + 1 - begin);
}

}  // namespace

int run_explain(int argc, char** argv) {
  std::vector<std::string> codes;
  bool list = false;
  po::options_description options("explain options");
  options.add_options()("list", po::bool_switch(&list), "list every diagnostic code")
      ("code", po::value(&codes)->value_name("CODE"), "a code (`SP1004`) or name (`undeclared_role`)");
  po::positional_options_description positional;
  positional.add("code", -1);
  constexpr std::string_view kExitCodes =
      "  0  every CODE explained (or --list)\n"
      "  2  usage error, or a CODE that is not a diagnostic code\n"
      "  3  internal error\n";
  if (int code = parse_verb_options("explain", "explain CODE... | --list", argc, argv, options, positional, kExitCodes);
      code >= 0) {
    return code;
  }
  if (list) {
    // By code: the registry keeps a kind beside its relatives (SP0311 among
    // the reading rows, before SP0309), which is not the order a reader looks
    // a code up in.
    std::vector<const DiagnosticInfo*> rows;
    for (DiagnosticKind k : all_diagnostic_kinds()) rows.push_back(&info(k));
    std::stable_sort(rows.begin(), rows.end(),
                     [](const DiagnosticInfo* a, const DiagnosticInfo* b) { return a->code < b->code; });
    for (const DiagnosticInfo* i : rows) {
      std::cout << fmt::format("{}  {:<8} {}\n", i->code, name(i->default_severity), i->name);
    }
    return kOk;
  }
  if (codes.empty()) {
    std::cerr << "setplaytool explain: error: give a code, e.g. `setplaytool explain SP1004`, or --list\n";
    return kUsageOrIo;
  }
  int status = kOk;
  for (const std::string& c : codes) {
    auto kind = find_diagnostic(c);
    if (!kind) {
      std::cerr << fmt::format("setplaytool explain: error: `{}` is not a diagnostic code; see `setplaytool explain --list`\n", c);
      status = kUsageOrIo;
      continue;
    }
    const DiagnosticInfo& i = info(*kind);
    if (auto page = section(rules_text(), i.code); !page.empty()) {
      std::cout << page;
      if (page.back() != '\n') std::cout << '\n';
    } else {
      std::cout << fmt::format("## {} {}\n\nSeverity: {}. Message: {}\n\nReported by the reader; see docs/diagnostics.md.\n",
                               i.code, i.name, name(i.default_severity), i.format);
    }
  }
  return status;
}

}  // namespace setplay::cli
