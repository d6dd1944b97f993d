#pragma once
#include <string>
#include <vector>

namespace sortie::cli {
int run_command(const std::vector<std::string>& args);
int catalog_command(const std::vector<std::string>& args);
int trim_command(const std::vector<std::string>& args);
int linearize_command(const std::vector<std::string>& args);
int check_model_command(const std::vector<std::string>& args);
int report_command(const std::vector<std::string>& args);
}  // namespace sortie::cli
