// Wind setters of the initial conditions: the ground velocity is kept, the airspeed vector (and
// with it vt, alpha, beta) changes, as in JSBSim's FGInitialCondition.
#include <cmath>

#include "libfdm/sim/initial_conditions.h"
#include "libfdm/sim/initial_conditions_math.h"

namespace sortie {

using namespace ic_detail;

void InitialConditions::set_wind_ned_fps(double wn, double we, double wd) {
  set_airspeed_vector(*this, v_ned_fps + V3(wn, we, wd));
}

void InitialConditions::set_cross_wind_kts(double cross) {
  V3 wind = wind_ned_fps();
  V3 e = euler_rad();
  V3 dir(-std::sin(e(2)), std::cos(e(2)), 0.);
  wind -= dot(wind, dir) * dir;
  wind += (cross * kKtsToFps) * dir;
  set_airspeed_vector(*this, v_ned_fps + wind);
}

void InitialConditions::set_head_wind_kts(double head) {
  V3 wind = wind_ned_fps();
  V3 e = euler_rad();
  V3 dir(-std::cos(e(2)), -std::sin(e(2)), 0.);
  wind -= dot(wind, dir) * dir;
  wind += (head * kKtsToFps) * dir;
  set_airspeed_vector(*this, v_ned_fps + wind);
}

void InitialConditions::set_wind_down(double wd) {
  V3 vt_ned = airspeed_ned_fps();
  vt_ned(2) = v_ned_fps(2) + wd;
  set_airspeed_vector(*this, vt_ned);
}

void InitialConditions::set_wind_mag_kts(double m) {
  V3 wind = wind_ned_fps();
  V3 head(wind(0), wind(1), 0.);
  double wmag = mag(head);
  if (wmag > 0.001)
    head *= (m * kKtsToFps) / wmag;
  else
    head = V3(m * kKtsToFps, 0., 0.);
  wind(0) = head(0);
  wind(1) = head(1);
  set_airspeed_vector(*this, v_ned_fps + wind);
}

void InitialConditions::set_wind_mag_fps(double m) { set_wind_mag_kts(m * kFpsToKts); }

void InitialConditions::set_wind_dir_deg(double dir) {
  V3 wind = wind_ned_fps();
  double m = mag2(wind, 0, 1);
  wind(0) = m * std::cos(dir * kDegToRad);
  wind(1) = m * std::sin(dir * kDegToRad);
  set_airspeed_vector(*this, v_ned_fps + wind);
}

}  // namespace sortie
