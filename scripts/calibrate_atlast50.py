#!/usr/bin/env python3
"""Calibrate the reference model models/atlast50 to the published eigenfrequencies.

At EL = 90 deg with locked rotors, AtLAST (A&A 694, A142, 2025, Table 4) has:
  1.8 Hz  M2 twist on the quadrupod
  1.9 Hz  elevation structure longitudinal relative to the azimuth structure
  2.1 Hz  elevation structure lateral
  3.0 Hz  full telescope rotating about azimuth on its track
  3.1 Hz  Nasmyth platform lateral bending
Each target is governed mainly by one stiffness of the model; this script runs
`boresight modes --json --shapes` on the generated model, identifies each mode
by its shape (rules in identify(), the same as tests/model/test_reference_model.cpp),
and updates the stiffness with f ~ k^(1/2) (or the section dimension with its
own exponent) until every frequency is within 0.2 %. The result is written to
models/atlast50/calibration.json and the model is regenerated from it.

Usage: scripts/calibrate_atlast50.py [--boresight build/boresight] [--iterations 20]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import gen_atlast50  # noqa: E402

TARGETS = {
    "m2_twist": ("leg_width", 1.8, 1.5),          # f ~ Iz^(1/2) ~ w^(3/2) roughly
    "el_longitudinal": ("bearing_kx", 1.9, 0.5),
    "el_lateral": ("bearing_ky", 2.1, 0.5),
    "az_rotation": ("az_drive_stiffness", 3.0, 0.5),
    "nasmyth_lateral": ("nasmyth_width", 3.1, 1.5),
}
DESCRIPTION = {
    "m2_twist": "M2 twist on the quadrupod",
    "el_longitudinal": "elevation structure longitudinal relative to the azimuth structure",
    "el_lateral": "elevation structure lateral",
    "az_rotation": "full telescope rotating about azimuth on its track",
    "nasmyth_lateral": "Nasmyth platform lateral bending",
}


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def identify(mode):
    """Classify one mode (at EL 90, AZ 0: site x = fore-aft, y = along the EL axis, z = up)."""
    sh = mode["shape"]
    share = mode["energy_share"]
    zero = {"translation": [0, 0, 0], "rotation": [0, 0, 0]}

    def T(b):
        return sh.get(b, zero)["translation"]

    def R(b):
        return sh.get(b, zero)["rotation"]

    el_parts = ["el_structure", "bus", "counterweight", "m2_unit", "el_bearings"] + \
        [k for k in share if k.startswith("leg_")]
    el_share = sum(share.get(k, 0.0) for k in el_parts)
    cabins = share.get("nasmyth_cabin_a", 0.0) + share.get("nasmyth_cabin_b", 0.0)
    # Whole telescope about azimuth: the azimuth structure turns, the elevation
    # assembly turns with it in the same sense by a similar angle (a little
    # more, through the towers' yaw compliance), and the Nasmyth cabins go
    # along with the rotation (cabin A at +y moves in -Rz*y = +x for Rz < 0)
    # rather than bending against it.
    raz, rbus = R("az_structure")[2], R("bus")[2]
    if share.get("az_structure", 0.0) > 0.05 and abs(raz) * 20.0 > 0.2 and raz * rbus > 0 and 0.6 < rbus / raz < 1.8:
        ta = T("nasmyth_cabin_a")[0]
        if abs(ta) < 0.05 or ta * -raz > 0:
            return "az_rotation"
    m2t, m2r = T("m2_unit"), R("m2_unit")
    if share.get("m2_unit", 0.0) > 0.4 and abs(m2r[2]) * 3.6 > norm(m2t):
        return "m2_twist"
    if cabins > 0.5:
        ta, tb = T("nasmyth_cabin_a"), T("nasmyth_cabin_b")
        # Lateral: across the girder, i.e. along y (the girders run along x).
        for t in (ta, tb):
            if abs(t[1]) > 0.5 and abs(t[1]) > 2 * max(abs(t[0]), abs(t[2])):
                return "nasmyth_lateral"
    if el_share > 0.6:
        tb = T("bus")
        if abs(tb[0]) > 2 * max(abs(tb[1]), abs(tb[2])) and abs(tb[0]) > 0.05:
            return "el_longitudinal"
        if abs(tb[1]) > 2 * max(abs(tb[0]), abs(tb[2])) and abs(tb[1]) > 0.05:
            return "el_lateral"
    return None


def run_modes(exe, model, count=24):
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        out = f.name
    try:
        subprocess.run([exe, "modes", model, "--elevation", "90", "--count", str(count), "--json", out, "--shapes"],
                       check=True, stdout=subprocess.DEVNULL)
        with open(out) as fh:
            return json.load(fh)
    finally:
        os.unlink(out)


def classify(modes):
    found = {}
    for m in modes["modes"]:
        kind = identify(m)
        if kind and kind not in found:
            found[kind] = m
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--boresight", default=os.path.join(ROOT, "build", "boresight"))
    ap.add_argument("--iterations", type=int, default=25)
    ap.add_argument("--tolerance", type=float, default=0.002)
    ap.add_argument("--model-dir", default=os.path.join(ROOT, "models", "atlast50"),
                    help="the model folder (models/atlast50, or models/atlast50-lumped); its calibration.json "
                         "'settings' (e.g. bus_model) are kept")
    args = ap.parse_args()

    outdir = args.model_dir
    cal_file = os.path.join(outdir, "calibration.json")
    params = dict(gen_atlast50.DEFAULTS)
    settings = {}
    if os.path.exists(cal_file):
        with open(cal_file) as fh:
            old = json.load(fh)
        settings = old.get("settings", {})
        params.update(settings)
        params.update(old["parameters"])
    model = os.path.join(outdir, gen_atlast50.model_name(outdir) + ".urdf")

    history = []
    for it in range(args.iterations):
        gen_atlast50.build(params, outdir)
        modes = run_modes(args.boresight, model)
        found = classify(modes)
        missing = [k for k in TARGETS if k not in found]
        line = "iter %2d: " % it + "  ".join(
            "%s %.4f" % (k, found[k]["frequency_hz"]) if k in found else "%s ?" % k for k in TARGETS)
        print(line)
        history.append(line)
        if missing:
            sys.exit("calibration: could not identify %s among the first modes; adjust the starting parameters"
                     % ", ".join(missing))
        worst = max(abs(found[k]["frequency_hz"] / TARGETS[k][1] - 1) for k in TARGETS)
        if worst < args.tolerance:
            break
        for k, (param, target, exponent) in TARGETS.items():
            ratio = target / found[k]["frequency_hz"]
            params[param] *= ratio ** (1.0 / exponent)
    else:
        sys.exit("calibration did not converge")

    calibrated = {TARGETS[k][0]: params[TARGETS[k][0]] for k in TARGETS}
    result = {
        "comment": "Written by scripts/calibrate_atlast50.py; do not edit by hand. Parameters are the calibrated "
                   "values that gen_atlast50.py reads; 'modes' records the identified modes at EL 90, locked rotor.",
        "settings": settings,
        "parameters": calibrated,
        "modes": [{"kind": k, "description": DESCRIPTION[k], "target_hz": TARGETS[k][1],
                   "frequency_hz": found[k]["frequency_hz"], "index": found[k]["index"],
                   "parameter": TARGETS[k][0]} for k in TARGETS],
    }
    with open(cal_file, "w") as fh:
        json.dump(result, fh, indent=2)
        fh.write("\n")
    print("wrote", cal_file)


if __name__ == "__main__":
    main()
