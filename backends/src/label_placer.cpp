#include "label_placer.hpp"

#include <cmath>

namespace setplay::field {

namespace {

// Code points, not bytes: a `·` or `~` is one character wide.
std::size_t characters(std::string_view text) {
  std::size_t n = 0;
  for (unsigned char c : text) n += (c & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

constexpr int kRings = 9;        // how far a label may wander: kRings * kRingStep pixels
constexpr double kRingStep = 12;  // pixels between rings
constexpr double kGap = 1;        // pixels kept free around every box

}  // namespace

bool overlap(const LabelBox& a, const LabelBox& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

LabelBox text_box(double x, double baseline, std::string_view text, double size, bool bold) {
  const double width = static_cast<double>(characters(text)) * size * (bold ? 0.7 : 0.62);
  return {x, baseline - 0.93 * size, x + width, baseline + 0.24 * size};
}

bool LabelPlacer::free(const LabelBox& b) const {
  if (b.x0 < area_.x0 || b.y0 < area_.y0 || b.x1 > area_.x1 || b.y1 > area_.y1) return false;
  const LabelBox padded{b.x0 - kGap, b.y0 - kGap, b.x1 + kGap, b.y1 + kGap};
  for (const LabelBox& t : taken_) {
    if (overlap(padded, t)) return false;
  }
  return true;
}

std::optional<PlacedLabel> LabelPlacer::place(geometry::Vec2 anchor, double clearance, std::string_view text, double size,
                                              bool bold) {
  const LabelBox shape = text_box(0, 0, text, size, bold);
  const double w = shape.x1 - shape.x0, h = shape.y1 - shape.y0;
  // Right, left, then the diagonals and straight above and below: the label
  // of a player reads best beside it.
  constexpr double kDirections[][2] = {{1, -0.6}, {-1, -0.6}, {1, 0.6}, {-1, 0.6}, {0, -1}, {0, 1}, {1, 0}, {-1, 0}};
  for (int ring = 0; ring < kRings; ++ring) {
    const double d = clearance + ring * kRingStep;
    for (const auto& dir : kDirections) {
      // The box's near edge is `d` from the anchor along the direction.
      const double cx = anchor.x + dir[0] * (d + w / 2), cy = anchor.y + dir[1] * (d + h / 2);
      const LabelBox box{cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
      if (!free(box)) continue;
      PlacedLabel out;
      out.x = box.x0;
      out.baseline = box.y0 + 0.93 * size;
      out.box = box;
      out.far = ring > 0;
      taken_.push_back(box);
      return out;
    }
  }
  return std::nullopt;
}

}  // namespace setplay::field
