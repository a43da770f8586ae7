// Layout: each step is one panel (an <svg> element of its own), a header of
// three text lines, the field, then the notes. Field coordinates map to the
// panel by a uniform scale, y unflipped: the language's y < 0 (our left) is
// drawn at the top, as the 2D monitor shows it, with our goal on the left.
#include "setplay/backends/svg_field_writer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "field_scene.hpp"
#include "label_placer.hpp"
#include "overload.hpp"
#include "setplay/backends/markup_text.hpp"
#include "setplay/ir/number_format.hpp"
#include "setplay/ir/play_mode.hpp"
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
constexpr std::size_t kMaxLabels = 300;  // per panel
constexpr std::string_view kFont = "font-family=\"Helvetica,Arial,sans-serif\"";

std::string num(double v) {
  std::string s = fmt::format("{:.2f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string xml(std::string_view text) { return markup_text(text); }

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

// The box around `s`, cut to `clip`: a sector counts as its whole disc.
geometry::Rect bounds(const geometry::Shape& s, const geometry::Rect& clip) {
  geometry::Rect b = ir::visit(
      Overload{[&](const geometry::Polygon& p) {
                 geometry::Rect r{p.vertices.front(), p.vertices.front()};
                 for (Vec2 v : p.vertices) {
                   r.min = {std::min(r.min.x, v.x), std::min(r.min.y, v.y)};
                   r.max = {std::max(r.max.x, v.x), std::max(r.max.y, v.y)};
                 }
                 return r;
               },
               [&](const geometry::Arc& a) {
                 if (a.radius_large < 0) return clip;
                 if (a.angle_span >= 360) return geometry::expanded(geometry::Rect{a.centre, a.centre}, a.radius_large);
                 // A sector: its inner and outer edges, every 5 degrees.
                 geometry::Rect r{a.centre, a.centre};
                 auto grow = [&](double radius, double degrees) {
                   const double t = degrees * std::numbers::pi / 180;
                   const Vec2 v{a.centre.x + radius * std::cos(t), a.centre.y + radius * std::sin(t)};
                   r.min = {std::min(r.min.x, v.x), std::min(r.min.y, v.y)};
                   r.max = {std::max(r.max.x, v.x), std::max(r.max.y, v.y)};
                 };
                 if (a.radius_small > 0) r = geometry::Rect{{1e300, 1e300}, {-1e300, -1e300}};
                 for (double radius : {a.radius_small, a.radius_large}) {
                   for (double d = 0; d < a.angle_span; d += 5) grow(radius, a.angle_begin + d);
                   grow(radius, a.angle_begin + a.angle_span);
                 }
                 return r;
               },
               [&](const geometry::Plane&) { return clip; }, [](const Vec2& v) { return geometry::Rect{v, v}; }},
      s);
  b.min = {std::clamp(b.min.x, clip.min.x, clip.max.x), std::clamp(b.min.y, clip.min.y, clip.max.y)};
  b.max = {std::clamp(b.max.x, clip.min.x, clip.max.x), std::clamp(b.max.y, clip.min.y, clip.max.y)};
  return b;
}

class Panel {
 public:
  // A thumbnail (the playbook index) is the whole field with its markers
  // only: no header, labels or notes.
  Panel(const ir::Setplay& sp, const field::Scene& scene, const geometry::LeagueProfile& league, const FieldDrawOptions& o,
        std::string id, bool thumbnail = false)
      : sp_(sp), scene_(scene), league_(league), id_(std::move(id)), thumbnail_(thumbnail) {
    if (thumbnail_) header_ = 0;
    margin_ = std::max(0.05 * league.field_length, league.outside_margin);
    full_ = geometry::expanded(geometry::field_rect(league), margin_);
    view_ = o.full_field || thumbnail_ ? full_ : zoomed();
    scale_ = o.field_width_px / (view_.max.x - view_.min.x);
    field_h_ = (view_.max.y - view_.min.y) * scale_;
    width_ = o.field_width_px + 2 * kPad;
    if (!thumbnail_) place_labels();
    if (!thumbnail_ && !scene.opponents_listed.empty()) {
      std::string line = "opponents:";
      for (const std::string& who : scene.opponents_listed) line += (line.size() > 10 ? "; " : " ") + who;
      legend_.push_back(std::move(line));
    }
    const std::size_t lines = thumbnail_ ? 0 : legend_.size() + scene.notes.size();
    height_ = kPad + header_ + field_h_ + static_cast<double>(lines) * kNoteLine + kPad;
  }

  double height() const { return height_; }

  // The field lines alone, framed without the header and notes.
  FieldSurface surface() {
    out_.clear();
    view_clip();
    field_lines();
    FieldSurface s;
    s.elements = std::move(out_);
    s.width = width_;
    s.height = field_h_ + 2 * kPad;
    s.view_box = fmt::format("0 {} {} {}", num(header_), num(s.width), num(s.height));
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
    view_clip();
    if (!thumbnail_) {
      header();
      inset();
    }
    field_lines();
    regions();
    trails();
    arrows();
    opponents();
    players();
    ball();
    labels();
    if (!thumbnail_) notes();
    out_ += "</svg>\n";
    return out_;
  }

 private:
  // The markings are clipped to the view (a zoomed panel cuts them at its edge).
  void view_clip() {
    out_ += fmt::format("<clipPath id=\"{}-view\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n", id_,
                        num(kPad), num(kPad + header_), num(width_ - 2 * kPad), num(field_h_));
  }

  double px(double x) const { return kPad + (x - view_.min.x) * scale_; }
  double py(double y) const { return kPad + header_ + (y - view_.min.y) * scale_; }

  // The part of the field the step uses: the box around its players, their
  // trails, arrows, ball and regions (cut to the surface), with a margin,
  // grown to a penalty box at least and to the whole field's proportions,
  // and kept inside the whole field's view.
  geometry::Rect zoomed() const {
    const geometry::Rect surface = geometry::surface_rect(league_);
    std::optional<geometry::Rect> box;
    auto add = [&](Vec2 v) {
      v = {std::clamp(v.x, surface.min.x, surface.max.x), std::clamp(v.y, surface.min.y, surface.max.y)};
      if (!box) box = geometry::Rect{v, v};
      box->min = {std::min(box->min.x, v.x), std::min(box->min.y, v.y)};
      box->max = {std::max(box->max.x, v.x), std::max(box->max.y, v.y)};
    };
    for (const field::PlacedPlayer& p : scene_.players) {
      add(p.at);
      if (p.came_from) add(*p.came_from);
    }
    for (const field::Arrow& a : scene_.arrows) {
      add(a.from);
      add(a.to);
    }
    if (scene_.ball) add(*scene_.ball);
    for (const field::PlacedOpponent& o : scene_.opponents) add(o.at);
    for (const field::DrawnRegion& r : scene_.regions) {
      const geometry::Rect b = bounds(r.shape, surface);
      add(b.min);
      add(b.max);
    }
    if (!box) return full_;
    const double m = 0.04 * league_.field_length;
    geometry::Rect v = geometry::expanded(*box, m);
    const double aspect = (full_.max.y - full_.min.y) / (full_.max.x - full_.min.x);
    double w = std::max(v.max.x - v.min.x, league_.penalty_box_depth + 2 * m);
    double h = std::max(v.max.y - v.min.y, league_.penalty_box_width + 2 * m);
    w = std::max(w, h / aspect);
    h = w * aspect;
    // Zooming in by less than a seventh is not worth an inset.
    if (w >= 0.85 * (full_.max.x - full_.min.x)) return full_;
    const Vec2 c{(v.min.x + v.max.x) / 2, (v.min.y + v.max.y) / 2};
    const double x0 = std::clamp(c.x - w / 2, full_.min.x, full_.max.x - w);
    const double y0 = std::clamp(c.y - h / 2, full_.min.y, full_.max.y - h);
    return geometry::Rect{{x0, y0}, {x0 + w, y0 + h}};
  }

  bool zoomed_in() const { return view_.max.x - view_.min.x < full_.max.x - full_.min.x - 1e-9; }

  // The whole field, small, at the header's right, the view outlined on it.
  void inset() {
    if (!zoomed_in()) return;
    const double h = kHeader - 6, s = h / (full_.max.y - full_.min.y), w = (full_.max.x - full_.min.x) * s;
    const double x0 = width_ - kPad - w, y0 = kPad;
    auto ix = [&](double x) { return x0 + (x - full_.min.x) * s; };
    auto iy = [&](double y) { return y0 + (y - full_.min.y) * s; };
    const double L = league_.field_length, W = league_.field_width;
    out_ += "<g class=\"inset\">\n";
    out_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#3d8b3d\"/>\n", num(x0), num(y0), num(w),
                        num(h));
    out_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#ffffff\" "
                        "stroke-width=\"0.75\"/>\n",
                        num(ix(-L / 2)), num(iy(-W / 2)), num(L * s), num(W * s));
    out_ += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#ffffff\" stroke-width=\"0.75\"/>\n",
                        num(ix(0)), num(iy(-W / 2)), num(ix(0)), num(iy(W / 2)));
    out_ += fmt::format("<rect class=\"inset-view\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" "
                        "fill-opacity=\"0.25\" stroke=\"#ffd700\" stroke-width=\"1.5\"/>\n",
                        num(ix(view_.min.x)), num(iy(view_.min.y)), num((view_.max.x - view_.min.x) * s),
                        num((view_.max.y - view_.min.y) * s));
    out_ += "</g>\n";
  }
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

  // Every marking of the league's field, each element classed by what it is
  // (tests check them against the profile's numbers).
  void field_lines() {
    const double L = league_.field_length, W = league_.field_width;
    const Vec2 lo = view_.min, hi = view_.max;
    out_ += fmt::format("<rect class=\"surface\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#3d8b3d\"/>\n",
                        num(px(lo.x)), num(py(lo.y)), num((hi.x - lo.x) * scale_), num((hi.y - lo.y) * scale_));
    out_ += fmt::format("<g class=\"markings\" fill=\"none\" stroke=\"#ffffff\" stroke-width=\"1.5\" clip-path=\"url(#{}-view)\">\n",
                        id_);
    rect({-L / 2, -W / 2}, {L / 2, W / 2}, " class=\"touch-lines\"");
    out_ += fmt::format("<line class=\"halfway-line\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", num(px(0)),
                        num(py(-W / 2)), num(px(0)), num(py(W / 2)));
    out_ += fmt::format("<circle class=\"centre-circle\" cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n", num(px(0)), num(py(0)),
                        num(league_.centre_circle_radius * scale_));
    for (double side : {-1.0, 1.0}) {
      // `side` is -1 for our half, +1 for theirs; `in` points into the field.
      const double line = side * L / 2, in = -side;
      auto box = [&](double depth, double width, std::string_view cls) {
        if (depth <= 0 || width <= 0) return;
        rect({line, -width / 2}, {line + in * depth, width / 2}, fmt::format(" class=\"{}\"", cls));
      };
      box(league_.penalty_box_depth, league_.penalty_box_width, "penalty-box");
      box(league_.goal_area_depth, league_.goal_area_width, "goal-area");
      const double goal_depth = 0.02 * L, gw = league_.goal_width / 2;
      rect({line, -gw}, {line - in * goal_depth, gw}, " class=\"goal\" fill=\"#dddddd\"");
      if (league_.penalty_spot_distance > 0) {
        const Vec2 spot{line + in * league_.penalty_spot_distance, 0};
        out_ += fmt::format("<circle class=\"penalty-spot\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#ffffff\" stroke=\"none\"/>\n",
                            num(px(spot.x)), num(py(spot.y)), num(std::max(1.5, 0.15 * scale_)));
        // The arc is the part of the circle around the spot outside the box.
        const double r = league_.penalty_arc_radius, beyond = league_.penalty_box_depth - league_.penalty_spot_distance;
        if (r > beyond && beyond >= 0) {
          const double half = std::acos(beyond / r) * 180 / std::numbers::pi, towards = side < 0 ? 0.0 : 180.0;
          const Vec2 a = polar(spot, r, towards - half), b = polar(spot, r, towards + half);
          out_ += fmt::format("<path class=\"penalty-arc\" data-r=\"{}\" d=\"M{} A{},{} 0 0,1 {}\"/>\n", num(r * scale_),
                              at(a), num(r * scale_), num(r * scale_), at(b));
        }
      }
      const double c = league_.corner_arc_radius;
      if (c > 0) {
        for (double edge : {-1.0, 1.0}) {
          // From the goal line to the touch line, inside the field.
          const Vec2 a{line, edge * (W / 2 - c)}, b{line + in * c, edge * W / 2};
          const int sweep = (side * edge > 0) ? 0 : 1;
          out_ += fmt::format("<path class=\"corner-arc\" data-r=\"{}\" d=\"M{} A{},{} 0 0,{} {}\"/>\n", num(c * scale_),
                              at(a), num(c * scale_), num(c * scale_), sweep, at(b));
        }
      }
    }
    out_ += "</g>\n";
    out_ += fmt::format("<circle class=\"centre-spot\" cx=\"{}\" cy=\"{}\" r=\"2\" fill=\"#ffffff\"/>\n", num(px(0)),
                        num(py(0)));
  }

  void rect(Vec2 a, Vec2 b, std::string_view attrs) {
    out_ += fmt::format("<rect{} x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>\n", attrs, num(px(std::min(a.x, b.x))),
                        num(py(std::min(a.y, b.y))), num(std::abs(b.x - a.x) * scale_), num(std::abs(b.y - a.y) * scale_));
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
                                 return fmt::format("M{} L{} L{} L{} Z", at(full_.min), at({full_.max.x, full_.min.y}),
                                                    at(full_.max), at({full_.min.x, full_.max.y}));
                               },
                               [&](const Vec2& v) { return "M" + at(v) + " Z"; }},
                      s);
  }

  void regions() {
    if (scene_.regions.empty()) return;
    out_ += fmt::format("<g clip-path=\"url(#{}-view)\">\n", id_);
    for (const field::DrawnRegion& r : scene_.regions) {
      std::string_view fill = r.use == RegionUse::position ? "#4a90d9" : r.use == RegionUse::action ? "#f5a623" : "#b36ae2";
      std::string dash = r.use == RegionUse::condition || r.estimated ? " stroke-dasharray=\"6,4\"" : "";
      out_ += fmt::format("<path d=\"{}\" fill=\"{}\" fill-opacity=\"0.3\" fill-rule=\"evenodd\" stroke=\"{}\" "
                          "stroke-width=\"1.5\"{}><title>{}</title></path>\n",
                          shape_path(r.shape), fill, fill, dash, xml(r.label));
    }
    out_ += "</g>\n";
  }

  double player_radius() const { return std::clamp(1.1 * scale_, thumbnail_ ? 3.0 : 6.0, 9.0); }

  // A faint line from where the previous step left a player to where it is
  // now, and a hollow ghost of it there.
  void trails() {
    for (const field::PlacedPlayer& p : scene_.players) {
      if (!p.came_from) continue;
      const Vec2 a{px(p.came_from->x), py(p.came_from->y)}, b{px(p.at.x), py(p.at.y)};
      out_ += fmt::format("<g class=\"trail\" stroke=\"#ffffff\" stroke-opacity=\"0.45\" fill=\"none\"><title>{} came from ({}, {})</title>"
                          "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" stroke-dasharray=\"2,2\"/>"
                          "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke-width=\"3\" stroke-linecap=\"round\"/></g>\n",
                          xml(p.name), ir::format_number(p.came_from->x), ir::format_number(p.came_from->y), num(a.x),
                          num(a.y), num(player_radius() * 0.7), num(a.x), num(a.y), num(b.x), num(b.y));
    }
  }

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
    }
  }

  // Where the ball is drawn, in pixels: at a player's feet rather than
  // hidden under the marker.
  Vec2 ball_at() const {
    double x = px(scene_.ball->x), y = py(scene_.ball->y);
    for (const field::PlacedPlayer& p : scene_.players) {
      if (geometry::distance({px(p.at.x), py(p.at.y)}, {x, y}) < player_radius()) {
        x += player_radius() * 0.8;
        y += player_radius() * 0.8;
        break;
      }
    }
    return {x, y};
  }

  double ball_radius() const { return std::max(3.5, 0.6 * scale_); }

  void ball() {
    if (!scene_.ball) return;
    const auto [x, y] = ball_at();
    out_ += fmt::format("<circle class=\"ball\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#ffffff\" stroke=\"#000000\" "
                        "stroke-width=\"1\" stroke-dasharray=\"2,1\"><title>ball (estimated)</title></circle>\n",
                        num(x), num(y), num(ball_radius()));
  }

  void opponents() {
    for (const field::PlacedOpponent& o : scene_.opponents) {
      out_ += fmt::format("<circle class=\"opponent\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#c62828\" stroke=\"#ffffff\" "
                          "stroke-width=\"1.5\"><title>{} (as the condition places it)</title></circle>\n",
                          num(px(o.at.x)), num(py(o.at.y)), num(opponent_radius()), xml(o.name));
    }
  }

  double opponent_radius() const { return 0.8 * player_radius(); }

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
    }
  }

  // Where every label goes, before anything is drawn (the legend it may
  // need sets the panel's height): the players' names first, then the
  // arrows' and the regions'. A label with no room near its anchor gets a
  // short key there instead, and the legend under the field says what the
  // key stands for.
  void place_labels() {
    // The placer compares every label with those before it: past a few
    // hundred (no panel a person reads has that many) the markers' tooltips
    // name them instead, so that a huge step still draws in linear time.
    const std::size_t count = scene_.players.size() + scene_.opponents.size() + scene_.arrows.size() + scene_.regions.size();
    if (count > kMaxLabels) {
      legend_.push_back(fmt::format("{} labels, too many to place: the markers' tooltips name the players", count));
      return;
    }
    field::LabelPlacer placer({kPad, kPad + header_, width_ - kPad, kPad + header_ + field_h_});
    const double r = player_radius();
    for (const field::PlacedPlayer& p : scene_.players) {
      const double e = r + (p.lead ? 5.5 : 1);
      placer.block({px(p.at.x) - e, py(p.at.y) - e, px(p.at.x) + e, py(p.at.y) + e});
    }
    if (scene_.ball) {
      const Vec2 b = ball_at();
      const double e = ball_radius() + 1;
      placer.block({b.x - e, b.y - e, b.x + e, b.y + e});
    }
    for (const field::PlacedOpponent& o : scene_.opponents) {
      const double e = opponent_radius() + 1;
      placer.block({px(o.at.x) - e, py(o.at.y) - e, px(o.at.x) + e, py(o.at.y) + e});
    }
    auto add = [&](Vec2 anchor, double clearance, std::string text, double size, bool bold, std::string_view style,
                   std::string_view key_prefix) {
      if (auto placed = placer.place(anchor, clearance, text, size, bold)) {
        labels_.push_back({*placed, anchor, std::move(text), size, bold, std::string(style)});
        return;
      }
      std::string key = fmt::format("{}{}", key_prefix, legend_.size() + 1);
      auto placed = placer.place(anchor, clearance, key, size, bold);
      legend_.push_back(key + " = " + text + (placed ? "" : " (no room to mark it)"));
      if (placed) labels_.push_back({*placed, anchor, std::move(key), size, bold, std::string(style)});
    };
    constexpr std::string_view kPlayerStyle =
        "font-size=\"12\" font-weight=\"bold\" fill=\"#ffffff\" stroke=\"#1f3f1f\" stroke-width=\"3\" paint-order=\"stroke\"";
    constexpr std::string_view kArrowStyle =
        "font-size=\"10\" fill=\"#ffffff\" stroke=\"#1f3f1f\" stroke-width=\"2.5\" paint-order=\"stroke\"";
    constexpr std::string_view kRegionStyle =
        "font-size=\"11\" fill=\"#1a1a1a\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"";
    for (const field::PlacedPlayer& p : scene_.players) {
      add({px(p.at.x), py(p.at.y)}, r + (p.lead ? 6.5 : 2),
          p.name + (p.lead ? " (lead)" : "") + (p.estimated ? " ~" : ""), 12, true, kPlayerStyle, "P");
    }
    constexpr std::string_view kOpponentStyle =
        "font-size=\"11\" font-weight=\"bold\" fill=\"#ffffff\" stroke=\"#7f1010\" stroke-width=\"3\" paint-order=\"stroke\"";
    std::vector<std::string> named;  // one label for the markers of `any opp`
    for (const field::PlacedOpponent& o : scene_.opponents) {
      if (std::find(named.begin(), named.end(), o.name) != named.end()) continue;
      named.push_back(o.name);
      add({px(o.at.x), py(o.at.y)}, opponent_radius() + 2, o.name, 11, true, kOpponentStyle, "O");
    }
    for (const field::Arrow& a : scene_.arrows) {
      if (a.label.empty()) continue;
      add({(px(a.from.x) + px(a.to.x)) / 2, (py(a.from.y) + py(a.to.y)) / 2}, 2, a.label, 10, false, kArrowStyle, "A");
    }
    for (const field::DrawnRegion& reg : scene_.regions) {
      Vec2 c = geometry::centre(reg.shape);
      // Keep labels of huge or unbounded regions in view.
      c.x = std::clamp(c.x, view_.min.x, view_.max.x);
      c.y = std::clamp(c.y, view_.min.y, view_.max.y);
      add({px(c.x), py(c.y)}, 0, reg.label + (reg.estimated ? " (est.)" : ""), 11, false, kRegionStyle, "R");
    }
  }

  void labels() {
    for (const Label& l : labels_) {
      if (!l.placed.far) continue;
      // The leader runs from the anchor to the nearest point of the box.
      const double x = std::clamp(l.anchor.x, l.placed.box.x0, l.placed.box.x1);
      const double y = std::clamp(l.anchor.y, l.placed.box.y0, l.placed.box.y1);
      out_ += fmt::format("<line class=\"leader\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#ffffff\" "
                          "stroke-opacity=\"0.8\" stroke-width=\"1\"/>\n",
                          num(l.anchor.x), num(l.anchor.y), num(x), num(y));
    }
    for (const Label& l : labels_) {
      out_ += fmt::format("<text class=\"label\" x=\"{}\" y=\"{}\" {} {}>{}</text>\n", num(l.placed.x),
                          num(l.placed.baseline), kFont, l.style, xml(l.text));
    }
  }

  void notes() {
    double y = kPad + header_ + field_h_ + kNoteLine - 3;
    for (const std::string& n : legend_) {
      text(kPad, y, n, "class=\"legend\" font-size=\"11\" fill=\"#1a1a1a\"");
      y += kNoteLine;
    }
    for (const std::string& n : scene_.notes) {
      text(kPad, y, "\u2022 " + n, "font-size=\"11\" fill=\"#7a4a00\"");
      y += kNoteLine;
    }
  }

  const ir::Setplay& sp_;
  const field::Scene& scene_;
  const geometry::LeagueProfile& league_;
  std::string id_;
  bool thumbnail_ = false;
  double header_ = kHeader;
  double margin_ = 0, scale_ = 1, field_h_ = 0, width_ = 0, height_ = 0;
  geometry::Rect full_, view_;  // in field coordinates: the whole field with a margin, what this panel shows
  struct Label {
    field::PlacedLabel placed;
    Vec2 anchor;  // in pixels
    std::string text;
    double size;
    bool bold;
    std::string style;
  };
  std::vector<Label> labels_;
  std::vector<std::string> legend_;  // "R1 = our_penalty_box": keys of labels with no room
  std::string out_;
};

// What the scenes of setplay `index` left out, each source element once.
void add_to_report(std::size_t index, const std::vector<field::Scene>& scenes, FieldDrawReport& report) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const field::Scene& scene : scenes) {
    report.drawn += scene.players.size() + scene.regions.size() + scene.arrows.size();
    for (const field::Clipped& c : scene.clipped) {
      if (seen.insert({c.range.begin, c.range.end}).second) report.clipped.push_back({index, c.what, c.range});
    }
  }
}

// Every panel of the playbook, in order: setplays, then steps as written.
template <class F>
void each_panel(const ir::Playbook& playbook, const FieldDrawOptions& options, FieldDrawReport* report, F&& f) {
  const geometry::LeagueProfile& league = geometry::profile(options.league);
  for (std::size_t i = 0; i < playbook.setplays.size(); ++i) {
    const ir::Setplay& sp = playbook.setplays[i];
    const auto scenes = field::build_scenes(sp, league);
    if (report) add_to_report(i, scenes, *report);
    for (std::size_t j = 0; j < scenes.size(); ++j) {
      Panel panel(sp, scenes[j], league, options, fmt::format("spf-sp{}-s{}", i, j));
      f(i, sp, panel);
    }
  }
}

// The play modes step 0's condition names (`playm`, among its conjuncts).
void play_modes(const ir::Condition& c, std::vector<std::string>& out) {
  if (const auto* m = std::get_if<ir::CondPlayMode>(&c.value)) out.emplace_back(ir::name(m->mode));
  if (const auto* a = std::get_if<ir::CondAnd>(&c.value)) {
    for (const ir::Condition& o : a->operands) play_modes(o, out);
  }
  if (const auto* o = std::get_if<ir::CondOr>(&c.value)) {
    for (const ir::Condition& x : o->operands) play_modes(x, out);
  }
}

// The playbook at a glance: a card per setplay, linking to its section, with
// its first step on the field (step 0, else the first written), its play
// mode and its number of steps.
std::string playbook_index(const ir::Playbook& playbook, const FieldDrawOptions& options) {
  const geometry::LeagueProfile& league = geometry::profile(options.league);
  FieldDrawOptions small = options;
  small.field_width_px = 300;
  std::string out = "<nav class=\"index\">\n<h2>Setplays</h2>\n";
  for (std::size_t i = 0; i < playbook.setplays.size(); ++i) {
    const ir::Setplay& sp = playbook.setplays[i];
    out += fmt::format("<a class=\"card\" href=\"#setplay-{}\">\n<span class=\"name\">{}</span>\n", i, xml(sp.name));
    const auto scenes = field::build_scenes(sp, league);
    std::size_t first = 0;
    for (std::size_t j = 0; j < sp.steps.size(); ++j) {
      if (sp.steps[j].id.value == 0) first = j;
    }
    std::vector<std::string> modes;
    if (!sp.steps.empty() && sp.steps[first].condition) play_modes(*sp.steps[first].condition, modes);
    std::string mode;
    for (const std::string& m : modes) mode += (mode.empty() ? "" : ", ") + m;
    out += fmt::format("<span class=\"facts\">{} \u00b7 {} step{}</span>\n", mode.empty() ? "any play mode" : xml(mode),
                       sp.steps.size(), sp.steps.size() == 1 ? "" : "s");
    if (!scenes.empty()) {
      Panel panel(sp, scenes[first], league, small, fmt::format("spf-thumb{}", i), true);
      out += panel.draw(0, false);
    }
    out += "</a>\n";
  }
  return out + "</nav>\n";
}

}  // namespace

// The replay draws the whole pitch: a surface has no scene to zoom onto.
FieldSurface draw_field_surface(const FieldDrawOptions& options) {
  const field::Scene no_scene;
  const ir::Setplay no_setplay;
  FieldDrawOptions whole = options;
  whole.full_field = true;
  return Panel(no_setplay, no_scene, geometry::profile(options.league), whole, "spf-surface").surface();
}

std::string write_field_svg(const ir::Playbook& playbook, const FieldDrawOptions& options, FieldDrawReport* report) {
  std::string body;
  double y = 0;
  each_panel(playbook, options, report, [&](std::size_t, const ir::Setplay&, Panel& panel) {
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
                             std::string_view state_diagram_svg, FieldDrawReport* report) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += fmt::format("<title>{}</title>\n", xml(title));
  out += "<style>\n"
         "body { font-family: Helvetica, Arial, sans-serif; margin: 16px; color: #1a1a1a; }\n"
         "section.diagram svg { max-width: 100%; height: auto; }\n"
         "figure { margin: 0 0 18px 0; }\n"
         ".legend span { display: inline-block; margin-right: 14px; }\n"
         ".swatch { display: inline-block; width: 14px; height: 10px; margin-right: 4px; vertical-align: middle; }\n"
         "nav.index { display: flex; flex-wrap: wrap; gap: 12px; margin-bottom: 18px; }\n"
         "nav.index h2 { flex-basis: 100%; margin: 0; }\n"
         "nav.index a.card { display: flex; flex-direction: column; width: 320px; padding: 6px; border: 1px solid #cccccc; "
         "border-radius: 6px; color: inherit; text-decoration: none; }\n"
         "nav.index a.card:hover { border-color: #1f5fbf; }\n"
         "nav.index .name { font-weight: bold; }\n"
         "nav.index .facts { font-size: 13px; color: #444444; margin-bottom: 4px; }\n"
         "nav.index svg { width: 100%; height: auto; }\n"
         "</style>\n</head>\n<body>\n";
  out += fmt::format("<h1>{}</h1>\n", xml(title));
  out += fmt::format("<p class=\"legend\">League: {}. ", xml(geometry::profile(options.league).name));
  for (ArrowKind k : kArrowKinds) {
    out += fmt::format("<span><span class=\"swatch\" style=\"background:{}\"></span>{}</span>", arrow_colour(k),
                       arrow_name(k));
  }
  out += "<span>gold ring: lead player</span><span>dashed: estimated or dynamic</span></p>\n";
  out += "<svg width=\"0\" height=\"0\" style=\"position:absolute\" aria-hidden=\"true\">\n" + marker_defs() + "</svg>\n";
  out += playbook_index(playbook, options);
  if (!state_diagram_svg.empty()) {
    auto start = state_diagram_svg.find("<svg");
    out += "<section class=\"diagram\">\n<h2>State diagram</h2>\n";
    out += state_diagram_svg.substr(start == std::string_view::npos ? 0 : start);
    out += "</section>\n";
  }
  std::size_t current = static_cast<std::size_t>(-1);
  each_panel(playbook, options, report, [&](std::size_t i, const ir::Setplay& sp, Panel& panel) {
    if (i != current) {
      if (current != static_cast<std::size_t>(-1)) out += "</section>\n";
      current = i;
      out += fmt::format("<section class=\"setplay\" id=\"setplay-{}\">\n<h2>{}</h2>\n", i, xml(sp.name));
      if (sp.comment) out += fmt::format("<p>{}</p>\n", xml(sp.comment->text));
    }
    out += "<figure>\n" + panel.draw(0, false) + "</figure>\n";
  });
  if (current != static_cast<std::size_t>(-1)) out += "</section>\n";
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace setplay
