// Greedy placement of the field drawings' labels: each label goes to the
// first spot near its anchor, tried ring by ring in eight directions, whose
// box meets no label placed before it and no obstacle (a player marker), and
// lies inside the drawing area. Boxes come from a fixed estimate of the sans
// font's metrics (text_box); the tests measure the SVG with the same estimate.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "setplay/geometry/shape.hpp"

namespace setplay::field {

struct LabelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

bool overlap(const LabelBox& a, const LabelBox& b);

// The box of `text` set at font size `size` with its start at x and baseline
// at y: wide enough for DejaVu Sans (what Chromium picks for Helvetica here),
// the widest of the usual sans fonts; its ascent and descent above and below.
LabelBox text_box(double x, double baseline, std::string_view text, double size, bool bold);

struct PlacedLabel {
  double x = 0, baseline = 0;  // text-anchor start
  LabelBox box;
  bool far = false;  // away from its anchor: draw a leader line
};

class LabelPlacer {
 public:
  explicit LabelPlacer(LabelBox area) : area_(area) {}

  void block(const LabelBox& obstacle) { taken_.push_back(obstacle); }

  // Room for `text` near `anchor`, at least `clearance` pixels from it, or
  // nothing when every spot within reach is taken. A placed label blocks
  // the later ones.
  std::optional<PlacedLabel> place(geometry::Vec2 anchor, double clearance, std::string_view text, double size, bool bold);

 private:
  bool free(const LabelBox& b) const;

  LabelBox area_;
  std::vector<LabelBox> taken_;
};

}  // namespace setplay::field
