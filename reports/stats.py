"""Statistics behind the report: Wilson interval, rank correlation, envelopes, ellipses, modes."""
import math

import numpy as np

Z95 = 1.959963984540054  # two-sided 95% normal quantile
CHI2_2_95 = 5.991464547107979  # chi-square quantile, 2 dof, 0.95 (= -2 ln 0.05)


def wilson(k, n, z=Z95):
    """Wilson score interval (Wilson 1927) for k failures in n trials: (p_hat, low, high)."""
    if n <= 0:
        return float("nan"), 0.0, 1.0
    p = k / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return p, max(0.0, centre - half), min(1.0, centre + half)


def ranks(x):
    """Ranks 1..n with ties given their average rank."""
    order = np.argsort(x, kind="mergesort")
    r = np.empty(len(x), dtype=float)
    sx = x[order]
    i = 0
    while i < len(x):
        j = i
        while j + 1 < len(x) and sx[j + 1] == sx[i]:
            j += 1
        r[order[i : j + 1]] = 0.5 * (i + j) + 1.0
        i = j + 1
    return r


def spearman(x, y):
    """Spearman rank correlation over the pairs where both are finite: (rho, n)."""
    ok = np.isfinite(x) & np.isfinite(y)
    n = int(ok.sum())
    if n < 3:
        return float("nan"), n
    rx, ry = ranks(x[ok]), ranks(y[ok])
    sx, sy = rx.std(), ry.std()
    if sx == 0 or sy == 0:
        return float("nan"), n
    return float(((rx - rx.mean()) * (ry - ry.mean())).mean() / (sx * sy)), n


def significant_rho(n):
    """|rho| above which a rank correlation differs from 0 at about 5% (large-n normal approx.)."""
    return Z95 / math.sqrt(n - 1) if n > 1 else float("inf")


def dkw_epsilon(n, alpha=0.05):
    """Half-width of the Dvoretzky-Kiefer-Wolfowitz band around an empirical CDF."""
    return math.sqrt(math.log(2 / alpha) / (2 * n)) if n > 0 else 1.0


def summary(x):
    """n, mean, std, min, 5%, 50%, 95%, max of the finite values."""
    x = x[np.isfinite(x)]
    if x.size == 0:
        return {"n": 0}
    p5, p50, p95 = np.percentile(x, [5, 50, 95])
    return {"n": int(x.size), "mean": float(x.mean()), "std": float(x.std(ddof=1)) if x.size > 1 else 0.0,
            "min": float(x.min()), "p5": float(p5), "p50": float(p50), "p95": float(p95),
            "max": float(x.max())}


def common_grid(series, points=400):
    """A time grid spanning every run, and each run's channels interpolated on it (NaN outside)."""
    t0 = min(a[0, 0] for a in series.values())
    t1 = max(a[-1, 0] for a in series.values())
    grid = np.linspace(t0, t1, points) if t1 > t0 else np.array([t0])
    return grid


def on_grid(run, column, grid):
    t, y = run[:, 0], run[:, column]
    if t.size == 1:
        return np.where(np.isclose(grid, t[0]), y[0], np.nan)
    return np.interp(grid, t, y, left=np.nan, right=np.nan)


def envelope(stack):
    """5/50/95 percentiles along runs of a [runs x points] stack, NaN where no run is present."""
    out = np.full((3, stack.shape[1]), np.nan)
    have = np.isfinite(stack).any(axis=0)
    if have.any():
        out[:, have] = np.nanpercentile(stack[:, have], [5, 50, 95], axis=0)
    return out


def ellipse(x, y, chi2=CHI2_2_95, points=200):
    """Boundary of the 95% normal ellipse of points (x, y): (ex, ey, semi-axes, angle deg)."""
    c = np.cov(np.vstack([x, y]))
    w, v = np.linalg.eigh(c)
    w = np.clip(w, 0.0, None)
    a = np.sqrt(chi2 * w)
    th = np.linspace(0, 2 * np.pi, points)
    circle = np.vstack([a[0] * np.cos(th), a[1] * np.sin(th)])
    pts = v @ circle
    angle = math.degrees(math.atan2(v[1, 1], v[0, 1]))
    return pts[0] + x.mean(), pts[1] + y.mean(), (a[1], a[0]), angle


def mode(lam):
    """Natural frequency [rad/s], damping ratio, period [s] and time to half/double [s]."""
    wn = abs(lam)
    zeta = -lam.real / wn if wn > 0 else float("nan")
    period = 2 * math.pi / abs(lam.imag) if abs(lam.imag) > 1e-12 else float("inf")
    t_half = math.log(2) / abs(lam.real) if abs(lam.real) > 1e-12 else float("inf")
    return wn, zeta, period, t_half
