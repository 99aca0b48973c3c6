"""The worked example of docs/python.md runs as written (from a folder that looks like the
repository root: models/ and data/ linked in)."""
import os
import re

from conftest import ROOT


def python_blocks(text):
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def test_docs_example_runs(tmp_path, monkeypatch, capsys):
    blocks = python_blocks((ROOT / "docs" / "python.md").read_text())
    assert len(blocks) == 2
    for d in ("models", "data"):
        os.symlink(ROOT / d, tmp_path / d)
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for code in blocks:
        exec(compile(code, "docs/python.md", "exec"), namespace)
    out = capsys.readouterr().out
    assert "mini" in out and "dynamic PE EL" in out
    assert (tmp_path / "runs" / "mini-step" / "summary.json").exists()
    assert (tmp_path / "campaigns" / "mini-el" / "campaign.sqlite").exists()
