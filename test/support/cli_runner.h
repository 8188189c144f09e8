// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_TEST_SUPPORT_CLI_RUNNER_H
#define CGAL_HEAD_FEATURES_TEST_SUPPORT_CLI_RUNNER_H

// Runs the head_features binary as a user would (no stdin, stdout and stderr captured), for the
// end-to-end tests of the subcommands.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace hf_test {

struct Cli_run {
  int exit_code = -1;
  std::string out, err;
};

inline std::string read_text(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// a fresh directory `<tmp>/<name>_<pid>`, emptied when first made in this process.
inline std::filesystem::path fresh_scratch_directory(const std::string& name)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// runs `head_features ARGUMENTS`, its output captured through files in `scratch`.
inline Cli_run run_head_features(const std::string& arguments, const std::filesystem::path& scratch)
{
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command =
      std::string(HF_CLI_PATH) + " " + arguments + " > " + out.string() + " 2> " + err.string() + " < /dev/null";
  const int status = std::system(command.c_str());
  Cli_run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

} // namespace hf_test

#endif // CGAL_HEAD_FEATURES_TEST_SUPPORT_CLI_RUNNER_H
