// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// head_features: the command-line tool of CGAL Head Features.
#include "cli_commands.h"
#include "cli_common.h"

#include <cstring>
#include <iostream>

namespace {
void print_overview(std::ostream& out)
{
  out << "usage: head_features COMMAND [ARGS] (head_features COMMAND --help for details)\n"
         "       head_features --version\n\ncommands:\n";
  for(const auto& c : CGAL_Head_features::cli::commands()) {
    out << "  " << c.name;
    for(std::size_t i = std::strlen(c.name); i < 12; ++i) out << ' ';
    out << c.summary << '\n';
  }
  out << '\n' << CGAL_Head_features::cli::exit_code_help;
}
} // namespace

int main(int argc, char** argv)
{
  namespace cli = CGAL_Head_features::cli;
  if(argc < 2) {
    print_overview(std::cerr);
    return cli::exit_usage;
  }
  const std::string name = argv[1];
  if(name == "--help" || name == "-h" || name == "help") {
    print_overview(std::cout);
    return cli::exit_ok;
  }
  if(name == "--version") {
    std::cout << "head_features " << CGAL_HEAD_FEATURES_VERSION << "\n";
    return cli::exit_ok;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for(const auto& c : cli::commands())
    if(name == c.name) return cli::run_guarded(name, c.run, args);
  std::cerr << "head_features: unknown command '" << name << "'\n";
  print_overview(std::cerr);
  return cli::exit_usage;
}
