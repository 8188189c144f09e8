// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "plot.h"

#include "colour_maps.h"

#include <CGAL_Head_features/exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace CGAL_Head_features {
namespace render {

namespace {

const Rgb ink{30, 30, 30};
const Rgb grid_colour{225, 225, 225};
const Rgb minor_grid_colour{242, 242, 242};

// an axis maps data values (through log10 on a log axis) linearly onto a pixel interval
struct Axis {
  bool log = false;
  double lo = 0, hi = 1;  // in transformed units
  double pixel_lo = 0, pixel_hi = 1;

  bool accepts(double v) const { return std::isfinite(v) && (!log || v > 0); }
  double transform(double v) const { return log ? std::log10(v) : v; }
  double to_pixel(double v) const { return pixel_lo + (transform(v) - lo) / (hi - lo) * (pixel_hi - pixel_lo); }
};

// the transformed data bounds, widened by 5% so that markers do not sit on the frame
void fit_axis(Axis& axis, const std::vector<double>& values)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for(double v : values)
    if(axis.accepts(v)) {
      lo = std::min(lo, axis.transform(v));
      hi = std::max(hi, axis.transform(v));
    }
  if(!(lo <= hi)) {
    lo = 0;
    hi = 1;
  }
  if(hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double half = axis.log ? 0.5 : std::max(0.5 * std::abs(hi), 0.5);
    lo -= half;
    hi += half;
  }
  const double pad = 0.05 * (hi - lo);
  axis.lo = lo - pad;
  axis.hi = hi + pad;
}

struct Tick {
  double value;  // in data units
  bool major;
  std::string label;
};

std::string decade_label(int exponent)
{
  if(exponent >= -2 && exponent <= 3) return format_number(std::pow(10.0, exponent), 4);
  return "1e" + std::to_string(exponent);
}

std::vector<Tick> axis_ticks(const Axis& axis)
{
  std::vector<Tick> ticks;
  if(!axis.log) {
    for(double t : nice_ticks(axis.lo, axis.hi, 5)) ticks.push_back({t, true, format_number(t)});
    return ticks;
  }
  const int first = int(std::floor(axis.lo)), last = int(std::ceil(axis.hi));
  int decades_inside = 0;
  for(int e = first; e <= last; ++e)
    if(e >= axis.lo && e <= axis.hi) ++decades_inside;
  // a short log axis needs labelled 2 and 5 ticks to be readable; a very long one only every
  // other decade label to avoid overlapping text
  const int label_every = (last - first) > 8 ? 2 : 1;
  for(int e = first; e <= last; ++e)
    for(int m = 1; m <= 9; ++m) {
      const double t = m * std::pow(10.0, e);
      const double lt = std::log10(t);
      if(lt < axis.lo || lt > axis.hi) continue;
      if(m == 1) ticks.push_back({t, true, e % label_every == 0 ? decade_label(e) : std::string()});
      else if(decades_inside < 2 && (m == 2 || m == 5)) ticks.push_back({t, true, format_number(t)});
      else if(last - first <= 12) ticks.push_back({t, false, std::string()});
    }
  return ticks;
}

void draw_marker(Image& image, double x, double y, int shape, Rgb c, double size)
{
  switch(shape % 5) {
    case 0: image.fill_circle(x, y, size, c); break;
    case 1: image.fill_rect(int(std::lround(x - size)), int(std::lround(y - size)), int(std::lround(x + size)) + 1,
                            int(std::lround(y + size)) + 1, c); break;
    case 2:  // triangle, from three thick edges and a filled core
      image.draw_line(x, y - size * 1.2, x - size * 1.1, y + size * 0.8, c, 2);
      image.draw_line(x - size * 1.1, y + size * 0.8, x + size * 1.1, y + size * 0.8, c, 2);
      image.draw_line(x + size * 1.1, y + size * 0.8, x, y - size * 1.2, c, 2);
      image.fill_circle(x, y + size * 0.1, size * 0.6, c);
      break;
    case 3:  // diamond
      for(double d = 0; d <= size * 1.3; d += 0.5) image.draw_line(x - (size * 1.3 - d), y, x, y - d, c, 1.5);
      for(double d = 0; d <= size * 1.3; d += 0.5) image.draw_line(x + (size * 1.3 - d), y, x, y + d, c, 1.5);
      image.draw_line(x - size * 1.3, y, x, y + size * 1.3, c, 1.5);
      image.draw_line(x + size * 1.3, y, x, y - size * 1.3, c, 1.5);
      break;
    default:  // cross
      image.draw_line(x - size, y - size, x + size, y + size, c, 2);
      image.draw_line(x - size, y + size, x + size, y - size, c, 2);
      break;
  }
}

void draw_panel(Image& image, int left, int top, int width, int height, const Plot_panel& panel)
{
  const int title_scale = width >= 400 ? 2 : 1;
  const int scale = 1;
  const int text_h = image.text_height("0", scale);
  Axis x_axis{panel.log_x}, y_axis{panel.log_y};
  std::vector<double> xs, ys;
  for(const Plot_series& series : panel.series) {
    for(std::size_t i = 0; i < series.x.size(); ++i)
      if(x_axis.accepts(series.x[i]) && y_axis.accepts(series.y[i])) {
        xs.push_back(series.x[i]);
        ys.push_back(series.y[i]);
      }
  }
  fit_axis(x_axis, xs);
  fit_axis(y_axis, ys);
  const std::vector<Tick> x_ticks = axis_ticks(x_axis), y_ticks = axis_ticks(y_axis);

  int widest_y_label = 0;
  for(const Tick& t : y_ticks) widest_y_label = std::max(widest_y_label, image.text_width(t.label, scale));
  const int title_band = panel.title.empty() ? 6 : image.text_height(panel.title, title_scale) + 10;
  const int plot_left = left + 6 + (panel.y_label.empty() ? 0 : text_h + 6) + widest_y_label + 6;
  const int plot_right = left + width - 14;
  const int plot_top = top + title_band;
  const int plot_bottom = top + height - 8 - text_h - 4 - (panel.x_label.empty() ? 0 : text_h + 6);
  if(plot_right - plot_left < 20 || plot_bottom - plot_top < 20) return;
  x_axis.pixel_lo = plot_left;
  x_axis.pixel_hi = plot_right;
  y_axis.pixel_lo = plot_bottom;
  y_axis.pixel_hi = plot_top;

  if(!panel.title.empty())
    image.draw_text(left + (width - image.text_width(panel.title, title_scale)) / 2, top + 5, panel.title, ink,
                    title_scale);
  if(!panel.x_label.empty())
    image.draw_text((plot_left + plot_right - image.text_width(panel.x_label, scale)) / 2, top + height - 6 - text_h,
                    panel.x_label, ink, scale);
  if(!panel.y_label.empty())
    image.draw_text_vertical(left + 6, (plot_top + plot_bottom - image.text_width(panel.y_label, scale)) / 2,
                             panel.y_label, ink, scale);

  for(const Tick& t : x_ticks) {
    const double px = x_axis.to_pixel(t.value);
    image.draw_line(px, plot_top, px, plot_bottom, t.major ? grid_colour : minor_grid_colour, 1);
    image.draw_line(px, plot_bottom, px, plot_bottom + (t.major ? 4 : 2), ink, 1);
    if(!t.label.empty())
      image.draw_text(int(std::lround(px)) - image.text_width(t.label, scale) / 2, plot_bottom + 6, t.label, ink, scale);
  }
  for(const Tick& t : y_ticks) {
    const double py = y_axis.to_pixel(t.value);
    image.draw_line(plot_left, py, plot_right, py, t.major ? grid_colour : minor_grid_colour, 1);
    image.draw_line(plot_left - (t.major ? 4 : 2), py, plot_left, py, ink, 1);
    if(!t.label.empty())
      image.draw_text(plot_left - 6 - image.text_width(t.label, scale), int(std::lround(py)) - text_h / 2, t.label, ink,
                      scale);
  }
  image.draw_rect(plot_left, plot_top, plot_right + 1, plot_bottom + 1, ink);

  if(xs.empty()) {
    const std::string text = "no data";
    image.draw_text((plot_left + plot_right - image.text_width(text, 2)) / 2, (plot_top + plot_bottom) / 2 - 7, text,
                    Rgb{150, 150, 150}, 2);
    return;
  }

  for(std::size_t s = 0; s < panel.series.size(); ++s) {
    const Plot_series& series = panel.series[s];
    const Rgb colour = categorical_colour(int(s));
    bool have_previous = false;
    double previous_x = 0, previous_y = 0;
    for(std::size_t i = 0; i < series.x.size(); ++i) {
      if(!x_axis.accepts(series.x[i]) || !y_axis.accepts(series.y[i])) {
        have_previous = false;
        continue;
      }
      const double px = x_axis.to_pixel(series.x[i]), py = y_axis.to_pixel(series.y[i]);
      if(have_previous) image.draw_line(previous_x, previous_y, px, py, colour, 1.6);
      previous_x = px;
      previous_y = py;
      have_previous = true;
    }
    for(std::size_t i = 0; i < series.x.size(); ++i)
      if(x_axis.accepts(series.x[i]) && y_axis.accepts(series.y[i]))
        draw_marker(image, x_axis.to_pixel(series.x[i]), y_axis.to_pixel(series.y[i]), int(s), colour, 3);
  }

  // the legend goes in the quarter of the plot with the fewest points, to hide as little data as possible
  std::vector<const Plot_series*> labelled;
  for(const Plot_series& series : panel.series)
    if(!series.label.empty()) labelled.push_back(&series);
  if(labelled.empty()) return;
  int widest = 0;
  for(const Plot_series* series : labelled) widest = std::max(widest, image.text_width(series->label, scale));
  const int row_h = text_h + 5, swatch = 22;
  const int legend_w = 8 + swatch + 6 + widest + 8, legend_h = 6 + int(labelled.size()) * row_h + 2;
  std::array<int, 4> counts{};
  const double mid_x = 0.5 * (plot_left + plot_right), mid_y = 0.5 * (plot_top + plot_bottom);
  for(std::size_t i = 0; i < xs.size(); ++i)
    ++counts[(x_axis.to_pixel(xs[i]) > mid_x ? 1 : 0) + (y_axis.to_pixel(ys[i]) > mid_y ? 2 : 0)];
  const int corner = int(std::min_element(counts.begin(), counts.end()) - counts.begin());
  const int lx = corner % 2 ? plot_right - 6 - legend_w : plot_left + 6;
  const int ly = corner / 2 ? plot_bottom - 6 - legend_h : plot_top + 6;
  image.fill_rect(lx, ly, lx + legend_w, ly + legend_h, Rgb{255, 255, 255});
  image.draw_rect(lx, ly, lx + legend_w, ly + legend_h, Rgb{160, 160, 160});
  for(std::size_t k = 0; k < labelled.size(); ++k) {
    const std::size_t s = std::size_t(labelled[k] - panel.series.data());
    const Rgb colour = categorical_colour(int(s));
    const int row_y = ly + 6 + int(k) * row_h;
    const double cy = row_y + text_h / 2.0;
    image.draw_line(lx + 8, cy, lx + 8 + swatch, cy, colour, 1.6);
    draw_marker(image, lx + 8 + swatch / 2.0, cy, int(s), colour, 3);
    image.draw_text(lx + 8 + swatch + 6, row_y, labelled[k]->label, ink, scale);
  }
}

} // namespace

Image render_plot(const std::vector<Plot_panel>& panels, int columns, int panel_width, int panel_height)
{
  if(panels.empty()) throw Invalid_input("render_plot: no panel to draw");
  if(columns < 1) throw Invalid_input("render_plot: columns must be >= 1, got " + std::to_string(columns));
  if(panel_width < 160 || panel_height < 120 || panel_width > 8192 || panel_height > 8192)
    throw Invalid_input("render_plot: panel size " + std::to_string(panel_width) + "x" + std::to_string(panel_height) +
                        " is outside 160x120 .. 8192x8192");
  for(const Plot_panel& panel : panels)
    for(const Plot_series& series : panel.series)
      if(series.x.size() != series.y.size())
        throw Invalid_input("render_plot: series '" + series.label + "' in panel '" + panel.title + "' has " +
                            std::to_string(series.x.size()) + " x values and " + std::to_string(series.y.size()) +
                            " y values");
  const int used_columns = std::min<int>(columns, int(panels.size()));
  const int rows = (int(panels.size()) + used_columns - 1) / used_columns;
  Image image(used_columns * panel_width, rows * panel_height);
  for(std::size_t i = 0; i < panels.size(); ++i)
    draw_panel(image, int(i) % used_columns * panel_width, int(i) / used_columns * panel_height, panel_width,
               panel_height, panels[i]);
  return image;
}

void save_plot_png(const std::filesystem::path& path, const std::vector<Plot_panel>& panels, int columns,
                   int panel_width, int panel_height)
{
  save_png(path, render_plot(panels, columns, panel_width, panel_height));
}

} // namespace render
} // namespace CGAL_Head_features
