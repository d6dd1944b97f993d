// <initialize> files, versions 1 and 2, read in JSBSim's order (FGInitialCondition::Load_v1 and
// Load_v2): each element present is applied through the ic/* setters in a fixed sequence.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "libfdm/parse/units.h"
#include "libfdm/sim/initial_conditions.h"
#include "libfdm/sim/initial_conditions_math.h"

namespace sortie {

using namespace ic_detail;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Runs a setter for element `el`; errors without a location (missing atmosphere) get el's.
template <typename F>
void at(const Element& el, F&& apply) {
  try {
    apply();
  } catch (const LoadError& e) {
    if (!e.where().file.empty()) throw;
    el.fail(e.message());
  }
}

// Applies `set(value)` when <name> is present, its value converted to `unit` ("" = none).
template <typename F>
void if_child(const Element& parent, const char* name, std::string_view unit, F&& set) {
  const Element* c = parent.child(name);
  if (!c) return;
  double v = unit.empty() ? c->number() : c->number_in(unit);
  at(*c, [&] { set(v); });
}

void require(const Element& el, bool ok, const std::string& what) {
  if (!ok) el.fail(what);
}

// x|roll, y|pitch, z|yaw (absent -> 0), all in the parent's unit= (JSBSim ignores any unit= on
// the components).
V3 triplet_in(const Element& el, std::string_view unit) {
  const std::string* u = el.attr("unit");
  double f = 1.0;
  if (u && !u->empty()) f = convert_units(1.0, *u, unit, el.loc);
  const char* names[3][2] = {{"x", "roll"}, {"y", "pitch"}, {"z", "yaw"}};
  V3 out(0, 0, 0);
  for (int i = 0; i < 3; ++i) {
    const Element* c = el.child(names[i][0]);
    if (!c) c = el.child(names[i][1]);
    if (!c) continue;
    out(i) = c->number();
    if (u && !u->empty()) out(i) *= f;
  }
  return out;
}

void load_latitude(InitialConditions& ic, const IcEnvironment& env, const Element& parent) {
  const Element* el = parent.child("latitude");
  if (!el) return;
  double lat = el->number_in("RAD");
  if (std::fabs(lat) > 0.5 * kPi) el->fail("latitude is outside [-90 deg, +90 deg]");
  std::string type = el->attr_or("type", "");
  at(*el, [&] {
    if (type == "geod" || type == "geodetic")
      ic.set_lat_geod_rad(env, lat);
    else
      ic.set_lat_gc_rad(env, lat);
  });
}

TrimRequest trim_request(const Element& el) {
  std::string t = lower(el.trimmed_text());
  if (t == "1" || t == "ground") return TrimRequest::kGround;
  if (t == "longitudinal") return TrimRequest::kLongitudinal;
  if (t == "full") return TrimRequest::kFull;
  if (t == "pullup") return TrimRequest::kPullup;
  if (t == "custom") return TrimRequest::kCustom;
  if (t == "turn") return TrimRequest::kTurn;
  if (t == "0" || t == "none") return TrimRequest::kNone;
  el.fail("unknown trim request \"" + el.trimmed_text() + "\"");
}

void load_v1_position(InitialConditions& ic, const IcEnvironment& env, const Element& doc) {
  if_child(doc, "longitude", "RAD", [&](double v) { ic.set_lon_rad(env, v); });
  if_child(doc, "elevation", "FT", [&](double v) { ic.set_terrain_elevation_ft(env, v); });
  if (doc.child("altitude"))
    if_child(doc, "altitude", "FT", [&](double v) { ic.set_h_agl_ft(env, v); });
  else if (doc.child("altitudeAGL"))
    if_child(doc, "altitudeAGL", "FT", [&](double v) { ic.set_h_agl_ft(env, v); });
  else
    if_child(doc, "altitudeMSL", "FT", [&](double v) { ic.set_h_sl_ft(env, v); });
  load_latitude(ic, env, doc);
}

void load_v1_orientation(InitialConditions& ic, const Element& doc) {
  V3 e = ic.euler_rad();
  if_child(doc, "phi", "RAD", [&](double v) { e(0) = v; });
  if_child(doc, "theta", "RAD", [&](double v) { e(1) = v; });
  if_child(doc, "psi", "RAD", [&](double v) { e(2) = v; });
  ic.q_local_to_body = quat_from_euler(e);
}

void load_v1_speeds(InitialConditions& ic, const IcEnvironment& env, const Element& doc) {
  auto checked = [&](const char* name, bool ok) {
    require(*doc.child(name), ok,
            std::string("<") + name + "> cannot be reached (JSBSim refuses it)");
  };
  if_child(doc, "ubody", "FT/SEC", [&](double v) { ic.set_body_velocity_fps(0, v); });
  if_child(doc, "vbody", "FT/SEC", [&](double v) { ic.set_body_velocity_fps(1, v); });
  if_child(doc, "wbody", "FT/SEC", [&](double v) { ic.set_body_velocity_fps(2, v); });
  if_child(doc, "vnorth", "FT/SEC", [&](double v) { ic.set_ned_velocity_fps(0, v); });
  if_child(doc, "veast", "FT/SEC", [&](double v) { ic.set_ned_velocity_fps(1, v); });
  if_child(doc, "vdown", "FT/SEC", [&](double v) { ic.set_ned_velocity_fps(2, v); });
  if_child(doc, "vc", "KTS", [&](double v) { ic.set_vc_kts(env, v); });
  if_child(doc, "vt", "KTS", [&](double v) { ic.set_vt_kts(v); });
  if_child(doc, "mach", "", [&](double v) { ic.set_mach(env, v); });
  if_child(doc, "gamma", "DEG", [&](double v) { checked("gamma", ic.set_gamma_deg(v)); });
  if_child(doc, "roc", "FT/SEC", [&](double v) { checked("roc", ic.set_roc_fps(v)); });
  if_child(doc, "vground", "KTS", [&](double v) { ic.set_vg_kts(v); });
  if_child(doc, "alpha", "DEG", [&](double v) { checked("alpha", ic.set_alpha_deg(v)); });
  if_child(doc, "beta", "DEG", [&](double v) { ic.set_beta_deg(v); });
  if_child(doc, "vwind", "KTS", [&](double v) { ic.set_wind_mag_kts(v); });
  if_child(doc, "winddir", "DEG", [&](double v) { ic.set_wind_dir_deg(v); });
  if_child(doc, "hwind", "KTS", [&](double v) { ic.set_head_wind_kts(v); });
  if_child(doc, "xwind", "KTS", [&](double v) { ic.set_cross_wind_kts(v); });
}

void load_v1(InitialConditions& ic, const IcEnvironment& env, const Element& doc) {
  load_v1_position(ic, env, doc);
  load_v1_orientation(ic, doc);
  load_v1_speeds(ic, env, doc);
  if_child(doc, "targetNlf", "", [&](double v) { ic.target_nlf = v; });
  if (const Element* t = doc.child("trim")) ic.trim = trim_request(*t);
  // The reference JSBSim starts v1 files with zero body rates relative to ECEF.
  ic.pqr_rad_s.setZero();
}

M3 earth_to_inertial_rotation(double epa) {  // Ti2ec
  return rows(std::cos(epa), std::sin(epa), 0.0, -std::sin(epa), std::cos(epa), 0.0, 0.0, 0.0, 1.0);
}

std::string frame_of(const Element& el) { return lower(el.attr_or("frame", "")); }

void load_v2_position(InitialConditions& ic, const IcEnvironment& env, const Element& doc,
                      const M3& ti2ec) {
  const Element* pos = doc.child("position");
  if (!pos) doc.fail("initial position (<position>) is not specified");
  std::string frame = frame_of(*pos);
  if (frame == "eci") {
    ic.r_ecef_ft = mul(ti2ec, triplet_in(*pos, "FT"));
  } else if (frame != "ecef") {
    pos->fail("position frame \"" + pos->attr_or("frame", "") + "\" is neither ECI nor ECEF");
  } else if (pos->child("x") || pos->child("y") || pos->child("z")) {
    ic.r_ecef_ft = triplet_in(*pos, "FT");
  } else {
    if_child(*pos, "longitude", "RAD", [&](double v) { ic.set_lon_rad(env, v); });
    if (pos->child("radius"))
      if_child(*pos, "radius", "FT", [&](double v) { ic.r_ecef_ft *= v / mag(ic.r_ecef_ft); });
    else if (pos->child("altitudeAGL"))
      if_child(*pos, "altitudeAGL", "FT", [&](double v) { ic.set_h_agl_ft(env, v); });
    else if (pos->child("altitudeMSL"))
      if_child(*pos, "altitudeMSL", "FT", [&](double v) { ic.set_h_sl_ft(env, v); });
    else
      pos->fail("no altitude or radius initial condition is given");
    load_latitude(ic, env, *pos);
  }
}

void load_v2_orientation(InitialConditions& ic, const Element& doc, const M3& ti2ec) {
  const Element* el = doc.child("orientation");
  if (!el) return;
  std::string frame = frame_of(*el);
  Q4 q = quat_from_euler(triplet_in(*el, "RAD"));
  M3 tl2ec = ic.t_ecef_to_ned().transpose();
  if (frame == "eci")
    ic.q_local_to_body = quat_mul(quat_from_matrix(mul(ti2ec.transpose(), tl2ec)), q);
  else if (frame == "ecef")
    ic.q_local_to_body = quat_mul(quat_from_matrix(tl2ec), q);
  else if (frame == "local")
    ic.q_local_to_body = q;
  else
    el->fail("orientation frame \"" + el->attr_or("frame", "") + "\" is not supported");
}

void load_v2_velocity(InitialConditions& ic, const Element& doc, const M3& ti2ec, const V3& omega) {
  const Element* el = doc.child("velocity");
  V3 v_ned(0, 0, 0);
  if (el) {
    std::string frame = frame_of(*el);
    V3 v = triplet_in(*el, "FT/SEC");
    M3 tec2l = ic.t_ecef_to_ned();
    ic.last_speed = IcSpeedSet::kNed;
    if (frame == "eci") {
      v_ned = mul(tec2l, V3(v - cross(omega, mul(ti2ec.transpose(), ic.r_ecef_ft))));
    } else if (frame == "ecef") {
      v_ned = mul(tec2l, v);
    } else if (frame == "local") {
      v_ned = v;
    } else if (frame == "body") {
      v_ned = mul(ic.t_local_to_body().transpose(), v);
      ic.last_speed = IcSpeedSet::kUvw;
    } else {
      el->fail("velocity frame \"" + el->attr_or("frame", "") + "\" is not supported");
    }
  }
  ic.v_ned_fps = v_ned;
  set_airspeed_vector(ic, v_ned);
}

void load_v2_rates(InitialConditions& ic, const Element& doc, const M3& ti2ec, const V3& omega) {
  const Element* el = doc.child("attitude_rate");
  ic.pqr_rad_s.setZero();
  if (!el) return;
  std::string frame = frame_of(*el);
  V3 w = triplet_in(*el, "RAD/SEC");
  M3 tl2b = ic.t_local_to_body();
  M3 tec2l = ic.t_ecef_to_ned();
  if (frame == "eci") {
    ic.pqr_rad_s = mul(mul(tl2b, mul(tec2l, ti2ec)), V3(w - omega));
  } else if (frame == "ecef") {
    ic.pqr_rad_s = mul(mul(tl2b, tec2l), w);
  } else if (frame == "local") {
    // Rotation of the local frame, in local axes (Stevens & Lewis 1.5-14a).
    double rinv = 1.0 / ic.radius_ft();
    const V3& v = ic.v_ned_fps;
    V3 omega_local(rinv * v(1), -rinv * v(0), -rinv * v(1) * std::tan(ic.lat_gc_rad()));
    ic.pqr_rad_s = mul(tl2b, V3(w + omega_local));
  } else if (frame == "body") {
    ic.pqr_rad_s = w;
  } else if (!frame.empty()) {
    el->fail("attitude rate frame \"" + el->attr_or("frame", "") + "\" is not supported");
  }
}

void load_v2(InitialConditions& ic, const IcEnvironment& env, const Element& doc) {
  if_child(doc, "earth_position_angle", "RAD", [&](double v) { ic.epa_rad = v; });
  if_child(doc, "planet_position_angle", "RAD", [&](double v) { ic.epa_rad = v; });
  M3 ti2ec = earth_to_inertial_rotation(ic.epa_rad);
  if (const Element* r = doc.child("planet_rotation_rate")) {
    std::string u = r->attr_or("unit", "");
    bool per_sec = u.size() > 4 && u.compare(u.size() - 4, 4, "/SEC") == 0;
    ic.planet_rotation_rad_s = r->number_in(per_sec ? "RAD/SEC" : "RAD");
  }
  V3 omega(0, 0, ic.planet_rotation_rad_s.value_or(env.planet.rotation_rad_s));
  if_child(doc, "elevation", "FT", [&](double v) { ic.terrain_elevation_ft = v; });
  load_v2_position(ic, env, doc, ti2ec);
  load_v2_orientation(ic, doc, ti2ec);
  load_v2_velocity(ic, doc, ti2ec, omega);
  load_v2_rates(ic, doc, ti2ec, omega);
}

void load_running(InitialConditions& ic, const Element& doc) {
  for (const Element* r : doc.children_named("running")) {
    double n = r->number();
    if (n != std::trunc(n) || n < -1 || n > 31)
      r->fail("<running> needs -1 or an engine index 0..31");
    ic.engines_running |= n == -1 ? 0xFFFFFFFFu : (1u << static_cast<unsigned>(n));
  }
}

}  // namespace

InitialConditions parse_initial_conditions(const Element& el, const IcEnvironment& env) {
  if (el.name != "initialize") el.fail("<" + el.name + "> is not an <initialize> element");
  InitialConditions ic = InitialConditions::at_rest(env.planet);
  double version = el.has_attr("version") ? el.attr_number("version") : 1.0;
  if (version >= 3.0 || version < 1.0)
    el.fail("only initialization file versions 1 and 2 are supported");
  if (version >= 2.0)
    load_v2(ic, env, el);
  else
    load_v1(ic, env, el);
  load_running(ic, el);
  return ic;
}

}  // namespace sortie
