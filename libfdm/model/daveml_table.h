#pragma once
// Lookup tables of DAVE-ML (AIAA S-119) functions: gridded tables of any dimension and ungridded
// (scattered) tables, with the per-axis interpolate= and extrapolate= attributes of
// <independentVarRef>. A table holds only numbers; the expression that owns it (function.h, op
// kDavemlTable) supplies the keys.
//
// Gridded: per axis, `linear` (the default) interpolates between the two neighbouring
// breakpoints (multilinear over all axes); `floor` takes the breakpoint at or below the key,
// `ceiling` the one at or above, `discrete` the nearest (ties go up). Out of the breakpoint range
// the key is held at the end breakpoint unless extrapolation is allowed on that side
// (extrapolate="min", "max" or "both"), where the end interval is continued linearly. min= and
// max= limit the key before any of this.
//
// Ungridded: scattered points (x_1..x_n, y). One axis: the points are sorted and treated as a
// 1-D gridded table (same rules). Several axes: Shepard inverse-distance weighting with power 2
// on axes scaled by the span of the points, exact at every data point; the keys are first held
// within the span of the points on each axis (no extrapolation).
#include <cstddef>
#include <vector>

namespace sortie {

enum class DmlInterp { kLinear, kFloor, kCeiling, kDiscrete };

struct DmlAxis {
  std::vector<double> bp;  // strictly increasing (gridded); empty for ungridded
  DmlInterp interp = DmlInterp::kLinear;
  bool extrap_lo = false, extrap_hi = false;
  double min = -1e300, max = 1e300;  // limits from min= / max=
};

inline constexpr std::size_t kDmlMaxDims = 16;

struct DmlTable {
  bool gridded = true;
  std::vector<DmlAxis> axes;
  // Gridded: row-major values, the last axis varying fastest (DAVE-ML's order).
  // Ungridded: points.size() == values.size() * axes.size().
  std::vector<double> values;
  std::vector<double> points;
  std::vector<double> lo, span;  // ungridded: per-axis minimum and span of the points

  // keys: one per axis (axes.size() <= kDmlMaxDims). Allocates nothing.
  double lookup(const double* keys) const;
};

}  // namespace sortie
