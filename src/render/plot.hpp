// Line plots drawn by the Renderer: several series, axes with ticks and labels, grid, title,
// legend, optional log-scale y axis, and the contact phases shaded behind the data. The report
// layer builds a PlotSpec per figure (paper Fig. 3–8, energy, momenta); `biped9 plot` builds
// one from CSV columns.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/color.hpp"
#include "render/font.hpp"
#include "render/image.hpp"
#include "render/painter.hpp"
#include "render/renderer.hpp"
#include "render/ticks.hpp"
#include "render/trajectory.hpp"

namespace biped9::render {

struct Series {
  std::string name;            // legend entry
  std::vector<double> x, y;    // data units, the same length; the line breaks at a non-finite
                               // y (and at y ≤ 0 on a log axis)
  std::optional<Color> color;  // default: kSeriesPalette, by position among the series
};

// A time interval of one contact phase, shaded behind the data (flight is left unshaded).
struct PhaseSpan {
  double x_begin = 0, x_end = 0;
  Phase phase = Phase::flight;
};
// Consecutive rows of the same phase as spans: each from its first row's t to the next
// span's first t (the last to t.back()).
std::vector<PhaseSpan> phase_spans(const std::vector<double>& t, const std::vector<Phase>& phase);

struct PlotSpec {
  std::string title;
  std::string x_label, y_label;  // with units: "t (s)", "angle (rad)"
  std::vector<Series> series;
  bool log_y = false;
  std::vector<PhaseSpan> phases;
  std::optional<AxisRange> x_range;  // default: the data's extent
  std::optional<AxisRange> y_range;  // default: the data's extent padded by 5 % each side
};

inline constexpr Color kPlotBackground = Color::rgb8(0xff, 0xff, 0xff);
inline constexpr std::array<Color, 8> kSeriesPalette = {
    Color::rgb8(0x1f, 0x77, 0xb4), Color::rgb8(0xd6, 0x5f, 0x0e), Color::rgb8(0x2c, 0xa0, 0x2c),
    Color::rgb8(0xd6, 0x27, 0x28), Color::rgb8(0x94, 0x67, 0xbd), Color::rgb8(0x8c, 0x56, 0x4b),
    Color::rgb8(0xe3, 0x77, 0xc2), Color::rgb8(0x17, 0xbe, 0xcf)};
Color series_color(const PlotSpec& spec, std::size_t i);

// Where a plot lands in an image of width × height pixels: the data area and the axes.
struct PlotLayout {
  Rect area;  // pixels
  AxisRange x, y;
  bool log_y = false;
  std::optional<Rect> legend;  // the legend's box, pixels; none without entries
  Vec2 to_pixels(double x, double y) const;
};
// Throws std::invalid_argument for a series with x and y of different lengths or a plot
// without any point to draw.
PlotLayout layout_plot(const PlotSpec& spec, int width, int height, Font& font);

// Records the plot into the painter (of a renderer of width × height pixels).
void draw_plot(Painter& painter, const PlotSpec& spec, const PlotLayout& layout, int height);
// Lays out, draws and renders the plot at the renderer's size.
void render_plot(Renderer& renderer, const PlotSpec& spec, Image& out);
// Renders the plot at the renderer's size into a PNG file (write_png); throws InputError when
// the file cannot be written.
void write_plot(Renderer& renderer, const PlotSpec& spec, const std::string& path);

}  // namespace biped9::render
