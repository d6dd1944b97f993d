// <angle> (FGAngles) and <waypoint_heading>/<waypoint_distance> (FGWaypoint with FGLocation's
// great-circle heading and distance on the source point's geocentric sphere).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "libfdm/sim/fcs_run.h"

namespace sortie {

namespace {

// The cos and sin of `x`, from `m` when it holds them for the same bits of `x`.
void cos_sin(double x, FcsMemo* m, double& c, double& s) {
  const auto key = std::bit_cast<std::uint64_t>(x);
  if (m && m->valid && m->key == key) {
    c = m->r[0];
    s = m->r[1];
    return;
  }
  c = std::cos(x);
  s = std::sin(x);
  if (m) *m = FcsMemo{key, true, {c, s, 0.0, 0.0}};
}

// The source point on the ellipsoid surface (FGLocation::SetPositionGeodetic, h = 0): its
// geocentric latitude, that latitude's cos and sin, and its radius.
void waypoint_source(const SystemsModel& sm, double lat_geod, FcsMemo* m, double out[4]) {
  const auto key = std::bit_cast<std::uint64_t>(lat_geod);
  if (m && m->valid && m->key == key) {
    std::copy(m->r, m->r + 4, out);
    return;
  }
  const double a = sm.semimajor, b = sm.semiminor;
  const double e2 = a > 0.0 ? 1.0 - (b * b) / (a * a) : 0.0;
  const double sl = std::sin(lat_geod), cl = std::cos(lat_geod);
  const double N = a / std::sqrt(1.0 - e2 * sl * sl);
  const double rxy = N * cl, z = N * (1.0 - e2) * sl;
  const double radius = std::sqrt(rxy * rxy + z * z);
  const double lat = radius > 0.0 ? std::atan2(z, rxy) : 0.0;  // geocentric
  out[0] = lat;
  out[1] = std::cos(lat);
  out[2] = std::sin(lat);
  out[3] = radius;
  if (m) {
    *m = FcsMemo{key, true, {}};
    std::copy(out, out + 4, m->r);
  }
}

}  // namespace

double angle_output(const FcsComponent& c, const double* v, FcsMemos* memo) {
  const double source = c.a1.get(v) * c.u1;
  const double target = c.a2.get(v) * c.u2;
  const double x1 = std::cos(source), y1 = std::sin(source);
  double x2, y2;
  cos_sin(target, memo ? &memo->angle_target : nullptr, x2, y2);
  const double dot = std::max(-1.0, std::min(x1 * x2 + y1 * y2, 1.0));
  const double angle = std::acos(dot);
  return (x1 * y2 >= x2 * y1 ? angle : -angle) * c.out_scale;
}

double waypoint_output(const FcsComponent& c, const SystemsModel& sm, const double* v,
                       FcsMemos* memo) {
  const double tgt_lat = c.a1.get(v) * c.u1, tgt_lon = c.a2.get(v) * c.u2;
  const double src_lat_geod = c.a3.get(v) * c.u3, src_lon = c.a4.get(v) * c.u4;
  if (std::fabs(tgt_lat) > std::numbers::pi / 2.0 ||
      std::fabs(src_lat_geod) > std::numbers::pi / 2.0)
    return std::nan("");  // JSBSim aborts; the step reports a non-finite state
  double src[4];
  waypoint_source(sm, src_lat_geod, memo ? &memo->wp_source : nullptr, src);
  const double lat = src[0], cos_lat = src[1], sin_lat = src[2], radius = src[3];
  double cos_tgt, sin_tgt;
  cos_sin(tgt_lat, memo ? &memo->wp_target : nullptr, cos_tgt, sin_tgt);
  const double dlon = tgt_lon - src_lon;
  if (c.kind == FcsKind::kWaypointHeading) {
    const double y = std::sin(dlon) * cos_tgt;
    const double x = cos_lat * sin_tgt - sin_lat * cos_tgt * std::cos(dlon);
    double h = std::atan2(y, x);
    if (h < 0) h += 2.0 * std::numbers::pi;
    return h * c.out_scale;
  }
  const double dlat = tgt_lat - lat;
  const double s1 = std::sin(0.5 * dlat), s2 = std::sin(0.5 * dlon);
  const double d = s1 * s1 + cos_lat * cos_tgt * s2 * s2;
  return 2.0 * radius * std::atan2(std::sqrt(d), std::sqrt(1.0 - d)) * c.out_scale;
}

}  // namespace sortie
