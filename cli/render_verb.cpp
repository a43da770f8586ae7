// setplaytool render [-o FILE.svg|FILE.html] PATH...: to-scale field drawings
// of every step; the HTML page also shows the state diagram when `dot`
// exists. Without -o (or with `-o -`) the SVG (or, with --format html, the
// page) goes to standard output.
#include <iostream>

#include "drawing.hpp"
#include "graphviz.hpp"
#include "setplay/backends/svg_field_writer.hpp"
#include "setplay/geometry/league.hpp"
#include "setplay/ir/number_format.hpp"
#include "verbs.hpp"

namespace setplay::cli {

namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// A warning per element the drawing left out (SP0920). Returns an exit code
// to stop with when nothing at all was drawn, else -1.
int report_clipped(const CommonOptions& common, const DrawingInput& input, const FieldDrawReport& report,
                   const geometry::LeagueProfile& league) {
  DiagnosticEngine diagnostics(common.max_errors);
  for (const FieldDrawReport::Clip& c : report.clipped) {
    diagnostics.report(diag::drawing_clipped({input.files.at(c.setplay), c.range, Precision::column}, c.what, league.key,
                                             ir::format_number(league.field_length),
                                             ir::format_number(league.field_width),
                                             ir::format_number(league.outside_margin)));
  }
  DiagnosticPrinter printer(common);
  printer.flush(diagnostics, input.sources);
  printer.summary(diagnostics);
  if (report.drawn > 0 || report.clipped.empty()) return -1;
  std::cerr << "setplaytool render: error: nothing left to draw: everything lies outside the " << league.key
            << " field; nothing written\n";
  return kInputErrors;
}

}  // namespace

int run_render(int argc, char** argv) {
  CommonOptions common;
  std::string setplay_name, output, format, league_name = "2d";
  bool full_field = false;
  po::options_description options("render options");
  po::positional_options_description positional;
  options.add_options()
      ("setplay", po::value(&setplay_name)->value_name("NAME"), "draw only the setplay with this name")
      ("league", po::value(&league_name)->value_name("2d|3d|msl|ssl|spl"), "the field to draw and check (default 2d)")
      ("output,o", po::value(&output)->value_name("FILE"),
       "write FILE.svg or FILE.html, atomically (default `-`: standard output)")
      ("format", po::value(&format)->value_name("svg|html"),
       "what to write (default: from the name of -o; svg on standard output)")
      ("full-field", po::bool_switch(&full_field),
       "draw the whole field in every panel (default: what the step uses, with an inset of the field)");
  double dot_timeout = 0;
  add_dot_timeout_option(options, dot_timeout);  // for the HTML page's state diagram
  add_common_options(options, positional, common);
  if (int code = parse_verb_options("render", "render [-o FILE.svg|FILE.html] [options] PATH...", argc, argv, options,
                                    positional, kDrawingExitCodes);
      code >= 0) {
    return code;
  }
  if (int code = check_dot_timeout("render", dot_timeout); code >= 0) return code;
  auto league = geometry::parse_league(league_name);
  if (!league) {
    std::cerr << "setplaytool render: error: unknown league `" << league_name << "`: use 2d, 3d, msl, ssl or spl\n";
    return kUsageOrIo;
  }
  if (output.empty()) output = "-";
  if (format.empty()) {
    if (output == "-" || ends_with(output, ".svg")) format = "svg";
    else if (ends_with(output, ".html") || ends_with(output, ".htm")) format = "html";
  }
  if (format != "svg" && format != "html") {
    std::cerr << "setplaytool render: error: cannot tell the format of `" << output
              << "`: name it *.svg or *.html, or give --format svg|html\n";
    return kUsageOrIo;
  }
  DrawingInput input;
  if (int code = load_for_drawing("render", common, setplay_name, input, output); code >= 0) return code;
  FieldDrawOptions draw;
  draw.league = *league;
  draw.full_field = full_field;
  const geometry::LeagueProfile& profile = geometry::profile(*league);
  FieldDrawReport report;
  if (format == "svg") {
    std::string svg = write_field_svg(input.playbook, draw, &report);
    if (int code = report_clipped(common, input, report, profile); code >= 0) return code;
    return write_output("render", output, svg);
  }

  std::string diagram;
  if (auto dot = find_dot()) {
    DotRun run = run_dot(*dot, write_dot(input.playbook, dot_options_for(input.playbook)), "svg", dot_timeout);
    if (!run.output) {
      std::cerr << "setplaytool render: error: " << run.error << '\n';
      return kInternal;
    }
    diagram = std::move(*run.output);
  } else {
    if (!common.quiet) std::cerr << "setplaytool render: note: " << kDotMissing << "; the page has no state diagram\n";
  }
  std::string page = write_field_html(input.playbook, draw, input.title, diagram, &report);
  if (int code = report_clipped(common, input, report, profile); code >= 0) return code;
  return write_output("render", output, page);
}

}  // namespace setplay::cli
