#pragma once
// Compiling one <channel> component element into an FcsComponent (JSBSim's FGFCSComponent
// constructors): inputs, outputs, <clipto>, <delay>, and the parameters of each kind.
#include "libfdm/sim/model.h"

namespace sortie {

struct FcsLoader {
  Model& m;
  FunctionCompiler& fc;
  int rate = 1;  // the enclosing channel's execrate

  // Throws LoadError (file:line, reason) for an unknown component or a missing element.
  FcsComponent compile(const Element& el);

  // A number or a "[-]property" (FGParameterValue).
  FcsValue value(const Element& el) const;
  FcsValue value_text(const std::string& text, const SourceLoc& where) const;
  // The component's property path: names without '/' become fcs/<lowercase, '-' for blanks>.
  static std::string property_name(const std::string& name);
  // The property a component writes: an existing one, or a new read-write one.
  FcsTarget target(const std::string& name, const SourceLoc& where) const;

  void common(const Element& el, FcsComponent& c) const;
  void gain(const Element& el, FcsComponent& c) const;
  void switch_tests(const Element& el, FcsComponent& c) const;
  void kinematic(const Element& el, FcsComponent& c) const;
  void filter(const Element& el, FcsComponent& c) const;
  void pid(const Element& el, FcsComponent& c, bool integrator) const;
  void actuator(const Element& el, FcsComponent& c) const;
  void sensor(const Element& el, FcsComponent& c) const;
  void angle(const Element& el, FcsComponent& c) const;
  void waypoint(const Element& el, FcsComponent& c) const;
  void distributor(const Element& el, FcsComponent& c) const;
  void linear_actuator(const Element& el, FcsComponent& c) const;
  void inertial_sensor(const Element& el, FcsComponent& c) const;
};

}  // namespace sortie
