// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "raster_image.h"

#include "atomic_output.h"

#include <CGAL_Head_features/exceptions.h>

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace CGAL_Head_features {
namespace render {

static_assert(sizeof(Rgb) == 3, "Image rows are handed to libpng as packed 8-bit RGB");

namespace {

constexpr int glyph_columns = 5;
constexpr int glyph_rows = 7;
constexpr int glyph_advance = glyph_columns + 1;
constexpr int line_advance = glyph_rows + 3;

// One row per byte, the leftmost column in bit 4; glyphs for ASCII 32..126, drawn for this
// project (lower-case descenders are folded into the 7 rows so that every glyph fits one box).
constexpr std::uint8_t font_5x7[95][glyph_rows] = {
  {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, // 32 space
  {0x04, 0x04, 0x04, 0x04, 0x04, 0x00, 0x04}, // 33 !
  {0x0a, 0x0a, 0x0a, 0x00, 0x00, 0x00, 0x00}, // 34 "
  {0x0a, 0x0a, 0x1f, 0x0a, 0x1f, 0x0a, 0x0a}, // 35 #
  {0x04, 0x0f, 0x14, 0x0e, 0x05, 0x1e, 0x04}, // 36 $
  {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}, // 37 %
  {0x0c, 0x12, 0x14, 0x08, 0x15, 0x12, 0x0d}, // 38 &
  {0x04, 0x04, 0x08, 0x00, 0x00, 0x00, 0x00}, // 39 quote
  {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}, // 40 (
  {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}, // 41 )
  {0x00, 0x04, 0x15, 0x0e, 0x15, 0x04, 0x00}, // 42 *
  {0x00, 0x04, 0x04, 0x1f, 0x04, 0x04, 0x00}, // 43 +
  {0x00, 0x00, 0x00, 0x00, 0x0c, 0x04, 0x08}, // 44 ,
  {0x00, 0x00, 0x00, 0x1f, 0x00, 0x00, 0x00}, // 45 -
  {0x00, 0x00, 0x00, 0x00, 0x00, 0x0c, 0x0c}, // 46 .
  {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}, // 47 /
  {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}, // 48 0
  {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e}, // 49 1
  {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}, // 50 2
  {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e}, // 51 3
  {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}, // 52 4
  {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e}, // 53 5
  {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}, // 54 6
  {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}, // 55 7
  {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}, // 56 8
  {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}, // 57 9
  {0x00, 0x0c, 0x0c, 0x00, 0x0c, 0x0c, 0x00}, // 58 :
  {0x00, 0x0c, 0x0c, 0x00, 0x0c, 0x04, 0x08}, // 59 ;
  {0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}, // 60 <
  {0x00, 0x00, 0x1f, 0x00, 0x1f, 0x00, 0x00}, // 61 =
  {0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}, // 62 >
  {0x0e, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}, // 63 ?
  {0x0e, 0x11, 0x01, 0x0d, 0x15, 0x15, 0x0e}, // 64 @
  {0x0e, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11}, // 65 A
  {0x1e, 0x11, 0x11, 0x1e, 0x11, 0x11, 0x1e}, // 66 B
  {0x0e, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0e}, // 67 C
  {0x1c, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1c}, // 68 D
  {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x1f}, // 69 E
  {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x10}, // 70 F
  {0x0e, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0f}, // 71 G
  {0x11, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11}, // 72 H
  {0x0e, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e}, // 73 I
  {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0c}, // 74 J
  {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}, // 75 K
  {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1f}, // 76 L
  {0x11, 0x1b, 0x15, 0x15, 0x11, 0x11, 0x11}, // 77 M
  {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}, // 78 N
  {0x0e, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}, // 79 O
  {0x1e, 0x11, 0x11, 0x1e, 0x10, 0x10, 0x10}, // 80 P
  {0x0e, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0d}, // 81 Q
  {0x1e, 0x11, 0x11, 0x1e, 0x14, 0x12, 0x11}, // 82 R
  {0x0f, 0x10, 0x10, 0x0e, 0x01, 0x01, 0x1e}, // 83 S
  {0x1f, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}, // 84 T
  {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}, // 85 U
  {0x11, 0x11, 0x11, 0x11, 0x11, 0x0a, 0x04}, // 86 V
  {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0a}, // 87 W
  {0x11, 0x11, 0x0a, 0x04, 0x0a, 0x11, 0x11}, // 88 X
  {0x11, 0x11, 0x11, 0x0a, 0x04, 0x04, 0x04}, // 89 Y
  {0x1f, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1f}, // 90 Z
  {0x0e, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0e}, // 91 [
  {0x00, 0x10, 0x08, 0x04, 0x02, 0x01, 0x00}, // 92 backslash
  {0x0e, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0e}, // 93 ]
  {0x04, 0x0a, 0x11, 0x00, 0x00, 0x00, 0x00}, // 94 ^
  {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1f}, // 95 _
  {0x08, 0x04, 0x02, 0x00, 0x00, 0x00, 0x00}, // 96 `
  {0x00, 0x00, 0x0e, 0x01, 0x0f, 0x11, 0x0f}, // 97 a
  {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x1e}, // 98 b
  {0x00, 0x00, 0x0e, 0x10, 0x10, 0x11, 0x0e}, // 99 c
  {0x01, 0x01, 0x0d, 0x13, 0x11, 0x11, 0x0f}, // 100 d
  {0x00, 0x00, 0x0e, 0x11, 0x1f, 0x10, 0x0e}, // 101 e
  {0x06, 0x09, 0x08, 0x1c, 0x08, 0x08, 0x08}, // 102 f
  {0x00, 0x0f, 0x11, 0x11, 0x0f, 0x01, 0x0e}, // 103 g
  {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11}, // 104 h
  {0x04, 0x00, 0x0c, 0x04, 0x04, 0x04, 0x0e}, // 105 i
  {0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0c}, // 106 j
  {0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12}, // 107 k
  {0x0c, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e}, // 108 l
  {0x00, 0x00, 0x1a, 0x15, 0x15, 0x11, 0x11}, // 109 m
  {0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}, // 110 n
  {0x00, 0x00, 0x0e, 0x11, 0x11, 0x11, 0x0e}, // 111 o
  {0x00, 0x00, 0x1e, 0x11, 0x1e, 0x10, 0x10}, // 112 p
  {0x00, 0x00, 0x0f, 0x11, 0x0f, 0x01, 0x01}, // 113 q
  {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}, // 114 r
  {0x00, 0x00, 0x0f, 0x10, 0x0e, 0x01, 0x1e}, // 115 s
  {0x08, 0x08, 0x1c, 0x08, 0x08, 0x09, 0x06}, // 116 t
  {0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0d}, // 117 u
  {0x00, 0x00, 0x11, 0x11, 0x11, 0x0a, 0x04}, // 118 v
  {0x00, 0x00, 0x11, 0x11, 0x15, 0x15, 0x0a}, // 119 w
  {0x00, 0x00, 0x11, 0x0a, 0x04, 0x0a, 0x11}, // 120 x
  {0x00, 0x00, 0x11, 0x11, 0x0f, 0x01, 0x0e}, // 121 y
  {0x00, 0x00, 0x1f, 0x02, 0x04, 0x08, 0x1f}, // 122 z
  {0x02, 0x04, 0x04, 0x08, 0x04, 0x04, 0x02}, // 123 {
  {0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}, // 124 |
  {0x08, 0x04, 0x04, 0x02, 0x04, 0x04, 0x08}, // 125 }
  {0x00, 0x00, 0x08, 0x15, 0x02, 0x00, 0x00}, // 126 ~
};

const std::uint8_t* glyph(char ch)
{
  const int code = static_cast<unsigned char>(ch);
  return font_5x7[(code >= 32 && code <= 126) ? code - 32 : '?' - 32];
}

// calls block(u, v) for the top-left corner of every inked `scale` x `scale` block of `text`,
// in text coordinates (u to the right, v downwards, origin at the top-left of the text box)
template <class Block>
void for_each_ink_block(const std::string& text, int scale, Block block)
{
  int u = 0, v = 0;
  for(char ch : text) {
    if(ch == '\n') {
      u = 0;
      v += line_advance * scale;
      continue;
    }
    const std::uint8_t* rows = glyph(ch);
    for(int row = 0; row < glyph_rows; ++row)
      for(int column = 0; column < glyph_columns; ++column)
        if(rows[row] & (1u << (glyph_columns - 1 - column))) block(u + column * scale, v + row * scale);
    u += glyph_advance * scale;
  }
}

double segment_distance(double px, double py, double x0, double y0, double x1, double y1)
{
  const double dx = x1 - x0, dy = y1 - y0;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / length2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
}

std::uint8_t channel_mix(std::uint8_t a, std::uint8_t b, double t)
{
  return static_cast<std::uint8_t>(std::lround(a + t * (double(b) - double(a))));
}

} // namespace

Rgb mix(Rgb a, Rgb b, double t)
{
  t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  return {channel_mix(a.r, b.r, t), channel_mix(a.g, b.g, t), channel_mix(a.b, b.b, t)};
}

Image::Image(int width, int height, Rgb background) : width_(width), height_(height)
{
  constexpr int max_side = 32768;
  if(width < 0 || height < 0 || width > max_side || height > max_side)
    throw Invalid_input("Image: size " + std::to_string(width) + "x" + std::to_string(height) +
                        " is outside 0.." + std::to_string(max_side));
  pixels_.assign(std::size_t(width) * std::size_t(height), background);
}

Rgb& Image::at(int x, int y)
{
  if(!contains(x, y))
    throw std::out_of_range("Image::at(" + std::to_string(x) + ", " + std::to_string(y) + ") outside " +
                            std::to_string(width_) + "x" + std::to_string(height_));
  return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
}

const Rgb& Image::at(int x, int y) const { return const_cast<Image*>(this)->at(x, y); }

void Image::blend(int x, int y, Rgb c, double alpha)
{
  if(!contains(x, y) || !(alpha > 0)) return;
  Rgb& pixel = pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
  pixel = alpha >= 1 ? c : mix(pixel, c, alpha);
}

void Image::fill_rect(int x0, int y0, int x1, int y1, Rgb c)
{
  if(x0 > x1) std::swap(x0, x1);
  if(y0 > y1) std::swap(y0, y1);
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_);
  y1 = std::min(y1, height_);
  for(int y = y0; y < y1; ++y)
    std::fill_n(pixels_.begin() + std::ptrdiff_t(y) * width_ + x0, std::max(0, x1 - x0), c);
}

void Image::draw_rect(int x0, int y0, int x1, int y1, Rgb c)
{
  if(x0 > x1) std::swap(x0, x1);
  if(y0 > y1) std::swap(y0, y1);
  if(x0 == x1 || y0 == y1) return;
  fill_rect(x0, y0, x1, y0 + 1, c);
  fill_rect(x0, y1 - 1, x1, y1, c);
  fill_rect(x0, y0, x0 + 1, y1, c);
  fill_rect(x1 - 1, y0, x1, y1, c);
}

void Image::draw_line(double x0, double y0, double x1, double y1, Rgb c, double thickness)
{
  if(!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1) || !(thickness > 0))
    return;
  // a line thinner than a pixel is drawn one pixel wide and proportionally transparent, which
  // keeps its perceived weight without the gaps of a sub-pixel coverage estimate
  const double opacity = std::min(1.0, thickness);
  const double half = std::max(thickness, 1.0) / 2;
  const int xa = std::max(0, int(std::floor(std::min(x0, x1) - half - 1)));
  const int xb = std::min(width_ - 1, int(std::ceil(std::max(x0, x1) + half + 1)));
  const int ya = std::max(0, int(std::floor(std::min(y0, y1) - half - 1)));
  const int yb = std::min(height_ - 1, int(std::ceil(std::max(y0, y1) + half + 1)));
  for(int y = ya; y <= yb; ++y)
    for(int x = xa; x <= xb; ++x) {
      // the coverage of a pixel by a band of half-width `half` is about half + 0.5 - distance
      const double coverage = half + 0.5 - segment_distance(x, y, x0, y0, x1, y1);
      if(coverage > 0) blend(x, y, c, std::min(1.0, coverage) * opacity);
    }
}

void Image::fill_circle(double cx, double cy, double radius, Rgb c)
{
  if(!std::isfinite(cx) || !std::isfinite(cy) || !(radius > 0)) return;
  const int xa = std::max(0, int(std::floor(cx - radius - 1)));
  const int xb = std::min(width_ - 1, int(std::ceil(cx + radius + 1)));
  const int ya = std::max(0, int(std::floor(cy - radius - 1)));
  const int yb = std::min(height_ - 1, int(std::ceil(cy + radius + 1)));
  for(int y = ya; y <= yb; ++y)
    for(int x = xa; x <= xb; ++x) {
      const double coverage = radius + 0.5 - std::hypot(x - cx, y - cy);
      if(coverage > 0) blend(x, y, c, std::min(1.0, coverage));
    }
}

void Image::draw_text(int x, int y, const std::string& text, Rgb c, int scale)
{
  scale = std::max(1, scale);
  for_each_ink_block(text, scale, [&](int u, int v) { fill_rect(x + u, y + v, x + u + scale, y + v + scale, c); });
}

void Image::draw_text_vertical(int x, int y, const std::string& text, Rgb c, int scale)
{
  scale = std::max(1, scale);
  const int length = text_width(text, scale);
  for_each_ink_block(text, scale, [&](int u, int v) {
    fill_rect(x + v, y + length - u - scale, x + v + scale, y + length - u, c);
  });
}

int Image::text_width(const std::string& text, int scale) const
{
  scale = std::max(1, scale);
  std::size_t longest = 0, current = 0;
  for(char ch : text) {
    current = ch == '\n' ? 0 : current + 1;
    longest = std::max(longest, current);
  }
  return longest == 0 ? 0 : int(longest) * glyph_advance * scale - scale;
}

int Image::text_height(const std::string& text, int scale) const
{
  scale = std::max(1, scale);
  const int lines = 1 + int(std::count(text.begin(), text.end(), '\n'));
  return text.empty() ? 0 : lines * line_advance * scale - (line_advance - glyph_rows) * scale;
}

void Image::blit(const Image& other, int x, int y)
{
  const int xa = std::max(0, x), xb = std::min(width_, x + other.width_);
  if(xa >= xb) return;
  for(int row = std::max(0, y); row < std::min(height_, y + other.height_); ++row)
    std::copy_n(other.pixels_.begin() + std::ptrdiff_t(row - y) * other.width_ + (xa - x), xb - xa,
                pixels_.begin() + std::ptrdiff_t(row) * width_ + xa);
}

namespace {

struct Png_failure {
  std::string message;
};

void record_png_error(png_structp png, png_const_charp message)
{
  auto* failure = static_cast<Png_failure*>(png_get_error_ptr(png));
  if(failure) failure->message = message ? message : "unknown libpng error";
  png_longjmp(png, 1);
}

void ignore_png_warning(png_structp, png_const_charp) {}

void append_to_vector(png_structp png, png_bytep data, png_size_t length)
{
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flush_nothing(png_structp) {}

struct Memory_source {
  const std::vector<unsigned char>* bytes;
  std::size_t position;
};

void read_from_memory(png_structp png, png_bytep data, png_size_t length)
{
  auto* source = static_cast<Memory_source*>(png_get_io_ptr(png));
  if(source->position + length > source->bytes->size()) png_error(png, "truncated PNG data");
  std::memcpy(data, source->bytes->data() + source->position, length);
  source->position += length;
}

// Everything libpng can longjmp over is created before setjmp and owned by the caller, so no
// C++ destructor is skipped.
bool encode_into(const Image& image, std::vector<unsigned char>& out, std::vector<png_bytep>& rows,
                 Png_failure& failure)
{
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, record_png_error, ignore_png_warning);
  if(!png) {
    failure.message = "cannot create the libpng write structure";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if(!info) {
    png_destroy_write_struct(&png, nullptr);
    failure.message = "cannot create the libpng info structure";
    return false;
  }
  if(setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, append_to_vector, flush_nothing);
  png_set_IHDR(png, info, png_uint_32(image.width()), png_uint_32(image.height()), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // level 6 with adaptive filters: renders with flat regions compress well, and fast
  png_set_compression_level(png, 6);
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool decode_into(const std::vector<unsigned char>& bytes, std::vector<unsigned char>& pixels,
                 std::vector<png_bytep>& rows, png_uint_32& width, png_uint_32& height, Png_failure& failure)
{
  if(bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) {
    failure.message = "not a PNG (bad signature)";
    return false;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, record_png_error, ignore_png_warning);
  if(!png) {
    failure.message = "cannot create the libpng read structure";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if(!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    failure.message = "cannot create the libpng info structure";
    return false;
  }
  Memory_source source{&bytes, 0};  // trivially destructible, so longjmp may skip it
  if(setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &source, read_from_memory);
  png_read_info(png, info);
  width = png_get_image_width(png, info);
  height = png_get_image_height(png, info);
  const int colour_type = png_get_color_type(png, info);
  if(png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if(colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if(colour_type == PNG_COLOR_TYPE_GRAY || colour_type == PNG_COLOR_TYPE_GRAY_ALPHA) {
    if(png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
    png_set_gray_to_rgb(png);
  }
  if(colour_type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  if(png_get_rowbytes(png, info) != std::size_t(width) * 3 || width > 32768 || height > 32768) {
    png_destroy_read_struct(&png, &info, nullptr);
    failure.message = "unsupported PNG layout";
    return false;
  }
  pixels.resize(std::size_t(width) * height * 3);
  rows.resize(height);
  for(png_uint_32 y = 0; y < height; ++y) rows[y] = pixels.data() + std::size_t(y) * width * 3;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

} // namespace

std::vector<unsigned char> encode_png(const Image& image)
{
  if(image.width() == 0 || image.height() == 0) throw Io_error("encode_png: a PNG cannot have an empty side");
  std::vector<unsigned char> out;
  out.reserve(std::size_t(image.width()) * image.height() / 4 + 1024);
  std::vector<png_bytep> rows(std::size_t(image.height()));
  // libpng takes non-const row pointers but does not write through them when encoding
  auto* first = reinterpret_cast<png_bytep>(const_cast<Rgb*>(image.data()));
  for(int y = 0; y < image.height(); ++y) rows[std::size_t(y)] = first + std::size_t(y) * image.width() * 3;
  Png_failure failure;
  if(!encode_into(image, out, rows, failure)) throw Io_error("encode_png: " + failure.message);
  return out;
}

Image decode_png(const std::vector<unsigned char>& bytes)
{
  std::vector<unsigned char> pixels;
  std::vector<png_bytep> rows;
  png_uint_32 width = 0, height = 0;
  Png_failure failure;
  if(!decode_into(bytes, pixels, rows, width, height, failure)) throw Io_error("decode_png: " + failure.message);
  Image image{int(width), int(height)};
  std::memcpy(image.data(), pixels.data(), pixels.size());
  return image;
}

void save_png(const std::filesystem::path& path, const Image& image)
{
  const std::vector<unsigned char> bytes = encode_png(image);
  write_file_atomically(
    path,
    [&bytes](std::ostream& out) { out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size())); },
    true);
}

Image load_png(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Io_error(path.string() + ": cannot open: " + std::strerror(errno));
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return decode_png(bytes);
  } catch(const Io_error& e) {
    throw Io_error(path.string() + ": " + e.what());
  }
}

} // namespace render
} // namespace CGAL_Head_features
