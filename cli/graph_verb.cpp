// setplaytool graph PATH: the state diagram of each setplay as Graphviz DOT,
// or rendered by `dot` (--render svg|png).
#include <iostream>

#include "atomic_write.hpp"
#include "drawing.hpp"
#include "graphviz.hpp"
#include "verbs.hpp"

namespace setplay::cli {

int run_graph(int argc, char** argv) {
  CommonOptions common;
  std::string setplay_name, output, render;
  po::options_description options("graph options");
  po::positional_options_description positional;
  options.add_options()
      ("setplay", po::value(&setplay_name)->value_name("NAME"), "draw only the setplay with this name")
      ("output,o", po::value(&output)->value_name("FILE"), "write to FILE, atomically (default `-`: standard output)")
      ("render", po::value(&render)->value_name("svg|png"),
       "run Graphviz `dot` on the graph (png: never to a terminal)");
  double dot_timeout = 0;
  add_dot_timeout_option(options, dot_timeout);
  add_common_options(options, positional, common);
  if (int code = parse_verb_options("graph", "graph [-o FILE] [options] PATH...", argc, argv, options, positional,
                                    kDrawingExitCodes);
      code >= 0) {
    return code;
  }
  if (!render.empty() && render != "svg" && render != "png") {
    std::cerr << "setplaytool graph: error: --render must be svg or png\n";
    return kUsageOrIo;
  }
  if (int code = check_dot_timeout("graph", dot_timeout); code >= 0) return code;
  if (render == "png") {
    if (int code = check_binary_stdout("graph", output); code >= 0) return code;
  }
  std::optional<std::string> dot;
  if (!render.empty()) {
    // Said before any work, so a missing tool is never mistaken for bad input.
    dot = find_dot();
    if (!dot) {
      std::cerr << "setplaytool graph: error: --render needs " << kDotMissing
                << "; without --render the DOT text is written\n";
      return kUsageOrIo;
    }
  }
  if (!dot) {
    // The DOT text is written as the setplays are read; a file is replaced
    // only once all of it is there.
    if (output.empty() || output == "-") {
      std::string text;
      if (int code = draw_each("graph", common, setplay_name, output, [&](std::string_view piece) { text += piece; });
          code >= 0) {
        return code;
      }
      return write_output("graph", output, text);
    }
    AtomicFileWriter file(output);
    if (int code = draw_each("graph", common, setplay_name, output, [&](std::string_view piece) { file.write(piece); });
        code >= 0) {
      return code;
    }
    if (auto error = file.commit()) {
      std::cerr << "setplaytool graph: error: " << *error << '\n';
      return kUsageOrIo;
    }
    return kOk;
  }
  DrawingInput input;
  if (int code = load_for_drawing("graph", common, setplay_name, input, output); code >= 0) return code;
  std::string text = write_dot(input.playbook, dot_options_for(input.playbook));
  if (dot) {
    DotRun run = run_dot(*dot, text, render, dot_timeout);
    if (!run.output) {
      std::cerr << "setplaytool graph: error: " << run.error << '\n';
      return kInternal;
    }
    text = std::move(*run.output);
  }
  return write_output("graph", output, text);
}

}  // namespace setplay::cli
