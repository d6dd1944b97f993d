#include "tests/support/reference.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>

namespace sortie::test {

std::filesystem::path reference_dir() {
  std::filesystem::path p = SORTIE_REFERENCE_DIR;
  if (!std::filesystem::is_directory(p))
    ADD_FAILURE() << "reference data not found at " << p
                  << " (tests read ../shared/reference in place; it must be present)";
  return p;
}

std::filesystem::path source_dir() { return SORTIE_SOURCE_DIR; }

std::filesystem::path sortie_exe() {
  if (const char* e = std::getenv("SORTIE_EXE"); e && *e) return e;
  return std::filesystem::path(SORTIE_BINARY_DIR) / "cli" / "sortie";
}

void write_file(const std::filesystem::path& file, const std::string& text) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  out << text;
  if (!out) ADD_FAILURE() << "cannot write " << file;
}

std::filesystem::path make_temp_dir(const std::string& tag) {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    auto p = std::filesystem::temp_directory_path() /
             ("sortie-" + tag + "-" + std::to_string(rd()) + std::to_string(attempt));
    if (std::filesystem::create_directory(p)) return p;
  }
  throw std::runtime_error("cannot create a temporary directory");
}

CommandResult run_command(const std::string& command, const std::filesystem::path& cwd) {
  std::string full = "cd '" + cwd.string() + "' && " + command + " 2>&1";
  CommandResult r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(full.c_str(), "r"), pclose);
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe.get())) r.output.append(buf.data(), n);
  int status = pclose(pipe.release());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace sortie::test
