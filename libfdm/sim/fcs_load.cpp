#include "libfdm/sim/fcs_load.h"

#include <cctype>

#include "libfdm/sim/fcs_properties.h"

namespace sortie {

namespace {

struct KindName {
  const char* element;
  FcsKind kind;
};

constexpr KindName kKinds[] = {
    {"summer", FcsKind::kSummer},
    {"pure_gain", FcsKind::kPureGain},
    {"scheduled_gain", FcsKind::kScheduledGain},
    {"aerosurface_scale", FcsKind::kAeroScale},
    {"switch", FcsKind::kSwitch},
    {"kinematic", FcsKind::kKinematic},
    {"deadband", FcsKind::kDeadband},
    {"fcs_function", FcsKind::kFunction},
    {"pid", FcsKind::kPid},
    {"integrator", FcsKind::kPid},
    {"lag_filter", FcsKind::kLag},
    {"lead_lag_filter", FcsKind::kLeadLag},
    {"washout_filter", FcsKind::kWashout},
    {"second_order_filter", FcsKind::kSecondOrder},
    {"actuator", FcsKind::kActuator},
    {"sensor", FcsKind::kSensor},
    {"accelerometer", FcsKind::kAccelerometer},
    {"gyro", FcsKind::kGyro},
    {"magnetometer", FcsKind::kMagnetometer},
    {"angle", FcsKind::kAngle},
    {"waypoint_heading", FcsKind::kWaypointHeading},
    {"waypoint_distance", FcsKind::kWaypointDistance},
    {"distributor", FcsKind::kDistributor},
    {"linear_actuator", FcsKind::kLinearActuator},
};

void need_inputs(const Element& el, const FcsComponent& c, std::size_t n) {
  if (c.inputs.size() < n)
    el.fail("<" + el.name + " name=\"" + c.name + "\"> needs " + std::to_string(n) +
            " <input> element" + (n > 1 ? "s" : ""));
}

}  // namespace

std::string FcsLoader::property_name(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  std::string out = "fcs/";
  for (char ch : name) {
    const auto u = static_cast<unsigned char>(ch);
    out.push_back(std::isupper(u) ? static_cast<char>(std::tolower(u))
                                  : (std::isspace(u) ? '-' : ch));
  }
  return out;
}

FcsValue FcsLoader::value_text(const std::string& text, const SourceLoc& where) const {
  FcsValue out;
  if (text.empty()) throw LoadError(where, "expected a number or a property name");
  double x;
  if (parse_double(text, x)) {
    out.value = x;
    return out;
  }
  std::string name = text;
  if (name[0] == '-') {
    out.sign = -1.0;
    name.erase(0, 1);
  }
  out.id = m.props.reference(name, where);
  return out;
}

FcsValue FcsLoader::value(const Element& el) const { return value_text(el.trimmed_text(), el.loc); }

FcsTarget FcsLoader::target(const std::string& name, const SourceLoc& where) const {
  if (name.empty()) throw LoadError(where, "empty property name");
  auto id = m.props.find(name);
  return fcs_target(m.props, id ? *id : m.props.define(name, kReadWrite, 0.0, where));
}

void FcsLoader::common(const Element& el, FcsComponent& c) const {
  c.name = el.attr_or("name", "");
  // A component without a name (JSBSim accepts one) only writes its <output>s.
  if (c.name.empty() && el.children_named("output").empty())
    el.fail("<" + el.name + "> needs a name= attribute or an <output>");
  c.loc = el.loc;
  c.rate = rate;
  for (const Element* in : el.children_named("input")) c.inputs.push_back(value(*in));
  for (const Element* init : el.children_named("init")) (void)value(*init);
  for (const Element* o : el.children_named("output"))
    c.outputs.push_back(target(o->trimmed_text(), o->loc));
  if (const Element* d = el.child("delay")) {
    const FcsValue dv = value(*d);
    if (!dv.is_constant()) d->fail("<delay> must be a number");
    c.delay_time = dv.value;
    const std::string type = d->attr_or("type", "");
    if (type != "" && type != "time" && type != "frames")
      d->fail("unknown <delay type=\"" + type + "\"> (time or frames)");
    c.delay_is_time = type != "frames";
    if (!c.delay_is_time) c.delay = static_cast<int>(static_cast<unsigned>(dv.value));
  }
  if (const Element* clip = el.child("clipto")) {
    const Element* lo = clip->child("min");
    const Element* hi = clip->child("max");
    if (!lo || !hi) clip->fail("<clipto> needs <min> and <max>");
    c.clip_min = value(*lo);
    c.clip_max = value(*hi);
    c.cyclic = clip->attr_or("type", "") == "cyclic";
    c.clip = true;
  }
}

void FcsLoader::gain(const Element& el, FcsComponent& c) const {
  need_inputs(el, c, 1);
  if (const Element* g = el.child("gain")) c.gain = value(*g);
  if (c.kind == FcsKind::kAeroScale) {
    if (const Element* d = el.child("domain"); d && d->child("min") && d->child("max")) {
      c.in_min = d->child("min")->number();
      c.in_max = d->child("max")->number();
    }
    const Element* r = el.child("range");
    if (!r) el.fail("<aerosurface_scale> needs a <range>");
    if (!r->child("min") || !r->child("max")) r->fail("<range> needs <min> and <max>");
    c.out_min = r->child("min")->number();
    c.out_max = r->child("max")->number();
    if (const Element* z = el.child("zero_centered")) {
      const std::string t = z->trimmed_text();
      c.zero_centered = !(t == "0" || t == "false");
    }
  }
  if (c.kind == FcsKind::kScheduledGain) {
    const Element* t = el.child("table");
    if (!t) el.fail("<scheduled_gain> needs a <table>");
    c.expr = compile_table(*t, fc);
  }
}

void FcsLoader::switch_tests(const Element& el, FcsComponent& c) const {
  auto test_value = [&](const Element& t) {
    const std::string* v = t.attr("value");
    if (!v) t.fail("<" + t.name + "> in a switch needs a value= attribute");
    std::string text = *v;
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
      text.erase(0, 1);
    return value_text(text, t.loc);
  };
  if (const Element* d = el.child("default")) {
    FcsSwitchTest t;
    t.is_default = true;
    t.value = test_value(*d);
    c.tests.push_back(std::move(t));
  }
  for (const Element* te : el.children_named("test")) {
    FcsSwitchTest t;
    t.condition = compile_condition(*te, m.props);
    t.value = test_value(*te);
    c.tests.push_back(std::move(t));
  }
}

void FcsLoader::kinematic(const Element& el, FcsComponent& c) const {
  need_inputs(el, c, 1);
  c.scale = el.child("noscale") == nullptr;
  const Element* trav = el.child("traverse");
  if (!trav) el.fail("<kinematic> needs a <traverse>");
  for (const Element* s : trav->children_named("setting")) {
    const Element* p = s->child("position");
    const Element* t = s->child("time");
    if (!p || !t) s->fail("<setting> needs <position> and <time>");
    c.detents.push_back(p->number());
    c.times.push_back(t->number());
  }
  if (c.detents.size() <= 1) el.fail("<kinematic> needs more than one <setting>");
}

FcsComponent FcsLoader::compile(const Element& el) {
  const KindName* kn = nullptr;
  for (const auto& k : kKinds)
    if (el.name == k.element) kn = &k;
  if (!kn) el.fail("unknown flight-control component <" + el.name + ">");
  FcsComponent c;
  c.kind = kn->kind;
  common(el, c);
  switch (c.kind) {
    case FcsKind::kSummer:
      if (const Element* b = el.child("bias")) c.bias = b->number();
      break;
    case FcsKind::kPureGain:
    case FcsKind::kScheduledGain:
    case FcsKind::kAeroScale:
      gain(el, c);
      break;
    case FcsKind::kSwitch:
      switch_tests(el, c);
      break;
    case FcsKind::kKinematic:
      kinematic(el, c);
      break;
    case FcsKind::kDeadband:
      need_inputs(el, c, 1);
      if (const Element* w = el.child("width")) c.c[0] = value(*w);
      if (const Element* g = el.child("gain")) c.gain_num = g->number();
      break;
    case FcsKind::kFunction: {
      const Element* fn = el.child("function");
      if (!fn) el.fail("<fcs_function> needs a <function>");
      c.expr = fc.compile(*fn);
      break;
    }
    case FcsKind::kPid:
      pid(el, c, el.name == "integrator");
      break;
    case FcsKind::kLag:
    case FcsKind::kLeadLag:
    case FcsKind::kWashout:
    case FcsKind::kSecondOrder:
      filter(el, c);
      break;
    case FcsKind::kActuator:
      actuator(el, c);
      break;
    case FcsKind::kSensor:
      sensor(el, c);
      break;
    case FcsKind::kAccelerometer:
    case FcsKind::kGyro:
    case FcsKind::kMagnetometer:
      inertial_sensor(el, c);
      break;
    case FcsKind::kAngle:
      angle(el, c);
      break;
    case FcsKind::kWaypointHeading:
    case FcsKind::kWaypointDistance:
      waypoint(el, c);
      break;
    case FcsKind::kDistributor:
      distributor(el, c);
      break;
    case FcsKind::kLinearActuator:
      linear_actuator(el, c);
      break;
  }
  // JSBSim binds the component's own property after its <output>s.
  if (!c.name.empty()) c.outputs.push_back(target(property_name(c.name), el.loc));
  return c;
}

}  // namespace sortie
