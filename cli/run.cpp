#include <iostream>

#include "cli/commands.h"

namespace sortie::cli {
int run_command(const std::vector<std::string>&) {
  std::cerr << "sortie run: not built yet\n";
  return 1;
}
int catalog_command(const std::vector<std::string>&) {
  std::cerr << "sortie catalog: not built yet\n";
  return 1;
}
}  // namespace sortie::cli
