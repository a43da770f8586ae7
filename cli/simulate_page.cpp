// The page is static HTML around one JSON object (the episode's frames and
// messages) and a small script that draws a frame on the field `render`
// draws. Nothing is loaded from anywhere: the file can be mailed or archived.
#include "simulate_page.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "setplay/backends/markup_text.hpp"
#include "setplay/backends/svg_field_writer.hpp"

namespace setplay::cli {

namespace {

using nlohmann::ordered_json;

double rounded(double v) { return std::round(v * 100) / 100; }  // centimetres are plenty on screen

ordered_json point(geometry::Vec2 p) { return ordered_json::array({rounded(p.x), rounded(p.y)}); }

std::string html_text(std::string_view text) { return markup_text(text); }

// JSON inside <script>: `<`, `>` and `&` only occur in strings, where their
// \u escapes mean the same, so no text can close the element.
std::string script_json(const ordered_json& j) {
  const std::string text = j.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else if (c == '&') out += "\\u0026";
    else out += c;
  }
  return out;
}

ordered_json episode_data(const SimulateRun& run, const simulate::Episode& ep, const FieldSurface& surface) {
  const simulate::Scenario& sc = *run.scenario;
  const geometry::LeagueProfile& league = geometry::profile(sc.league);
  const simulate::Kinematics& kin = simulate::kinematics(sc.league);
  ordered_json j;
  j["setplay"] = run.setplay->name;
  j["league"] = std::string(league.key);
  j["unit"] = league.time_unit == geometry::TimeUnit::cycle ? "cycle" : "s";
  j["tick_ms"] = kin.seconds_per_tick * 1000;
  j["origin"] = ordered_json::array({surface.origin_x, surface.origin_y});
  j["scale"] = surface.scale;
  j["width"] = surface.width;
  j["outcome"] = std::string(simulate::name(ep.outcome));
  j["end_time"] = ep.end_time;
  ordered_json team = ordered_json::array();
  for (const simulate::RobotResult& r : ep.robots) {
    const std::string outcome = r.recruited && r.phase == runtime::Phase::idle ? "absent" : std::string(runtime::name(r.phase));
    team.push_back({{"jersey", r.jersey}, {"role", r.role}, {"recruited", r.recruited}, {"outcome", outcome}});
  }
  j["team"] = std::move(team);
  ordered_json opponents = ordered_json::array();
  for (const simulate::Robot& o : sc.opponents) opponents.push_back(o.id.jersey);
  j["opponents"] = std::move(opponents);

  std::map<int, std::size_t> frame_of_tick;
  ordered_json frames = ordered_json::array();
  for (const simulate::Frame& f : ep.frames) {
    frame_of_tick[f.tick] = frames.size();
    ordered_json our = ordered_json::array();
    for (const simulate::FrameRobot& r : f.our) {
      our.push_back({rounded(r.at.x), rounded(r.at.y), r.step, r.lead ? 1 : 0, static_cast<int>(r.phase)});
    }
    ordered_json opp = ordered_json::array();
    for (const geometry::Vec2& o : f.opponents) opp.push_back(point(o));
    frames.push_back({{"t", f.time}, {"ball", point(f.ball)}, {"mode", std::string(ir::name(f.play_mode))},
                      {"our", std::move(our)}, {"opp", std::move(opp)}});
  }
  j["frames"] = std::move(frames);
  // An event belongs to the frame of its tick (frames are taken after the
  // tick's messages and decisions).
  const auto frame_index = [&](int tick) {
    auto it = frame_of_tick.lower_bound(tick);
    return it == frame_of_tick.end() ? (frame_of_tick.empty() ? 0 : frame_of_tick.rbegin()->second) : it->second;
  };
  ordered_json events = ordered_json::array(), messages = ordered_json::array();
  for (std::size_t i = 0; i < ep.events.size(); ++i) {
    const simulate::Event& e = ep.events[i];
    const std::size_t f = frame_index(e.tick);
    events.push_back({{"f", f}, {"robot", e.robot}, {"kind", std::string(simulate::name(e.kind))}, {"text", e.message},
                      {"detail", e.detail}});
    if (e.kind != simulate::EventKind::sent && e.kind != simulate::EventKind::busy) continue;
    ordered_json lost = ordered_json::array();
    if (e.kind == simulate::EventKind::sent) {
      // The channel traces a sent message's losses right after it.
      for (std::size_t k = i + 1; k < ep.events.size() && ep.events[k].kind == simulate::EventKind::lost; ++k) {
        lost.push_back(ep.events[k].robot);
      }
    }
    messages.push_back({{"f", f}, {"from", e.robot}, {"text", e.message},
                        {"status", e.kind == simulate::EventKind::busy ? "busy" : "sent"}, {"lost", std::move(lost)}});
  }
  j["events"] = std::move(events);
  j["messages"] = std::move(messages);
  return j;
}

constexpr std::string_view kStyle = R"css(
body { font-family: Helvetica, Arial, sans-serif; margin: 16px; color: #1a1a1a; }
h1 { font-size: 20px; margin: 0 0 4px 0; }
p.about { margin: 0 0 10px 0; color: #444; font-size: 13px; }
.replay { display: flex; gap: 16px; align-items: flex-start; }
.pitch svg { display: block; }
.controls { margin: 8px 0; display: flex; gap: 6px; align-items: center; font-size: 13px; }
.controls button { min-width: 34px; padding: 3px 8px; }
.controls input[type=range] { flex: 1; }
.side { width: 380px; font-size: 13px; }
.side h2 { font-size: 14px; margin: 10px 0 4px 0; }
#status { font-weight: bold; padding: 6px 8px; border-radius: 4px; background: #e8eef8; }
#status.finished { background: #d8f0d8; }
#status.aborted, #status.split, #status.timeout, #status.not_started { background: #f8dddd; }
table { border-collapse: collapse; width: 100%; }
td, th { text-align: left; padding: 1px 6px 1px 0; }
tr.lead td:first-child::after { content: " \25CE"; color: #b8860b; }
ul { list-style: none; padding: 0; margin: 0; }
#cycle-log li, #history li { padding: 1px 0; font-family: monospace; white-space: pre-wrap; }
#history { max-height: 260px; overflow-y: auto; border-top: 1px solid #ddd; }
#history li.now { background: #fff3b0; }
.lost { color: #b00000; } .busy { color: #8a5a00; } .heard { color: #1a6a1a; }
.legend { font-size: 12px; color: #444; margin-top: 6px; }
.legend span { margin-right: 12px; }
.dot { display: inline-block; width: 10px; height: 10px; border-radius: 5px; vertical-align: middle; margin-right: 3px; }
)css";

// Draws frame i; the controls, the keyboard and the URL (#frame=N, #frame=last,
// #play) choose i.
constexpr std::string_view kScript = R"js(
(function () {
  "use strict";
  var D = JSON.parse(document.getElementById("replay-data").textContent);
  var NS = "http://www.w3.org/2000/svg";
  var PHASES = ["idle", "running", "finished", "aborted"];
  var COLOURS = {idle: "#8a9bb5", running: "#1f5fbf", finished: "#1e9e3e", aborted: "#c0392b"};
  var R = Math.max(7, Math.min(12, 0.3 * D.scale));
  var layer = document.getElementById("actors");
  function px(x) { return D.origin[0] + x * D.scale; }
  function py(y) { return D.origin[1] + y * D.scale; }
  function make(name, attrs, parent) {
    var e = document.createElementNS(NS, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function label(g, text) {
    var t = make("text", {x: 0, y: 4, "text-anchor": "middle", "font-size": 10, "font-weight": "bold", fill: "#ffffff"}, g);
    t.textContent = text;
  }
  var opponents = D.opponents.map(function (jersey) {
    var g = make("g", {"class": "opponent", id: "opp-" + jersey}, layer);
    make("circle", {r: R, fill: "#d9534f", stroke: "#ffffff", "stroke-width": 1.5}, g);
    label(g, jersey);
    return g;
  });
  var robots = D.team.map(function (t) {
    var g = make("g", {"class": "robot", id: "robot-" + t.jersey}, layer);
    var ring = make("circle", {"class": "lead-ring", r: R + 4, fill: "none", stroke: "#ffd700", "stroke-width": 3}, g);
    var body = make("circle", {r: R, stroke: "#ffffff", "stroke-width": 1.5}, g);
    label(g, t.jersey);
    // Near the right touch line the role's name goes to the left of the robot.
    var name = make("text", {x: R + 4, y: -R, "font-size": 11, "font-weight": "bold", fill: "#ffffff", stroke: "#1f3f1f",
                             "stroke-width": 3, "paint-order": "stroke"}, g);
    name.textContent = t.role;
    return {g: g, ring: ring, body: body, name: name};
  });
  var ball = make("circle", {id: "ball", r: Math.max(3.5, R / 2), fill: "#ffffff", stroke: "#000000", "stroke-width": 1}, layer);

  var rows = document.getElementById("robots");
  var cells = D.team.map(function (t) {
    var tr = document.createElement("tr");
    tr.id = "row-" + t.jersey;
    var c = ["#" + t.jersey, t.role || "-", "", ""].map(function (text) {
      var td = document.createElement("td");
      td.textContent = text;
      tr.appendChild(td);
      return td;
    });
    rows.appendChild(tr);
    return {tr: tr, step: c[2], state: c[3]};
  });

  var byFrame = D.frames.map(function () { return []; });
  D.events.forEach(function (e) { if (e.f < byFrame.length) byFrame[e.f].push(e); });
  var scrub = document.getElementById("scrub");
  scrub.max = Math.max(0, D.frames.length - 1);
  var last = D.frames.length - 1, frame = 0, timer = null, speed = 1;

  function time(t) { return D.unit === "cycle" ? "cycle " + t : "t = " + t.toFixed(1) + " s"; }
  function quoted(s) { return "\u201c" + s + "\u201d"; }
  function describe(e) {
    switch (e.kind) {
      case "sent": return "#" + e.robot + " says " + quoted(e.text);
      case "busy": return "#" + e.robot + " cannot say " + quoted(e.text) + " (channel taken)";
      case "received": return "#" + e.robot + " hears " + quoted(e.text) + " (" + e.detail + ")";
      case "lost": return "#" + e.robot + " loses " + quoted(e.text);
      default: return "#" + e.robot + " \u2192 " + e.detail;
    }
  }
  function said(m) {
    var heard = D.team.length - 1 - m.lost.length;
    if (m.status === "busy") return ["busy", "not carried"];
    if (m.lost.length === 0) return ["heard", "heard by all " + heard];
    return ["lost", "lost by #" + m.lost.join(", #") + "; heard by " + heard];
  }
  function list(id, items) {
    var ul = document.getElementById(id);
    while (ul.firstChild) ul.removeChild(ul.firstChild);
    items.forEach(function (it) {
      var li = document.createElement("li");
      li.textContent = it.text;
      if (it.cls) li.className = it.cls;
      ul.appendChild(li);
    });
    return ul;
  }

  function show(i) {
    frame = Math.max(0, Math.min(last, i));
    var f = D.frames[frame];
    robots.forEach(function (o, k) {
      var r = f.our[k], phase = PHASES[r[4]];
      o.g.setAttribute("transform", "translate(" + px(r[0]).toFixed(1) + "," + py(r[1]).toFixed(1) + ")");
      var left = px(r[0]) > D.width - 110;
      o.name.setAttribute("x", left ? -R - 4 : R + 4);
      o.name.setAttribute("text-anchor", left ? "end" : "start");
      o.g.setAttribute("data-at", r[0] + "," + r[1]);
      o.g.setAttribute("data-phase", phase);
      o.g.setAttribute("data-step", r[2] < 0 ? "" : r[2]);
      o.ring.style.display = r[3] ? "" : "none";
      o.body.setAttribute("fill", COLOURS[phase]);
      cells[k].step.textContent = r[2] < 0 ? "-" : r[2];
      cells[k].state.textContent = phase;
      cells[k].tr.className = r[3] ? "lead" : "";
    });
    opponents.forEach(function (g, k) {
      var o = f.opp[k];
      g.setAttribute("transform", "translate(" + px(o[0]).toFixed(1) + "," + py(o[1]).toFixed(1) + ")");
      g.setAttribute("data-at", o[0] + "," + o[1]);
    });
    ball.setAttribute("cx", px(f.ball[0]).toFixed(1));
    ball.setAttribute("cy", py(f.ball[1]).toFixed(1));
    ball.setAttribute("data-at", f.ball[0] + "," + f.ball[1]);
    scrub.value = frame;
    document.getElementById("clock").textContent = time(f.t) + " \u00b7 frame " + (frame + 1) + " of " + D.frames.length +
        " \u00b7 " + f.mode;
    var status = document.getElementById("status");
    if (frame === last) {
      status.textContent = "outcome: " + D.outcome + " (" + time(D.end_time) + ")";
      status.className = D.outcome;
    } else {
      var running = f.our.some(function (r) { return r[4] === 1; });
      var leads = D.team.filter(function (t, k) { return f.our[k][3]; }).map(function (t, k) { return "#" + t.jersey; });
      status.textContent = !running ? "not in a setplay" :
          "in the setplay" + (leads.length ? " \u00b7 lead " + leads.join(", ") : "");
      status.className = "";
    }
    list("cycle-log", byFrame[frame].map(function (e) {
      return {text: describe(e), cls: e.kind === "lost" ? "lost" : e.kind === "busy" ? "busy" : ""};
    }));
    var history = list("history", D.messages.filter(function (m) { return m.f <= frame; }).map(function (m) {
      var s = said(m);
      return {text: time(D.frames[m.f].t) + "  #" + m.from + "  " + quoted(m.text) + "  " + s[1],
              cls: s[0] + (m.f === frame ? " now" : "")};
    }));
    history.scrollTop = history.scrollHeight;
  }

  function stop() {
    if (timer !== null) clearInterval(timer);
    timer = null;
    document.getElementById("play").textContent = "\u25B6 play";
  }
  function play() {
    if (frame >= last) show(0);
    document.getElementById("play").textContent = "\u275A\u275A pause";
    timer = setInterval(function () {
      if (frame >= last) stop(); else show(frame + 1);
    }, D.tick_ms / speed);
  }
  function toggle() { if (timer === null) play(); else stop(); }
  document.getElementById("play").addEventListener("click", toggle);
  document.getElementById("first").addEventListener("click", function () { stop(); show(0); });
  document.getElementById("back").addEventListener("click", function () { stop(); show(frame - 1); });
  document.getElementById("forward").addEventListener("click", function () { stop(); show(frame + 1); });
  document.getElementById("last").addEventListener("click", function () { stop(); show(last); });
  scrub.addEventListener("input", function () { stop(); show(parseInt(scrub.value, 10)); });
  document.getElementById("speed").addEventListener("change", function (e) {
    speed = parseFloat(e.target.value);
    if (timer !== null) { stop(); play(); }
  });
  document.addEventListener("keydown", function (e) {
    if (e.target.tagName === "SELECT") return;
    if (e.key === " ") { toggle(); e.preventDefault(); }
    else if (e.key === "ArrowRight") { stop(); show(frame + 1); }
    else if (e.key === "ArrowLeft") { stop(); show(frame - 1); }
  });
  var wanted = /frame=(\d+|last)/.exec(location.hash);
  show(wanted ? (wanted[1] === "last" ? last : parseInt(wanted[1], 10)) : 0);
  if (/play/.test(location.hash)) play();
})();
)js";

}  // namespace

std::string replay_html(const SimulateRun& run, const simulate::Episode& episode, std::string_view title) {
  FieldDrawOptions options;
  options.league = run.scenario->league;
  const FieldSurface surface = draw_field_surface(options);
  const simulate::ChannelOptions& c = run.channel;
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += fmt::format("<title>{} \u00b7 simulate replay</title>\n", html_text(run.setplay->name));
  out += "<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  out += fmt::format("<h1>{}</h1>\n", html_text(run.setplay->name));
  out += fmt::format(
      "<p class=\"about\">{} \u00b7 {} \u00b7 loss {}, delay {}, repeat {}, seed {} \u00b7 a kinematic preview, not "
      "physics (setplaytool simulate)</p>\n",
      html_text(title), html_text(geometry::profile(run.scenario->league).name), c.loss, c.delay, run.repeat, c.seed);
  out += "<div class=\"replay\">\n<div class=\"pitch\">\n";
  out += fmt::format("<svg id=\"field\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
                     "viewBox=\"{}\">\n",
                     surface.width, surface.height, surface.view_box);
  out += surface.elements;
  out += "<g id=\"actors\"></g>\n</svg>\n";
  out += "<div class=\"controls\">"
         "<button id=\"first\" title=\"first frame\">|\u25C0</button>"
         "<button id=\"back\" title=\"one cycle back (\u2190)\">\u25C0 1</button>"
         "<button id=\"play\" title=\"play or pause (space)\">\u25B6 play</button>"
         "<button id=\"forward\" title=\"one cycle on (\u2192)\">1 \u25B6</button>"
         "<button id=\"last\" title=\"last frame\">\u25B6|</button>"
         "<input id=\"scrub\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"timeline\">"
         "<select id=\"speed\" aria-label=\"speed\"><option value=\"0.25\">\u00bc\u00d7</option>"
         "<option value=\"1\" selected>1\u00d7</option><option value=\"4\">4\u00d7</option></select></div>\n";
  out += "<div id=\"clock\"></div>\n";
  out += "<div class=\"legend\"><span><span class=\"dot\" style=\"background:#1f5fbf\"></span>in the setplay</span>"
         "<span><span class=\"dot\" style=\"background:#8a9bb5\"></span>idle</span>"
         "<span><span class=\"dot\" style=\"background:#1e9e3e\"></span>finished</span>"
         "<span><span class=\"dot\" style=\"background:#c0392b\"></span>aborted</span>"
         "<span><span class=\"dot\" style=\"background:#d9534f;border-radius:0\"></span>opponent</span>"
         "<span>gold ring: the step's lead</span></div>\n";
  out += "</div>\n<div class=\"side\">\n<div id=\"status\"></div>\n";
  out += "<h2>Robots</h2>\n<table><thead><tr><th>robot</th><th>role</th><th>step</th><th>state</th></tr></thead>"
         "<tbody id=\"robots\"></tbody></table>\n";
  out += "<h2>This cycle</h2>\n<ul id=\"cycle-log\"></ul>\n";
  out += "<h2>Said so far</h2>\n<ul id=\"history\"></ul>\n</div>\n</div>\n";
  out += "<script type=\"application/json\" id=\"replay-data\">" + script_json(episode_data(run, episode, surface)) +
         "</script>\n";
  out += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace setplay::cli
