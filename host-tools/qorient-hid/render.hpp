// Drawings of an orientation: a wireframe cube and axes through look_at + perspective, rasterised to characters
// (the --view terminal frame) or written as SVG (--svg); an SVG plot of the stream over time (--plot).
#ifndef QORIENT_HID_TOOL_RENDER_HPP
#define QORIENT_HID_TOOL_RENDER_HPP

#include <array>
#include <string>
#include <vector>

#include "engine.hpp"

namespace qorient_hid {

struct segment {
  double x0, y0, x1, y1;  // normalised device coordinates, x right, y up, in [-1, 1]
  char kind;              // 'c' cube edge, 'x' 'y' 'z' axes
  bool front;             // edge of a face turned towards the camera (drawn solid)
};

// Projects the unit cube [-1, 1]^3 (and its body axes) turned by q, camera at (0, 0, 5) looking at the origin,
// 35 degree vertical field of view, aspect width/height.
[[nodiscard]] std::vector<segment> project_cube(const quatd& q, double aspect);

// A text frame: cols x rows characters, one string per row, with `side` lines printed beside it.
[[nodiscard]] std::vector<std::string> draw_frame(const quatd& q, int cols, int rows,
                                                  const std::vector<std::string>& side);

[[nodiscard]] std::string svg_view(const quatd& q, const std::string& caption);

struct plot_point {
  double t;
  quatd q;
  std::array<double, 3> euler_deg;
};
[[nodiscard]] std::string svg_plot(const std::vector<plot_point>& pts, const std::string& euler_seq,
                                   const std::string& title);

}  // namespace qorient_hid

#endif
