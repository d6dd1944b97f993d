#pragma once
// DAVE-ML models inside a JSBSim-format aircraft. In <aerodynamics> or a <system>/<autopilot>/
// <flight_control> file:
//
//   <daveml file="F16_aero.dml" prefix="daveml/aero">      (prefix defaults to daveml/<stem>)
//     <input var="angleOfAttack" property="aero/alpha-deg" unit="DEG"/>
//     <input var="vrsPositionOfCM" value="25"/>
//     <output var="aeroBodyForceCoefficient_X" property="aero/coefficient/CX"/>
//   </daveml>
//
// var= is a varID or a variable's name= (the AIAA standard name). An input copies the property
// into the variable each evaluation (converted from unit= to the variable's units= when both are
// given and differ), or fixes its value; unmapped inputs keep their initialValue. An output
// copies the variable to the property (defining it if needed). Every variable is also readable
// as <prefix>/<varID>. The model's definitions run where the section's functions run: in
// <aerodynamics> after the air data of the current evaluation, in systems before the FCS.
//
// In <mass_balance>, a <daveml> element is evaluated once at load time and its outputs become
// mass-balance entries: <output var=".." element="ixx|iyy|izz|ixy|ixz|iyz|emptywt"/> (products of
// inertia as positive integrals, i.e. negated_crossproduct_inertia="false"; emptywt from a mass
// or a weight), and element="cg-offset-x|y|z": the centre of mass relative to the AERORP of
// <metrics> in body axes (ft, +forward, +right, +down), giving <location name="CG">.
#include <Eigen/Dense>
#include <filesystem>
#include <vector>

#include "libfdm/model/daveml.h"

namespace sortie {

// Functions (input copies, the model, output copies) appended to `out`.
void append_daveml(const Element& el, const std::filesystem::path& aircraft_dir,
                   PropertyRegistry& props, std::vector<Function>& out);

// A copy of <mass_balance> with its <daveml> children replaced by the entries they produce.
Element expand_daveml_mass_balance(const Element& mass_balance,
                                   const std::filesystem::path& aircraft_dir,
                                   const Eigen::Vector3d& aerorp_in);

}  // namespace sortie
