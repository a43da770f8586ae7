// The embedded reader's nesting limit, on files built byte by byte (the
// encoder refuses to write past the limit): kMaxDepth - 1 nested nodes under
// a top-level condition read clean, one more is `too_deep` at the offset of
// the node that crosses it, and lists and arcs inside deep nesting resume
// their parent correctly (the skipper keeps an explicit stack of open nodes).
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "setplay/embedded/crc32.hpp"
#include "setplay/embedded/format.hpp"
#include "setplay/embedded/reader.hpp"

using namespace setplay;

namespace {

void varint(std::string& out, std::uint64_t v) {
  do {
    std::uint8_t b = v & 0x7F;
    v >>= 7;
    out.push_back(static_cast<char>(v != 0 ? b | 0x80 : b));
  } while (v != 0);
}

std::string block(const std::string& body) {
  std::string out;
  varint(out, body.size());
  return out + body;
}

// A whole file: one string ("x"), one setplay named by it with no players,
// `condition` as its abortCond and no step.
std::string file_with_abort_condition(const std::string& condition) {
  std::string setplay;
  varint(setplay, spb::kSpAbortCond);
  setplay += std::string("\x00\x00\x00", 3);  // name index 0, no parameter, an empty player list
  setplay += condition;
  setplay.push_back(0);  // no step
  std::string payload = "\x01" + block(std::string("\x01\x01x", 3));
  payload += "\x02" + block("\x01" + block(setplay));
  std::string file(reinterpret_cast<const char*>(spb::kMagic), 4);
  file.push_back(static_cast<char>(spb::kMajor));
  file.push_back(static_cast<char>(spb::kMinor));
  varint(file, 0);  // flags
  varint(file, payload.size());
  file += payload;
  const std::uint32_t crc = spb::crc32(reinterpret_cast<const std::uint8_t*>(file.data()) + 4, file.size() - 4);
  for (int i = 0; i < 4; ++i) file.push_back(static_cast<char>(crc >> (8 * i)));
  return file;
}

embedded::Status open(const std::string& file) {
  embedded::Playbook pb;
  pb.open(reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
  return pb.error();
}

std::string nots(unsigned n) { return std::string(n, static_cast<char>(spb::kCondNot)); }
const char kTrue = static_cast<char>(spb::kCondTrue);

}  // namespace

TEST_CASE("embedded reader: kMaxDepth - 1 nested conditions read, one more is too deep", "[binary][embedded]") {
  const std::string fine = file_with_abort_condition(nots(spb::kMaxDepth - 1) + kTrue);
  CHECK(open(fine).error == embedded::Error::none);

  const std::string deep = file_with_abort_condition(nots(spb::kMaxDepth) + kTrue);
  const embedded::Status s = open(deep);
  CHECK(s.error == embedded::Error::too_deep);
  // The offset is that of the `true` at depth kMaxDepth: after the nots.
  const std::size_t at = deep.find(nots(spb::kMaxDepth) + kTrue) + spb::kMaxDepth;
  CHECK(s.offset == at);
}

TEST_CASE("embedded reader: a list deep inside resumes its parent", "[binary][embedded]") {
  // (and (not … (and (true) (false)) …) (true)): after the inner list the
  // outer `and` still has its second child to read.
  std::string inner = std::string(1, static_cast<char>(spb::kCondAnd)) + '\x02' + kTrue +
                      static_cast<char>(spb::kCondFalse);
  std::string cond = std::string(1, static_cast<char>(spb::kCondAnd)) + '\x02' + nots(40) + inner + kTrue;
  CHECK(open(file_with_abort_condition(cond)).error == embedded::Error::none);
  // Drop the outer list's second child: the setplay's step count is read
  // from the wrong byte, so the reader must fail, not accept it.
  std::string short_cond = std::string(1, static_cast<char>(spb::kCondAnd)) + '\x03' + nots(40) + inner + kTrue;
  CHECK(open(file_with_abort_condition(short_cond)).error != embedded::Error::none);
}

TEST_CASE("embedded reader: an arc's numbers follow its nested center", "[binary][embedded]") {
  // (bpos (arc (rel 0 0 (pt 0 0)) 0 0 0 0)) under 30 nots: every optional number present.
  const char zero = static_cast<char>(spb::kNumSmallBias);  // the one-byte number 0
  std::string center = std::string(1, static_cast<char>(spb::kPtRel)) + zero + zero +
                       static_cast<char>(spb::kPtFixed) + zero + zero;
  std::string arc = std::string(1, static_cast<char>(spb::kRegArc | 7)) + center + std::string(4, zero);
  std::string cond = nots(30) + static_cast<char>(spb::kCondBallPos) + arc;
  CHECK(open(file_with_abort_condition(cond)).error == embedded::Error::none);
  // With a number missing, the step count is the arc's last number: refused.
  std::string cut = nots(30) + static_cast<char>(spb::kCondBallPos) + std::string(1, static_cast<char>(spb::kRegArc | 7)) +
                    center + std::string(3, zero);
  CHECK(open(file_with_abort_condition(cut)).error != embedded::Error::none);
}
