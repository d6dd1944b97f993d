#!/usr/bin/python3
"""Tecnam P2006T: can one model meet all seven certification figures within 5%? (issue 6)

Figures (source material): max speed 154 kt at sea level; 145 kt at 75% power and 7000 ft;
135 kt at 65% and 9000 ft; stall 47 kt flaps down; best climb 1210 ft/min at sea level, 350
ft/min one engine out; service ceiling 12,800 ft (100 ft/min). All at MTOW, ISA.

    /usr/bin/python3 campaigns/p2006t_feasibility.py [--sortie build/cli/sortie]
    /usr/bin/python3 campaigns/p2006t_feasibility.py --figures [ROOT]   (the seven figures only)

1. Measures the model with `sortie trim` (aircraft/p2006t, published engine, the propeller with
   the model's installation factor; its own knobs are read from its files): one engine's
   full-throttle thrust (divided by the model's <ct_factor>: the isolated propeller's, the thrust
   being linear in it) and power on an (altitude, airspeed) grid at 5500 rpm (maximum
   continuous) and 5800 rpm (take-off), the drag the trimmed model adds to its parabolic polar
   (elevator trim drag and lift), and the drag of flying one engine out (rudder, aileron, the
   feathered propeller; the trims fly it banked without sideslip), as a function of the speed.
2. Sweeps, in closed form on those measurements, the estimated quantities over ranges stated
   below and counts the figures met within 5% by each combination:
     CD0 0.018-0.036 and k 0.036-0.072 (e 1.0-0.5 at A = 8.8): the drag polar;
     f 0.85-1.0: installed thrust / isolated-propeller thrust (nacelle blockage, slipstream);
     s 0.5-1.5: the one-engine-out drag over the first estimate's (rudder term 0.03 per rad;
       the measured increment taken as proportional to the model's rudder term);
     eta_m 0.79 (the model's JSBSim friction) down to 0.55: mechanical efficiency at full
       throttle, 5800 rpm, sea level, set by extra static friction (the published 95.3 hp kept by
       recalibrating the fuel consumption, as FGPiston does from maxhp). This is the one engine
       parameter that steepens the full-throttle power lapse: manifold pressure and air flow
       follow the ambient density whatever the volumetric efficiency, intake impedance or
       ram-air factor (the script prints their lapses), and the carburettors hold the mixture;
     climb power 5500 or 5800 rpm.
   Stall (47 kt) depends on CLmax and the flaps only and is met by the model; it is not swept.
3. Picks, with the model's engine and 5500 rpm climbs (as the tests), over f 0.92-0.97 (the
   typical installation loss, 3-8%), s 0.5-1.5 and the polar, the combination whose worst figure
   of the six (stall aside) is furthest inside its 5% band; then, on the model's own trims at
   that CD0, the k that gives the two climbs equal margins (the closed form reads the climbs
   about 5 ft/min low).
Prints the measured model, the closed form's check against the model's own trims (within 1%
of the climbs), which combinations meet how many figures, and the pick.

Result. With the isolated propeller (f = 1) the two climbs cannot both be met: one engine's
thrust power over the weight is 948 ft/min at 5516 rpm, 938 allowed. Most figures at once: 6 of
7; the ceiling is never among them with the cruise figures; with both climbs it needs eta_m
0.55 (friction 45% of the indicated power), which leaves less than 75% power at 7000 ft. The
pick (model of 2026-12-24): f 0.92, s 0.5, CD0 0.0235, k 0.0438, the model's values since
(aircraft/p2006t/MTV-21-A-C-F.xml, p2006t.xml, Systems/p2006t_fcs.xml); its margin is set by the
climbs, 1.2% each (the closed form's margin falls by about 0.3% per 0.005 of f: less loss,
less margin; none left at f 0.94). On the model's trims (--figures): max speed 152.0 kt, cruise
143.2 kt at 75% and 7000 ft, 136.9 kt at 65% and 9000 ft, stall 49.0 kt, best climb 1256 ft/min,
one engine out 361 ft/min (the right engine stopped by its initial condition, cruise_oei_init;
337 when it was left idling with its propeller feathered), ceiling about 19,200 ft (473 ft/min at 12,800 ft). The same
arguments, on the model, are the last two tests of
tests/acceptance/test_bundled_p2006t_performance.cpp (ClimbFiguresNeedAnInstallationLoss,
CeilingNeedsAPowerLapseNoPistonEngineHas).
"""
import argparse
import itertools
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KT = 1.6878098571  # ft/s
W = 1180.0 * 2.2046226  # MTOW [lbf]
S = 14.76 * 10.7639104  # wing area [ft^2]
RHO0 = 0.0023768924  # [slug/ft^3]
SEA_LEVEL = 100.0  # ft, as the tests (the tail skid and wing tips touch the field at 0 ft)
MAXHP = 95.3  # published


def model_knobs(root=REPO):
    """The model's estimated quantities, read from its files: CD0 and k
    (Systems/p2006t_fcs.xml), the propeller's <ct_factor> (MTV-21-A-C-F.xml; 1 if absent) and
    the one-engine-out drag terms of p2006t.xml (sideslip CD_beta2 beta^2, rudder CD_dr |dr|)
    over the first estimate's (0.2, 0.03)."""
    d = os.path.join(root, "aircraft/p2006t")
    fcs = open(os.path.join(d, "Systems/p2006t_fcs.xml")).read()
    cd0 = float(re.search(r'<property value="([0-9.]+)"> aero/p2006t/CD0 <', fcs).group(1))
    k = float(re.search(r'<property value="([0-9.]+)"> aero/p2006t/k <', fcs).group(1))
    prop = re.sub(r"<!--.*?-->", "", open(os.path.join(d, "MTV-21-A-C-F.xml")).read(), flags=re.S)
    m = re.search(r"<ct_factor>\s*([0-9.]+)\s*</ct_factor>", prop)
    ct = float(m.group(1)) if m else 1.0
    aero = re.sub(r"<!--.*?-->", "", open(os.path.join(d, "p2006t.xml")).read(), flags=re.S)
    b2 = float(re.search(r"<value>\s*([0-9.]+)\s*</value>\s*<property> aero/beta-rad </property>\s*"
                         r"<property> aero/beta-rad </property>", aero).group(1))
    dr = float(re.search(r"<value>\s*([0-9.]+)\s*</value>\s*<abs>\s*<property> fcs/rudder-pos-rad",
                         aero).group(1))
    return cd0, k, ct, b2 / 0.2, dr / 0.03


CD0_MODEL, K_MODEL, CT_FACTOR_MODEL, OEI_SCALE_B2, OEI_SCALE_DR = model_knobs()
# The one-engine-out drag scale s of the model: its rudder term's. (The trims fly one engine out
# without sideslip, banked, so the sideslip term adds nothing there.)
S_MODEL = OEI_SCALE_DR
ALTS = [SEA_LEVEL, 2000, 4000, 6000, 7000, 8000, 9000, 10000, 11000, 12000, 13000, 14000, 15000,
        16000, 18000]
SPEEDS = [60, 70, 80, 90, 100, 115, 130, 145, 160, 175]
# fcs/advance-cmd-norm: propeller governed at 1800 + 588 x command rpm, x 2.43 for the engine;
# 0.8 is 2270 propeller rpm, 5516 engine rpm (maximum continuous 5500), 1 is 5800 (take-off).
RPM = {5500: 0.8, 5800: 1.0}


def sigma(h):
    theta = 1.0 - 6.8756e-6 * h
    return theta ** 4.2559


def fmep_hp(rpm):
    """JSBSim FGPiston's friction (FMEP 18400 Pa/(m/s) x piston speed + 46500 Pa) + 1.5 hp."""
    v = rpm * 2.4 / 360.0 * 0.3048
    return 1.5 + (18400.0 * v + 46500.0) * 82.6 * 1.6387064e-5 * rpm / (4.0 * 22371.0)


class Sortie:
    def __init__(self, exe, root=REPO):
        self.exe, self.root = exe, root

    def trim(self, vt_kt, alt, adv=1.0, oei=False, gamma=None, props=()):
        c = [self.exe, "trim", "--root=" + self.root, "--aircraft=p2006t", "--initfile=cruise_init",
             "--mode=full", "--json", f"--vt={vt_kt * KT}", f"--altitude={alt}",
             "--target=propulsion/engine/power-hp=0:1e9",
             "--target=propulsion/engine/thrust-lbs=0:1e9",
             f"--property=fcs/advance-cmd-norm={adv}", f"--property=fcs/advance-cmd-norm[1]={adv}",
             "--property=fcs/mixture-cmd-norm=1", "--property=fcs/mixture-cmd-norm[1]=1",
             "--property=gear/gear-cmd-norm=0", "--property=gear/gear-pos-norm=0"]
        if gamma is None:  # full power, flight path free
            c += [f"--spec={REPO}/aircraft/p2006t/trim-full-power.xml",
                  "--target=flight-path/gamma-rad=0:1e9", "--property=fcs/throttle-cmd-norm=1",
                  f"--property=fcs/throttle-cmd-norm[1]={0 if oei else 1}"]
        else:  # both engines on one lever, gamma held
            c += [f"--spec={REPO}/aircraft/p2006t/trim-symmetric.xml", "--property=fcs/throttle-link-norm=1",
                  f"--target=flight-path/gamma-rad={gamma}:1e-9",
                  "--property=fcs/throttle-cmd-norm=0.8", "--property=fcs/throttle-cmd-norm[1]=0.8"]
        if oei:
            c += ["--initfile=cruise_oei_init", "--property=fcs/feather-cmd-norm[1]=1"]
        c += ["--property=" + p for p in props]
        r = subprocess.run(c, capture_output=True, text=True, cwd=self.root)
        j = json.loads(r.stdout)
        res = j["residuals"]
        out = dict(ok=j["converged"], hp=res["propulsion/engine/power-hp"],
                   thrust=res["propulsion/engine/thrust-lbs"])
        if gamma is None:
            out["roc"] = vt_kt * KT * math.sin(res["flight-path/gamma-rad"]) * 60.0
        return out


def measure(sx):
    """Full-throttle thrust [lbf] and power [hp] of one engine on ALTS x SPEEDS, per rpm."""
    grid = {}
    for rpm, adv in RPM.items():
        T = np.zeros((len(ALTS), len(SPEEDS)))
        P = np.zeros_like(T)
        for i, h in enumerate(ALTS):
            for j, v in enumerate(SPEEDS):
                t = sx.trim(v, h, adv)
                T[i, j], P[i, j] = t["thrust"], t["hp"]
        # Isolated propeller: the thrust is linear in <ct_factor> (the governor, rpm and power
        # are not, cp_factor 1), so the sweep's f is installed / isolated, whatever the model's.
        grid[rpm] = (T / CT_FACTOR_MODEL, P)
    return grid


def interp2(tab, h, v):
    """Bilinear in (altitude, speed); h scalar, v array."""
    h = np.clip(h, ALTS[0], ALTS[-1])
    i = min(np.searchsorted(ALTS, h, side="right") - 1, len(ALTS) - 2)
    a = (h - ALTS[i]) / (ALTS[i + 1] - ALTS[i])
    row = (1 - a) * tab[i] + a * tab[i + 1]
    return np.interp(v, SPEEDS, row)


class Closed:
    """Closed-form performance on the measured engine: thrust power n f T V, drag
    q S (CD0 + k CL^2 + dCD_trim(CL) + s dCD_oei(CL)), CL = W / (q S)."""

    def __init__(self, grid, trim_fit, oei_fit):
        self.grid, self.trim_fit, self.oei_fit = grid, trim_fit, oei_fit

    def power_ratio(self, rpm, h, v, eta_m):
        """Shaft power with the mechanical efficiency eta_m / the model's (isfc recalibrated so
        that full throttle at 5800 rpm and sea level keeps its power)."""
        T, P = self.grid[rpm]
        p = interp2(P, h, v)
        if eta_m is None:
            return np.ones_like(p)
        P0 = interp2(self.grid[5800][1], SEA_LEVEL, 80.0)
        F0 = fmep_hp(5800)
        dF = max(P0 / eta_m - P0 - F0, 0.0)
        scale = (P0 + F0 + dF) / (P0 + F0)
        return ((p + fmep_hp(rpm)) * scale - fmep_hp(rpm) - dF) / p

    def thrust_power(self, rpm, h, v, f, eta_m):  # one engine [ft lbf/s]
        T, _ = self.grid[rpm]
        return f * interp2(T, h, v) * self.power_ratio(rpm, h, v, eta_m) * v * KT

    def drag_power(self, h, v, cd0, k, s_oei=0.0):  # [ft lbf/s], cd0/k broadcastable
        q = 0.5 * RHO0 * sigma(h) * (v * KT) ** 2
        cl = W / (q * S)
        cd = cd0 + k * cl ** 2 + np.polyval(self.trim_fit, cl) + s_oei * np.polyval(self.oei_fit, cl)
        return q * S * cd * v * KT

    def roc(self, h, v, cd0, k, f, eta_m, rpm, oei=False, s_oei=1.0):
        n = 1 if oei else 2
        tp = n * self.thrust_power(rpm, h, v, f, eta_m)
        return (tp - self.drag_power(h, v, cd0, k, s_oei if oei else 0.0)) / W * 60.0

    def best_roc(self, h, cd0, k, f, eta_m, rpm, oei=False, s_oei=1.0):
        vs = np.arange(70.0, 100.01, 2.5)  # the tests' climb speeds (Vy 82 KIAS)
        return np.max([self.roc(h, v, cd0, k, f, eta_m, rpm, oei, s_oei) for v in vs], axis=0)

    def speed_at(self, h, cd0, k, shaft_hp, f, lo=100.0, hi=185.0):
        """Level speed where each engine needs shaft_hp (the propeller's efficiency at that
        point from the measured thrust/power); bisection, cd0/k arrays."""
        T, P = self.grid[5800]
        a = np.full(np.broadcast(cd0, k).shape, lo)
        b = np.full_like(a, hi)
        for _ in range(40):
            m = 0.5 * (a + b)
            eta = interp2(T, h, m) * m * KT / (interp2(P, h, m) * 550.0)
            need = self.drag_power(h, m, cd0, k) / (2 * f * eta * 550.0)
            a, b = np.where(need < shaft_hp, m, a), np.where(need < shaft_hp, b, m)
        return 0.5 * (a + b)

    def vmax(self, cd0, k, f, eta_m):
        a = np.full(np.broadcast(cd0, k).shape, 100.0)
        b = np.full_like(a, 185.0)
        for _ in range(40):
            m = 0.5 * (a + b)
            ex = 2 * self.thrust_power(5800, SEA_LEVEL, m, f, eta_m) - self.drag_power(SEA_LEVEL, m, cd0, k)
            a, b = np.where(ex > 0, m, a), np.where(ex > 0, b, m)
        return 0.5 * (a + b)


def fits(sx, grid):
    """dCD the trimmed model adds to CD0 + k CL^2 (level, both engines, at CD0/k of the model),
    and the one-engine-out increment (full-power climbs, both sides), each against CL."""
    cls, dcd = [], []
    for h in (SEA_LEVEL, 7000, 12800):
        for v in (70, 80, 100, 120, 140):
            t = sx.trim(v, h, 1.0, gamma=0.0)
            q = 0.5 * RHO0 * sigma(h) * (v * KT) ** 2
            cl = W / (q * S)
            cls.append(cl)
            dcd.append(2 * t["thrust"] / (q * S) - CD0_MODEL - K_MODEL * cl * cl)
    trim_fit = np.polyfit(cls, dcd, 2)
    cls, dcd = [], []
    for v in (65, 70, 80, 90, 100):
        a, o = sx.trim(v, SEA_LEVEL, RPM[5500]), sx.trim(v, SEA_LEVEL, RPM[5500], oei=True)
        q = 0.5 * RHO0 * (sigma(SEA_LEVEL)) * (v * KT) ** 2
        # W (roc_aeo - roc_oei) = T V (one engine) + dD V
        ddv = W * (a["roc"] - o["roc"]) / 60.0 - o["thrust"] * v * KT
        cls.append(W / (q * S))
        dcd.append(ddv / (v * KT) / (q * S))
    # Per unit of the first estimate's one-engine-out drag terms (the model has S_MODEL).
    return trim_fit, np.polyfit(cls, dcd, 2) / S_MODEL


def figures(c, cd0, k, f, s_oei, eta_m, rpm_climb):
    """Each figure's pass (within 5%) over the cd0 x k arrays."""
    def within(x, ref):
        return (x >= 0.95 * ref) & (x <= 1.05 * ref)
    vmax = c.vmax(cd0, k, f, eta_m)
    v75 = c.speed_at(7000, cd0, k, 0.75 * MAXHP, f)
    v65 = c.speed_at(9000, cd0, k, 0.65 * MAXHP, f)
    aeo = c.best_roc(SEA_LEVEL, cd0, k, f, eta_m, rpm_climb)
    oei = c.best_roc(SEA_LEVEL, cd0, k, f, eta_m, rpm_climb, oei=True, s_oei=s_oei)
    lo = c.best_roc(0.95 * 12800, cd0, k, f, eta_m, rpm_climb)
    hi = c.best_roc(1.05 * 12800, cd0, k, f, eta_m, rpm_climb)
    # Cruising at 75% (65%) power there needs the engine to make it at full throttle, 5800 rpm.
    avail75 = interp2(c.grid[5800][1], 7000, 145.0) * c.power_ratio(5800, 7000, 145.0, eta_m)
    avail65 = interp2(c.grid[5800][1], 9000, 135.0) * c.power_ratio(5800, 9000, 135.0, eta_m)
    v75 = np.where(avail75 >= 0.75 * MAXHP, v75, np.nan)
    v65 = np.where(avail65 >= 0.65 * MAXHP, v65, np.nan)
    return dict(vmax=within(vmax, 154), cruise75=within(v75, 145), cruise65=within(v65, 135),
                climb=within(aeo, 1210), oei=within(oei, 350), ceiling=(lo >= 100) & (hi < 100)), \
        dict(vmax=vmax, v75=v75, v65=v65, aeo=aeo, oei=oei, roc12160=lo, roc13440=hi)


def bisect(fn, lo, hi, n=30):
    """The root of fn, increasing or decreasing, between lo and hi."""
    flo = fn(lo)
    for _ in range(n):
        m = 0.5 * (lo + hi)
        if (fn(m) > 0) == (flo > 0):
            lo = m
        else:
            hi = m
    return 0.5 * (lo + hi)


def model_figures(sx):
    """The seven figures on the model's own trims, as the tests take them: max speed at full
    power (5800 rpm), the level speeds at 75% / 65% power (5800 rpm), the stall (flaps 35 deg,
    gear down, the slowest level trim that converges), the best climbs at 5500 rpm over
    70-100 KTAS in 5 kt steps, the best climb at 12,800 ft (so) and the altitude of 100 ft/min
    (over 70-100 KEAS)."""
    def best(h, oei=False):
        return max(sx.trim(v, h, RPM[5500], oei=oei)["roc"] for v in range(70, 101, 5))

    def level_hp(v, h):
        t = sx.trim(v, h, 1.0, gamma=0.0)
        return t["hp"] if t["ok"] else 1e9

    def stall_ok(v):
        c = [sx.exe, "trim", "--root=" + sx.root, "--aircraft=p2006t", "--initfile=cruise_init",
             "--mode=full", "--json", f"--vt={v * KT}", f"--altitude={SEA_LEVEL}",
             f"--spec={REPO}/aircraft/p2006t/trim-symmetric.xml", "--property=fcs/throttle-link-norm=1",
             "--target=flight-path/gamma-rad=0:1e-9", "--property=fcs/advance-cmd-norm=1",
             "--property=fcs/advance-cmd-norm[1]=1", "--property=fcs/mixture-cmd-norm=1",
             "--property=fcs/mixture-cmd-norm[1]=1", "--property=fcs/throttle-cmd-norm=0.8",
             "--property=fcs/throttle-cmd-norm[1]=0.8", "--property=fcs/flap-cmd-norm=1",
             "--property=fcs/flap-pos-deg=35", "--property=gear/gear-pos-norm=1"]
        r = subprocess.run(c, capture_output=True, text=True, cwd=sx.root)
        return r.returncode == 0 and '"converged": true' in r.stdout

    vmax = bisect(lambda v: sx.trim(v, SEA_LEVEL, 1.0)["roc"], 120.0, 180.0)
    v75 = bisect(lambda v: level_hp(v, 7000) - 0.75 * MAXHP, 110.0, 170.0)
    v65 = bisect(lambda v: level_hp(v, 9000) - 0.65 * MAXHP, 100.0, 160.0)
    vs = bisect(lambda v: 1.0 if stall_ok(v) else -1.0, 40.0, 55.0, 12)
    def best_eas(h):  # 70-100 KEAS (at altitude 70 KTAS is below the stall)
        return max(sx.trim(v / math.sqrt(sigma(h)), h, RPM[5500])["roc"] for v in range(70, 101, 5))

    h100 = bisect(lambda h: best_eas(h) - 100.0, 12000.0, 25000.0, 14)
    return [("max speed [kt]", 154, vmax), ("cruise 75%, 7000 ft [kt]", 145, v75),
            ("cruise 65%, 9000 ft [kt]", 135, v65), ("stall, flaps down [kt]", 47, vs),
            ("max climb [ft/min]", 1210, best(SEA_LEVEL)),
            ("one engine out [ft/min]", 350, best(SEA_LEVEL, True)),
            ("ceiling [ft] (climb at 12,800 ft)", 12800, h100, best(12800))]


def print_figures(sx):
    print(f"The seven figures on the model's trims (root {sx.root}):")
    print("  figure                               published    model   deviation")
    for row in model_figures(sx):
        name, ref, x = row[:3]
        extra = f"  ({row[3]:.0f} ft/min)" if len(row) > 3 else ""
        print(f"  {name:36s} {ref:9.0f} {x:9.1f}   {100 * (x / ref - 1):+6.1f}%{extra}")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sortie", default=os.path.join(REPO, "build/cli/sortie"))
    ap.add_argument("--figures", metavar="ROOT", nargs="?", const=REPO,
                    help="only print the seven figures of the model under ROOT (default this "
                         "checkout) from its trims, and exit")
    args = ap.parse_args(argv)
    if args.figures:
        print_figures(Sortie(args.sortie, os.path.abspath(args.figures)))
        return 0
    sx = Sortie(args.sortie)

    grid = measure(sx)
    trim_fit, oei_fit = fits(sx, grid)
    c = Closed(grid, trim_fit, oei_fit)

    print("Full-throttle power of one engine at 80 KTAS, 5516 rpm, over its sea-level value")
    print("(JSBSim FGPiston; engine file variants, each recalibrating its fuel consumption):")
    print("  engine file                          SL hp  7000 ft  9000  12160  13440")
    alts = (SEA_LEVEL, 7000, 9000, 12160, 13440)
    variants = [("published (model)", "", None),
                ("ram-air-factor 0", "<ram-air-factor> 0 </ram-air-factor>", None),
                ("volumetric-efficiency 0.70", "<volumetric-efficiency> 0.70 </volumetric-efficiency>", None),
                ("volumetric-efficiency 0.95", "<volumetric-efficiency> 0.95 </volumetric-efficiency>", None),
                ("man-press-lag 0.1 s", "<man-press-lag> 0.1 </man-press-lag>", None)]
    p0 = float(interp2(grid[5800][1], SEA_LEVEL, 80.0))
    for eta in (0.70, 0.55):  # static friction for that mechanical efficiency
        dF = p0 / eta - p0 - fmep_hp(5800) + 1.5
        variants.append((f"static-friction {dF:.1f} hp (eta_m {eta})",
                         f"<static-friction unit=\"HP\"> {dF:.2f} </static-friction>", eta))
    with tempfile.TemporaryDirectory() as tmp:
        for name, element, eta in variants:
            root = os.path.join(tmp, "v")
            shutil.rmtree(root, ignore_errors=True)
            shutil.copytree(os.path.join(REPO, "aircraft/p2006t"), os.path.join(root, "aircraft/p2006t"))
            eng = os.path.join(root, "aircraft/p2006t/Rotax_912S3.xml")
            with open(eng) as fh:
                text = fh.read()
            with open(eng, "w") as fh:
                fh.write(text.replace("</piston_engine>", element + "\n</piston_engine>"))
            sv = Sortie(args.sortie, root)
            p = [sv.trim(80, h, RPM[5500])["hp"] for h in alts]
            print(f"  {name:36s} {p[0]:5.1f}   " + "  ".join(f"{x / p[0]:.3f}" for x in p[1:]))
    print(f"  density ratio                                {sigma(7000):.3f}  {sigma(9000):.3f}  "
          f"{sigma(12160):.3f}  {sigma(13440):.3f}")
    print("  (FGPiston's fuel-consumption calibration subtracts <static-friction> from maxhp, so")
    print("  more static friction also costs sea-level power, twice over: no way to keep 95.3 hp.")
    print("  The sweep below takes the friction in closed form with the sea-level power kept.)")
    T, P = grid[5500]
    x = T[0] * np.array(SPEEDS) * KT / W * 60.0
    print("\nOne engine's thrust power / W at sea level, 5500 rpm, isolated propeller (f = 1) "
          "[ft/min]:",
          ", ".join(f"{v} kt {xx:.0f}" for v, xx in zip(SPEEDS[:5], x[:5])))
    print("  the two climbs within 5% allow at most 1.05 x 1210 - 0.95 x 350 = 938 (plus the "
          "one-engine-out drag)")

    # The closed form against the model's own trims at its own polar.
    _, m = figures(c, CD0_MODEL, K_MODEL, CT_FACTOR_MODEL, S_MODEL, None, 5500)
    direct_aeo = max(sx.trim(v, SEA_LEVEL, RPM[5500])["roc"] for v in range(70, 101, 5))
    direct_oei = max(sx.trim(v, SEA_LEVEL, RPM[5500], oei=True)["roc"] for v in range(70, 101, 5))
    direct_13 = max(sx.trim(v, 13440, RPM[5500])["roc"] for v in range(70, 101, 5))
    print(f"\nClosed form vs model trims (CD0 {CD0_MODEL}, k {K_MODEL}, f {CT_FACTOR_MODEL}, "
          f"s {S_MODEL:.2f}, 5500 rpm): best climb "
          f"{float(m['aeo']):.0f} vs {direct_aeo:.0f}, one engine out {float(m['oei']):.0f} vs "
          f"{direct_oei:.0f}, at 13,440 ft {float(m['roc13440']):.0f} vs {direct_13:.0f} ft/min; "
          f"max speed {float(m['vmax']):.1f} kt")

    cd0 = np.arange(0.018, 0.03601, 0.0005)[:, None]
    k = np.arange(0.036, 0.07201, 0.001)[None, :]
    names = ["vmax", "cruise75", "cruise65", "climb", "oei", "ceiling"]
    best_all, rows, cc = 0, [], []
    for f, s_oei, eta_m, rpm in itertools.product((0.85, 0.9, 0.95, 1.0), (0.5, 1.0, 1.5),
                                                  (None, 0.75, 0.70, 0.65, 0.60, 0.55), (5500, 5800)):
        ok, val = figures(c, cd0, k, f, s_oei, eta_m, rpm)
        n = sum(ok[n].astype(int) for n in names)
        six = ok["vmax"] & ok["cruise75"] & ok["cruise65"] & ok["climb"] & ok["oei"]
        climbs_ceiling = ok["climb"] & ok["oei"] & ok["ceiling"]
        if climbs_ceiling.any():
            cc.append((f, s_oei, eta_m, rpm, int(climbs_ceiling.sum()),
                       int((climbs_ceiling & ok["cruise75"] & ok["cruise65"]).sum())))
        best_all = max(best_all, int(n.max()) + 1)  # + stall
        if six.any():
            i = np.argwhere(six)
            rows.append((f, s_oei, eta_m, rpm, len(i), bool((six & ok["ceiling"]).any()),
                         float(val["roc13440"][six].min()), float(val["roc13440"][six].max())))
    print(f"\nMost figures met at once (of 7, stall included): {best_all}")
    print("Combinations meeting the two speeds, two cruises and both climbs (and the stall):")
    print("  f     s_oei  eta_m  rpm   points  +ceiling  best climb at 13,440 ft [ft/min]")
    for f, s_oei, eta_m, rpm, npts, ceil, lo, hi in rows:
        em = "model" if eta_m is None else f"{eta_m:.2f}"
        print(f"  {f:.2f}  {s_oei:.1f}    {em:5s}  {rpm}  {npts:5d}   {str(ceil):5s}     {lo:.0f} .. {hi:.0f}")
    if not rows:
        print("  none")
    print("The ceiling needs the best climb at 13,440 ft below 100 ft/min (and >= 100 at 12,160).")
    print("\nCombinations meeting both climbs and the ceiling, whatever the speeds:")
    print("  f     s_oei  eta_m  rpm   points  of which with both cruise figures")
    for f, s_oei, eta_m, rpm, npts, ncruise in cc:
        em = "model" if eta_m is None else f"{eta_m:.2f}"
        print(f"  {f:.2f}  {s_oei:.1f}    {em:5s}  {rpm}  {npts:5d}   {ncruise}")
    if not cc:
        print("  none")

    best = pick(c)
    refine_k(sx, best[3], best[4])
    return 0


def best_climbs(sx, cd0, k):
    """The model's best climbs (all engines, one out) at 5500 rpm over 70-100 KTAS, as the
    tests, at the polar (cd0, k) (written to aero/p2006t/CD0 and k)."""
    props = (f"aero/p2006t/CD0={cd0}", f"aero/p2006t/k={k}")
    return [max(sx.trim(v, SEA_LEVEL, RPM[5500], oei=o, props=props)["roc"] for v in range(70, 101, 5))
            for o in (False, True)]


def refine_k(sx, cd0, k0):
    """The closed form is within about 5 ft/min of the model's climbs (the check above); on the
    model's own trims (its f and one-engine-out drag), at the picked CD0, k for equal margins on
    the two climbs (k moves both climbs alike and the speeds hardly: cruise CL is 0.3)."""
    def balance(k):
        a, o = best_climbs(sx, cd0, k)
        return (1.05 * 1210 - a) / 1210 - (o - 0.95 * 350) / 350, a, o
    lo, hi = k0 - 0.002, k0 + 0.002
    blo, bhi = balance(lo)[0], balance(hi)[0]
    k = lo + (hi - lo) * blo / (blo - bhi)
    _, a, o = balance(k)
    print(f"On the model's trims at CD0 {cd0:.5f} (f {CT_FACTOR_MODEL}, s {S_MODEL:.2f}): "
          f"equal climb margins at k {k:.4f}: best climb {a:.0f} ft/min ({100 * (a / 1210 - 1):+.1f}%), "
          f"one engine out {o:.0f} ({100 * (o / 350 - 1):+.1f}%)")
    return k


FIGS = (("vmax", 154.0), ("v75", 145.0), ("v65", 135.0), ("aeo", 1210.0), ("oei", 350.0))


def pick(c):
    """The model's engine (eta_m as FGPiston), climbs at maximum continuous power (5500 rpm,
    as the tests), installation loss 3-8% (f 0.92-0.97): the combination whose worst figure of
    the six (stall aside) is furthest inside its 5% band."""
    cd0 = np.arange(0.018, 0.03601, 0.00025)[:, None]
    k = np.arange(0.036, 0.07201, 0.0005)[None, :]
    print("\nMost margin on the six figures (max speed, both cruises, both climbs), model engine,")
    print("5500 rpm climbs; margin = 5% less the worst figure's deviation:")
    print("  f      s_oei  CD0      k       margin  max speed  cruise 75%  65%    climb  one out")
    best = None
    for f in np.arange(0.92, 0.97001, 0.005):
        row = None
        for s_oei in (0.5, 0.75, 1.0, 1.25, 1.5):
            _, val = figures(c, cd0, k, f, s_oei, None, 5500)
            devs = np.array([np.abs(val[n] / ref - 1.0) for n, ref in FIGS])
            dev = np.where(np.isnan(devs.max(axis=0)), np.inf, devs.max(axis=0))
            # Ties on the worst figure (within 0.05%): the least squares of all six.
            ss = np.where(dev <= dev.min() + 5e-4, (devs ** 2).sum(axis=0), np.inf)
            i = np.unravel_index(np.argmin(ss), dev.shape)
            if row is None or dev[i] < row[0]:
                row = (dev[i], f, s_oei, float(cd0[i[0], 0]), float(k[0, i[1]]),
                       [float(val[n][i]) for n, _ in FIGS])
        dv, f, s_oei, cd, kk, v = row
        print(f"  {f:.3f}  {s_oei:.2f}   {cd:.5f}  {kk:.4f}  {100 * (0.05 - dv):5.2f}%  "
              f"{v[0]:6.1f}     {v[1]:6.1f}      {v[2]:6.1f}  {v[3]:6.0f}  {v[4]:6.0f}")
        if best is None or dv < best[0]:
            best = row
    dv, f, s_oei, cd, kk, v = best
    print(f"Pick: f {f:.3f}, s_oei {s_oei:.2f}, CD0 {cd:.5f}, k {kk:.4f}: margin {100 * (0.05 - dv):.2f}%")
    return best


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
