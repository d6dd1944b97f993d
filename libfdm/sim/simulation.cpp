#include "libfdm/sim/simulation.h"

#include <cmath>

#include "libfdm/model/airspeed.h"
#include "libfdm/model/geodesy.h"
#include "libfdm/sim/dynamics.h"
#include "libfdm/sim/environment_stage.h"
#include "libfdm/sim/fcs_run.h"
#include "libfdm/sim/frames.h"
#include "libfdm/sim/ground_run.h"
#include "libfdm/sim/load.h"
#include "libfdm/sim/propagate.h"
#include "libfdm/sim/propulsion_run.h"
#include "libfdm/sim/winds.h"

namespace sortie {

namespace fs = std::filesystem;

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::kFinished:
      return "finished";
    case RunStatus::kTerminated:
      return "terminated";
    case RunStatus::kNonFinite:
      return "non-finite state";
    case RunStatus::kUnsupported:
      return "unsupported situation";
  }
  return "?";
}

namespace {

IcEnvironment make_ic_environment(const Planet& planet) {
  IcEnvironment env;
  env.planet = planet;
  const AtmosphereConfig cfg = make_atmosphere_config();
  env.air_at = [cfg](double h) {
    const AirState a = evaluate_atmosphere(cfg, AtmosphereInputs{}, h);
    return IcAir{a.temperature_r, a.pressure_psf, a.density_slug_ft3, a.sound_speed_fps};
  };
  env.sea_level = env.air_at(0.0);
  env.vcal_from_mach = [](double mach, double p) { return vcalibrated_from_mach(mach, p); };
  env.mach_from_vcal = [](double vc, double p) { return mach_from_vcalibrated(vc, p); };
  return env;
}

}  // namespace

// JSBSim's FGPropagate::SetInitialState and FGWinds::SetWindNED from the initial conditions.
void apply_initial_conditions(const Model& m, const InitialConditions& ic, State& s) {
  const Eigen::Vector3d omega(0.0, 0.0, m.planet.rotation_rad_s);
  s.x.epa = ic.epa_rad;
  const Eigen::Matrix3d Ti2ec = eci_to_ecef(s.x.epa);
  s.x.r_eci = Ti2ec.transpose() * ic.r_ecef_ft;
  const Eigen::Matrix3d Tec2l = ned_to_ecef(ic.r_ecef_ft, m.planet).transpose();
  const Eigen::Matrix3d Ti2b = quat_to_matrix(ic.q_local_to_body) * (Tec2l * Ti2ec);
  s.x.q_i2b = matrix_to_quat(Ti2b);
  s.x.v_eci = Ti2b.transpose() * ic.uvw_fps() + omega.cross(s.x.r_eci);
  s.x.w_bi = ic.pqr_rad_s + Ti2b * omega;
  const Eigen::Vector3d wind = ic.wind_ned_fps();
  s.v[m.s.wind_north] = wind[0];
  s.v[m.s.wind_east] = wind[1];
  s.v[m.s.wind_down] = wind[2];
  s.v[m.s.terrain_elev] = ic.terrain_elevation_ft;
  Geodetic start = ecef_to_geodetic(ic.r_ecef_ft, m.planet);
  start.h_ft = 0.0;
  const Eigen::Vector3d r_start = geodetic_to_ecef(start, m.planet);
  s.start = {start.lon_rad, start.lat_rad, r_start, start.cos_lat,
             ned_to_ecef(r_start, m.planet).transpose()};
}

namespace {

// FGXMLFileRead::LoadXMLDocument: ".xml" is appended to a file name without an extension (a
// script, an initialization file, a --logdirectivefile).
fs::path xml_file_name(fs::path file) {
  if (!file.has_extension()) file += ".xml";
  return file;
}

Element read_root(const fs::path& file, const char* expected) {
  Element e = parse_xml_file(xml_file_name(file));
  if (e.name != expected)
    e.fail("<" + e.name + "> found where <" + std::string(expected) + "> was expected");
  return e;
}

}  // namespace

Simulation Simulation::load(const RunOptions& o) {
  Simulation sim;
  sim.xml_ = std::make_shared<std::deque<Element>>();
  std::string aircraft = o.aircraft, init = o.initfile;
  const Element* script_el = nullptr;
  if (!o.script.empty()) {
    sim.xml_->push_back(read_root(o.root / o.script, "runscript"));
    script_el = &sim.xml_->back();
    const Element* use = script_el->child("use");
    if (!use) script_el->fail("<runscript> needs <use aircraft=... initialize=...>");
    if (aircraft.empty()) aircraft = use->attr_or("aircraft", "");
    if (init.empty()) init = use->attr_or("initialize", "");
  }
  if (aircraft.empty()) throw LoadError({}, "no aircraft given (use --script or --aircraft)");
  const LoadPaths paths = default_paths(o.root);
  const AircraftSource src = read_aircraft(paths, aircraft);
  std::vector<Element> directives;
  sim.model_ = std::make_shared<Model>(compile_model(src, paths, directives));
  Model& m = *sim.model_;
  FunctionCompiler fc{m.props, {}, {}};
  const fs::path script_dir = (o.root / o.script).parent_path();
  if (script_el) {
    // JSBSim loads a script's <output> directives (and the templates their file= brings, such
    // as unitconversions.xml) before its events, whose notify items may apply those templates.
    for (const Element* out : script_el->children_named("output")) {
      if (!out->has_attr("file")) continue;
      sim.xml_->push_back(merge_output_file(*out, {o.root, src.folder, script_dir}));
      for (const Element* f : sim.xml_->back().children_named("function"))
        if (f->attr_or("type", "") == "template") fc.add_template(*f);
    }
    sim.script_ = parse_script(*script_el, fc);
  }
  for (const auto& d : o.logdirectives) directives.push_back(read_root(o.root / d, "output"));
  if (sim.script_)
    for (const Element* e : sim.script_->outputs) directives.push_back(*e);
  for (auto& d : directives)
    sim.xml_->push_back(merge_output_file(d, {o.root, src.folder, script_dir}));
  const std::size_t first_output = sim.xml_->size() - directives.size();
  for (std::size_t i = first_output; i < sim.xml_->size(); ++i) {
    OutputParseOptions po;
    po.index = static_cast<int>(i - first_output);
    po.undefined = UndefinedOutputProperty::kSkip;  // JSBSim drops such columns with a warning
    sim.output_specs_.push_back(std::make_unique<OutputSpec>(parse_output((*sim.xml_)[i], fc, po)));
    for (const auto& w : sim.output_specs_.back()->warnings) sim.remarks_.push_back(w);
  }
  for (int p = 0; p <= static_cast<int>(IcProperty::kTargetNlf); ++p) {
    const auto ip = static_cast<IcProperty>(p);
    m.props.define(std::string(ic_property_name(ip)),
                   ic_property_writable(ip) ? kReadWrite : kRead);
  }
  m.props.finalize();
  sim.ic_slot_.assign(m.props.size(), -1);
  for (int p = 0; p <= static_cast<int>(IcProperty::kTargetNlf); ++p)
    sim.ic_slot_[*m.props.find(ic_property_name(static_cast<IcProperty>(p)))] = p;

  m.props.set_initial(m.s.sim_gravity_model, 1.0);
  m.props.set_initial(m.s.integ_rate_rot, 1.0);
  m.props.set_initial(m.s.integ_rate_trans, 3.0);
  m.props.set_initial(m.s.integ_pos_rot, 1.0);
  m.props.set_initial(m.s.integ_pos_trans, 4.0);
  m.props.set_initial(m.s.out_enabled, 1.0);
  m.props.set_initial(m.s.P_sl_psf, atmo::kStdSlPressurePsf);
  m.props.set_initial(m.s.cvode_rtol, 1e-10);
  m.props.set_initial(m.s.cvode_atol, 1e-8);
  State& s = sim.state_;
  s.v = m.props.initial_values();
  s.dt = o.dt ? *o.dt : (sim.script_ && sim.script_->dt > 0.0 ? sim.script_->dt : 1.0 / 120.0);
  s.v[m.s.sim_dt] = s.dt;
  init_systems(m, s);
  sim.ic_env_ = make_ic_environment(m.planet);
  sim.ic_ = InitialConditions::at_rest(m.planet);
  if (!init.empty()) {
    sim.xml_->push_back(read_root(src.folder / init, "initialize"));
    sim.ic_ = parse_initial_conditions(sim.xml_->back(), sim.ic_env_);
  }
  if (sim.script_) {
    sim.script_state_ = initial_script_state(*sim.script_);
    apply_local_properties(*sim.script_, s.v.data(), {});
    s.t = sim.script_->start_time;
  }
  // After the script's local properties, as JSBSim applies --property.
  for (const auto& [name, value] : o.properties) {
    auto id = m.props.find(name);
    if (!id) throw LoadError({}, "--property: unknown property \"" + name + "\"");
    sim.write_property(*id, value);  // ic/* set the initial conditions, as in JSBSim
  }
  if (o.run_seed) {
    s.rng = RngStream{*o.run_seed, 0};
    s.stream_run = *o.run_seed;
  }
  sim.end_time_ = o.end_time ? *o.end_time : (sim.script_ ? sim.script_->end_time : 0.0);
  sim.end_time_given_ = o.end_time.has_value();
  const fs::path out_dir = o.output_dir.empty() ? o.root : o.output_dir;
  if (o.outputs)
    for (const auto& spec : sim.output_specs_) sim.writers_.emplace_back(*spec, out_dir, s.dt);
  return sim;
}

void Simulation::restore(const Snapshot& snap) {
  state_ = snap.state;
  script_state_ = snap.script;
  ic_ = snap.ic;
  ended_ = false;
  trim_failed_ = false;  // a failed trim ends that run only
  status_ = RunStatus::kFinished;
  message_.clear();
}

void Simulation::run_ic() {
  const Model& m = *model_;
  state_.integration_suspended = true;
  state_.last_cg_set = false;  // FGMassBalance::InitModel
  apply_initial_conditions(m, ic_, state_);
  state_.v[m.s.sim_time] = state_.t;
  evaluate(m, state_);
  // FGFDMExec::RunIC runs the models twice; Propagate's inputs hold the accelerations of the
  // first pass (loaded before the second computes its own), and InitializeDerivatives fills the
  // multistep integrators' past with those. They differ when the first friction solve started
  // from zero multipliers: c1723's theta at 0.1 s was 0.5% off without this.
  const EomDerivative first_pass = state_.xdot;
  for (auto& w : writers_) w.open();
  evaluate(m, state_);
  for (auto& w : writers_) w.frame(state_.t, state_.v.data(), state_.rng);
  // JSBSim's RunIC starts the engines of the `running` initial condition after that frame.
  for (std::size_t n = 0; n < m.propulsion.engines.size(); ++n)
    if (ic_.engine_running(static_cast<unsigned>(n)))
      propulsion_init_running(m, state_, static_cast<int>(n));
  initialize_history(state_, first_pass);
  state_.integration_suspended = false;
}

State Simulation::initial_condition_state() const {
  State s = state_;
  apply_initial_conditions(*model_, ic_, s);
  const bool suspended = s.integration_suspended;
  s.integration_suspended = true;
  evaluate(*model_, s, Discrete::kHold);
  s.integration_suspended = suspended;
  return s;
}

void Simulation::reset(int mode) {
  reset_ground(*model_, state_);  // JSBSim re-initializes its models before the script
  if (mode & 1)
    for (auto& w : writers_) w.start_new_file();
  reset_winds(*model_, state_);
  reset_atmosphere(*model_, state_);
  reset_systems(*model_, state_);
  reset_propulsion(*model_, state_);
  if (script_) {
    ScriptHooks hooks;
    state_.t = reset_script(*script_, script_state_, state_.v.data(), hooks);
  } else {
    state_.t = 0.0;
  }
  if (!(mode & 2)) run_ic();
}

void Simulation::write_property(PropId id, double value) {
  const Model& m = *model_;
  state_.v[static_cast<std::size_t>(id)] = value;
  if (id == m.s.sim_reset) {
    reset(static_cast<int>(value));
  } else if (id == m.s.sim_do_simple_trim && on_trim) {
    request_trim(static_cast<int>(value));
  } else if (id == m.s.sim_do_linearization && on_linearize) {
    on_linearize(*this, static_cast<int>(value));
  } else if (int ip = ic_slot_[static_cast<std::size_t>(id)]; ip >= 0) {
    ic_set(ic_, ic_env_, static_cast<IcProperty>(ip), value);
  }
}

bool Simulation::check_finite() {
  const EomState& x = state_.x;
  const bool finite =
      x.r_eci.allFinite() && x.v_eci.allFinite() && x.q_i2b.allFinite() && x.w_bi.allFinite();
  if (!finite) {
    status_ = RunStatus::kNonFinite;
    message_ = "state became non-finite at t = " + std::to_string(state_.t) + " s";
    return false;
  }
  return true;
}

bool Simulation::step() {
  const Model& m = *model_;
  State& s = state_;
  if (!s.integration_suspended) {
    s.t += s.dt;
    ++s.frame;
  }
  s.v[m.s.sim_time] = s.t;
  s.v[m.s.sim_frame] = static_cast<double>(s.frame);
  bool keep_going = true;
  if (script_) {
    ScriptHooks hooks;
    hooks.write = [this](PropId id, double value) { write_property(id, value); };
    hooks.print = console;
    keep_going = !run_script(*script_, script_state_, s.t, s.dt, s.v.data(), s.rng, hooks);
    if (trim_failed_) return false;
    if (end_time_given_ && s.t > end_time_ + 0.99 * s.dt) keep_going = false;
  } else if (s.t > end_time_ + 0.99 * s.dt) {
    keep_going = false;
  }
  if (std::string error; !integrate(m, s, error)) {
    status_ = error.rfind("CVODE", 0) == 0 ? RunStatus::kNonFinite : RunStatus::kUnsupported;
    message_ = error + " at t = " + std::to_string(s.t) + " s";
    return false;
  }
  follow_cg_on_ground(m, s);
  evaluate(m, s);
  for (auto& w : writers_) w.frame(s.t, s.v.data(), s.rng);
  if (!check_finite()) return false;
  if (!keep_going)
    status_ = s.v[m.s.sim_terminate] != 0.0 ? RunStatus::kTerminated : RunStatus::kFinished;
  return keep_going;
}

void Simulation::request_trim(int mode) {
  const std::string reason = on_trim(*this, mode, ic_.target_nlf);
  if (reason.empty()) return;
  trim_failed_ = true;
  status_ = RunStatus::kTerminated;
  message_ = "trim failed: " + reason;
}

RunStatus Simulation::run() {
  run_ic();
  if (ic_.trim != TrimRequest::kNone && on_trim) {
    constexpr int kJsbsimMode[] = {-1, 0, 1, 2, 3, 4, 5};  // TrimRequest order
    request_trim(kJsbsimMode[static_cast<int>(ic_.trim)]);
    if (trim_failed_) return status_;
  }
  if (!check_finite()) return status_;
  while (step()) {
  }
  return status_;
}

}  // namespace sortie
