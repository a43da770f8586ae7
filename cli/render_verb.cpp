// setplaytool render [-o FILE.svg|FILE.html] PATH...: to-scale field drawings
// of every step; the HTML page also shows the state diagram when `dot`
// exists. Without -o (or with `-o -`) the SVG (or, with --format html, the
// page) goes to standard output.
#include <iostream>

#include "drawing.hpp"
#include "graphviz.hpp"
#include "setplay/backends/svg_field_writer.hpp"
#include "setplay/geometry/league.hpp"
#include "verbs.hpp"

namespace setplay::cli {

namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

int run_render(int argc, char** argv) {
  CommonOptions common;
  std::string setplay_name, output, format, league_name = "2d";
  po::options_description options("render options");
  po::positional_options_description positional;
  options.add_options()
      ("setplay", po::value(&setplay_name)->value_name("NAME"), "draw only the setplay with this name")
      ("league", po::value(&league_name)->value_name("2d|3d|msl|ssl|spl"), "the field to draw (default 2d)")
      ("output,o", po::value(&output)->value_name("FILE"),
       "write FILE.svg or FILE.html, atomically (default `-`: standard output)")
      ("format", po::value(&format)->value_name("svg|html"),
       "what to write (default: from the name of -o; svg on standard output)");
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
  if (int code = check_output_not_input("render", output, common.paths); code >= 0) return code;
  DrawingInput input;
  if (int code = load_for_drawing("render", common, setplay_name, input); code >= 0) return code;
  FieldDrawOptions draw;
  draw.league = *league;
  if (format == "svg") return write_output("render", output, write_field_svg(input.playbook, draw));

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
  return write_output("render", output, write_field_html(input.playbook, draw, input.title, diagram));
}

}  // namespace setplay::cli
