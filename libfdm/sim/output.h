#pragma once
// JSBSim output directives (<output name=".." type="CSV" rate="10"> ... </output>) and the files
// they write. parse_output() compiles a directive once into a const OutputSpec; an OutputWriter
// owns the open file, the frame counter and the reset numbering of one spec, and writes header
// and rows byte for byte as JSBSim's FGOutputTextFile does.
//
// Layout JSBSim writes: "Time", then the ON groups in output_groups_in_order(), then <property>
// columns, then <function> columns; CSV is comma separated, TABULAR tab separated; Time with 10
// significant digits, properties and functions with 18 (%.18g: "-0", "4.9283928077823267e-05").
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "libfdm/model/function.h"
#include "libfdm/model/properties.h"
#include "libfdm/model/random.h"
#include "libfdm/parse/element.h"
#include "libfdm/sim/output_groups.h"

namespace sortie {

enum class OutputType {
  kCsv,      // comma separated text file
  kTabular,  // tab separated text file
  kIgnored,  // SOCKET, FLIGHTGEAR, TERMINAL, NONE: accepted, nothing is written (see warnings)
};

// One column: value = expr(v) * scale printed with `precision` significant digits.
struct OutputColumn {
  std::string caption;
  Expr expr;
  double scale = 1.0;
  int precision = 18;
};

// Columns of the vehicle-dependent groups, which only the model knows (JSBSim: aero functions of
// each axis then the other aero functions, FCS components of every channel in order, per-gear
// and per-engine strings). An empty list means "the vehicle has none".
struct VehicleOutputColumns {
  std::vector<OutputColumn> coefficients;      // precision 6 in JSBSim
  std::vector<OutputColumn> fcs;               // precision 9
  std::vector<OutputColumn> ground_reactions;  // per gear; the six totals are added here
  std::vector<OutputColumn> propulsion;        // written only when there is an engine
  int ground_totals_precision = 6;             // 10 when the last gear is not a BOGEY
  bool provided = false;  // false: the model built none; an ON group then warns
};

// What to do with a <property> that is not defined when the directive is parsed.
enum class UndefinedOutputProperty {
  kReference,  // props.reference(): later definitions work, finalize() fails on the rest
  kSkip,       // JSBSim: drop the column with a warning (needs the model fully defined first)
};

struct OutputParseOptions {
  UndefinedOutputProperty undefined = UndefinedOutputProperty::kReference;
  int index = 0;  // position among the run's outputs: simulation/output[index]/...
  const VehicleOutputColumns* vehicle = nullptr;
};

struct OutputSpec {
  std::string name;       // name= as written (file name relative to the output directory)
  std::string type_name;  // type= upper-cased
  OutputType type = OutputType::kCsv;
  std::string delimiter = ",";
  double rate_hz = 1.0;      // [Hz] clamped to [0, 1000] as JSBSim does; 0 disables the output
  std::uint32_t groups = 0;  // bit (1 << int(OutputGroup)) per ON group
  bool console = false;      // name="COUT": rows go to standard output
  std::vector<OutputColumn> columns;  // every column after Time, in file order
  PropId enabled_prop = kNoProp;      // simulation/output[index]/enabled
  PropId rate_prop = kNoProp;         // simulation/output[index]/log_rate_hz
  std::vector<std::string> warnings;  // "file:line: ..." for what JSBSim warns about and skips
  SourceLoc loc;

  bool has(OutputGroup g) const { return (groups >> static_cast<int>(g)) & 1u; }
  bool writes_file() const { return type != OutputType::kIgnored && !console; }
};

// Compile one <output> element. Template functions (<function type="template">) found in it are
// added to fc.templates (the element must outlive fc, as for every template). Throws LoadError
// with file:line for a missing name, an unknown type, a group value other than ON/OFF, a bad
// rate, or an apply= naming no template.
OutputSpec parse_output(const Element& output_el, FunctionCompiler& fc,
                        const OutputParseOptions& options = {});

// JSBSim's <output file="x.xml" ...>: the file's root must be <output>; its attributes are added
// where the element has none, and its children follow the element's own. `search_dirs` are tried
// in order for a relative path (".xml" is appended when the name has no extension). Returns the
// element unchanged when it has no file= attribute.
Element merge_output_file(const Element& output_el,
                          const std::vector<std::filesystem::path>& search_dirs);

// printf("%.*g"), i.e. std::ostream's default float format at that precision.
std::string format_output_number(double value, int precision);

// The open file and counters of one spec. Calling sequence, mirroring JSBSim's executive:
//   open()                  at RunIC, before its model pass (FGOutputFile::InitModel)
//   frame(t, v, rng)        once per model pass: RunIC's (t = 0, due) and every Run() after it,
//                           but not while trimming or holding. When a reset happens inside a
//                           Run(), the rest of that Run() is one more pass at t = 0; that is why
//                           JSBSim's second row after a reset comes one frame early
//                           (c172_cruise_8K: 0.0916663 = 11 dt, versus 12 dt in the first file).
//   start_new_file()        on simulation/reset with the new-output flag, before the reset's
//                           open(): files are name, stem_0.ext, stem_1.ext, ...
//   write_row(t, v, rng)    simulation/force-output (writes whatever the counter says)
class OutputWriter {
 public:
  // `spec` must outlive the writer. `dt` [s] is the frame period the rate is counted in.
  OutputWriter(const OutputSpec& spec, std::filesystem::path output_dir, double dt);
  ~OutputWriter();
  OutputWriter(OutputWriter&&) noexcept;
  OutputWriter& operator=(OutputWriter&&) noexcept;
  OutputWriter(const OutputWriter&) = delete;
  OutputWriter& operator=(const OutputWriter&) = delete;

  // (Re)open the current file (truncating it), write the header, restart the frame count so the
  // next frame is due. Returns false (and disables this writer) when the file cannot be opened;
  // error() says why.
  bool open();
  void start_new_file();
  void close();

  // One model pass: advance the counter; write a row when due and enabled. Returns true when a
  // row was written.
  bool frame(double sim_time, const double* v, RngStream& rng);
  void write_row(double sim_time, const double* v, RngStream& rng);
  // Advance the counter only; true when this pass is due (JSBSim's FGModel::Run).
  bool tick();

  // JSBSim's SetRateHz: frames per row = int(0.5 + 1 / (dt * hz)); hz <= 0 disables.
  void set_rate_hz(double hz);
  double rate_hz() const;  // effective rate, 1 / (frames * dt)
  unsigned frames_per_row() const { return rate_; }
  const std::filesystem::path& current_path() const { return path_; }
  const std::string& error() const { return error_; }
  std::string header_line() const;  // without the newline
  std::string row_line(double sim_time, const double* v, RngStream& rng) const;

 private:
  bool enabled(const double* v);
  void emit(const std::string& line);

  const OutputSpec* spec_;
  std::filesystem::path dir_;
  std::filesystem::path path_;
  double dt_;             // [s]
  unsigned rate_ = 1;     // frames per row
  unsigned counter_ = 1;  // JSBSim's exe_ctr
  bool rate_enabled_ = true;
  bool open_failed_ = false;
  double rate_seen_;     // last simulation/output/log_rate_hz value acted upon [Hz]
  int next_suffix_ = 0;  // n of the next stem_n.ext
  std::string error_;
  struct FileCloser {
    void operator()(std::FILE* f) const;
  };
  std::unique_ptr<std::FILE, FileCloser> file_;
};

}  // namespace sortie
