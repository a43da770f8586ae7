// To-scale field drawings of every step (`setplaytool render`): the league's
// field lines, the regions a step uses, each participant at its position
// labelled with its role, the lead player ringed, and arrows for passes,
// kicks, dribbles, moves and shots. Plain SVG text; docs/pictures.md has the
// legend. Deterministic: the same IR and options give the same bytes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/geometry/league.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

struct FieldDrawOptions {
  geometry::League league = geometry::League::sim2d;
  double field_width_px = 840;  // the drawn surface, margins included
  // Draw the whole field in every panel. By default a panel shows the part
  // its step uses (never less than a penalty box) with an inset of the field.
  bool full_field = false;
};

// What a drawing left out: every element beyond the league's field and its
// outside margin (`render` warns of each), and how many elements were drawn.
struct FieldDrawReport {
  struct Clip {
    std::size_t setplay = 0;  // index into playbook.setplays
    std::string what;         // "`taker` at (52, 34)"
    SourceRange range;        // in the setplay's source
  };
  std::vector<Clip> clipped;  // each source element once, in drawing order
  std::size_t drawn = 0;      // players, regions and arrows drawn, over every panel
};

// One SVG document: a panel per step of every setplay, one under the other.
// `report`, when given, receives what was left out.
std::string write_field_svg(const ir::Playbook& playbook, const FieldDrawOptions& options = {},
                            FieldDrawReport* report = nullptr);

// One HTML page with every panel. `state_diagram_svg` (for instance the
// output of `dot -Tsvg`) is inlined on top when not empty; anything before
// its `<svg` element (XML declaration, doctype) is dropped.
std::string write_field_html(const ir::Playbook& playbook, const FieldDrawOptions& options, std::string_view title,
                             std::string_view state_diagram_svg, FieldDrawReport* report = nullptr);

// The league's field alone, drawn as every panel draws it (lines, goals), as
// SVG elements without the enclosing <svg>: for pages that draw their own
// things on it (simulate's replay). The field point (x, y) is at pixel
// (origin_x + x * scale, origin_y + y * scale); `view_box` frames the field.
struct FieldSurface {
  std::string elements;
  std::string view_box;  // "x y width height"
  double width = 0, height = 0, scale = 1, origin_x = 0, origin_y = 0;
};
FieldSurface draw_field_surface(const FieldDrawOptions& options);

}  // namespace setplay
