// Eigenvalues of A, their frequencies and damping, and a name from where each mode lives.
#include <algorithm>
#include <cmath>

#include "linearize/linearize.h"

namespace sortie::lin {

namespace {

// The flight states and propeller RPMs; any other state is the model's own (FCS, property).
bool is_flight(const std::string& s) {
  static const char* kNames[] = {"Vt",  "Alpha", "Theta", "Q",        "Beta",      "Phi", "P",
                                 "Psi", "R",     "Rpm0",  "Latitude", "Longitude", "Alt"};
  for (const char* n : kNames)
    if (s == n) return true;
  return s.size() == 4 && s.compare(0, 3, "Rpm") == 0;
}

bool is_lateral(const std::string& s) {
  return s == "Beta" || s == "Phi" || s == "P" || s == "R" || s == "Psi";
}

// Weight that makes eigenvector components comparable across units.
double weight(const StateSpace& ss, std::size_t i) {
  if (ss.states[i] == "Vt") return 1.0 / std::max(1.0, std::abs(ss.x0[static_cast<long>(i)]));
  if (ss.state_units[i] == "ft") return 1e-3;
  if (ss.states[i] == "Latitude" || ss.states[i] == "Longitude") return 0.0;
  return 1.0;
}

}  // namespace

std::vector<Mode> modes(const StateSpace& ss) {
  std::vector<Mode> out;
  if (ss.A.rows() == 0) return out;
  Eigen::EigenSolver<Eigen::MatrixXd> es(ss.A);
  const auto lam = es.eigenvalues();
  const auto vec = es.eigenvectors();
  struct Item {
    Mode m;
    double lat_share;
    std::string dominant;
  };
  std::vector<Item> items;
  for (long k = 0; k < lam.size(); ++k) {
    if (lam[k].imag() < 0.0) continue;  // one of each conjugate pair
    Item it;
    Mode& md = it.m;
    md.eigenvalue = lam[k];
    md.natural_frequency = std::abs(lam[k]);
    md.damping = md.natural_frequency > 0.0 ? -lam[k].real() / md.natural_frequency : 0.0;
    md.period = lam[k].imag() > 0.0 ? 2.0 * M_PI / lam[k].imag() : 0.0;
    md.unstable = lam[k].real() > 0.0;
    md.time_to_half = lam[k].real() != 0.0 ? std::log(2.0) / std::abs(lam[k].real()) : 0.0;
    double lat = 0.0, total = 0.0, best = -1.0;
    for (std::size_t i = 0; i < ss.states.size(); ++i) {
      const double a = std::abs(vec(static_cast<long>(i), k)) * weight(ss, i);
      total += a;
      if (is_lateral(ss.states[i])) lat += a;
      if (a > best) best = a, it.dominant = ss.states[i];
    }
    it.lat_share = total > 0.0 ? lat / total : 0.0;
    items.push_back(it);
  }
  // Name: oscillatory longitudinal pairs by frequency (short period above phugoid), the
  // lateral pair dutch roll; real lateral roots by speed (roll subsidence fastest, spiral
  // slowest); roots at zero by the state they move, and roots that live in an FCS or property
  // state (an actuator's lag, a filter) by that state, so they do not take a flight mode's name.
  std::vector<Item*> lon_osc, lat_real;
  for (auto& it : items) {
    const bool osc = it.m.eigenvalue.imag() > 1e-9;
    const bool zero = std::abs(it.m.eigenvalue) < 1e-6;
    const bool lat = it.lat_share > 0.5;
    if (zero)
      it.m.name = "neutral (" + it.dominant + ")";
    else if (!is_flight(it.dominant))
      it.m.name = (osc ? "oscillation (" : "real (") + it.dominant + ")";
    else if (osc && lat)
      it.m.name = "dutch roll";
    else if (osc)
      lon_osc.push_back(&it);
    else if (lat)
      lat_real.push_back(&it);
    else
      it.m.name = "longitudinal real (" + it.dominant + ")";
  }
  std::sort(lon_osc.begin(), lon_osc.end(),
            [](Item* a, Item* b) { return a->m.natural_frequency > b->m.natural_frequency; });
  for (std::size_t i = 0; i < lon_osc.size(); ++i)
    lon_osc[i]->m.name = i == 0
                             ? "short period"
                             : (i + 1 == lon_osc.size() ? "phugoid" : "longitudinal oscillation");
  std::sort(lat_real.begin(), lat_real.end(),
            [](Item* a, Item* b) { return std::abs(a->m.eigenvalue) > std::abs(b->m.eigenvalue); });
  for (std::size_t i = 0; i < lat_real.size(); ++i)
    lat_real[i]->m.name =
        i == 0 ? "roll subsidence" : (i + 1 == lat_real.size() ? "spiral" : "lateral real");
  for (auto& it : items) out.push_back(it.m);
  return out;
}

}  // namespace sortie::lin
