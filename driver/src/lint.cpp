#include "setplay/driver/lint.hpp"

#include <algorithm>
#include <thread>

#include "parallel.hpp"
#include "setplay/driver/paths.hpp"
#include "setplay/frontend/read.hpp"

namespace setplay::driver {

namespace {

struct FileFindings {
  std::vector<Diagnostic> diagnostics;  // elided, capped, no policy
  std::vector<SetplaySummary> setplays;
};

FileFindings lint_file(const SourceManager& sources, FileId file, const CheckOptions& checks, std::size_t max_errors) {
  FileFindings result;
  DiagnosticEngine local(max_errors);
  // Each setplay is checked as soon as it is read and then dropped, so a
  // large file costs the memory of one setplay. Its findings wait until
  // the file is read, so that they follow the reader's, as with check().
  std::vector<Diagnostic> findings;
  ReadOptions read;
  read.libsetplay_spelling = checks.compat_libsetplay;
  const ir::Comments trailing = read_source_each(sources, file, local, [&](ir::Setplay&& sp) {
    // Setplays the reader could only partly read are skipped; the others
    // in the same file are still checked.
    if (!local.limit_reached()) check_setplay(sp, file, findings, checks);
    result.setplays.push_back(summarize(sp, file));
  }, read);
  if (checks.compat_libsetplay && result.setplays.empty() && !trailing.empty() && !local.has_errors()) {
    check_compat_no_setplay(file, sources.file(file).text(), findings);
  }
  // One array of findings throughout: the engine keeps findings' own when
  // the reader reported nothing, and the run's engine keeps the file's.
  local.report_all(std::move(findings));
  result.diagnostics = local.take();
  return result;
}

}  // namespace

LintResult lint(const std::vector<std::string>& paths, const LintOptions& options, SourceManager& sources) {
  DiagnosticEngine diagnostics(options.max_errors, options.policy);
  // Loading is sequential (adding to the source manager is not thread-safe);
  // reading and checking run in parallel over the loaded files.
  auto expanded = expand_paths(paths, diagnostics);
  LintResult result;
  result.io_failed = diagnostics.has_errors();
  std::vector<FileId> files;
  for (const std::string& path : expanded) {
    if (auto id = load_file(path, sources, diagnostics)) {
      files.push_back(*id);
    } else {
      result.io_failed = true;
    }
  }
  std::vector<FileFindings> per_file(files.size());
  std::size_t jobs = options.jobs != 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  parallel_for(files.size(), jobs, [&](std::size_t i) {
    per_file[i] = lint_file(sources, files[i], options.checks, options.max_errors);
  });
  std::vector<SetplaySummary> setplays;
  for (FileFindings& f : per_file) {
    diagnostics.merge(std::move(f.diagnostics));
    setplays.insert(setplays.end(), f.setplays.begin(), f.setplays.end());
  }
  check_playbook_set(setplays, diagnostics);
  result.summary = {files.size(), diagnostics.error_count(), diagnostics.warning_count()};
  result.diagnostics = diagnostics.take();
  return result;
}

void report(const LintResult& result, const SourceManager& sources, DiagnosticConsumer& consumer) {
  for (const Diagnostic& d : result.diagnostics) consumer.handle(d, sources);
  consumer.finish(result.summary, sources);
}

LintResult lint(const std::vector<std::string>& paths, const LintOptions& options, DiagnosticConsumer& consumer) {
  SourceManager sources;
  LintResult result = lint(paths, options, sources);
  report(result, sources, consumer);
  return result;
}

std::vector<Diagnostic> lint_text(const std::string& path, std::string_view text, const CheckOptions& checks) {
  SourceManager one;
  return lint_file(one, one.add(path, std::string(text)), checks, 0).diagnostics;
}

}  // namespace setplay::driver
