// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_COLOUR_MAPS_H
#define CGAL_HEAD_FEATURES_COLOUR_MAPS_H

// Colour maps for per-vertex scalars (curvature, errors) and labels (regions, areas), the value
// range they span, and a colour bar that explains them in a picture.

#include "raster_image.h"

#include <string>
#include <vector>

namespace CGAL_Head_features {
namespace render {

enum class Colour_map {
  diverging,   ///< blue - white - red; white at 0 when the range contains 0 (each side saturates at its end)
  sequential,  ///< dark violet - blue - green - yellow (viridis-like), luminance increasing with the value
  categorical  ///< the value rounded to an integer label, `categorical_colour(label)`
};

struct Value_range {
  double lo, hi;
};

/// the colour map called "diverging", "sequential" or "categorical"; throws `Invalid_input` otherwise.
Colour_map parse_colour_map(const std::string& name);
const char* colour_map_name(Colour_map map);

/// returns the [lower, upper] percentiles (0..100, linear interpolation between order statistics)
/// of the finite `values`, so that a few outliers (curvature spikes at irregular vertices) do not
/// wash out the picture; `symmetric` widens it to [-m, m] with m = max(|lo|, |hi|). NaN and
/// infinities are ignored; no finite value gives [0, 1], and an empty interval is widened
/// around its value so that the result always has lo < hi. Throws `Invalid_input` for
/// percentiles outside 0 <= lower <= upper <= 100.
Value_range robust_range(const std::vector<double>& values, double lower_percentile = 2,
                         double upper_percentile = 98, bool symmetric = false);

/// maps `value` to a colour; values outside `range` are clamped to its ends and NaN is mid grey
/// (128, 128, 128), so that missing estimates stay visible without looking like data.
Rgb map_colour(double value, Value_range range, Colour_map map);

/// the colour for region / area `label`: 12 well separated colours for 0..11, further labels
/// get hues spaced by the golden angle, and a negative label (unassigned) is light grey.
Rgb categorical_colour(int label);

/// the mid grey used for NaN, and the light grey used for negative labels.
constexpr Rgb missing_value_colour{128, 128, 128};
constexpr Rgb unlabelled_colour{205, 205, 205};

/// draws a colour bar filling the box (x, y, width, height): `title` on top, the colour ramp,
/// and tick labels at round values (for `categorical`, one swatch per integer label in the
/// range); horizontal when width >= height, vertical otherwise.
void draw_colour_bar(Image& image, int x, int y, int width, int height, Value_range range, Colour_map map,
                     const std::string& title);

/// formats `value` with `significant` digits, short exponents ("1e-5", "2.5e+3"), no "-0".
std::string format_number(double value, int significant = 3);

/// about `target_count` round values (1, 2 or 5 times a power of ten apart) inside [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target_count = 5);

} // namespace render
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_COLOUR_MAPS_H
