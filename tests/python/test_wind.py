"""wind.synth, wind.read and wind.blocks against `boresight wind synth` / `wind blocks`."""
import json

import numpy
import pytest

import boresight
from conftest import ROOT, run_cli

WIND_FILES = sorted((ROOT / "data" / "wind").glob("*.dat"))
# The CSV of `wind synth` has 10 significant digits per velocity and 6 decimals per time.
CSV_RTOL = 1e-9
CSV_TIME_ATOL = 1e-6


def test_synth_equals_cli_csv(tmp_path):
    w = boresight.wind.synth(9, 60, rate_hz=20, seed=7)
    csv = tmp_path / "w.csv"
    run_cli("wind", "synth", "--speed", 9, "--duration", 60, "--rate", 20, "--seed", 7, "--out", csv)
    lines = csv.read_text().splitlines()
    comments = [l[1:].strip() for l in lines if l.startswith("#")]
    for d in w["description"]:
        assert d in comments
    data = numpy.loadtxt([l for l in lines if not l.startswith("#")][1:], delimiter=",")
    assert data.shape == (len(w["t"]), 4) == (1200, 4)
    numpy.testing.assert_allclose(data[:, 0], w["t"], rtol=0, atol=CSV_TIME_ATOL)
    for i, c in enumerate("uvw", start=1):
        numpy.testing.assert_allclose(data[:, i], w[c], rtol=CSV_RTOL, atol=1e-12)


def test_synth_rms_speed_is_exact_and_seeded():
    w = boresight.wind.synth(12, 100, seed=3)
    assert abs(numpy.sqrt(numpy.mean(w["u"] ** 2 + w["v"] ** 2)) - 12) < 1e-12 * 12
    assert w["rate_hz"] == 20 and w["t"][1] == 1 / 20
    again = boresight.wind.synth(12, 100, seed=3)
    other = boresight.wind.synth(12, 100, seed=4)
    assert numpy.array_equal(w["u"], again["u"]) and not numpy.array_equal(w["u"], other["u"])


def test_synth_bad_option_is_input_error():
    with pytest.raises(boresight.InputError):
        boresight.wind.synth(-1, 10)
    with pytest.raises(boresight.InputError) as e:
        boresight.wind.synth(5, 10, spectrum="gusty")
    assert e.value.where == "spectrum"


def test_blocks_equal_cli():
    assert len(WIND_FILES) == 2
    cat = boresight.wind.blocks(WIND_FILES, block_s=300)
    ref = json.loads(run_cli("wind", "blocks", *WIND_FILES, "--block-s", 300, "--json", "-").stdout)
    assert cat["blocks"] == ref["blocks"]
    assert cat["classes"] == ref["classes"]
    assert cat["sources"] == ref["sources"]
    assert len(cat["blocks"]) == 6


def test_read_measured_files():
    s = boresight.wind.read(WIND_FILES)
    assert s["rate_hz"] == 20
    assert len(s["t"]) == len(s["u"]) == 2 * 15 * 60 * 20
    valid = numpy.isfinite(s["u"]) & numpy.isfinite(s["v"])
    rms = numpy.sqrt(numpy.mean(s["u"][valid] ** 2 + s["v"][valid] ** 2))
    whole = boresight.wind.blocks(WIND_FILES, block_s=1800)["blocks"][0]
    assert abs(rms - whole["rms_speed_ms"]) < 1e-9 * rms


def test_missing_wind_file_names_it(tmp_path):
    with pytest.raises(boresight.InputError) as e:
        boresight.wind.blocks(tmp_path / "none.dat")
    assert str(tmp_path / "none.dat") in str(e.value)
