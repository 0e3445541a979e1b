#!/usr/bin/env python3
"""A golden-image suite, three ways, interleaved (docs/benchmarks.md, "Suites"):

  check     one `glint check SUITE` process: one device, one pipeline cache, lavapipe's JIT once
  render    one `glint render` process per case, as a shell loop would do it
  gl        one GL fixed-function peer process per case (bench/osmesa_peer.cpp, --once), with
            Gouraud standing in for Phong (GL 1.x has no per-pixel lighting)
  gl2       the same, with the peer's OpenGL 2 per-pixel program for the Phong cases
  shards2   `glint check --shard 1/2` and `--shard 2/2` at the same time (throughput of 2 vs 1)

Every variant renders the same cases at the same sizes (read from a check run's report.json).
Each repetition runs every variant once, in turn, so that machine load falls on all of them
alike; the table gives medians of wall time and of CPU time (user + sys of the child
processes). On a loaded machine wall time says little about scaling, so the shard row also gives
the CPU time of the busier shard: with one core per shard (--lp-threads 1) and the cores free,
that is the wall time two shards would take, and one process's CPU time over it is the
throughput ratio two cores would give.

  python3 bench/suite_bench.py --build build --suite tests/lecture_suite.json --reps 3
  python3 bench/suite_bench.py --build build --width 768 --lp-threads 1 --skip-gl --reps 3

--width W makes a heavier suite of the same scenes x 3 modes at W pixels wide (goldens blessed
into a temporary folder first), where the frames, not the start-up, dominate; --lp-threads N sets
lavapipe's LP_NUM_THREADS for every variant (1: one core per process, so 2 shards use 2 cores).
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(fn):
    """Wall seconds, CPU seconds of the children, and what fn returns (the busier shard's CPU)."""
    t, c = time.perf_counter(), children_cpu()
    extra = fn()
    return time.perf_counter() - t, children_cpu() - c, extra


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--suite", default="tests/lecture_suite.json")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--skip-gl", action="store_true")
    ap.add_argument("--width", type=int, default=0)
    ap.add_argument("--lp-threads", type=int, default=0)
    a = ap.parse_args()
    glint = os.path.join(a.build, "glint")
    peer = os.path.join(a.build, "bench", "glint_osmesa_peer")
    tmp = tempfile.mkdtemp(prefix="glint-suite-bench-")
    env = dict(os.environ)
    env.pop("CI", None)
    if a.lp_threads:
        env["LP_NUM_THREADS"] = str(a.lp_threads)
    if a.width:
        scenes = os.path.relpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "lecture"), tmp)
        a.suite = os.path.join(tmp, "suite.json")
        with open(a.suite, "w") as f:
            json.dump({"name": f"lecture-{a.width}", "cases": [{"scene": scenes + "/*.json", "width": a.width,
                       "shading": ["flat", "gouraud", "phong"], "golden": "golden/{name}.png"}]}, f)
        run([glint, "check", a.suite, "-q", "--update", "--out", os.path.join(tmp, "bless")], env=env)

    run([glint, "check", a.suite, "-q", "--out", os.path.join(tmp, "probe")], env=env)
    with open(os.path.join(tmp, "probe", "report.json")) as f:
        cases = json.load(f)["cases"]

    def check():
        run([glint, "check", a.suite, "-q", "--out", os.path.join(tmp, "check")], env=env)

    def render():
        for c in cases:
            run([glint, "render", c["scene"], "-q", "--shading", c["shading"], "--size", f"{c['width']}x{c['height']}",
                 "-o", os.path.join(tmp, "render-" + c["name"] + ".png")], env=env)

    def gl(per_pixel=False):
        for c in cases:
            mode = "gouraud" if c["shading"] == "phong" and not per_pixel else c["shading"]
            run([peer, c["scene"], "--shading", mode, "--size", f"{c['width']}x{c['height']}", "--once",
                 "--out", os.path.join(tmp, "gl-" + c["name"] + ".png")], env=env)

    def shards2():
        procs = [subprocess.Popen([glint, "check", a.suite, "-q", "--shard", f"{k}/2", "--out", os.path.join(tmp, f"shard{k}")],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env) for k in (1, 2)]
        busiest = 0.0
        for p in procs:
            _, status, usage = os.wait4(p.pid, 0)
            p.returncode = os.waitstatus_to_exitcode(status)
            if p.returncode != 0:
                sys.exit(f"a shard failed ({p.returncode})")
            busiest = max(busiest, usage.ru_utime + usage.ru_stime)
        return busiest

    variants = [("check", check), ("render", render), ("shards2", shards2)]
    if not a.skip_gl:
        variants.append(("gl", gl))
        variants.append(("gl2", lambda: gl(per_pixel=True)))
    times = {name: [] for name, _ in variants}
    cpus = {name: [] for name, _ in variants}
    busiest = []
    for rep in range(a.reps):
        for name, fn in variants:
            wall, cpu, extra = timed(fn)
            times[name].append(wall)
            cpus[name].append(cpu)
            if name == "shards2":
                busiest.append(extra)
            print(f"rep {rep + 1} {name}: {wall:.2f} s wall, {cpu:.2f} s CPU", file=sys.stderr)
    med = {k: statistics.median(v) for k, v in times.items()}
    cpu = {k: statistics.median(v) for k, v in cpus.items()}
    n = len(cases)
    print(f"| variant | {n} cases: wall, median of {a.reps} | CPU (user+sys) | wall vs one `glint check` |")
    print("|---|---:|---:|---:|")
    labels = {"check": "one `glint check` process", "render": f"{n} `glint render` processes",
              "gl": f"{n} GL fixed-function peer processes", "gl2": f"{n} GL peer processes, GL 2 per-pixel for Phong",
              "shards2": "2 shards at once (`--shard 1/2`, `2/2`)"}
    for name, _ in variants:
        print(f"| {labels[name]} | {med[name]:.2f} s | {cpu[name]:.2f} s | {med[name] / med['check']:.2f}x |")
    print()
    b = statistics.median(busiest)
    print(f"render / check = {med['render'] / med['check']:.2f}x wall, {cpu['render'] / cpu['check']:.2f}x CPU; "
          + (f"gl / check = {med['gl'] / med['check']:.2f}x wall, {cpu['gl'] / cpu['check']:.2f}x CPU; " if "gl" in med else "")
          + (f"gl2 / check = {med['gl2'] / med['check']:.2f}x wall, {cpu['gl2'] / cpu['check']:.2f}x CPU; " if "gl2" in med else "")
          + f"2 shards / 1: {med['check'] / med['shards2']:.2f}x measured wall throughput; busier shard {b:.2f} s CPU, "
          + f"so {cpu['check'] / b:.2f}x on two free cores")
    print("raw: " + json.dumps({"wall": {k: [round(x, 3) for x in v] for k, v in times.items()},
                                "cpu": {k: [round(x, 3) for x in v] for k, v in cpus.items()},
                                "busier_shard_cpu": [round(x, 3) for x in busiest]}))


if __name__ == "__main__":
    main()
