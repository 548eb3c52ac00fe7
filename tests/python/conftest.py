# The Python module's tests (run by ctest with the module on PYTHONPATH): the executable biped9
# (BIPED9_EXE) and the assets folder (BIPED9_ASSETS) that the tests hold the module against.
import json
import os
import subprocess

import pytest

EXE = os.environ["BIPED9_EXE"]
ASSETS = os.environ["BIPED9_ASSETS"]


def cli(*args, check=True):
    """Runs biped9 ARGS; the completed process (stdout and stderr as text)."""
    done = subprocess.run([EXE, *args], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"biped9 {' '.join(args)}: exit {done.returncode}: {done.stderr}")
    return done


def cli_error(*args):
    """The one line biped9 ARGS prints for bad input (exit 2), without its 'biped9: ' prefix."""
    done = cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    line = done.stderr.strip()
    assert "\n" not in line
    return line


def numbers(values):
    """A vector as the command line takes it, each number exactly (repr round-trips)."""
    return ",".join(repr(float(v)) for v in values)


def cli_model(q, qd, *extra):
    return json.loads(cli("model", "--q", numbers(q), "--qd", numbers(qd), *extra).stdout)


@pytest.fixture
def assets():
    return ASSETS
