#pragma once
// Flight control, autopilot and <system> components (JSBSim's FGFCS and its FGFCSComponent
// family): the compiled part (SystemsModel, in Model) and what they change during a run
// (SystemsState, in State).
//
// Every component is one FcsComponent; which fields matter depends on `kind`. The run state of
// all components lives in SystemsState::x at each component's offset `xs` (filter histories,
// integrals, actuator memories, delay buffers), so copying State resets them exactly.
#include <cstdint>
#include <string>
#include <vector>

#include "libfdm/model/function.h"
#include "libfdm/model/random.h"

namespace sortie {

// A number or a property with an optional "-" sign (JSBSim's FGParameterValue/FGPropertyValue).
struct FcsValue {
  PropId id = kNoProp;  // kNoProp: the constant `value`
  double sign = 1.0;
  double value = 0.0;
  double get(const double* v) const { return id == kNoProp ? value : sign * v[id]; }
  bool is_constant() const { return id == kNoProp; }
};

// A property a component writes. JSBSim ties some FCS properties in linked groups (writing
// fcs/elevator-pos-rad also sets -deg and mag-...-rad); `twin` and `mag` carry those links.
struct FcsTarget {
  PropId id = kNoProp;
  PropId twin = kNoProp;  // the other angle form, written as value * twin_scale
  double twin_scale = 1.0;
  PropId mag = kNoProp;  // |value * mag_scale| (the radian magnitude)
  double mag_scale = 1.0;
};

enum class FcsKind : std::uint8_t {
  kSummer,
  kPureGain,
  kScheduledGain,
  kAeroScale,
  kSwitch,
  kKinematic,
  kDeadband,
  kFunction,
  kPid,
  kLag,
  kLeadLag,
  kWashout,
  kSecondOrder,
  kActuator,
  kSensor,
  kAccelerometer,
  kGyro,
  kMagnetometer,
  kAngle,
  kWaypointHeading,
  kWaypointDistance,
  kDistributor,
  kLinearActuator,
};

enum class PidIntegrator : std::uint8_t { kNone, kRect, kTrap, kAb2, kAb3 };

struct FcsSwitchTest {
  bool is_default = false;
  Condition condition;
  FcsValue value;
};

// <distributor> case: when the test passes (or always for type="inclusive" cases without a
// test), each property gets its value.
struct FcsDistributorCase {
  bool has_test = false;
  Condition condition;
  std::vector<PropId> props;
  std::vector<FcsValue> values;
};

struct FcsComponent {
  FcsKind kind = FcsKind::kSummer;
  std::string name;
  SourceLoc loc;
  int rate = 1;   // the channel's execrate
  double dt = 0;  // [s] the channel's dt (sim dt * rate), set by init_systems
  // JSBSim's OutputNodes: the <output>s in order, then the component's own property.
  std::vector<FcsTarget> outputs;
  // The one plain output (no twin, no mag) when that is all there is, else kNoProp; set by
  // init_systems so that fcs_set_output skips its loop.
  PropId single_output = kNoProp;
  std::vector<FcsValue> inputs;
  bool clip = false, cyclic = false;
  FcsValue clip_min, clip_max;
  // <delay>: frames (or seconds when delay_is_time, converted by init_systems).
  double delay_time = 0.0;
  bool delay_is_time = false;
  int delay = 0;
  std::uint32_t xs = 0;  // offset of this component's run state in SystemsState::x
  std::uint32_t nx = 0;  // its size (fcs_state_size of kind), set with xs
  // Its continuous-time states for linearization (fcs_linear.h): offset in SystemsState::cx
  // and count (fcs_continuous_size), set by init_systems.
  std::uint32_t cxs = 0, ncx = 0;

  // Parameters; which ones are used depends on kind.
  double bias = 0.0;
  double gain_num = 1.0;  // deadband <gain>, sensor <gain> (0 = none)
  FcsValue gain{kNoProp, 1.0, 1.0};
  FcsValue c[7];         // filter c1..c6 (index 1..6); pid kp ki kd in c[0..2]
  bool dynamic = false;  // a filter coefficient is a property
  Expr expr;             // fcs_function, scheduled gain table
  double in_min = -1.0, in_max = 1.0, out_min = 0.0, out_max = 0.0;  // aerosurface_scale
  bool zero_centered = true;
  std::vector<FcsSwitchTest> tests;
  std::vector<double> detents, times;  // kinematic
  bool scale = true;
  // pid
  PidIntegrator integrator = PidIntegrator::kNone;
  bool standard = false;
  FcsValue pvdot, trigger;
  bool has_pvdot = false, has_trigger = false;
  PropId init_value = kNoProp;  // .../initial-integrator-value (write-only; NaN when unset)
  // actuator
  double deadband_width = 0.0, hysteresis_width = 0.0;
  bool has_lag = false, has_rate_incr = false, has_rate_decr = false;
  FcsValue lag, rate_incr, rate_decr;
  PropId fail_zero = kNoProp, fail_hardover = kNoProp, fail_stuck = kNoProp;
  PropId saturated = kNoProp;
  // sensor
  double sensor_lag = 0.0, noise = 0.0, drift_rate = 0.0;
  bool noise_percent = true, noise_gaussian = false;
  int bits = 0;
  double q_min = 0.0, q_max = 0.0, granularity = 0.0;
  PropId quantized = kNoProp;
  PropId fail_low = kNoProp, fail_high = kNoProp;  // fail_stuck shared with the actuator
  PropId random_seed = kNoProp;
  std::uint32_t rng = 0;  // index into SystemsState::rng
  // angle / waypoint
  FcsValue a1, a2, a3, a4;  // source/target angle, or target lat/lon, source lat/lon
  double u1 = 1.0, u2 = 1.0, u3 = 1.0, u4 = 1.0;
  double out_scale = 1.0;
  // accelerometer / gyro / magnetometer: sensor frame (FGSensorOrientation) and location
  double orient[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // body -> sensor
  int axis = 0;                                             // 0, 1, 2 = X, Y, Z
  double location_in[3] = {0, 0, 0};                        // structural [in]
  // distributor
  bool exclusive = true;
  std::vector<FcsDistributorCase> cases;
  // linear_actuator (a1..a4 = set, reset, versus, bias)
  bool has_set = false, has_reset = false, has_versus = false, has_bias = false;
  double module = 1.0, lin_hysteresis = 0.1, lin_rate = 0.3, lin_gain = 1.0, lin_lag = 0.0;
};

struct FcsChannel {
  std::string name;
  PropId execute = kNoProp;  // on/off property (execute=)
  int rate = 1;
  int section = 0;  // 0 <system>, 1 <autopilot>, 2 <flight_control>: JSBSim loads (and runs)
                    // all systems, then the autopilot, then the flight control
  std::uint32_t first = 0, count = 0;  // components [first, first+count)
};

// FGFCS's own per-engine controls (fcs/throttle-cmd-norm[n] ...).
struct EngineControls {
  PropId throttle_cmd, throttle_pos, mixture_cmd, mixture_pos;
  PropId advance_cmd, advance_pos, feather_cmd, feather_pos;
};

struct SystemsModel {
  std::vector<FcsComponent> components;  // all channels' components, in execution order
  std::vector<FcsChannel> channels;
  std::vector<EngineControls> engines;
  std::uint32_t state_size = 0;       // doubles in SystemsState::x
  std::uint32_t continuous_size = 0;  // doubles in SystemsState::cx
  std::uint32_t sensor_count = 0;
  PropId channel_dt = kNoProp;
  std::vector<PropId> reset_props;  // FGFCS::InitModel zeroes these (commands, positions)
  // Planet ellipsoid for waypoint components [ft].
  double semimajor = 0.0, semiminor = 0.0;
};

// The last results of the geometric components' trigonometry and the bit patterns of the
// angles they came from: the same angle gives the same bits, so a hit changes no result.
struct FcsMemo {
  std::uint64_t key = 0;
  bool valid = false;
  double r[4] = {0.0, 0.0, 0.0, 0.0};
};
struct FcsMemos {
  FcsMemo wp_source;     // waypoint source latitude: geocentric latitude, its cos and sin, radius
  FcsMemo wp_target;     // waypoint target latitude: its cos and sin
  FcsMemo angle_target;  // <angle> target: its cos and sin
};

struct SystemsState {
  std::vector<double> x;          // component states (see FcsComponent::xs)
  std::vector<int> exec_count;    // per channel: JSBSim's ExecFrameCountSinceLastRun
  std::vector<RngStream> rng;     // per noisy sensor
  std::vector<double> seed_seen;  // per sensor: the randomseed property value last keyed
  std::uint64_t keyed_run = 0;    // State::stream_run the sensor streams were keyed with
  // Set by JSBSim's classic trim: under its trim status filters, PIDs and sensors still step
  // once per FGFDMExec::Run (only actuators, kinematics and delays treat trim specially).
  bool trim_steps = false;
  // Linearization (fcs_linear.h): in a kHold evaluation with `linear` set, the stateful
  // components run their continuous-time form, outputs from the states cx, derivatives to cxdot.
  bool linear = false;
  std::vector<double> cx, cxdot;  // see FcsComponent::cxs
  FcsMemos memo;
};

}  // namespace sortie
