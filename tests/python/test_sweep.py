"""subtask.sweep(): on threads and on Dask (a local cluster of worker processes, and a scheduler
and workers in network namespaces of their own, as hosts), bit for bit `subtask sweep`, resumed
where it stopped, and its refusals."""
import contextlib
import json
import os
import subprocess
import sys
import time

import pytest

import subtask
from conftest import CLI, config

distributed = pytest.importorskip("distributed")

SETS = ["duration=0.5", "controller.k=0,50,5000", "controller.K_N=100,[100,100,100,100,100,100,50]"]
VALUES = [(k, kn) for k in ("0", "50", "5000") for kn in ("100", "[100,100,100,100,100,100,50]")]
POINTS = [f"controller.k={k},controller.K_N={kn}" for k, kn in VALUES]
TIMING = ("wall_s", "real_time_factor")  # the only fields of a summary that depend on where it ran


@pytest.fixture(scope="module")
def cli_sweep(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "s"
    args = [CLI, "sweep", config(3), "--out", str(out), "--quiet", "--jobs", "2"]
    for s in SETS:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True, timeout=300)
    return out


@contextlib.contextmanager
def local_cluster(workers):
    """A client of `workers` worker processes; every port, the HTTP ones too, on loopback only."""
    with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address="127.0.0.1:0", worker_dashboard_address="127.0.0.1:0") as c, \
            distributed.Client(c, timeout=60) as client:
        yield client


@pytest.fixture(scope="module")
def cluster():
    with local_cluster(2) as client:
        yield client


def assert_same_sweep(a, b):
    """The tables byte for byte, and each point's files but for its wall time."""
    assert (a / "sweep.csv").read_bytes() == (b / "sweep.csv").read_bytes()
    for p in POINTS:
        assert (a / p / "timeseries.csv").read_bytes() == (b / p / "timeseries.csv").read_bytes(), p
        sa, sb = (json.loads((d / p / "summary.json").read_text()) for d in (a, b))
        for field in TIMING:
            sa.pop(field), sb.pop(field)
        assert sa == sb, p


def test_threads_equal_the_cli(tmp_path, cli_sweep, capfd):
    rows = subtask.sweep(config(3), SETS, out=tmp_path / "s", jobs=2)
    assert "[sweep] 6 points: 0 done before, 6 to run on 2 threads" in capfd.readouterr().err
    assert_same_sweep(cli_sweep, tmp_path / "s")
    assert [(r["controller.k"], r["controller.K_N"]) for r in rows] == VALUES
    assert [r["safe"] for r in rows] == ["yes"] * 4 + ["no"] * 2
    assert rows[0]["state_sha256"] == json.loads((cli_sweep / POINTS[0] / "summary.json").read_text())["state_sha256"]


def test_dask_equals_the_cli_and_resumes(tmp_path, cli_sweep, cluster, capfd):
    out = tmp_path / "s"
    subtask.sweep(config(3), SETS, out=out, client=cluster)
    err = capfd.readouterr().err
    assert "[sweep] 6 points: 0 done before, 6 to run on 2 Dask worker threads at tcp://127.0.0.1:" in err, err
    workers = set(cluster.nthreads())
    assert err.count(" done on tcp://127.0.0.1:") == 6 and all(f"on {w} " in err for w in workers), err
    assert_same_sweep(cli_sweep, out)

    # Resumed: a point without its summary and one cut short run again, on the workers; the
    # others keep their files. The CLI resumes a Dask sweep's folder too.
    (out / POINTS[0] / "summary.json").unlink()
    (out / POINTS[1] / "summary.json").write_text('{"state_sha256": "')
    os.utime(out / POINTS[5] / "summary.json", (946684800, 946684800))
    subtask.sweep(config(3), SETS, out=out, client=cluster)
    assert "6 points: 4 done before, 2 to run on 2 Dask worker threads" in capfd.readouterr().err
    assert (out / POINTS[5] / "summary.json").stat().st_mtime == 946684800
    assert_same_sweep(cli_sweep, out)
    (out / POINTS[2] / "summary.json").unlink()
    args = [CLI, "sweep", config(3), "--out", str(out)] + [a for s in SETS for a in ("--set", s)]
    resumed = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert resumed.returncode == 0 and "6 points: 5 done before, 1 to run" in resumed.stderr, resumed.stderr
    assert_same_sweep(cli_sweep, out)


def test_refusals(tmp_path, cluster):
    with pytest.raises(ValueError, match=r"point controller.k=-5: .*controller.k"):
        subtask.sweep(config(3), ["controller.k=1,-5"], out=tmp_path / "bad", client=cluster)
    assert not (tmp_path / "bad").exists()
    with pytest.raises(ValueError, match="nothing to sweep"):
        subtask.sweep(config(3), ["controller.k=5"], out=tmp_path / "one")
    subtask.sweep(config(3), ["duration=0.05", "controller.k=1,2"], out=tmp_path / "s", quiet=True)
    with pytest.raises(ValueError, match="sweep.json holds another sweep"):
        subtask.sweep(config(3), ["duration=0.05", "controller.k=1,3"], out=tmp_path / "s", client=cluster)
    # A scheduler without workers: the sweep ends at its deadline, naming it.
    with local_cluster(0) as empty:
        start = time.monotonic()
        with pytest.raises(RuntimeError, match=r"no Dask worker joined the scheduler at tcp://127.0.0.1:\d+ within 1 s"):
            subtask.sweep(config(3), ["duration=0.05", "controller.k=1,2"], out=tmp_path / "t", client=empty,
                          worker_timeout=1)
        assert time.monotonic() - start < 30


@contextlib.contextmanager
def two_hosts():
    """Network namespaces a (10.79.0.1) and b (10.79.0.2) joined by a veth pair, made here and
    removed after; skips where the machine allows none (CI must)."""
    tag = str(os.getpid())
    a, b = f"st_dask_a{tag}", f"st_dask_b{tag}"
    if subprocess.run(["ip", "netns", "add", a], capture_output=True).returncode != 0:
        if os.environ.get("CI") == "true":
            pytest.fail("CI needs network namespaces (ip netns add failed)")
        pytest.skip("this machine does not allow network namespaces")
    try:
        for cmd in ([["ip", "netns", "add", b]],
                    [["ip", "link", "add", f"vd_a{tag}", "netns", a, "type", "veth", "peer", "name", f"vd_b{tag}",
                      "netns", b]],
                    [["ip", "-n", a, "addr", "add", "10.79.0.1/24", "dev", f"vd_a{tag}"],
                     ["ip", "-n", b, "addr", "add", "10.79.0.2/24", "dev", f"vd_b{tag}"]],
                    [["ip", "-n", ns, "link", "set", dev, "up"] for ns, dev in
                     ((a, f"vd_a{tag}"), (b, f"vd_b{tag}"), (a, "lo"), (b, "lo"))]):
            for c in cmd:
                subprocess.run(c, check=True, capture_output=True)
        yield a, b
    finally:
        for ns in (a, b):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)


def test_dask_across_hosts(tmp_path, cli_sweep):
    """The scheduler and this client on host a, two workers on host b: the points run on b."""
    with two_hosts() as (a, b), contextlib.ExitStack() as stack:
        log = tmp_path / "cluster.log"
        logs = stack.enter_context(open(log, "w"))

        def start(ns, *args):
            p = subprocess.Popen(["ip", "netns", "exec", ns, sys.executable, "-m", *args], stdout=logs, stderr=logs)
            stack.callback(lambda: (p.terminate(), p.wait(timeout=60)))

        start(a, "distributed.cli.dask_scheduler", "--host", "10.79.0.1", "--port", "8786", "--no-dashboard")
        start(b, "distributed.cli.dask_worker", "tcp://10.79.0.1:8786", "--host", "10.79.0.2", "--nworkers", "2",
              "--nthreads", "1", "--no-dashboard")
        client = f"""
import distributed, subtask
with distributed.Client("tcp://10.79.0.1:8786", timeout=60) as client:
    client.wait_for_workers(2, timeout=60)
    subtask.sweep({config(3)!r}, {SETS!r}, out={str(tmp_path / 's')!r}, client=client)
"""
        run = subprocess.run(["ip", "netns", "exec", a, sys.executable, "-c", client], capture_output=True, text=True,
                             timeout=300)
        assert run.returncode == 0, run.stderr + log.read_text()
    assert "6 to run on 2 Dask worker threads at tcp://10.79.0.1:8786" in run.stderr, run.stderr
    assert run.stderr.count(" done on tcp://10.79.0.2:") == 6, run.stderr
    assert_same_sweep(cli_sweep, tmp_path / "s")
