// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "head_step_pictures.h"

#include "colour_maps.h"
#include "mesh_render.h"

#include <CGAL_Head_features/exceptions.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace CGAL_Head_features {

namespace {

using render::Image;
using render::Rgb;

constexpr Rgb ink{30, 30, 30};
constexpr Rgb selected_colour{214, 69, 36};
constexpr Rgb unselected_colour{205, 205, 205};

using Legend = std::vector<std::pair<Rgb, std::string>>;

Rgb area_colour(int area)
{
  return area == no_area ? render::unlabelled_colour : render::categorical_colour(area);
}

std::string titled(const std::string& step, const Head_step_picture_options& options)
{
  return options.head_name.empty() ? step : options.head_name + ": " + step;
}

// the legend goes in a band under the views rather than over the mesh, so it never hides a region
Image with_legend(const Image& views, const Legend& legend, int text_scale)
{
  const int swatch = 9 * text_scale, gap = 6 * text_scale, band = swatch + 4 * gap;
  Image picture(views.width(), views.height() + band, Rgb{255, 255, 255});
  picture.blit(views, 0, 0);
  int total = 0;
  for(const auto& [colour, text] : legend) total += swatch + gap + picture.text_width(text, text_scale) + 3 * gap;
  int x = std::max(gap, (picture.width() - total) / 2);
  const int y = views.height() + 2 * gap;
  for(const auto& [colour, text] : legend) {
    picture.fill_rect(x, y, x + swatch, y + swatch, colour);
    picture.draw_rect(x, y, x + swatch, y + swatch, ink);
    x += swatch + gap;
    picture.draw_text(x, y + (swatch - picture.text_height(text, text_scale)) / 2, text, ink, text_scale);
    x += picture.text_width(text, text_scale) + 3 * gap;
  }
  return picture;
}

std::vector<Rgb> selection_colours(const std::vector<std::uint8_t>& selection)
{
  std::vector<Rgb> colours(selection.size());
  for(std::size_t i = 0; i < selection.size(); ++i) colours[i] = selection[i] ? selected_colour : unselected_colour;
  return colours;
}

std::size_t count_set(const std::vector<std::uint8_t>& selection)
{
  return std::size_t(std::count_if(selection.begin(), selection.end(), [](std::uint8_t s) { return s != 0; }));
}

} // namespace

const std::vector<std::string>& head_step_picture_names()
{
  static const std::vector<std::string> names{"steps_1_curvature.png", "steps_2_thresholded.png", "steps_3_morphology.png",
                                              "steps_4_areas.png", "steps_5_landmarks.png"};
  return names;
}

std::vector<std::filesystem::path> write_head_step_pictures(const std::filesystem::path& out_dir, const Mesh& mesh,
                                                            const Head_pipeline_result& result,
                                                            const Head_step_picture_options& options)
{
  if(!result.frame.found) throw Invalid_input("write_head_step_pictures: the pipeline found no head, so there are no steps to draw");
  const std::size_t n = mesh.number_of_vertices();
  if(result.evaluation.size() != n || result.thresholded.size() != n || result.selected.size() != n ||
     result.area_of_vertex.size() != n)
    throw Invalid_input("write_head_step_pictures: the pipeline result does not belong to this mesh (" + std::to_string(n) +
                        " vertices, " + std::to_string(result.evaluation.size()) + " evaluations)");
  if(!(options.view_size >= 64 && options.view_size <= 4096))
    throw Invalid_input("write_head_step_pictures: the view size must be 64..4096 pixels");

  const Head_frame& frame = result.frame.frame;
  const std::vector<render::View> views{render::front_view(frame.forward, frame.up),
                                        render::side_view(frame.forward, frame.up, true)};
  render::Render_options render_options;
  render_options.width = render_options.height = options.view_size;
  const int text_scale = std::max(1, options.view_size / 300);
  const std::vector<std::string>& names = head_step_picture_names();
  std::vector<std::filesystem::path> written;
  const auto save = [&](std::size_t step, const Image& picture) {
    written.push_back(out_dir / names[step]);
    render::save_png(written.back(), picture);
  };

  {
    // 5..95 %: Meyer's |H| has heavy tails at irregular vertices that would leave the face pale
    const bool is_signed = std::any_of(result.evaluation.begin(), result.evaluation.end(), [](double v) { return v < 0; });
    const render::Colour_map map = is_signed ? render::Colour_map::diverging : render::Colour_map::sequential;
    const render::Value_range range = render::robust_range(result.evaluation, 5, 95, is_signed);
    render_options.title = titled("1 curvature evaluation " + options.evaluation_name, options);
    const Image views_image =
        render::render_views(mesh, render::colours_for_values(result.evaluation, range, map), views, {}, render_options);
    const int band = std::clamp(options.view_size / 7, 56, 110);
    Image picture(views_image.width(), views_image.height() + band, render_options.background);
    picture.blit(views_image, 0, 0);
    const int bar_width = std::min(picture.width() - 40, std::max(300, options.view_size * 5 / 4));
    render::draw_colour_bar(picture, (picture.width() - bar_width) / 2, views_image.height() + 4, bar_width, band - 12, range,
                            map, options.evaluation_name + ", threshold " + render::format_number(result.areas.threshold));
    save(0, picture);
  }
  {
    // the seed mode thresholds at the average; the detailed mode at a quantile of the ring-averaged evaluation
    const std::string rule = result.areas.mode == Area_mode::seed ? "at or above the average" : "at or above the threshold";
    render_options.title = titled("2 thresholded (" + std::string(area_mode_name(result.areas.mode)) + "): " +
                                      std::to_string(count_set(result.thresholded)) + " of " + std::to_string(n) + " vertices",
                                  options);
    save(1, with_legend(render::render_views(mesh, selection_colours(result.thresholded), views, {}, render_options),
                        {{selected_colour, rule}, {unselected_colour, "below"}}, text_scale));
  }
  {
    std::string recipe = "close, open, close k=" + std::to_string(result.areas.k);
    if(result.areas.final_dilation_k > 0) recipe += ", dilate k=" + std::to_string(result.areas.final_dilation_k);
    render_options.title = titled("3 after " + recipe + ": " + std::to_string(count_set(result.selected)) + " vertices", options);
    save(2, with_legend(render::render_views(mesh, selection_colours(result.selected), views, {}, render_options),
                        {{selected_colour, "selected"}, {unselected_colour, "not selected"}}, text_scale));
  }

  std::vector<Rgb> area_colours(n);
  for(std::size_t i = 0; i < n; ++i) area_colours[i] = area_colour(result.area_of_vertex[i]);
  Legend area_legend;
  for(int a = 1; a < number_of_head_areas; ++a)
    if(result.separation.vertex_count[std::size_t(a)] > 0) area_legend.emplace_back(area_colour(a), head_area_name(a));
  area_legend.emplace_back(area_colour(no_area), "none");
  {
    render_options.title = titled("4 separated areas", options);
    save(3, with_legend(render::render_views(mesh, area_colours, views, {}, render_options), area_legend, text_scale));
  }
  {
    // the areas stay under the dots, paler, so that a landmark can be judged against the area it came from
    std::vector<Rgb> pale(n);
    for(std::size_t i = 0; i < n; ++i) pale[i] = render::mix(area_colours[i], Rgb{255, 255, 255}, 0.45);
    std::vector<render::Labelled_point> points;
    for(const auto& l : result.landmarks.landmarks) points.push_back({l.position, l.name, Rgb{220, 30, 30}});
    render_options.title = titled("5 landmarks: " + std::to_string(result.landmarks.landmarks.size()) + " found, " +
                                      std::to_string(result.landmarks.missing.size()) + " missing",
                                  options);
    render_options.point_radius_pixels = std::max(3.0, options.view_size / 150.0);
    save(4, with_legend(render::render_views(mesh, pale, views, points, render_options), area_legend, text_scale));
  }
  return written;
}

} // namespace CGAL_Head_features
