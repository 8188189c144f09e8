// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_POINT_CLOUD_OUTPUT_H
#define CGAL_HEAD_FEATURES_SRC_POINT_CLOUD_OUTPUT_H

// Point clouds written to files the house way: complete or absent, never over an input.

#include <CGAL_Head_features/terrain/point_cloud_io.h>

#include <filesystem>
#include <vector>

namespace CGAL_Head_features {

/// writes `cloud` as a LAS file with `write_las_point_cloud()` through `write_file_atomically()`.
/// \param inputs files that must not be overwritten
/// \throws Invalid_input for a cloud the layout cannot hold, Io_error "<file>: <reason>" when writing fails
void write_las_file(const std::filesystem::path& path, const Terrain_point_cloud& cloud, const Las_write_options& options = {},
                    const std::vector<std::filesystem::path>& inputs = {});

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_SRC_POINT_CLOUD_OUTPUT_H
