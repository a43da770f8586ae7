// DOT layout choices: HTML-like labels (so ids can be bold and every piece of
// user text is escaped the same way), node names derived from positions
// (`sp0_s1`) rather than ids, so duplicate or odd ids cannot clash.
#include "setplay/backends/dot_writer.hpp"

#include <algorithm>
#include <unordered_map>

#include <fmt/format.h>

#include "overload.hpp"
#include "setplay/ir/number_format.hpp"
#include "short_text.hpp"

namespace setplay {

namespace {

constexpr std::string_view kGrey = "gray60";
constexpr std::string_view kStuck = "firebrick";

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
  std::string finish() const { return fmt::format("sp{}_finish", setplay); }
  std::string abort() const { return fmt::format("sp{}_abort", setplay); }
  std::string missing(std::int64_t id) const { return fmt::format("sp{}_missing{}", setplay, id < 0 ? "m" + std::to_string(-id) : std::to_string(id)); }
  std::string start() const { return fmt::format("sp{}_start", setplay); }
  std::string any() const { return fmt::format("sp{}_any", setplay); }
};

std::string step_label(const ir::Step& step, const DotStepFacts& facts) {
  std::string rows = row(fmt::format("<b>step {}</b>", step.id.value));
  rows += row("lead: " + dot_html_escape(shorttext::player(step.lead_player)));
  std::string timing;
  if (step.wait_time) timing += "wait " + ir::format_number(step.wait_time->value);
  if (step.abort_time && step.abort_time->value != 0) {
    if (!timing.empty()) timing += ", ";
    timing += "abort " + ir::format_number(step.abort_time->value);
  }
  if (!timing.empty()) rows += row(dot_html_escape(timing));
  if (step.condition) rows += row("<i>if</i> " + dot_html_escape(shorttext::condition(*step.condition)));
  for (const ir::Participation& p : step.participants) rows += row(dot_html_escape(participant(p)));
  if (!facts.reachable) rows += row("<i>unreachable</i>");
  else if (!facts.can_finish) rows += row("<b>no path to finish</b>");
  return table(rows);
}

// The condition on the first line, then one line per directive.
std::string edge_label(const std::optional<ir::Condition>& condition, const std::optional<ir::DirectiveList>& directives,
                       std::size_t number) {
  std::string rows = row(fmt::format("<b>{}</b> ", number) +
                         (condition ? dot_html_escape(shorttext::condition(*condition)) : std::string("always")));
  if (directives) {
    for (const ir::Directive& d : directives->items) rows += row(dot_html_escape(shorttext::directive(d)));
  }
  return table(rows);
}

class Writer {
 public:
  Writer(const DotOptions& options) : options_(options) {}

  std::string run(const ir::Playbook& playbook) {
    out_ += fmt::format("digraph \"{}\" {{\n", quote_escape(options_.graph_name));
    out_ += "  graph [rankdir=TB, fontname=\"Helvetica\", nodesep=0.4, ranksep=0.5];\n";
    out_ += "  node [shape=box, style=\"rounded,filled\", fillcolor=\"#f7f7ff\", fontname=\"Helvetica\", fontsize=10];\n";
    out_ += "  edge [fontname=\"Helvetica\", fontsize=9];\n";
    for (std::size_t i = 0; i < playbook.setplays.size(); ++i) setplay(playbook.setplays[i], i);
    out_ += "}\n";
    return std::move(out_);
  }

 private:
  static std::string quote_escape(std::string_view text) {
    std::string out;
    for (char c : text) {
      if (c == '"' || c == '\\') out += '\\';
      out += c == '\n' ? ' ' : c;
    }
    return out;
  }

  DotStepFacts facts_of(std::size_t setplay, std::size_t step, const ir::Setplay& sp) const {
    if (setplay < options_.facts.size() && options_.facts[setplay].size() == sp.steps.size()) {
      return options_.facts[setplay][step];
    }
    return {};
  }

  void setplay(const ir::Setplay& sp, std::size_t index) {
    const Names n{index};
    std::string title = "<b>" + dot_html_escape(sp.name) + "</b>";
    if (sp.id) title += fmt::format(" (id {})", sp.id->value);
    if (sp.invertible && *sp.invertible) title += ", invertible";
    std::string rows = row(title, "center");
    if (sp.comment) rows += row(dot_html_escape(sp.comment->text), "center");
    out_ += fmt::format("  subgraph cluster_sp{} {{\n    label={};\n    style=\"rounded\"; color=\"#888888\";\n", index,
                        table(rows));
    out_ += fmt::format("    {} [shape=point, width=0.12, label=\"\"];\n", n.start());

    bool uses_finish = false, uses_abort = sp.abort_condition.has_value();
    std::vector<std::int64_t> missing;
    std::string edges;
    // Step id -> index of the first step with it, built once: searching the
    // steps for every transition made 100,000 steps take minutes.
    std::unordered_map<std::int64_t, std::size_t> index_of;
    index_of.reserve(sp.steps.size());
    for (std::size_t j = 0; j < sp.steps.size(); ++j) index_of.try_emplace(sp.steps[j].id.value, j);
    auto target_of = [&](std::int64_t id) -> std::string {
      if (auto it = index_of.find(id); it != index_of.end()) return n.step(it->second);
      if (std::find(missing.begin(), missing.end(), id) == missing.end()) missing.push_back(id);
      return n.missing(id);
    };
    if (!sp.steps.empty()) edges += fmt::format("    {} -> {} [label=\"start\"];\n", n.start(), target_of(0));

    for (std::size_t j = 0; j < sp.steps.size(); ++j) {
      const ir::Step& step = sp.steps[j];
      const DotStepFacts f = facts_of(index, j, sp);
      std::string attrs;
      if (!f.reachable) {
        attrs = fmt::format(", color={0}, fontcolor={0}, fillcolor=\"#eeeeee\", style=\"rounded,filled,dashed\"", kGrey);
      } else if (!f.can_finish) {
        attrs = fmt::format(", color={}, penwidth=2, fillcolor=\"#fff0f0\"", kStuck);
      }
      out_ += fmt::format("    {} [label={}{}];\n", n.step(j), step_label(step, f), attrs);

      std::string style = f.reachable ? "" : fmt::format(", color={0}, fontcolor={0}", kGrey);
      for (std::size_t t = 0; t < step.transitions.size(); ++t) {
        ir::visit(Overload{[&](const ir::NextStep& x) {
                              edges += fmt::format("    {} -> {} [label={}{}];\n", n.step(j), target_of(x.step.value),
                                                   edge_label(x.condition, x.directives, t), style);
                            },
                            [&](const ir::Finish& x) {
                              uses_finish = true;
                              edges += fmt::format("    {} -> {} [label={}{}];\n", n.step(j), n.finish(),
                                                   edge_label(x.condition, x.directives, t), style);
                            },
                            [&](const ir::Abort& x) {
                              uses_abort = true;
                              edges += fmt::format("    {} -> {} [label={}{}];\n", n.step(j), n.abort(),
                                                   edge_label(x.condition, x.directives, t), style);
                            }},
                   step.transitions[t].value);
      }
      if (step.abort_time && step.abort_time->value != 0) {
        uses_abort = true;
        edges += fmt::format("    {} -> {} [style=dashed, label=\"after {}\"{}];\n", n.step(j), n.abort(),
                             ir::format_number(step.abort_time->value), style);
      }
    }
    for (std::int64_t id : missing) {
      out_ += fmt::format("    {} [shape=box, style=\"dashed\", color={}, label=\"missing step {}\"];\n", n.missing(id),
                          kStuck, id);
    }
    if (uses_finish) {
      out_ += fmt::format("    {} [shape=doublecircle, style=filled, fillcolor=\"#c8f0c8\", label=\"finish\"];\n",
                          n.finish());
    }
    if (uses_abort) {
      out_ += fmt::format("    {} [shape=octagon, style=filled, fillcolor=\"#f6c8c8\", label=\"abort\"];\n", n.abort());
    }
    if (sp.abort_condition) {
      // abortCond holds in every step: drawn once, from a stand-in for "any step".
      out_ += fmt::format("    {} [shape=plaintext, style=\"\", label=\"any step\"];\n", n.any());
      edges += fmt::format("    {} -> {} [style=dashed, label={}];\n", n.any(), n.abort(),
                           table(row("<i>abortCond</i> " + dot_html_escape(shorttext::condition(*sp.abort_condition)))));
    }
    out_ += edges;
    out_ += "  }\n";
  }

  const DotOptions& options_;
  std::string out_;
};

}  // namespace

std::string dot_html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      case '\n': out += "<br align=\"left\"/>"; break;
      case '\r': break;
      default:
        // Other control characters have no place in a label.
        out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    }
  }
  return out;
}

std::string write_dot(const ir::Playbook& playbook, const DotOptions& options) {
  return Writer(options).run(playbook);
}

}  // namespace setplay
