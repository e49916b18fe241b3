#!/usr/bin/env python3
"""The planner at use-case scale (issue 16): the videocall with N halls and M
patients (bench/planner/scale_videocall.h, each patient in 3 halls), planned by
optio and by any peer planner in the same run; prints wall time, CPU time, peak
resident memory (each process's own, from /usr/bin/time) and plan length beside
the shortest plan's length.

  bench/planner/scale.py --optio build/src/cli/optio \
      --generator build/bench/planner/bench_planner_scale_videocall \
      --peer "$PEERS_DIR/mff21/ff -s 0 -o {domain} -f {problem}" --peer-name metricff21 \
      --peer "$PEERS_DIR/downward/fast-downward.py --alias lama-first --plan-file {plan} {domain} {problem}" \
      --peer-name lama-first

PEERS_DIR is wherever the peer planners were built (outside the repository).
{domain}, {problem} and {plan} are replaced by paths; the plan is read from
{plan} if the peer wrote it, else from its stdout (IPC lines or FF's "step N:").
"""
import argparse
import os
import re
import resource
import shlex
import signal
import subprocess
import sys
import tempfile

TIME_FORMAT = "%e %U %S %M"  # wall s, user s, sys s, max RSS KB


def timed(cmd, limit, cwd, cpu_limit=0.0, memory_mb=0):
    def limit_cpu():
        # Inherited by every process of the planner (each of Fast Downward's
        # translator and search gets the limits on its own).
        if cpu_limit:
            seconds = max(1, int(cpu_limit))
            resource.setrlimit(resource.RLIMIT_CPU, (seconds, seconds + 1))
        if memory_mb:
            resource.setrlimit(resource.RLIMIT_AS, (memory_mb << 20, memory_mb << 20))

    with tempfile.NamedTemporaryFile("r", suffix=".time") as times:
        try:
            proc = subprocess.run(["/usr/bin/time", "-o", times.name, "-f", TIME_FORMAT] + cmd,
                                  capture_output=True, text=True, timeout=limit, cwd=cwd,
                                  preexec_fn=limit_cpu if cpu_limit or memory_mb else None)
        except subprocess.TimeoutExpired:
            return None, "", "time_limit"
        text = times.read()
    fields = text.split()[-4:]
    wall, user, system, rss = (float(fields[0]), float(fields[1]), float(fields[2]), int(fields[3]))
    signalled = re.search(r"terminated by signal (\d+)", text)
    failure = ""
    if signalled and int(signalled.group(1)) in (signal.SIGXCPU, signal.SIGKILL) and cpu_limit:
        failure = "cpu_limit"
    return {"wall": wall, "cpu": user + system, "rss_mb": rss / 1024.0, "rc": proc.returncode}, proc.stdout, failure


def plan_length(stdout, plan_file):
    text = ""
    for candidate in sorted(p for p in os.listdir(os.path.dirname(plan_file))
                            if p.startswith(os.path.basename(plan_file))):
        with open(os.path.join(os.path.dirname(plan_file), candidate)) as f:
            text = f.read()  # the last of plan, plan.1, ... (anytime peers)
    if not text:
        text = stdout
    steps = re.findall(r"^\s*(?:step\s+)?\d+:\s*\(?[A-Za-z]", text, re.M | re.I)
    if steps:
        return len(steps)
    return len([l for l in text.splitlines() if l.strip().startswith("(")])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--optio", required=True)
    ap.add_argument("--generator", required=True, help="bench_planner_scale_videocall")
    ap.add_argument("--sizes", default="10x5,200x100,1000x300", help="HALLSxPATIENTS,...")
    ap.add_argument("--sought", type=int, default=1, help="patients to attend (1: the videocall's one)")
    ap.add_argument("--time-limit", type=float, default=120.0, help="wall seconds per planner and task")
    ap.add_argument("--cpu-limit", type=float, default=0.0,
                    help="CPU seconds per process (RLIMIT_CPU); fairer than wall time on a loaded machine")
    ap.add_argument("--memory-limit", type=int, default=0, help="MB of address space per process (RLIMIT_AS)")
    ap.add_argument("--peer", action="append", default=[])
    ap.add_argument("--peer-name", action="append", default=[])
    args = ap.parse_args()
    args.optio, args.generator = os.path.abspath(args.optio), os.path.abspath(args.generator)
    planners = [("optio", [args.optio, "plan", "{domain}", "{problem}", "--out", "{plan}"])]
    for i, peer in enumerate(args.peer):
        name = args.peer_name[i] if i < len(args.peer_name) else f"peer{i + 1}"
        planners.append((name, shlex.split(peer)))
    print(f"# load before the run: {os.getloadavg()[0]:.2f} (1-minute average, {os.cpu_count()} cores)")
    print("| task | planner | status | wall s | CPU s | peak RSS MB | plan length (shortest) |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for size in args.sizes.split(","):
            halls, patients = size.split("x")
            task_dir = os.path.join(work, size)
            shortest = subprocess.run([args.generator, halls, patients, task_dir, "3", str(args.sought)],
                                      check=True, capture_output=True, text=True).stdout.strip()
            domain, problem = os.path.join(task_dir, "domain.pddl"), os.path.join(task_dir, "problem.pddl")
            for name, template in planners:
                run_dir = os.path.join(task_dir, name)
                os.makedirs(run_dir)
                plan = os.path.join(run_dir, "plan")
                cmd = [t.replace("{domain}", domain).replace("{problem}", problem).replace("{plan}", plan)
                       for t in template]
                result, stdout, failure = timed(cmd, args.time_limit, run_dir, args.cpu_limit, args.memory_limit)
                if result is None:
                    print(f"| {size} | {name} | {failure} | >{args.time_limit:g} | | | |")
                    continue
                length = plan_length(stdout, plan)
                status = "solved" if result["rc"] == 0 and length > 0 else failure or f"exit {result['rc']}"
                print(f"| {size} | {name} | {status} | {result['wall']:.2f} | {result['cpu']:.2f} | "
                      f"{result['rss_mb']:.0f} | {length} ({shortest}) |", flush=True)
    print(f"# load after the run: {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
