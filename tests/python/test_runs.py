"""subtask.simulate(), subtask.Controller against a `subtask sim` run, and subtask.Recording
against `subtask export --csv`. Run by ctest as python_runs."""
import csv
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import subtask
from conftest import CLI, SOURCE, config, dds_overrides, set_args


def sim(cfg, out, overrides):
    """`subtask sim` with --out: its summary and time series (columns by name)."""
    subprocess.run([CLI, "sim", cfg, "--out", out, "--quiet"] + set_args(overrides), check=True,
                   capture_output=True)
    with open(os.path.join(out, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f), rows


def columns(rows, name, width):
    return np.array([[float(r[f"{name}_{i}"]) for i in range(width)] for r in rows])


@pytest.mark.parametrize("n", [1, 2, 3])
def test_simulate_is_subtask_sim(tmp_path, n):
    overrides = {"duration": 1.0}
    summary, rows = sim(config(n), str(tmp_path), overrides)
    r = subtask.simulate(config(n), set=overrides)
    assert r.summary["state_sha256"] == summary["state_sha256"]
    for key in ("steps", "max_abs_error_mm", "min_manipulability", "final_eN_norm", "max_abs_torque"):
        assert r.summary[key] == summary[key], key
    assert r.q.shape == (1000, 7) and r.x.shape == (1000, 3) and r.k.dtype == np.int64
    assert np.array_equal(r.k, np.arange(1000)) and np.array_equal(r.t, [float(row["t"]) for row in rows])
    # The CSV's 17 significant digits give back every double exactly.
    for name, width in (("q", 7), ("qd", 7), ("tau", 7), ("x", 3), ("x_d", 3), ("xd_d", 3), ("xdd_d", 3),
                        ("e", 3), ("eN_dot", 7)):
        assert np.array_equal(getattr(r, name), columns(rows, name, width)), name
    assert np.array_equal(r.manipulability, [float(row["manipulability"]) for row in rows])


def test_simulate_overrides_and_errors(tmp_path):
    r = subtask.simulate(config(3), set={"duration": 0.01, "controller.subtask": "min_motion"})
    assert r.summary["subtask"] == "min_motion" and r.summary["steps"] == 10
    with pytest.raises(ValueError, match="controller.subtask"):
        subtask.simulate(config(3), set={"controller.subtask": "fastest"})
    with pytest.raises(ValueError, match="cannot open"):
        subtask.simulate(str(tmp_path / "missing.json"))
    with pytest.raises(ValueError, match="duration"):
        subtask.simulate(config(3), set={"duration": -1})


@pytest.mark.parametrize("n, law", [(1, "paper"), (2, "paper"), (3, "paper"), (2, "exact"), (3, "exact")])
def test_controller_gives_the_torques_of_a_sim_run(tmp_path, n, law):
    """Controller.update on the states and setpoints of a `subtask sim` run gives its torques,
    row by row (the same C++ update: equal to the last bit, which is within 1e-12)."""
    overrides = {"duration": 0.5, "controller.null_space_law": law}
    _, rows = sim(config(n), str(tmp_path), overrides)
    _, controller = subtask.Controller.from_config(config(n), overrides)
    q, qd, tau = columns(rows, "q", 7), columns(rows, "qd", 7), columns(rows, "tau", 7)
    x_d, xd_d, xdd_d = columns(rows, "x_d", 3), columns(rows, "xd_d", 3), columns(rows, "xdd_d", 3)
    for k in range(len(rows)):
        got, status = controller.update(q[k], qd[k], x_d[k], xd_d[k], xdd_d[k])
        assert np.array_equal(got, tau[k]), (k, np.max(np.abs(got - tau[k])))
        assert np.max(np.abs(got - tau[k])) <= 1e-12
    assert status["manipulability"] == float(rows[-1]["manipulability"])


def test_pose_task_simulates_and_controls_as_subtask_sim(tmp_path):
    """The pose task (configs/pose_sim3.json): simulate() is `subtask sim`, and Controller.update
    with the orientation gives its torques row by row."""
    cfg = os.path.join(SOURCE, "configs", "pose_sim3.json")
    overrides = {"duration": 0.5}
    summary, rows = sim(cfg, str(tmp_path), overrides)
    r = subtask.simulate(cfg, set=overrides)
    assert r.summary["state_sha256"] == summary["state_sha256"] and r.summary["task"] == "pose"
    assert r.xd_d.shape == (500, 6) and r.e.shape == (500, 6) and r.orientation_d.shape == (500, 4)
    for name, width in (("xd_d", 6), ("xdd_d", 6), ("e", 6), ("orientation_d", 4)):
        assert np.array_equal(getattr(r, name), columns(rows, name, width)), name
    _, controller = subtask.Controller.from_config(cfg, overrides)
    assert controller.task == "pose"
    for k in range(len(rows)):
        got, status = controller.update(r.q[k], r.qd[k], r.x_d[k], r.xd_d[k], r.xdd_d[k], r.orientation_d[k])
        assert np.array_equal(got, r.tau[k]), k
    assert status["e"].shape == (6,)
    with pytest.raises(ValueError, match="orientation"):
        controller.update(r.q[0], r.qd[0], r.x_d[0], r.xd_d[0], r.xdd_d[0])
    with pytest.raises(ValueError, match="xd_d must have shape \\(6,\\)"):
        controller.update(r.q[0], r.qd[0], r.x_d[0], r.xd_d[0][:3], r.xdd_d[0], r.orientation_d[0])
    model = subtask.Model(os.path.join(SOURCE, "robots", "lwa4d.urdf"))
    with pytest.raises(ValueError, match="task must be"):
        subtask.Controller(model, task="orientation")
    with pytest.raises(ValueError, match="for the pose task"):
        subtask.Controller(model).update(r.q[0], r.qd[0], r.x_d[0], r.xd_d[0][:3], r.xdd_d[0][:3], r.orientation_d[0])


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A recorded `subtask run` of simulation 3 (every topic) and its `export --csv`."""
    out = tmp_path_factory.mktemp("run")
    overrides = {"duration": 0.5, **dds_overrides("recorded")}
    subprocess.run([CLI, "run", config(3), "--out", str(out)] + set_args(overrides), check=True,
                   capture_output=True, timeout=300)
    subprocess.run([CLI, "export", str(out / "run.mcap"), "--csv", str(out / "csv")], check=True)
    return out


def test_recording_equals_the_csv_export(recorded):
    rec = subtask.Recording(str(recorded / "run.mcap"))
    assert rec.complete
    assert rec.topics["joint_state"] == 501 and rec.topics["joint_torque"] == 500
    for topic, count in rec.topics.items():
        path = recorded / "csv" / (rec.topic_name(topic).replace("/", "_") + ".csv")
        with open(path) as f:
            rows = list(csv.DictReader(f))
        assert len(rows) == count, topic
        data = rec[topic]
        for column in rows[0] if rows else []:
            name, _, index = column.rpartition("_")
            if column in data:
                values = data[column]
                expected = [r[column] for r in rows]
                if isinstance(values, list):
                    assert values == expected, (topic, column)
                elif values.dtype == bool:
                    assert values.tolist() == [e == "1" for e in expected], (topic, column)
                else:
                    assert values.tolist() == [values.dtype.type(e) for e in expected], (topic, column)
            else:  # a sequence's element: name_i
                values = data[name][:, int(index)] if isinstance(data[name], np.ndarray) else None
                if values is None:  # a sequence of strings
                    assert [v[int(index)] if int(index) < len(v) else "" for v in data[name]] == \
                        [r[column] for r in rows], (topic, column)
                else:
                    expected = np.array([float(r[column]) if r[column] else np.nan for r in rows])
                    assert np.array_equal(values, expected, equal_nan=True), (topic, column)


def test_recording_columns_have_the_idl_types(recorded):
    rec = subtask.Recording(str(recorded / "run.mcap"))
    states = rec["joint_state"]
    assert set(states) == {"log_time_ns", "publish_time_ns", "k", "t", "last", "q", "qd"}
    assert states["k"].dtype == np.int64 and states["q"].shape == (501, 7) and states["last"].dtype == bool
    assert np.array_equal(states["k"], np.arange(501)) and states["last"][-1] and not states["last"][:-1].any()
    # The recorded states are the simulation's, bit for bit.
    r = subtask.simulate(config(3), set={"duration": 0.5})
    assert np.array_equal(states["q"][:-1], r.q) and np.array_equal(states["qd"][:-1], r.qd)
    assert rec["controller_status"]["subtask"][0] == "manipulability"
    assert "joint_state" in rec and "nothing" not in rec
    with pytest.raises(subtask.UnknownTopic, match="'nothing' is not a topic"):  # a KeyError and a ValueError
        rec["nothing"]


def test_recording_bad_files(tmp_path, recorded):
    with pytest.raises(ValueError, match="cannot open|No such"):
        subtask.Recording(str(tmp_path / "missing.mcap"))
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file at all" * 10)
    with pytest.raises(ValueError):
        subtask.Recording(str(junk))
    data = (recorded / "run.mcap").read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) - 100])  # into the summary: every chunk is whole
    with pytest.raises(ValueError):
        subtask.Recording(str(cut))
    rescued = subtask.Recording(str(cut), recover=True)
    done = subprocess.run([CLI, "recover", str(cut), str(tmp_path / "rescued.mcap")], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert not rescued.complete and sum(rescued.topics.values()) > 0
    assert rescued.topics == subtask.Recording(str(tmp_path / "rescued.mcap")).topics


def test_analysis_example_compares_three_recordings(tmp_path):
    """examples/python/analysis.py on three recorded runs: the paper's comparison from the files."""
    recordings = []
    for n in (1, 2, 3):
        out = tmp_path / f"sim{n}"
        subprocess.run([CLI, "run", config(n), "--out", str(out)] +
                       set_args({"duration": 2.0, **dds_overrides(f"analysis{n}")}),
                       check=True, capture_output=True, timeout=300)
        recordings.append(str(out / "run.mcap"))
    figure = tmp_path / "comparison.png"
    done = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "analysis.py"), *recordings,
                           "--figure", str(figure)], check=True, capture_output=True, text=True, timeout=300)
    lines = done.stdout.splitlines()
    rows = [line for line in lines if line.startswith("| none") or line.startswith("| min_motion")
            or line.startswith("| manipulability")]
    assert len(rows) == 3 and all("| 2000 |" in row for row in rows), done.stdout
    # The paper's claims, read off the recordings: min_motion moves the joints less, the
    # manipulability subtask raises the manipulability.
    ratio = {line.split(":")[0]: float(line.split(":")[-1]) for line in lines if "/ none" in line}
    assert ratio["min_motion / none, mean |qd|"] < 1.0 and ratio["manipulability / none, mean manipulability"] > 1.0
    with open(figure, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
