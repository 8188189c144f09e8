// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_PLOT_H
#define CGAL_HEAD_FEATURES_PLOT_H

// Simple line plots written as PNG: convergence curves of the estimator study (log-log error
// against edge length) and similar small multiples, without any plotting library.

#include "raster_image.h"

#include <filesystem>
#include <string>
#include <vector>

namespace CGAL_Head_features {
namespace render {

/// one curve; points with a NaN coordinate, or a non-positive one on a log axis, are skipped and
/// break the line.
struct Plot_series {
  std::string label;
  std::vector<double> x, y;
};

struct Plot_panel {
  std::string title, x_label, y_label;
  bool log_x = true, log_y = true;
  std::vector<Plot_series> series;
};

/// draws `panels` in a grid of min(columns, panels.size()) columns, each panel `panel_width` x
/// `panel_height` pixels with a frame, ticks (every decade on log axes, round 1-2-5 steps on
/// linear ones) and grid lines, each series as markers joined by lines in its own colour and
/// marker shape, and a legend in the corner with the fewest points. Throws `Invalid_input` for
/// no panels, columns < 1, panels smaller than 160 x 120, or series whose x and y differ in size.
Image render_plot(const std::vector<Plot_panel>& panels, int columns = 2, int panel_width = 480,
                  int panel_height = 360);

/// `render_plot` written to `path` with `save_png` (atomically; `Io_error` on failure).
void save_plot_png(const std::filesystem::path& path, const std::vector<Plot_panel>& panels, int columns = 2,
                   int panel_width = 480, int panel_height = 360);

} // namespace render
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_PLOT_H
