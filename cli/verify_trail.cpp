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
  std::istringstream lines(spin_output);
  std::string line;
  bool loop_next = false;
  Json loop_start = nullptr;
  long last = 0;
  while (std::getline(lines, line)) {
    if (line.find("START OF CYCLE") != std::string::npos) {
      loop_next = true;
      continue;
    }
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "@t") {
      long cycle = -1;
      if (!(in >> cycle)) continue;
      last = std::max(last, cycle);
      if (loop_next) loop_start = cycle;
      loop_next = false;
      continue;
    }
    if (tag != "@m" && tag != "@e" && tag != "@p" && tag != "@c") continue;
    std::vector<std::string> fields;
    std::string f;
    while (in >> f) fields.push_back(f);
    std::vector<long> v;
    for (const std::string& x : fields) v.push_back(std::isdigit(static_cast<unsigned char>(x[0])) ? std::stol(x) : -1);
    if (v.size() < 3) continue;
    const long cycle = v[0];
    if (loop_next) {
      loop_start = cycle;
      loop_next = false;
    }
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
