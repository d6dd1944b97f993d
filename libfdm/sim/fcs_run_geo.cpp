// <angle> (FGAngles) and <waypoint_heading>/<waypoint_distance> (FGWaypoint with FGLocation's
// great-circle heading and distance on the source point's geocentric sphere).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "libfdm/sim/fcs_run.h"

namespace sortie {

double angle_output(const FcsComponent& c, const double* v) {
  const double source = c.a1.get(v) * c.u1;
  const double target = c.a2.get(v) * c.u2;
  const double x1 = std::cos(source), y1 = std::sin(source);
  const double x2 = std::cos(target), y2 = std::sin(target);
  const double dot = std::max(-1.0, std::min(x1 * x2 + y1 * y2, 1.0));
  const double angle = std::acos(dot);
  return (x1 * y2 >= x2 * y1 ? angle : -angle) * c.out_scale;
}

double waypoint_output(const FcsComponent& c, const SystemsModel& sm, const double* v) {
  const double tgt_lat = c.a1.get(v) * c.u1, tgt_lon = c.a2.get(v) * c.u2;
  const double src_lat_geod = c.a3.get(v) * c.u3, src_lon = c.a4.get(v) * c.u4;
  if (std::fabs(tgt_lat) > std::numbers::pi / 2.0 ||
      std::fabs(src_lat_geod) > std::numbers::pi / 2.0)
    return std::nan("");  // JSBSim aborts; the step reports a non-finite state
  // The source point on the ellipsoid surface (FGLocation::SetPositionGeodetic, h = 0).
  const double a = sm.semimajor, b = sm.semiminor;
  const double e2 = a > 0.0 ? 1.0 - (b * b) / (a * a) : 0.0;
  const double sl = std::sin(src_lat_geod), cl = std::cos(src_lat_geod);
  const double N = a / std::sqrt(1.0 - e2 * sl * sl);
  const double rxy = N * cl, z = N * (1.0 - e2) * sl;
  const double radius = std::sqrt(rxy * rxy + z * z);
  const double lat = radius > 0.0 ? std::atan2(z, rxy) : 0.0;  // geocentric
  const double cos_lat = std::cos(lat), sin_lat = std::sin(lat);
  const double dlon = tgt_lon - src_lon;
  if (c.kind == FcsKind::kWaypointHeading) {
    const double y = std::sin(dlon) * std::cos(tgt_lat);
    const double x = cos_lat * std::sin(tgt_lat) - sin_lat * std::cos(tgt_lat) * std::cos(dlon);
    double h = std::atan2(y, x);
    if (h < 0) h += 2.0 * std::numbers::pi;
    return h * c.out_scale;
  }
  const double dlat = tgt_lat - lat;
  const double s1 = std::sin(0.5 * dlat), s2 = std::sin(0.5 * dlon);
  const double d = s1 * s1 + cos_lat * std::cos(tgt_lat) * s2 * s2;
  return 2.0 * radius * std::atan2(std::sqrt(d), std::sqrt(1.0 - d)) * c.out_scale;
}

}  // namespace sortie
