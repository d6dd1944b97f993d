// `sortie campaign`, `sortie replay` and `sortie export`.
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "campaign/driver.h"
#include "cli/commands.h"
#include "libfdm/parse/error.h"
#include "sortie_version.h"

namespace sortie::cli {

namespace {

std::optional<std::string> value_of(const std::string& arg, const std::string& key) {
  if (arg.rfind(key + "=", 0) == 0) return arg.substr(key.size() + 1);
  return std::nullopt;
}

// "--key=value" or "--key value".
bool take(const std::vector<std::string>& a, std::size_t& i, const std::string& key,
          std::string& out) {
  if (auto v = value_of(a[i], key)) return out = *v, true;
  if (a[i] == key && i + 1 < a.size()) return out = a[++i], true;
  return false;
}

bool to_int(const std::string& s, int& out) {
  try {
    std::size_t used = 0;
    out = std::stoi(s, &used);
    return used == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

std::string joined(const std::vector<std::string>& args, const char* cmd) {
  std::string s = std::string("sortie ") + cmd;
  for (const auto& a : args) s += " " + a;
  return s;
}

int fail(const std::string& m) {
  std::cerr << "sortie: " << m << "\n";
  return 2;
}

}  // namespace

int campaign_command(const std::vector<std::string>& args) {
  campaign::CampaignOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string v;
    int n = 0;
    if (take(args, i, "--jobs", v) || take(args, i, "-j", v)) {
      if (!to_int(v, n) || n < 1) return fail("--jobs needs a positive integer");
      o.jobs = n;
    } else if (take(args, i, "--runs", v)) {
      if (!to_int(v, n) || n < 1) return fail("--runs needs a positive integer");
      o.runs = n;
    } else if (take(args, i, "--output", v) || take(args, i, "-o", v)) {
      o.output = v;
    } else if (take(args, i, "--resume", v)) {
      o.resume = v;
    } else if (take(args, i, "--root", v)) {
      o.root = v;
    } else if (args[i] == "--quiet") {
      o.progress = false;
    } else if (args[i] == "--help") {
      std::cout << "usage: sortie campaign FILE [--jobs N] [--runs N] [--output ARCHIVE.h5] "
                   "[--resume ARCHIVE.h5] [--root DIR] [--quiet]\n"
                   "       mpirun -np N sortie campaign FILE ...\n";
      return 0;
    } else if (args[i].rfind("-", 0) == 0 || !o.file.empty()) {
      return fail("campaign: unexpected argument \"" + args[i] + "\"");
    } else {
      o.file = args[i];
    }
  }
  if (o.file.empty()) return fail("campaign: no campaign file given (see sortie campaign --help)");
  o.provenance = {{"sortie_version", SORTIE_VERSION},
                  {"git_commit", SORTIE_GIT_COMMIT},
                  {"git_dirty", SORTIE_GIT_DIRTY ? "true" : "false"},
                  {"build_type", SORTIE_BUILD_TYPE},
                  {"command_line", joined(args, "campaign")}};
  try {
    const auto s = campaign::run_campaign(o);
    if (s.is_writer)
      std::cout << "campaign: " << s.done_now << " runs in " << s.seconds << " s ("
                << (s.seconds > 0 ? s.done_now / s.seconds : 0.0) << " runs/s), " << s.failed
                << " failed; archive " << s.archive.string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what()), 1;
  }
}

namespace {

bool parse_archive_run(const std::vector<std::string>& args, std::string& archive, int& k,
                       std::vector<std::string>& rest) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string v;
    if (take(args, i, "--run", v)) {
      if (!to_int(v, k) || k < 0) return false;
    } else {
      (archive.empty() ? archive : rest.emplace_back()) = args[i];
    }
  }
  return !archive.empty() && k >= 0;
}

}  // namespace

int replay_command(const std::vector<std::string>& args) {
  std::string archive;
  int k = -1;
  std::vector<std::string> rest;
  if (!parse_archive_run(args, archive, k, rest) || !rest.empty())
    return fail("usage: sortie replay ARCHIVE.h5 --run K");
  try {
    const auto rep = campaign::replay_run(archive, k, campaign::file_sha256("/proc/self/exe"));
    for (const auto& w : rep.warnings) std::cerr << "sortie: warning: " << w << "\n";
    for (const auto& d : rep.differences) std::cout << "  differs: " << d << "\n";
    std::cout << "replay of run " << k << ": status " << rep.status
              << (rep.message.empty() ? "" : " (" + rep.message + ")") << "; "
              << (rep.identical ? "bitwise identical" : "DIFFERENT") << "\n";
    return rep.identical ? 0 : 1;
  } catch (const std::exception& e) {
    return fail(e.what()), 1;
  }
}

int export_command(const std::vector<std::string>& args, const std::string& exe) {
  std::string archive;
  int k = -1;
  std::vector<std::string> rest;
  if (!parse_archive_run(args, archive, k, rest) || rest.size() != 1)
    return fail("usage: sortie export ARCHIVE.h5 --run K DIR");
  try {
    const std::string cmd = campaign::export_run(archive, k, rest[0], exe);
    std::cout << "exported run " << k << " to " << rest[0] << "; run it with " << rest[0]
              << "/run.sh\n  (" << cmd << ")\n";
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what()), 1;
  }
}

}  // namespace sortie::cli
