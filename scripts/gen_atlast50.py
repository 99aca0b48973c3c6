#!/usr/bin/env python3
"""Generate the 50 m reference telescope model models/atlast50/ (URDF + meshes).

The model is a rocking-chair mount in the spirit of AtLAST (A&A 694, A142,
2025): azimuth structure on a track, elevation structure on two elevation
bearings, isostatically mounted backup structure (BUS) with M1, a quadrupod of
four legs carrying the M2 unit, two Nasmyth platforms with instrument cabins,
and a counterweight. Every number below is an engineering estimate documented
in models/atlast50/README.md; the stiffnesses marked CALIBRATED are set by
scripts/calibrate_atlast50.py so that the locked-rotor eigenfrequencies at
EL = 90 deg match the five published values.

Usage: scripts/gen_atlast50.py [--params FILE.json] [--out DIR]
Pure Python 3 (no third-party modules).
"""
import argparse
import json
import math
import os
import re

# --------------------------------------------------------------------------
# Parameters. Frames: site G (x = azimuth zero, z up); azimuth structure A
# (origin on the track at the azimuth axis); elevation structure E (origin on
# the elevation axis, x = boresight at EL = 0); BUS frame with origin at the M1
# vertex and x along the optical axis towards the sky.
DEFAULTS = {
    # geometry [m]
    "track_height": 1.5,          # top of the pier/track above the site origin
    "el_axis_height": 30.0,       # elevation axis above the site origin
    "m1_vertex_x": 6.0,           # M1 vertex in front of the elevation axis
    "m1_diameter": 50.0,
    "m1_focal_length": 17.5,      # f/D = 0.35
    "m2_diameter": 12.0,
    "magnification": 7.0,         # secondary magnification m; F = m f1 = 122.5 m
    "nasmyth_focus_y": 17.5,      # Nasmyth focus on the EL axis, from M3 (at the axis centre)
    "bearing_y": 12.0,            # elevation bearings at y = +-12
    "leg_base_radius": 17.0,      # quadrupod feet on the BUS
    "leg_base_x": 3.0,            # feet, in front of the M1 vertex (inside the BUS)
    "leg_top_radius": 6.5,        # on the M2 unit
    "leg_top_above_m2": 1.0,      # feet on the M2 unit, behind the M2 vertex (sky side)
    "nasmyth_y": 19.5,            # platform girder line, beside the tower (|y|)
    "nasmyth_root_x": -8.0,       # girder root on the tower (behind the EL axis)
    # The body the platforms (and so the cabins and the receiver) are rooted on:
    # "el_bearings", the tower tops beyond the towers' compliance (where the
    # platforms are built: on the towers beside the bearings, so that the
    # receiver moves with the bearings when the towers sway), or
    # "az_structure" (the base of the towers, as before 2026-12-18: then the
    # towers' sway reads as a receiver decentre that the real telescope does
    # not have).
    "nasmyth_parent": "el_bearings",
    "nasmyth_length": 8.0,        # cantilever length, forward along x
    "nasmyth_z": 27.0,            # platform level (site frame)
    # masses [kg]
    "m_az_structure": 1.20e6,
    "m_el_bearings": 1.50e5,
    "m_el_structure": 6.50e5,
    "m_bus": 6.20e5,              # BUS + M1 panels + actuators (hub included)
    # The backup structure: "flexible" (an inline Craig-Bampton superelement of
    # radial ribs and hoops on the central hub, with the M1 surface points as
    # its outputs and the best-fit paraboloid in the line of sight) or "lumped"
    # (one rigid body; models/atlast50-lumped).
    "bus_model": "flexible",
    # How the wind loads the dish (docs/wind-loads.md, "Panels on a superelement"
    # and "Distributed dish load on atlast50"): "point" (one dish element at the
    # M1 vertex, its moment from the coefficient cm) or "surface" (the same
    # element on the BUS superelement's M1 surface points matching
    # dish_load_outputs, each with its own wind; flexible BUS only).
    "dish_load": "point",
    "dish_load_outputs": "m1_*",
    "m_bus_hub": 6.0e4,           # central hub (cone, interface ring, mount): the superelement's reference link
    "bus_ribs": 24,               # radial ribs (15 deg apart: the quadrupod feet at 45 + 90 k sit on ribs)
    "bus_ring_radii": [3.0, 6.5, 10.0, 13.5, 17.0, 21.0, 25.0],   # hoops; 17.0 = the quadrupod feet's ring
    "bus_support_radius": 10.0,   # the ring the hub cone carries (one of bus_ring_radii)
    "bus_hub_depth": 4.0,         # interface node behind the M1 vertex (the hub cone's apex at the mount)
    "bus_rib_chord_area": 0.02,   # each of a rib truss's two chords [m^2]
    "bus_rib_depth": [5.0, 4.0, 2.5],   # rib truss depth inner (r < 10) / middle (r < 17) / outer [m]
    "bus_rib_width": 3.0,         # rib truss width (tangential), laterally braced [m]
    "bus_hoop_chord_area": 0.008,
    "bus_hoop_depth": 2.0,
    "bus_hoop_width": 1.0,
    "bus_modes": 24,              # fixed-interface modes kept
    "bus_cutoff_hz": 25.0,        # ... or all below this frequency, the fewer of both
    "bus_damping_ratio": 0.01,
    "m_m2": 3.0e4,                # M2 mirror, hexapod, housing
    "m_cabin": 1.20e5,            # each Nasmyth cabin with instruments
    # beams
    "leg_segments": 1,            # one exact Timoshenko element per leg (see README: time step)
    "leg_depth": 1.20,            # box girder depth in the leg's meridional plane
    "leg_width": 0.45,            # CALIBRATED: width across it (tangential bending, M2 twist)
    "leg_t": 0.012,
    "leg_added_mass": 120.0,      # kg/m: ladders, cables, cladding
    "nasmyth_segments": 1,
    "nasmyth_depth": 2.0,         # box girder: vertical depth
    "nasmyth_width": 1.2,         # CALIBRATED: horizontal width (lateral bending)
    "nasmyth_t": 0.025,
    "beam_damping_ratio": 0.01,
    "damping_frequency_hz": 2.0,
    # compliances (SI). CALIBRATED values are replaced by the calibration.
    "bearing_kx": 3.0e8,          # CALIBRATED: longitudinal (x, fore-aft)
    "bearing_ky": 3.5e8,          # CALIBRATED: lateral (y, along the EL axis)
    "bearing_kz": 3.0e9,
    "bearing_krx": 6.0e11,
    "bearing_kry": 6.0e11,
    "bearing_krz": 1.5e12,
    "bus_k_axial": 2.0e9,
    "bus_k_lateral": 1.2e9,
    "bus_k_tilt": 2.5e11,
    "bus_k_twist": 4.0e11,
    "structure_damping_ratio": 0.02,
    # drives (load-side values)
    "az_drive_stiffness": 2.5e11,  # CALIBRATED: locked-rotor rotation about azimuth
    "el_drive_stiffness": 6.0e11,
    "motor_inertia_fraction": 0.2,  # reflected motor inertia / load inertia about the axis
    "drive_damping_ratio": 0.02,
    "torque_margin": 3.0,         # torque limit / torque for the kinematic acceleration limit
    "az_limit_deg": [-270.0, 270.0],
    # Axis kinematic limits (trajectories): 3 deg/s on the sky needs 3/cos(EL)
    # in azimuth, so 4.3 deg/s allows fast scans up to EL 45.8 deg.
    "az_rate_deg_s": 4.3,
    "az_acc_deg_s2": 2.0,
    "el_rate_deg_s": 3.5,
    "el_acc_deg_s2": 1.5,
    "el_limit_deg": [5.0, 90.5],
}

STEEL = {"young": 2.1e11, "shear": 8.1e10, "density": 7850.0}

# --------------------------------------------------------------------------
# Small linear algebra helpers (3-vectors as tuples, 3x3 as row tuples).


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return scale(a, 1.0 / n)


def matmul(A, B):
    return tuple(tuple(sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)) for i in range(3))


def transpose(A):
    return tuple(tuple(A[j][i] for j in range(3)) for i in range(3))


def matvec(A, v):
    return tuple(dot(A[i], v) for i in range(3))


def rpy_from_matrix(R):
    """URDF rpy (fixed-axis X, Y, Z): R = Rz(yaw) Ry(pitch) Rx(roll)."""
    pitch = math.asin(max(-1.0, min(1.0, -R[2][0])))
    if abs(math.cos(pitch)) > 1e-9:
        roll = math.atan2(R[2][1], R[2][2])
        yaw = math.atan2(R[1][0], R[0][0])
    else:
        roll = math.atan2(-R[1][2], R[1][1])
        yaw = 0.0
    return (roll, pitch, yaw)


def frame_from_line(start, end, up=(0.0, 0.0, 1.0)):
    """Beam frame as the parser builds it from <line start end up>."""
    x = unit(sub(end, start))
    zc = sub(up, scale(x, dot(up, x)))
    z = unit(zc)
    y = cross(z, x)
    R = ((x[0], y[0], z[0]), (x[1], y[1], z[1]), (x[2], y[2], z[2]))
    return R


def fmt(v):
    return " ".join("%.17g" % x for x in v)


# --------------------------------------------------------------------------
# Meshes (Wavefront OBJ with an MTL file per mesh).


class Mesh:
    def __init__(self):
        self.v = []
        self.groups = []  # (material, faces)

    def material(self, name):
        self.groups.append((name, []))

    def vertex(self, p):
        self.v.append(p)
        return len(self.v)

    def face(self, *idx):
        self.groups[-1][1].append(idx)

    def box(self, center, size, R=((1, 0, 0), (0, 1, 0), (0, 0, 1))):
        hx, hy, hz = [s / 2.0 for s in size]
        corners = []
        for sx in (-1, 1):
            for sy in (-1, 1):
                for sz in (-1, 1):
                    local = (sx * hx, sy * hy, sz * hz)
                    corners.append(self.vertex(add(center, matvec(R, local))))
        c = corners  # index = 4*ix + 2*iy + iz
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        for q in quads:
            self.face(c[q[0]], c[q[1]], c[q[2]], c[q[3]])

    def strut(self, a, b, w, h=None):
        """Box of cross-section w x h from point a to point b."""
        h = h if h is not None else w
        d = sub(b, a)
        x = unit(d)
        up = (0, 0, 1) if abs(x[2]) < 0.9 else (1, 0, 0)
        z = unit(sub(up, scale(x, dot(up, x))))
        y = cross(z, x)
        R = ((x[0], y[0], z[0]), (x[1], y[1], z[1]), (x[2], y[2], z[2]))
        self.box(scale(add(a, b), 0.5), (norm(d), w, h), R)

    def cylinder(self, center, axis, radius, length, n=32, r_inner=0.0):
        a = unit(axis)
        u = unit(cross(a, (0, 0, 1) if abs(a[2]) < 0.9 else (1, 0, 0)))
        w = cross(a, u)
        bot = sub(center, scale(a, length / 2))
        top = add(center, scale(a, length / 2))
        ring = []
        for i in range(n):
            t = 2 * math.pi * i / n
            d = add(scale(u, math.cos(t)), scale(w, math.sin(t)))
            ring.append(d)
        ob = [self.vertex(add(bot, scale(d, radius))) for d in ring]
        ot = [self.vertex(add(top, scale(d, radius))) for d in ring]
        for i in range(n):
            j = (i + 1) % n
            self.face(ob[i], ob[j], ot[j], ot[i])
        if r_inner > 0:
            ib = [self.vertex(add(bot, scale(d, r_inner))) for d in ring]
            it = [self.vertex(add(top, scale(d, r_inner))) for d in ring]
            for i in range(n):
                j = (i + 1) % n
                self.face(ib[j], ib[i], it[i], it[j])
                self.face(ob[j], ob[i], ib[i], ib[j])
                self.face(ot[i], ot[j], it[j], it[i])
        else:
            cb = self.vertex(bot)
            ct = self.vertex(top)
            for i in range(n):
                j = (i + 1) % n
                self.face(cb, ob[j], ob[i])
                self.face(ct, ot[i], ot[j])

    def surface(self, fn, nr, nt, r0, r1, flip=False):
        """Surface of revolution about x: fn(r) -> x, from radius r0 to r1."""
        rows = []
        for i in range(nr + 1):
            r = r0 + (r1 - r0) * i / nr
            row = []
            for j in range(nt):
                t = 2 * math.pi * j / nt
                row.append(self.vertex((fn(r), r * math.cos(t), r * math.sin(t))))
            rows.append(row)
        for i in range(nr):
            for j in range(nt):
                k = (j + 1) % nt
                q = (rows[i][j], rows[i][k], rows[i + 1][k], rows[i + 1][j])
                self.face(*(q[::-1] if flip else q))

    def write(self, path, materials):
        base = os.path.splitext(os.path.basename(path))[0]
        with open(path, "w") as f:
            f.write("# generated by scripts/gen_atlast50.py\nmtllib %s.mtl\n" % base)
            for p in self.v:
                f.write("v %.4f %.4f %.4f\n" % p)
            for name, faces in self.groups:
                f.write("usemtl %s\n" % name)
                for fc in faces:
                    f.write("f " + " ".join(str(i) for i in fc) + "\n")
        with open(os.path.join(os.path.dirname(path), base + ".mtl"), "w") as f:
            for name, faces in self.groups:
                if not faces:
                    continue
                r, g, b = materials[name]
                f.write("newmtl %s\nKd %.3f %.3f %.3f\nKa 0.2 0.2 0.2\nKs 0.1 0.1 0.1\nNs 20\n\n" % (name, r, g, b))


MATERIALS = {
    "steel": (0.80, 0.81, 0.83),
    "steel_dark": (0.45, 0.47, 0.50),
    "paint_white": (0.93, 0.93, 0.91),
    "concrete": (0.62, 0.60, 0.56),
    "panels": (0.86, 0.88, 0.90),
    "mirror": (0.70, 0.74, 0.80),
    "counterweight": (0.35, 0.36, 0.38),
    "cabin": (0.88, 0.86, 0.80),
    "accent": (0.80, 0.35, 0.15),
}


# --------------------------------------------------------------------------


def model_name(outdir):
    """The model's name and file stem: its folder's name (atlast50, atlast50-lumped)."""
    return os.path.basename(os.path.normpath(outdir))


def build(p, outdir):
    f1 = p["m1_focal_length"]
    R1 = p["m1_diameter"] / 2.0
    m = p["magnification"]
    b = p["m1_vertex_x"] + p["nasmyth_focus_y"]    # M1 vertex -> M3 -> focus
    d = (m * f1 - b) / (m + 1.0)                  # M1-M2 vertex spacing
    s2 = d + b                                    # M2 vertex -> focus
    # Ritchey-Chretien conics (B: secondary to focus, D: mirror spacing).
    K1 = -1.0 - 2.0 * s2 / (d * m ** 3)
    K2 = -1.0 - 2.0 / (m - 1.0) ** 3 * (m * (2 * m - 1) + s2 / d)

    z_el = p["el_axis_height"] - p["track_height"]   # EL axis in the A frame
    xv = p["m1_vertex_x"]

    # --- Masses and inertias (about each link's COM, link axes) ------------
    links = {}

    def box_inertia(mass, a, bb, c):
        return (mass / 12 * (bb * bb + c * c), mass / 12 * (a * a + c * c), mass / 12 * (a * a + bb * bb))

    links["az_structure"] = dict(mass=p["m_az_structure"], com=(0, 0, 9.0),
                                 I=box_inertia(p["m_az_structure"], 30, 32, 18))
    mb = p["m_el_bearings"]
    # Tower tops and bearing housings: two masses at y = +-bearing_y; the tower
    # tops extend about 6 m around the axis (radius of gyration about y).
    links["el_bearings"] = dict(mass=mb, com=(0, 0, 0),
                                I=(mb * p["bearing_y"] ** 2 + mb * 36.0, mb * 40.0, mb * p["bearing_y"] ** 2 + mb * 36.0))
    me = p["m_el_structure"]
    links["el_structure"] = dict(mass=me, com=(-3.0, 0, -1.5), I=box_inertia(me, 22, 22, 20))
    mbus = p["m_bus"]
    # BUS + M1: a paraboloidal shell, COM ~ R^2/(8 f1) in front of the vertex,
    # minus the BUS depth behind the surface.
    bus_com_x = R1 * R1 / (8 * f1) - 2.0
    flexible = p["bus_model"] == "flexible"
    if p["bus_model"] not in ("flexible", "lumped"):
        raise SystemExit("bus_model must be flexible or lumped, got %r" % p["bus_model"])
    if p["dish_load"] not in ("point", "surface"):
        raise SystemExit("dish_load must be point or surface, got %r" % p["dish_load"])
    if p["dish_load"] == "surface" and not flexible:
        raise SystemExit("dish_load surface needs bus_model flexible (the M1 surface points are the BUS superelement's outputs)")
    if p["dish_load"] == "surface" and not re.fullmatch(r"[A-Za-z0-9_*?\[\]]+", p["dish_load_outputs"]):
        raise SystemExit("dish_load_outputs must be a shell pattern of output names (letters, digits, _ * ? [ ]), got %r"
                         % p["dish_load_outputs"])
    if flexible:
        # The hub: a steel cone of about 3 m radius around the beam hole, the
        # interface ring and the mount; the ribs and hoops are the superelement.
        mh = p["m_bus_hub"]
        links["bus"] = dict(mass=mh, com=(-1.0, 0, 0), I=(mh * 9.0 / 2, mh * 9.0 / 4 + mh * 1.0, mh * 9.0 / 4 + mh * 1.0))
    else:
        links["bus"] = dict(mass=mbus, com=(bus_com_x, 0, 0),
                            I=(mbus * R1 * R1 / 2 * 0.9, mbus * R1 * R1 / 4 * 0.9 + mbus * 4.0,
                               mbus * R1 * R1 / 4 * 0.9 + mbus * 4.0))
    mm2 = p["m_m2"]
    r_m2 = p["m2_diameter"] / 2
    # M2 unit: mirror, hexapod and a support ring at the leg feet; radius of
    # gyration about the axis 0.6 r.
    rg = 0.6 * r_m2
    links["m2_unit"] = dict(mass=mm2, com=(0.8, 0, 0),
                            I=(mm2 * rg * rg, mm2 * rg * rg / 2 + mm2 * 0.5, mm2 * rg * rg / 2 + mm2 * 0.5))
    mc = p["m_cabin"]
    for side, sgn in (("a", 1.0), ("b", -1.0)):
        links["nasmyth_cabin_" + side] = dict(mass=mc, com=(1.0, 0.0, 3.0), I=box_inertia(mc, 8, 7, 6))

    # Quadrupod legs (in the BUS frame).
    legs = []
    m2_vertex = (d, 0.0, 0.0)
    for k in range(4):
        phi = math.radians(45 + 90 * k)
        cy, sz = math.cos(phi), math.sin(phi)
        foot = (p["leg_base_x"], p["leg_base_radius"] * cy, p["leg_base_radius"] * sz)
        top = (d + p["leg_top_above_m2"], p["leg_top_radius"] * cy, p["leg_top_radius"] * sz)
        legs.append((foot, top))
    # Box girder: depth h in the meridional plane (beam-local z), width w across.
    h, wl, t = p["leg_depth"], p["leg_width"], p["leg_t"]
    leg_area = 2 * (h + wl) * t
    leg_Iy = (wl * h ** 3 - (wl - 2 * t) * (h - 2 * t) ** 3) / 12    # in-plane bending
    leg_Iz = (h * wl ** 3 - (h - 2 * t) * (wl - 2 * t) ** 3) / 12    # tangential bending
    leg_J = 2 * t * (wl - t) ** 2 * (h - t) ** 2 / (wl + h - 2 * t)
    leg_len = norm(sub(legs[0][1], legs[0][0]))
    leg_mass = (STEEL["density"] * leg_area + p["leg_added_mass"]) * leg_len

    # Nasmyth platform girders: thin-walled box W (horizontal) x H (vertical).
    W, H, tn = p["nasmyth_width"], p["nasmyth_depth"], p["nasmyth_t"]
    n_area = 2 * (W + H) * tn
    n_Iz_horizontal = (H * W ** 3 - (H - 2 * tn) * (W - 2 * tn) ** 3) / 12   # bending in the horizontal plane
    n_Iy_vertical = (W * H ** 3 - (W - 2 * tn) * (H - 2 * tn) ** 3) / 12
    n_J = 2 * tn * (W - tn) ** 2 * (H - tn) ** 2 / (W + H - 2 * tn)
    n_len = p["nasmyth_length"]
    n_mass = STEEL["density"] * n_area * n_len

    # Counterweight: balance the elevation assembly about the EL axis (first
    # moments in x and z of the E frame both zero).
    bus = bus_fe(p, f1, legs) if flexible else None
    if flexible:   # the hub link plus the superelement (its mass centre in the BUS frame: x = S z)
        bus_moment = links["bus"]["mass"] * (xv + links["bus"]["com"][0]) + bus["mass"] * (xv + bus["com_S"][2])
    else:
        bus_moment = mbus * (xv + bus_com_x)
    moment = (me * links["el_structure"]["com"][0] + bus_moment + mm2 * (xv + d + 0.8)
              + 4 * leg_mass * (xv + 0.5 * (legs[0][0][0] + legs[0][1][0])))
    moment_z = me * links["el_structure"]["com"][2]
    cw_x = -11.0
    m_cw = moment / -cw_x
    cw_z = -moment_z / m_cw
    links["counterweight"] = dict(mass=m_cw, com=(0, 0, 0), I=box_inertia(m_cw, 5, 18, 5))

    # --- Drive inertias ---------------------------------------------------
    # Moving mass about the azimuth axis at EL 90 (rough: the calibration uses
    # the real model) and about the elevation axis.
    def parallel(mass, r2):
        return mass * r2

    if flexible:   # the hub link and the superelement (inertia from its FE mesh)
        mh = links["bus"]["mass"]
        bus_I_el = (links["bus"]["I"][1] + parallel(mh, (xv + links["bus"]["com"][0]) ** 2)
                    + bus["I_diameter"] + parallel(bus["mass"], (xv + bus["com_S"][2]) ** 2))
        bus_I_axis = links["bus"]["I"][0] + bus["I_axis"]
    else:
        bus_I_el = links["bus"]["I"][1] + parallel(mbus, (xv + bus_com_x) ** 2)
        bus_I_axis = links["bus"]["I"][0]
    I_el = (links["el_structure"]["I"][1] + parallel(me, 3.0 ** 2 + 3.0 ** 2) + bus_I_el
            + parallel(mm2, (xv + d) ** 2) + parallel(m_cw, cw_x ** 2) + 4 * parallel(leg_mass, 10.0 ** 2))
    I_az = (links["az_structure"]["I"][2] + bus_I_axis + links["el_structure"]["I"][2]
            + 2 * parallel(mc + n_mass, p["nasmyth_y"] ** 2) + parallel(mb, p["bearing_y"] ** 2))
    frac = p["motor_inertia_fraction"]
    acc_az = math.radians(1.0) / math.cos(math.radians(45.0))   # 1 deg/s^2 on sky at EL 45
    acc_el = math.radians(1.0)

    def drive_damping(k, I):
        return 2 * p["drive_damping_ratio"] * math.sqrt(k * I)

    # --- URDF -----------------------------------------------------------------
    out = []
    w = out.append
    w('<?xml version="1.0"?>')
    w("<!-- AtLAST-like 50 m reference telescope for boresight. Edit this file by hand for what-if")
    w("     studies (docs/model-format.md); scripts/gen_atlast50.py regenerates its geometry, meshes and")
    w("     calibrated values. Parameters and their sources: models/atlast50/README.md. Frames: site")
    w("     x = azimuth zero, z up; elevation joint angle = elevation (0 horizon, 90 deg zenith). -->")
    w('<robot name="%s" xmlns:bs="https://boresight.dev/urdf">' % model_name(outdir))

    def material(name):
        r, g, bb = MATERIALS[name]
        w('  <material name="%s"><color rgba="%.3f %.3f %.3f 1"/></material>' % (name, r, g, bb))

    for name in MATERIALS:
        material(name)

    def link(name, mesh=None, mat="steel"):
        L = links.get(name)
        w('  <link name="%s">' % name)
        if L:
            Ixx, Iyy, Izz = L["I"]
            w('    <inertial><origin xyz="%s"/><mass value="%.6g"/>' % (fmt(L["com"]), L["mass"]))
            w('      <inertia ixx="%.6g" iyy="%.6g" izz="%.6g" ixy="0" ixz="0" iyz="0"/></inertial>' % (Ixx, Iyy, Izz))
        if mesh:
            w('    <visual><geometry><mesh filename="meshes/%s.obj"/></geometry><material name="%s"/></visual>'
              % (mesh, mat))
        w("  </link>")

    link("site", "site", "concrete")
    link("az_structure", "az_structure", "paint_white")
    link("el_bearings", "el_bearings", "steel_dark")
    link("el_structure", "el_structure", "paint_white")
    link("counterweight", "counterweight", "counterweight")
    link("bus", "bus", "panels")
    link("m2_unit", "m2_unit", "mirror")
    link("nasmyth_cabin_a", "nasmyth_cabin_a", "cabin")
    link("nasmyth_cabin_b", "nasmyth_cabin_b", "cabin")

    lo, hi = [math.radians(v) for v in p["az_limit_deg"]]
    w('  <joint name="az" type="revolute"><parent link="site"/><child link="az_structure"/>')
    w('    <origin xyz="0 0 %.6g"/><axis xyz="0 0 1"/>' % p["track_height"])
    w('    <limit lower="%.10g" upper="%.10g" effort="0" velocity="%.10g"/></joint>' % (lo, hi, math.radians(p["az_rate_deg_s"])))
    w('  <joint name="el_bearing_support" type="fixed"><parent link="az_structure"/><child link="el_bearings"/>')
    w('    <origin xyz="0 0 %.6g"/></joint>' % z_el)
    lo, hi = [math.radians(v) for v in p["el_limit_deg"]]
    w('  <joint name="el" type="revolute"><parent link="el_bearings"/><child link="el_structure"/>')
    w('    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>')
    w('    <limit lower="%.10g" upper="%.10g" effort="0" velocity="%.10g"/></joint>' % (lo, hi, math.radians(p["el_rate_deg_s"])))
    w('  <joint name="counterweight_mount" type="fixed"><parent link="el_structure"/><child link="counterweight"/>')
    w('    <origin xyz="%.6g 0 %.6g"/></joint>' % (cw_x, cw_z))
    w('  <joint name="bus_mount" type="fixed"><parent link="el_structure"/><child link="bus"/>')
    w('    <origin xyz="%.6g 0 0"/></joint>' % xv)

    w("  <!-- The counterweight's mass is computed when the model is loaded so that the elevation")
    w("       assembly's mass centre lies on the elevation axis: edit a mass above and it stays balanced")
    w("       (remove this element to set the counterweight's mass by hand). -->")
    w('  <bs:balance link="counterweight" axis="el"/>')
    w("  <!-- Property cards: named once, used by the beams below (one edit changes every user;")
    w("       --set 'bs:section[leg_tube]@iz=...' changes the card). -->")
    w('  <bs:material name="structural_steel" young="%.4g" shear="%.4g" density="%.4g"/>'
      % (STEEL["young"], STEEL["shear"], STEEL["density"]))
    w('  <bs:section name="leg_tube" area="%.6g" iy="%.6g" iz="%.6g" j="%.6g" shear_y="0.5" shear_z="0.5"/>'
      % (leg_area, leg_Iy, leg_Iz, leg_J))
    w('  <bs:section name="nasmyth_girder" area="%.6g" iy="%.6g" iz="%.6g" j="%.6g" shear_y="0.4" shear_z="0.4"/>'
      % (n_area, n_Iy_vertical, n_Iz_horizontal, n_J))

    if flexible:
        write_bus_superelement(w, p, bus, legs)

    kx, ky, kz = p["bearing_kx"], p["bearing_ky"], p["bearing_kz"]
    zeta = p["structure_damping_ratio"]
    fd = p["damping_frequency_hz"]
    w("  <!-- Azimuth-structure towers and elevation bearings, lumped at the elevation axis. -->")
    w('  <bs:compliance joint="el_bearing_support" stiffness="%.6g %.6g %.6g %.6g %.6g %.6g"'
      % (kx, ky, kz, p["bearing_krx"], p["bearing_kry"], p["bearing_krz"]))
    w('                 damping_ratio="%.4g" damping_frequency="%.4g"/>' % (zeta, fd))
    w("  <!-- Isostatic BUS interface (three bipods), in the BUS frame: x = optical axis. -->")
    w('  <bs:compliance joint="bus_mount" stiffness="%.6g %.6g %.6g %.6g %.6g %.6g"'
      % (p["bus_k_axial"], p["bus_k_lateral"], p["bus_k_lateral"], p["bus_k_twist"], p["bus_k_tilt"], p["bus_k_tilt"]))
    w('                 damping_ratio="%.4g" damping_frequency="%.4g"/>' % (zeta, fd))

    # Quadrupod.
    w("  <!-- Quadrupod: four steel tube legs from the BUS to the M2 unit. The first leg is the tree")
    w("       parent of the M2 unit; the other three close the loop compliantly. -->")
    for k, (foot, top) in enumerate(legs):
        name = "leg_%d" % (k + 1)
        child = "m2_unit"
        w('  <bs:beam name="%s" parent="bus" child="%s" segments="%d" section="leg_tube" material="structural_steel">'
          % (name, child, p["leg_segments"]))
        up = (1.0, 0.0, 0.0)  # section z axis towards the sky (beam-local)
        w('    <line start="%s" end="%s" up="%s"/>' % (fmt(foot), fmt(top), fmt(up)))
        w('    <added_mass per_length="%.6g"/>' % p["leg_added_mass"])
        w('    <damping ratio="%.4g" frequency="%.4g"/>' % (p["beam_damping_ratio"], fd))
        if k == 0:
            # M2 unit frame (origin at the M2 vertex, BUS axes) in the beam end frame.
            R = frame_from_line(foot, top, up)
            Rt = transpose(R)
            p_E = matvec(Rt, sub(m2_vertex, top))
            rpy = rpy_from_matrix(Rt)
            w('    <child_origin xyz="%s" rpy="%s"/>' % (fmt(p_E), fmt(rpy)))
        w("  </bs:beam>")

    # Nasmyth platforms.
    w("  <!-- Nasmyth platforms: box girders cantilevered forward from the towers beside the elevation")
    w("       bearings (rooted on the tower tops, el_bearings, so that the cabins and the receiver move")
    w("       with the bearings when the towers sway), each carrying an instrument cabin at the Nasmyth focus. -->")
    zn = p["nasmyth_z"] - p["track_height"]
    # The line in the parent's frame (el_bearings: the A frame shifted up to the EL axis).
    npar = p["nasmyth_parent"]
    if npar not in ("el_bearings", "az_structure"):
        raise SystemExit("nasmyth_parent must be el_bearings or az_structure, got %r" % npar)
    zn_par = zn - (z_el if npar == "el_bearings" else 0.0)
    for side, sgn in (("a", 1.0), ("b", -1.0)):
        root = (p["nasmyth_root_x"], sgn * p["nasmyth_y"], zn_par)
        end = (p["nasmyth_root_x"] + n_len, sgn * p["nasmyth_y"], zn_par)
        # Beam frame: x along the platform, z up; iz is the horizontal (lateral) bending.
        R = frame_from_line(root, end, (0, 0, 1))
        Rt = transpose(R)  # child (cabin) frame = azimuth-structure axes
        rpy = rpy_from_matrix(Rt)
        w('  <bs:beam name="nasmyth_platform_%s" parent="%s" child="nasmyth_cabin_%s" segments="%d"'
          ' section="nasmyth_girder" material="structural_steel">' % (side, npar, side, p["nasmyth_segments"]))
        w('    <line start="%s" end="%s" up="0 0 1"/>' % (fmt(root), fmt(end)))
        w('    <damping ratio="%.4g" frequency="%.4g"/>' % (p["beam_damping_ratio"], fd))
        w('    <child_origin xyz="0 0 0" rpy="%s"/>' % fmt(rpy))
        w("  </bs:beam>")

    # Drives.
    k_az, k_el = p["az_drive_stiffness"], p["el_drive_stiffness"]
    w("  <!-- Two-mass drives, load-side units: reflected motor inertia, drive stiffness, damping. -->")
    w('  <bs:drive joint="az" axis="az" motor_inertia="%.6g" stiffness="%.6g" damping="%.6g" torque_limit="%.6g"'
      % (frac * I_az, k_az, drive_damping(k_az, I_az), p["torque_margin"] * I_az * acc_az))
    w('             acceleration_limit="%.10g"/>' % math.radians(p["az_acc_deg_s2"]))
    w('  <bs:encoder joint="az" side="load"/>')
    w('  <bs:drive joint="el" axis="el" motor_inertia="%.6g" stiffness="%.6g" damping="%.6g" torque_limit="%.6g"'
      % (frac * I_el, k_el, drive_damping(k_el, I_el), p["torque_margin"] * I_el * acc_el))
    w('             acceleration_limit="%.10g"/>' % math.radians(p["el_acc_deg_s2"]))
    w('  <bs:encoder joint="el" side="load"/>')

    # Aerodynamics (docs/wind-loads.md; values and sources in models/atlast50/README.md, "Aerodynamic coefficients").
    w("  <!-- Aerodynamic coefficients. Dish: solid paraboloid, coefficients against the angle between the")
    w("       wind and the dish axis (0 = wind into the aperture), reference area pi D^2/4, length D, moments")
    w("       about the vertex; representative of the wind-tunnel trends for f/D 0.3-0.4 reflectors. -->")
    dish_angles = "0 30 60 90 120 150 180"
    dish_cx = "-1.45 -1.30 -0.85 0.10 0.75 1.10 1.20"
    dish_cn = "0 0.25 0.45 0.35 0.30 0.20 0"
    dish_cm = "0 0.06 0.12 0.05 -0.06 -0.05 0"
    dish_points = ' superelement="bus" outputs="%s"' % p["dish_load_outputs"] if p["dish_load"] == "surface" else ""
    w('  <bs:aero link="bus" model="dish" area="%.6g" length="%.6g"%s><origin xyz="0 0 0"/>'
      % (math.pi * R1 * R1, 2 * R1, dish_points))
    w('    <coefficients angle_deg="%s" cx="%s" cn="%s" cm="%s"/></bs:aero>' % (dish_angles, dish_cx, dish_cn, dish_cm))
    w('  <bs:aero link="m2_unit" model="dish" area="%.6g" length="%.6g"><origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>'
      % (math.pi * (p["m2_diameter"] / 2) ** 2, p["m2_diameter"]))
    w('    <coefficients angle_deg="%s" cx="%s" cn="%s" cm="%s"/></bs:aero>' % (dish_angles, dish_cx, dish_cn, dish_cm))
    w("  <!-- Quadrupod legs: cross-flow drag of the blade girders (mean of broadside and edge-on). -->")
    for k in range(4):
        w('  <bs:aero beam="leg_%d" model="member" width="0.7" cd="1.6"/>' % (k + 1))
    w("  <!-- Steel structures: isotropic drag on the solid-equivalent area (lattice solidity ~0.35). -->")
    w('  <bs:aero link="az_structure" model="drag" area="420" cd="1.6"><origin xyz="0 0 12"/></bs:aero>')
    w('  <bs:aero link="el_structure" model="drag" area="250" cd="1.5"><origin xyz="-2 0 0"/></bs:aero>')
    w('  <bs:aero link="counterweight" model="drag" area="90" cd="1.1"/>')
    w("  <!-- Nasmyth cabins: boxes, body-axis coefficients against the wind direction. -->")
    box_angles = "0 45 90 135 180 225 270 315 360"
    cxs = " ".join("%.4g" % (-1.10 * math.cos(math.radians(a))) for a in range(0, 361, 45))
    cys = " ".join("%.4g" % (-1.05 * math.sin(math.radians(a))) for a in range(0, 361, 45))
    zeros = " ".join("0" for _ in range(9))
    for side in ("a", "b"):
        w('  <bs:aero link="nasmyth_cabin_%s" model="bluff" area="45" length="8"><origin xyz="1 0 3"/>' % side)
        w('    <coefficients angle_deg="%s" cx="%s" cy="%s" cz="%s" cmx="%s" cmy="%s" cmz="%s"/></bs:aero>'
          % (box_angles, cxs, cys, zeros, zeros, zeros, zeros))

    # Optics: M1 vertex on the BUS (BUS x = optical axis -> vertex frame z),
    # M2 vertex on the M2 unit facing M1, M3 at the axis centre folding to +y,
    # receiver at the Nasmyth focus on cabin A.
    w("  <!-- Ritchey-Chretien optics, f1 = %.4g m, m = %.4g, spacing %.6g m, K1 = %.6g, K2 = %.6g." % (f1, m, d, K1, K2))
    w("       Vertex frames: +z along the mirror's axis (M1: towards the sky; M2: towards M1). -->")
    w('  <bs:optics spacing="%.10g">' % d)
    if flexible:
        w('    <m1 link="bus" focal_length="%.10g" conic="%.8g" diameter="%.6g"><origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>'
          % (f1, K1, p["m1_diameter"]))
        w("      <!-- M1 follows the BUS's surface points: best-fit paraboloid (docs/pointing.md, \"Deformed M1\"). -->")
        w('      <surface superelement="bus" outputs="m1_*" weighting="area"/></m1>')
    else:
        w('    <m1 link="bus" focal_length="%.10g" conic="%.8g" diameter="%.6g"><origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/></m1>'
          % (f1, K1, p["m1_diameter"]))
    w('    <m2 link="m2_unit" conic="%.8g" diameter="%.6g"><origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/></m2>'
      % (K2, p["m2_diameter"]))
    # M3 frame on the EL structure at the axis centre; z = mirror normal (x+y)/sqrt2.
    n = unit((1.0, 1.0, 0.0))
    zax = n
    xax = unit(cross((0.0, 0.0, 1.0), zax))
    yax = cross(zax, xax)
    R3 = ((xax[0], yax[0], zax[0]), (xax[1], yax[1], zax[1]), (xax[2], yax[2], zax[2]))
    w('    <fold link="el_structure"><origin xyz="0 0 0" rpy="%s"/></fold>' % fmt(rpy_from_matrix(R3)))
    # Receiver: focus at y = nasmyth_focus_y on the EL axis, in cabin A coordinates.
    cab_origin = (p["nasmyth_root_x"] + n_len, p["nasmyth_y"], zn)
    rec = sub((0.0, p["nasmyth_focus_y"], z_el), cab_origin)
    w('    <receiver link="nasmyth_cabin_a"><origin xyz="%s"/></receiver>' % fmt(rec))
    w("  </bs:optics>")
    w("</robot>")

    os.makedirs(os.path.join(outdir, "meshes"), exist_ok=True)
    with open(os.path.join(outdir, model_name(outdir) + ".urdf"), "w") as fh:
        fh.write("\n".join(out) + "\n")

    write_meshes(p, outdir, d, f1, R1, legs, cw_x)
    summary = dict(spacing=d, K1=K1, K2=K2, m2_to_focus=s2, counterweight_mass=m_cw, leg_mass=leg_mass,
                   leg_length=leg_len, nasmyth_girder_mass=n_mass, I_az_estimate=I_az, I_el_estimate=I_el,
                   leg_Iy=leg_Iy, leg_Iz=leg_Iz, nasmyth_Iz=n_Iz_horizontal, counterweight_z=cw_z)
    if flexible:
        summary.update(bus_superelement_mass=bus["mass"], bus_superelement_inertia_axis=bus["I_axis"],
                       bus_superelement_inertia_diameter=bus["I_diameter"], bus_chord_steel_mass=bus["steel"],
                       bus_nonstructural_per_length=bus["added"], bus_superelement_com_x=bus["com_S"][2],
                       bus_fe_nodes=len(bus["nodes"]) + 1, bus_fe_elements=len(bus["elements"]),
                       bus_sections={k: dict(zip(("area", "iy", "iz", "j"), v)) for k, v in bus["cards"].items()})
    with open(os.path.join(outdir, "derived.json"), "w") as fh:
        json.dump(summary, fh, indent=2, sort_keys=True)
        fh.write("\n")
    return summary


def truss_section(chord_area, depth, width):
    """Beam properties of a truss girder (engineering estimates, README "The
    flexible BUS"): two chords of area Ac at depth h carry the bending that
    moves the surface along the dish axis, Iy = 2 Ac (h/2)^2; the lateral
    bracing to a width w makes half the chord area effective across it,
    Iz = Ac w^2 / 4; torsion as a closed box h x w whose four walls are
    equivalent to a thickness of Ac/4 each (Bredt: J = 4 (h w)^2 t / (2 (h + w)))."""
    area = 2.0 * chord_area
    iy = chord_area * depth ** 2 / 2.0
    iz = chord_area * width ** 2 / 4.0
    j = 4.0 * (depth * width) ** 2 * (chord_area / 4.0) / (2.0 * (depth + width))   # Bredt, four-chord box
    return area, iy, iz, j


# The hub cone's spokes: steel stiffness, and (nearly) no mass of their own,
# which is the hub link's (m_bus_hub).
HUB_CONE_DENSITY = 1.0


def bus_fe(p, f1, legs):
    """The backup structure's FE mesh (in the superelement frame S: z = optical
    axis, origin at the M1 vertex): nodes on the M1 paraboloid at the rib/hoop
    crossings (the panel support points), radial ribs and hoops of named truss
    sections, stiff spokes from the support ring to the interface node (the
    hub cone's apex at the mount). Returns the mesh, the non-structural mass
    per length that makes the superelement weigh m_bus - m_bus_hub, and its
    mass centre (exact for the consistent mass: each element's mass at its
    midpoint)."""
    nr = int(p["bus_ribs"])
    radii = list(p["bus_ring_radii"])
    m_se = p["m_bus"] - p["m_bus_hub"]
    ac = p["bus_rib_chord_area"]
    h_in, h_mid, h_out = p["bus_rib_depth"]

    def z(r):
        return r * r / (4.0 * f1)

    nodes = {}
    for a in range(nr):
        phi = 2.0 * math.pi * a / nr
        for k, r in enumerate(radii):
            nodes["n%d_%d" % (a, k)] = (r * math.cos(phi), r * math.sin(phi), z(r))
    cards = {
        "bus_rib_inner": truss_section(ac, h_in, p["bus_rib_width"]),
        "bus_rib_middle": truss_section(ac, h_mid, p["bus_rib_width"]),
        "bus_rib_outer": truss_section(ac, h_out, p["bus_rib_width"]),
        "bus_hoop": truss_section(p["bus_hoop_chord_area"], p["bus_hoop_depth"], p["bus_hoop_width"]),
        # Hub cone spokes: a stiff shell cut into 24 sectors.
        "bus_hub_spoke": tuple(p.get("bus_spoke_props", (2.0, 5.0, 5.0, 5.0))),
    }
    elements = []   # (name, from, to, card)
    if p["bus_support_radius"] not in radii:
        raise SystemExit("bus_support_radius %g must be one of bus_ring_radii" % p["bus_support_radius"])
    ks = radii.index(p["bus_support_radius"])
    hub = (0.0, 0.0, -p["bus_hub_depth"])
    for a in range(nr):
        elements.append(("spoke_%d" % a, "hub", "n%d_%d" % (a, ks), "bus_hub_spoke"))
        for k in range(1, len(radii)):
            rmid = 0.5 * (radii[k - 1] + radii[k])
            card = "bus_rib_inner" if rmid < 10.0 else ("bus_rib_middle" if rmid < 17.0 else "bus_rib_outer")
            elements.append(("rib_%d_%d" % (a, k), "n%d_%d" % (a, k - 1), "n%d_%d" % (a, k), card))
        for k in range(len(radii)):
            elements.append(("hoop_%d_%d" % (a, k), "n%d_%d" % (a, k), "n%d_%d" % ((a + 1) % nr, k), "bus_hoop"))
    pos = dict(nodes)
    pos["hub"] = hub
    steel = 0.0
    length = 0.0
    for name, n0, n1, card in elements:
        L = norm(sub(pos[n1], pos[n0]))
        if card != "bus_hub_spoke":
            steel += STEEL["density"] * cards[card][0] * L
            length += L
        else:
            steel += HUB_CONE_DENSITY * cards[card][0] * L
    added = (m_se - steel) / length
    if added < 0:
        raise SystemExit("BUS steel (%.0f t) exceeds m_bus - m_bus_hub (%.0f t)" % (steel / 1e3, m_se / 1e3))
    rods = []   # (mass, midpoint in S, unit direction, length)
    for name, n0, n1, card in elements:
        L = norm(sub(pos[n1], pos[n0]))
        rho = HUB_CONE_DENSITY if card == "bus_hub_spoke" else STEEL["density"]
        me = (rho * cards[card][0] + (0.0 if card == "bus_hub_spoke" else added)) * L
        rods.append((me, scale(add(pos[n0], pos[n1]), 0.5), unit(sub(pos[n1], pos[n0])), L))
    com = scale(tuple(sum(mm * c[i] for mm, c, _, _ in rods) for i in range(3)), 1.0 / m_se)
    # Central inertia in S axes: each element a uniform rod (m L^2 / 12 across
    # it) at its midpoint.
    I = [[0.0] * 3 for _ in range(3)]
    for mm, c, e, L in rods:
        r = sub(c, com)
        for i in range(3):
            for j in range(3):
                delta = 1.0 if i == j else 0.0
                I[i][j] += mm * L * L / 12.0 * (delta - e[i] * e[j]) + mm * (dot(r, r) * delta - r[i] * r[j])
    # S -> BUS axes: BUS x = S z, BUS y = S y, BUS z = -S x (principal moments
    # of the axisymmetric mesh: about the axis, and about a diameter).
    return dict(nodes=nodes, hub=hub, elements=elements, cards=cards, added=added, steel=steel, mass=m_se,
                com_S=com, radii=radii, nr=nr, I_axis=I[2][2], I_diameter=0.5 * (I[0][0] + I[1][1]))


def write_bus_superelement(w, p, fe, legs):
    """The BUS as an inline Craig-Bampton superelement on the hub link "bus"
    (the mesh of bus_fe), with the M1 surface points as outputs m1_<rib>_<ring>
    and the quadrupod feet as outputs (the legs themselves are rooted on the hub
    link: a superelement has one interface)."""
    nodes, hub, elements, cards, added, steel = fe["nodes"], fe["hub"], fe["elements"], fe["cards"], fe["added"], fe["steel"]
    m_se, radii, nr = fe["mass"], fe["radii"], fe["nr"]
    w("  <!-- The backup structure (BUS): radial rib trusses and hoops on the M1 paraboloid, reduced by")
    w("       Craig-Bampton when the model is loaded (docs/model-format.md, bs:superelement). Sections are")
    w("       truss estimates (models/atlast50/README.md, \"The flexible BUS\"); the panels, actuators and")
    w("       secondary steel (%.0f t of the BUS's %.0f t) are the ribs' and hoops' non-structural mass." % ((m_se - steel) / 1e3, m_se / 1e3))
    w("       What-if: --set 'bs:section[bus_rib_outer]@iy=...' changes every outer rib bay. -->")
    for card in ("bus_rib_inner", "bus_rib_middle", "bus_rib_outer", "bus_hoop", "bus_hub_spoke"):
        A, iy, iz, j = cards[card]
        w('  <bs:section name="%s" area="%.6g" iy="%.6g" iz="%.6g" j="%.6g" shear_y="%s" shear_z="%s"/>'
          % (card, A, iy, iz, j, "0" if card == "bus_hub_spoke" else "0.3", "0" if card == "bus_hub_spoke" else "0.3"))
    w('  <bs:material name="bus_hub_cone" young="%.4g" shear="%.4g" density="%.4g"/>   <!-- mass: the hub link -->'
      % (STEEL["young"], STEEL["shear"], HUB_CONE_DENSITY))
    w('  <bs:superelement name="bus" link="bus">')
    w('    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>   <!-- S: z = optical axis, origin at the M1 vertex -->')
    w('    <interface node="hub"/>')
    w('    <modes count="%d" cutoff="%.6g"/>' % (p["bus_modes"], p["bus_cutoff_hz"]))
    w('    <damping ratio="%.4g"/>' % p["bus_damping_ratio"])
    w('    <node name="hub" xyz="%s"/>' % fmt(hub))
    for a in range(nr):
        for k in range(len(radii)):
            w('    <node name="n%d_%d" xyz="%s"/>' % (a, k, fmt(nodes["n%d_%d" % (a, k)])))
    for name, n0, n1, card in elements:
        extra = "" if card == "bus_hub_spoke" else '<added_mass per_length="%.6g"/>' % added
        mat = "bus_hub_cone" if card == "bus_hub_spoke" else "structural_steel"
        w('    <beam name="%s" from="%s" to="%s" up="0 0 1" section="%s" material="%s">%s</beam>'
          % (name, n0, n1, card, mat, extra))
    for a in range(nr):
        for k in range(len(radii)):
            w('    <output name="m1_%d_%d" node="n%d_%d"/>' % (a, k, a, k))
    # Quadrupod feet (outputs only: the legs are rooted on the hub link, see README).
    for i in range(4):
        # BUS (y, z) = (r sin phi_S, -r cos phi_S): S is the BUS frame turned 90 deg about y.
        phi = math.degrees(math.atan2(legs[i][0][1], -legs[i][0][2])) % 360.0
        a = int(round(phi / (360.0 / nr))) % nr
        k = min(range(len(radii)), key=lambda kk: abs(radii[kk] - p["leg_base_radius"]))
        w('    <output name="quadrupod_foot_%d" node="n%d_%d"/>' % (i + 1, a, k))
    w("  </bs:superelement>")


def write_meshes(p, outdir, d, f1, R1, legs, cw_x):
    md = os.path.join(outdir, "meshes")
    z_el = p["el_axis_height"] - p["track_height"]
    by = p["bearing_y"]

    # Site: pier ring and track (site frame; the track top at track_height).
    s = Mesh()
    s.material("concrete")
    s.cylinder((0, 0, p["track_height"] / 2 - 0.1), (0, 0, 1), 16.0, p["track_height"] - 0.2, 64, r_inner=12.0)
    s.cylinder((0, 0, p["track_height"] / 2), (0, 0, 1), 5.0, p["track_height"], 32)
    s.material("steel_dark")
    s.cylinder((0, 0, p["track_height"] - 0.1), (0, 0, 1), 15.0, 0.2, 96, r_inner=14.2)
    s.write(os.path.join(md, "site.obj"), MATERIALS)

    # Azimuth structure: base frame on bogies, two towers (A-frames) to the bearings.
    a = Mesh()
    a.material("paint_white")
    for ang in range(0, 360, 45):
        t = math.radians(ang)
        a.box((14.6 * math.cos(t), 14.6 * math.sin(t), 0.8), (3.0, 2.0, 1.6),
              ((math.cos(t), -math.sin(t), 0), (math.sin(t), math.cos(t), 0), (0, 0, 1)))
    a.box((0, 0, 2.3), (28, 30, 1.6))
    a.material("steel")
    for sy in (1, -1):
        top = (0, sy * by, z_el - 1.5)
        for fx in (-11.0, 11.0):
            a.strut((fx, sy * (by + 2.0), 3.0), top, 1.6)
        a.strut((-11.0, sy * (by + 2.0), 3.0), (11.0, sy * (by + 2.0), 3.0), 1.4)
        a.strut((-7.0, sy * (by + 1.5), 12.0), (7.0, sy * (by + 1.5), 12.0), 1.0)
        a.box((0, sy * (by + 0.5), z_el - 1.5), (4.0, 3.0, 2.0))
        # Nasmyth platform root frame on the tower side.
        zn = p["nasmyth_z"] - p["track_height"]
        yr = sy * p["nasmyth_y"]
        a.strut((p["nasmyth_root_x"], sy * (by + 1.5), zn), (p["nasmyth_root_x"], yr, zn), 1.6, 2.0)
        a.strut((p["nasmyth_root_x"], yr, zn), (p["nasmyth_root_x"], sy * (by + 2.0), 3.0), 1.2)
    # Stairs tower and cable wrap, for scale.
    a.material("accent")
    a.box((-12.0, 0.0, 6.0), (3.0, 3.0, 7.0))
    a.material("steel_dark")
    a.cylinder((0, 0, 4.0), (0, 0, 1), 3.0, 3.4, 32)
    a.write(os.path.join(md, "az_structure.obj"), MATERIALS)

    # Elevation bearings (housings around the axis at y = +-by).
    e = Mesh()
    e.material("steel_dark")
    for sy in (1, -1):
        e.cylinder((0, sy * by, 0), (0, 1, 0), 2.0, 2.5, 32, r_inner=0.9)
    e.write(os.path.join(md, "el_bearings.obj"), MATERIALS)

    # Elevation structure: two rocker wheel sectors, cross girders, cradle.
    r = Mesh()
    r.material("paint_white")
    R_wheel = 14.0
    for sy in (1, -1):
        y = sy * (by - 2.0)
        pts = []
        for i in range(13):
            t = math.radians(180 + 90 * i / 12.0)   # from -x round to -z (behind and below the axis at EL 0)
            pts.append((R_wheel * math.cos(t), y, R_wheel * math.sin(t)))
        for i in range(12):
            r.strut(pts[i], pts[i + 1], 1.4, 2.2)
        r.strut((0, y, 0), pts[0], 1.2)
        r.strut((0, y, 0), pts[6], 1.2)
        r.strut((0, y, 0), pts[12], 1.2)
        r.strut((0, y, 0), (p["m1_vertex_x"] - 1.0, y * 0.7, 8.0), 1.2)
        r.strut((0, y, 0), (p["m1_vertex_x"] - 1.0, y * 0.7, -8.0), 1.2)
    r.material("steel")
    r.strut((0, -(by - 2.0), 0), (0, by - 2.0, 0), 1.8)
    r.strut((-R_wheel, -(by - 2.0), 0), (-R_wheel, by - 2.0, 0), 1.2)
    r.strut((0, -(by - 2.0), -R_wheel), (0, by - 2.0, -R_wheel), 1.2)
    # Cradle under the BUS.
    for zz in (-8.0, 8.0):
        r.strut((p["m1_vertex_x"] - 1.0, -(by - 2.0) * 0.7, zz), (p["m1_vertex_x"] - 1.0, (by - 2.0) * 0.7, zz), 1.0)
    r.material("steel_dark")
    r.box((-1.5, 0, 0), (3.0, 3.0, 3.0))  # M3 tower housing
    r.write(os.path.join(md, "el_structure.obj"), MATERIALS)

    c = Mesh()
    c.material("counterweight")
    c.box((0, 0, 0), (5.0, 18.0, 5.0))
    c.write(os.path.join(md, "counterweight.obj"), MATERIALS)

    # BUS with M1 (vertex frame: x = optical axis). Panel surface and the back truss.
    bus = Mesh()
    bus.material("panels")
    bus.surface(lambda rr: rr * rr / (4 * f1), 16, 96, 3.0, R1)
    bus.material("steel_dark")
    bus.surface(lambda rr: rr * rr / (4 * f1) - 0.15, 16, 96, 3.0, R1, flip=True)
    bus.material("steel")
    # Back truss: radial ribs and hoops behind the surface.
    for k in range(24):
        t = 2 * math.pi * k / 24
        for i in range(6):
            r0, r1 = 3.0 + (R1 - 3.0) * i / 6, 3.0 + (R1 - 3.0) * (i + 1) / 6
            depth = lambda rr: 3.5 * (1 - (rr - 3.0) / (R1 - 3.0)) + 0.6
            p0 = (r0 * r0 / (4 * f1) - depth(r0), r0 * math.cos(t), r0 * math.sin(t))
            p1 = (r1 * r1 / (4 * f1) - depth(r1), r1 * math.cos(t), r1 * math.sin(t))
            bus.strut(p0, p1, 0.35)
    for rr in (8.0, 14.0, 20.0, R1 - 0.3):
        n = 48
        for k in range(n):
            t0, t1 = 2 * math.pi * k / n, 2 * math.pi * (k + 1) / n
            x = rr * rr / (4 * f1) - (3.5 * (1 - (rr - 3.0) / (R1 - 3.0)) + 0.6)
            bus.strut((x, rr * math.cos(t0), rr * math.sin(t0)), (x, rr * math.cos(t1), rr * math.sin(t1)), 0.3)
    bus.material("steel_dark")
    bus.cylinder((-2.5, 0, 0), (1, 0, 0), 3.0, 5.0, 32, r_inner=1.2)   # central hub around the beam hole
    bus.write(os.path.join(md, "bus.obj"), MATERIALS)

    # M2 unit (frame at the M2 vertex, BUS axes): convex mirror facing -x, housing behind.
    m2 = Mesh()
    r2 = p["m2_diameter"] / 2
    Rc = 2 * (p["magnification"] * (f1 - d)) * (f1 - d) / (p["magnification"] * (f1 - d) - (f1 - d))
    m2.material("mirror")
    m2.surface(lambda rr: rr * rr / (2 * Rc), 8, 64, 0.0001, r2, flip=True)
    m2.material("steel_dark")
    m2.surface(lambda rr: rr * rr / (2 * Rc) + 0.3, 8, 64, 0.0001, r2)
    m2.material("steel")
    m2.cylinder((1.0, 0, 0), (1, 0, 0), r2 * 0.95, 1.2, 48, r_inner=r2 * 0.75)
    m2.cylinder((1.8, 0, 0), (1, 0, 0), 2.0, 1.6, 24)
    m2.write(os.path.join(md, "m2_unit.obj"), MATERIALS)

    for side, sgn in (("a", 1.0), ("b", -1.0)):
        cab = Mesh()
        cab.material("cabin")
        cab.box((1.0, 0.0, 3.0), (8.0, 7.0, 6.0))
        cab.material("steel_dark")
        cab.box((1.0, 0.0, -0.05), (8.6, 7.6, 0.3))
        cab.material("accent")
        cab.box((5.05, 0.0, 2.0), (0.1, 1.2, 2.2))
        cab.cylinder((1.0, -sgn * 3.6, 1.5), (0, 1, 0), 0.8, 0.4, 24)   # beam port towards the bearing
        cab.write(os.path.join(md, "nasmyth_cabin_%s.obj" % side), MATERIALS)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--params", help="JSON file of parameter overrides (e.g. the calibrated stiffnesses)")
    ap.add_argument("--out", default=os.path.join(here, "..", "models", "atlast50"))
    args = ap.parse_args()
    p = dict(DEFAULTS)
    params_file = args.params or os.path.join(args.out, "calibration.json")
    if os.path.exists(params_file):
        with open(params_file) as fh:
            cal = json.load(fh)
        p.update(cal.get("settings", {}))      # model choices kept with the calibration (e.g. bus_model)
        p.update(cal.get("parameters", cal))
    s = build(p, args.out)
    print("wrote %s (spacing %.4f m, counterweight %.1f t)" % (os.path.join(args.out, model_name(args.out) + ".urdf"), s["spacing"],
                                                             s["counterweight_mass"] / 1e3))


if __name__ == "__main__":
    main()
