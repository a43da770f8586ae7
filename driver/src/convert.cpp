#include "setplay/driver/convert.hpp"

#include <optional>
#include <set>

#include <fmt/format.h>

#include "setplay/backends/binary_writer.hpp"
#include "setplay/backends/libsetplay_writer.hpp"
#include "setplay/backends/xml_writer.hpp"
#include "setplay/semantic/step_graph.hpp"

namespace setplay::driver {

namespace {

// fmt's reading: each text input is written in its own syntax while it is
// read, one setplay at a time, so that no playbook is ever held whole. What
// the writer cannot represent goes to `writer_findings`; a binary input is
// read (to report its errors) but gets no text.
bool format_inputs(const std::vector<std::string>& paths, const WriterOptions& writer, SourceManager& sources,
                   DiagnosticEngine& diagnostics, DiagnosticEngine& writer_findings,
                   std::vector<FormattedInput>& formatted) {
  return each_loaded_file(paths, sources, diagnostics, [&](const std::string& path, FileId file) {
    FormattedInput in;
    in.path = path;
    in.file = file;
    in.format = detect_format(sources.file(file).text());
    ReadOptions options;
    options.format = in.format;
    options.libsetplay_spelling = writer.sexpr.libsetplay;
    ir::Comments trailing;
    if (in.format == InputFormat::xml) {
      XmlStreamWriter out;
      trailing = read_source_each(sources, file, diagnostics, [&](ir::Setplay&& sp) {
        check_xml(sp, file, writer_findings);
        out.setplay(sp);
      }, options);
      in.text = out.finish(trailing);
    } else if (in.format == InputFormat::sexpr) {
      SexprStreamWriter out(writer.sexpr);
      LibsetplayCheck libsetplay;
      trailing = read_source_each(sources, file, diagnostics, [&](ir::Setplay&& sp) {
        // What the original library cannot express is an error, not a silent change.
        if (writer.sexpr.libsetplay) libsetplay.setplay(sp, file);
        out.setplay(sp);
      }, options);
      libsetplay.finish(writer_findings);
      in.text = out.finish(trailing);
    } else {
      read_source_each(sources, file, diagnostics, [](ir::Setplay&&) {}, options);
    }
    formatted.push_back(std::move(in));
  });
}

ReportSummary summary_of(const DiagnosticEngine& diagnostics, std::size_t files) {
  return {files, diagnostics.error_count(), diagnostics.warning_count()};
}

// Delivers what is left, then the summary; returns `outcome`.
Outcome finish(Outcome outcome, DiagnosticEngine& diagnostics, std::size_t files, const SourceManager& sources,
               DiagnosticConsumer& consumer, ReportSummary& summary) {
  deliver(diagnostics, sources, consumer);
  summary = summary_of(diagnostics, files);
  consumer.finish(summary, sources);
  return outcome;
}

// One of the text writers, fed a setplay at a time.
class TextWriter {
 public:
  TextWriter(Target to, const WriterOptions& writer) {
    if (to == Target::sexpr) sexpr_.emplace(writer.sexpr);
    if (to == Target::xml) xml_.emplace();
    if (to == Target::dot) dot_.emplace();
  }
  void setplay(ir::Setplay&& sp) {
    if (sexpr_) sexpr_->setplay(sp);
    if (xml_) xml_->setplay(sp);
    if (dot_) {
      std::vector<DotStepFacts> facts;
      if (auto flags = step_flags(sp)) {
        for (const StepFlags& f : *flags) facts.push_back({f.reachable, f.can_finish});
      }
      dot_->setplay(std::move(sp), std::move(facts));
    }
  }
  std::string take_text() {
    if (sexpr_) return sexpr_->take_text();
    if (xml_) return xml_->take_text();
    return dot_->take_text();
  }
  std::string finish(const ir::Comments& trailing) {
    if (sexpr_) return sexpr_->finish(trailing);
    if (xml_) return xml_->finish(trailing);
    return dot_->finish();  // a drawing has no comments
  }

 private:
  std::optional<SexprStreamWriter> sexpr_;
  std::optional<XmlStreamWriter> xml_;
  std::optional<DotStreamWriter> dot_;
};

// convert to a text target, each setplay written as it is read: the same
// output and diagnostics as reading every input, merging them and writing
// the playbook (read_inputs, merge), without holding it. What the target
// cannot hold (check_xml, LibsetplayCheck) is held and reported after every
// reader's diagnostics, and only when they have no error, as before.
ConvertResult convert_text(const std::vector<std::string>& paths, const ConvertOptions& options,
                           SourceManager& sources, DiagnosticConsumer& consumer) {
  ConvertResult result;
  DiagnosticEngine diagnostics(options.max_errors);
  DiagnosticEngine xml_findings;  // no cap: merged into `diagnostics` at the end
  LibsetplayCheck libsetplay;
  const bool libsetplay_check = options.to == Target::sexpr && options.writer.sexpr.libsetplay;
  TextWriter writer(options.to, options.writer);
  std::string collected;
  const OutputSink sink = options.sink ? options.sink : OutputSink([&](std::string_view piece) { collected += piece; });
  // Once an error is seen the output is lost anyway: nothing more is made.
  bool writing = true;
  auto emit = [&](ir::Setplay&& sp) {
    writer.setplay(std::move(sp));
    if (std::string text = writer.take_text(); !text.empty()) sink(text);
  };
  // merge(): the comments after one file's last setplay stand before the next
  // file's first, and a stripped binary's invented names (`setplay0`) are
  // numbered again avoiding every real name. From the first invented name on,
  // the setplays are held, since the real names still to come decide theirs.
  ir::Comments carried;
  std::vector<std::string> real_names;
  std::vector<ir::Setplay> held;
  std::size_t files = 0;
  std::optional<std::string> output_is_input;
  const bool loaded = each_loaded_file(paths, sources, diagnostics, [&](const std::string&, FileId file) {
    ++files;
    ReadOptions read_options;
    read_options.format = options.from.value_or(detect_format(sources.file(file).text()));
    read_options.libsetplay_spelling = options.writer.sexpr.libsetplay;
    bool first = true;
    const ir::Comments trailing = read_source_each(sources, file, diagnostics, [&](ir::Setplay&& sp) {
      if (first && !carried.empty()) sp.comments.insert(sp.comments.begin(), carried.begin(), carried.end());
      if (first) carried.clear();
      first = false;
      // XML's limits are checked per input, where the positions still fit.
      if (options.to == Target::xml) check_xml(sp, file, xml_findings);
      if (libsetplay_check) libsetplay.setplay(sp, file);
      if (diagnostics.has_errors() || xml_findings.has_errors()) writing = false;
      if (!writing) return;
      if (!sp.name_invented) real_names.push_back(sp.name);
      if (sp.name_invented || !held.empty()) {
        held.push_back(std::move(sp));
      } else {
        emit(std::move(sp));
      }
    }, read_options);
    carried.insert(carried.end(), trailing.begin(), trailing.end());
  }, options.output_file, &output_is_input);
  if (output_is_input) {
    result.outcome = Outcome::output_is_input;
    result.output_is_input = *output_is_input;
    return result;
  }
  if (loaded && !diagnostics.has_errors()) {
    diagnostics.merge(xml_findings.take());
    if (libsetplay_check) libsetplay.finish(diagnostics);  // one playbook is written: its ids are one set
  }
  if (!loaded || diagnostics.has_errors()) {
    result.outcome = finish(!loaded ? Outcome::io_failed : Outcome::input_errors, diagnostics, files, sources, consumer,
                            result.summary);
    return result;
  }
  if (files > 1) {
    const std::set<std::string> taken(real_names.begin(), real_names.end());
    std::size_t next = 0;
    for (ir::Setplay& sp : held) {
      if (!sp.name_invented) continue;
      do {
        sp.name = fmt::format("setplay{}", next++);
      } while (taken.count(sp.name) != 0);
    }
  }
  for (ir::Setplay& sp : held) emit(std::move(sp));
  held.clear();
  sink(writer.finish(carried));
  result.output = std::move(collected);
  finish(result.outcome, diagnostics, files, sources, consumer, result.summary);
  return result;
}

}  // namespace

FormatResult format(const std::vector<std::string>& paths, const FormatOptions& options, SourceManager& sources,
                    DiagnosticConsumer& consumer) {
  FormatResult result;
  DiagnosticEngine diagnostics(options.max_errors);
  DiagnosticEngine writer_findings(options.max_errors);
  bool read = format_inputs(paths, options.writer, sources, diagnostics, writer_findings, result.files);
  const std::size_t files = result.files.size();
  if (!read || diagnostics.has_errors()) {
    result.outcome = finish(read ? Outcome::input_errors : Outcome::io_failed, diagnostics, files, sources, consumer,
                            result.summary);
    return result;
  }
  // fmt formats text; a binary playbook has no layout to keep canonical.
  // What the reader said is shown before the XML writer's findings.
  for (const FormattedInput& in : result.files) {
    if (in.format == InputFormat::binary) {
      result.binary_input = in.path;
      result.outcome = finish(Outcome::binary_input, diagnostics, files, sources, consumer, result.summary);
      return result;
    }
  }
  diagnostics.merge(writer_findings.take());
  result.outcome = finish(diagnostics.has_errors() ? Outcome::input_errors : Outcome::ok, diagnostics, files, sources,
                          consumer, result.summary);
  return result;
}

ConvertResult convert(const std::vector<std::string>& paths, const ConvertOptions& options, SourceManager& sources,
                      DiagnosticConsumer& consumer) {
  if (options.to != Target::binary) return convert_text(paths, options, sources, consumer);
  ConvertResult result;
  DiagnosticEngine diagnostics(options.max_errors);
  ReadOptions read;
  read.format = options.from;
  read.libsetplay_spelling = options.writer.sexpr.libsetplay;
  Inputs inputs = read_inputs(paths, sources, diagnostics, read, options.output_file);
  if (inputs.output_is_input) {
    result.outcome = Outcome::output_is_input;
    result.output_is_input = *inputs.output_is_input;
    return result;
  }
  const std::size_t files = inputs.files.size();
  if (inputs.io_failed || diagnostics.has_errors()) {
    result.outcome = finish(inputs.io_failed ? Outcome::io_failed : Outcome::input_errors, diagnostics, files, sources,
                            consumer, result.summary);
    return result;
  }
  ir::Playbook book = merge(inputs.files);
  if (auto bytes = write_binary(book, diagnostics, BinaryWriteOptions{options.strip})) {
    result.output = std::move(*bytes);
  } else {
    result.outcome = Outcome::input_errors;
  }
  finish(result.outcome, diagnostics, files, sources, consumer, result.summary);
  return result;
}

ConvertResult encode(const std::vector<std::string>& paths, const EncodeOptions& options, SourceManager& sources,
                     DiagnosticConsumer& consumer) {
  ConvertOptions convert_options;
  convert_options.to = Target::binary;
  convert_options.strip = options.strip;
  convert_options.max_errors = options.max_errors;
  convert_options.output_file = options.output_file;
  return convert(paths, convert_options, sources, consumer);
}

DotOptions dot_options_for(const ir::Playbook& playbook) {
  DotOptions options;
  for (const ir::Setplay& sp : playbook.setplays) {
    std::vector<DotStepFacts> facts;
    if (auto flags = step_flags(sp)) {
      for (const StepFlags& f : *flags) facts.push_back({f.reachable, f.can_finish});
    }
    options.facts.push_back(std::move(facts));
  }
  return options;
}

}  // namespace setplay::driver
