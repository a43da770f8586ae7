// DOT layout choices: HTML-like labels (so ids can be bold and every piece of
// user text is escaped the same way), node names derived from positions
// (`sp0_s1`) rather than ids, so duplicate or odd ids cannot clash.
//
// The shape is chosen so that `dot` stays fast at any size (docs/performance.md,
// "State diagrams"): no node receives edges from many steps (a shared finish or
// abort sink made dot's layout explode), so every finish, abort and missing
// target is a small stub of its own, an abortTime is a line in its step, and
// abortCond a note. The transitions are told in their step: an edge carries
// only its number (a tail label, placed after the layout) and a tooltip, since
// real edge labels double the ranks and put a wide virtual node on every long
// edge. One setplay is laid out without a cluster; several are clusters that
// dot lays out one by one and packs (`pack`).
#include "setplay/backends/dot_writer.hpp"

#include <memory>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>

#include "overload.hpp"
#include "setplay/backends/markup_text.hpp"
#include "setplay/ir/number_format.hpp"
#include "short_text.hpp"

namespace setplay {

namespace {

constexpr std::string_view kGrey = "gray60";
constexpr std::string_view kStuck = "firebrick";
// After a bold or italic word: dot writes the rest of the line as an SVG
// <text> of its own, and a plain leading space there is dropped by browsers
// ("ifplaym ck_our"); a no-break space is kept.
constexpr std::string_view kSpace = "&#160;";

std::string row(std::string_view html, std::string_view align = "left") {
  return fmt::format("<tr><td align=\"{}\">{}</td></tr>", align, html);
}

std::string table(const std::string& rows) {
  return "<<table border=\"0\" cellborder=\"0\" cellspacing=\"0\" cellpadding=\"1\">" + rows + "</table>>";
}

std::string participant(const ir::Participation& p) {
  std::string text = shorttext::player(p.player);
  if (p.at) text += " at " + shorttext::region(*p.at);
  return text;
}

struct Names {
  std::size_t setplay;
  std::string step(std::size_t i) const { return fmt::format("sp{}_s{}", setplay, i); }
  // The stub a finish, abort or missing target of transition t of step i is.
  std::string stub(std::size_t i, std::size_t t) const { return fmt::format("sp{}_s{}_t{}", setplay, i, t); }
  std::string start() const { return fmt::format("sp{}_start", setplay); }
  std::string abort_condition() const { return fmt::format("sp{}_abortcond", setplay); }
};

std::string italic_then(std::string_view word, std::string_view escaped_text) {
  return fmt::format("<i>{}</i>{}{}", word, kSpace, escaped_text);
}

// Where a transition leads, as its row in the step says it.
std::string destination(const ir::Transition& t) {
  return ir::visit(Overload{[](const ir::NextStep& x) { return fmt::format("step {}", x.step.value); },
                             [](const ir::Finish&) { return std::string("finish"); },
                             [](const ir::Abort&) { return std::string("abort"); }},
                    t.value);
}

const std::optional<ir::Condition>& condition_of(const ir::Transition& t) {
  return ir::visit([](const auto& x) -> const std::optional<ir::Condition>& { return x.condition; }, t.value);
}

const std::optional<ir::DirectiveList>& directives_of(const ir::Transition& t) {
  return ir::visit([](const auto& x) -> const std::optional<ir::DirectiveList>& { return x.directives; }, t.value);
}

// Transition `number`: where it leads and its condition on one line, then one
// line per directive (the plain text, for tooltips, when `html` is false).
std::string transition_text(const ir::Transition& t, std::size_t number, bool html) {
  const auto& c = condition_of(t);
  const std::string when = c ? shorttext::condition(*c) : std::string("always");
  if (!html) {
    std::string text = fmt::format("transition {} to {}: {}", number, destination(t), when);
    if (const auto& d = directives_of(t)) {
      for (const ir::Directive& x : d->items) text += "\n" + shorttext::directive(x);
    }
    return text;
  }
  std::string rows = row(fmt::format("<b>{}</b>{}to {}: {}", number, kSpace, destination(t), dot_html_escape(when)));
  if (const auto& d = directives_of(t)) {
    for (const ir::Directive& x : d->items) rows += row(fmt::format("{0}{0}{0}{1}", kSpace, dot_html_escape(shorttext::directive(x))));
  }
  return rows;
}

// The step, then its transitions below a line: the edges leaving it carry only
// their numbers, so that the layout needs no room for long edge labels.
std::string step_label(const ir::Step& step, const DotStepFacts& facts) {
  std::string rows = row(fmt::format("<b>step {}</b>", step.id.value));
  rows += row("lead: " + dot_html_escape(shorttext::player(step.lead_player)));
  std::string timing;
  if (step.wait_time) timing += "wait " + ir::format_number(step.wait_time->value);
  if (step.abort_time && step.abort_time->value != 0) {
    if (!timing.empty()) timing += ", ";
    timing += "abort after " + ir::format_number(step.abort_time->value);
  }
  if (!timing.empty()) rows += row(dot_html_escape(timing));
  if (step.condition) rows += row(italic_then("if", dot_html_escape(shorttext::condition(*step.condition))));
  for (const ir::Participation& p : step.participants) rows += row(dot_html_escape(participant(p)));
  if (!facts.reachable) rows += row("<i>unreachable</i>");
  else if (!facts.can_finish) rows += row("<b>no path to finish</b>");
  if (!step.transitions.empty()) {
    rows += "<tr><td height=\"4\"></td></tr><hr/><tr><td height=\"4\"></td></tr>";
    for (std::size_t t = 0; t < step.transitions.size(); ++t) rows += transition_text(step.transitions[t], t, true);
  }
  return table(rows);
}

class Writer {
 public:
  explicit Writer(std::string graph_name) : graph_name_(std::move(graph_name)) {}

  // `single`: the graph is one setplay, drawn without a cluster.
  void header(bool single) {
    single_ = single;
    out_ += fmt::format("digraph \"{}\" {{\n", quote_escape(graph_name_));
    // forcelabels: the `start` xlabel is drawn even where it overlaps.
    out_ += fmt::format("  graph [rankdir=TB, fontname=\"Helvetica\", nodesep=0.4, ranksep=0.5, forcelabels=true{}];\n",
                        single_ ? ", labelloc=t" : ", pack=true, packmode=\"clust\"");
    out_ += "  node [shape=box, style=\"rounded,filled\", fillcolor=\"#f7f7ff\", fontname=\"Helvetica\", fontsize=10];\n";
    out_ += "  edge [fontname=\"Helvetica\", fontsize=9, labelfontsize=9];\n";
  }

  void footer() { out_ += "}\n"; }

  std::string take() {
    std::string text;
    text.swap(out_);
    return text;
  }

 private:
  // Text for a quoted DOT string; a newline becomes a space, or a line break
  // (`\n`) where dot honours one (tooltips).
  static std::string quote_escape(std::string_view text, bool keep_lines = false) {
    std::string out;
    for (char c : text) {
      if (c == '"' || c == '\\') out += '\\';
      if (c == '\n') out += keep_lines ? "\\n" : " ";
      else if (c != '\r') out += c;
    }
    return out;
  }

  // A vector of the wrong size (or none) draws the setplay without the marks.
  static DotStepFacts facts_of(const std::vector<DotStepFacts>& facts, std::size_t step, const ir::Setplay& sp) {
    if (facts.size() == sp.steps.size()) return facts[step];
    return {};
  }

 public:
  void setplay(const ir::Setplay& sp, std::size_t index, const std::vector<DotStepFacts>& facts) {
    const Names n{index};
    std::string title = "<b>" + dot_html_escape(sp.name) + "</b>";
    if (sp.id) title += fmt::format("{}(id {})", kSpace, sp.id->value);
    if (sp.invertible && *sp.invertible) title += ", invertible";
    std::string rows = row(title, "center");
    if (sp.comment) rows += row(dot_html_escape(sp.comment->text), "center");
    // One setplay is the whole graph (its title the graph's label): a cluster
    // would only slow the layout down.
    const std::string indent = single_ ? "  " : "    ";
    if (single_) {
      out_ += fmt::format("  label={};\n", table(rows));
    } else {
      out_ += fmt::format("  subgraph cluster_sp{} {{\n    label={};\n    style=\"rounded\"; color=\"#888888\";\n", index,
                          table(rows));
    }
    out_ += fmt::format("{}{} [shape=point, width=0.12, label=\"\"];\n", indent, n.start());

    std::string edges;
    // Step id -> index of the first step with it, built once: searching the
    // steps for every transition made 100,000 steps take minutes.
    std::unordered_map<std::int64_t, std::size_t> index_of;
    index_of.reserve(sp.steps.size());
    for (std::size_t j = 0; j < sp.steps.size(); ++j) index_of.try_emplace(sp.steps[j].id.value, j);
    if (auto first = index_of.find(0); first != index_of.end()) {
      edges += fmt::format("{}{} -> {} [xlabel=\"start\"];\n", indent, n.start(), n.step(first->second));
    } else if (!sp.steps.empty()) {
      out_ += fmt::format("{}{}_missing [shape=box, style=\"dashed\", color={}, label=\"missing step 0\"];\n", indent,
                          n.start(), kStuck);
      edges += fmt::format("{}{} -> {}_missing [xlabel=\"start\"];\n", indent, n.start(), n.start());
    }

    for (std::size_t j = 0; j < sp.steps.size(); ++j) {
      const ir::Step& step = sp.steps[j];
      const DotStepFacts f = facts_of(facts, j, sp);
      std::string attrs;
      if (!f.reachable) {
        attrs = fmt::format(", color={0}, fontcolor={0}, fillcolor=\"#eeeeee\", style=\"rounded,filled,dashed\"", kGrey);
      } else if (!f.can_finish) {
        attrs = fmt::format(", color={}, penwidth=2, fillcolor=\"#fff0f0\"", kStuck);
      }
      out_ += fmt::format("{}{} [label={}{}];\n", indent, n.step(j), step_label(step, f), attrs);

      const std::string style = f.reachable ? "" : fmt::format(", color={0}, fontcolor={0}", kGrey);
      for (std::size_t t = 0; t < step.transitions.size(); ++t) {
        const auto edge = [&](const std::string& to) {
          const std::string tooltip = fmt::format("step {}, {}", step.id.value, transition_text(step.transitions[t], t, false));
          edges += fmt::format("{}{} -> {} [taillabel=\"{}\", tooltip=\"{}\"{}];\n", indent, n.step(j), to, t,
                               quote_escape(tooltip, true), style);
        };
        const std::string stub = n.stub(j, t);
        ir::visit(Overload{[&](const ir::NextStep& x) {
                              if (auto it = index_of.find(x.step.value); it != index_of.end()) {
                                return edge(n.step(it->second));
                              }
                              out_ += fmt::format("{}{} [shape=box, style=\"dashed\", color={}, label=\"missing step {}\"];\n",
                                                  indent, stub, kStuck, x.step.value);
                              edge(stub);
                            },
                            [&](const ir::Finish&) {
                              out_ += fmt::format("{}{} [shape=doublecircle, style=filled, fillcolor=\"#c8f0c8\", "
                                                  "fontsize=9, margin=0, label=\"finish\"];\n",
                                                  indent, stub);
                              edge(stub);
                            },
                            [&](const ir::Abort&) {
                              out_ += fmt::format("{}{} [shape=octagon, style=filled, fillcolor=\"#f6c8c8\", "
                                                  "fontsize=9, margin=0, label=\"abort\"];\n",
                                                  indent, stub);
                              edge(stub);
                            }},
                   step.transitions[t].value);
      }
    }
    if (sp.abort_condition) {
      // abortCond holds in every step: a note of its own, not an edge from each.
      out_ += fmt::format("{}{} [style=\"rounded,filled,dashed\", fillcolor=\"#f6c8c8\", label={}];\n", indent,
                          n.abort_condition(),
                          table(row(italic_then("abortCond", dot_html_escape(shorttext::condition(*sp.abort_condition)))) +
                                row("abort from any step")));
    }
    out_ += edges;
    if (!single_) out_ += "  }\n";
  }

 private:
  std::string graph_name_;
  bool single_ = false;
  std::string out_;
};

}  // namespace

std::string dot_html_escape(std::string_view text) { return markup_text(text, "<br align=\"left\"/>"); }

std::string write_dot(const ir::Playbook& playbook, const DotOptions& options) {
  Writer out(options.graph_name);
  out.header(playbook.setplays.size() == 1);
  static const std::vector<DotStepFacts> kNone;
  for (std::size_t i = 0; i < playbook.setplays.size(); ++i) {
    out.setplay(playbook.setplays[i], i, i < options.facts.size() ? options.facts[i] : kNone);
  }
  out.footer();
  return out.take();
}

// The header depends on whether there is one setplay or several, so the
// first is held until a second arrives or the graph ends.
struct DotStreamWriter::Impl {
  explicit Impl(std::string graph_name) : out(std::move(graph_name)) {}
  Writer out;
  std::size_t count = 0;
  std::optional<ir::Setplay> first;
  std::vector<DotStepFacts> first_facts;
};

DotStreamWriter::DotStreamWriter(std::string graph_name) : impl_(std::make_unique<Impl>(std::move(graph_name))) {}
DotStreamWriter::~DotStreamWriter() = default;

void DotStreamWriter::setplay(ir::Setplay&& sp, std::vector<DotStepFacts> facts) {
  Impl& s = *impl_;
  if (s.count == 0) {
    s.first = std::move(sp);
    s.first_facts = std::move(facts);
  } else {
    if (s.count == 1) {
      s.out.header(false);
      s.out.setplay(*s.first, 0, s.first_facts);
      s.first.reset();
      s.first_facts.clear();
    }
    s.out.setplay(sp, s.count, facts);
  }
  ++s.count;
}

std::string DotStreamWriter::take_text() { return impl_->out.take(); }

std::string DotStreamWriter::finish() {
  Impl& s = *impl_;
  if (s.count <= 1) {
    s.out.header(s.count == 1);
    if (s.first) s.out.setplay(*s.first, 0, s.first_facts);
    s.first.reset();
  }
  s.out.footer();
  return s.out.take();
}

}  // namespace setplay
