// The semantic passes, run in order over a read playbook. Each pass is a free
// function in its own file (semantic/src/pass_*.cpp); steps and setplays the
// reader marked `has_errors` are skipped so that one mistake gives one message.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/geometry/league.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

struct CheckOptions {
  // Field geometry, message budget: `--league`.
  std::optional<geometry::League> league;
  // Named regions a team defines beyond the canonical ones (`--regions FILE`).
  std::vector<std::string> extra_regions;
  // Run the `--compat libsetplay` checks (their codes are off by default).
  bool compat_libsetplay = false;
};

// Runs every pass over one playbook, applies the in-file suppressions
// (`; setplaytool: disable=CODE` before a form) and reports to `diagnostics`.
void check(const ir::Playbook& playbook, DiagnosticEngine& diagnostics, const CheckOptions& options = {});

// The same for one setplay of `file`, appending to `found`: what a streaming
// reader's handler calls (read_source_each), so that no playbook is kept.
void check_setplay(const ir::Setplay& sp, FileId file, std::vector<Diagnostic>& found,
                   const CheckOptions& options = {});

// `--compat libsetplay` on a file that holds `;` comments and no setplay
// (`text`, which then has only blanks and comments): the original library
// fails on it ("Invalid Setplay header"), so SP1306 is reported at the first
// comment. A file of blanks alone it loads, and gets nothing.
void check_compat_no_setplay(FileId file, std::string_view text, std::vector<Diagnostic>& found);

// What the playbook-wide checks need to know of one setplay.
struct SetplaySummary {
  std::string name;
  bool name_invented = false;  // a stripped binary's `setplay0`: never a clash
  std::optional<std::int64_t> id;
  Location name_at;
  Location id_at;
};
SetplaySummary summarize(const ir::Setplay& sp, FileId file);
std::vector<SetplaySummary> summarize(const ir::Playbook& playbook);

// Two setplays with the same name or id across every file of a run.
void check_playbook_set(std::span<const SetplaySummary> setplays, DiagnosticEngine& diagnostics);

}  // namespace setplay
