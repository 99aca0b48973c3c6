#!/usr/bin/env python3
"""The budget value at EL 20 with each wind effect of issue 14 on alone and together.

Runs the tracking case of cases/wind-el20-9ms.yaml (EL 20 deg, synthetic Kaimal
wind, seed 1) at 3.5, 9 and 15 m/s and the angles of attack 0..180 deg for each
variant (docs/wind-loads.md, "What each effect does to the budget at EL 20"),
and prints the budget value, sqrt(XEL^2 + EL^2) of the dynamic PE, mean and
worst over the angles, per variant and speed.

Usage: scripts/wind_effects_budget.py [--boresight build/boresight] [--out DIR]
                                      [--solver modal] [--duration 1000] [VARIANT ...]
"""
import argparse
import itertools
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PANELS = ["bs:aero[bus]@rings=4", "bs:aero[bus]@sectors=8", "bs:aero[m2_unit]@rings=1", "bs:aero[m2_unit]@sectors=4"]
VARIANTS = {
    "baseline": ({}, []),
    "height": ({"profile": "log", "shear_fluctuations": False, "length_scale_law": "en1991"}, []),
    "coherent": ({"field": "coherent", "profile": "power", "length_scale_law": "iec"}, []),
    "panels": ({}, PANELS),
    "panels_nodamp": ({"aerodynamic_damping": False}, PANELS),
    "all": ({"field": "coherent"}, PANELS),
    "all_nodamp": ({"field": "coherent", "aerodynamic_damping": False}, PANELS),
}
SPEEDS = [3.5, 9, 15]
ANGLES = [0, 45, 90, 135, 180]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--boresight", default=os.path.join(ROOT, "build", "boresight"))
    ap.add_argument("--out", default="wind-effects")
    ap.add_argument("--solver", default="modal", choices=["modal", "nonlinear"])
    ap.add_argument("--duration", type=float, default=1000.0)
    ap.add_argument("--model", default=os.path.join(ROOT, "models", "atlast50", "atlast50.urdf"),
                    help="model file (docs/wind-loads.md's table: the rigid-BUS models/atlast50-lumped)")
    ap.add_argument("variants", nargs="*", help="subset of: " + ", ".join(VARIANTS))
    a = ap.parse_args()
    unknown = [v for v in a.variants if v not in VARIANTS]
    if unknown:
        sys.exit("wind_effects_budget.py: unknown variant(s) %s (known: %s)" % (", ".join(unknown), ", ".join(VARIANTS)))
    model = os.path.abspath(a.model)
    os.makedirs(a.out, exist_ok=True)
    print("| variant | " + " | ".join("%g m/s mean / worst" % v for v in SPEEDS) + " |")
    print("|---|" + "---|" * len(SPEEDS))
    for name in a.variants or list(VARIANTS):
        extra, overrides = VARIANTS[name]
        cells = []
        for v in SPEEDS:
            values = []
            for angle in ANGLES:
                cname = "%s-v%g-a%d" % (name, v, angle)
                wind = {"source": "synthetic", "speed_ms": v, "spectrum": "kaimal", "angle_of_attack_deg": angle}
                wind.update(extra)
                case = {"name": cname, "model": model, "type": "tracking",
                        "pose": {"azimuth_deg": 0, "elevation_deg": 20}, "duration_s": a.duration,
                        "settling_s": 20, "seed": 1, "wind": wind, "output": {"frames_hz": 0}}
                if overrides:
                    case["overrides"] = overrides
                path = os.path.join(a.out, cname + ".yaml")
                with open(path, "w") as fh:
                    json.dump(case, fh)   # JSON is YAML
                run = os.path.join(a.out, "runs", cname)
                r = subprocess.run([a.boresight, "run", path, "--solver", a.solver, "--out", run, "--quiet"],
                                   capture_output=True, text=True)
                if r.returncode != 0:
                    sys.exit("wind_effects_budget.py: %s failed:\n%s" % (cname, r.stderr))
                with open(os.path.join(run, "summary.json")) as fh:
                    pe = json.load(fh)["pe_arcsec"]
                values.append((pe["xel"]["dynamic"] ** 2 + pe["el"]["dynamic"] ** 2) ** 0.5)
            cells.append('%.3f" / %.3f"' % (sum(values) / len(values), max(values)))
        print("| %s | %s |" % (name, " | ".join(cells)), flush=True)


if __name__ == "__main__":
    main()
