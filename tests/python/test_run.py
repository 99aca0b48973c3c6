"""run, RunResult.save and load_run: the same numbers as `boresight run`, atomic run directories,
KeyboardInterrupt leaving nothing behind."""
import json
import os
import signal
import threading

import numpy
import pytest

import boresight
from conftest import MINI, MINI_CASE, run_cli, write_case

# Wall-clock values differ between two runs of the same case; everything else is bit-identical.
WALL_CLOCK_KEYS = {"wall_s", "real_time_factor"}
STATISTICS_RTOL = 1e-3


def physics(summary):
    out = {k: v for k, v in summary.items() if k not in WALL_CLOCK_KEYS}
    if "modal" in out:  # the modal solver's linearisation time is wall clock too
        out["modal"] = {k: v for k, v in out["modal"].items() if k != "linearize_s"}
    return out


def test_run_equals_cli_bit_for_bit(tmp_path, mini_case_file):
    r = boresight.run(mini_case_file)
    assert r.ok and r.status == "ok" and r.error == ""
    cli_dir = tmp_path / "cli"
    run_cli("run", mini_case_file, "--quiet", "--out", cli_dir)
    cli_summary = json.loads((cli_dir / "summary.json").read_text())
    assert physics(r.summary) == physics(cli_summary)
    assert r.summary["pe_arcsec"]["el"]["dynamic"] > 0  # the step moved the loop
    # Signals: the same samples as the CLI's timeseries.h5, read with the one reader.
    cli = boresight.load_run(cli_dir)
    assert cli.ok and physics(cli.summary) == physics(cli_summary)
    assert set(r.signals) == set(cli.signals)
    for name, x in r.signals.items():
        assert numpy.array_equal(x, cli.signals[name]), name
    assert numpy.array_equal(r.t, cli.t)
    assert numpy.array_equal(r.frame_q, cli.frame_q) and numpy.array_equal(r.frame_t, cli.frame_t)
    assert r.units["pe_xel"] == "rad" and r.units["t"] == "s"


def test_run_records_si_signals(mini_case_file):
    r = boresight.run(mini_case_file)
    t = r.t
    assert t[0] == 0 and abs(t[-1] - MINI_CASE["duration_s"]) < 1e-12
    # 200 Hz control rate: every sample recorded.
    assert len(t) == round(MINI_CASE["duration_s"] * 200) + 1
    el_cmd = r.signals["el_cmd"]
    step_rad = 5 / 206264.80624709636
    assert abs((el_cmd[-1] - el_cmd[0]) - step_rad) < 1e-15
    # Summary statistics in arcsec are time integrals of the recorded signal in rad over the
    # window [settling_s, duration] (trapezoidal here; the runner's own integration may differ
    # in the last digits).
    window = t >= MINI_CASE["settling_s"] - 1e-12
    tw, pe_el = t[window], r.signals["pe_el"][window]
    span = tw[-1] - tw[0]
    mean = numpy.trapz(pe_el, tw) / span
    rms_arcsec = numpy.sqrt(numpy.trapz((pe_el - mean) ** 2, tw) / span) * 206264.80624709636
    assert abs(rms_arcsec / r.summary["pe_arcsec"]["el"]["dynamic"] - 1) < STATISTICS_RTOL


def test_dict_case_equals_file_case(mini_case_file):
    from_file = boresight.run(mini_case_file)
    from_dict = boresight.run(dict(MINI_CASE))
    assert physics(from_dict.summary) == physics(from_file.summary)
    assert numpy.array_equal(from_dict.signals["pe_xel"], from_file.signals["pe_xel"])


def test_duration_option_equals_cli(tmp_path, mini_case_file):
    r = boresight.run(mini_case_file, duration=1.0)
    run_cli("run", mini_case_file, "--quiet", "--duration", 1.0, "--out", tmp_path / "cli")
    assert physics(r.summary) == physics(json.loads((tmp_path / "cli" / "summary.json").read_text()))
    assert r.summary["sim_s"] == 1.0


def test_save_and_load_run(tmp_path, mini_case_file):
    r = boresight.run(mini_case_file)
    d = tmp_path / "runs" / "one"
    assert r.save(d) == str(d)
    assert sorted(os.listdir(d)) == ["case.resolved.yaml", "psd.csv", "summary.json", "timeseries.h5"]
    assert sorted(os.listdir(d.parent)) == ["one"]  # no partial or old directory left
    back = boresight.load_run(d)
    assert back.summary == json.loads((d / "summary.json").read_text())
    assert physics(back.summary) == physics(r.summary)
    for name, x in r.signals.items():
        assert numpy.array_equal(back.signals[name], x), name
    assert back.case_text == mini_case_file.read_text()
    assert back.provenance["model_file"] == r.provenance["model_file"]
    # Saving again replaces the run directory.
    r.save(d)
    assert sorted(os.listdir(d.parent)) == ["one"]


def test_run_with_out_writes_the_directory(tmp_path, mini_case_file):
    r = boresight.run(mini_case_file, out=tmp_path / "out")
    assert physics(boresight.load_run(tmp_path / "out").summary) == physics(r.summary)


def test_out_that_is_not_a_run_directory_is_refused_before_the_run(tmp_path, mini_case_file):
    other = tmp_path / "notes"
    other.mkdir()
    (other / "thesis.tex").write_text("keep me")
    progress = []
    with pytest.raises(boresight.InputError) as e:
        boresight.run(mini_case_file, out=other, progress=lambda *a: progress.append(a))
    assert e.value.file == "out" and e.value.where == str(other)
    assert progress == []  # refused before anything was simulated
    assert os.listdir(other) == ["thesis.tex"]


def test_bad_case_key_names_file_key_and_line(tmp_path):
    bad = dict(MINI_CASE, pose={"elevation_deg": 95})
    path = write_case(tmp_path / "bad.yaml", bad)
    with pytest.raises(boresight.InputError) as e:
        boresight.run(path)
    assert e.value.file == str(path)
    assert "pose.elevation_deg" in e.value.where
    with pytest.raises(boresight.InputError) as e:
        boresight.run(bad)
    assert e.value.file == "case dict" and "pose.elevation_deg" in e.value.where
    cli = run_cli("run", path, "--quiet", "--out", tmp_path / "o", check=False)
    assert cli.returncode == 2 and e.value.reason in cli.stderr


def test_bad_model_in_case_names_it(tmp_path):
    with pytest.raises(boresight.InputError) as e:
        boresight.run(dict(MINI_CASE, model=str(tmp_path / "nope.urdf")))
    assert str(tmp_path / "nope.urdf") in str(e.value)


def test_progress_callback_and_its_errors(tmp_path, mini_case_file):
    seen = []
    boresight.run(mini_case_file, progress=lambda t, total, wall: seen.append((t, total)))
    assert seen and seen[-1] == (MINI_CASE["duration_s"], MINI_CASE["duration_s"])
    assert all(a[0] < b[0] for a, b in zip(seen, seen[1:]))

    def fail(t, total, wall):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError):
        boresight.run(mini_case_file, out=tmp_path / "never", progress=fail)
    assert not (tmp_path / "never").exists()


def test_interrupted_run_raises_keyboard_interrupt_and_writes_nothing(tmp_path):
    long_case = dict(MINI_CASE, duration_s=3600, name="long")
    out = tmp_path / "long"
    started = threading.Event()

    def progress(t, total, wall):
        started.set()

    def interrupt():
        started.wait(60)
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt, daemon=True).start()
    stopped_at = []
    with pytest.raises(KeyboardInterrupt):
        boresight.run(long_case, out=out, progress=lambda t, total, wall: (stopped_at.append(t), progress(t, total, wall)))
    assert started.is_set()
    assert stopped_at[-1] < long_case["duration_s"]
    assert not out.exists()
    assert os.listdir(tmp_path) == []  # no partial directory beside it either


def test_modal_solver_equals_cli(tmp_path, mini_case_file):
    r = boresight.run(mini_case_file, solver="modal")
    assert r.ok
    run_cli("run", mini_case_file, "--quiet", "--solver", "modal", "--out", tmp_path / "cli")
    assert physics(r.summary) == physics(json.loads((tmp_path / "cli" / "summary.json").read_text()))
    # The case key does the same as the option.
    assert physics(boresight.run(dict(MINI_CASE, solver="modal")).summary) == physics(r.summary)
    assert physics(r.summary) != physics(boresight.run(mini_case_file).summary)
    with pytest.raises(boresight.InputError) as e:
        boresight.run(mini_case_file, solver="implicit")
    assert e.value.where == "solver"


def test_interrupted_modal_run_raises_keyboard_interrupt(tmp_path):
    # The modal solver lets the callback's exception through (the nonlinear runner ends the
    # run with it): both end in KeyboardInterrupt with nothing written.
    out = tmp_path / "long-modal"
    seen = []

    def progress(t, total, wall):
        seen.append(t)
        if len(seen) == 2:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        boresight.run(dict(MINI_CASE, duration_s=600, name="long-modal"), solver="modal", out=out, progress=progress)
    assert seen[-1] < 600
    assert os.listdir(tmp_path) == []
