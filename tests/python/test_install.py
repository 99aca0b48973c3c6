"""`cmake --install` puts an importable package and the executable its campaigns use under the prefix."""
import os
import pathlib
import subprocess
import sys

import pytest

import boresight


def test_cmake_install_gives_an_importable_package(tmp_path):
    build = pathlib.Path(boresight.__file__).resolve().parents[2]  # build/python/boresight/__init__.py
    if not (build / "cmake_install.cmake").exists():
        pytest.skip("boresight is not imported from a build tree")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", str(build), "--prefix", str(prefix)], check=True, capture_output=True)
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "dist-packages"
    code = ("import boresight, boresight._paths as p; print(boresight.__file__); print(p.EXECUTABLE); "
            "print(boresight.load_model(%r).dof)" % str(pathlib.Path(__file__).resolve().parents[2] /
                                                       "models" / "mini" / "mini.urdf"))
    env = dict(os.environ, PYTHONPATH=str(site))
    lines = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path, check=True, capture_output=True,
                           text=True).stdout.splitlines()
    assert lines[0] == str(site / "boresight" / "__init__.py")
    assert lines[1] == str(prefix / "bin" / "boresight")
    assert os.access(lines[1], os.X_OK)
    assert int(lines[2]) == boresight.load_model(pathlib.Path(__file__).resolve().parents[2] / "models" / "mini" /
                                                 "mini.urdf").dof
