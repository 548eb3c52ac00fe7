// Plot layout and drawing. Data to pixels: u = (x − x_min) / (x_max − x_min) across the data
// area, v likewise for y (for a log axis with log10 y and log10 of the limits), pixel row =
// bottom − v · height. Default ranges are the data's extent, y padded by 5 % of its span on each
// side (of the decades on a log axis); a degenerate extent is widened by ±5 % of |value| (±0.5
// at zero). The margins are measured from the text they hold: the y tick labels' widest, the
// line heights of tick labels, axis labels and title; in an image too small for them the data
// area is empty and the text is cut at the image's edges. The legend goes in the corner of the
// data area under which no data is drawn, else beside the data area (place_legend).
#include "render/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/figure.hpp"
#include "render/png.hpp"

namespace biped9::render {
namespace {

constexpr Color kAxisInk = Color::rgb8(0x33, 0x33, 0x33);
constexpr Color kGrid = Color::rgb8(0xe4, 0xe4, 0xe4);
constexpr Color kMinorGrid = Color::rgb8(0xf3, 0xf3, 0xf3);

// Sizes in pixels for an image `height` pixels high (reference 720).
struct Metrics {
  float u;                         // one reference pixel
  int title, label, tick, legend;  // font sizes
  explicit Metrics(int height)
      : u(std::max(0.5f, height / 720.0f)),
        title(static_cast<int>(std::lround(24 * u))),
        label(static_cast<int>(std::lround(18 * u))),
        tick(static_cast<int>(std::lround(15 * u))),
        legend(static_cast<int>(std::lround(16 * u))) {}
};

bool drawable(double x, double y, bool log_y) {
  return std::isfinite(x) && std::isfinite(y) && (!log_y || y > 0);
}

AxisRange widen_if_degenerate(AxisRange r) {
  if (r.max > r.min) return r;
  const double half = r.min == 0 ? 0.5 : 0.05 * std::fabs(r.min);
  return {r.min - half, r.max + half};
}

struct AxisTicks {
  std::vector<double> major, minor;
  std::vector<std::string> labels;
};

AxisTicks ticks_for(const AxisRange& range, bool log, int target) {
  AxisTicks out;
  if (log) {
    LogTicks t = log_ticks(range, target);
    out.major = std::move(t.major);
    out.minor = std::move(t.minor);
    for (double v : out.major)
      out.labels.push_back(format_power_of_ten(static_cast<int>(std::lround(std::log10(v)))));
  } else {
    LinearTicks t = linear_ticks(range, target);
    out.major = std::move(t.values);
    for (double v : out.major) out.labels.push_back(format_tick(v, t.step));
  }
  return out;
}

// Where along the axis (pixels from its start) each major tick is.
std::vector<double> tick_offsets(const AxisTicks& t, const AxisRange& range, bool log,
                                 float length_px) {
  const auto f = [log](double v) { return log ? std::log10(v) : v; };
  std::vector<double> out;
  for (double v : t.major)
    out.push_back(length_px * (f(v) - f(range.min)) / (f(range.max) - f(range.min)));
  return out;
}

// Whether labels `a` and `b`, `extent` pixels long along the axis and centred at their ticks,
// are at least `gap` apart.
bool apart(double at_a, double extent_a, double at_b, double extent_b, double gap) {
  return std::fabs(at_b - at_a) >= 0.5 * (extent_a + extent_b) + gap;
}

// Ticks about `spacing_px` apart whose labels (of font size `size`; their widths along a
// horizontal axis, their line height along a vertical one) never overlap: fewer ticks while
// neighbours' labels collide, then, at two or fewer, the labels that would still collide
// left blank (each kept one clear of the kept one before it).
AxisTicks axis_ticks(const AxisRange& range, bool log, float length_px, float spacing_px,
                     Font& font, int size, bool horizontal) {
  const double gap = 0.5 * size;
  const auto extent = [&](const std::string& label) {
    return horizontal ? font.width(label, size) : font.ascender(size) + font.descender(size);
  };
  for (int target = std::max(2, static_cast<int>(length_px / spacing_px));; --target) {
    AxisTicks t = ticks_for(range, log, target);
    const std::vector<double> at = tick_offsets(t, range, log, length_px);
    bool clear = true;
    for (std::size_t i = 1; i < at.size() && clear; ++i)
      clear = apart(at[i - 1], extent(t.labels[i - 1]), at[i], extent(t.labels[i]), gap);
    if (clear) return t;
    if (target > 2) continue;
    std::size_t kept = 0;
    for (std::size_t i = 1; i < at.size(); ++i) {
      if (apart(at[kept], extent(t.labels[kept]), at[i], extent(t.labels[i]), gap))
        kept = i;
      else
        t.labels[i].clear();
    }
    return t;
  }
}

float line_height(Font& font, int size) {
  return font.ascender(size) + font.descender(size);
}

Color phase_color(Phase phase) {
  if (phase == Phase::single1) return kLegColors[0].with_alpha(0.13f);
  if (phase == Phase::single2) return kLegColors[1].with_alpha(0.13f);
  return Color::rgb8(0x80, 0x80, 0x80, 0.16f);
}

// A crisp line one `w` pixels wide along a pixel boundary.
void vertical_line(Painter& p, float x, float top, float bottom, float w, Color color) {
  p.rect({std::floor(x), top, w, bottom - top}, color);
}
void horizontal_line(Painter& p, float y, float left, float right, float w, Color color) {
  p.rect({left, std::floor(y), right - left, w}, color);
}

// A rectangle's edges, each a crisp line `w` pixels wide inside it.
void frame_rect(Painter& p, const Rect& r, float w, Color color) {
  horizontal_line(p, r.y, r.x, r.right(), w, color);
  horizontal_line(p, r.bottom() - w, r.x, r.right(), w, color);
  vertical_line(p, r.x, r.y, r.bottom(), w, color);
  vertical_line(p, r.right() - w, r.y, r.bottom(), w, color);
}

struct LegendEntry {
  std::string text;
  Color color;
  bool line;  // a series (line swatch) or a phase (area swatch)
};

// The series, then the phases that the plot shows.
std::vector<LegendEntry> legend_entries(const PlotSpec& spec) {
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < spec.series.size(); ++i)
    entries.push_back({spec.series[i].name, series_color(spec, i), true});
  for (const Phase phase : {Phase::single1, Phase::single2, Phase::double_support})
    if (std::any_of(spec.phases.begin(), spec.phases.end(),
                    [&](const PhaseSpan& s) { return s.phase == phase; }))
      entries.push_back({phase_label(phase), phase_color(phase), false});
  return entries;
}

// The legend's size in pixels: padding, swatch, gap and the widest text; a row per entry.
struct LegendMetrics {
  float pad, row, swatch, gap;
  explicit LegendMetrics(const Metrics& m)
      : pad(10 * m.u), row(24 * m.u), swatch(28 * m.u), gap(8 * m.u) {}
};

Vec2 legend_size(const std::vector<LegendEntry>& entries, const Metrics& m, Font& font) {
  const LegendMetrics l(m);
  float text_width = 0;
  for (const LegendEntry& e : entries)
    text_width = std::max(text_width, font.width(e.text, m.legend));
  return {2 * l.pad + l.swatch + l.gap + text_width,
          2 * l.pad + l.row * static_cast<float>(entries.size()) - (l.row - m.legend * 1.2f)};
}

// Whether the segment a–b meets the rectangle r (Liang–Barsky: the segment's parameter
// interval inside each slab, intersected).
bool segment_meets(Vec2 a, Vec2 b, const Rect& r) {
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  for (const auto& [p, q] :
       {std::pair{-d.x(), a.x() - r.x}, std::pair{d.x(), r.right() - a.x()},
        std::pair{-d.y(), a.y() - r.y}, std::pair{d.y(), r.bottom() - a.y()}}) {
    if (p == 0) {
      if (q < 0) return false;
      continue;
    }
    const double t = q / p;
    if (p < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// How many of the series' drawn segments (and lone points) meet `box` grown by `reach` pixels
// (half the line's width and its edge).
std::size_t data_under(const PlotSpec& spec, const PlotLayout& layout, const Rect& box,
                       float reach) {
  const Rect grown{box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach};
  std::size_t count = 0;
  for (const Series& s : spec.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], s.y[i], spec.log_y)) continue;
      const Vec2 q = layout.to_pixels(s.x[i], s.y[i]);
      const bool joined = i > 0 && drawable(s.x[i - 1], s.y[i - 1], spec.log_y);
      count += segment_meets(joined ? layout.to_pixels(s.x[i - 1], s.y[i - 1]) : q, q, grown);
    }
  return count;
}

// The legend's box: the first of the data area's corners (top right, top left, bottom right,
// bottom left) under which no data is drawn; else a column right of the data area, which
// narrows for it (when the legend is at most 40 % of the area's width and as tall as it); else
// the corner with the least data under it; none where the area cannot hold it.
std::optional<Rect> place_legend(const PlotSpec& spec, PlotLayout& layout, Vec2 size,
                                 const Metrics& m) {
  const float inset = 12 * m.u, reach = 1.25f * m.u + 1;
  const Rect& a = layout.area;
  const float w = size.x(), h = size.y();
  Rect best;
  std::size_t best_count = std::numeric_limits<std::size_t>::max();
  for (const Vec2& corner :
       {Vec2(a.right() - inset - w, a.y + inset), Vec2(a.x + inset, a.y + inset),
        Vec2(a.right() - inset - w, a.bottom() - inset - h),
        Vec2(a.x + inset, a.bottom() - inset - h)}) {
    const Rect box{corner.x(), corner.y(), w, h};
    const std::size_t count = data_under(spec, layout, box, reach);
    if (count == 0) return box;
    if (count < best_count) {
      best = box;
      best_count = count;
    }
  }
  if (w + inset > 0.4f * a.width || h > a.height)
    return w + 2 * inset <= a.width && h + 2 * inset <= a.height ? std::optional(best)
                                                                 : std::nullopt;
  layout.area.width = std::round(a.width - w - inset);
  return Rect{layout.area.right() + inset, layout.area.y, w, h};
}

void draw_legend(Painter& p, const PlotSpec& spec, const PlotLayout& layout, const Metrics& m) {
  const std::vector<LegendEntry> entries = legend_entries(spec);
  if (entries.empty() || !layout.legend) return;
  const LegendMetrics l(m);
  const float pad = l.pad, row = l.row, swatch = l.swatch, gap = l.gap;
  const Rect box = *layout.legend;

  p.rect(box, kPlotBackground.with_alpha(0.92f));
  frame_rect(p, box, std::max(1.0f, std::round(m.u)), kGrid.darker(0.15f));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const float y = box.y + pad + 0.6f * m.legend + row * static_cast<float>(i);
    const float x = box.x + pad;
    if (e.line)
      p.segment({x + 2 * m.u, y}, {x + swatch - 2 * m.u, y}, 3 * m.u, e.color);
    else
      p.rect({x, y - 0.45f * m.legend, swatch, 0.9f * m.legend}, e.color);
    p.text({x + swatch + gap, y}, e.text, {m.legend, kAxisInk, HAlign::left, VAlign::middle});
  }
}

// What draw_plot's steps share: the layout, the sizes and the ticks.
struct PlotFrame {
  const PlotLayout& layout;
  Metrics m;
  float lw;  // line width, px
  AxisTicks xt, yt;
};

// Phases and grid, behind the data.
void draw_phases_and_grid(Painter& p, const PlotSpec& spec, const PlotFrame& f) {
  const PlotLayout& layout = f.layout;
  const Rect& a = layout.area;
  for (const PhaseSpan& s : spec.phases) {
    if (s.phase == Phase::flight) continue;
    const float xa = layout.to_pixels(s.x_begin, layout.y.max).x();
    const float xb = layout.to_pixels(s.x_end, layout.y.max).x();
    p.rect({xa, a.y, xb - xa, a.height}, phase_color(s.phase));
  }
  for (double v : f.yt.minor)
    horizontal_line(p, layout.to_pixels(layout.x.min, v).y(), a.x, a.right(), f.lw, kMinorGrid);
  for (double v : f.xt.major)
    vertical_line(p, layout.to_pixels(v, layout.y.max).x(), a.y, a.bottom(), f.lw, kGrid);
  for (double v : f.yt.major)
    horizontal_line(p, layout.to_pixels(layout.x.min, v).y(), a.x, a.right(), f.lw, kGrid);
}

// The series' pixels as polylines, one per run of drawable points, decimated per pixel column
// (M4, Jugel et al. 2014): of consecutive points in one column only the first, the lowest, the
// highest and the last are kept, in their order, so that a line of a million points costs a few
// per column and covers the same pixels' extent.
std::vector<std::vector<Vec2>> decimated_runs(const Series& s, const PlotLayout& layout,
                                              bool log_y) {
  std::vector<std::vector<Vec2>> runs;
  std::vector<Vec2> column;  // the current column's points, in order
  const auto flush = [&] {
    if (column.empty()) return;
    const auto [low, high] = std::minmax_element(
        column.begin(), column.end(), [](const Vec2& a, const Vec2& b) { return a.y() < b.y(); });
    std::array<std::size_t, 4> keep = {0, static_cast<std::size_t>(low - column.begin()),
                                       static_cast<std::size_t>(high - column.begin()),
                                       column.size() - 1};
    std::sort(keep.begin(), keep.end());
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (i == 0 || keep[i] != keep[i - 1]) runs.back().push_back(column[keep[i]]);
    column.clear();
  };
  bool in_run = false;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!drawable(s.x[i], s.y[i], log_y)) {
      flush();
      in_run = false;
      continue;
    }
    const Vec2 q = layout.to_pixels(s.x[i], s.y[i]);
    if (!in_run)
      runs.emplace_back();
    else if (std::floor(q.x()) != std::floor(column.back().x()))
      flush();
    column.push_back(q);
    in_run = true;
  }
  flush();
  return runs;
}

// The series: each a single-coverage group, so that its joints do not darken.
void draw_series(Painter& p, const PlotSpec& spec, const PlotFrame& f) {
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Color color = series_color(spec, k);
    p.begin_single_coverage();
    for (const std::vector<Vec2>& run : decimated_runs(spec.series[k], f.layout, spec.log_y))
      for (std::size_t i = 1; i < run.size(); ++i)
        p.segment(run[i - 1], run[i], 2.5f * f.m.u, color);
    p.end_single_coverage();
  }
}

// Frame, ticks and tick labels.
void draw_axes(Painter& p, const PlotFrame& f, std::vector<Rect>& taken) {
  const PlotLayout& layout = f.layout;
  const Rect& a = layout.area;
  const Metrics& m = f.m;
  const float lw = f.lw;
  frame_rect(p, a, lw, kAxisInk);
  const TextStyle tick_style{m.tick, kAxisInk, HAlign::center, VAlign::top};
  for (std::size_t i = 0; i < f.xt.major.size(); ++i) {
    const float x = layout.to_pixels(f.xt.major[i], layout.y.max).x();
    vertical_line(p, x, a.bottom(), a.bottom() + 6 * m.u, lw, kAxisInk);
    if (!f.xt.labels[i].empty())
      p.text_clear_of({std::floor(x) + 0.5f * lw, a.bottom() + 10 * m.u}, f.xt.labels[i],
                      tick_style, taken);
  }
  for (double v : f.yt.minor)
    horizontal_line(p, layout.to_pixels(layout.x.min, v).y(), a.x - 3 * m.u, a.x, lw, kAxisInk);
  for (std::size_t i = 0; i < f.yt.major.size(); ++i) {
    const float y = layout.to_pixels(layout.x.min, f.yt.major[i]).y();
    horizontal_line(p, y, a.x - 6 * m.u, a.x, lw, kAxisInk);
    if (!f.yt.labels[i].empty())
      p.text_clear_of({a.x - 10 * m.u, std::floor(y) + 0.5f * lw}, f.yt.labels[i],
                      {m.tick, kAxisInk, HAlign::right, VAlign::middle}, taken);
  }
}

// Title and axis labels.
void draw_labels(Painter& p, const PlotSpec& spec, const PlotFrame& f, int height,
                 std::vector<Rect>& taken) {
  const Rect& a = f.layout.area;
  const Metrics& m = f.m;
  const float centre_x = a.x + 0.5f * a.width;
  if (!spec.title.empty())
    p.text_clear_of({centre_x, 18 * m.u}, spec.title,
                    {m.title, kAxisInk, HAlign::center, VAlign::top}, taken);
  if (!spec.x_label.empty())
    p.text_clear_of({centre_x, static_cast<float>(height) - 14 * m.u}, spec.x_label,
                    {m.label, kAxisInk, HAlign::center, VAlign::bottom}, taken);
  if (!spec.y_label.empty())
    p.text_clear_of({16 * m.u, a.y + 0.5f * a.height}, spec.y_label,
                    {m.label, kAxisInk, HAlign::center, VAlign::top, true}, taken);
}

}  // namespace

std::vector<PhaseSpan> phase_spans(const std::vector<double>& t, const std::vector<Phase>& phase) {
  std::vector<PhaseSpan> out;
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (!out.empty() && out.back().phase == phase[i]) continue;
    if (!out.empty()) out.back().x_end = t[i];
    out.push_back({t[i], t.back(), phase[i]});
  }
  return out;
}

Color series_color(const PlotSpec& spec, std::size_t i) {
  return spec.series[i].color.value_or(kSeriesPalette[i % kSeriesPalette.size()]);
}

Vec2 PlotLayout::to_pixels(double px, double py) const {
  const double u = (px - x.min) / (x.max - x.min);
  const double v =
      log_y ? (std::log10(py) - std::log10(y.min)) / (std::log10(y.max) - std::log10(y.min))
            : (py - y.min) / (y.max - y.min);
  return Vec2(static_cast<float>(area.x + u * area.width),
              static_cast<float>(area.bottom() - v * area.height));
}

PlotLayout layout_plot(const PlotSpec& spec, int width, int height, Font& font) {
  // The data's extent.
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : spec.series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot: series '" + s.name + "' has x and y of different lengths");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], s.y[i], spec.log_y)) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!(x0 <= x1)) throw std::invalid_argument("plot '" + spec.title + "': no point to draw");

  PlotLayout layout;
  layout.log_y = spec.log_y;
  layout.x = spec.x_range.value_or(widen_if_degenerate({x0, x1}));
  if (spec.y_range) {
    layout.y = *spec.y_range;
  } else if (spec.log_y) {
    const AxisRange decades = widen_if_degenerate({std::log10(y0), std::log10(y1)});
    const double pad = 0.05 * (decades.max - decades.min);
    layout.y = {std::pow(10.0, decades.min - pad), std::pow(10.0, decades.max + pad)};
  } else {
    const AxisRange r = widen_if_degenerate({y0, y1});
    const double pad = 0.05 * (r.max - r.min);
    layout.y = {r.min - pad, r.max + pad};
  }

  // Margins from the text they hold.
  const Metrics m(height);
  const float top = 20 * m.u + (spec.title.empty() ? 0 : 1.5f * m.title);
  const float bottom = 10 * m.u + line_height(font, m.tick) + 10 * m.u +
                       (spec.x_label.empty() ? 0 : line_height(font, m.label)) + 14 * m.u;
  const float area_height = static_cast<float>(height) - top - bottom;
  float widest = 0;
  for (const std::string& label :
       axis_ticks(layout.y, spec.log_y, area_height, 70 * m.u, font, m.tick, false).labels)
    widest = std::max(widest, font.width(label, m.tick));
  const float left = 16 * m.u + (spec.y_label.empty() ? 0 : line_height(font, m.label) + 10 * m.u) +
                     widest + 10 * m.u;
  const float right = static_cast<float>(width) - 32 * m.u;
  // Empty, never inverted, where the margins leave no room (a 120 × 720 image, say): a clip of
  // negative size is an OpenGL error (glScissor), and to_pixels would turn the axes over.
  layout.area = {std::round(left), std::round(top),
                 std::max(0.0f, std::round(right) - std::round(left)),
                 std::max(0.0f, std::round(top + area_height) - std::round(top))};
  const std::vector<LegendEntry> entries = legend_entries(spec);
  if (!entries.empty())
    layout.legend = place_legend(spec, layout, legend_size(entries, m, font), m);
  return layout;
}

void draw_plot(Painter& p, const PlotSpec& spec, const PlotLayout& layout, int height) {
  const Metrics m(height);
  const PlotFrame f{
      layout, m, std::max(1.0f, std::round(m.u)),
      axis_ticks(layout.x, false, layout.area.width, 110 * m.u, p.font(), m.tick, true),
      axis_ticks(layout.y, layout.log_y, layout.area.height, 70 * m.u, p.font(), m.tick, false)};
  p.set_clip(layout.area);
  draw_phases_and_grid(p, spec, f);
  draw_series(p, spec, f);
  p.set_clip(std::nullopt);
  // Text where it overlaps no other, by priority: the legend, the title and axis labels, the
  // ticks' labels.
  std::vector<Rect> taken;
  if (layout.legend) taken.push_back(*layout.legend);
  draw_labels(p, spec, f, height, taken);
  draw_axes(p, f, taken);
  draw_legend(p, spec, layout, m);
}

void render_plot(Renderer& renderer, const PlotSpec& spec, Image& out) {
  const PlotLayout layout = layout_plot(spec, renderer.width(), renderer.height(), renderer.font());
  draw_plot(renderer.painter(), spec, layout, renderer.height());
  renderer.render(kPlotBackground, out);
}

void write_plot(Renderer& renderer, const PlotSpec& spec, const std::string& path) {
  Image image;
  render_plot(renderer, spec, image);
  write_png(image, path);
}

}  // namespace biped9::render
