#include "verify_trail.hpp"

#include <cctype>
#include <map>
#include <sstream>

#include "verify_trace.hpp"

namespace setplay::cli {

namespace {

const char* const kFates[] = {"heard", "lost", "duplicated", "delayed", "late"};
constexpr long kNone = 255;

Json& cycle_entry(Json& cycles, std::map<long, std::size_t>& index, long cycle) {
  auto it = index.find(cycle);
  if (it == index.end()) {
    it = index.emplace(cycle, cycles.size()).first;
    cycles.push_back({{"cycle", cycle}, {"choices", Json::array()}, {"messages", Json::array()}, {"events", Json::array()}});
  }
  return cycles[it->second];
}

std::int64_t step_id(const PromelaLayout& layout, long s) {
  if (s >= 0 && static_cast<std::size_t>(s) < layout.step_ids.size()) return layout.step_ids[static_cast<std::size_t>(s)];
  return layout.terminal_id;
}

}  // namespace

Json trail_document(const std::string& spin_output, const TrailMeta& meta, const PromelaLayout& layout) {
  Json cycles = Json::array();
  std::map<long, std::size_t> index;
  Json loop_start = nullptr;
  long last = 0;
  for (const SpinLine& line : parse_spin_lines(spin_output)) {
    const std::string& tag = line.tag;
    const std::vector<std::string>& fields = line.fields;
    const std::vector<long>& v = line.values;
    if (tag == "@t") {
      if (v.empty() || v[0] < 0) continue;
      last = std::max(last, v[0]);
      if (line.loop_start) loop_start = v[0];
      continue;
    }
    if (tag != "@m" && tag != "@e" && tag != "@p" && tag != "@c") continue;
    if (v.size() < 3) continue;
    const long cycle = v[0];
    if (line.loop_start) loop_start = cycle;
    last = std::max(last, cycle);
    Json& c = cycle_entry(cycles, index, cycle);
    if (tag == "@m" && v.size() == 6 && v[5] >= 0 && v[5] <= 4) {
      Json m = {{"to", v[2]}, {"text", message_text(v[3], v[4], layout)}, {"fate", kFates[v[5]]}};
      if (v[1] != kNone) m["from"] = v[1];
      c["messages"].push_back(std::move(m));
    } else if (tag == "@c" && v.size() == 4) {
      Json choice = {{"robot", v[1]}};
      if (fields[2] == "a") choice["abort_cond"] = v[3] == 1;
      if (fields[2] == "n") choice["entry"] = v[3] == 1;
      if (fields[2] == "d") choice["transition"] = v[3] == kNone ? Json(nullptr) : Json(v[3]);
      c["choices"].push_back(std::move(choice));
    } else if (tag == "@e" && v.size() == 3) {
      c["events"].push_back({{"robot", v[1]}, {"event", "enters"}, {"step", step_id(layout, v[2])}});
    } else if (tag == "@e" && v.size() == 4) {
      c["events"].push_back({{"robot", v[1]}, {"event", "takes"}, {"step", step_id(layout, v[2])}, {"transition", v[3]}});
    } else if (tag == "@p" && v.size() == 4) {
      const char* what = v[2] == 1 ? "joins" : v[2] == 2 ? "finishes" : "aborts";
      c["events"].push_back({{"robot", v[1]}, {"event", what}, {"step", step_id(layout, v[3])}});
    }
  }
  Json robots = Json::array();
  for (const std::string& r : layout.robots) robots.push_back(r);
  return Json{{"format", "setplaytool-trail"},
              {"version", kTrailVersion},
              {"playbook", meta.playbook},
              {"setplay", meta.setplay},
              {"property", meta.property},
              {"loss", meta.loss},
              {"cooperative", meta.cooperative},
              {"tick", meta.tick},
              {"repeat", meta.repeat},
              {"handover", meta.handover},
              {"cap", layout.cap},
              {"robots", std::move(robots)},
              {"last_cycle", last},
              {"loop_start", loop_start},
              {"cycles", std::move(cycles)}};
}

std::string trail_file_name(const std::string& setplay, const std::string& property) {
  std::string out;
  for (char c : setplay + "." + property) {
    out += (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.') ? c : '_';
  }
  return out + ".trail.json";
}

}  // namespace setplay::cli
