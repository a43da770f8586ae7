// Layout: each step is one panel (an <svg> element of its own), a header of
// three text lines, the field, then the notes. Field coordinates map to the
// panel by a uniform scale, y unflipped: the language's y < 0 (our left) is
// drawn at the top, as the 2D monitor shows it, with our goal on the left.
#include "setplay/backends/svg_field_writer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "field_scene.hpp"
#include "overload.hpp"
#include "setplay/ir/number_format.hpp"
#include "short_text.hpp"

namespace setplay {

namespace {

using geometry::Vec2;
using field::ArrowKind;
using field::RegionUse;

constexpr double kPad = 10;
constexpr double kHeaderLine = 18;
constexpr double kHeader = 3 * kHeaderLine + 4;
constexpr double kNoteLine = 15;
constexpr std::string_view kFont = "font-family=\"Helvetica,Arial,sans-serif\"";

std::string num(double v) {
  std::string s = fmt::format("{:.2f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string xml(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    }
  }
  return out;
}

std::string_view arrow_name(ArrowKind k) {
  switch (k) {
    case ArrowKind::pass: return "pass";
    case ArrowKind::kick: return "kick";
    case ArrowKind::dribble: return "dribble";
    case ArrowKind::move: return "move";
    case ArrowKind::shoot: return "shoot";
  }
  return "pass";
}

std::string_view arrow_colour(ArrowKind k) {
  switch (k) {
    case ArrowKind::pass: return "#ffe14d";
    case ArrowKind::kick: return "#ff9326";
    case ArrowKind::dribble: return "#7fffd4";
    case ArrowKind::move: return "#e8e8e8";
    case ArrowKind::shoot: return "#ff3b3b";
  }
  return "#ffffff";
}

constexpr ArrowKind kArrowKinds[] = {ArrowKind::pass, ArrowKind::kick, ArrowKind::dribble, ArrowKind::move,
                                     ArrowKind::shoot};

// The arrow heads every panel refers to; ids start with `spf-` so they cannot
// clash with an inlined Graphviz drawing.
std::string marker_defs() {
  std::string out = "<defs>\n";
  for (ArrowKind k : kArrowKinds) {
    out += fmt::format(
        "<marker id=\"spf-head-{}\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
        "orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"{}\"/></marker>\n",
        arrow_name(k), arrow_colour(k));
  }
  return out + "</defs>\n";
}

class Panel {
 public:
  Panel(const ir::Setplay& sp, const field::Scene& scene, const geometry::LeagueProfile& league, const FieldDrawOptions& o,
        std::string id)
      : sp_(sp), scene_(scene), league_(league), id_(std::move(id)) {
    margin_ = 0.05 * league.field_length;
    scale_ = o.field_width_px / (league.field_length + 2 * margin_);
    field_h_ = (league.field_width + 2 * margin_) * scale_;
    width_ = o.field_width_px + 2 * kPad;
    height_ = kPad + kHeader + field_h_ + static_cast<double>(scene.notes.size()) * kNoteLine + kPad;
  }

  double height() const { return height_; }

  // The field lines alone, framed without the header and notes.
  FieldSurface surface() {
    out_.clear();
    field_lines();
    FieldSurface s;
    s.elements = std::move(out_);
    s.width = width_;
    s.height = field_h_ + 2 * kPad;
    s.view_box = fmt::format("0 {} {} {}", num(kHeader), num(s.width), num(s.height));
    s.scale = scale_;
    s.origin_x = px(0);
    s.origin_y = py(0);
    return s;
  }

  // An <svg> element; `y` places it inside an enclosing SVG (0 in HTML).
  std::string draw(double y, bool nested) {
    out_.clear();
    out_ += fmt::format("<svg id=\"{}\" {}width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\"{}>\n", id_,
                        nested ? fmt::format("x=\"0\" y=\"{}\" ", num(y)) : std::string(), num(width_), num(height_),
                        num(width_), num(height_), nested ? "" : " xmlns=\"http://www.w3.org/2000/svg\"");
    out_ += fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", num(width_), num(height_));
    header();
    field_lines();
    regions();
    arrows();
    players();
    ball();
    notes();
    out_ += "</svg>\n";
    return out_;
  }

 private:
  double px(double x) const { return kPad + (x + league_.field_length / 2 + margin_) * scale_; }
  double py(double y) const { return kPad + kHeader + (y + league_.field_width / 2 + margin_) * scale_; }
  std::string at(Vec2 p) const { return num(px(p.x)) + "," + num(py(p.y)); }

  void text(double x, double y, std::string_view content, std::string_view attrs) {
    out_ += fmt::format("<text x=\"{}\" y=\"{}\" {} {}>{}</text>\n", num(x), num(y), kFont, attrs, xml(content));
  }

  void header() {
    const ir::Step& step = *scene_.step;
    text(kPad, kPad + 14, fmt::format("{} \u00b7 step {}", sp_.name, step.id.value), "font-size=\"15\" font-weight=\"bold\"");
    std::string line = "lead " + shorttext::player(step.lead_player);
    if (step.wait_time) line += " \u00b7 wait " + ir::format_number(step.wait_time->value);
    if (step.abort_time && step.abort_time->value != 0) line += " \u00b7 abort " + ir::format_number(step.abort_time->value);
    if (scene_.previous) line += fmt::format(" \u00b7 dynamic points from step {}", *scene_.previous);
    text(kPad, kPad + 14 + kHeaderLine, line, "font-size=\"12\"");
    text(kPad, kPad + 14 + 2 * kHeaderLine,
         "if " + (step.condition ? shorttext::condition(*step.condition) : std::string("(no condition)")),
         "font-size=\"12\" fill=\"#444444\"");
  }

  void field_lines() {
    const double L = league_.field_length, W = league_.field_width;
    out_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#3d8b3d\"/>\n", num(px(-L / 2 - margin_)),
                        num(py(-W / 2 - margin_)), num((L + 2 * margin_) * scale_), num((W + 2 * margin_) * scale_));
    out_ += "<g fill=\"none\" stroke=\"#ffffff\" stroke-width=\"1.5\">\n";
    rect({-L / 2, -W / 2}, {L / 2, W / 2}, "");
    out_ += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", num(px(0)), num(py(-W / 2)), num(px(0)),
                        num(py(W / 2)));
    out_ += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n", num(px(0)), num(py(0)),
                        num(league_.centre_circle_radius * scale_));
    const double d = league_.penalty_box_depth, bw = league_.penalty_box_width / 2;
    rect({-L / 2, -bw}, {-L / 2 + d, bw}, "");
    rect({L / 2 - d, -bw}, {L / 2, bw}, "");
    const double goal_depth = 0.02 * L, gw = league_.goal_width / 2;
    rect({-L / 2 - goal_depth, -gw}, {-L / 2, gw}, " fill=\"#dddddd\"");
    rect({L / 2, -gw}, {L / 2 + goal_depth, gw}, " fill=\"#dddddd\"");
    out_ += "</g>\n";
    out_ += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"2\" fill=\"#ffffff\"/>\n", num(px(0)), num(py(0)));
  }

  void rect(Vec2 a, Vec2 b, std::string_view attrs) {
    out_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"{}/>\n", num(px(std::min(a.x, b.x))),
                        num(py(std::min(a.y, b.y))), num(std::abs(b.x - a.x) * scale_), num(std::abs(b.y - a.y) * scale_),
                        attrs);
  }

  Vec2 polar(Vec2 c, double r, double degrees) const {
    const double a = degrees * std::numbers::pi / 180;
    return {c.x + r * std::cos(a), c.y + r * std::sin(a)};
  }

  // The path of an arc region: a disc, a ring, or a sector of either.
  std::string arc_path(const geometry::Arc& a) const {
    // Unbounded: far enough out to cover the field; the panel clips it.
    const double far = 2 * (league_.field_length + league_.field_width);
    const double outer = a.radius_large < 0 ? far : a.radius_large, inner = std::max(0.0, a.radius_small);
    const double ro = outer * scale_, ri = inner * scale_;
    if (a.angle_span >= 360) {
      auto circle = [&](double r) {
        return fmt::format("M{},{} a{},{} 0 1,0 {},0 a{},{} 0 1,0 {},0 ", num(px(a.centre.x) - r), num(py(a.centre.y)),
                           num(r), num(r), num(2 * r), num(r), num(r), num(-2 * r));
      };
      return circle(ro) + (ri > 0 ? circle(ri) : std::string()) + "Z";
    }
    const int large = a.angle_span > 180 ? 1 : 0;
    const Vec2 o0 = polar(a.centre, outer, a.angle_begin), o1 = polar(a.centre, outer, a.angle_begin + a.angle_span);
    // +y is down on screen, so growing angles turn clockwise: sweep flag 1.
    std::string d = fmt::format("M{} A{},{} 0 {},1 {} ", at(o0), num(ro), num(ro), large, at(o1));
    if (ri > 0) {
      const Vec2 i1 = polar(a.centre, inner, a.angle_begin + a.angle_span), i0 = polar(a.centre, inner, a.angle_begin);
      d += fmt::format("L{} A{},{} 0 {},0 {} ", at(i1), num(ri), num(ri), large, at(i0));
    } else {
      d += "L" + at(a.centre) + " ";
    }
    return d + "Z";
  }

  std::string shape_path(const geometry::Shape& s) const {
    return ir::visit(Overload{[&](const geometry::Polygon& p) {
                                 std::string d;
                                 for (std::size_t i = 0; i < p.vertices.size(); ++i) d += (i ? "L" : "M") + at(p.vertices[i]) + " ";
                                 return d + "Z";
                               },
                               [&](const geometry::Arc& a) { return arc_path(a); },
                               [&](const geometry::Plane&) {
                                 const double L = league_.field_length + 2 * margin_, W = league_.field_width + 2 * margin_;
                                 return fmt::format("M{} L{} L{} L{} Z", at({-L / 2, -W / 2}), at({L / 2, -W / 2}),
                                                    at({L / 2, W / 2}), at({-L / 2, W / 2}));
                               },
                               [&](const Vec2& v) { return "M" + at(v) + " Z"; }},
                      s);
  }

  void regions() {
    if (scene_.regions.empty()) return;
    const double L = league_.field_length + 2 * margin_, W = league_.field_width + 2 * margin_;
    out_ += fmt::format("<clipPath id=\"{}-clip\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n", id_,
                        num(px(-L / 2)), num(py(-W / 2)), num(L * scale_), num(W * scale_));
    out_ += fmt::format("<g clip-path=\"url(#{}-clip)\">\n", id_);
    for (const field::DrawnRegion& r : scene_.regions) {
      std::string_view fill = r.use == RegionUse::position ? "#4a90d9" : r.use == RegionUse::action ? "#f5a623" : "#b36ae2";
      std::string dash = r.use == RegionUse::condition || r.estimated ? " stroke-dasharray=\"6,4\"" : "";
      out_ += fmt::format("<path d=\"{}\" fill=\"{}\" fill-opacity=\"0.3\" fill-rule=\"evenodd\" stroke=\"{}\" "
                          "stroke-width=\"1.5\"{}><title>{}</title></path>\n",
                          shape_path(r.shape), fill, fill, dash, xml(r.label));
    }
    out_ += "</g>\n";
    for (const field::DrawnRegion& r : scene_.regions) {
      Vec2 c = geometry::centre(r.shape);
      // Keep labels of huge or unbounded regions on the field.
      c.x = std::clamp(c.x, -league_.field_length / 2, league_.field_length / 2);
      c.y = std::clamp(c.y, -league_.field_width / 2, league_.field_width / 2);
      text(px(c.x), py(c.y) + 4, r.label + (r.estimated ? " (est.)" : ""),
           "font-size=\"11\" text-anchor=\"middle\" fill=\"#1a1a1a\" stroke=\"#ffffff\" stroke-width=\"3\" "
           "paint-order=\"stroke\"");
    }
  }

  double player_radius() const { return std::max(6.0, 1.1 * scale_); }

  void arrows() {
    for (const field::Arrow& a : scene_.arrows) {
      Vec2 from{px(a.from.x), py(a.from.y)}, to{px(a.to.x), py(a.to.y)};
      const double len = geometry::distance(from, to);
      if (len < 1) continue;
      // Start and end outside the player markers.
      const double cut = std::min(player_radius() + 2, len / 3);
      const Vec2 u{(to.x - from.x) / len, (to.y - from.y) / len};
      from = from + cut * u;
      if (a.kind == ArrowKind::pass || a.kind == ArrowKind::move) to = to - cut * u;
      std::string dash = a.kind == ArrowKind::dribble ? " stroke-dasharray=\"2,3\""
                         : a.kind == ArrowKind::move || a.estimated ? " stroke-dasharray=\"7,4\""
                                                                      : "";
      out_ += fmt::format("<line class=\"{}\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"{} "
                          "marker-end=\"url(#spf-head-{})\"/>\n",
                          arrow_name(a.kind), num(from.x), num(from.y), num(to.x), num(to.y), arrow_colour(a.kind),
                          a.kind == ArrowKind::shoot ? "3" : "2", dash, arrow_name(a.kind));
      text((from.x + to.x) / 2, (from.y + to.y) / 2 - 4, a.label,
           "font-size=\"10\" text-anchor=\"middle\" fill=\"#ffffff\" stroke=\"#1f3f1f\" stroke-width=\"2.5\" "
           "paint-order=\"stroke\"");
    }
  }

  void ball() {
    if (!scene_.ball) return;
    double x = px(scene_.ball->x), y = py(scene_.ball->y);
    // At a player's feet rather than hidden under the marker.
    for (const field::PlacedPlayer& p : scene_.players) {
      if (geometry::distance({px(p.at.x), py(p.at.y)}, {x, y}) < player_radius()) {
        x += player_radius() * 0.8;
        y += player_radius() * 0.8;
        break;
      }
    }
    out_ += fmt::format("<circle class=\"ball\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#ffffff\" stroke=\"#000000\" "
                        "stroke-width=\"1\" stroke-dasharray=\"2,1\"><title>ball (estimated)</title></circle>\n",
                        num(x), num(y), num(std::max(3.5, 0.6 * scale_)));
  }

  void players() {
    const double r = player_radius();
    for (const field::PlacedPlayer& p : scene_.players) {
      const double x = px(p.at.x), y = py(p.at.y);
      if (p.lead) {
        out_ += fmt::format("<circle class=\"lead\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"none\" stroke=\"#ffd700\" "
                            "stroke-width=\"3\"/>\n",
                            num(x), num(y), num(r + 4));
      }
      out_ += fmt::format("<circle class=\"player\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#1f5fbf\" stroke=\"#ffffff\" "
                          "stroke-width=\"1.5\"{}><title>{}</title></circle>\n",
                          num(x), num(y), num(r), p.estimated ? " stroke-dasharray=\"3,2\"" : "",
                          xml(p.name + (p.estimated ? " (estimated position)" : "")));
      // Near the right edge the label goes to the left of the marker.
      const bool left = x > width_ - kPad - 130;
      text(left ? x - r - 5 : x + r + 5, y - r - 1, p.name + (p.lead ? " (lead)" : "") + (p.estimated ? " ~" : ""),
           std::string(left ? "text-anchor=\"end\" " : "") +
               "font-size=\"12\" font-weight=\"bold\" fill=\"#ffffff\" stroke=\"#1f3f1f\" stroke-width=\"3\" "
               "paint-order=\"stroke\"");
    }
  }

  void notes() {
    double y = kPad + kHeader + field_h_ + kNoteLine - 3;
    for (const std::string& n : scene_.notes) {
      text(kPad, y, "\u2022 " + n, "font-size=\"11\" fill=\"#7a4a00\"");
      y += kNoteLine;
    }
  }

  const ir::Setplay& sp_;
  const field::Scene& scene_;
  const geometry::LeagueProfile& league_;
  std::string id_;
  double margin_ = 0, scale_ = 1, field_h_ = 0, width_ = 0, height_ = 0;
  std::string out_;
};

// Every panel of the playbook, in order: setplays, then steps as written.
template <class F>
void each_panel(const ir::Playbook& playbook, const FieldDrawOptions& options, F&& f) {
  const geometry::LeagueProfile& league = geometry::profile(options.league);
  for (std::size_t i = 0; i < playbook.setplays.size(); ++i) {
    const ir::Setplay& sp = playbook.setplays[i];
    const auto scenes = field::build_scenes(sp, league);
    for (std::size_t j = 0; j < scenes.size(); ++j) {
      Panel panel(sp, scenes[j], league, options, fmt::format("spf-sp{}-s{}", i, j));
      f(i, sp, panel);
    }
  }
}

}  // namespace

FieldSurface draw_field_surface(const FieldDrawOptions& options) {
  const field::Scene no_scene;
  const ir::Setplay no_setplay;
  return Panel(no_setplay, no_scene, geometry::profile(options.league), options, "spf-surface").surface();
}

std::string write_field_svg(const ir::Playbook& playbook, const FieldDrawOptions& options) {
  std::string body;
  double y = 0;
  each_panel(playbook, options, [&](std::size_t, const ir::Setplay&, Panel& panel) {
    body += panel.draw(y, true);
    y += panel.height();
  });
  const double width = options.field_width_px + 2 * kPad;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">\n",
                     num(width), num(y), num(width), num(y));
  out += marker_defs();
  out += body;
  out += "</svg>\n";
  return out;
}

std::string write_field_html(const ir::Playbook& playbook, const FieldDrawOptions& options, std::string_view title,
                             std::string_view state_diagram_svg) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += fmt::format("<title>{}</title>\n", xml(title));
  out += "<style>\n"
         "body { font-family: Helvetica, Arial, sans-serif; margin: 16px; color: #1a1a1a; }\n"
         "section.diagram svg { max-width: 100%; height: auto; }\n"
         "figure { margin: 0 0 18px 0; }\n"
         ".legend span { display: inline-block; margin-right: 14px; }\n"
         ".swatch { display: inline-block; width: 14px; height: 10px; margin-right: 4px; vertical-align: middle; }\n"
         "</style>\n</head>\n<body>\n";
  out += fmt::format("<h1>{}</h1>\n", xml(title));
  out += fmt::format("<p class=\"legend\">League: {}. ", xml(geometry::profile(options.league).name));
  for (ArrowKind k : kArrowKinds) {
    out += fmt::format("<span><span class=\"swatch\" style=\"background:{}\"></span>{}</span>", arrow_colour(k),
                       arrow_name(k));
  }
  out += "<span>gold ring: lead player</span><span>dashed: estimated or dynamic</span></p>\n";
  out += "<svg width=\"0\" height=\"0\" style=\"position:absolute\" aria-hidden=\"true\">\n" + marker_defs() + "</svg>\n";
  if (!state_diagram_svg.empty()) {
    auto start = state_diagram_svg.find("<svg");
    out += "<section class=\"diagram\">\n<h2>State diagram</h2>\n";
    out += state_diagram_svg.substr(start == std::string_view::npos ? 0 : start);
    out += "</section>\n";
  }
  std::size_t current = static_cast<std::size_t>(-1);
  each_panel(playbook, options, [&](std::size_t i, const ir::Setplay& sp, Panel& panel) {
    if (i != current) {
      if (current != static_cast<std::size_t>(-1)) out += "</section>\n";
      current = i;
      out += fmt::format("<section class=\"setplay\">\n<h2>{}</h2>\n", xml(sp.name));
      if (sp.comment) out += fmt::format("<p>{}</p>\n", xml(sp.comment->text));
    }
    out += "<figure>\n" + panel.draw(0, false) + "</figure>\n";
  });
  if (current != static_cast<std::size_t>(-1)) out += "</section>\n";
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace setplay
