#!/usr/bin/python3
"""Convert a Craig-Bampton superelement from plain text (CSV) to boresight's
HDF5 layout (docs/model-format.md, "Superelement HDF5 layout").

Input (all SI: m, kg, s, rad; comma-separated, no header in the matrices):
  --mass M.csv        (6 + nm) x (6 + nm) reduced mass matrix, coordinates
                      x = [u_F (tx ty tz rx ry rz of the reference interface,
                      superelement axes); eta (nm modal coordinates)]
  --stiffness K.csv   the reduced stiffness in the same coordinates
  --frames F.csv      table with header `kind,name,x,y,z`: exactly one row of
                      kind `interface` (the reference interface position) and
                      any number of kind `output` (output point positions)
  --outputs T.csv     optional (6 p) x (6 + nm) Craig-Bampton rows of the
                      output points, in the order of the `output` rows
                      (point DOF tx ty tz rx ry rz): u_point = T x
  --damping D.csv     optional nm modal damping ratios (one column)
  -o OUT.h5

Run with Debian's /usr/bin/python3 (python3-numpy, python3-h5py).
Writes OUT.h5 via a temporary file renamed when complete.
"""
import argparse
import csv
import os
import sys

import h5py
import numpy as np


def fail(path, reason):
    sys.stderr.write(f"superelement_csv_to_h5: {path}: {reason}\n")
    sys.exit(2)


def read_matrix(path):
    try:
        m = np.loadtxt(path, delimiter=",", ndmin=2)
    except (OSError, ValueError) as e:
        fail(path, f"cannot read a numeric CSV matrix: {e}")
    return m


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mass", required=True)
    ap.add_argument("--stiffness", required=True)
    ap.add_argument("--frames", required=True)
    ap.add_argument("--outputs")
    ap.add_argument("--damping")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()

    M = read_matrix(a.mass)
    K = read_matrix(a.stiffness)
    for path, m in ((a.mass, M), (a.stiffness, K)):
        if m.shape[0] != m.shape[1]:
            fail(path, f"matrix is {m.shape[0]} x {m.shape[1]}, expected square")
    if M.shape != K.shape:
        fail(a.stiffness, f"size mismatch: K is {K.shape}, M is {M.shape}")
    n = M.shape[0]

    interface = None
    outputs = []
    try:
        with open(a.frames, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(a.frames, str(e))
    for i, r in enumerate(rows, start=2):
        try:
            kind, name = r["kind"].strip(), r["name"].strip()
            p = [float(r["x"]), float(r["y"]), float(r["z"])]
        except (KeyError, TypeError, ValueError):
            fail(a.frames, f"line {i}: expected columns kind,name,x,y,z with numeric x, y, z")
        if kind == "interface":
            if interface is not None:
                fail(a.frames, f"line {i}: a second interface row (one reference interface is supported)")
            interface = p
        elif kind == "output":
            outputs.append((name, p))
        else:
            fail(a.frames, f"line {i}: kind must be 'interface' or 'output', got '{kind}'")
    if interface is None:
        fail(a.frames, "no row of kind 'interface'")

    T = None
    if outputs:
        if not a.outputs:
            fail(a.frames, "output points given but no --outputs transformation")
        T = read_matrix(a.outputs)
        if T.shape != (6 * len(outputs), n):
            fail(a.outputs, f"size mismatch: {T.shape}, expected ({6 * len(outputs)}, {n})")
    damping = None
    if a.damping:
        damping = read_matrix(a.damping).reshape(-1)
        if damping.size != n - 6:
            fail(a.damping, f"size mismatch: {damping.size} ratios for {n - 6} modes")

    tmp = a.output + ".tmp"
    with h5py.File(tmp, "w") as h:
        h.attrs["format"] = "boresight-superelement"
        h.attrs["version"] = np.int32(1)
        for k, v in (("length_unit", "m"), ("mass_unit", "kg"), ("time_unit", "s"), ("angle_unit", "rad")):
            h.attrs[k] = v
        h.create_dataset("M", data=M).attrs["unit"] = "kg, kg m, kg m^2 by DOF pair; x = [u_F (tx ty tz rx ry rz); eta]"
        h.create_dataset("K", data=K).attrs["unit"] = "N/m, N/rad, N m/rad by DOF pair"
        h.create_dataset("interface/position", data=np.array(interface)).attrs["unit"] = "m"
        if damping is not None:
            h.create_dataset("modes/damping_ratio", data=damping).attrs["unit"] = "1"
        if outputs:
            h.create_dataset("outputs/names", data=[o[0] for o in outputs], dtype=h5py.string_dtype())
            h.create_dataset("outputs/position", data=np.array([o[1] for o in outputs])).attrs["unit"] = "m"
            h.create_dataset("outputs/transformation", data=T).attrs["unit"] = "m, rad per unit x"
    os.replace(tmp, a.output)


if __name__ == "__main__":
    main()
