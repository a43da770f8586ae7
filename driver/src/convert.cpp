#include "setplay/driver/convert.hpp"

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
  ConvertResult result;
  DiagnosticEngine diagnostics(options.max_errors);
  // dot draws the playbook; its inputs are read as for any text target.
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
  // XML's limits are checked per input, where the positions still fit.
  if (!inputs.io_failed && !diagnostics.has_errors() && options.to == Target::xml) {
    for (const Input& in : inputs.files) check_xml(in.playbook, diagnostics);
  }
  if (!inputs.io_failed && !diagnostics.has_errors() && options.to == Target::sexpr && options.writer.sexpr.libsetplay) {
    LibsetplayCheck libsetplay;  // one playbook is written: its ids are one set
    for (const Input& in : inputs.files) libsetplay.playbook(in.playbook);
    libsetplay.finish(diagnostics);
  }
  if (inputs.io_failed || diagnostics.has_errors()) {
    result.outcome = finish(inputs.io_failed ? Outcome::io_failed : Outcome::input_errors, diagnostics, files, sources,
                            consumer, result.summary);
    return result;
  }
  ir::Playbook book = merge(inputs.files);
  switch (options.to) {
    case Target::dot: result.output = write_dot(book, dot_options_for(book)); break;
    case Target::xml: result.output = write_xml(book); break;
    case Target::sexpr: result.output = write_sexpr(book, options.writer.sexpr); break;
    case Target::binary:
      if (auto bytes = write_binary(book, diagnostics, BinaryWriteOptions{options.strip})) {
        result.output = std::move(*bytes);
      } else {
        result.outcome = Outcome::input_errors;
      }
      break;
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
