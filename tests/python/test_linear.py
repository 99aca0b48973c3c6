"""margins, bode and linearize against the CLI and against each other."""
import json
import math

import numpy
import pytest

import boresight
from conftest import MINI, MINI_CONTROL, cli_json, run_cli

ELEVATIONS = [30, 60]
# L(e^{jwT}) from the exported (A, B, C, D) by a direct solve vs the library's
# frequency responder (an independent evaluation of the same model).
RESPONSE_RTOL = 1e-6
# |T| at the lowest frequency of the grid: the closed position loop tracks (integral action).
LOW_FREQUENCY_TRACKING_TOL = 1e-2


def test_margins_equal_cli(tmp_path):
    mine = boresight.margins(MINI, elevations=ELEVATIONS)
    run_cli("margins", MINI, "--elevations", ",".join(map(str, ELEVATIONS)), "--json", tmp_path / "m.json")
    ref = json.loads((tmp_path / "m.json").read_text())  # stdout has the markdown table too
    assert len(mine) == len(ref) == 2 * len(ELEVATIONS)
    for a, b in zip(mine, ref):
        for key, value in b.items():
            if isinstance(value, str) and value in ("inf", "nan", "-inf"):
                assert math.isinf(a[key]) if "inf" in value else math.isnan(a[key])
            else:
                assert a[key] == value, key
    assert [r["axis"] for r in mine] == ["az"] * len(ELEVATIONS) + ["el"] * len(ELEVATIONS)


def test_margins_accepts_a_model_and_explicit_control():
    m = boresight.load_model(MINI)
    assert boresight.margins(m, control=MINI_CONTROL, elevations=[45]) == \
        boresight.margins(MINI, elevations=[45])


def test_bode_matches_margins_and_tracks():
    b = boresight.bode(MINI, "el", 60)
    f, L, T = b["frequency_hz"], b["open_loop"], b["closed_loop"]
    assert f.dtype == numpy.float64 and L.dtype == numpy.complex128
    assert f.shape == L.shape == T.shape
    assert numpy.all(numpy.diff(f) > 0)
    m = [r for r in boresight.margins(MINI, elevations=[60]) if r["axis"] == "el"][0]
    assert b["margins"]["phase_margin_deg"] == m["phase_margin_deg"]
    assert b["margins"]["bandwidth_hz"] == m["bandwidth_hz"]
    assert abs(abs(T[0]) - 1) < LOW_FREQUENCY_TRACKING_TOL
    # Unity feedback: T = L / (1 + L) for the broken position loop.
    numpy.testing.assert_allclose(T, L / (1 + L), rtol=RESPONSE_RTOL)


def test_bode_axis_is_checked():
    with pytest.raises(boresight.InputError) as e:
        boresight.bode(MINI, "x", 60)
    assert e.value.where == "axis"


def test_linearize_equals_cli_and_bode(tmp_path):
    lm = boresight.linearize(MINI, "el", 60, loop="open")
    ref = cli_json("linearize", MINI, "--axis", "el", "--elevation", 60, "--loop", "open")
    A, B, C, D, dt = lm
    for name, x in zip("ABCD", (A, B, C, D)):
        assert numpy.array_equal(x, numpy.array(ref[name], dtype=float)), name
    assert dt == ref["dt"] and lm.input == ref["input"] and lm.output == ref["output"]
    # Its frequency response is the open loop of bode().
    b = boresight.bode(MINI, "el", 60)
    n = A.shape[0]
    for f, L in list(zip(b["frequency_hz"], b["open_loop"]))[::100]:
        z = numpy.exp(2j * math.pi * f * dt)
        H = C @ numpy.linalg.solve(z * numpy.eye(n) - A, B) + D
        assert abs(H[0, 0] - L) <= RESPONSE_RTOL * abs(L)


def test_linearize_closed_loop():
    lm = boresight.linearize(MINI, "az", 45, loop="closed")
    assert lm.input == "az.command" and lm.output == "az.encoder"
    # Stable and with unit static gain (the position loop has integral action).
    assert max(abs(numpy.linalg.eigvals(lm.A))) < 1
    dc = lm.C @ numpy.linalg.solve(numpy.eye(lm.A.shape[0]) - lm.A, lm.B) + lm.D
    assert abs(dc[0, 0] - 1) < 1e-6
