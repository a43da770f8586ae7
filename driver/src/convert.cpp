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

// What convert_text and convert_binary do to the setplays of every input, as
// merge() does to a playbook: the comments after one file's last setplay
// stand before the next file's first, and a stripped binary's invented
// names (`setplay0`) are numbered again avoiding every real name. From the
// first invented name on the setplays are held, since the real names still
// to come decide theirs.
class Merging {
 public:
  // Called at the start of each file.
  void file() {
    ++files_;
    first_ = true;
  }
  // Each setplay as it is read, before anything looks at it.
  void arrived(ir::Setplay& sp) {
    if (first_ && !carried_.empty()) sp.comments.insert(sp.comments.begin(), carried_.begin(), carried_.end());
    if (first_) carried_.clear();
    first_ = false;
  }
  // True when `sp` is to be held: then it is taken (moved from).
  bool hold(ir::Setplay& sp) {
    if (!sp.name_invented) real_names_.push_back(sp.name);
    if (!sp.name_invented && held_.empty()) return false;
    held_.push_back(std::move(sp));
    return true;
  }
  void file_ended(const ir::Comments& trailing) { carried_.insert(carried_.end(), trailing.begin(), trailing.end()); }
  // The held setplays with their final names, once every input is read.
  std::vector<ir::Setplay>& held() {
    if (files_ > 1 && !numbered_) {
      const std::set<std::string> taken(real_names_.begin(), real_names_.end());
      std::size_t next = 0;
      for (ir::Setplay& sp : held_) {
        if (!sp.name_invented) continue;
        do {
          sp.name = fmt::format("setplay{}", next++);
        } while (taken.count(sp.name) != 0);
      }
      numbered_ = true;
    }
    return held_;
  }
  const ir::Comments& trailing() const { return carried_; }
  std::size_t files() const { return files_; }

 private:
  std::size_t files_ = 0;
  bool first_ = true;
  bool numbered_ = false;
  ir::Comments carried_;
  std::vector<std::string> real_names_;
  std::vector<ir::Setplay> held_;
};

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

// How convert reads one input: in the syntax given or detected, with the
// spelling notes the libsetplay dialect needs.
ReadOptions read_options_of(const ConvertOptions& options, const SourceManager& sources, FileId file) {
  ReadOptions read;
  read.format = options.from.value_or(detect_format(sources.file(file).text()));
  read.libsetplay_spelling = options.writer.sexpr.libsetplay;
  return read;
}

// A run whose `-o` is its input `input`: nothing is written.
ConvertResult writes_an_input(std::string input) {
  ConvertResult result;
  result.outcome = Outcome::output_is_input;
  result.output_is_input = std::move(input);
  return result;
}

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
  Merging merging;
  std::optional<std::string> output_is_input;
  const bool loaded = each_loaded_file(paths, sources, diagnostics, [&](const std::string&, FileId file) {
    merging.file();
    const ir::Comments trailing = read_source_each(sources, file, diagnostics, [&](ir::Setplay&& sp) {
      // XML's limits are checked per input, where the positions still fit;
      // both checks see each input's setplays as read, before merging.
      if (options.to == Target::xml) check_xml(sp, file, xml_findings);
      if (libsetplay_check) libsetplay.setplay(sp, file);
      merging.arrived(sp);
      if (diagnostics.has_errors() || xml_findings.has_errors()) writing = false;
      if (writing && !merging.hold(sp)) emit(std::move(sp));
    }, read_options_of(options, sources, file));
    merging.file_ended(trailing);
  }, options.output_file, &output_is_input);
  if (output_is_input) return writes_an_input(std::move(*output_is_input));
  if (loaded && !diagnostics.has_errors()) {
    diagnostics.merge(xml_findings.take());
    if (libsetplay_check) libsetplay.finish(diagnostics);  // one playbook is written: its ids are one set
  }
  if (!loaded || diagnostics.has_errors()) {
    result.outcome = finish(!loaded ? Outcome::io_failed : Outcome::input_errors, diagnostics, merging.files(), sources,
                            consumer, result.summary);
    return result;
  }
  for (ir::Setplay& sp : merging.held()) emit(std::move(sp));
  sink(writer.finish(merging.trailing()));
  result.output = std::move(collected);
  finish(result.outcome, diagnostics, merging.files(), sources, consumer, result.summary);
  return result;
}

// convert to binary in two passes over the text, since the string table
// comes first: the first reads every input (its diagnostics are the run's)
// and counts each setplay's strings, the second reads them again (what the
// reader says is heard once) and encodes each setplay. The same bytes and
// diagnostics as encoding the merged playbook; only the bytes are held.
ConvertResult convert_binary(const std::vector<std::string>& paths, const ConvertOptions& options,
                             SourceManager& sources, DiagnosticConsumer& consumer) {
  ConvertResult result;
  DiagnosticEngine diagnostics(options.max_errors);
  BinaryStreamWriter writer(diagnostics, BinaryWriteOptions{options.strip});
  Merging merging;
  std::vector<std::pair<FileId, ReadOptions>> read;  // each input as the first pass read it
  std::size_t streamed = 0;  // the setplays before the first held one
  std::optional<std::string> output_is_input;
  const bool loaded = each_loaded_file(paths, sources, diagnostics, [&](const std::string&, FileId file) {
    merging.file();
    const ReadOptions read_options = read_options_of(options, sources, file);
    read.emplace_back(file, read_options);
    const ir::Comments trailing = read_source_each(sources, file, diagnostics, [&](ir::Setplay&& sp) {
      merging.arrived(sp);
      if (diagnostics.has_errors()) return;  // nothing will be written
      if (merging.hold(sp)) return;
      writer.count(sp);
      ++streamed;
    }, read_options);
    merging.file_ended(trailing);
  }, options.output_file, &output_is_input);
  if (output_is_input) return writes_an_input(std::move(*output_is_input));
  const std::size_t files = merging.files();
  if (!loaded || diagnostics.has_errors()) {
    result.outcome = finish(!loaded ? Outcome::io_failed : Outcome::input_errors, diagnostics, files, sources, consumer,
                            result.summary);
    return result;
  }
  std::vector<ir::Setplay>& held = merging.held();
  for (const ir::Setplay& sp : held) writer.count(sp);
  writer.count_trailing(merging.trailing());

  Merging again;  // the same comments moved, so the same setplays
  std::size_t index = 0;
  for (const auto& [file, read_options] : read) {
    again.file();
    DiagnosticEngine heard_before;
    const ir::Comments trailing = read_source_each(sources, file, heard_before, [&](ir::Setplay&& sp) {
      again.arrived(sp);
      if (index++ < streamed) writer.write(sp);
    }, read_options);
    again.file_ended(trailing);
  }
  for (const ir::Setplay& sp : held) writer.write(sp);
  if (auto bytes = writer.finish(merging.trailing())) {
    result.output = std::move(*bytes);
  } else {
    result.outcome = Outcome::input_errors;
  }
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
  return convert_binary(paths, options, sources, consumer);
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
