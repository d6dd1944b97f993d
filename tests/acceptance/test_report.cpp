// `sortie report` on synthetic archives written here with h5py in the agreed layout (so this
// test does not depend on the campaign code): every figure exists, is a valid PNG of non-trivial
// size, index.html embeds each of them and references nothing else, and failed or partial
// archives still get a report.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "tests/support/reference.h"

namespace fs = std::filesystem;
using sortie::test::make_temp_dir;
using sortie::test::run_command;
using sortie::test::sortie_exe;

namespace {

// kind = full (every section), partial (only pending runs), failed (every run an error).
constexpr const char* kMakeArchive = R"PY(
import sys, h5py, numpy as np
path, kind = sys.argv[1], sys.argv[2]
rng = np.random.default_rng(7)
s = h5py.string_dtype()
n = 40
with h5py.File(path, "w") as f:
    p = f.create_group("provenance")
    for k in ["sortie_version", "git_commit", "git_dirty", "compiler", "flags", "libraries", "host",
              "command_line", "start_time", "end_time"]:
        p.attrs[k] = "value-of-" + k
    d = f.create_dataset("inputs/file_000", data="<campaign/>", dtype=s)
    d.attrs["path"] = "campaigns/synthetic.xml"
    d.attrs["role"] = "campaign"
    d.attrs["sha256"] = "ab" * 32
    f.create_dataset("campaign/definition", data="<campaign name='synthetic'/>", dtype=s)
    f["campaign"].attrs.update(dict(name="synthetic", seed=42, runs=n, sampler="lhs"))
    x = rng.normal(size=(n, 3))
    if kind != "partial":
        f.create_dataset("samples/values", data=x)
        f.create_dataset("samples/names", data=["mass", "cg_x", "wind"], dtype=s)
        f.create_dataset("samples/units", data=["slug", "in", "fps"], dtype=s)
        f.create_dataset("samples/origins", data=["normal", "uniform", "normal"], dtype=s)
    st = np.zeros(n, np.int32)
    msg = [""] * n
    if kind == "failed":
        st[:] = 4
        msg = ["engine file missing: run %d" % i for i in range(n)]
    elif kind == "full":
        st[:30] = 1; st[[3, 17]] = 2; st[25] = 3
        msg[3] = msg[17] = "peak roll rate above 200 deg/s"; msg[25] = "non-finite state at t=3.2"
    f.create_dataset("runs/status", data=st)
    f.create_dataset("runs/message", data=msg, dtype=s)
    f.create_dataset("runs/seed", data=np.arange(n, dtype=np.uint64))
    f.create_dataset("runs/wall_time", data=rng.uniform(0.1, 0.2, n))
    if kind != "full":
        sys.exit(0)
    m = np.column_stack([2 * x[:, 0] + 0.3 * rng.normal(size=n), x[:, 1] ** 3, rng.normal(size=n),
                         28.5 + 0.01 * x[:, 2], -80.6 + 0.01 * rng.normal(size=n)])
    m[30:] = np.nan; m[25] = np.nan
    f.create_dataset("metrics/values", data=m)
    f.create_dataset("metrics/names", data=["peak_p", "alt_loss", "t_recover", "impact_latitude",
                                            "impact_longitude"], dtype=s)
    f.create_dataset("metrics/units", data=["deg/s", "ft", "s", "deg", "deg"], dtype=s)
    f.create_dataset("timeseries/names", data=["time", "velocities/p-rad_sec", "attitude/phi-rad",
                                               "position/h-sl-ft"], dtype=s)
    for r in range(30):
        tt = np.arange(0, 10.0 if r != 25 else 3.2, 0.05)
        f.create_dataset("timeseries/run_%06d" % r,
                         data=np.column_stack([tt, np.sin(tt + x[r, 0]), 0.3 * tt * x[r, 1], 1000 - 5 * tt]))
    f.create_dataset("trim/values", data=rng.normal(size=(3, 4)))
    f.create_dataset("trim/names", data=["alpha", "elevator", "throttle", "cost"], dtype=s)
    f.create_dataset("trim/units", data=["deg", "", "", ""], dtype=s)
    for k in range(2):
        f.create_dataset("linear/case_%d/A" % k, data=np.array(
            [[-1.2, 3.0 + k, 0, 0], [-2.0, -0.8, 0, 0], [0, 0, -0.01, 0.2], [0, 0, -0.1, -0.02]]))
)PY";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    std::uint32_t v = (std::uint8_t(bytes[i]) << 16) | (std::uint8_t(bytes[i + 1]) << 8) |
                      std::uint8_t(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) out += kAlphabet[(v >> k) & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = std::uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= std::uint8_t(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) |
         (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}

// PNG signature, IHDR first with a plausible size, IEND last (ISO/IEC 15948 sections 5.2, 11.2).
void expect_valid_png(const fs::path& p) {
  std::string b = slurp(p);
  SCOPED_TRACE(p.string());
  ASSERT_GT(b.size(), 5000u) << "a figure this small is blank";
  EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(b.substr(12, 4), "IHDR");
  EXPECT_GE(be32(b, 16), 300u);  // width [px]
  EXPECT_GE(be32(b, 20), 150u);  // height [px]
  EXPECT_EQ(b.substr(b.size() - 8, 4), "IEND");
}

fs::path make_archive(const fs::path& dir, const std::string& kind) {
  fs::path script = dir / "make_archive.py";
  std::ofstream(script) << kMakeArchive;
  fs::path archive = dir / (kind + ".h5");
  auto r = run_command("/usr/bin/python3 make_archive.py " + archive.string() + " " + kind, dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return archive;
}

std::set<std::string> pngs_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") out.insert(e.path().filename().string());
  return out;
}

// Every src/href in the page is an embedded image or an in-page anchor, and each PNG on disk
// is embedded byte for byte.
void expect_self_contained(const fs::path& outdir) {
  std::string page = slurp(outdir / "index.html");
  int refs = 0;
  // std::regex recurses per character and overflows the stack on megabyte pages: scan by hand.
  for (const std::string attr : {" src=\"", " href=\""}) {
    for (auto at = page.find(attr); at != std::string::npos; at = page.find(attr, at + 1)) {
      std::string target = page.substr(at + attr.size(), 40);
      ++refs;
      EXPECT_TRUE(target.rfind("data:image/png;base64,", 0) == 0 || target.rfind("#", 0) == 0)
          << "external reference " << target;
    }
  }
  EXPECT_GT(refs, 0);
  EXPECT_EQ(page.find("url("), std::string::npos) << "CSS must not load anything";
  for (const auto& name : pngs_in(outdir)) {
    std::string encoded = base64(slurp(outdir / name));
    EXPECT_NE(page.find("src=\"data:image/png;base64," + encoded + "\""), std::string::npos)
        << name << " is written but not embedded";
  }
}

}  // namespace

TEST(Report, FullArchiveHasEveryFigureEmbedded) {
  fs::path dir = make_temp_dir("report_full");
  fs::path archive = make_archive(dir, "full");
  auto r = run_command(sortie_exe().string() + " report " + archive.string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  fs::path outdir = dir / "full-report";  // the default: <archive name>-report beside it
  ASSERT_TRUE(fs::is_regular_file(outdir / "index.html")) << r.output;
  // Channel names follow /timeseries/names after its leading "time" column.
  std::set<std::string> want = {"status.png",
                                "sensitivity.png",
                                "scatter.png",
                                "footprint.png",
                                "eigenvalues.png",
                                "envelope_00_velocities_p-rad_sec.png",
                                "envelope_02_position_h-sl-ft.png"};
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(std::count_if(fs::directory_iterator(outdir), {},
                            [&](auto& e) {
                              return e.path().filename().string().rfind(
                                         "envelope_0" + std::to_string(c), 0) == 0;
                            }),
              1);
  for (int m = 0; m < 5; ++m)
    EXPECT_EQ(std::count_if(fs::directory_iterator(outdir), {},
                            [&](auto& e) {
                              return e.path().filename().string().rfind(
                                         "metric_0" + std::to_string(m), 0) == 0;
                            }),
              1);
  std::set<std::string> have = pngs_in(outdir);
  for (const auto& w : want) EXPECT_TRUE(have.count(w)) << w << " missing";
  EXPECT_EQ(have.size(), want.size() + 1 + 5);  // + envelope_01 and the 5 metrics
  for (const auto& name : have) expect_valid_png(outdir / name);
  expect_self_contained(outdir);
  std::string page = slurp(outdir / "index.html");
  // Traceability, failure reasons and the Wilson interval: 3 of 30 completed runs failed,
  // Wilson 95% [0.0346, 0.2562] (Wilson 1927 score interval, z = 1.96, worked by hand).
  for (const char* s : {"value-of-git_commit", "abababab", "peak roll rate above 200 deg/s",
                        "non-finite state at t=3.2", "0.0346", "0.2562", "case_1"})
    EXPECT_NE(page.find(s), std::string::npos) << s;
}

TEST(Report, PartialAndFailedArchivesStillReport) {
  fs::path dir = make_temp_dir("report_partial");
  for (const std::string kind : {"partial", "failed"}) {
    fs::path archive = make_archive(dir, kind);
    fs::path outdir = dir / ("out-" + kind);
    auto r = run_command(
        sortie_exe().string() + " report " + archive.string() + " --output " + outdir.string(),
        dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_TRUE(fs::is_regular_file(outdir / "index.html"));
    for (const auto& name : pngs_in(outdir)) expect_valid_png(outdir / name);
    expect_self_contained(outdir);
    std::string page = slurp(outdir / "index.html");
    EXPECT_EQ(page.find("could not be drawn"), std::string::npos) << kind << ": a section broke";
    const char* expected =
        kind == "partial" ? "40 runs are still pending" : "engine file missing: run 39";
    EXPECT_NE(page.find(expected), std::string::npos) << kind;
  }
}

TEST(Report, MissingOrCorruptArchiveFails) {
  fs::path dir = make_temp_dir("report_bad");
  std::ofstream(dir / "junk.h5") << "not hdf5";
  EXPECT_NE(run_command(sortie_exe().string() + " report junk.h5", dir).exit_code, 0);
  EXPECT_NE(run_command(sortie_exe().string() + " report absent.h5", dir).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "junk-report" / "index.html"));
}
