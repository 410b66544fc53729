"""The figures the docs' result tables state are what the runs give: each row's run, every number
as the table rounds it (a table whose numbers drift from the code fails here). docs/results.md
whole, and the null-space laws' table of docs/controller.md."""
import os
import re

import pytest

import subtask
from conftest import SOURCE

RESULTS = os.path.join(SOURCE, "docs", "results.md")
CONFIGS = os.path.join(SOURCE, "configs")


def tables(page=RESULTS):
    """Every table of `page`: (its header cells, its rows of cells)."""
    found, rows = [], []
    for line in open(page).read().split("\n") + [""]:
        if line.startswith("|"):
            rows.append([c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]])
        elif rows:
            found.append((rows[0], rows[2:]))
            rows = []
    return found


def run_of(header, label):
    """(config, overrides) of the run a row names."""
    first = header[0]
    if first == "k":  # a sweep of controller.k: the LWA 4D's first, the Panda's second
        k = float(label.split()[0])
        return None, {"controller.k": k}
    sim = re.search(r"sim (\d)", label)
    if label.startswith("Panda"):
        return f"panda_sim{sim.group(1)}", {}
    if label.startswith(("1 kHz", "100 Hz")):
        sets = {"plant.dt": 0.01, "plant.enforce_limits": False} if label.startswith("100 Hz") else {}
        return f"paper_sim{sim.group(1)}", sets
    if label == "`joint_limits`":
        return "pose_sim1", {"controller.subtask": "joint_limits"}
    return f"pose_sim{sim.group(1)}", {}


def close(printed, value):
    """Whether `value` is `printed` to the digits printed (a unit of the last digit, or half)."""
    number = re.search(r"[-0-9.]+(e[-+]?\d+)?", printed).group(0)
    if "e" in number:
        mantissa, exponent = number.split("e")
        unit = 10.0 ** (int(exponent) - len(mantissa.split(".")[1]) if "." in mantissa else int(exponent))
    else:
        unit = 10.0 ** -len(number.split(".")[1]) if "." in number else 1.0
    return abs(float(number) - value) <= 0.5 * unit * (1 + 1e-9)


def values(column, summary):
    """The summary's numbers a column shows, in the order it shows them."""
    if column.startswith("max abs error"):
        return summary["max_abs_error_mm"]
    if column.startswith("max error"):
        return [max(summary["max_abs_error_mm"])]
    if column.startswith("max orientation error"):
        return [summary["max_orientation_error_deg"]]
    if column.startswith("mean \\|qd\\|"):
        return [summary["mean_qd_norm"]]
    if column.startswith("peak"):
        return [summary["max_joint_speed_ratio"]]
    if column.startswith("mean / min"):
        return [summary["mean_manipulability"], summary["min_manipulability"]]
    if column.startswith("final"):
        return [summary["final_eN_norm"]]
    if column.startswith("max \\|eN_dot\\|"):
        return [summary["max_eN_norm"]]
    raise AssertionError(f"a column this test does not know: {column}")


CASES = []
sweeps = 0
for header, rows in tables():
    sweep_config = None
    if header[0] == "k":
        sweeps += 1
        sweep_config = ["paper_sim3", "panda_sim3"][sweeps - 1]
    for row in rows:
        CASES.append((header, row, sweep_config))


@pytest.mark.parametrize("header, row, sweep_config", CASES, ids=[f"{c[0][0]}: {c[1][0]}" for c in CASES])
def test_a_row_of_docs_results_is_its_run(header, row, sweep_config):
    name, sets = run_of(header, row[0])
    summary = subtask.simulate(os.path.join(CONFIGS, f"{name or sweep_config}.json"), set=sets).summary
    for column, cell in zip(header[1:], row[1:]):
        if column == "safe":
            assert (cell == "yes") == summary["safety"]["ok"], (column, cell)
            continue
        printed = [part for part in cell.replace("**", "").split(" / ")]
        for text, value in zip(printed, values(column, summary)):
            if text.startswith("(stopped)"):
                continue
            assert close(text, value), f"{row[0]}, {column}: the page says {text}, the run gives {value}"


def test_every_table_of_the_page_is_checked():
    assert len(CASES) == 6 + 3 + 4 + 7 + 7


LAWS = [t for t in tables(os.path.join(SOURCE, "docs", "controller.md")) if t[0][0] == "dt"]


@pytest.mark.parametrize("law", ["paper", "exact"])
def test_the_null_space_laws_table_is_its_runs(law):
    # Simulation 2 with N = G + C qd: max |eN_dot| [rad/s] at each dt, per law.
    (header, rows), = LAWS
    row = next(r for r in rows if r[0] == law)
    for column, cell in zip(header[1:], row[1:]):
        dt = float(column.split()[0]) * 1e-3  # "1 ms"
        sets = {"controller.coriolis_compensation": True, "plant.dt": dt, "controller.null_space_law": law}
        value = subtask.simulate(os.path.join(CONFIGS, "paper_sim2.json"), set=sets).summary["max_eN_norm"]
        assert close(cell, value), f"{law} at dt {column}: the page says {cell}, the run gives {value}"



SAFETY = os.path.join(SOURCE, "docs", "safety.md")
PROBES = [rows for header, rows in tables(SAFETY) if header[0] == "override"]


@pytest.mark.parametrize("row", PROBES[0] if PROBES else [], ids=lambda row: row[0])
def test_a_supervision_probe_of_docs_safety_trips_as_the_page_says(row):
    sets = {}
    for item in re.findall(r"`([^`=]+)=([^`]+)`", row[0]):
        key, text = item
        try:
            sets[key] = float(text)
        except ValueError:
            sets[key] = text
    safety = subtask.simulate(os.path.join(CONFIGS, "paper_sim1.json"), set=sets).summary["safety"]
    assert not safety["ok"] and safety["safe_state"] == "hold", safety
    assert safety["reason"] == row[1], f"the page says {row[1]!r}, the run gives {safety['reason']!r}"


def test_the_supervision_probes_table_is_there():
    assert len(PROBES) == 1 and len(PROBES[0]) == 3, PROBES
