// JSBSim's FGGroundReactions::Run and FGLGear::GetBodyForces: the normal (strut) force of every
// contact touching the flat terrain, and the friction constraints that accelerations() resolves
// (ground_friction.cpp).
#include "libfdm/sim/ground_run.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "libfdm/model/geodesy.h"
#include "libfdm/sim/ground_friction.h"
#include "libfdm/sim/stages.h"

namespace sortie {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Contact = GroundModel::Contact;
using Unit = GroundState::Unit;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// What every contact of one evaluation shares (JSBSim's FGLGear::Inputs).
struct GearInputs {
  Vector3d cg_in;
  double dt = 0.0;  // TotalDeltaT [s], 0 while integration is suspended
  bool trim = false;
  double fcs_gear_pos = 1.0;
  double brake[4] = {0.0, 0.0, 0.0, 0.0};  // by BrakeGroup
  Ellipse ellipse{};                       // the planet's, for each contact's terrain height
};

// The contact geometry once it touches the ground.
struct Touch {
  Vector3d contact;           // body frame, from the CG, strut compression included [ft]
  Matrix3d T;                 // ground frame (roll, side, normal) in body axes
  Vector3d ground_velocity;   // contact point velocity in the ground frame [ft/s]
  double normal_force = 0.0;  // along the ground normal [lbf]
};

double gear_unit_pos(const Contact& g, const std::vector<double>& v, Unit& u, double fcs_pos) {
  if (!g.retractable) return 1.0;
  // JSBSim's backward-compatibility hack: once gear/gear-pos-norm leaves 1, it drives every unit.
  if (u.use_fcs_gear_pos || fcs_pos != 1.0) {
    u.use_fcs_gear_pos = true;
    return fcs_pos;
  }
  return v[g.pos_norm];
}

// fcs/steer-cmd-norm (on change) and fcs/steer-pos-deg[n] (when written) set the angle, as
// JSBSim's property setters do.
void command_steering(const Contact& g, const std::vector<double>& v, Unit& u, bool cmd_changed,
                      double cmd) {
  if (g.steer == SteerType::kFixed) return;
  if (g.castered != kNoProp && v[g.castered] != 0.0) return;
  const double written = v[g.steer_pos_deg];
  if (written != u.steer_published_deg)
    u.steer_rad = written * kDegToRad;
  else if (cmd_changed)
    u.steer_rad = cmd * g.max_steer_deg * kDegToRad;
}

// cos and sin of the unit's steering angle, computed again only when its bits change.
void steer_trig(Unit& u) {
  const auto bits = std::bit_cast<std::uint64_t>(u.steer_rad);
  if (u.steer_trig_valid && bits == u.steer_bits) return;
  u.steer_cos = std::cos(u.steer_rad);
  u.steer_sin = std::sin(u.steer_rad);
  u.steer_bits = bits;
  u.steer_trig_valid = true;
}

// FGLGear::ComputeGroundFrame: x the rolling direction and y the slip direction, both projected
// on the ground, z the ground normal.
Matrix3d ground_frame(const Matrix3d& T_gear, Unit& u, const Vector3d& n) {
  steer_trig(u);
  Vector3d roll = T_gear * Vector3d(u.steer_cos, u.steer_sin, 0.0);
  Vector3d side = n.cross(roll);
  roll -= roll.dot(n) * n;
  roll.normalize();
  side.normalize();
  Matrix3d T;
  T.col(0) = roll;
  T.col(1) = side;
  T.col(2) = n;
  return T;
}

// FGLGear::ComputeVerticalStrutForce: the strut force [lbf] (<= 0, compression positive).
double strut_force(const Contact& g, State& s, double& compression, double speed) {
  if (g.has_strut_function) return std::min(g.strut_force.eval(s.v.data(), s.rng), 0.0);
  const double spring = -compression * g.k_spring;
  double damp;
  if (speed >= 0.0)
    damp = g.damp == DampType::kLinear ? -speed * g.b_damp : -speed * speed * g.b_damp;
  else
    damp = g.damp_rebound == DampType::kLinear ? -speed * g.b_rebound : speed * speed * g.b_rebound;
  double force = std::min(spring + damp, 0.0);
  const double max_force = s.v[g.max_force];
  if (force > max_force) {  // as JSBSim writes it (a negative force never exceeds the limit)
    force = max_force;
    compression = -force / g.k_spring;
  }
  return force;
}

// Friction coefficients in the wheel plane (ComputeSlipAngle, ComputeBrakeForceCoefficient,
// ComputeSideForceCoefficient). Returns {rolling/brake, side}.
std::pair<double, double> wheel_friction(const Contact& g, const std::vector<double>& v,
                                         const GearInputs& in, const Vector3d& vg, Unit& u) {
  if (std::hypot(vg[0], vg[1]) > 1e-3)
    u.wheel_slip_deg = -std::atan2(vg[1], std::abs(vg[0])) * kRadToDeg;
  const double static_mu = v[g.static_mu], rolling_mu = v[g.rolling_mu];
  const double static_factor = v[g.static_factor];
  double brake = v[g.rolling_factor] * rolling_mu;
  if (g.brake != BrakeGroup::kNone)
    brake += in.brake[static_cast<int>(g.brake)] * static_factor * (static_mu - rolling_mu);
  double side;
  if (g.has_cornering) {
    side = g.cornering.lookup(u.wheel_slip_deg);
  } else {
    // Pacejka's magic formula with JSBSim's factors; the peak is the static coefficient.
    constexpr double kStiffness = 0.06, kShape = 2.8, kCurvature = 1.03;
    const double x = kStiffness * u.wheel_slip_deg;
    side = static_mu * std::sin(kShape * std::atan(x - kCurvature * (x - std::atan(x))));
  }
  return {brake, side * static_factor};
}

// FGLGear::ComputeJacobian: register the friction constraints of a touching contact.
void register_friction(const Contact& g, const std::vector<double>& v, const Touch& t,
                       std::pair<double, double> mu, int index, Unit& u, GroundState& gs) {
  const Vector3d& vg = t.ground_velocity;
  const double fz = t.normal_force;
  auto add = [&](int axis, const Vector3d& jac, double lo, double hi) {
    FrictionMultiplier fm;
    fm.jacobian = jac;
    fm.lever_arm = t.contact;
    fm.min = lo;
    fm.max = hi;
    fm.value = std::clamp(u.lambda[axis], lo, hi);
    u.lambda[axis] = fm.value;
    fm.unit = index;
    fm.axis = axis;
    gs.multipliers[gs.multiplier_count++] = fm;
  };
  if (g.type == ContactType::kStructure && std::hypot(vg[0], vg[1]) > 1e-3) {
    const Vector3d dir = Vector3d(vg[0], vg[1], 0.0).normalized();
    add(2, t.T * dir, -std::abs(v[g.static_factor] * v[g.dynamic_mu] * fz), 0.0);
    return;
  }
  double roll_max, side_max;
  if (g.type == ContactType::kBogey) {
    roll_max = std::abs(mu.first * fz);
    side_max = std::abs(mu.second * fz);
  } else {
    roll_max = side_max = std::abs(v[g.static_factor] * v[g.static_mu] * fz);
  }
  add(0, t.T.col(0), -roll_max, roll_max);
  add(1, t.T.col(1), -side_max, side_max);
}

// Height of the point above the terrain along the local vertical and the terrain's normal
// (JSBSim's default ground callback: a flat ellipsoid-parallel terrain), ECEF.
double terrain_height(const Model& m, const GearInputs& in, const std::vector<double>& v,
                      const Vector3d& r_ecef, Vector3d& normal) {
  const Geodetic geo = ecef_to_geodetic_no_angles(r_ecef, in.ellipse);
  const double cl = geo.cos_lat;
  normal = {cl * geo.cos_lon, cl * geo.sin_lon, geo.sin_lat};
  return geo.h_ft - v[m.s.terrain_elev];
}

// The strut compression and the contact frame once a contact is below the terrain; false when
// it does not touch (above the ground, or a wheel on liquid).
bool touch_down(const Contact& g, const Frames& f, const std::vector<double>& v, double height,
                const Vector3d& normal_ecef, const Vector3d& body, Unit& u, Touch& t,
                double& leg_projection) {
  const Vector3d n = f.Tec2b * normal_ecef;
  const double normal_z = (f.Tec2l * normal_ecef)[2];
  Vector3d displacement;
  leg_projection = -(g.T_gear.transpose() * n)[2];
  if (g.type == ContactType::kBogey) {
    if (v[g.solid] == 0.0) return false;  // wheels hardly compress in liquids
    u.compression = leg_projection > 0.0 ? height * normal_z / leg_projection : 0.0;
    displacement = g.T_gear * Vector3d(0.0, 0.0, -u.compression);
  } else {
    u.compression = height * normal_z / normal_ecef.squaredNorm();
    displacement = u.compression * n;
  }
  t.contact = body + displacement;
  t.T.col(2) = n;
  return true;
}

void touching(const Contact& g, const Frames& f, State& s, const GearInputs& in,
              double leg_projection, int index, Unit& u, Touch& t) {
  auto& v = s.v;
  const Vector3d n = t.T.col(2);
  const Vector3d body_velocity = f.pqr.cross(t.contact) + f.uvw;
  u.wheel_velocity = g.T_gear.transpose() * body_velocity;
  const bool castered = g.castered != kNoProp && v[g.castered] != 0.0;
  if (castered && std::hypot(u.wheel_velocity[0], u.wheel_velocity[1]) > 0.1)
    u.steer_rad = std::atan2(u.wheel_velocity[1], std::abs(u.wheel_velocity[0]));
  t.T = ground_frame(g.T_gear, u, n);
  t.ground_velocity = t.T.transpose() * body_velocity;
  if (in.trim || in.dt == 0.0) {
    u.compression_speed = 0.0;  // steady state is sought during trim
  } else {
    double speed = -t.ground_velocity[2];
    if (g.type == ContactType::kBogey) speed /= leg_projection;
    // Entering contact during this step: no faster than the compression itself allows.
    const double max_speed = u.compression / in.dt;
    if (std::abs(speed) > max_speed) speed = (speed >= 0.0 ? 1.0 : -1.0) * max_speed;
    u.compression_speed = speed;
  }
  v[g.compression] = u.compression;
  v[g.compression_speed] = u.compression_speed;
  const double strut = strut_force(g, s, u.compression, u.compression_speed);
  t.normal_force = g.type == ContactType::kBogey ? strut / (g.T_gear.transpose() * n)[2] : -strut;
  std::pair<double, double> mu{0.0, 0.0};
  if (g.type == ContactType::kBogey) {
    mu = wheel_friction(g, v, in, t.ground_velocity, u);
    v[g.side_mu] = mu.second;
  }
  register_friction(g, v, t, mu, index, u, s.ground);
}

// One contact: its force and moment about the CG (body frame), and its published properties.
void contact_reaction(const Model& m, const Frames& f, State& s, const GearInputs& in,
                      const Contact& g, int index, Unit& u, Vector3d& F, Vector3d& M) {
  auto& v = s.v;
  const double gear_pos = gear_unit_pos(g, v, u, in.fcs_gear_pos);
  if (gear_pos > 0.99) {
    const Vector3d body = structural_to_body(Vector3d(v[g.x], v[g.y], v[g.z]), in.cg_in);
    const Vector3d r_ecef = f.r_ecef + f.Tl2ec * (f.Tb2l * body);
    Vector3d normal;
    const double height = terrain_height(m, in, v, r_ecef, normal);
    v[g.agl] = height;
    Touch t;
    double leg = 1.0;
    u.wow = height < 0.0 && touch_down(g, f, v, height, normal, body, u, t, leg);
    if (u.wow) {
      touching(g, f, s, in, leg, index, u, t);
      const Vector3d force = t.normal_force * t.T.col(2);
      F += force;
      M += t.contact.cross(force);
    } else {
      u.compression = u.compression_speed = u.wheel_slip_deg = 0.0;
      u.lambda[0] = u.lambda[1] = u.lambda[2] = 0.0;
      u.steer_rad *= std::max(gear_pos - 0.8, 0.0) / 0.2;  // back to neutral while retracting
    }
  }
  if (!u.wow) u.wheel_velocity[0] = std::max(u.wheel_velocity[0] - 13.0 * in.dt, 0.0);
  if (!in.trim) u.last_wow = u.wow;
  v[g.wow] = u.wow ? 1.0 : 0.0;
  v[g.compression] = u.compression;
  v[g.compression_speed] = u.compression_speed;
  if (g.type == ContactType::kBogey) {
    v[g.slip_deg] = u.wheel_slip_deg;
    steer_trig(u);
    v[g.wheel_speed] = u.wheel_velocity[0] * u.steer_cos + u.wheel_velocity[1] * u.steer_sin;
  }
  if (g.steering_deg != kNoProp) v[g.steering_deg] = u.steer_rad * kRadToDeg;
  if (g.steer_pos_deg != kNoProp)
    v[g.steer_pos_deg] = u.steer_published_deg = u.steer_rad * kRadToDeg;
}

GearInputs gear_inputs(const Model& m, const State& s, Discrete mode) {
  const CoreSlots& k = m.s;
  const auto& v = s.v;
  GearInputs in;
  in.cg_in = get3(v, k.cg_x, k.cg_y, k.cg_z);
  in.trim = mode == Discrete::kSteady;
  in.dt = s.integration_suspended || in.trim ? 0.0 : s.dt;  // JSBSim trims with dt = 0
  in.fcs_gear_pos = v[k.gear_pos];
  in.brake[static_cast<int>(BrakeGroup::kLeft)] = v[k.left_brake];
  in.brake[static_cast<int>(BrakeGroup::kRight)] = v[k.right_brake];
  in.brake[static_cast<int>(BrakeGroup::kCenter)] = v[k.center_brake];
  in.ellipse = ellipse_of(m.planet);
  return in;
}

void size_state(const Model& m, GroundState& gs) {
  const std::size_t n = m.ground.contacts.size();
  if (gs.units.size() == n) return;
  gs.units.assign(n, Unit{});
  gs.multipliers.assign(2 * n, FrictionMultiplier{});
  gs.matrix.assign(4 * n * n, 0.0);
  gs.rhs.assign(2 * n, 0.0);
}

}  // namespace

void reset_ground(const Model& m, State& s) {
  GroundState& gs = s.ground;
  size_state(m, gs);
  for (std::size_t i = 0; i < gs.units.size(); ++i) {
    const bool latch = gs.units[i].use_fcs_gear_pos;
    gs.units[i] = Unit{};
    gs.units[i].use_fcs_gear_pos = latch;
    const Contact& g = m.ground.contacts[i];
    if (g.pos_norm != kNoProp) s.v[g.pos_norm] = 1.0;
    if (g.steer_pos_deg != kNoProp) s.v[g.steer_pos_deg] = 0.0;
  }
  gs.multiplier_count = 0;
  gs.last_steer_cmd = 0.0;
  s.v[m.s.steer_cmd] = 0.0;
}

void run_ground(const Model& m, const Frames& f, State& s, Discrete mode, Eigen::Vector3d& F,
                Eigen::Vector3d& M) {
  F.setZero();
  M.setZero();
  GroundState& gs = s.ground;
  size_state(m, gs);
  gs.multiplier_count = 0;
  gs.keep_multipliers = mode == Discrete::kAdvance;
  const GearInputs in = gear_inputs(m, s, mode);
  gs.friction_dt = in.dt;
  const CoreSlots& k = m.s;
  const double cmd = s.v[k.steer_cmd];
  const bool cmd_changed = cmd != gs.last_steer_cmd;
  if (mode == Discrete::kAdvance) gs.last_steer_cmd = cmd;
  bool any_wow = false;
  for (std::size_t i = 0; i < m.ground.contacts.size(); ++i) {
    const Contact& g = m.ground.contacts[i];
    Unit u = gs.units[i];
    command_steering(g, s.v, u, cmd_changed, cmd);
    contact_reaction(m, f, s, in, g, static_cast<int>(i), u, F, M);
    if (g.type == ContactType::kBogey && u.wow) any_wow = true;
    if (mode == Discrete::kAdvance) gs.units[i] = u;
  }
  s.v[k.gear_wow] = any_wow ? 1.0 : 0.0;
  set3(s.v, k.fbx_gear, k.fby_gear, k.fbz_gear, F);
  set3(s.v, k.l_gear, k.m_gear, k.n_gear, M);
}

}  // namespace sortie
