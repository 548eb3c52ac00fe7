# biped9.compare: its checks are the numbers biped9 compare prints (each metric's value, bit for
# bit, and the verdict), for Box2D and for MuJoCo; its model side is biped9.simulate's run; the
# ragdoll's columns cover the command's samples; an unknown engine and a scenario without legs are
# refused by name.
import json

import numpy as np
import pytest

import biped9
from conftest import cli, cli_error


def cli_compare(tmp_path, *args):
    """biped9 compare ARGS --json FILE: the JSON and the exit status."""
    out = tmp_path / "compare.json"
    done = cli("compare", *args, "--json", str(out), check=False)
    assert done.returncode in (0, 1), done.stderr
    return json.loads(out.read_text()), done.returncode


def expect_the_commands_metrics(c, expected, status, prefix):
    """C's checks are EXPECTED's metrics (id PREFIX + name): each value bit for bit, one the
    command gives none (nothing to measure) not applicable; the verdict the exit status."""
    checks = {k["id"]: k for k in c.checks}
    assert set(checks) == {prefix + name for name in expected["metrics"]}
    for name, metric in expected["metrics"].items():
        check = checks[prefix + name]
        if metric["value"] is None:
            assert not check["applicable"], name
        else:
            assert check["applicable"] and check["value"] == metric["value"], name
    assert c.verdict == ("pass" if status == 0 else "fail")


@pytest.mark.parametrize("scenario", ["walk", "jump"])
def test_box2d_checks_are_the_commands_metrics(tmp_path, scenario):
    c = biped9.compare(scenario)
    expected, status = cli_compare(tmp_path, "--scenario", scenario)
    expect_the_commands_metrics(c, expected, status, "box2d_")
    assert len(c.columns["t"]) == expected["samples"]
    assert set(c.columns["phase"]) <= {"flight", "single1", "single2", "double"}


@pytest.mark.parametrize("scenario", ["walk", "jump"])
def test_mujoco_checks_are_the_commands_metrics(tmp_path, scenario):
    c = biped9.compare(scenario, engine="mujoco")
    expected, status = cli_compare(tmp_path, "--engine", "mujoco", "--scenario", scenario)
    expect_the_commands_metrics(c, expected, status, "mujoco_")
    assert c.columns == {}


def test_the_model_side_is_simulates_run():
    c = biped9.compare("walk")
    run = biped9.simulate("walk")
    assert c.run.columns.keys() == run.columns.keys()
    for name in ("t", "x", "y", "psi", "q1", "fy1", "tau6"):
        assert np.array_equal(c.run.columns[name], run.columns[name]), name
    assert c.run.csv() == run.csv()


def test_refusals_name_the_engine_and_the_scenario():
    with pytest.raises(biped9.InputError, match=r"^engine: 'ode' is not one of box2d, mujoco$"):
        biped9.compare("walk", engine="ode")
    with pytest.raises(biped9.InputError, match=r"^scenario: torso has no legs"):
        biped9.compare("torso")
    with pytest.raises(biped9.InputError, match=r"^scenario: torso has no legs"):
        biped9.compare("torso", engine="mujoco")
