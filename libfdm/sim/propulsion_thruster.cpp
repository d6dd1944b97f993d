#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "libfdm/sim/propulsion_parts.h"
#include "libfdm/sim/stage.h"

namespace sortie {

namespace {

constexpr double kPi = std::numbers::pi;

// FGForce::UpdateCustomTransformMatrix: thruster axes -> body axes.
const Eigen::Matrix3d& thruster_transform(const ThrusterModel& t, ThrusterState& s) {
  if (t.pointing) return t.pointing_T;
  const auto pitch_bits = std::bit_cast<std::uint64_t>(s.pitch_angle);
  const auto yaw_bits = std::bit_cast<std::uint64_t>(s.yaw_angle);
  if (s.T_valid && pitch_bits == s.T_pitch_bits && yaw_bits == s.T_yaw_bits) return s.T;
  s.T_valid = true;
  s.T_pitch_bits = pitch_bits;
  s.T_yaw_bits = yaw_bits;
  const double cp = std::cos(s.pitch_angle), sp = std::sin(s.pitch_angle);
  const double cr = std::cos(t.orient[0]), sr = std::sin(t.orient[0]);
  const double cy = std::cos(s.yaw_angle), sy = std::sin(s.yaw_angle);
  const double srsp = sr * sp, crcy = cr * cy, crsy = cr * sy;
  s.T << cp * cy, srsp * cy - crsy, crcy * sp + sr * sy, cp * sy, srsp * sy + crcy,
      crsy * sp - sr * cy, -sp, sr * cp, cr * cp;
  return s.T;
}

// FGPropeller::GetPowerRequired [ft*lbf/s]; moves the blade pitch of a constant-speed prop.
double power_required(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in) {
  double cp_req;
  if (t.max_pitch == t.min_pitch) {
    cp_req = t.c_power.lookup(s.J);
  } else {
    if (s.constant_speed != 0) {
      if (!s.feathered) {
        if (!s.reversed) {
          const double rpm_req = t.min_rpm + (t.max_rpm - t.min_rpm) * s.advance;
          const double d_rpm = rpm_req - s.rpm;
          // The governor cannot move the blades when the oil pump does not turn.
          if (s.rpm > 200) s.pitch -= d_rpm * in.dt;
          if (s.pitch < t.min_pitch)
            s.pitch = t.min_pitch;
          else if (s.pitch > t.max_pitch)
            s.pitch = t.max_pitch;
        } else {
          const double pitch_req = t.min_pitch - (t.min_pitch - t.reverse_pitch) * s.reverse_coef;
          if (s.rpm > 200) s.pitch += (pitch_req - s.pitch) / 200;
          if (s.rpm > t.max_rpm) {
            s.pitch += (t.max_rpm - s.rpm) / 50;
            if (s.pitch < t.reverse_pitch)
              s.pitch = t.reverse_pitch;
            else if (s.pitch > t.max_pitch)
              s.pitch = t.max_pitch;
          }
        }
      } else {
        s.pitch += (t.max_pitch - s.pitch) / 300;  // JSBSim: about 5 s to feather
      }
    }
    cp_req = t.c_power.lookup(s.J, s.pitch);
  }
  cp_req *= t.cp_factor;
  if (t.has_cp_mach) cp_req *= t.cp_mach.lookup(s.tip_mach);
  const double rps = std::max(s.rpm / 60.0, 0.01);
  const double d5 = t.diameter5;
  s.power_required = cp_req * rps * rps * rps * d5 * in.density;
  return s.power_required;
}

}  // namespace

void thruster_reset(const ThrusterModel& t, ThrusterState& s) {
  s = ThrusterState{};
  s.acting_in = t.xyz_in;
  s.pitch_angle = t.orient[1];
  s.yaw_angle = t.orient[2];
  s.pitch = t.min_pitch;
  s.sense = t.sense;
  s.constant_speed = t.constant_speed;
}

// The flow through the disk (thruster axes) and, from it and the RPM, tip Mach and advance ratio.
Eigen::Vector3d disk_flow(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in,
                          const Eigen::Matrix3d& T) {
  const Eigen::Vector3d r = structural_to_body(t.xyz_in, in.cg_in);
  const Eigen::Vector3d local = T.transpose() * (in.aero_uvw + in.aero_pqr.cross(r));
  const double vel = local[0], rps = s.rpm / 60.0, D = t.diameter, vtip = rps * D * kPi;
  s.tip_mach = std::sqrt(vtip * vtip + vel * vel) / in.soundspeed;
  s.J = rps > 0.01 ? vel / (D * rps) : vel / D;
  return local;
}

// FGPropeller::Calculate: thrust from the tables at the current advance ratio, then the RPM
// change from the torque left over.
double propeller_calculate(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in,
                           double engine_power) {
  const Eigen::Matrix3d T = thruster_transform(t, s);
  const Eigen::Vector3d local = disk_flow(t, s, in, T);
  const double vel = local[0], rho = in.density, rps = s.rpm / 60.0;
  const double D = t.diameter, area = 0.25 * D * D * kPi;
  const double power_available = engine_power - power_required(t, s, in);
  s.ct = t.max_pitch == t.min_pitch ? t.c_thrust.lookup(s.J) : t.c_thrust.lookup(s.J, s.pitch);
  s.ct *= t.ct_factor;
  if (t.has_ct_mach) s.ct *= t.ct_mach.lookup(s.tip_mach);
  const double d4 = D * D * D * D;
  s.thrust = s.ct * rps * rps * d4 * rho;
  // Induced velocity from momentum theory (McCormick eqn 6.15), signs kept apart.
  const double vel2sum = vel * std::abs(vel) + 2.0 * s.thrust / (rho * area);
  s.vinduced =
      vel2sum > 0.0 ? 0.5 * (-vel + std::sqrt(vel2sum)) : 0.5 * (-vel - std::sqrt(-vel2sum));
  // P-factor: the thrust acts off the axis by a multiple of the flow angle at the disk.
  if (t.p_factor > 0.0001) {
    const double tangential = std::hypot(local[1], local[2]);
    if (tangential > 0.0001) {
      const double angle = std::atan2(tangential, vel + s.vinduced);
      const double factor = s.sense * t.p_factor * angle / tangential;
      s.acting_in[1] = t.xyz_in[1] + factor * local[2];
      s.acting_in[2] = t.xyz_in[2] + factor * local[1];
    }
  }
  const double omega = rps * 2.0 * kPi;
  s.torque = -s.sense * engine_power / std::max(0.01, omega);
  const Eigen::Vector3d H(t.ixx * omega * s.sense * t.sense_multiplier, 0.0, 0.0);
  const double excess_torque = omega > 0.01 ? power_available / omega : power_available;
  s.rpm = (rps + ((excess_torque / t.ixx) / (2.0 * kPi)) * in.dt) * 60.0;
  if (s.rpm < 0.0) s.rpm = 0.0;
  s.Mn = in.pqri.cross(T * H) + T * Eigen::Vector3d(s.torque, 0.0, 0.0);
  return s.thrust;
}

double propeller_excess_power(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in,
                              double engine_power) {
  disk_flow(t, s, in, thruster_transform(t, s));
  return engine_power - power_required(t, s, in);
}

bool propeller_pitch_fixed(const ThrusterModel& t, const ThrusterState& s) {
  return t.type == ThrusterType::kPropeller &&
         (t.max_pitch == t.min_pitch || s.constant_speed == 0);
}

double thruster_calculate(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in,
                          double value) {
  if (t.type == ThrusterType::kPropeller) return propeller_calculate(t, s, in, value);
  if (t.type == ThrusterType::kNozzle) {
    s.thrust = std::max(0.0, value - in.pressure * t.nozzle_area);
    s.Mn.setZero();
    return s.thrust;
  }
  s.thrust = std::cos(s.reverser_angle) * value;
  s.Mn.setZero();
  return s.thrust;
}

// FGForce::GetBodyForces.
void thruster_body_forces(const ThrusterModel& t, ThrusterState& s, const EngineInputs& in) {
  const Eigen::Matrix3d T = thruster_transform(t, s);
  s.F_body = T * Eigen::Vector3d(s.thrust, 0.0, 0.0);
  s.M_body = s.Mn + structural_to_body(s.acting_in, in.cg_in).cross(s.F_body);
}

void thruster_publish(const ThrusterModel& t, const ThrusterState& s, double* v) {
  v[t.x_pos] = s.acting_in[0];
  v[t.y_pos] = s.acting_in[1];
  v[t.z_pos] = s.acting_in[2];
  if (t.pitch_angle != kNoProp) v[t.pitch_angle] = s.pitch_angle;
  if (t.yaw_angle != kNoProp) v[t.yaw_angle] = s.yaw_angle;
  if (t.reverser != kNoProp) v[t.reverser] = s.reverser_angle;
  if (t.type != ThrusterType::kPropeller) return;
  v[t.engine_rpm] = s.rpm * t.gear_ratio;
  v[t.advance_ratio] = s.J;
  v[t.blade_angle] = s.pitch;
  v[t.thrust_coeff] = s.ct;
  v[t.prop_rpm] = s.rpm;
  v[t.tip_mach] = s.tip_mach;
  v[t.cs_mode] = s.constant_speed;
  v[t.induced_vel] = s.vinduced;
  v[t.prop_power] = s.power_required;
  v[t.prop_torque] = s.torque;
  v[t.sense_p] = s.sense;
}

void thruster_pull(const ThrusterModel& t, ThrusterState& s, const double* v) {
  s.acting_in = {v[t.x_pos], v[t.y_pos], v[t.z_pos]};
  if (t.pitch_angle != kNoProp) s.pitch_angle = v[t.pitch_angle];
  if (t.yaw_angle != kNoProp) s.yaw_angle = v[t.yaw_angle];
  if (t.reverser != kNoProp) s.reverser_angle = v[t.reverser];
  if (t.type != ThrusterType::kPropeller) return;
  s.pitch = v[t.blade_angle];
  s.constant_speed = static_cast<int>(v[t.cs_mode]);
  s.vinduced = v[t.induced_vel];
  s.power_required = v[t.prop_power];
  s.sense = v[t.sense_p];
}

}  // namespace sortie
