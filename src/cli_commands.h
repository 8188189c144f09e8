// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_SRC_CLI_COMMANDS_H
#define CGAL_HEAD_FEATURES_SRC_CLI_COMMANDS_H

// The subcommands of `head_features`; each takes the arguments after its name, may throw the
// exceptions of cli_common.h / exceptions.h, and returns an exit code.

#include <string>
#include <vector>

namespace CGAL_Head_features {
namespace cli {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
};

/// every subcommand, in the order `head_features --help` lists them.
const std::vector<Command>& commands();

/// what a command that needs the terrain tools says in a build without them (HF_WITH_TERRAIN).
extern const char* const without_terrain_support;


int run_compare(const std::vector<std::string>& args);  // cli_compare.cpp
int run_render(const std::vector<std::string>& args);  // cli_render.cpp
int run_curvature_command(const std::vector<std::string>& args);
int run_select_command(const std::vector<std::string>& args);
int run_auto_command(const std::vector<std::string>& args);   // cli_head.cpp
int run_areas_command(const std::vector<std::string>& args);  // cli_head.cpp
int run_face_model_command(const std::vector<std::string>& args);  // cli_head.cpp
int run_features_command(const std::vector<std::string>& args);   // cli_head_steps.cpp
int run_landmarks_command(const std::vector<std::string>& args);  // cli_head_steps.cpp
int run_terrain_command(const std::vector<std::string>& args);  // cli_terrain.cpp, or cli_commands.cpp without terrain
// subcommand entry points: add one declaration per subcommand here

} // namespace cli
} // namespace CGAL_Head_features

#endif
