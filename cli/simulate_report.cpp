#include "simulate_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace setplay::cli {

namespace {

std::string unit(const simulate::Scenario& s) {
  return geometry::profile(s.league).time_unit == geometry::TimeUnit::cycle ? "cycle" : "s";
}

std::string time_text(const simulate::Scenario& s, double t) {
  return geometry::profile(s.league).time_unit == geometry::TimeUnit::cycle ? fmt::format("{:.0f}", t)
                                                                           : fmt::format("{:.1f}", t);
}

}  // namespace

std::string text_trace(const SimulateRun& run, const simulate::Episode& ep) {
  const simulate::Scenario& sc = *run.scenario;
  std::string out = fmt::format("simulate {} in {}: {} robots, {} opponents, loss {}, delay {}, repeat {}, seed {}\n",
                                run.setplay->name, geometry::profile(sc.league).key, sc.team.size(), sc.opponents.size(),
                                run.channel.loss, run.channel.delay, run.repeat, run.channel.seed);
  out += fmt::format("{:>7} {:>5}  {:<9} {:<14} {}\n", unit(sc) == "cycle" ? "cycle" : "time", "robot", "event", "message",
                     "detail");
  for (const simulate::Event& e : ep.events) {
    out += fmt::format("{:>7} {:>5}  {:<9} {:<14} {}\n", time_text(sc, e.time), "#" + std::to_string(e.robot),
                       simulate::name(e.kind), e.message.empty() ? "" : "\"" + e.message + "\"", e.detail);
  }
  out += fmt::format("outcome: {} at {} {}\n", simulate::name(ep.outcome), unit(sc) == "cycle" ? "cycle" : "t =",
                     time_text(sc, ep.end_time) + (unit(sc) == "cycle" ? "" : " s"));
  out += "robot  recruited  outcome   step  left at  last heard\n";
  for (const simulate::RobotResult& r : ep.robots) {
    const std::string outcome = r.recruited && r.phase == runtime::Phase::idle ? "absent" : std::string(runtime::name(r.phase));
    out += fmt::format("{:>5}  {:<9}  {:<8}  {:>4}  {:>7}  {:>10}\n", "#" + std::to_string(r.jersey),
                       r.recruited ? "yes" : "no", outcome, r.step ? std::to_string(*r.step) : "-",
                       r.left_at < 0 ? "-" : time_text(sc, r.left_at),
                       r.last_received < 0 ? "-" : time_text(sc, r.last_received));
  }
  return out;
}

std::vector<std::string> failed_expectations(const simulate::Scenario& sc, const simulate::Episode& ep) {
  std::vector<std::string> failed;
  std::size_t at = 0;
  for (const std::string& m : sc.expect.messages) {
    while (at < ep.sent.size() && ep.sent[at] != m) ++at;
    if (at == ep.sent.size()) {
      failed.push_back(fmt::format("message \"{}\" was not sent (in the expected order)", m));
      break;
    }
    ++at;
  }
  if (sc.expect.outcome && *sc.expect.outcome != simulate::name(ep.outcome)) {
    failed.push_back(fmt::format("the outcome is {}, expected {}", simulate::name(ep.outcome), *sc.expect.outcome));
  }
  if (sc.expect.within && ep.end_time - ep.start_time > *sc.expect.within) {
    failed.push_back(fmt::format("the run ended at {}, expected within {}", time_text(sc, ep.end_time),
                                 time_text(sc, *sc.expect.within)));
  }
  return failed;
}

std::string json_trace(const SimulateRun& run, const simulate::Episode& ep, const std::vector<std::string>& failed) {
  const simulate::Scenario& sc = *run.scenario;
  nlohmann::ordered_json j;
  j["setplay"] = run.setplay->name;
  j["league"] = std::string(geometry::profile(sc.league).key);
  j["time_unit"] = unit(sc) == "cycle" ? "cycle" : "second";
  j["seed"] = run.channel.seed;
  j["loss"] = run.channel.loss;
  j["delay"] = run.channel.delay;
  j["repeat"] = run.repeat;
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const simulate::Event& e : ep.events) {
    nlohmann::ordered_json x;
    x["tick"] = e.tick;
    x["time"] = e.time;
    x["robot"] = e.robot;
    x["event"] = std::string(simulate::name(e.kind));
    if (!e.message.empty()) x["message"] = e.message;
    if (!e.detail.empty()) x["detail"] = e.detail;
    events.push_back(std::move(x));
  }
  j["events"] = std::move(events);
  j["sent"] = ep.sent;
  j["outcome"] = std::string(simulate::name(ep.outcome));
  j["start_time"] = ep.start_time;
  j["end_time"] = ep.end_time;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const simulate::RobotResult& r : ep.robots) {
    nlohmann::ordered_json x;
    x["jersey"] = r.jersey;
    x["recruited"] = r.recruited;
    x["outcome"] = r.recruited && r.phase == runtime::Phase::idle ? "absent" : std::string(runtime::name(r.phase));
    x["step"] = r.step ? nlohmann::ordered_json(*r.step) : nlohmann::ordered_json(nullptr);
    x["left_at"] = r.left_at < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.left_at);
    x["last_received"] = r.last_received < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.last_received);
    robots.push_back(std::move(x));
  }
  j["robots"] = std::move(robots);
  j["failed_expectations"] = failed;
  return j.dump(2) + "\n";
}

void Tally::add(const simulate::Episode& ep) {
  ++runs;
  switch (ep.outcome) {
    case simulate::Outcome::finished: ++finished; break;
    case simulate::Outcome::aborted: ++aborted; break;
    case simulate::Outcome::split: ++split; break;
    case simulate::Outcome::not_started: ++not_started; break;
    case simulate::Outcome::timeout: ++timeout; break;
  }
  end_times.push_back(ep.end_time - ep.start_time);
}

std::string robustness_table(const SimulateRun& run, const Tally& t) {
  const simulate::Scenario& sc = *run.scenario;
  std::vector<double> times = t.end_times;
  std::sort(times.begin(), times.end());
  double mean = 0;
  for (const double x : times) mean += x;
  mean = times.empty() ? 0 : mean / static_cast<double>(times.size());
  // p95: the smallest time at least 95% of the runs ended by (nearest rank).
  const double p95 = times.empty() ? 0 : times[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(times.size()))) - 1];
  const auto pct = [&](std::size_t k) { return fmt::format("{:.1f}%", t.runs == 0 ? 0.0 : 100.0 * static_cast<double>(k) / static_cast<double>(t.runs)); };
  std::string out = fmt::format("{}: {} runs, seeds {}..{}, loss {}, delay {}, repeat {} ({})\n", run.setplay->name, t.runs,
                                run.channel.seed, run.channel.seed + t.runs - 1, run.channel.loss, run.channel.delay,
                                run.repeat, geometry::profile(sc.league).key);
  out += "finished  aborted  split   not started  timeout  mean end  p95 end\n";
  out += fmt::format("{:>8}  {:>7}  {:>5}  {:>11}  {:>7}  {:>8}  {:>7}   ({})\n", pct(t.finished), pct(t.aborted), pct(t.split),
                     pct(t.not_started), pct(t.timeout), fmt::format("{:.1f}", mean), time_text(sc, p95),
                     unit(sc) == "cycle" ? "cycles" : "seconds");
  return out;
}

}  // namespace setplay::cli
