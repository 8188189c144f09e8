// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "cli_commands.h"

namespace CGAL_Head_features {
namespace cli {

const std::vector<Command>& commands()
{
  static const std::vector<Command> table{
    // subcommands: add one line per subcommand here
  };
  return table;
}

} // namespace cli
} // namespace CGAL_Head_features
