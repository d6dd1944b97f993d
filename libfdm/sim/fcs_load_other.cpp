// Components without an <input>: the inertial sensors (accelerometer, gyro, magnetometer),
// the distributor, and the linear actuator (FGLinearActuator's counter with hysteresis).
#include <cmath>

#include "libfdm/parse/units.h"
#include "libfdm/sim/fcs_load.h"
#include "libfdm/sim/load_parts.h"

namespace sortie {

void FcsLoader::inertial_sensor(const Element& el, FcsComponent& c) const {
  // FGSensor's own parameters and properties, then the orientation and axis.
  c.inputs.push_back(FcsValue{});  // placeholder: the measured quantity replaces it
  sensor(el, c);
  c.inputs.clear();
  if (const Element* o = el.child("orientation")) {
    const std::string unit = o->attr_or("unit", "RAD");
    double a[3] = {0, 0, 0};
    const char* names[3] = {"roll", "pitch", "yaw"};
    for (int i = 0; i < 3; ++i)
      if (const Element* e = o->child(names[i]))
        a[i] = convert_units(e->number(), unit, "RAD", e->loc);
    const double cr = std::cos(a[0]), sr = std::sin(a[0]), cp = std::cos(a[1]);
    const double sp = std::sin(a[1]), cy = std::cos(a[2]), sy = std::sin(a[2]);
    const double t[3][3] = {{cp * cy, cp * sy, -sp},
                            {sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, sr * cp},
                            {cr * sp * cy + sr * sy, cr * sp * sy - sr * cy, cr * cp}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c.orient[i][j] = t[i][j];
  }
  const Element* ax = el.child("axis");
  if (!ax) el.fail("<" + el.name + "> needs an <axis> (X, Y or Z)");
  const std::string a = ax->trimmed_text();
  if (a == "X" || a == "x")
    c.axis = 0;
  else if (a == "Y" || a == "y")
    c.axis = 1;
  else if (a == "Z" || a == "z")
    c.axis = 2;
  else
    ax->fail("unknown <axis> \"" + a + "\" (X, Y or Z)");
  if (c.kind == FcsKind::kGyro) return;
  const Element* loc = el.child("location");
  if (!loc) el.fail("<" + el.name + "> needs a <location>");
  const Eigen::Vector3d r = read_location(*loc, "IN");
  for (int i = 0; i < 3; ++i) c.location_in[i] = r[i];
}

void FcsLoader::distributor(const Element& el, FcsComponent& c) const {
  const std::string type = el.attr_or("type", "");
  if (type != "inclusive" && type != "exclusive")
    el.fail("<distributor> type must be \"inclusive\" or \"exclusive\", not \"" + type + "\"");
  c.exclusive = type == "exclusive";
  for (const Element* ce : el.children_named("case")) {
    FcsDistributorCase k;
    if (const Element* t = ce->child("test")) {
      k.has_test = true;
      k.condition = compile_condition(*t, m.props);
    }
    for (const Element* p : ce->children_named("property")) {
      const std::string* val = p->attr("value");
      if (!val) p->fail("<property> in a distributor <case> needs a value= attribute");
      k.props.push_back(target(p->trimmed_text(), p->loc).id);
      k.values.push_back(value_text(*val, p->loc));
    }
    c.cases.push_back(std::move(k));
  }
}

void FcsLoader::linear_actuator(const Element& el, FcsComponent& c) const {
  if (c.inputs.empty()) el.fail("<linear_actuator> needs an <input>");
  auto param = [&](const char* tag, FcsValue& v, bool& has) {
    if (const Element* e = el.child(tag)) v = value(*e), has = true;
  };
  param("set", c.a1, c.has_set);
  param("reset", c.a2, c.has_reset);
  param("versus", c.a3, c.has_versus);
  param("bias", c.a4, c.has_bias);
  auto number = [&](const char* tag, double& x) {
    if (const Element* e = el.child(tag)) x = e->number();
  };
  number("module", c.module);
  number("hysteresis", c.lin_hysteresis);
  number("lag", c.lin_lag);
  number("rate", c.lin_rate);
  number("gain", c.lin_gain);
  // JSBSim forces out-of-range values (with a message) to these.
  if (c.module < 0) c.module = 1.0;
  if (c.lin_hysteresis < 0) c.lin_hysteresis = 0.0;
  if (c.lin_lag < 0) c.lin_lag = 0.0;
  if (c.lin_rate <= 0 || c.lin_rate > 1.0) c.lin_rate = 0.5;
}

}  // namespace sortie
