#!/usr/bin/python3
"""Two runs one after the other against the same two runs in two Python threads (the
module releases the GIL while simulating), with the CPU time the process got, which
says how many cores it had. Usage, from the checkout after a build:

    PYTHONPATH=build/python /usr/bin/python3 tools/threads_bench.py [DURATION_S [REPEATS]]
"""

import os
import sys
import threading
import time

import scoutsim

SCENARIO = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                        "examples", "bound_open_loop.lua")


def one(i, duration_s):
    return scoutsim.run(SCENARIO, set={"stance_torque_back_nm": -35 + i}, duration=duration_s)


def timed(f):
    c0, t0 = time.process_time(), time.perf_counter()
    f()
    return time.perf_counter() - t0, time.process_time() - c0


def in_threads(duration_s):
    threads = [threading.Thread(target=one, args=(i, duration_s)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def main():
    duration_s = float(sys.argv[1]) if len(sys.argv) > 1 else 40
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    print(f"2 runs of {duration_s:g} s of {SCENARIO}; load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    for _ in range(repeats):
        seq, seq_cpu = timed(lambda: [one(i, duration_s) for i in range(2)])
        par, par_cpu = timed(lambda: in_threads(duration_s))
        print(f"one after the other {seq:5.2f} s wall ({seq_cpu / seq:.2f} cores busy), "
              f"two threads {par:5.2f} s wall ({par_cpu / par:.2f} cores busy): "
              f"speed-up {seq / par:.2f}x")


if __name__ == "__main__":
    main()
