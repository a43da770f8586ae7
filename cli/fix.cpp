#include "fix.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <set>

#include <fmt/format.h>

#include "atomic_write.hpp"
#include "diff.hpp"
#include "setplay/diagnostics/render.hpp"
#include "setplay/frontend/read.hpp"

namespace setplay::cli {

namespace {

bool applicable(const Diagnostic& d, const SourceManager& sources) {
  if (d.fixits.empty() || d.location.file == kNoFile) return false;
  const SourceFile& file = sources.file(d.location.file);
  if (file.path() == "<stdin>" || detect_format(file.text()) == InputFormat::binary) return false;
  return std::all_of(d.fixits.begin(), d.fixits.end(), [&](const FixIt& f) {
    const Location& at = f.location;
    return at.file == d.location.file && at.precision == Precision::column && at.range.begin <= at.range.end &&
           at.range.end <= file.text().size();
  });
}

bool in_file_order(const FixEdit& a, const FixEdit& b) {
  return a.range.begin != b.range.begin ? a.range.begin < b.range.begin : a.range.end < b.range.end;
}

// The edits grouped by diagnostic, in the order of each one's first edit.
std::vector<std::vector<FixEdit>> by_diagnostic(const std::vector<FixEdit>& edits) {
  std::vector<std::vector<FixEdit>> groups;
  std::map<const Diagnostic*, std::size_t> group_of;
  for (const FixEdit& e : edits) {
    auto [it, fresh] = group_of.try_emplace(e.diagnostic, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(e);
  }
  return groups;
}

// Splits sorted edits into those that touch nobody else's bytes and the rest.
void separate(std::vector<FixEdit> edits, FileFix& fix) {
  // The same edit reported twice is one edit.
  edits.erase(std::unique(edits.begin(), edits.end(),
                          [](const FixEdit& a, const FixEdit& b) {
                            return a.range == b.range && a.replacement() == b.replacement();
                          }),
              edits.end());
  // Sorted by start, an edit clashes with an earlier one when it starts
  // before the furthest end so far, or shares the start of the one before
  // it while one of the two inserts.
  std::vector<bool> clash(edits.size());
  std::size_t furthest = 0;  // the edit reaching furthest so far
  for (std::size_t i = 1; i < edits.size(); ++i) {
    const SourceRange& a = edits[i - 1].range;
    const SourceRange& b = edits[i].range;
    if (b.begin < edits[furthest].range.end) clash[i] = clash[furthest] = true;
    if (a.begin == b.begin && (a.begin == a.end || b.begin == b.end)) clash[i] = clash[i - 1] = true;
    if (b.end > edits[furthest].range.end) furthest = i;
  }
  // A diagnostic with one clashing edit is left out with all its edits.
  std::set<const Diagnostic*> unclear;
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (clash[i] && unclear.insert(edits[i].diagnostic).second) fix.ambiguous.push_back(edits[i].diagnostic);
  }
  for (const FixEdit& e : edits) {
    if (unclear.count(e.diagnostic) == 0) fix.edits.push_back(e);
  }
}

}  // namespace

std::vector<FileFix> plan_fixes(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources) {
  std::map<FileId, std::vector<FixEdit>> by_file;
  for (const Diagnostic& d : diagnostics) {
    if (!applicable(d, sources)) continue;
    for (std::size_t i = 0; i < d.fixits.size(); ++i) by_file[d.location.file].push_back({d.fixits[i].location.range, &d, i});
  }
  std::vector<FileFix> plans;
  for (auto& [file, edits] : by_file) {
    std::stable_sort(edits.begin(), edits.end(), in_file_order);
    FileFix plan{file, {}, {}};
    separate(std::move(edits), plan);
    plans.push_back(std::move(plan));
  }
  return plans;
}

std::string apply_edits(std::string_view text, const std::vector<FixEdit>& edits) {
  std::string out;
  std::uint32_t done = 0;
  for (const FixEdit& e : edits) {
    out.append(text.substr(done, e.range.begin - done));
    out += e.replacement();
    done = e.range.end;
  }
  out.append(text.substr(done));
  return out;
}

bool fix_improves(const std::vector<Diagnostic>& before, const std::vector<Diagnostic>& after) {
  // The semantic checks run only on a setplay that reads cleanly; every
  // other group comes from reading.
  auto from_reader = [](const Diagnostic& d) { return !is_check(info(d.kind).group); };
  std::map<DiagnosticKind, std::size_t> count;
  std::size_t read_before = 0, read_after = 0;
  for (const Diagnostic& d : before) {
    ++count[d.kind];
    read_before += from_reader(d) ? 1 : 0;
  }
  for (const Diagnostic& d : after) {
    read_after += from_reader(d) ? 1 : 0;
    if (std::size_t& n = count[d.kind]; n > 0) {
      --n;
      continue;
    }
    // A semantic finding in a text that did not read before is not new: the
    // fix let the checks run, and the re-lint reports it.
    if (from_reader(d) || read_before == 0) return false;
  }
  return read_before > 0 ? read_after < read_before : after.size() < before.size();
}

std::vector<FixEdit> safe_edits(const FileFix& fix, const SourceManager& sources, const Relint& relint) {
  if (fix.edits.empty()) return {};
  const SourceFile& file = sources.file(fix.file);
  const std::vector<Diagnostic> before = relint(file.path(), file.text());
  auto clean = [&](const std::vector<FixEdit>& edits) {
    return fix_improves(before, relint(file.path(), apply_edits(file.text(), edits)));
  };
  if (clean(fix.edits)) return fix.edits;
  std::vector<FixEdit> kept;
  const auto groups = by_diagnostic(fix.edits);
  for (std::size_t i = 0; i < groups.size() && i < kMaxSingleTries; ++i) {
    std::vector<FixEdit> trial = kept;
    trial.insert(trial.end(), groups[i].begin(), groups[i].end());
    std::sort(trial.begin(), trial.end(), in_file_order);  // edits stay in file order
    if (clean(trial)) kept = std::move(trial);
  }
  return kept;
}

std::size_t apply_fixes(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                        const Relint& relint, bool diff_only, bool& write_failed) {
  auto say = [&](const Diagnostic& d, std::string_view what) {
    std::cerr << fmt::format("{}: {} [{}]\n", format_location(d.fixits[0].location, sources), what, d.code());
  };
  std::size_t changed = 0;
  for (const FileFix& plan : plan_fixes(diagnostics, sources)) {
    const SourceFile& file = sources.file(plan.file);
    std::vector<FixEdit> edits = safe_edits(plan, sources, relint);
    for (const Diagnostic* d : plan.ambiguous) say(*d, "not fixed: another fix-it edits the same text");
    for (const auto& group : by_diagnostic(plan.edits)) {
      const Diagnostic* d = group.front().diagnostic;
      bool kept = std::any_of(edits.begin(), edits.end(), [&](const FixEdit& k) { return k.diagnostic == d; });
      say(*d, kept ? "fixed: " + describe_fix(d->fixits[0], sources)
                   : std::string("not fixed: the fixed text would not read back cleanly"));
    }
    if (edits.empty()) continue;
    ++changed;
    std::string text = apply_edits(file.text(), edits);
    if (diff_only) {
      std::cout << unified_diff(file.text(), text, file.path(), file.path());
    } else if (auto error = write_file_atomically(file.path(), text)) {
      std::cerr << "setplaytool lint: error: " << *error << '\n';
      write_failed = true;
    }
  }
  return changed;
}

std::string describe_fix(const FixIt& fix, const SourceManager& sources) {
  auto [begin, end] = fix.location.range;
  if (begin == end) return fmt::format("insert `{}`", fix.replacement);
  std::string_view old = sources.file(fix.location.file).text().substr(begin, end - begin);
  if (fix.replacement.empty()) return fmt::format("remove `{}`", old);
  return fmt::format("replace `{}` with `{}`", old, fix.replacement);
}

}  // namespace setplay::cli
