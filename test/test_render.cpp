// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// Tests of the offscreen pictures: raster primitives and PNG, colour maps, mesh renders, plots
// and the `render` subcommand.
#include "colour_maps.h"
#include "mesh_render.h"
#include "plot.h"
#include "raster_image.h"

#include "estimator_registry.h"
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/study/analytic_surfaces.h>

#include <gtest/gtest.h>
#include <png.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>

namespace HF = CGAL_Head_features;
namespace R = CGAL_Head_features::render;
namespace fs = std::filesystem;

namespace {

// decodes with libpng's simplified API, independently of the code under test
bool decode_with_libpng(const std::vector<unsigned char>& bytes, int& width, int& height,
                        std::vector<unsigned char>& rgb)
{
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if(!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return false;
  image.format = PNG_FORMAT_RGB;
  rgb.resize(PNG_IMAGE_SIZE(image));
  if(!png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) return false;
  width = int(image.width);
  height = int(image.height);
  return true;
}

std::vector<unsigned char> read_bytes(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_directory(const std::string& name)
{
  const fs::path dir = fs::temp_directory_path() / ("hf_test_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool is_background(R::Rgb c, R::Rgb background = {255, 255, 255}) { return c == background; }

double luma(R::Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

double colour_distance(R::Rgb a, R::Rgb b)
{
  return std::sqrt(double(a.r - b.r) * (a.r - b.r) + double(a.g - b.g) * (a.g - b.g) + double(a.b - b.b) * (a.b - b.b));
}

HF::Mesh unit_icosphere(double radius = 1)
{
  HF::Mesh mesh;
  HF::study::make_icosphere(radius, 3, mesh);
  return mesh;
}

int run_cli(const std::string& arguments)
{
  const std::string command = std::string("\"") + HF_CLI_PATH + "\" " + arguments + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

TEST(RasterImage, PngRoundTripKeepsEveryPixel)
{
  R::Image image(37, 23);
  std::mt19937 random(7);
  std::uniform_int_distribution<int> byte(0, 255);
  for(int y = 0; y < image.height(); ++y)
    for(int x = 0; x < image.width(); ++x)
      image.at(x, y) = {std::uint8_t(byte(random)), std::uint8_t(byte(random)), std::uint8_t(byte(random))};
  const std::vector<unsigned char> png = R::encode_png(image);
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  ASSERT_TRUE(decode_with_libpng(png, width, height, rgb));
  ASSERT_EQ(width, 37);
  ASSERT_EQ(height, 23);
  int mismatches = 0;
  for(int y = 0; y < height; ++y)
    for(int x = 0; x < width; ++x) {
      const unsigned char* p = &rgb[std::size_t(y * width + x) * 3];
      const R::Rgb c = image.at(x, y);
      mismatches += (p[0] != c.r || p[1] != c.g || p[2] != c.b);
    }
  EXPECT_EQ(mismatches, 0);
}

TEST(RasterImage, SavePngWritesAtomicallyAndReportsFailures)
{
  const fs::path dir = fresh_directory("save");
  R::Image image(16, 8, {10, 20, 30});
  image.fill_rect(2, 2, 6, 5, {200, 0, 0});
  const fs::path target = dir / "sub" / "picture.png";
  R::save_png(target, image);
  const R::Image back = R::load_png(target);
  ASSERT_EQ(back.width(), 16);
  ASSERT_EQ(back.height(), 8);
  EXPECT_EQ(back.at(3, 3), (R::Rgb{200, 0, 0}));
  EXPECT_EQ(back.at(0, 0), (R::Rgb{10, 20, 30}));
  // only the picture remains: the temporary file was renamed, not copied
  std::size_t entries = 0;
  for(const auto& entry : fs::directory_iterator(dir / "sub")) entries += entry.is_regular_file();
  EXPECT_EQ(entries, 1u);

  // a regular file used as a directory cannot hold the picture
  std::ofstream(dir / "plain") << "x";
  try {
    R::save_png(dir / "plain" / "picture.png", image);
    FAIL() << "expected Io_error";
  } catch(const HF::Io_error& e) {
    EXPECT_NE(std::string(e.what()).find("picture.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(R::load_png(dir / "missing.png"), HF::Io_error);
  EXPECT_THROW(R::decode_png({1, 2, 3, 4, 5, 6, 7, 8, 9}), HF::Io_error);
  fs::remove_all(dir);
}

TEST(RasterImage, TextInkStaysInsideItsBox)
{
  for(int scale : {1, 3}) {
    R::Image image(300, 80);
    const std::string text = "Hg@|y_ 9";
    const int x0 = 11, y0 = 13;
    image.draw_text(x0, y0, text, {0, 0, 0}, scale);
    const int w = image.text_width(text, scale), h = image.text_height(text, scale);
    EXPECT_EQ(w, (6 * int(text.size()) - 1) * scale);
    EXPECT_EQ(h, 7 * scale);
    int inside = 0, outside = 0;
    for(int y = 0; y < image.height(); ++y)
      for(int x = 0; x < image.width(); ++x) {
        if(is_background(image.at(x, y))) continue;
        const bool in_box = x >= x0 && x < x0 + w && y >= y0 && y < y0 + h;
        (in_box ? inside : outside) += 1;
      }
    EXPECT_EQ(outside, 0) << "scale " << scale;
    // every visible glyph has ink; ink blocks are scale x scale
    EXPECT_GT(inside, 7 * 10 * scale * scale) << "scale " << scale;
  }
  // every printable glyph except the space has ink, and distinct characters look different
  std::set<std::vector<bool>> shapes;
  for(int code = 33; code <= 126; ++code) {
    R::Image glyph(5, 7);
    glyph.draw_text(0, 0, std::string(1, char(code)), {0, 0, 0});
    std::vector<bool> bits;
    for(int y = 0; y < 7; ++y)
      for(int x = 0; x < 5; ++x) bits.push_back(!is_background(glyph.at(x, y)));
    EXPECT_TRUE(std::count(bits.begin(), bits.end(), true) > 0) << "glyph " << char(code);
    shapes.insert(bits);
  }
  EXPECT_EQ(shapes.size(), 94u);
}

TEST(RasterImage, VerticalTextFillsTheRotatedBox)
{
  R::Image image(60, 120);
  const std::string text = "error";
  image.draw_text_vertical(20, 30, text, {0, 0, 0}, 2);
  const int length = image.text_width(text, 2), thickness = image.text_height(text, 2);
  int outside = 0, inside = 0;
  for(int y = 0; y < image.height(); ++y)
    for(int x = 0; x < image.width(); ++x)
      if(!is_background(image.at(x, y)))
        (x >= 20 && x < 20 + thickness && y >= 30 && y < 30 + length ? inside : outside) += 1;
  EXPECT_EQ(outside, 0);
  EXPECT_GT(inside, 40);
}

TEST(RasterImage, DiscsAndLinesCoverTheirArea)
{
  R::Image image(100, 100);
  image.fill_circle(49.5, 50.2, 20, {0, 0, 0});
  // anti-aliased coverage summed over the pixels is the disc's area up to the edge pixels'
  // rounding: the error is at most the perimeter times a fraction of a pixel
  double covered = 0;
  for(int y = 0; y < 100; ++y)
    for(int x = 0; x < 100; ++x) covered += (255 - image.at(x, y).r) / 255.0;
  EXPECT_NEAR(covered, M_PI * 400, 0.1 * 2 * M_PI * 20);

  R::Image lines(100, 100);
  lines.draw_line(10, 20, 90, 20, {0, 0, 0}, 3);
  double ink = 0;
  for(int y = 0; y < 100; ++y)
    for(int x = 0; x < 100; ++x) ink += (255 - lines.at(x, y).r) / 255.0;
  // a 80 x 3 band plus two round caps of radius 1.5
  EXPECT_NEAR(ink, 80 * 3 + M_PI * 1.5 * 1.5, 12);
  EXPECT_EQ(lines.at(50, 20), (R::Rgb{0, 0, 0}));
  EXPECT_TRUE(is_background(lines.at(50, 24)));
  EXPECT_THROW(lines.at(100, 0), std::out_of_range);
  EXPECT_THROW(R::Image(-1, 3), HF::Invalid_input);
}

TEST(ColourMaps, NanIsMidGreyInEveryMap)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for(R::Colour_map map : {R::Colour_map::diverging, R::Colour_map::sequential, R::Colour_map::categorical})
    EXPECT_EQ(R::map_colour(nan, {-1, 1}, map), (R::Rgb{128, 128, 128})) << R::colour_map_name(map);
}

TEST(ColourMaps, RobustRangeIgnoresNanAndOutliersAndCanBeSymmetric)
{
  std::vector<double> values;
  for(int i = 0; i <= 100; ++i) values.push_back(0.1 + 0.01 * i);  // 0.1 .. 1.1
  values.push_back(std::numeric_limits<double>::quiet_NaN());
  values.push_back(1e6);   // spike
  values.push_back(-1e6);  // spike
  const R::Value_range plain = R::robust_range(values);
  EXPECT_GT(plain.lo, 0.09);
  EXPECT_LT(plain.hi, 1.11);
  EXPECT_LT(plain.lo, 0.2);
  EXPECT_GT(plain.hi, 1.0);
  const R::Value_range symmetric = R::robust_range(values, 2, 98, true);
  EXPECT_DOUBLE_EQ(symmetric.lo, -symmetric.hi);
  EXPECT_DOUBLE_EQ(symmetric.hi, std::max(std::abs(plain.lo), std::abs(plain.hi)));
  const R::Value_range constant = R::robust_range({2, 2, 2});
  EXPECT_LT(constant.lo, 2);
  EXPECT_GT(constant.hi, 2);
  const R::Value_range none = R::robust_range({std::numeric_limits<double>::quiet_NaN()});
  EXPECT_LT(none.lo, none.hi);
  EXPECT_THROW(R::robust_range(values, 50, 10), HF::Invalid_input);
}

TEST(ColourMaps, DivergingIsWhiteAtZeroBlueBelowRedAbove)
{
  const R::Value_range range{-2, 0.5};
  const R::Rgb zero = R::map_colour(0, range, R::Colour_map::diverging);
  EXPECT_GT(std::min({zero.r, zero.g, zero.b}), 235);
  const R::Rgb low = R::map_colour(-2, range, R::Colour_map::diverging);
  const R::Rgb high = R::map_colour(0.5, range, R::Colour_map::diverging);
  EXPECT_GT(low.b, low.r + 80);
  EXPECT_GT(high.r, high.b + 80);
  // clamped beyond the range ends, and each side saturates at its own end
  EXPECT_EQ(R::map_colour(-50, range, R::Colour_map::diverging), low);
  EXPECT_EQ(R::map_colour(50, range, R::Colour_map::diverging), high);
  // symmetric about 0 on a symmetric range: -v and +v are equally far from white
  for(double v : {0.1, 0.4, 0.8}) {
    const R::Rgb white{247, 247, 247};
    const double below = colour_distance(R::map_colour(-v, {-1, 1}, R::Colour_map::diverging), white);
    const double above = colour_distance(R::map_colour(v, {-1, 1}, R::Colour_map::diverging), white);
    EXPECT_NEAR(below / above, 1.0, 0.35) << v;
  }
}

TEST(ColourMaps, SequentialLuminanceIncreasesMonotonically)
{
  // The flattest stretch of the ramp gains about 16 luma per eighth of the range, i.e. 2 per
  // 1/64; rounding to 8 bits moves the luma of a sample by at most 0.5, so 65 samples must rise
  // strictly (finer sampling would compare rounding noise).
  double previous = -1;
  for(int i = 0; i <= 64; ++i) {
    const double l = luma(R::map_colour(i / 64.0, {0, 1}, R::Colour_map::sequential));
    EXPECT_GT(l, previous) << "sample " << i;
    previous = l;
  }
  EXPECT_GT(luma(R::map_colour(1, {0, 1}, R::Colour_map::sequential)) -
              luma(R::map_colour(0, {0, 1}, R::Colour_map::sequential)),
            150);
}

TEST(ColourMaps, CategoricalColoursAreDistinct)
{
  for(int a = 0; a < 12; ++a)
    for(int b = a + 1; b < 12; ++b)
      EXPECT_GT(colour_distance(R::categorical_colour(a), R::categorical_colour(b)), 60) << a << " vs " << b;
  for(int a = 0; a < 12; ++a)
    EXPECT_GT(colour_distance(R::categorical_colour(a), R::categorical_colour(-1)), 40) << a;
  EXPECT_EQ(R::categorical_colour(-1), R::categorical_colour(-7));
  EXPECT_NE(R::categorical_colour(12), R::categorical_colour(13));
  EXPECT_EQ(R::map_colour(3.2, {0, 10}, R::Colour_map::categorical), R::categorical_colour(3));
}

TEST(ColourMaps, ColourBarShowsTheRampAndLabels)
{
  R::Image image(400, 80);
  R::draw_colour_bar(image, 10, 5, 380, 70, {-1, 1}, R::Colour_map::diverging, "mean curvature");
  // the ramp's ends appear (blue on the left, red on the right) and the title left ink on top
  bool blue = false, red = false, title_ink = false;
  for(int y = 0; y < 80; ++y)
    for(int x = 0; x < 400; ++x) {
      const R::Rgb c = image.at(x, y);
      blue = blue || (c.b > c.r + 80 && x < 100);
      red = red || (c.r > c.b + 80 && x > 300);
      title_ink = title_ink || (y < 20 && c.r < 100 && c.g < 100 && c.b < 100);
    }
  EXPECT_TRUE(blue);
  EXPECT_TRUE(red);
  EXPECT_TRUE(title_ink);
  const std::vector<double> ticks = R::nice_ticks(-1, 1, 5);
  EXPECT_EQ(ticks.size(), 5u);
  EXPECT_DOUBLE_EQ(ticks[2], 0.0);
  EXPECT_EQ(R::format_number(1e-5), "1e-5");
  EXPECT_EQ(R::format_number(0.25), "0.25");
}

TEST(MeshRender, ViewsPointTheCameraAsDocumented)
{
  const Eigen::Vector3d forward(0, 0, 1), up(0, 1, 0);
  EXPECT_TRUE(R::front_view(forward, up).eye_direction.isApprox(forward));
  // with up +y and forward +z the subject's left is +x, so its right side is seen from -x
  EXPECT_TRUE(R::side_view(forward, up, true).eye_direction.isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(R::side_view(forward, up, false).eye_direction.isApprox(Eigen::Vector3d(1, 0, 0)));
}

TEST(MeshRender, IcosphereFillsTheExpectedDiscAndIsLitTowardsTheLight)
{
  const HF::Mesh mesh = unit_icosphere(2.0);
  R::Render_options options;
  options.width = options.height = 200;
  const R::Image image = R::render_mesh(mesh, {}, R::front_view({0, 0, 1}, {0, 1, 0}), {}, options);
  ASSERT_EQ(image.width(), 200);
  ASSERT_EQ(image.height(), 200);
  // the bounding sphere fills 94% of the side: radius 94 px around the centre (99.5, 99.5). The
  // level-3 icosphere's silhouette lies inside the sphere by at most the sagitta of an edge,
  // about 0.5% of the radius, and supersampling blurs the rim by one pixel.
  const double expected_radius = 0.94 * 100;
  int stray = 0, holes = 0;
  double upper_left = 0, lower_right = 0;
  int n_upper_left = 0, n_lower_right = 0;
  for(int y = 0; y < 200; ++y)
    for(int x = 0; x < 200; ++x) {
      const double d = std::hypot(x - 99.5, y - 99.5);
      const bool ink = !is_background(image.at(x, y));
      if(ink && d > expected_radius + 1.5) ++stray;
      if(!ink && d < 0.98 * expected_radius) ++holes;
      if(ink && d < 0.8 * expected_radius) {
        if(x < 90 && y < 90) upper_left += luma(image.at(x, y)), ++n_upper_left;
        if(x > 110 && y > 110) lower_right += luma(image.at(x, y)), ++n_lower_right;
      }
    }
  EXPECT_EQ(stray, 0);
  EXPECT_EQ(holes, 0);
  ASSERT_GT(n_upper_left, 100);
  ASSERT_GT(n_lower_right, 100);
  // the light sits above and to the left of the camera, so Lambert shading (cosine of the angle
  // to the light) is brighter on the upper-left quarter than on the lower-right one
  EXPECT_GT(upper_left / n_upper_left, lower_right / n_lower_right + 25);

  // the fitted camera agrees with what was drawn
  const R::Camera camera = R::fit_camera(mesh, R::front_view({0, 0, 1}, {0, 1, 0}), 200, 200);
  EXPECT_NEAR(camera.pixels_per_unit * camera.radius, expected_radius, 1e-6);
  const Eigen::Vector3d top = camera.project({0, 2, 0});
  EXPECT_NEAR(top.x(), 99.5, 1e-9);
  EXPECT_NEAR(top.y(), 99.5 - expected_radius, 1e-6);
}

TEST(MeshRender, VertexColoursAreInterpolatedAndFlatModeKeepsThem)
{
  const HF::Mesh mesh = unit_icosphere();
  std::vector<R::Rgb> colours(mesh.num_vertices());
  for(HF::Mesh::Vertex_index v : mesh.vertices())
    colours[v.idx()] = mesh.point(v).x() > 0 ? R::Rgb{220, 30, 30} : R::Rgb{30, 30, 220};
  R::Render_options options;
  options.width = options.height = 120;
  options.shade = false;
  const R::Image image = R::render_mesh(mesh, colours, R::front_view({0, 0, 1}, {0, 1, 0}), {}, options);
  // unshaded front faces show the vertex colours themselves: +x is on the right of a front view
  EXPECT_EQ(image.at(90, 60), (R::Rgb{220, 30, 30}));
  EXPECT_EQ(image.at(30, 60), (R::Rgb{30, 30, 220}));
  EXPECT_THROW(R::render_mesh(mesh, std::vector<R::Rgb>(3), R::front_view({0, 0, 1}, {0, 1, 0}), {}, options),
               HF::Invalid_input);
  EXPECT_THROW(R::render_mesh(mesh, {}, R::View{"bad", {0, 1, 0}, {0, 2, 0}}, {}, options), HF::Invalid_input);
}

TEST(MeshRender, DepthTestHidesPointsOnTheFarSide)
{
  const HF::Mesh mesh = unit_icosphere();
  const double s = std::sqrt(1 - 0.4 * 0.4);
  const R::Rgb near_colour{255, 0, 0}, far_colour{0, 255, 0};
  const std::vector<R::Labelled_point> points{{{-0.4, 0, s}, "near", near_colour},
                                              {{0.4, 0, -s}, "far", far_colour}};
  R::Render_options options;
  options.width = options.height = 200;
  const R::View view = R::front_view({0, 0, 1}, {0, 1, 0});
  const R::Image image = R::render_mesh(mesh, {}, view, points, options);
  const R::Camera camera = R::fit_camera(mesh, view, 200, 200);
  auto count_near = [&](const Eigen::Vector3d& where, R::Rgb colour) {
    const Eigen::Vector3d p = camera.project(where);
    int n = 0;
    for(int y = int(p.y()) - 8; y <= int(p.y()) + 8; ++y)
      for(int x = int(p.x()) - 8; x <= int(p.x()) + 8; ++x) n += colour_distance(image.at(x, y), colour) < 30;
    return n;
  };
  // a disc of radius 5 px has about 78 pixels of the full colour
  EXPECT_GT(count_near(points[0].position, near_colour), 40);
  EXPECT_EQ(count_near(points[1].position, far_colour), 0);
}

TEST(MeshRender, ViewsAreSideBySideWithATitleBand)
{
  const HF::Mesh mesh = unit_icosphere();
  R::Render_options options;
  options.width = 150;
  options.height = 120;
  options.title = "three views";
  const Eigen::Vector3d forward(0, 0, 1), up(0, 1, 0);
  const R::Image image = R::render_views(
    mesh, {}, {R::front_view(forward, up), R::side_view(forward, up, true), R::side_view(forward, up, false)}, {},
    options);
  EXPECT_EQ(image.width(), 450);
  EXPECT_GT(image.height(), 120);
  for(int panel = 0; panel < 3; ++panel) {
    int ink = 0;
    for(int y = image.height() / 2 - 10; y < image.height() / 2 + 10; ++y)
      for(int x = panel * 150 + 65; x < panel * 150 + 85; ++x) ink += !is_background(image.at(x, y));
    EXPECT_EQ(ink, 400) << "panel " << panel;
  }
}

TEST(Plot, PanelsHaveTheRequestedSizeAndInkInEachPanel)
{
  std::vector<R::Plot_panel> panels(3);
  for(int p = 0; p < 3; ++p) {
    panels[std::size_t(p)].title = "panel " + std::to_string(p);
    panels[std::size_t(p)].x_label = "mean edge length";
    panels[std::size_t(p)].y_label = "error";
    for(int s = 0; s < 3; ++s) {
      R::Plot_series series;
      series.label = "method " + std::to_string(s);
      for(int i = 0; i < 5; ++i) {
        const double h = 0.4 / std::pow(2.0, i);
        series.x.push_back(h);
        series.y.push_back((s + 1) * std::pow(h, s + 1));
      }
      panels[std::size_t(p)].series.push_back(series);
    }
  }
  panels[2].log_x = panels[2].log_y = false;
  panels[2].series[0].y[2] = std::numeric_limits<double>::quiet_NaN();
  const R::Image image = R::render_plot(panels, 2, 300, 220);
  ASSERT_EQ(image.width(), 600);
  ASSERT_EQ(image.height(), 440);
  for(int p = 0; p < 3; ++p) {
    const int x0 = p % 2 * 300, y0 = p / 2 * 220;
    int ink = 0, series_colour = 0;
    for(int y = y0; y < y0 + 220; ++y)
      for(int x = x0; x < x0 + 300; ++x) {
        ink += !is_background(image.at(x, y));
        series_colour += colour_distance(image.at(x, y), R::categorical_colour(1)) < 20;
      }
    EXPECT_GT(ink, 2000) << "panel " << p;
    EXPECT_GT(series_colour, 30) << "panel " << p;
  }
  // the fourth cell of the 2 x 2 grid stays empty
  int ink = 0;
  for(int y = 220; y < 440; ++y)
    for(int x = 300; x < 600; ++x) ink += !is_background(image.at(x, y));
  EXPECT_EQ(ink, 0);

  const fs::path dir = fresh_directory("plot");
  R::save_plot_png(dir / "plot.png", panels, 3, 200, 160);
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  ASSERT_TRUE(decode_with_libpng(read_bytes(dir / "plot.png"), width, height, rgb));
  EXPECT_EQ(width, 600);
  EXPECT_EQ(height, 160);
  R::Plot_panel bad;
  bad.series.push_back({"x and y differ", {1, 2}, {1}});
  EXPECT_THROW(R::render_plot({bad}), HF::Invalid_input);
  fs::remove_all(dir);
}

class RenderCommand : public ::testing::Test {
protected:
  void SetUp() override
  {
    dir_ = fresh_directory("cli");
    const HF::Mesh mesh = unit_icosphere();
    // an ASCII PLY with a float quality (the z coordinate) and an int label (the octant)
    std::ofstream out(dir_ / "sphere.ply");
    out << "ply\nformat ascii 1.0\nelement vertex " << mesh.number_of_vertices()
        << "\nproperty double x\nproperty double y\nproperty double z\nproperty float quality\nproperty int label\n"
        << "element face " << mesh.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for(HF::Mesh::Vertex_index v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << p.z() << ' '
          << (p.x() > 0) + 2 * (p.y() > 0) + 4 * (p.z() > 0) << '\n';
    }
    for(HF::Mesh::Face_index f : mesh.faces()) {
      out << 3;
      for(HF::Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) out << ' ' << v.idx();
      out << '\n';
    }
    std::ofstream(dir_ / "points.json")
      << R"({"landmarks": [{"name": "nose_tip", "position": [0, 0, 1]}, {"name": "by_vertex", "vertex": 0}]})";
  }
  void TearDown() override { fs::remove_all(dir_); }

  bool valid_png(const fs::path& path, int expected_width)
  {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    return decode_with_libpng(read_bytes(path), width, height, rgb) && width == expected_width && height > 100;
  }

  std::string quoted(const fs::path& path) const { return "\"" + path.string() + "\""; }

  fs::path dir_;
};

TEST_F(RenderCommand, WritesAPngForScalarLabelAndDefaultProperties)
{
  const fs::path in = dir_ / "sphere.ply";
  EXPECT_EQ(run_cli("render " + quoted(in) + " -o " + quoted(dir_ / "quality.png") + " --width 160 --height 160"), 0);
  EXPECT_TRUE(valid_png(dir_ / "quality.png", 160));
  EXPECT_EQ(run_cli("render " + quoted(in) + " -o " + quoted(dir_ / "label.png") +
                    " --property label --views front,right,left --width 120 --height 120 --labels " +
                    quoted(dir_ / "points.json")),
            0);
  EXPECT_TRUE(valid_png(dir_ / "label.png", 360));
  EXPECT_EQ(run_cli("render " + quoted(in) + " -o " + quoted(dir_ / "range.png") +
                    " --map diverging --range -0.5:0.5 --up +z --forward -y --width 100 --height 100"),
            0);
  EXPECT_TRUE(valid_png(dir_ / "range.png", 100));
  std::ofstream(dir_ / "points.csv") << "name,x,y,z\nnose_tip,0,0,1\nchin,0,-0.9,0.4\n";
  EXPECT_EQ(run_cli("render " + quoted(in) + " -o " + quoted(dir_ / "csv.png") + " --flat --width 100 --height 100 " +
                    "--labels " + quoted(dir_ / "points.csv")),
            0);
  EXPECT_TRUE(valid_png(dir_ / "csv.png", 100));
}

TEST_F(RenderCommand, BadInputGivesTheDocumentedExitCodes)
{
  const fs::path in = dir_ / "sphere.ply";
  // a missing or malformed file is bad input data: 2
  EXPECT_EQ(run_cli("render " + quoted(dir_ / "missing.ply") + " -o " + quoted(dir_ / "out.png")), 2);
  std::ofstream(dir_ / "garbage.ply") << "this is not a ply file\n";
  EXPECT_EQ(run_cli("render " + quoted(dir_ / "garbage.ply") + " -o " + quoted(dir_ / "out.png")), 2);
  std::ofstream(dir_ / "bad.json") << "{\"landmarks\": [ {\"name\": 3,, } ]";
  EXPECT_EQ(run_cli("render " + quoted(in) + " -o " + quoted(dir_ / "out.png") + " --labels " + quoted(dir_ / "bad.json")),
            2);
  // wrong usage: 1
  EXPECT_EQ(run_cli("render " + quoted(in)), 1);
  EXPECT_EQ(run_cli("render " + quoted(in) + " -o " + quoted(dir_ / "out.png") + " --property nonexistent"), 1);
  EXPECT_EQ(run_cli("render " + quoted(in) + " -o " + quoted(dir_ / "out.png") + " --range 1:0"), 1);
  EXPECT_EQ(run_cli("render " + quoted(in) + " -o " + quoted(dir_ / "out.png") + " --up +z --forward z"), 1);
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
}
