"""load_model, the model's attributes, modes, and the errors (InputError with file/where/reason)."""
import math
import xml.etree.ElementTree as ET

import numpy
import pytest

import boresight
from conftest import MINI, cli_json

# Modes: the module calls the CLI's library function; the JSON of `boresight modes`
# has the frequencies with round-trip precision, so they agree exactly.
MODE_COUNT = 6
# Each motor rotor is a 1 kg body on the axis (src/model/builder.cpp: only its spin inertia matters).
ROTOR_MASS_KG = 1.0


def test_model_attributes():
    m = boresight.load_model(MINI)
    assert m.name == "mini"
    assert m.file == str(MINI)
    assert m.is_telescope
    urdf_links = [l.get("name") for l in ET.parse(MINI).getroot().findall("link")]
    assert m.links == urdf_links
    for link in urdf_links[1:]:  # every link but the site (ground) is a body
        assert link in m.bodies
    assert any(b.startswith("leg_upper/") for b in m.bodies)  # beam nodes
    assert m.dof > len(urdf_links)
    # Total mass: the links' masses plus the beams' (area * length * density).
    links_kg = sum(float(e.get("value")) for e in ET.parse(MINI).getroot().iter("mass"))
    beams_kg = 0.0
    for beam in ET.parse(MINI).getroot():
        if beam.tag.endswith("beam"):
            s = numpy.array(beam.find("line").get("start").split(), float)
            e = numpy.array(beam.find("line").get("end").split(), float)
            beams_kg += float(beam.find("section").get("area")) * numpy.linalg.norm(e - s) * \
                float(beam.find("material").get("density"))
    rotors_kg = ROTOR_MASS_KG * sum(1 for b in m.bodies if b.endswith("/motor"))
    assert abs(m.mass_kg - (links_kg + beams_kg + rotors_kg)) < 1e-9 * m.mass_kg


def test_modes_equal_cli():
    m = boresight.load_model(MINI)
    modes = m.modes(elevation_deg=45, count=MODE_COUNT)
    ref = cli_json("modes", MINI, "--elevation", 45, "--count", MODE_COUNT)["modes"]
    assert len(modes) == MODE_COUNT
    for mine, cli in zip(modes, ref):
        assert mine.frequency_hz == cli["frequency_hz"]
        assert mine.damping_ratio == cli["damping_ratio"]
        assert mine.dominant_part == cli["dominant_body"]
        assert mine.label == cli["label"]
    freqs = [md.frequency_hz for md in modes]
    assert freqs == sorted(freqs)


def test_mode_shapes_and_pointing_gains():
    m = boresight.load_model(MINI)
    modes = m.modes(elevation_deg=90)
    for md in modes:
        assert md.shape.shape == (m.dof,)
        assert numpy.all(numpy.isfinite(md.shape))
        assert md.pointing_gain is not None and all(math.isfinite(g) for g in md.pointing_gain)
        assert abs(sum(md.energy_share.values()) - 1) < 1e-9
    # Some mode of the flexible M2 support moves the line of sight.
    assert max(abs(g) for md in modes for g in md.pointing_gain) > 0


def test_free_drives_and_no_gravity():
    m = boresight.load_model(MINI)
    free = m.modes(elevation_deg=45, drives="free", count=2)
    assert free[0].frequency_hz < 1e-3  # rigid rotation about an axis
    ref = cli_json("modes", MINI, "--elevation", 45, "--no-gravity", "--count", 3)["modes"]
    assert [md.frequency_hz for md in m.modes(elevation_deg=45, gravity=False, count=3)] == \
        [r["frequency_hz"] for r in ref]


def test_overrides_stiffen_the_legs():
    soft = boresight.load_model(MINI).modes(elevation_deg=90)
    stiff_model = boresight.load_model(MINI, overrides=["bs:beam[leg_*]/section@iz=2e-5"])
    stiff = stiff_model.modes(elevation_deg=90)
    ref = cli_json("modes", MINI, "--elevation", 90, "--set", "bs:beam[leg_*]/section@iz=2e-5", "--count", 0)
    assert [md.frequency_hz for md in stiff] == [r["frequency_hz"] for r in ref["modes"]]
    assert [md.frequency_hz for md in stiff] != [md.frequency_hz for md in soft]


def test_bad_model_path_raises_input_error_naming_it(tmp_path):
    missing = tmp_path / "no-such-model.urdf"
    with pytest.raises(boresight.InputError) as e:
        boresight.load_model(missing)
    assert e.value.file == str(missing)
    assert str(missing) in str(e.value)
    assert e.value.reason
    assert isinstance(e.value, ValueError)


def test_bad_override_names_the_override():
    with pytest.raises(boresight.InputError) as e:
        boresight.load_model(MINI, overrides=["bs:beam[nope]/section@iz=1"])
    assert "nope" in str(e.value)


def test_bad_model_content_names_file_and_element(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text(MINI.read_text().replace('<mass value="3000"/>', '<mass value="-3000"/>'))
    with pytest.raises(boresight.InputError) as e:
        boresight.load_model(bad)
    assert e.value.file == str(bad)
    assert "el_structure" in e.value.where + e.value.reason


def test_bad_option_is_input_error():
    with pytest.raises(boresight.InputError) as e:
        boresight.load_model(MINI).modes(drives="loose")
    assert e.value.where == "drives"
