// The binary decoder (docs/binary-format.md). It checks the header, the
// length and the CRC before it trusts anything, then reads the sections with
// every read bounds-checked against the innermost enclosing size (file,
// section, setplay, step). The first problem is reported at its byte offset
// and ends decoding: a damaged binary gives nothing.
//
// Besides the structure it checks what the text readers check of values
// (frontend/common/value_limits.hpp: ranges, non-negative times, finite
// numbers, non-empty lists, operands of `seq`, `and`, `or`), so that every
// playbook it accepts has a text that reads back to the same IR.
#include "trace.hpp"

#include <algorithm>
#include <functional>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <variant>

#include <fmt/format.h>

#include "../common/lexical.hpp"
#include "../common/value_limits.hpp"
#include "setplay/diagnostics/utf8.hpp"
#include "setplay/embedded/crc32.hpp"
#include "setplay/embedded/format.hpp"
#include "setplay/frontend/read_binary.hpp"
#include "setplay/ir/number_format.hpp"
#include "setplay/syntax/binary_tags.hpp"
#include "setplay/syntax/empty_forms.hpp"

namespace setplay::binary {

namespace {

struct Stop {};  // thrown after the one diagnostic is reported

// What the s-expression syntax can hold (docs/language.md section 1), so that a
// decoded playbook's canonical text reads back. Nothing else checks strings
// of the table: a damaged or hand-made file decoded to names like `sp,t` and
// comments with line breaks or invalid UTF-8 (found by fuzzing). Names and
// numbers follow frontend/common/lexical.hpp; free text must be valid UTF-8
// without NUL, as the lexer requires of comments.
bool is_text(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    std::size_t n = s[i] == '\0' ? 0 : decode_utf8(s, i).length;
    if (n == 0) return false;
    i += n;
  }
  return true;
}

// The body of a `;` comment: one line, not ending in CR (the lexer drops it).
bool is_comment_line(std::string_view s) {
  return is_text(s) && s.find('\n') == std::string_view::npos && (s.empty() || s.back() != '\r');
}

// The inside of `:comment (...)`: parentheses balance.
bool is_free_text(std::string_view s) { return !lexical::paren_imbalance(s) && is_text(s); }

std::int64_t unzigzag(std::uint64_t v) {
  return static_cast<std::int64_t>(v >> 1) ^ -static_cast<std::int64_t>(v & 1);
}

class Decoder {
 public:
  Decoder(std::string_view bytes, FileId file, DiagnosticEngine& diagnostics, std::vector<BinaryField>* trace)
      : data_(bytes), file_(file), diagnostics_(diagnostics), end_(bytes.size()), trace_(trace) {}

  ir::Playbook run() {
    ir::Playbook pb;
    pb.file = file_;
    try {
      payload(header(), pb);
    } catch (const Stop&) {
      ir::Playbook empty;
      empty.file = file_;
      return empty;
    }
    return pb;
  }

  // run(), each setplay handed to `each` as soon as it is decoded; returns
  // the trailing comments (none after a problem).
  ir::Comments run_each(const std::function<void(ir::Setplay&&)>& each) {
    each_ = &each;
    ir::Playbook pb = run();
    return std::move(pb.trailing_comments);
  }

 private:
  // ------------------------------------------------------------ errors
  // Where a node stands, for the semantic checks' diagnostics: like the
  // reader's own, they blame the node's first byte (`file:0x1f`).
  SourceRange span(std::size_t begin) const {
    return {static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(std::max(pos_, begin + 1))};
  }
  // The node `body` reads, with its span.
  template <typename Node>
  Node spanned(Node (Decoder::*body)()) {
    const std::size_t begin = pos_;
    Node n = (this->*body)();
    n.range = span(begin);
    return n;
  }
  Location at(std::size_t offset) const {
    auto o = static_cast<std::uint32_t>(offset);
    return Location{file_, {o, o + 1}, Precision::byte_offset};
  }
  [[noreturn]] void stop(Diagnostic d) {
    diagnostics_.report(std::move(d));
    throw Stop{};
  }
  // "invalid payload length: ...", whether `what` came with an article or not.
  [[noreturn]] void bad(std::size_t offset, std::string_view what, std::string why) {
    stop(diag::binary_bad_value(at(offset), label(what), why));
  }

  // ------------------------------------------------------------ trace
  // The field read from `begin` up to here (trace.hpp); trace_ also names
  // and extends fields.
  void field(std::size_t begin, std::string_view what, std::string value) {
    trace_.field(begin, pos_, what, std::move(value));
  }

  // ------------------------------------------------------------ bytes
  std::uint8_t raw_byte(std::string_view what) {
    if (pos_ >= end_) stop(diag::binary_truncated(at(pos_), what));
    return static_cast<std::uint8_t>(data_[pos_++]);
  }
  std::uint8_t byte(std::string_view what) {
    std::uint8_t b = raw_byte(what);
    field(pos_ - 1, what, fmt::format("0x{:02x}", b));
    return b;
  }
  std::uint64_t varint(std::string_view what) {
    const std::size_t start = pos_;
    std::uint64_t v = 0;
    for (unsigned shift = 0;; shift += 7) {
      std::uint8_t b = raw_byte(what);
      if (shift == 63 && b > 1) bad(start, what, "the varint does not fit in 64 bits");
      v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
      if ((b & 0x80) == 0) break;
    }
    field(start, what, std::to_string(v));
    return v;
  }
  // A count of elements that each take at least one byte: more than the
  // bytes left means the file is cut short (and saves a huge allocation).
  std::size_t count(std::string_view what) {
    const std::size_t start = pos_;
    std::uint64_t n = varint(what);
    if (n > end_ - pos_) stop(diag::binary_truncated(at(start), fmt::format("{} ({} announced)", what, n)));
    return static_cast<std::size_t>(n);
  }
  // An id: 0..limits::kMaxId, as the text readers allow.
  std::int64_t id(std::string_view what) {
    const std::size_t start = pos_;
    std::uint64_t v = varint(what);
    if (v > static_cast<std::uint64_t>(limits::kMaxId)) {
      bad(start, label(what), fmt::format("{} is not in 0..{}", v, limits::kMaxId));
    }
    return static_cast<std::int64_t>(v);
  }
  // The size of a list the text syntax cannot write empty.
  std::size_t nonempty_count(std::string_view what) {
    const std::size_t start = pos_;
    std::size_t n = count(what);
    if (n == 0) bad(start, label(what), "it is empty");
    return n;
  }
  const std::string& str(std::string_view what) {
    const std::size_t start = pos_;
    const std::string& s = string_at(varint(what), start);
    trace_.describe(trace_.last(), quoted(s));
    return s;
  }
  // A string read where the text syntax needs a name (see lexical::is_setplay_name).
  const std::string& name(std::string_view what, std::string_view noun) {
    const std::size_t start = pos_;
    return checked_name(str(what), start, noun);
  }
  const std::string& checked_name(const std::string& s, std::size_t offset, std::string_view noun) {
    if (!lexical::is_setplay_name(s)) bad(offset, noun, fmt::format("{} is not a name", quoted(s)));
    return s;
  }
  // A string that must pass `valid`; `why` says what it is not.
  template <typename Valid>
  const std::string& text(std::string_view what, std::string_view noun, Valid valid, std::string_view why) {
    const std::size_t start = pos_;
    const std::string& s = str(what);
    if (!valid(s)) bad(start, noun, fmt::format("{} is not {}", quoted(s), why));
    return s;
  }
  const std::string& string_at(std::uint64_t index, std::size_t offset) {
    if (index >= strings_.size()) {
      bad(offset, "string index", fmt::format("{} is not below the table's {} strings", index, strings_.size()));
    }
    return strings_[static_cast<std::size_t>(index)];
  }

  // Runs `body` over the next `size` bytes, which it must use up exactly.
  template <typename F>
  void sized(std::string_view what, F&& body) {
    const std::size_t start = pos_;
    std::uint64_t size = varint(fmt::format("{} size", label(what)));
    if (size > end_ - pos_) stop(diag::binary_truncated(at(start), what));
    const std::size_t outer = end_;
    end_ = pos_ + static_cast<std::size_t>(size);
    field(pos_, label(what), "");
    trace_.enter();
    body();
    trace_.leave();
    if (pos_ != end_) stop(diag::binary_trailing_bytes(at(pos_), end_ - pos_, what));
    end_ = outer;
  }

  struct Level {
    explicit Level(Decoder& d) : d_(d) {
      if (++d_.depth_ > spb::kMaxDepth) d_.stop(diag::binary_too_deep(d_.at(d_.pos_), spb::kMaxDepth));
    }
    ~Level() { --d_.depth_; }
    Level(const Level&) = delete;
    Level& operator=(const Level&) = delete;
    Decoder& d_;
  };

  // ------------------------------------------------------------ header
  // Returns where the payload ends; end_ is narrowed to it.
  std::size_t header() {
    if (data_.size() < 4 || std::memcmp(data_.data(), spb::kMagic, 4) != 0) stop(diag::binary_bad_magic(at(0)));
    pos_ = 4;
    field(0, "magic", "\"\\x89SPB\"");
    std::uint8_t major = byte("the major version");
    std::uint8_t minor = byte("the minor version");
    if (major != spb::kMajor) stop(diag::binary_version(at(4), major, minor, spb::kMajor));
    const std::size_t flags_at = pos_;
    std::uint64_t flags = varint("the flags");
    if (flags & spb::kFlagStripped) trace_.describe(trace_.last(), "stripped");
    if ((flags & ~spb::kKnownFlags) != 0) stop(diag::binary_unknown_flags(at(flags_at), flags & ~spb::kKnownFlags));
    stripped_ = (flags & spb::kFlagStripped) != 0;
    const std::size_t length_at = pos_;
    std::uint64_t length = varint("the payload length");
    if (length > data_.size() - pos_ || data_.size() - pos_ - length < 4) {
      stop(diag::binary_truncated(at(data_.size()), fmt::format("the payload ({} bytes announced at 0x{:x})", length,
                                                                length_at)));
    }
    const std::size_t payload_end = pos_ + static_cast<std::size_t>(length);
    if (data_.size() > payload_end + 4) {
      stop(diag::binary_trailing_bytes(at(payload_end + 4), data_.size() - payload_end - 4, "the file"));
    }
    std::uint32_t stored = 0;
    for (int i = 0; i < 4; ++i) stored |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(data_[payload_end + i])) << (8 * i);
    std::uint32_t actual = spb::crc32(reinterpret_cast<const std::uint8_t*>(data_.data()) + 4, payload_end - 4);
    if (stored != actual) stop(diag::binary_checksum(at(payload_end), stored, actual));
    crc_at_ = payload_end;
    crc_ = stored;
    end_ = payload_end;
    return payload_end;
  }

  void payload(std::size_t payload_end, ir::Playbook& pb) {
    int last = 0;
    while (pos_ < payload_end) {
      const std::size_t id_at = pos_;
      std::uint8_t id = byte("a section id");
      if (id <= last) bad(id_at, "section order", fmt::format("section {} after section {}", id, last));
      last = id;
      switch (id) {
        case spb::kSectionStrings: sized("the string table", [&] { string_table(); }); break;
        case spb::kSectionSetplays:
          if (!have_strings_) stop(diag::binary_missing_section(at(id_at), "string table"));
          sized("the setplay section", [&] { setplays(pb); });
          have_setplays_ = true;
          break;
        case spb::kSectionTrailingComments: sized("the trailing comments", [&] { comments(pb.trailing_comments); }); break;
        default: sized("an unknown section", [&] { pos_ = end_; });  // a newer minor version's addition
      }
    }
    if (!have_setplays_) stop(diag::binary_missing_section(at(payload_end), "setplay"));
    pos_ = crc_at_ + 4;
    field(crc_at_, "CRC-32", fmt::format("{:08x}", crc_));
  }

  void string_table() {
    std::size_t n = count("the string table");
    strings_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t start = pos_;
      std::uint64_t len = varint("a string length");
      if (len > end_ - pos_) stop(diag::binary_truncated(at(start), "a string"));
      strings_.emplace_back(data_.substr(pos_, static_cast<std::size_t>(len)));
      pos_ += static_cast<std::size_t>(len);
      field(start + (pos_ - start - len), fmt::format("string #{}", i), quoted(strings_.back()));
    }
    have_strings_ = true;
  }

  void comments(ir::Comments& out) {
    std::size_t n = count("a comment list");
    for (std::size_t i = 0; i < n; ++i) {
      out.push_back(text("a comment", "comment", is_comment_line, "one line of valid UTF-8"));
    }
  }

  // The optional comment prefix, then the node's own first byte (`byte`) or
  // varint (participants, parameters: `varint`), read by `head`.
  template <typename Head>
  auto after_comments(ir::Comments& out, std::string_view what, Head head) {
    std::size_t start = pos_;
    auto v = (this->*head)(what);
    if (v != spb::kCommented) return v;
    if (stripped_) bad(start, what, "a stripped file has no comments");
    comments(out);
    start = pos_;
    v = (this->*head)(what);
    if (v == spb::kCommented) bad(start, what, "two comment prefixes");
    return v;
  }

  // ------------------------------------------------------------ scalars
  ir::ParamType param_type(std::uint64_t t, std::size_t offset) {
    if (t > 3) bad(offset, "parameter type", fmt::format("{} is not 0-3", t));
    return static_cast<ir::ParamType>(t);
  }

  // A number whose first byte `b` was read at `start`; nothing for a parameter.
  std::optional<double> number_from(std::uint8_t b, std::size_t start) {
    if (b < spb::kNumSmallLimit) return (b - spb::kNumSmallBias) / 2.0;
    if (b < spb::kNumInteger) return static_cast<double>(big(b));
    switch (b) {
      case spb::kNumInteger: return static_cast<double>(unzigzag(varint("an integer")));
      case spb::kNumTenths: return decimal(unzigzag(varint("a mantissa")), -1, start);
      case spb::kNumDecimal: {
        std::int64_t m = unzigzag(varint("a mantissa"));
        return decimal(m, unzigzag(varint("an exponent")), start);
      }
      case spb::kNumIeee: {
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(raw_byte("a double")) << (8 * i);
        double d;
        std::memcpy(&d, &bits, sizeof d);
        if (!std::isfinite(d)) bad(start, "number", fmt::format("{} is not a Setplay number", d));
        return d == 0 ? 0.0 : d;  // no negative zero in the IR
      }
      default:
        if (b >= spb::kNumInvalid) stop(diag::binary_bad_tag(at(start), "number", b));
        return std::nullopt;
    }
  }
  std::int64_t big(std::uint8_t b) {
    return spb::kNumBigBase + ((b - spb::kNumBig) << 8 | raw_byte("a number"));
  }
  // m * 10^e, correctly rounded (from_chars), as the text reader would read it.
  double decimal(std::int64_t m, std::int64_t e, std::size_t start) {
    if (e < -400 || e > 400) bad(start, "number", fmt::format("the exponent {} is out of range", e));
    std::string text = fmt::format("{}e{}", m, e);
    double d = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), d);
    if (ec != std::errc{} || end != text.data() + text.size()) bad(start, "number", "it is out of the double range");
    return d;
  }
  // An inline declaration (`(decimal :name d)`) of another type than the
  // slot holds is a syntax error in the text (found by fuzzing).
  void check_written_type(const std::optional<ir::ParamType>& written, ir::ParamType slot, std::size_t start) {
    static constexpr std::string_view kTypes[] = {"integer", "decimal", "point", "region"};
    if (written && *written != slot) {
      bad(start, "parameter type", fmt::format("{} where a {} is expected", kTypes[static_cast<int>(*written)],
                                                kTypes[static_cast<int>(slot)]));
    }
  }
  ir::ParamRef param_after(std::uint8_t b, std::size_t start, ir::ParamType slot) {
    ir::ParamRef p;
    if (b != spb::kNumParam) p.written_type = param_type(b - spb::kNumParamTyped, start);
    check_written_type(p.written_type, slot, start);
    p.name = name("a parameter name", "parameter name");
    return p;
  }
  // A number's first byte and its value, described in the trace; no value
  // for a parameter, whose name follows.
  std::pair<std::uint8_t, std::optional<double>> number_or_param() {
    const std::size_t start = pos_;
    std::uint8_t b = byte("a number");
    const std::size_t f = trace_.last();
    auto d = number_from(b, start);
    trace_.extend(f, pos_);
    if (d) trace_.describe(f, ir::format_number(*d));
    return {b, d};
  }
  double number() {
    const std::size_t start = pos_;
    const std::optional<double> d = number_or_param().second;
    if (!d) bad(start, "number", "a parameter is not allowed here");
    return *d;
  }
  // `:waitTime`, `:abortTime`: not negative.
  ir::Number time(std::string_view what) {
    const std::size_t start = pos_;
    double d = number();
    if (d < 0) bad(start, what, fmt::format("{} is negative", ir::format_number(d)));
    return ir::Number{d, {}};
  }

  ir::DecimalValue decimal_value() {
    const std::size_t start = pos_;
    auto [b, d] = number_or_param();
    if (!d) return ir::DecimalValue{param_after(b, start, ir::ParamType::decimal), {}};
    return ir::DecimalValue{ir::Number{*d, {}}, {}};
  }
  // `ppos :min`/`:max`: a count of players or an integer parameter.
  ir::IntegerValue player_count(std::string_view what) {
    const std::size_t start = pos_;
    std::uint8_t b = byte("an integer");
    std::int64_t v = 0;
    if (b < spb::kNumSmallLimit) {
      if ((b - spb::kNumSmallBias) % 2 != 0) bad(start, "integer", "a half is not an integer");
      v = (b - spb::kNumSmallBias) / 2;
    } else if (b < spb::kNumInteger) {
      v = big(b);
    } else if (b == spb::kNumInteger) {
      v = unzigzag(varint("an integer"));
    } else if (b >= spb::kNumParam && b < spb::kNumInvalid) {
      return ir::IntegerValue{param_after(b, start, ir::ParamType::integer), {}};
    } else {
      bad(start, "integer", fmt::format("0x{:02x} is not an integer encoding", b));
    }
    if (v < 0 || v > limits::kMaxPlayerCount) bad(start, what, fmt::format("{} is not in 0..{}", v, limits::kMaxPlayerCount));
    return ir::IntegerValue{ir::Integer{v, {}}, {}};
  }

  // ------------------------------------------------------------ players
  ir::PlayerRef player_from(std::uint64_t v, std::size_t start, bool declaring) {
    if ((v & 1) == 0) {
      const std::string& role = checked_name(string_at(v >> 1, start), start, "role name");
      trace_.describe(trace_.last(), fmt::format("role {}", quoted(role)));
      return ir::PlayerRef{ir::RoleRef{role, !declaring, span(start)}, span(start)};
    }
    std::uint64_t w = v >> 1;
    if ((w & 3) == 3) bad(start, "player", "team 3 does not exist");
    auto team = static_cast<ir::Team>(w & 3);
    if ((w >> 2) > static_cast<std::uint64_t>(limits::kMaxJersey)) {
      bad(start, "player", fmt::format("number {} is not in 0..{}", w >> 2, limits::kMaxJersey));
    }
    trace_.describe(trace_.last(), fmt::format("player {} {}", ir::name(team), w >> 2));
    return ir::PlayerRef{ir::FixedPlayer{team, static_cast<std::int64_t>(w >> 2), false, span(start)}, span(start)};
  }
  ir::PlayerRef player(bool declaring = false) {
    const std::size_t start = pos_;
    return player_from(varint("a player"), start, declaring);
  }
  ir::PlayerList players(bool declaring = false) {
    ir::PlayerList l;
    const std::size_t start = pos_;
    std::uint64_t v = varint("a player list");
    if ((v & 1) != 0) {
      l.items.push_back(player_from(v >> 1, start, declaring));
      return l;
    }
    if ((v >> 1) == 0) bad(start, "player list", "it is empty");
    if ((v >> 1) > end_ - pos_) stop(diag::binary_truncated(at(start), "a player list"));
    for (std::uint64_t i = 0; i < v >> 1; ++i) l.items.push_back(player(declaring));
    return l;
  }

  // ------------------------------------------------------------ geometry
  ir::ParamRef named_param(std::optional<ir::ParamType> type) {
    ir::ParamRef p;
    p.written_type = type;
    p.name = name("a parameter name", "parameter name");
    return p;
  }

  ir::Point point() {
    Level level(*this);
    const std::size_t start = pos_;
    ir::Point p = point_body(byte("a point tag"), start);
    p.range = span(start);
    return p;
  }
  ir::Point point_body(std::uint8_t t, std::size_t start) {
    ir::Point p;
    const std::size_t tag_field = trace_.last();
    switch (t) {
      case spb::kPtFixed: {
        ir::DecimalValue x = decimal_value();
        p.value = ir::PtFixed{std::move(x), decimal_value()};
        break;
      }
      case spb::kPtBall: p.value = ir::PtBall{}; break;
      case spb::kPtPlayer: p.value = ir::PtPlayer{player()}; break;
      case spb::kPtRel: {
        ir::DecimalValue x = decimal_value();
        ir::DecimalValue y = decimal_value();
        p.value = ir::PtRel{std::move(x), std::move(y), point()};
        break;
      }
      case spb::kPtSum: {
        ir::Point lhs = point();
        p.value = ir::PtSum{std::move(lhs), point()};
        break;
      }
      case spb::kPtParam: p.value = named_param(std::nullopt); break;
      default:
        if (t >= spb::kPtParamTyped && t < spb::kPtParamTyped + 4) {
          check_written_type(static_cast<ir::ParamType>(t - spb::kPtParamTyped), ir::ParamType::point, start);
          p.value = named_param(static_cast<ir::ParamType>(t - spb::kPtParamTyped));
          break;
        }
        stop(diag::binary_bad_tag(at(start), "point", t));
    }
    trace_.describe(tag_field, point_name(p.value.index()));
    return p;
  }

  // `triang`, `rec`: their fixed number of points.
  template <typename Shape>
  Shape corners() {
    Shape shape;
    for (auto& p : shape.points) p = point();
    return shape;
  }

  ir::Region region() { return spanned(&Decoder::region_body); }
  ir::Region region_body() {
    Level level(*this);
    const std::size_t start = pos_;
    std::uint8_t t = byte("a region tag");
    const std::size_t tag_field = trace_.last();
    ir::Region r;
    // A bare parameter name where a region stands reads as a region
    // parameter; the writer never puts an untyped point parameter here, and
    // its text would not read back as one (found by fuzzing).
    if (t == spb::kPtParam) bad(start, "region", "an untyped parameter here is a region parameter");
    if (t >= spb::kPtFixed && t < spb::kPtParamTyped + 4) {
      r.value = point_body(t, start);
      return r;
    }
    switch (t) {
      case spb::kRegNamed: r.value = ir::RegNamed{name("a region name", "region name"), {}}; break;
      case spb::kRegTriang: r.value = corners<ir::Triang>(); break;
      case spb::kRegRec: r.value = corners<ir::Rec>(); break;
      case spb::kRegParam: r.value = named_param(std::nullopt); break;
      default:
        if (t >= spb::kRegParamTyped && t < spb::kRegParamTyped + 4) {
          check_written_type(static_cast<ir::ParamType>(t - spb::kRegParamTyped), ir::ParamType::region, start);
          r.value = named_param(static_cast<ir::ParamType>(t - spb::kRegParamTyped));
        } else if ((t & ~7u) == spb::kRegArc) {
          ir::Arc a;
          a.center = point();
          if ((t & 1) != 0) a.radius_small = decimal_value();
          a.radius_large = decimal_value();
          if ((t & 2) != 0) a.angle_begin = decimal_value();
          if ((t & 4) != 0) a.angle_span = decimal_value();
          r.value = std::move(a);
        } else {
          stop(diag::binary_bad_tag(at(start), "region", t));
        }
    }
    trace_.describe(tag_field, region_name(r.value.index()));
    return r;
  }

  // ------------------------------------------------------------ actions
  // The row a node's tag belongs to (forms.def's binary tags) and the variant
  // within it; a form without arguments is its tag alone.
  std::pair<syntax::FormId, unsigned> row_of(syntax::Kind kind, std::uint8_t t, std::size_t tag_at, std::string_view noun) {
    const std::optional<syntax::FormId> row = syntax::form_of_tag(kind, t);
    if (!row) stop(diag::binary_bad_tag(at(tag_at), noun, t));
    return {*row, t - syntax::binary_tag(*row)};
  }
  // Names the node in its tag's trace field once it is read, however its
  // reader returns.
  template <typename Node>
  struct NamedOnReturn {
    Decoder& d;
    std::size_t field;
    const Node& node;
    std::string_view (*name)(std::size_t);
    ~NamedOnReturn() { d.trace_.describe(field, name(node.value.index())); }
  };

  ir::Action action() { return spanned(&Decoder::action_body); }
  ir::Action action_body() {
    Level level(*this);
    ir::Action a;
    std::uint8_t t = after_comments(a.comments, "an action tag", &Decoder::byte);
    const std::size_t tag_at = pos_ - 1;
    NamedOnReturn named{*this, trace_.last(), a, &action_name};
    using F = syntax::FormId;
    const auto [row, sub] = row_of(syntax::Kind::action, t, tag_at, "action");
    if (syntax::emplace_empty(a.value, syntax::place_in_kind(row))) return a;
    switch (row) {
      case F::pos: a.value = ir::ActPos{region()}; break;
      case F::bto: {
        ir::ActBto bto;
        unsigned type = sub % 4;
        if (type != 0) bto.type = static_cast<ir::KickType>(type - 1);
        if (sub < 4) {
          bto.target = region();
        } else {
          bto.target = players();
        }
        a.value = std::move(bto);
        break;
      }
      case F::mark: a.value = ir::ActMark{players()}; break;
      case F::markl:
        if (sub == 0) {
          a.value = ir::ActMarkLine{players()};
        } else {
          a.value = ir::ActMarkLine{region()};
        }
        break;
      case F::oline: a.value = ir::ActOline{region()}; break;
      case F::clear: a.value = ir::ActClear{region()}; break;
      case F::dribble: a.value = ir::ActDribble{region()}; break;
      case F::tackle: a.value = ir::ActTackle{players()}; break;
      case F::attention_to:
        switch (sub) {
          case 0: a.value = ir::ActAttentionTo{region()}; break;
          case 1: a.value = ir::ActAttentionTo{ir::Object{ir::ObjBall{}, {}}}; break;
          case 2: a.value = ir::ActAttentionTo{ir::Object{ir::ObjOppGoal{}, {}}}; break;
          case 3: a.value = ir::ActAttentionTo{ir::Object{ir::ObjOwnGoal{}, {}}}; break;
          default: a.value = ir::ActAttentionTo{ir::Object{player(), {}}}; break;
        }
        break;
      case F::move_to_offside_line: a.value = ir::ActMoveToOffsideLine{decimal_value()}; break;
      case F::seq: {
        ir::ActSeq seq;
        std::size_t n = nonempty_count("a `seq` action");
        for (std::size_t i = 0; i < n; ++i) seq.actions.push_back(action());
        a.value = std::move(seq);
        break;
      }
      default: stop(diag::binary_bad_tag(at(tag_at), "action", t));
    }
    return a;
  }

  // ------------------------------------------------------------ conditions
  ir::Condition condition() { return spanned(&Decoder::condition_body); }
  ir::Condition condition_body() {
    Level level(*this);
    ir::Condition c;
    std::uint8_t t = after_comments(c.comments, "a condition tag", &Decoder::byte);
    const std::size_t tag_at = pos_ - 1;
    NamedOnReturn named{*this, trace_.last(), c, &condition_name};
    using F = syntax::FormId;
    const auto [row, sub] = row_of(syntax::Kind::condition, t, tag_at, "condition");
    if (syntax::emplace_empty(c.value, syntax::place_in_kind(row))) return c;
    auto comparison = [&] {
      ir::Comparison cmp;
      cmp.op = static_cast<ir::CompareOp>(sub);
      const std::size_t value_at = pos_;
      cmp.value.value = unzigzag(varint("a comparison value"));
      const std::string_view subject = syntax::form(row).head;
      const std::int64_t min = limits::comparison_minimum(subject);
      if (cmp.value.value < min || cmp.value.value > limits::kMaxCount) {
        bad(value_at, fmt::format("`{}` value", subject),
            fmt::format("{} is not in {}..{}", cmp.value.value, min, limits::kMaxCount));
      }
      return cmp;
    };
    auto operands = [&] {
      std::vector<ir::Condition> cs;
      std::size_t n = nonempty_count("an `and`/`or` condition");
      for (std::size_t i = 0; i < n; ++i) cs.push_back(condition());
      return cs;
    };
    switch (row) {
      case F::playm: c.value = ir::CondPlayMode{static_cast<ir::PlayMode>(sub), {}}; break;
      case F::time: c.value = ir::CondTime{comparison()}; break;
      case F::our_goals: c.value = ir::CondOurGoals{comparison()}; break;
      case F::opp_goals: c.value = ir::CondOppGoals{comparison()}; break;
      case F::goal_diff: c.value = ir::CondGoalDiff{comparison()}; break;
      case F::ppos: {
        ir::CondPlayerPos ppos;
        ppos.players = players();
        if ((sub & 1) != 0) ppos.min = player_count("`ppos :min`");
        if ((sub & 2) != 0) ppos.max = player_count("`ppos :max`");
        ppos.region = region();
        c.value = std::move(ppos);
        break;
      }
      case F::cond_and: c.value = ir::CondAnd{operands()}; break;
      case F::cond_or: c.value = ir::CondOr{operands()}; break;
      case F::cond_not: c.value = ir::CondNot{condition()}; break;
      case F::bpos: c.value = ir::CondBallPos{region()}; break;
      case F::bowner: c.value = ir::CondBallOwner{players()}; break;
      case F::can_shoot: c.value = ir::CondCanShoot{players()}; break;
      case F::near_offside_line: c.value = ir::CondNearOffsideLine{players()}; break;
      case F::can_pass_pl: {
        ir::PlayerList from = players();
        c.value = ir::CondCanPassPlayer{std::move(from), players()};
        break;
      }
      case F::can_pass_reg: {
        ir::PlayerList from = players();
        c.value = ir::CondCanPassRegion{std::move(from), region()};
        break;
      }
      default: stop(diag::binary_bad_tag(at(tag_at), "condition", t));
    }
    return c;
  }

  // ------------------------------------------------------------ steps
  ir::Directive directive() {
    ir::Directive d;
    const std::size_t start = pos_;
    std::uint64_t v = after_comments(d.comments, "a directive head", &Decoder::varint) - 1;
    d.negated = (v & spb::kDirDont) != 0;
    trace_.describe(trace_.last(), fmt::format("{}, {} action(s)", d.negated ? "dont" : "do", v >> 1));
    if ((v >> 1) == 0) bad(start, "directive", "its action list is empty");
    if ((v >> 1) > end_ - pos_) stop(diag::binary_truncated(at(start), "a directive's actions"));
    d.players = players();
    for (std::uint64_t i = 0; i < v >> 1; ++i) d.actions.items.push_back(action());
    d.range = span(start);
    return d;
  }

  ir::Transition transition() {
    ir::Transition tr;
    const std::size_t start = pos_;
    std::uint64_t t = after_comments(tr.comments, "a transition head", &Decoder::varint);
    const auto kind = static_cast<unsigned>(t & 3u);
    const std::optional<syntax::FormId> row = syntax::form_of_tag(syntax::Kind::transition, kind);
    if (!row) bad(start, "transition head", fmt::format("kind 0 in 0x{:x}", t));
    const std::uint64_t dirs = t >> spb::kTransDirectivesShift;
    trace_.describe(trace_.last(), fmt::format("{}{}{}", syntax::form(*row).head,
                                               (t & spb::kTransHasCondition) != 0 ? ", condition" : "",
                                               dirs != 0 ? fmt::format(", {} directive(s)", dirs - 1) : ""));
    if (dirs > end_ - pos_ + 1) stop(diag::binary_truncated(at(start), "a transition's directives"));
    ir::Integer next;
    const std::size_t next_at = pos_;
    if (*row == syntax::FormId::next_step) next.value = id("a `nextStep` id");
    next.range = span(next_at);
    std::optional<ir::Condition> c;
    std::optional<ir::DirectiveList> ds;
    if ((t & spb::kTransHasCondition) != 0) c = condition();
    if (dirs != 0) {
      ds.emplace();
      for (std::uint64_t i = 0; i + 1 < dirs; ++i) ds->items.push_back(directive());
    }
    switch (*row) {
      case syntax::FormId::next_step: tr.value = ir::NextStep{next, std::move(c), std::move(ds)}; break;
      case syntax::FormId::finish: tr.value = ir::Finish{std::move(c), std::move(ds)}; break;
      default: tr.value = ir::Abort{std::move(c), std::move(ds)}; break;
    }
    tr.range = span(start);
    return tr;
  }

  ir::Step step() {
    ir::Step s;
    const std::size_t begin = pos_;
    std::uint8_t flags = byte("the step flags");
    if ((flags & ~15u) != 0) bad(pos_ - 1, "step flags", fmt::format("0x{:02x}", flags));
    if ((flags & spb::kStepComments) != 0) {
      if (stripped_) bad(pos_ - 1, "step flags", "a stripped file has no comments");
      comments(s.comments);
    }
    const std::size_t id_at = pos_;
    s.id.value = id("a step id");
    s.id.range = span(id_at);
    if ((flags & spb::kStepWait) != 0) s.wait_time = time("`:waitTime`");
    if ((flags & spb::kStepAbort) != 0) s.abort_time = time("`:abortTime`");
    std::size_t n = nonempty_count("a participant list");
    for (std::size_t i = 0; i < n; ++i) {
      ir::Participation p;
      const std::size_t start = pos_;
      std::uint64_t v = after_comments(p.comments, "a participant", &Decoder::varint) - 1;
      p.player = player_from(v >> 1, start, false);
      if ((v & 1) != 0) p.at = region();
      p.range = span(start);
      s.participants.push_back(std::move(p));
    }
    if ((flags & spb::kStepCondition) != 0) s.condition = condition();
    s.lead_player = player();
    n = count("a transition list");
    for (std::size_t i = 0; i < n; ++i) s.transitions.push_back(transition());
    s.range = span(begin);
    return s;
  }

  ir::Setplay setplay(std::size_t index) {
    ir::Setplay sp;
    const std::size_t flags_at = pos_;
    std::uint64_t flags = varint("the setplay flags");
    if (flags >= 128 || ((flags & spb::kSpInvertibleTrue) != 0 && (flags & spb::kSpInvertible) == 0)) {
      bad(flags_at, "setplay flags", fmt::format("0x{:x}", flags));
    }
    if (stripped_ && (flags & (spb::kSpComments | spb::kSpFreeText)) != 0) {
      bad(flags_at, "setplay flags", "a stripped file has no comments or free text");
    }
    if ((flags & spb::kSpComments) != 0) comments(sp.comments);
    const std::size_t name_at = pos_;
    sp.name = stripped_ ? fmt::format("setplay{}", index) : name("a setplay name", "setplay name");
    sp.name_range = span(stripped_ ? flags_at : name_at);
    sp.name_invented = stripped_;
    const std::size_t id_at = pos_;
    if ((flags & spb::kSpId) != 0) sp.id = ir::Integer{id("a setplay id"), span(id_at)};
    if ((flags & spb::kSpInvertible) != 0) sp.invertible = (flags & spb::kSpInvertibleTrue) != 0;
    if ((flags & spb::kSpVersion) != 0) {
      sp.version = text("a version", "version", lexical::is_version_token, "a token without blanks or parentheses");
    }
    if ((flags & spb::kSpFreeText) != 0) {
      sp.comment = ir::FreeText{
          text("a `:comment` text", "`:comment` text", is_free_text, "valid UTF-8 with balanced parentheses"), {}};
    }
    std::size_t n = count("a parameter list");
    for (std::size_t i = 0; i < n; ++i) {
      ir::Parameter p;
      const std::size_t start = pos_;
      std::uint64_t v = after_comments(p.comments, "a parameter", &Decoder::varint) - 1;
      p.type = param_type(v & 3, start);
      p.name = checked_name(string_at(v >> 2, start), start, "parameter name");
      p.range = p.name_range = span(start);
      sp.parameters.push_back(std::move(p));
    }
    sp.players = players(true);
    if ((flags & spb::kSpAbortCond) != 0) sp.abort_condition = condition();
    n = nonempty_count("a step list");
    for (std::size_t i = 0; i < n; ++i) sized("a step", [&] { sp.steps.push_back(step()); });
    sp.range = span(flags_at);
    return sp;
  }

  void setplays(ir::Playbook& pb) {
    std::size_t n = count("the setplay list");
    for (std::size_t i = 0; i < n; ++i) {
      sized("a setplay", [&] {
        if (each_ != nullptr) {
          (*each_)(setplay(i));
        } else {
          pb.setplays.push_back(setplay(i));
        }
      });
    }
  }

  std::string_view data_;
  FileId file_;
  DiagnosticEngine& diagnostics_;
  std::size_t pos_ = 0;
  std::size_t end_;
  unsigned depth_ = 0;
  bool stripped_ = false;
  bool have_strings_ = false;
  bool have_setplays_ = false;
  std::vector<std::string> strings_;
  Trace trace_;
  const std::function<void(ir::Setplay&&)>* each_ = nullptr;  // run_each's handler
  std::size_t crc_at_ = 0;
  std::uint32_t crc_ = 0;
};

}  // namespace

}  // namespace setplay::binary

namespace setplay {

bool is_binary_playbook(std::string_view bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), spb::kMagic, 4) == 0;
}

ir::Playbook read_binary(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics) {
  return binary::Decoder(sources.file(file).text(), file, diagnostics, nullptr).run();
}

ir::Comments read_binary_each(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                              const std::function<void(ir::Setplay&&)>& handle) {
  return binary::Decoder(sources.file(file).text(), file, diagnostics, nullptr).run_each(handle);
}

std::vector<BinaryField> annotate_binary(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics) {
  std::vector<BinaryField> fields;
  binary::Decoder(sources.file(file).text(), file, diagnostics, &fields).run();
  return fields;
}

}  // namespace setplay
