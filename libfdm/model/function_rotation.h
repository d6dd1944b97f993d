#pragma once
// JSBSim's skydiver-component rotation operations. Arguments and results in degrees, as JSBSim.
namespace sortie {

// q = {alpha, beta, gamma, phi, theta, psi} [deg]: attitude of the intermediate body frame in the
// wind, then the z-y-x Euler angles from it to the local body frame. Returns the local angle.
double rotation_alpha_local(const double* q);
double rotation_beta_local(const double* q);
double rotation_gamma_local(const double* q);
// q = {rx, ry, rz, alpha, beta, gamma [deg], index 1..3}: component `index` of r expressed in the
// wind frame (body_to_wind) or back in the body frame (inverse). NaN for a bad index.
double rotation_frame(const double* q, bool wind_to_body);

}  // namespace sortie
