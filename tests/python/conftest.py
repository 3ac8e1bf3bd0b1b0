"""Shared fixtures of the Python module's tests (tests/python, CTest `python.pytest`).

INVOC_SOURCE_DIR (the checkout) and INVOC_CLI (the `invoc` binary of the same build) come from
CTest; run by hand:
    PYTHONPATH=build/python INVOC_CLI=build/app/invoc /usr/bin/python3 -m pytest -q tests/python
"""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("INVOC_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = pathlib.Path(os.environ.get("INVOC_CLI", SOURCE / "build" / "app" / "invoc"))
EXAMPLES = SOURCE / "examples"


@pytest.fixture(scope="session")
def examples():
    return EXAMPLES


@pytest.fixture(scope="session")
def cli_result(tmp_path_factory):
    """Runs `invoc ARGS... --out DIR [--quiet]` once per argument tuple and returns result.json;
    run.folder(*args) is its output folder, run.files(*args) the files the command wrote."""
    cache = {}

    def folder(*args):
        if args not in cache:
            out = tmp_path_factory.mktemp("cli")
            quiet = [] if args[0] == "cluster" else ["--quiet"]  # cluster has no --quiet
            proc = subprocess.run([str(CLI), *map(str, args), "--out", str(out), *quiet],
                                  capture_output=True, text=True, timeout=600)
            assert proc.returncode in (0, 1), proc.stderr
            cache[args] = out
        return cache[args]

    def run(*args):
        return json.loads((folder(*args) / "result.json").read_text())

    run.folder = folder
    run.files = lambda *args: sorted(p.name for p in folder(*args).iterdir()
                                     if not p.name.startswith("."))
    return run
