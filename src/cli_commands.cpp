// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "cli_commands.h"
#include "cli_common.h"

namespace CGAL_Head_features {
namespace cli {

const char* const without_terrain_support =
    "built without terrain support (GDAL or OpenCV imgproc was not found when it was configured, or "
    "HF_WITH_TERRAIN=OFF)";

#if !CGAL_HEAD_FEATURES_WITH_TERRAIN
int run_terrain_command(const std::vector<std::string>&)
{
  throw Usage_error(without_terrain_support);
}
#endif

const std::vector<Command>& commands()
{
  static const std::vector<Command> table{
    {"compare", "compare the curvature estimators on analytic surfaces (the study)", &run_compare},
    {"render", "draw a PLY mesh coloured by a vertex property (and landmarks) into a PNG", &run_render},
    {"curvature", "per-vertex curvature of a mesh, as PLY properties and CSV", &run_curvature_command},
    {"select", "threshold an evaluation and apply k-ring morphology", &run_select_command},
    {"auto", "find the important areas and landmarks of a head", &run_auto_command},
    {"areas", "find the important areas of a head (eyes, nose, lips, ears)", &run_areas_command},
#if CGAL_HEAD_FEATURES_WITH_TERRAIN
    {"terrain", "airborne points -> TIN -> slope, aspect, H, K grids (and tree crowns)", &run_terrain_command},
#else
    {"terrain", "(not in this build: built without terrain support)", &run_terrain_command},
#endif
    {"features", "find the features of each head area with its own recipe (seed 000 §4.5)", &run_features_command},
    {"landmarks", "find the control points of a head from its area features", &run_landmarks_command},
    {"face-model", "build the face shape model of annotated heads (for auto --face-model)", &run_face_model_command},
    // subcommands: add one line per subcommand here
  };
  return table;
}

} // namespace cli
} // namespace CGAL_Head_features
