# biped9.sweep: the folder is the bytes biped9 sweep writes (its own threads or not), and its rows
# are runs.csv's, each number read back exactly; bad input is the command line's message.
import csv
import filecmp
import json
import os
import subprocess
import sys
import textwrap

import pytest

import biped9
from conftest import cli, cli_error

# Six walks: three step lengths, the shortest friction failing its cone (a fail among passes).
SWEEP = {
    "name": "py-sweep",
    "scenario": {"kind": "walk", "name": "py-sweep", "steps": 2},
    "vary": {"scenario.step_length": {"linspace": [0.3, 0.5, 3]},
             "scenario.mu": {"values": [0.05, 0.8]}},
}


def sweep_file(tmp_path):
    path = tmp_path / "py-sweep.json"
    path.write_text(json.dumps(SWEEP))
    return path


def folder_files(folder):
    """The files below FOLDER, by their paths relative to it."""
    return sorted(os.path.relpath(os.path.join(d, f), folder)
                  for d, _, names in os.walk(folder) for f in names)


def test_ctrl_c_stops_a_sweep_with_nothing_written(tmp_path):
    # In a process of its own, SIGINT sent 0.3 s into 60 walks on one thread (several seconds).
    long_sweep = dict(SWEEP, vary={"scenario.step_length": {"linspace": [0.3, 0.5, 60]}})
    file = tmp_path / "long.json"
    file.write_text(json.dumps(long_sweep))
    script = textwrap.dedent(f"""
        import os, signal, threading
        import biped9
        threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()
        try:
            biped9.sweep({str(file)!r}, out={str(tmp_path / "out")!r}, jobs=1)
            print("returned")
        except KeyboardInterrupt:
            print("interrupted")
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          check=True)
    assert done.stdout == "interrupted\n"
    assert sorted(os.listdir(tmp_path)) == ["long.json"]


def test_the_folder_is_biped9_sweeps_and_the_rows_runs_csvs(tmp_path, monkeypatch):
    # One date for both (the pages carry it to the second): else two runs a second apart differ.
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1766534400")
    file = sweep_file(tmp_path)
    done = cli("sweep", str(file), "--out", str(tmp_path / "cli"), "--jobs", "1", "--quiet",
               check=False)
    assert done.returncode == 1, done.stderr  # a variant failed
    result = biped9.sweep(file, out=tmp_path / "py", jobs=2)
    assert result.folder == str(tmp_path / "py")
    files = folder_files(tmp_path / "cli")
    assert folder_files(tmp_path / "py") == files and "runs.csv" in files
    assert any(name.startswith("variants/") for name in files)
    for name in files:
        assert filecmp.cmp(tmp_path / "cli" / name, tmp_path / "py" / name, shallow=False), name
    with open(tmp_path / "cli" / "runs.csv", newline="") as f:
        table = list(csv.reader(f))
    assert len(result.rows) == len(table) - 1 == 6
    for row, cells in zip(result.rows, table[1:]):
        assert list(row) == table[0]
        for (key, value), cell in zip(row.items(), cells):
            if isinstance(value, str):
                assert value == cell, key
            elif value is None:
                assert cell == "", key
            else:
                assert value == (int(cell) if key == "id" else float(cell)), key
    verdicts = [row["verdict"] for row in result.rows]
    assert (result.passed, result.failed, result.refused) == (
        verdicts.count("pass"), verdicts.count("fail"), verdicts.count("refused"))
    assert result.failed > 0 and result.passed > 0


def test_bad_input_is_the_command_lines_message(tmp_path):
    missing = tmp_path / "missing.json"
    with pytest.raises(biped9.InputError) as error:
        biped9.sweep(missing, out=tmp_path / "out")
    assert "biped9: " + str(error.value) == cli_error("sweep", str(missing), "--out",
                                                      str(tmp_path / "out"))
    with pytest.raises(biped9.InputError, match=r"^jobs: must be a whole number from 1 to 1024$"):
        biped9.sweep(sweep_file(tmp_path), jobs=0)
    assert not (tmp_path / "out").exists()
