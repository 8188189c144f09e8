// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_RASTER_IMAGE_H
#define CGAL_HEAD_FEATURES_RASTER_IMAGE_H

// An RGB image with the few drawing primitives the pictures need (anti-aliased lines and discs,
// rectangles, text in a built-in 5x7 bitmap font) and PNG output through libpng. No display, no
// window system: everything renders offscreen so the CLI and the tests can produce pictures.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace CGAL_Head_features {
namespace render {

struct Rgb {
  std::uint8_t r, g, b;
};

inline bool operator==(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
inline bool operator!=(Rgb a, Rgb b) { return !(a == b); }

/// the colour `a + t (b - a)`, with `t` clamped to [0, 1].
Rgb mix(Rgb a, Rgb b, double t);

/// an RGB image, row-major, origin at the top-left pixel, x to the right and y downwards.
class Image {
public:
  /// creates a `width` x `height` image filled with `background`; throws `Invalid_input` for a
  /// negative size or one above 32768 pixels per side.
  Image(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  /// the pixel at (x, y); throws `std::out_of_range` outside the image.
  Rgb& at(int x, int y);
  const Rgb& at(int x, int y) const;
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// the pixels, row by row, 3 bytes each (what PNG encoding needs).
  const Rgb* data() const { return pixels_.data(); }
  Rgb* data() { return pixels_.data(); }

  /// blends `c` into pixel (x, y) with opacity `alpha` in [0, 1]; does nothing outside the image.
  void blend(int x, int y, Rgb c, double alpha);
  /// fills the half-open pixel rectangle [x0, x1) x [y0, y1) (corners in any order), clipped.
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);
  /// draws the outline of [x0, x1) x [y0, y1), one pixel wide, clipped.
  void draw_rect(int x0, int y0, int x1, int y1, Rgb c);
  /// draws an anti-aliased segment between pixel-centre coordinates, `thickness` pixels wide.
  void draw_line(double x0, double y0, double x1, double y1, Rgb c, double thickness = 1);
  /// fills an anti-aliased disc centred on pixel-centre coordinates (cx, cy).
  void fill_circle(double cx, double cy, double radius, Rgb c);
  /// draws `text` with its top-left corner at (x, y) in the built-in 5x7 font, each font pixel
  /// a `scale` x `scale` block; '\n' starts a new line, characters outside ASCII 32..126 show as '?'.
  void draw_text(int x, int y, const std::string& text, Rgb c, int scale = 1);
  /// draws `text` rotated a quarter turn counter-clockwise (reading upwards), the top-left
  /// corner of its bounding box at (x, y); used for vertical axis labels.
  void draw_text_vertical(int x, int y, const std::string& text, Rgb c, int scale = 1);
  /// the width in pixels of the longest line of `text` as `draw_text` draws it.
  int text_width(const std::string& text, int scale = 1) const;
  /// the height in pixels of `text` as `draw_text` draws it (7 per line plus 3 between lines).
  int text_height(const std::string& text, int scale = 1) const;
  /// copies `other` with its top-left corner at (x, y), clipped.
  void blit(const Image& other, int x, int y);

private:
  int width_, height_;
  std::vector<Rgb> pixels_;
};

/// the PNG (8-bit RGB, no interlace) encoding of `image`; throws `Io_error` if libpng fails.
std::vector<unsigned char> encode_png(const Image& image);

/// decodes a PNG held in memory into an RGB image (grey, palette and alpha are converted;
/// alpha is dropped); throws `Io_error` for data that is not a PNG.
Image decode_png(const std::vector<unsigned char>& bytes);

/// writes `image` as a PNG to `path` atomically (`write_file_atomically`: a temporary file in the
/// same directory, flushed and renamed over `path`), so readers never see a half-written picture;
/// missing parent directories are created. Throws `Io_error` naming the path and the reason on
/// failure; no temporary file is left behind.
void save_png(const std::filesystem::path& path, const Image& image);

/// reads a PNG file; throws `Io_error` naming the path on failure.
Image load_png(const std::filesystem::path& path);

} // namespace render
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_RASTER_IMAGE_H
