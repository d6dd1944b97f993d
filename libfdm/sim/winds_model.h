#pragma once
#include <cstdint>
// Winds, gusts and turbulence: the compiled part (WindsModel, in Model) and what they change
// during a run (WindsState, in State). Their properties are core slots (slots.h), always
// defined, as JSBSim's FGWinds always binds them; the property values are part of the state
// (steady wind, gust and turbulence settings), the rest lives here.
#include <Eigen/Dense>

#include "libfdm/model/random.h"
#include "libfdm/model/turbulence.h"

namespace sortie {

struct WindsModel {};

struct WindsState {
  DrydenFilter dryden;  // Milspec/Tustin filter memories
  CulpState culp;
  // 1-cosine gust: time since its start [s], its unit direction in NED fixed when it starts
  // (JSBSim's vWindTransformed), and its current wind [ft/s].
  double gust_elapsed = 0.0;
  Eigen::Vector3d gust_dir_ned = Eigen::Vector3d::Zero();
  Eigen::Vector3d cosine_gust_ned = Eigen::Vector3d::Zero();
  // What run_winds last published for the properties whose setters act on the wind vector
  // (atmosphere/wind-mag-fps, psiw-rad, randomseed): a different value in the slot is a write.
  double psiw = 0.0;        // [rad], JSBSim's psiw: where the steady wind blows to, [0, 2pi)
  double wind_mag = 0.0;    // [ft/s]
  double seed_shown = 0.0;  // atmosphere/randomseed as last published
  // The turbulence stream: keyed from the seed in effect (atmosphere/randomseed once written,
  // else simulation/randomseed); rekeyed when that seed changes.
  RngStream rng;
  bool own_seed = false;
  bool keyed = false;
  double keyed_seed = 0.0;
  std::uint64_t keyed_run = 0;  // State::stream_run the stream was keyed with
};

}  // namespace sortie
