// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "point_cloud_output.h"

#include "atomic_output.h"

namespace CGAL_Head_features {

void write_las_file(const std::filesystem::path& path, const Terrain_point_cloud& cloud, const Las_write_options& options,
                    const std::vector<std::filesystem::path>& inputs)
{
  write_file_atomically(path, [&](std::ostream& os) { write_las_point_cloud(os, cloud, options); }, true, inputs);
}

} // namespace CGAL_Head_features
