#include "setplay/geometry/shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace setplay::geometry {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

Vec2 unit(double degrees) { return {std::cos(degrees * kDegToRad), std::sin(degrees * kDegToRad)}; }

double direction(Vec2 v) { return std::atan2(v.y, v.x) * kRadToDeg; }

bool unbounded(const Arc& a) { return a.radius_large < 0; }

bool empty(const Arc& a) { return !unbounded(a) && a.radius_large < a.radius_small - kTolerance; }

bool full_turn(const Arc& a) { return a.angle_span >= 360.0 - kTolerance; }

bool empty(const Rect& r) { return r.min.x > r.max.x || r.min.y > r.max.y; }

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 <= 0) return distance(p, a);
  const double t = std::clamp(dot(p - a, d) / len2, 0.0, 1.0);
  return distance(p, a + t * d);
}

// Whether two closed segments come within kTolerance of each other.
bool segments_touch(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = cross(d - c, a - c);
  const double o2 = cross(d - c, b - c);
  const double o3 = cross(b - a, c - a);
  const double o4 = cross(b - a, d - a);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  const double m = std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                             point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
  return m <= kTolerance;
}

// Whether the circle arc of `radius` about `centre` over [begin, begin + span]
// meets the closed segment ab.
bool arc_meets_segment(Vec2 centre, double radius, double begin, double span, Vec2 a, Vec2 b) {
  const auto on_arc = [&](Vec2 p) {
    return std::abs(distance(p, centre) - radius) <= kTolerance &&
           (radius <= kTolerance || angle_in_span(direction(p - centre), begin, span));
  };
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 <= 0) return on_arc(a);
  const Vec2 f = a - centre;
  const double qb = 2 * dot(f, d);
  const double qc = dot(f, f) - radius * radius;
  const double disc = qb * qb - 4 * len2 * qc;
  std::array<double, 2> roots{};
  std::size_t count = 0;
  if (disc < 0) {
    // Possibly tangent within tolerance: try the point nearest the centre.
    roots[count++] = -qb / (2 * len2);
  } else {
    const double s = std::sqrt(disc);
    roots[count++] = (-qb - s) / (2 * len2);
    roots[count++] = (-qb + s) / (2 * len2);
  }
  const double t_tol = kTolerance / std::sqrt(len2);
  for (std::size_t i = 0; i < count; ++i) {
    const double t = roots.at(i);
    if (t < -t_tol || t > 1 + t_tol) continue;
    if (on_arc(a + std::clamp(t, 0.0, 1.0) * d)) return true;
  }
  return false;
}

std::array<Vec2, 4> corners(const Rect& r) {
  return {Vec2{r.min.x, r.min.y}, Vec2{r.max.x, r.min.y}, Vec2{r.max.x, r.max.y}, Vec2{r.min.x, r.max.y}};
}

// The two vertices farthest apart, and whether all vertices lie within
// kTolerance of the line through them (a polygon without area).
struct Extent {
  Vec2 a;
  Vec2 b;
  bool flat = false;
};

Extent extent(const std::vector<Vec2>& v) {
  Extent e{v.front(), v.front(), true};
  // Squared distances pick the same pair without a hypot per pair (the
  // engine tests region membership every cycle: docs/performance.md).
  double best2 = -1;
  for (const Vec2& p : v) {
    for (const Vec2& q : v) {
      const Vec2 d = p - q;
      const double d2 = d.x * d.x + d.y * d.y;
      if (d2 > best2) {
        best2 = d2;
        e.a = p;
        e.b = q;
      }
    }
  }
  const double best = std::sqrt(best2);
  if (best <= kTolerance) return e;
  for (const Vec2& p : v) {
    if (std::abs(cross(e.b - e.a, p - e.a)) / best > kTolerance) {
      e.flat = false;
      return e;
    }
  }
  return e;
}

double signed_area(const std::vector<Vec2>& v) {
  double a = 0;
  for (std::size_t i = 0; i < v.size(); ++i) a += cross(v[i], v[(i + 1) % v.size()]);
  return a / 2;
}

bool polygon_contains(const Polygon& poly, Vec2 p) {
  const auto& v = poly.vertices;
  if (v.empty()) return false;
  const Extent e = extent(v);
  if (e.flat) return point_segment_distance(p, e.a, e.b) <= kTolerance;
  const double orientation = signed_area(v) > 0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i];
    const Vec2 b = v[(i + 1) % v.size()];
    const Vec2 d = b - a;
    const double len = std::sqrt(d.x * d.x + d.y * d.y);
    if (len <= kTolerance) continue;
    if (orientation * cross(d, p - a) / len < -kTolerance) return false;
  }
  return true;
}

// The projection of the box onto the axis n, skipping zero components so an
// infinite box does not produce 0 * inf.
std::pair<double, double> project(const Rect& r, Vec2 n) {
  double lo = 0;
  double hi = 0;
  const auto add = [&](double k, double mn, double mx) {
    if (k == 0) return;
    lo += std::min(k * mn, k * mx);
    hi += std::max(k * mn, k * mx);
  };
  add(n.x, r.min.x, r.max.x);
  add(n.y, r.min.y, r.max.y);
  return {lo, hi};
}

bool polygon_intersects(const Polygon& poly, const Rect& box) {
  const auto& v = poly.vertices;
  if (v.empty()) return false;
  std::vector<Vec2> axes = {{1, 0}, {0, 1}};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 d = v[(i + 1) % v.size()] - v[i];
    const double len = length(d);
    if (len > kTolerance) axes.push_back({-d.y / len, d.x / len});
  }
  for (const Vec2& n : axes) {
    double lo = kInf;
    double hi = -kInf;
    for (const Vec2& p : v) {
      lo = std::min(lo, dot(p, n));
      hi = std::max(hi, dot(p, n));
    }
    const auto [blo, bhi] = project(box, n);
    if (hi < blo - kTolerance || bhi < lo - kTolerance) return false;
  }
  return true;
}

bool arc_contains(const Arc& a, Vec2 p) {
  if (empty(a)) return false;
  const double d = distance(p, a.centre);
  if (d < a.radius_small - kTolerance) return false;
  if (!unbounded(a) && d > a.radius_large + kTolerance) return false;
  if (full_turn(a)) return true;
  if (d <= kTolerance) return a.radius_small <= kTolerance;
  const double slack = kTolerance + kTolerance / d * kRadToDeg;
  const double delta = std::fmod(std::fmod(direction(p - a.centre) - a.angle_begin, 360.0) + 360.0, 360.0);
  return delta <= a.angle_span + slack || delta >= 360.0 - slack;
}

bool arc_intersects(Arc a, const Rect& box) {
  if (empty(a)) return false;
  if (unbounded(a)) {
    double far = 0;
    for (const Vec2& c : corners(box)) far = std::max(far, distance(c, a.centre));
    if (a.radius_small > far + kTolerance) return false;
    a.radius_large = std::max(far + 1.0, a.radius_small);
  }
  for (const Vec2& c : corners(box)) {
    if (arc_contains(a, c)) return true;
  }
  // A point of the arc inside the box (the arc may lie wholly inside it).
  const double mid = full_turn(a) ? a.angle_begin : a.angle_begin + a.angle_span / 2;
  if (contains(box, a.centre + a.radius_small * unit(mid))) return true;
  // Otherwise their boundaries must cross.
  const auto box_corners = corners(box);
  const double span = full_turn(a) ? 360.0 : a.angle_span;
  for (std::size_t i = 0; i < box_corners.size(); ++i) {
    const Vec2 p = box_corners.at(i);
    const Vec2 q = box_corners.at((i + 1) % box_corners.size());
    if (arc_meets_segment(a.centre, a.radius_large, a.angle_begin, span, p, q)) return true;
    if (a.radius_small > kTolerance && arc_meets_segment(a.centre, a.radius_small, a.angle_begin, span, p, q)) {
      return true;
    }
    if (!full_turn(a)) {
      for (const double edge : {a.angle_begin, a.angle_begin + a.angle_span}) {
        const Vec2 u = unit(edge);
        if (segments_touch(a.centre + a.radius_small * u, a.centre + a.radius_large * u, p, q)) return true;
      }
    }
  }
  return false;
}

// max over the arc of u(phi) . (p - centre).
double arc_reach(const Arc& a, double phi) {
  double m = 1.0;
  if (!full_turn(a) && !angle_in_span(phi, a.angle_begin, a.angle_span)) {
    m = std::max(std::cos((a.angle_begin - phi) * kDegToRad),
                 std::cos((a.angle_begin + a.angle_span - phi) * kDegToRad));
  }
  if (m > 0) return unbounded(a) ? kInf : a.radius_large * m;
  return a.radius_small * m;
}

}  // namespace

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double length(Vec2 a) { return std::hypot(a.x, a.y); }
double distance(Vec2 a, Vec2 b) { return length(a - b); }

Rect make_rect(Vec2 a, Vec2 b) {
  return Rect{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
}

bool contains(const Rect& r, Vec2 p) {
  return p.x >= r.min.x - kTolerance && p.x <= r.max.x + kTolerance && p.y >= r.min.y - kTolerance &&
         p.y <= r.max.y + kTolerance;
}

Rect expanded(const Rect& r, double margin) {
  return Rect{{r.min.x - margin, r.min.y - margin}, {r.max.x + margin, r.max.y + margin}};
}

Vec2 centre(const Rect& r) { return {(r.min.x + r.max.x) / 2, (r.min.y + r.max.y) / 2}; }

Shape make_point(Vec2 p) { return p; }

Shape make_triangle(Vec2 a, Vec2 b, Vec2 c) { return Polygon{{a, b, c}}; }

Shape make_rectangle(Vec2 corner_a, Vec2 corner_b) { return make_rectangle(make_rect(corner_a, corner_b)); }

Shape make_rectangle(const Rect& r) {
  return Polygon{{r.min, Vec2{r.max.x, r.min.y}, r.max, Vec2{r.min.x, r.max.y}}};
}

Shape make_arc(const Arc& arc) { return arc; }

Shape make_plane() { return Plane{}; }

bool contains(const Shape& s, Vec2 p) {
  return std::visit(Overloaded{
                        [&](const Vec2& q) { return distance(p, q) <= kTolerance; },
                        [&](const Arc& a) { return arc_contains(a, p); },
                        [&](const Polygon& poly) { return polygon_contains(poly, p); },
                        [](const Plane&) { return true; },
                    },
                    s);
}

bool intersects(const Shape& s, const Rect& box) {
  if (empty(box)) return false;
  return std::visit(Overloaded{
                        [&](const Vec2& q) { return contains(box, q); },
                        [&](const Arc& a) { return arc_intersects(a, box); },
                        [&](const Polygon& poly) { return polygon_intersects(poly, box); },
                        [](const Plane&) { return true; },
                    },
                    s);
}

Vec2 centre(const Shape& s) {
  return std::visit(Overloaded{
                        [](const Vec2& q) { return q; },
                        [](const Arc& a) {
                          if (full_turn(a)) return a.centre;
                          const double radius =
                              unbounded(a) ? a.radius_small : (a.radius_small + a.radius_large) / 2;
                          return a.centre + radius * unit(a.angle_begin + a.angle_span / 2);
                        },
                        [](const Polygon& poly) {
                          const auto& v = poly.vertices;
                          if (v.empty()) return Vec2{};
                          const double area = signed_area(v);
                          Vec2 sum{};
                          if (extent(v).flat) {
                            for (const Vec2& p : v) sum = sum + p;
                            return (1.0 / static_cast<double>(v.size())) * sum;
                          }
                          for (std::size_t i = 0; i < v.size(); ++i) {
                            const Vec2 a = v[i];
                            const Vec2 b = v[(i + 1) % v.size()];
                            sum = sum + cross(a, b) * (a + b);
                          }
                          return (1.0 / (6.0 * area)) * sum;
                        },
                        [](const Plane&) { return Vec2{}; },
                    },
                    s);
}

std::optional<Rect> bounding_box(const Shape& s) {
  return std::visit(Overloaded{
                        [](const Vec2& q) -> std::optional<Rect> { return Rect{q, q}; },
                        [](const Arc& a) -> std::optional<Rect> {
                          if (empty(a)) return std::nullopt;
                          return Rect{{a.centre.x - arc_reach(a, 180), a.centre.y - arc_reach(a, -90)},
                                      {a.centre.x + arc_reach(a, 0), a.centre.y + arc_reach(a, 90)}};
                        },
                        [](const Polygon& poly) -> std::optional<Rect> {
                          if (poly.vertices.empty()) return std::nullopt;
                          Rect r{{kInf, kInf}, {-kInf, -kInf}};
                          for (const Vec2& p : poly.vertices) {
                            r.min = {std::min(r.min.x, p.x), std::min(r.min.y, p.y)};
                            r.max = {std::max(r.max.x, p.x), std::max(r.max.y, p.y)};
                          }
                          return r;
                        },
                        [](const Plane&) -> std::optional<Rect> {
                          return Rect{{-kInf, -kInf}, {kInf, kInf}};
                        },
                    },
                    s);
}

Vec2 mirror(Vec2 p) { return {p.x, -p.y}; }

Shape mirror(const Shape& s) {
  return std::visit(Overloaded{
                        [](const Vec2& q) -> Shape { return mirror(q); },
                        [](const Arc& a) -> Shape {
                          Arc m = a;
                          m.centre = mirror(a.centre);
                          m.angle_begin = normalize_angle(-(a.angle_begin + a.angle_span));
                          return m;
                        },
                        [](const Polygon& poly) -> Shape {
                          Polygon m = poly;
                          for (Vec2& p : m.vertices) p = mirror(p);
                          return m;
                        },
                        [](const Plane& p) -> Shape { return p; },
                    },
                    s);
}

double normalize_angle(double degrees) {
  double a = std::fmod(degrees, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

bool angle_in_span(double degrees, double begin, double span) {
  if (span >= 360.0 - kTolerance) return true;
  if (span < -kTolerance) return false;
  const double delta = std::fmod(std::fmod(degrees - begin, 360.0) + 360.0, 360.0);
  return delta <= span + kTolerance || delta >= 360.0 - kTolerance;
}

}  // namespace setplay::geometry
