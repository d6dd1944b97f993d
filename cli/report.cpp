// `sortie report ARCHIVE [--output DIR]`: hands the archive to the report generator
// (reports/sortie_report.py, run with Debian's python3, which has matplotlib, h5py and numpy).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace sortie::cli {

namespace {

namespace fs = std::filesystem;

// The generator: $SORTIE_REPORTS_DIR, else the source tree it was built from, else an install
// layout (<prefix>/bin/sortie beside <prefix>/share/sortie/reports).
std::optional<fs::path> find_generator() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SORTIE_REPORTS_DIR")) dirs.emplace_back(env);
#ifdef SORTIE_REPORTS_DIR
  dirs.emplace_back(SORTIE_REPORTS_DIR);
#endif
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(self.parent_path().parent_path() / "share" / "sortie" / "reports");
  for (const auto& d : dirs) {
    fs::path script = d / "sortie_report.py";
    if (fs::is_regular_file(script, ec)) return script;
  }
  return std::nullopt;
}

std::string python_interpreter() {
  if (const char* env = std::getenv("SORTIE_PYTHON")) return env;
  return "/usr/bin/python3";  // Debian's, where python3-matplotlib/h5py/numpy land
}

// Runs argv without a shell (archive names may hold any character); returns its exit code.
int spawn(const std::vector<std::string>& argv) {
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  pid_t pid = fork();
  if (pid < 0) return 1;
  if (pid == 0) {
    execv(cargv[0], cargv.data());
    std::cerr << "sortie report: cannot run " << argv[0] << "\n";
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

void print_report_help() {
  std::cout << "usage: sortie report ARCHIVE [--output DIR]\n"
               "  writes DIR/index.html (self-contained) and one PNG per figure;\n"
               "  DIR defaults to <archive name>-report/ beside the archive\n";
}

}  // namespace

int report_command(const std::vector<std::string>& args) {
  std::string archive, output;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") return print_report_help(), 0;
    if (a == "--output" && i + 1 < args.size()) {
      output = args[++i];
    } else if (a.rfind("--output=", 0) == 0) {
      output = a.substr(9);
    } else if (a.rfind("--", 0) != 0 && archive.empty()) {
      archive = a;
    } else {
      std::cerr << "sortie report: unexpected argument \"" << a
                << "\" (see sortie report --help)\n";
      return 2;
    }
  }
  if (archive.empty()) return print_report_help(), 2;
  if (!fs::is_regular_file(archive)) {
    std::cerr << "sortie report: no archive at " << archive << "\n";
    return 1;
  }
  auto script = find_generator();
  if (!script) {
    std::cerr << "sortie report: reports/sortie_report.py not found (set SORTIE_REPORTS_DIR)\n";
    return 1;
  }
  std::vector<std::string> argv = {python_interpreter(), script->string(), archive};
  if (!output.empty()) argv.insert(argv.end(), {"--output", output});
  return spawn(argv);
}

}  // namespace sortie::cli
