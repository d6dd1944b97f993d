#pragma once
// Helpers shared by tests: where the reference data and the sortie executable are, temporary
// directories, running a command. Tests that need ../shared/reference fail (never skip) when it
// is missing.
#include <filesystem>
#include <string>

namespace sortie::test {

// ../shared/reference as configured at build time; ADD_FAILURE()s and returns the path anyway
// when it does not exist, so the calling test fails.
std::filesystem::path reference_dir();
std::filesystem::path source_dir();
// The sortie executable under test (SORTIE_EXE from CTest, else <build>/cli/sortie).
std::filesystem::path sortie_exe();
// A fresh empty directory under the system temp dir, unique per call.
std::filesystem::path make_temp_dir(const std::string& tag);
// Writes `text` to `file`, creating its directories.
void write_file(const std::filesystem::path& file, const std::string& text);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Runs `command` through /bin/sh in `cwd`, capturing output.
CommandResult run_command(const std::string& command, const std::filesystem::path& cwd);

}  // namespace sortie::test
