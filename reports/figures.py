"""The report's figures. Each function draws one PNG and returns its path (or None if no data)."""
import math
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import stats  # noqa: E402

OK_COLOUR = "#1f77b4"
FAIL_COLOUR = "#d62728"
DPI = 100


def slug(name):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_") or "unnamed"


def save(fig, outdir, name):
    path = os.path.join(outdir, name + ".png")
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def label(name, unit):
    return f"{name} [{unit}]" if unit else name


def status_bars(status, names, outdir):
    codes = sorted(names)
    counts = [int((status == c).sum()) for c in codes]
    fig, ax = plt.subplots(figsize=(6.5, 2.8))
    colours = ["#999999", OK_COLOUR] + [FAIL_COLOUR] * (len(codes) - 2)
    ax.barh([names[c] for c in codes], counts, color=colours)
    for y, c in enumerate(counts):
        ax.text(c, y, f" {c}", va="center")
    ax.set_xlabel("runs")
    ax.set_title(f"Run status ({status.size} runs)")
    ax.invert_yaxis()
    return save(fig, outdir, "status")


def envelope(grid, stack, drawn, failed, name, unit, outdir, index):
    """5/50/95% band over runs with a few runs drawn on top (failed ones in red)."""
    env = stats.envelope(stack)
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.fill_between(grid, env[0], env[2], color=OK_COLOUR, alpha=0.25, label="5-95%")
    ax.plot(grid, env[1], color=OK_COLOUR, lw=2, label="median")
    for k, (run, row) in enumerate(drawn):
        colour = FAIL_COLOUR if run in failed else "#444444"
        ax.plot(grid, stack[row], color=colour, lw=0.8, alpha=0.8,
                label=("drawn runs" if k == 0 else None))
    ax.set_xlabel("time [s]")
    ax.set_ylabel(label(name, unit))
    ax.set_title(f"{name}: envelope of {stack.shape[0]} runs")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return save(fig, outdir, f"envelope_{index:02d}_{slug(name)}")


def metric(values, ok_mask, name, unit, outdir, index):
    """Histogram (ok vs failed runs) beside the empirical CDF with its DKW 95% band."""
    finite = np.isfinite(values)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.4))
    good, bad = values[finite & ok_mask], values[finite & ~ok_mask]
    if good.size + bad.size == 0:
        for ax in (ax1, ax2):
            ax.text(0.5, 0.5, "no finite values", ha="center", va="center", transform=ax.transAxes)
    else:
        allv = values[finite]
        bins = np.histogram_bin_edges(allv, bins=min(40, max(5, int(math.sqrt(allv.size)) + 1)))
        # Failed runs without a value (a run that never flew) are counted, not drawn.
        missing = int((~finite & ~ok_mask).sum())
        failed = f"failed ({bad.size})" if not missing else f"failed ({bad.size}; {missing} without a value)"
        ax1.hist([good, bad], bins=bins, stacked=True, color=[OK_COLOUR, FAIL_COLOUR],
                 label=[f"ok ({good.size})", failed])
        ax1.legend(fontsize=8)
        xs = np.sort(allv)
        ps = np.arange(1, xs.size + 1) / xs.size
        eps = stats.dkw_epsilon(xs.size)
        ax2.step(xs, ps, where="post", color=OK_COLOUR, label="empirical CDF")
        ax2.fill_between(xs, np.clip(ps - eps, 0, 1), np.clip(ps + eps, 0, 1), step="post",
                         color=OK_COLOUR, alpha=0.2, label="DKW 95% band")
        ax2.set_ylim(0, 1)
        ax2.legend(fontsize=8, loc="lower right")
    ax1.set_xlabel(label(name, unit))
    ax1.set_ylabel("runs")
    ax2.set_xlabel(label(name, unit))
    ax2.set_ylabel("P(metric <= x)")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    fig.suptitle(name)
    return save(fig, outdir, f"metric_{index:02d}_{slug(name)}")


def sensitivity(rho, params, metrics, outdir):
    """Heat map of Spearman rank correlations, dispersions (rows) vs metrics (columns)."""
    fig, ax = plt.subplots(figsize=(1.6 + 1.1 * len(metrics), 1.2 + 0.38 * len(params)))
    im = ax.imshow(np.nan_to_num(rho), cmap="RdBu_r", vmin=-1, vmax=1, aspect="auto")
    ax.set_xticks(range(len(metrics)))
    ax.set_xticklabels(metrics, rotation=35, ha="right", fontsize=8)
    ax.set_yticks(range(len(params)))
    ax.set_yticklabels(params, fontsize=8)
    for i in range(len(params)):
        for j in range(len(metrics)):
            if np.isfinite(rho[i, j]):
                ax.text(j, i, f"{rho[i, j]:+.2f}", ha="center", va="center", fontsize=7)
    fig.colorbar(im, ax=ax, label="Spearman rho")
    ax.set_title("Which dispersions drive which metric")
    return save(fig, outdir, "sensitivity")


def scatter(pairs, outdir):
    """One panel per (param values, metric values, labels, rho, ok mask) pair."""
    n = len(pairs)
    cols = min(3, n)
    rows = int(math.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax, (x, y, xl, yl, rho, ok) in zip(axes.ravel(), pairs):
        ax.scatter(x[ok], y[ok], s=10, color=OK_COLOUR, label="ok")
        if (~ok).any():
            ax.scatter(x[~ok], y[~ok], s=14, color=FAIL_COLOUR, marker="x", label="failed")
            ax.legend(fontsize=7)
        ax.set_xlabel(xl, fontsize=8)
        ax.set_ylabel(yl, fontsize=8)
        ax.set_title(f"rho = {rho:+.2f}", fontsize=9)
        ax.grid(alpha=0.3)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    fig.suptitle("Strongest dispersion-metric pairs")
    fig.tight_layout()
    return save(fig, outdir, "scatter")


def footprint(east, north, ok, unit, outdir):
    """Landing/impact points with the 95% normal ellipse of the finite ones."""
    fig, ax = plt.subplots(figsize=(6, 5.5))
    ax.scatter(east[ok], north[ok], s=12, color=OK_COLOUR, label=f"ok ({int(ok.sum())})")
    if (~ok).any():
        ax.scatter(east[~ok], north[~ok], s=16, marker="x", color=FAIL_COLOUR,
                   label=f"failed ({int((~ok).sum())})")
    info = None
    if east.size >= 3:
        ex, ey, axes, angle = stats.ellipse(east, north)
        ax.plot(ex, ey, color="k", lw=1.2, label="95% ellipse")
        ax.plot(east.mean(), north.mean(), "k+", ms=12)
        info = {"semi_major": axes[0], "semi_minor": axes[1], "angle_deg": angle,
                "centre": (float(east.mean()), float(north.mean()))}
    ax.set_xlabel(f"east [{unit}]")
    ax.set_ylabel(f"north [{unit}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Footprint (relative to the mean point)")
    return save(fig, outdir, "footprint"), info


def eigenvalues(cases, outdir):
    """s-plane map of each case's eigenvalues with constant-damping rays, and a zoom on the
    slow modes (phugoid, spiral) that the fast ones squeeze against the origin."""
    fig, (ax, az) = plt.subplots(1, 2, figsize=(12, 5.5))
    allr = np.concatenate([np.real(e) for _, e in cases]) if cases else np.zeros(1)
    alli = np.concatenate([np.imag(e) for _, e in cases]) if cases else np.zeros(1)
    reach = max(1e-3, float(np.max(np.abs(np.concatenate([allr, alli])))) * 1.1)
    slow = np.abs(allr + 1j * alli)
    slow = slow[(slow > 1e-6) & (slow < 0.1 * reach)]
    zoom = float(slow.max()) * 1.3 if slow.size else 0.1 * reach
    for a, r in ((ax, reach), (az, zoom)):
        s_plane(a, cases, r)
    ax.set_title("Eigenvalues")
    az.set_title("Slow modes (zoom)")
    az.set_xlim(-zoom, 0.3 * zoom)
    az.set_ylim(-zoom, zoom)
    if len(cases) <= 12:
        ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return save(fig, outdir, "eigenvalues")


def s_plane(ax, cases, reach):
    for zeta in (0.1, 0.2, 0.4, 0.6, 0.8):
        th = math.acos(zeta)
        for s in (1, -1):
            ax.plot([0, -reach * math.cos(th)], [0, s * reach * math.sin(th)], color="#bbbbbb",
                    lw=0.7, ls="--")
        ax.text(-reach * math.cos(th), reach * math.sin(th), f"zeta={zeta}", fontsize=7, color="#777")
    markers = "ox^sdv<>p*h"
    for k, (name, e) in enumerate(cases):
        ax.scatter(np.real(e), np.imag(e), marker=markers[k % len(markers)], s=22, label=name)
    ax.axvline(0, color="k", lw=0.8)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("real [1/s]")
    ax.set_ylabel("imaginary [rad/s]")
    ax.grid(alpha=0.3)
