#include "library_load.hpp"

#include <algorithm>
#include <exception>
#include <set>
#include <sstream>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

#include "lib.h"  // the oracle's library header, from ../shared

namespace setplay::compat {

namespace {

// The library leaks what it parses (the manager keeps it for the run): its
// allocations are not this program's leaks.
struct LeaksIgnored {
#if defined(__SANITIZE_ADDRESS__)
  LeaksIgnored() { __lsan_disable(); }
  ~LeaksIgnored() { __lsan_enable(); }
#endif
};

std::string joined_lines(const std::string& text) {
  std::string joined;
  joined.reserve(text.size());
  for (char c : text) {
    if (c == '\n') continue;
    joined.push_back(c == '\t' ? ' ' : c);
  }
  return joined;
}

}  // namespace

LibraryResult library_load(const std::string& text) {
  namespace lib = fcportugal::setplay;
  LeaksIgnored ignored;
  LibraryResult r;
  std::string joined = joined_lines(text);
  std::set<int> ids;
  try {
    std::string rest;
    lib::Setplay* sp = lib::Setplay::parse(joined, rest, true, true, 5);
    while (sp != nullptr) {
      if (!ids.insert(sp->id()).second) {
        r.failure = "DUP";
        return r;
      }
      if (sp->invertible && sp->id() == 0) {
        r.failure = "ERR invertible id 0";
        return r;
      }
      std::ostringstream w;
      sp->write(w);
      r.writes.push_back(w.str());
      sp = lib::Setplay::parse(rest, rest, true, true, 5);
    }
    if (!rest.empty()) {
      r.failure = "REMAINDER";
      return r;
    }
  } catch (lib::SetplayException& e) {
    // The message quotes the input after `:->`: the class is what comes before.
    const std::string what = e.what();
    r.failure = "ERR " + what.substr(0, std::min<std::size_t>(what.find(":->"), 60));
    return r;
  } catch (lib::OracleFallOff&) {
    r.failure = "ERR fall-off";
    return r;
  } catch (std::exception& e) {
    r.failure = std::string("ERR std ") + e.what();
    return r;
  }
  r.loads = true;
  return r;
}

namespace {

std::string without_negative_zero(std::string w) {
  for (std::size_t i = w.find(" -0"); i != std::string::npos; i = w.find(" -0", i + 1)) {
    const std::size_t end = i + 3;
    if (end == w.size() || w[end] == ' ' || w[end] == ')') w.erase(i + 1, 1);
  }
  return w;
}

}  // namespace

bool same_writes(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i] && without_negative_zero(a[i]) != without_negative_zero(b[i])) return false;
  }
  return true;
}

}  // namespace setplay::compat
