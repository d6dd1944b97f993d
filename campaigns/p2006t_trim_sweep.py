#!/usr/bin/python3
"""Tecnam P2006T trim-and-linearize sweep over speed and CG (issue 6, study 2b).

For each (true airspeed, CG) point of the grid below, `sortie linearize` trims the P2006T in
level flight (gear up, flaps up, MTOW) and linearizes it; this script stores the trims, the A
matrices and the modes in an archive of the campaign layout (reports/README.md), so that
`sortie report ARCHIVE` tabulates the trims and draws the eigenvalue map.

    /usr/bin/python3 campaigns/p2006t_trim_sweep.py [--sortie build/cli/sortie] [--output F.h5]
        [--speeds 70:140:10] [--cgs 16.5,20,24,27.5,31] [--altitude 5000]

CG: the certified range is 16.5-31% MAC (MAC leading edge at x = 2.81 m, MAC 1.36 m, see
aircraft/p2006t/p2006t.xml). At MTOW the sweep moves the 96 kg REAR_PASSENGERS point mass
(inertia/pointmass-location-X-inches[2]) to put the CG at each station.
"""
import argparse
import datetime
import hashlib
import json
import os
import socket
import subprocess
import sys

import h5py
import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
M_TO_IN = 39.37007874
# MTOW loading of p2006t.xml without the rear passengers: (mass kg, x m)
FIXED = [(760.0, 3.25), (180.0, 2.15), (144.0, 3.2)]
PAX_KG = 96.0
LEMAC_M, MAC_M = 2.81, 1.36
KTS_TO_FPS = 1.6878098571
INPUT_FILES = ["aircraft/p2006t/p2006t.xml", "aircraft/p2006t/Systems/p2006t_fcs.xml",
               "aircraft/p2006t/Rotax_912S3.xml", "aircraft/p2006t/MTV-21-A-C-F.xml",
               "aircraft/p2006t/cruise_init.xml", "aircraft/p2006t/trim-symmetric.xml",
               "campaigns/p2006t_trim_sweep.py"]


def pax_x_in(cg_mac_pct):
    """Rear-passenger station [in] that puts the MTOW CG at cg_mac_pct % MAC."""
    total = sum(m for m, _ in FIXED) + PAX_KG
    x_cg = LEMAC_M + MAC_M * cg_mac_pct / 100.0
    return (total * x_cg - sum(m * x for m, x in FIXED)) / PAX_KG * M_TO_IN


def grid(text):
    a, b, step = (float(x) for x in text.split(":"))
    return list(np.arange(a, b + 1e-9 * step, step))


def linearize(sortie, vt_kts, cg, altitude, root=REPO):
    cmd = [sortie, "linearize", f"--root={root}", "--aircraft=p2006t", "--initfile=cruise_init",
           f"--vt={vt_kts * KTS_TO_FPS:.6f}", f"--altitude={altitude}",
           "--property=gear/gear-cmd-norm=0", "--property=gear/gear-pos-norm=0",
           f"--property=inertia/pointmass-location-X-inches[2]={pax_x_in(cg):.4f}",
           # Propellers at 5800 rpm, both engines on one lever (aircraft/p2006t/trim-symmetric.xml),
           # the trim started from 0.8 throttle (it starts from the current controls).
           "--property=fcs/advance-cmd-norm=1", "--property=fcs/advance-cmd-norm[1]=1",
           "--property=fcs/mixture-cmd-norm=1", "--property=fcs/mixture-cmd-norm[1]=1",
           "--property=fcs/throttle-cmd-norm=0.8", "--property=fcs/throttle-cmd-norm[1]=0.8",
           "--spec=aircraft/p2006t/trim-symmetric.xml", "--property=fcs/throttle-link-norm=1",
           "--json"]
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO)
    if p.returncode != 0:
        msg = (p.stderr.strip() or p.stdout.strip() or f"exit {p.returncode}").splitlines()
        return None, (msg[-1] if msg else f"exit {p.returncode}"), cmd
    try:
        return json.loads(p.stdout.strip().splitlines()[-1]), "", cmd
    except (ValueError, IndexError) as e:
        return None, f"unreadable linearize output: {e}", cmd


def mode_of(result, *names):
    for m in result.get("modes", []):
        if any(n in m.get("name", "").lower() for n in names):
            return m
    return None


def metrics_of(result):
    """Trim and mode figures for the metrics table (NaN when absent)."""
    out = {}
    states, x0 = result.get("states", []), result.get("x0", [])
    inputs, u0 = result.get("inputs", []), result.get("u0", [])
    pick = lambda names, vals, key: next((v for n, v in zip(names, vals) if key in n.lower()), np.nan)
    out["alpha"] = np.degrees(pick(states, x0, "alpha"))
    out["elevator cmd"] = pick(inputs, u0, "elevator")
    out["throttle"] = pick(inputs, u0, "throttle")
    for key, names in (("short period", ("short",)), ("phugoid", ("phugoid",)), ("dutch roll", ("dutch",))):
        m = mode_of(result, *names)
        out[key + " wn"] = m["natural_frequency"] if m else np.nan
        out[key + " zeta"] = m["damping"] if m else np.nan
    m = mode_of(result, "spiral")
    # time to half amplitude; negative: time to double (an unstable spiral)
    out["spiral time to half"] = (m.get("time_to_half", -m.get("time_to_double", np.nan)) if m else np.nan)
    return out


METRIC_UNITS = {"alpha": "deg", "elevator cmd": "", "throttle": "", "short period wn": "rad/s",
                "short period zeta": "", "phugoid wn": "rad/s", "phugoid zeta": "",
                "dutch roll wn": "rad/s", "dutch roll zeta": "", "spiral time to half": "s"}


def version(sortie):
    try:
        return subprocess.run([sortie, "--version"], capture_output=True, text=True).stdout.strip()
    except OSError as e:
        return f"unavailable: {e}"


def write_header(f, args, points):
    s = h5py.string_dtype()
    prov = f.create_group("provenance")
    v = version(args.sortie)
    commit = subprocess.run(["git", "-C", REPO, "rev-parse", "HEAD"], capture_output=True, text=True).stdout
    dirty = subprocess.run(["git", "-C", REPO, "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout
    for k, val in dict(sortie_version=v, git_commit=commit.strip(), git_dirty=str(int(bool(dirty.strip()))),
                       host=socket.gethostname(), command_line=" ".join([sys.argv[0]] + sys.argv[1:]),
                       start_time=datetime.datetime.now(datetime.timezone.utc).isoformat()).items():
        prov.attrs[k] = val
    for i, rel in enumerate(INPUT_FILES):
        with open(os.path.join(REPO, rel), "rb") as fh:
            data = fh.read()
        d = f.create_dataset(f"inputs/{i:02d}_{os.path.basename(rel)}", data=data.decode("utf-8", "replace"), dtype=s)
        d.attrs.update(dict(path=rel, role="model" if rel.startswith("aircraft") else "study",
                            sha256=hashlib.sha256(data).hexdigest()))
    with open(os.path.abspath(__file__)) as fh:
        f.create_dataset("campaign/definition", data=fh.read(), dtype=s)
    f["campaign"].attrs.update(dict(name="p2006t-trim-sweep", seed=0, runs=len(points), sampler="grid"))
    f.create_dataset("samples/values", data=np.array(points, dtype=float).reshape(-1, 2))
    f.create_dataset("samples/names", data=["true airspeed", "CG"], dtype=s)
    f.create_dataset("samples/units", data=["kt", "% MAC"], dtype=s)
    f.create_dataset("samples/origins", data=["grid", "grid"], dtype=s)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sortie", default=os.path.join(REPO, "build", "cli", "sortie"))
    p.add_argument("--output", default=os.path.join(REPO, "out", "p2006t-trim-sweep.h5"))
    p.add_argument("--speeds", default="70:140:10", help="KTAS start:stop:step (150 kt is past full power at 5000 ft)")
    p.add_argument("--cgs", default="16.5,20,24,27.5,31", help="CG stations, % MAC")
    p.add_argument("--altitude", type=float, default=5000.0, help="ft")
    p.add_argument("--root", default=REPO, help="JSBSim root holding aircraft/p2006t (default: this checkout)")
    args = p.parse_args(argv)
    points = [(v, float(c)) for v in grid(args.speeds) for c in args.cgs.split(",")]
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    s = h5py.string_dtype()
    status, messages, rows, trims = [], [], [], []
    with h5py.File(args.output, "w") as f:
        write_header(f, args, points)
        for k, (vt, cg) in enumerate(points):
            result, msg, _ = linearize(args.sortie, vt, cg, args.altitude, args.root)
            status.append(1 if result else 4)
            messages.append(msg)
            mets = metrics_of(result) if result else {}
            rows.append([mets.get(n, np.nan) for n in METRIC_UNITS])
            trims.append([vt, cg] + rows[-1][:3])
            if result and result.get("A"):
                g = f.create_group(f"linear/case_{k:03d}_{vt:.0f}kt_{cg:g}pct")
                g.create_dataset("A", data=np.array(result["A"], dtype=float))
                g.create_dataset("states", data=result.get("states", []), dtype=s)
                ev = [[m["real"], m["imag"]] for m in result.get("modes", [])]
                ev += [[re, -im] for re, im in ev if im > 0]  # the modes list one root per pair
                if ev:
                    g.create_dataset("eigenvalues", data=np.array(ev, dtype=float))
            print(f"p2006t sweep: {vt:5.0f} kt, CG {cg:4.1f}% MAC: " + ("ok" if result else "failed: " + msg))
        f.create_dataset("runs/status", data=np.array(status, dtype=np.int32))
        f.create_dataset("runs/message", data=messages, dtype=s)
        f.create_dataset("runs/seed", data=np.zeros(len(points), dtype=np.uint64))
        f.create_dataset("metrics/values", data=np.array(rows, dtype=float))
        f.create_dataset("metrics/names", data=list(METRIC_UNITS), dtype=s)
        f.create_dataset("metrics/units", data=list(METRIC_UNITS.values()), dtype=s)
        f.create_dataset("trim/values", data=np.array(trims, dtype=float))
        f.create_dataset("trim/names", data=["true airspeed", "CG", "alpha", "elevator cmd", "throttle"], dtype=s)
        f.create_dataset("trim/units", data=["kt", "% MAC", "deg", "", ""], dtype=s)
        f.create_dataset("trim/case", data=[f"{v:.0f} kt, {c:g}% MAC" for v, c in points], dtype=s)
        f["provenance"].attrs["end_time"] = datetime.datetime.now(datetime.timezone.utc).isoformat()
    ok = sum(1 for x in status if x == 1)
    print(f"p2006t sweep: {ok} of {len(points)} points trimmed and linearized; archive {args.output}")
    return 0 if ok == len(points) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
