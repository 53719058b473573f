#!/usr/bin/python3
"""Wall time of a batch of runs on a LocalCluster (2 worker processes, 1 thread each)
through bindings/python/scoutsim/dask_runner.py, against the same runs made one after
the other with the binary. Usage (from the checkout, after a build):

    /usr/bin/python3 tools/dask_bench.py [RUNS [DURATION_S]]     # default 8 runs of 5 s
"""

import json
import os
import subprocess
import sys
import tempfile
import time

import distributed

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.environ.get("SCOUTSIM_BIN", os.path.join(SOURCE, "build", "scoutsim"))
RUNNER = os.path.join(SOURCE, "bindings", "python", "scoutsim", "dask_runner.py")


def args(i, duration_s, out):
    return ["run", "examples/bound_open_loop.lua", "--quiet", "--out", out, "--duration",
            str(duration_s), "--set", f"stance_torque_back_nm={-40 + i}"]


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 8
    duration_s = float(sys.argv[2]) if len(sys.argv) > 2 else 5
    with tempfile.TemporaryDirectory(prefix="scoutsim_dask_bench_") as tmp:
        t0 = time.monotonic()
        for i in range(n):
            subprocess.run([BIN] + args(i, duration_s, os.path.join(tmp, "direct", str(i))),
                           cwd=SOURCE, check=True)
        direct_s = time.monotonic() - t0
        batch = {"scoutsim": BIN, "cwd": SOURCE, "runs": [
            {"id": f"{i:04d}", "dir": os.path.join(tmp, "runs", f"{i:04d}"),
             "args": args(i, duration_s, "OUT")} for i in range(n)]}
        path = os.path.join(tmp, "dask_batch.json")
        with open(path, "w") as f:
            json.dump(batch, f)
        t0 = time.monotonic()
        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                      dashboard_address=None) as cluster:
            start_s = time.monotonic() - t0
            t1 = time.monotonic()
            subprocess.run([sys.executable, RUNNER, "--scheduler", cluster.scheduler_address,
                            "--batch", path], check=True, stdout=subprocess.DEVNULL)
            batch_s = time.monotonic() - t1
        print(f"{n} runs of {duration_s:g} s (examples/bound_open_loop.lua)")
        print(f"one after the other, the binary    {direct_s:6.2f} s wall")
        print(f"LocalCluster start (2 processes)   {start_s:6.2f} s wall")
        print(f"dask_runner.py on it               {batch_s:6.2f} s wall "
              f"(connecting and importing distributed included)")
        print(f"load average (1 min)               {os.getloadavg()[0]:6.2f} "
              f"on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
