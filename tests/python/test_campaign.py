"""campaign and results: a small sweep on the mini model run from Python, resumable, its rows
as in the run directories."""
import json

import pytest

import boresight
from conftest import MINI, run_cli

SWEEP = f"""campaign: mini-el
base:
  model: {MINI}
  pose: {{azimuth_deg: 0, elevation_deg: 30}}
  duration_s: 1
  settling_s: 0.2
  output: {{frames_hz: 0}}
  excitation:
    - {{type: command_step, axis: az, amplitude_arcsec: 3, time_s: 0.1}}
axes:
  pose.elevation_deg: [30, 60]
case_name: "el{{pose.elevation_deg}}"
"""


def records(rows):
    """A DataFrame (pandas installed) or the list of dicts, as a list of dicts."""
    return rows.to_dict("records") if hasattr(rows, "to_dict") else rows


def test_campaign_and_results(tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(SWEEP)
    out = tmp_path / "camp"
    rows = records(boresight.campaign(sweep, out, workers=2))
    assert sorted(r["name"] for r in rows) == ["el30", "el60"]
    for r in rows:
        assert r["status"] == "done" and r["run_status"] == "ok", r
        summary = json.loads((out / r["run_dir"] / "summary.json").read_text())  # run_dir may be absolute
        assert r["pe_xel_dynamic"] == summary["pe_arcsec"]["xel"]["dynamic"]
        assert r["elevation_deg"] == summary["pose_deg"]["elevation"]
        assert r["parameters"] == {"pose.elevation_deg": r["elevation_deg"]}
    # Resuming runs nothing again; the CLI reads the same database.
    before = {r["id"]: r["finished_utc"] for r in boresight.results(out, as_dataframe=False)}
    after = {r["id"]: r["finished_utc"] for r in records(boresight.campaign(sweep, out, workers=2))}
    assert after == before
    run_cli("campaign", sweep, "--dry-run", "--out", out, "--json", tmp_path / "dry.json")
    dry = json.loads((tmp_path / "dry.json").read_text())
    assert sorted((c["name"], c["status"]) for c in dry["cases"]) == [("el30", "done"), ("el60", "done")]


def test_results_without_database_is_input_error(tmp_path):
    with pytest.raises(boresight.InputError) as e:
        boresight.results(tmp_path)
    assert e.value.file == str(tmp_path)


def test_results_is_a_dataframe_when_pandas_is_installed(tmp_path):
    pandas = pytest.importorskip("pandas")
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(SWEEP.replace("[30, 60]", "[45]"))
    df = boresight.campaign(sweep, tmp_path / "c", workers=1)
    assert isinstance(df, pandas.DataFrame)
    assert list(df["name"]) == ["el45"] and df["pe_xel_dynamic"].iloc[0] > 0
