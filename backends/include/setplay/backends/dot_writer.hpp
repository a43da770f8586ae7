// The state diagram of a playbook as Graphviz DOT (`setplaytool graph`,
// `convert --to dot`). One cluster per setplay, one node per step, one edge
// per transition; the legend is docs/pictures.md. The output depends only on
// the IR and the options, so it is byte-for-byte deterministic.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "setplay/ir/ir.hpp"

namespace setplay {

// What the step graph says about one step; computed by the caller (the
// semantic library's `step_flags`), since a writer does not analyse.
struct DotStepFacts {
  bool reachable = true;   // false: drawn greyed out
  bool can_finish = true;  // false: marked "no path to finish"
};

struct DotOptions {
  // facts[i][j]: setplay i, step j (in IR order). A setplay whose vector is
  // missing or of the wrong size is drawn without these marks.
  std::vector<std::vector<DotStepFacts>> facts;
  std::string graph_name = "setplays";
};

std::string write_dot(const ir::Playbook& playbook, const DotOptions& options = {});

// write_dot one setplay at a time (a reader's handler, read_source_each): the
// same text. The first setplay is kept until the second arrives, since one
// setplay alone is drawn without a cluster.
class DotStreamWriter {
 public:
  explicit DotStreamWriter(std::string graph_name = "setplays");
  ~DotStreamWriter();
  DotStreamWriter(const DotStreamWriter&) = delete;
  DotStreamWriter& operator=(const DotStreamWriter&) = delete;

  // `facts`: its steps' marks, as DotOptions::facts holds them.
  void setplay(ir::Setplay&& setplay, std::vector<DotStepFacts> facts);
  // The text made since the last call, handed over; finish() returns the rest.
  std::string take_text();
  std::string finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `text` escaped for a Graphviz HTML-like label: & < > " and ' become
// entities, a newline becomes a line break.
std::string dot_html_escape(std::string_view text);

}  // namespace setplay
