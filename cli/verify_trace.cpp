#include "verify_trace.hpp"

#include <cctype>
#include <map>
#include <sstream>

#include <fmt/format.h>

namespace setplay::cli {

namespace {

constexpr long kNeg = 255;
constexpr long kStart = 254;

std::string robot(const PromelaLayout& layout, long r) {
  if (r >= 0 && static_cast<std::size_t>(r) < layout.robots.size()) return layout.robots[static_cast<std::size_t>(r)];
  return "(delayed)";
}

std::string step_id(const PromelaLayout& layout, long s) {
  if (s >= 0 && static_cast<std::size_t>(s) < layout.step_ids.size()) return std::to_string(layout.step_ids[static_cast<std::size_t>(s)]);
  return std::to_string(layout.terminal_id);
}

}  // namespace

std::string message_text(long a, long b, const PromelaLayout& layout) {
  if (a == kStart) return "S (start)";
  if (a == kNeg) return b == 1 ? "-1 1" : "-1 -1";
  return step_id(layout, a) + " " + (b == kNeg ? std::string("-1") : step_id(layout, b));
}

std::vector<SpinLine> parse_spin_lines(const std::string& spin_output) {
  std::vector<SpinLine> out;
  std::istringstream lines(spin_output);
  std::string line;
  bool loop_next = false;
  while (std::getline(lines, line)) {
    if (line.find("START OF CYCLE") != std::string::npos) {
      loop_next = true;
      continue;
    }
    std::istringstream in(line);
    SpinLine l;
    in >> l.tag;
    if (l.tag.size() != 2 || l.tag[0] != '@') continue;
    std::string f;
    while (in >> f) {
      l.fields.push_back(f);
      l.values.push_back(std::isdigit(static_cast<unsigned char>(f[0])) ? std::stol(f) : -1);
    }
    l.loop_start = loop_next;
    loop_next = false;
    out.push_back(std::move(l));
  }
  return out;
}

std::vector<TraceEvent> parse_trail(const std::string& spin_output, const PromelaLayout& layout,
                                    const std::function<std::string(long, long)>& where) {
  std::vector<TraceEvent> events;
  bool loop_next = false;
  // One `says` event per (cycle, sender, message): receivers are collected.
  std::map<std::tuple<long, long, long, long>, std::size_t> said;
  for (const SpinLine& line : parse_spin_lines(spin_output)) {
    loop_next = loop_next || line.loop_start;
    const std::string& tag = line.tag;
    const std::vector<long>& v = line.values;
    TraceEvent e;
    if (tag == "@m" && v.size() == 6) {
      const char* status[] = {"heard", "lost", "heard twice", "delayed", "heard late"};
      std::string receiver = robot(layout, v[2]) + " " + (v[5] >= 0 && v[5] <= 4 ? status[v[5]] : "?");
      auto key = std::make_tuple(v[0], v[1], v[3], v[4]);
      if (v[1] != 255) {
        if (auto it = said.find(key); it != said.end()) {
          events[it->second].detail += ", " + receiver;
          continue;
        }
        said.emplace(key, events.size());
      }
      e.cycle = v[0];
      e.robot = v[1] == 255 ? "(channel)" : robot(layout, v[1]);
      e.what = fmt::format("says \"{}\"", message_text(v[3], v[4], layout));
      e.detail = "-> " + receiver;
    } else if (tag == "@e" && v.size() == 3) {
      e.cycle = v[0];
      e.robot = robot(layout, v[1]);
      e.what = "enters step " + step_id(layout, v[2]);
      e.detail = where(v[2], -1);
    } else if (tag == "@e" && v.size() == 4) {
      e.cycle = v[0];
      e.robot = robot(layout, v[1]);
      e.what = "takes transition " + std::to_string(v[3]) + " of step " + step_id(layout, v[2]);
      e.detail = where(v[2], v[3]);
    } else if (tag == "@p" && v.size() == 4) {
      e.cycle = v[0];
      e.robot = robot(layout, v[1]);
      e.what = v[2] == 1 ? "joins (step " + step_id(layout, v[3]) + ")"
                         : v[2] == 2 ? "finishes (in step " + step_id(layout, v[3]) + ")"
                                     : "aborts (in step " + step_id(layout, v[3]) + ")";
      e.detail = where(v[3], -1);
    } else {
      continue;
    }
    e.loop_start = loop_next;
    loop_next = false;
    events.push_back(std::move(e));
  }
  return events;
}

std::string format_trace(const std::vector<TraceEvent>& events) {
  std::string out = fmt::format("  {:>5}  {:<12} {}\n", "cycle", "robot", "event");
  for (const TraceEvent& e : events) {
    if (e.loop_start) out += "  -- from here the run repeats forever --\n";
    out += fmt::format("  {:>5}  {:<12} {}{}{}\n", e.cycle, e.robot, e.what, e.detail.empty() ? "" : "  ", e.detail);
  }
  return out;
}

}  // namespace setplay::cli
