#!/usr/bin/python3
"""Joint calibration of the model values the thesis leaves out, over every figure at once.

Research tool, not part of the build or the tests (docs/results.md, "Calibration").
A parameter set is a model variant (a Lua file that base()s models/scout2_planar.lua
and changes fields) plus controller gains the thesis does not give; each set is judged
by running the examples the figures come from and scoring their figures against the
thesis. One objective, summed over the FIT figures; the HELD_OUT figures are computed
for the best sets only and reported as validation.

  /usr/bin/python3 tools/calibrate.py search N [SEED]   # N random sets (Latin hypercube)
  /usr/bin/python3 tools/calibrate.py refine N [SEED]   # N sets around the best so far
  /usr/bin/python3 tools/calibrate.py eval '{"pretension_n": 120, ...}'  # one set, every figure
  /usr/bin/python3 tools/calibrate.py best [K]          # the K best sets found so far

Results accumulate in $CALIB_DIR/results.jsonl (default /tmp/scoutsim_calibration);
runs go to its runs/ folder and are removed once scored. Uses every core (--jobs).
Environment: SCOUTSIM_BIN (default build/scoutsim), CALIB_DIR, JOBS.
"""
import hashlib
import json
import math
import os
import random
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

MAIN = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.environ.get("SCOUTSIM_BIN", os.path.join(MAIN, "build/scoutsim"))
DIR = os.environ.get("CALIB_DIR", "/tmp/scoutsim_calibration")
JOBS = int(os.environ.get("JOBS", os.cpu_count() or 2))
BASE_MODEL = os.path.join(MAIN, "models/scout2_planar.lua")

# The free values and the ranges we consider physically plausible (docs/results.md
# says why each range).
RANGES = {
    "pretension_n": (0.0, 250.0),      # spring preload per planar leg (a pair)
    "stance_on_m": (0.001, 0.015),     # potentiometer threshold for stance
    "stance_off_frac": (0.2, 0.8),     # flight threshold as a fraction of it
    "resistance_ohm": (0.3, 1.5),      # motor terminal resistance (not in Table 2.4)
    "lower_mass_kg": (0.15, 0.45),     # moving part of the 0.82 kg leg
    "joint_friction_n": (0.0, 100.0),  # Coulomb friction in the prismatic joint (§2.5.1)
    "kp_nm_per_rad": (80.0, 800.0),    # flight PD (not given)
    "kd_nms_per_rad": (0.5, 20.0),
    "k_x_s": (0.02, 0.2),              # Raibert speed gain, eq. 2-33 (not given)
}
LOG_RANGE = {"kp_nm_per_rad", "kd_nms_per_rad", "k_x_s"}


def model_lua(p):
    return f"""local m = base("{BASE_MODEL}")
m.name = "calibration_variant"
for _, leg in ipairs(m.legs) do
  leg.lower.mass_kg = {p['lower_mass_kg']}
  leg.upper.mass_kg = {0.82 - p['lower_mass_kg']}
  leg.spring.pretension_n = {p['pretension_n']}
  leg.spring.friction_n = {p['joint_friction_n']}
  leg.motor.terminal_resistance_ohm = {p['resistance_ohm']}
  leg.sensor.stance_on_m = {p['stance_on_m']}
  leg.sensor.stance_off_m = {p['stance_on_m'] * p['stance_off_frac']}
end
return m
"""


def run(example, p, tag, sets=(), three_d=False):
    """Runs examples/<example>.lua on the variant; returns (summary dict, log columns).
    three_d: the example runs models/scout2.lua, built here from the planar variant."""
    h = hashlib.sha1(json.dumps(p, sort_keys=True).encode()).hexdigest()[:12]
    d = os.path.join(DIR, "runs", h)
    os.makedirs(d, exist_ok=True)
    mp = os.path.join(d, "model.lua")
    if not os.path.exists(mp):
        open(mp, "w").write(model_lua(p))
    if three_d:
        text = open(os.path.join(MAIN, "models/scout2.lua")).read()
        mp3 = os.path.join(d, "model3d.lua")
        open(mp3, "w").write(text.replace('base("scout2_planar.lua")', f'base("{mp}")'))
        mp = mp3
    sp = os.path.join(d, f"{tag}.lua")
    open(sp, "w").write(f'local s = base("{MAIN}/examples/{example}.lua")\ns.model = "{mp}"\nreturn s\n')
    out = os.path.join(d, tag)
    cmd = [BIN, "run", sp, "--out", out, "--quiet", "--set", "log_rate_hz=100"]
    for k in ("kp_nm_per_rad", "kd_nms_per_rad"):
        cmd += ["--set", f"{k}={p[k]}"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, cwd=MAIN, capture_output=True, text=True)
    try:
        s = json.load(open(os.path.join(out, "summary.json")))
        cols = read_log(os.path.join(out, "log.csv"))
    except (OSError, ValueError):
        s, cols = {"crashed": True, "crash_time_s": 0, "error": "no output"}, {}
    return s, cols


def read_log(path, wanted=("t", "x", "back_stance", "pitch_deg", "front_toe_contact",
                           "back_toe_contact")):
    with open(path) as f:
        head = f.readline().strip().split(",")
        wanted = [c for c in wanted if c in head]  # a 3D log has no back_stance
        idx = [head.index(c) for c in wanted]
        cols = {c: [] for c in wanted}
        for line in f:
            v = line.split(",")
            for c, i in zip(wanted, idx):
                cols[c].append(float(v[i]))
    return cols


def speed_between(cols, t0, t1):
    t, x = cols["t"], cols["x"]
    i = next((k for k, v in enumerate(t) if v >= t0), None)
    j = next((k for k, v in enumerate(t) if v >= t1), len(t) - 1)
    if i is None or j <= i:
        return float("nan")
    return (x[j] - x[i]) / (t[j] - t[i])


def amplitude_between(cols, t0, t1):
    y = [p for tt, p in zip(cols["t"], cols["pitch_deg"]) if t0 <= tt < t1]
    return 0.5 * (max(y) - min(y)) if y else float("nan")


def phase_shares(cols):
    """Shares of the second half with no toe on the ground, and with both pairs down."""
    t = cols.get("t", [])
    if not t or "front_toe_contact" not in cols:
        return float("nan"), float("nan")
    half = t[-1] / 2
    rows = [(f, b) for tt, f, b in zip(t, cols["front_toe_contact"], cols["back_toe_contact"])
            if tt >= half]
    n = max(1, len(rows))
    return (sum(1 for f, b in rows if f < 0.5 and b < 0.5) / n,
            sum(1 for f, b in rows if f > 0.5 and b > 0.5) / n)


def failed_at(s):
    return s.get("crash_time_s") if s.get("crashed") else None


def band(value, lo, hi, scale):
    """0 inside [lo, hi], growing quadratically outside, in units of scale."""
    if value is None or not math.isfinite(value):
        return 25.0
    d = lo - value if value < lo else (value - hi if value > hi else 0.0)
    return (d / scale) ** 2


def steady(s, weight=25.0):
    """Penalty for a run that should not fail."""
    t = failed_at(s)
    return 0.0 if t is None else weight * (1.0 + (10.0 - min(t, 10.0)) / 10.0)


def evaluate(p, held_out=False):
    f = {}  # figure -> measured values
    cost = {}
    s, cols = run("bound_open_loop", p, "c1")
    flight, both = phase_shares(cols)
    f["c1"] = dict(v=s.get("mean_speed_mps"), amp=s.get("pitch_amplitude_deg"),
                   T=s.get("pitch_period_s"), fail=failed_at(s), flight=flight, both=both)
    # The thesis's C1 has four distinct phases (§2.2, Fig. 3-3): flights between the
    # stances, the pairs never down together.
    cost["c1"] = (steady(s) + band(f["c1"]["v"], 1.1, 1.3, 0.05) + band(f["c1"]["amp"], 5, 8.5, 0.75)
                  + band(f["c1"]["T"], 0.26, 0.32, 0.015) + band(flight, 0.08, 1, 0.02)
                  + band(both, 0, 0.01, 0.01))
    # The same bound on four legs (per-leg gains half the pair's), and C1 under the
    # induced kicks and with the sensor model: robustness, not figures of their own.
    half = [f"kp_nm_per_rad={p['kp_nm_per_rad'] / 2}", f"kd_nms_per_rad={p['kd_nms_per_rad'] / 2}"]
    s, _ = run("bound_3d", p, "c1_3d", half, three_d=True)
    f["c1_3d"] = dict(v=s.get("mean_speed_mps"), amp=s.get("pitch_amplitude_deg"), fail=failed_at(s))
    cost["c1_3d"] = (steady(s) + band(f["c1_3d"]["v"], 1.1, 1.3, 0.05)
                     + band(f["c1_3d"]["amp"], 5, 8.5, 0.75))
    for tag in ("induced_slip", "bound_open_loop_sensors"):
        s, _ = run(tag, p, tag)
        f[tag] = dict(v=s.get("mean_speed_mps"), fail=failed_at(s))
        cost[tag] = steady(s, 10.0)
    kx = f"k_x_s={p['k_x_s']}"
    s, _ = run("bound_closed_loop_ideal", p, "ideal", [kx, "duration_s=20"])
    f["ideal"] = dict(v=s.get("mean_speed_mps"), amp=s.get("pitch_amplitude_deg"), fail=failed_at(s))
    cost["ideal"] = steady(s) + band(f["ideal"]["v"], 1.0, 1.4, 0.05) + band(f["ideal"]["amp"], 5, 11, 1.0)
    s, _ = run("bound_closed_loop_friction", p, "fric", [kx])
    f["fric"] = dict(fail=failed_at(s), reason=s.get("crash_reason"))
    # Fig. 2-21: it crashes "after a few running steps": within 3 s of the switch at 3 s.
    cost["fric"] = 0.0 if (failed_at(s) is not None and failed_at(s) <= 6) else 9.0
    s, _ = run("bound_closed_loop_slip", p, "slip", [kx])
    f["slip"] = dict(v=s.get("mean_speed_mps"), amp=s.get("pitch_amplitude_deg"), fail=failed_at(s))
    dv = (f["ideal"]["v"] or 0) - (f["slip"]["v"] or 0)
    cost["slip"] = steady(s) + band(dv, 0.05, 0.35, 0.05) + band(f["slip"]["amp"], 0, 11, 1.0)
    s, _ = run("bound_closed_loop", p, "motor", [kx])
    f["motor"] = dict(v=s.get("mean_speed_mps"), amp=s.get("pitch_amplitude_deg"), fail=failed_at(s))
    cost["motor"] = steady(s) + band(f["motor"]["v"], 0.8, 1.15, 0.05) + band(f["motor"]["amp"], 0, 11, 1.0)
    s, _ = run("bound_closed_loop", p, "motor09", [kx, "desired_speed_mps=0.9"])
    f["motor09"] = dict(v=s.get("mean_speed_mps"), fail=failed_at(s))
    cost["motor09"] = steady(s) + band((f["motor"]["v"] or 0) - (f["motor09"]["v"] or 0), 0.15, 9, 0.05)
    s, cols = run("speed_by_torque", p, "torque", [kx])
    steps = [speed_between(cols, a, b) if cols else float("nan") for a, b in ((1, 2), (3.5, 5), (6.5, 8))]
    f["torque"] = dict(steps=steps, fail=failed_at(s))
    cost["torque"] = (steady(s) + band(steps[0], 0.3, 0.5, 0.05) + band(steps[1], 0.7, 0.9, 0.05)
                      + band(steps[2], 0.95, 1.2, 0.05))
    s, _ = run("pitch_control", p, "pitch", [kx])
    f["pitch"] = dict(amp=s.get("pitch_amplitude_deg"), err=s.get("speed_abs_error_mps"), fail=failed_at(s))
    cost["pitch"] = steady(s) + band(f["pitch"]["amp"], 0, 7.5, 0.75) + band(f["pitch"]["err"], 0, 0.35, 0.05)
    total = sum(cost.values())
    result = dict(params=p, cost=total, parts=cost, figures=f)
    if held_out:
        result["held_out"] = held_out_figures(p)
    return result


def held_out_figures(p):
    """Figures kept out of the fit: the stance-time trend (§2.5.4), the pitch of the
    offset steps (Fig. 2-26) and the jump (Fig. 2-29)."""
    kx = f"k_x_s={p['k_x_s']}"
    h = {}
    s, cols = run("speed_by_torque", p, "torque_full", [kx, "log_rate_hz=1000"])
    t, st = cols.get("t", []), cols.get("back_stance", [])
    stances, start = [], None
    for i in range(1, len(t)):
        if st[i] > 0.5 and st[i - 1] <= 0.5:
            start = t[i]
        elif st[i] <= 0.5 and st[i - 1] > 0.5 and start is not None:
            stances.append((start, t[i] - start))
    h["stance_s_by_step"] = [
        sum(d for t0, d in stances if a <= t0 < b) / max(1, sum(1 for t0, _ in stances if a <= t0 < b))
        for a, b in ((1, 2), (3.5, 5), (6.5, 8))]
    s, cols = run("speed_by_offsets", p, "offsets", [kx])
    h["offset_speeds"] = [speed_between(cols, a + 1.5, a + 3) for a in (3, 6, 9, 12, 15)] if cols else []
    h["offset_pitch"] = [amplitude_between(cols, a + 1.5, a + 3) for a in (3, 6, 9, 12, 15)] if cols else []
    h["offsets_fail"] = failed_at(s)
    s, _ = run("jump", p, "jump", [kx])
    cs, pk = s.get("cycle_start_s", []), s.get("cycle_peak_heights_m", [])
    before = [y for c, y in zip(cs, pk) if 3 <= c < 5]
    after = [y for c, y in zip(cs, pk) if 5 <= c < 6.5]
    h["jump_rise_cm"] = 100 * (max(after) - sum(before) / len(before)) if before and after else None
    h["jump_fail"] = failed_at(s)
    return h


def evaluate_and_clean(p, held_out=False):
    r = evaluate(p, held_out)
    h = hashlib.sha1(json.dumps(p, sort_keys=True).encode()).hexdigest()[:12]
    shutil.rmtree(os.path.join(DIR, "runs", h), ignore_errors=True)
    return r


def latin_hypercube(n, rng):
    cols = {}
    for k in RANGES:
        u = [(i + rng.random()) / n for i in range(n)]
        rng.shuffle(u)
        cols[k] = u
    sets = []
    for i in range(n):
        p = {}
        for k, (lo, hi) in RANGES.items():
            u = cols[k][i]
            p[k] = lo * (hi / lo) ** u if k in LOG_RANGE else lo + (hi - lo) * u
        sets.append({k: round(v, 5) for k, v in p.items()})
    return sets


def load_results():
    path = os.path.join(DIR, "results.jsonl")
    if not os.path.exists(path):
        return []
    return [json.loads(line) for line in open(path) if line.strip()]


def around_best(n, rng, k=8):
    best = sorted(load_results(), key=lambda r: r["cost"])[:k]
    sets = []
    for i in range(n):
        centre = best[i % len(best)]["params"]
        p = {}
        for key, (lo, hi) in RANGES.items():
            width = 0.08 * (hi - lo)
            p[key] = round(min(hi, max(lo, centre[key] + rng.gauss(0, width))), 5)
        sets.append(p)
    return sets


def run_sets(sets):
    os.makedirs(DIR, exist_ok=True)
    path = os.path.join(DIR, "results.jsonl")
    with ThreadPoolExecutor(JOBS) as pool, open(path, "a") as out:
        for i, r in enumerate(pool.map(evaluate_and_clean, sets)):
            out.write(json.dumps(r) + "\n")
            out.flush()
            print(f"{i + 1}/{len(sets)} cost {r['cost']:.2f}", file=sys.stderr)


def show(r):
    print(f"cost {r['cost']:.2f}  " + "  ".join(f"{k} {v:.2f}" for k, v in r["parts"].items()))
    print("  params " + json.dumps(r["params"]))
    print("  figures " + json.dumps(r["figures"]))
    if "held_out" in r:
        print("  held out " + json.dumps(r["held_out"]))


def main():
    cmd = sys.argv[1] if len(sys.argv) > 1 else "best"
    if cmd in ("search", "refine"):
        n = int(sys.argv[2])
        rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 1)
        run_sets(latin_hypercube(n, rng) if cmd == "search" else around_best(n, rng))
    elif cmd == "eval":
        p = dict((k, (lo + hi) / 2) for k, (lo, hi) in RANGES.items())
        p.update(json.loads(sys.argv[2]))
        show(evaluate_and_clean(p, held_out=True))
    elif cmd == "best":
        k = int(sys.argv[2]) if len(sys.argv) > 2 else 5
        for r in sorted(load_results(), key=lambda r: r["cost"])[:k]:
            show(r)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
