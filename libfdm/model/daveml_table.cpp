#include "libfdm/model/daveml_table.h"

#include <algorithm>
#include <cmath>

namespace sortie {

namespace {

// Index of the interval [bp[i], bp[i+1]] to use and the fraction within it (may lie outside
// [0, 1] when extrapolating).
struct Cell {
  std::size_t i = 0;
  double f = 0.0;
};

Cell locate(const DmlAxis& ax, double x) {
  const auto& bp = ax.bp;
  x = std::clamp(x, ax.min, ax.max);
  if (bp.size() == 1) return {0, 0.0};
  const std::size_t last = bp.size() - 1;
  if (x <= bp[0] && !ax.extrap_lo) return {0, 0.0};
  if (x >= bp[last] && !ax.extrap_hi) return {last - 1, 1.0};
  std::size_t i = static_cast<std::size_t>(std::upper_bound(bp.begin(), bp.end(), x) - bp.begin());
  i = i == 0 ? 0 : std::min(i - 1, last - 1);
  double f = (x - bp[i]) / (bp[i + 1] - bp[i]);
  if (f > 0.0 && f < 1.0) {
    switch (ax.interp) {
      case DmlInterp::kLinear:
        break;
      case DmlInterp::kFloor:
        f = 0.0;
        break;
      case DmlInterp::kCeiling:
        f = 1.0;
        break;
      case DmlInterp::kDiscrete:
        f = f < 0.5 ? 0.0 : 1.0;
        break;
    }
  }
  return {i, f};
}

double grid_lookup(const DmlTable& t, const double* keys) {
  const std::size_t n = t.axes.size();
  Cell cells[kDmlMaxDims];
  std::size_t stride[kDmlMaxDims];
  std::size_t s = 1;
  for (std::size_t d = n; d-- > 0;) {
    cells[d] = locate(t.axes[d], keys[d]);
    stride[d] = s;
    s *= t.axes[d].bp.size();
  }
  // Sum over the 2^n corners of the cell; corners with zero weight are skipped.
  double total = 0.0;
  const std::size_t corners = std::size_t{1} << n;
  for (std::size_t c = 0; c < corners; ++c) {
    double w = 1.0;
    std::size_t idx = 0;
    for (std::size_t d = 0; d < n && w != 0.0; ++d) {
      const bool up = (c >> d) & 1u;
      const bool single = t.axes[d].bp.size() == 1;
      if (single && up) w = 0.0;
      w *= single ? 1.0 : (up ? cells[d].f : 1.0 - cells[d].f);
      idx += (cells[d].i + (up ? 1 : 0)) * stride[d];
    }
    if (w != 0.0) total += w * t.values[idx];
  }
  return total;
}

double shepard(const DmlTable& t, const double* keys) {
  const std::size_t n = t.axes.size(), m = t.values.size();
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    double d2 = 0.0;
    for (std::size_t d = 0; d < n; ++d) {
      const double x = std::clamp(keys[d], t.axes[d].min, t.axes[d].max);
      const double xc = std::clamp(x, t.lo[d], t.lo[d] + t.span[d]);
      const double u = t.span[d] > 0.0 ? (xc - t.points[k * n + d]) / t.span[d] : 0.0;
      d2 += u * u;
    }
    if (d2 == 0.0) return t.values[k];
    const double w = 1.0 / d2;
    num += w * t.values[k];
    den += w;
  }
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace

double DmlTable::lookup(const double* keys) const {
  return gridded ? grid_lookup(*this, keys) : shepard(*this, keys);
}

}  // namespace sortie
