#include <cmath>
#include <numbers>

#include "libfdm/sim/model.h"
#include "libfdm/sim/propulsion_parts.h"
#include "libfdm/sim/stage.h"
#include "libfdm/sim/state.h"

namespace sortie {

namespace {
constexpr double kLbToSlug = 1.0 / kSlugToLbs;
}

TankState initial_tank_state(const TankModel& t) {
  TankState s;
  s.contents = t.initial_contents_lbs;
  s.temperature = t.initial_temperature_c;
  s.standpipe = t.initial_standpipe_lbs;
  s.priority = t.initial_priority;
  s.selected = t.initial_priority > 0;
  s.pct_full = 100.0 * s.contents / t.capacity_lbs;
  s.inner_radius_in = t.inner_radius_in;
  s.length_in = t.length_in;
  s.pub_contents = s.contents;
  s.pub_unusable = t.unusable_gal;
  s.pub_priority = t.initial_priority;
  return s;
}

// FGTank::CalculateInertias: solid grains from their geometry, liquids as a shrinking sphere.
void tank_inertias(const TankModel& t, TankState& s, const double* v, RngStream& rng) {
  const double mass = s.contents * kLbToSlug;
  const double rad2 = t.radius_in * t.radius_in;
  if (t.grain == GrainType::kNone) {
    if (t.radius_in > 0.0) s.ixx = s.iyy = s.izz = mass * t.inertia_factor * 0.4 * rad2 / 144.0;
    return;
  }
  double volume = 0.0;  // [in^3]
  if (t.density > 0.0) volume = (s.contents * kLbToSlug) / t.density;
  switch (t.grain) {
    case GrainType::kCylindrical: {
      s.inner_radius_in = std::sqrt(rad2 - volume / (std::numbers::pi * s.length_in));
      const double rad_sum_sqr = (rad2 + s.inner_radius_in * s.inner_radius_in) / 144.0;
      s.ixx = 0.5 * mass * rad_sum_sqr;
      s.iyy = mass * (3.0 * rad_sum_sqr + s.length_in * s.length_in / 144.0) / 12.0;
      s.izz = s.iyy;
      break;
    }
    case GrainType::kEndBurning:
      s.length_in = volume / (std::numbers::pi * rad2);
      s.ixx = 0.5 * mass * rad2 / 144.0;
      s.iyy = mass * (3.0 * rad2 + s.length_in * s.length_in) / (144.0 * 12.0);
      s.izz = s.iyy;
      break;
    case GrainType::kFunction:
      if (!v) return;
      s.ixx = t.ixx_fn.eval(v, rng) * t.ixx_unit;
      s.iyy = t.iyy_fn.eval(v, rng) * t.iyy_unit;
      s.izz = t.izz_fn.eval(v, rng) * t.izz_unit;
      break;
    case GrainType::kNone:
      break;
  }
}

double tank_drain(const TankModel& t, TankState& s, double used, const double* v, RngStream& rng) {
  double remaining = s.contents - used;
  const double unusable = tank_unusable(t, v);
  if (remaining >= unusable) {
    s.contents -= used;
  } else {
    if (s.contents > unusable) s.contents = unusable;
    remaining = s.contents;
  }
  s.pct_full = 100.0 * s.contents / t.capacity_lbs;
  tank_inertias(t, s, v, rng);
  return remaining;
}

double tank_fill(const TankModel& t, TankState& s, double amount, const double* v, RngStream& rng) {
  double overage = 0.0;
  s.contents += amount;
  if (s.contents > t.capacity_lbs) {
    overage = s.contents - t.capacity_lbs;
    s.contents = t.capacity_lbs;
    s.pct_full = 100.0;
  } else {
    s.pct_full = s.contents / t.capacity_lbs * 100.0;
  }
  tank_inertias(t, s, v, rng);
  return overage;
}

void tank_set_contents(const TankModel& t, TankState& s, double amount, const double* v,
                       RngStream& rng) {
  s.contents = amount;
  if (s.contents > t.capacity_lbs) {
    s.contents = t.capacity_lbs;
    s.pct_full = 100.0;
  } else {
    s.pct_full = s.contents / t.capacity_lbs * 100.0;
  }
  tank_inertias(t, s, v, rng);
}

// FGPropulsion::GetTanksWeight, GetTanksMoment and CalculateTankInertias, with each tank's
// settable properties taken in first (a script may have written contents or location).
void propulsion_tank_mass(const Model& m, State& s, const Eigen::Vector3d& cg_in, double& weight,
                          Eigen::Vector3d& moment, Eigen::Matrix3d& J) {
  const PropulsionModel& p = m.propulsion;
  auto& v = s.v;
  weight = 0.0;
  moment.setZero();
  J.setZero();
  for (std::size_t i = 0; i < p.tanks.size(); ++i) {
    const TankModel& t = p.tanks[i];
    TankState& ts = s.propulsion.tanks[i];
    if (v[t.contents] != ts.pub_contents) {
      tank_set_contents(t, ts, v[t.contents], v.data(), s.rng);
      ts.pub_contents = v[t.contents] = ts.contents;
    }
    ts.priority = static_cast<int>(v[t.priority]);
    ts.selected = ts.priority > 0;
    const Eigen::Vector3d xyz(v[t.x], v[t.y], v[t.z]);
    const Eigen::Vector3d r = t.drain_in + (ts.contents / t.capacity_lbs) * (xyz - t.drain_in);
    weight += ts.contents;
    moment += r * ts.contents;
    const Eigen::Vector3d d = structural_to_body(r, cg_in);
    const Eigen::Vector3d sd = (kLbToSlug * ts.contents) * d;
    Eigen::Matrix3d I;
    I << sd[1] * d[1] + sd[2] * d[2], -sd[0] * d[1], -sd[0] * d[2], -sd[0] * d[1],
        sd[0] * d[0] + sd[2] * d[2], -sd[1] * d[2], -sd[0] * d[2], -sd[1] * d[2],
        sd[0] * d[0] + sd[1] * d[1];
    J += I;
    J(0, 0) += ts.ixx;
    J(1, 1) += ts.iyy;
    J(2, 2) += ts.izz;
  }
}

}  // namespace sortie
