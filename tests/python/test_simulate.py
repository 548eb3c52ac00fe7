# biped9.simulate: each run's columns are the numbers of biped9 simulate's CSV (read back from
# its text exactly: the CSV prints the shortest text of each double), its CSV the same bytes, its
# verdict the command's exit status, its transitions the command's log; a dict runs as its file;
# the columns are views of one block; the run releases the GIL and Ctrl-C stops it.
import csv
import json
import os
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import biped9
from conftest import ASSETS, EXE, cli, cli_error, numbers


def cli_run(tmp_path, *args):
    """biped9 simulate ARGS --csv FILE: the columns as lists of text, the CSV's bytes, the exit
    status and the transition log."""
    out = tmp_path / "run.csv"
    done = cli("simulate", *args, "--csv", str(out), check=False)
    assert done.returncode in (0, 1), done.stderr
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    columns = {name: [row[j] for row in rows[1:]] for j, name in enumerate(rows[0])}
    return columns, out.read_bytes(), done.returncode, done.stderr


def assert_same_run(run, tmp_path, *args):
    columns, text, status, log = cli_run(tmp_path, *args)
    assert list(run.columns) == list(columns)
    for name, cells in columns.items():
        if name == "phase":
            assert list(run.columns[name]) == cells
        else:
            np.testing.assert_array_equal(run.columns[name], [float(c) for c in cells], name)
    assert run.csv() == text
    assert run.verdict == ("pass" if status == 0 else "fail")
    transitions = "".join(line for line in log.splitlines(True) if line.startswith("t = "))
    assert run.transition_log() == transitions
    assert len(run.transitions) == transitions.count("\n")


@pytest.mark.parametrize("scenario", ["walk", "torso", "jump", "stairs"])
def test_a_builtin_runs_to_the_command_lines_csv(scenario, tmp_path):
    assert_same_run(biped9.simulate(scenario), tmp_path, "--scenario", scenario)


def test_options_are_the_command_lines(tmp_path):
    q0 = [0, 1.2, 0.1, 0.3, -0.6, 0.2, -0.2, -0.3, 0.4]
    qd0 = [0.5, 2, -1, 0, 0, 0, 1, 0, 0]
    run = biped9.simulate("flight", duration=0.25, output_dt=0.002, q0=q0, qd0=np.array(qd0))
    assert_same_run(run, tmp_path, "--scenario", "flight", "--duration", "0.25", "--output-dt",
                    "0.002", "--q0", numbers(q0), "--qd0", numbers(qd0))
    assert len(run.columns["t"]) == 126 and run.verdict == "pass"


def test_a_robot_file_runs_as_with_robot(tmp_path):
    path = os.path.join(ASSETS, "robots", "table2.json")
    assert_same_run(biped9.simulate("step", biped9.Robot.load(path)), tmp_path, "--scenario",
                    "step", "--robot", path)


def test_a_dict_runs_as_its_file(tmp_path):
    path = os.path.join(ASSETS, "scenarios", "jump.json")
    with open(path) as f:
        scenario = json.load(f)
    scenario["name"] = "jump-from-dict"
    file = tmp_path / "jump-from-dict.json"
    file.write_text(json.dumps(scenario))
    from_dict = biped9.simulate(scenario)
    assert from_dict.name == "jump-from-dict"
    assert from_dict.csv() == biped9.simulate(str(file)).csv()
    assert_same_run(from_dict, tmp_path, "--scenario", str(file))


def test_a_failing_run_is_a_fail_as_exit_1(tmp_path):
    # Friction this low cannot hold the walk's stance feet: its friction-cone check fails.
    scenario = {"kind": "walk", "name": "slippery", "mu": 0.05}
    file = tmp_path / "slippery.json"
    file.write_text(json.dumps(scenario))
    run = biped9.simulate(scenario)
    assert run.verdict == "fail"
    assert any(not c["pass"] for c in run.checks)
    assert_same_run(run, tmp_path, "--scenario", str(file))


def test_columns_are_views_of_one_block():
    run = biped9.simulate("walk")
    x, y = run.columns["x"], run.columns["y"]
    assert x.base is not None and x.base is y.base and not x.flags.owndata
    assert x.flags.c_contiguous and x.dtype == np.float64
    assert not np.shares_memory(x, y)
    assert run.columns is run.columns


def test_bad_input_raises_the_command_lines_message(tmp_path):
    for kwargs, args in [
        ({"scenario": "nowhere"}, ["--scenario", "nowhere"]),
        ({"scenario": "walk", "duration": -1}, ["--scenario", "walk", "--duration", "-1"]),
        ({"scenario": "walk", "duration": 99}, ["--scenario", "walk", "--duration", "99"]),
        ({"scenario": "walk", "output_dt": 2}, ["--scenario", "walk", "--output-dt", "2"]),
        ({"scenario": "walk", "q0": np.zeros(9)}, ["--scenario", "walk", "--q0", numbers(np.zeros(9))]),
    ]:
        with pytest.raises(biped9.InputError) as error:
            biped9.simulate(**kwargs)
        assert "biped9: " + str(error.value) == cli_error("simulate", *args)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"kind": "walk", "steps": -3}))
    with pytest.raises(biped9.InputError) as error:
        biped9.simulate({"kind": "walk", "steps": -3})
    assert "steps" in str(error.value)
    with pytest.raises(biped9.InputError) as error:
        biped9.simulate(str(bad))
    assert "biped9: " + str(error.value) == cli_error("simulate", "--scenario", str(bad))
    with pytest.raises(biped9.InputError, match="^simulate: no option 'steps'"):
        biped9.simulate("walk", steps=3)
    with pytest.raises(biped9.InputError, match="^duration: expected a number, got str$"):
        biped9.simulate("walk", duration="1")


def test_a_simulation_releases_the_gil():
    ticks, done = [0], threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    counted = []
    try:
        # A few runs of about 0.2 s each, until the counting thread has been scheduled during one
        # (on a loaded machine it may not be): with the GIL held for a whole run it could not take
        # a single step in any.
        for _ in range(5):
            before = ticks[0]
            biped9.simulate("flight", duration=20.0)
            counted.append(ticks[0] - before)
            if counted[-1] > 0:
                break
    finally:
        done.set()
        counter.join()
    assert counted[-1] > 0, counted


def test_ctrl_c_stops_a_simulation():
    # In a process of its own, SIGINT sent 0.1 s into a 100 s flight, and the same flight whole
    # (about 1 s).
    script = textwrap.dedent("""
        import json, os, signal, threading, time
        import biped9
        start = time.monotonic()
        biped9.simulate("flight", duration=100.0)
        whole = time.monotonic() - start
        threading.Timer(0.1, os.kill, (os.getpid(), signal.SIGINT)).start()
        start = time.monotonic()
        try:
            biped9.simulate("flight", duration=100.0)
            outcome = "returned"
        except KeyboardInterrupt:
            outcome = "interrupted"
        print(json.dumps({"outcome": outcome, "whole": whole, "cut": time.monotonic() - start}))
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          check=True)
    result = json.loads(done.stdout)
    assert result["outcome"] == "interrupted"
    # Ended well before the whole run's end (a run finished and then interrupted would not be).
    assert result["cut"] < result["whole"] / 2
