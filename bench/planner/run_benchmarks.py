#!/usr/bin/env python3
"""Runs `optio plan` over the full benchmark set and prints per-domain coverage
and median times; with --peer, runs a peer planner on the same problems in the
same run (through `optio plan --planner external`, so both planners' plans go
through the same validator and both times are whole-process wall clock).

  bench/planner/run_benchmarks.py --time-limit 60 --jobs 2 \
      --peer "$PEERS_DIR/mff21/ff -s 0 -o {domain} -f {problem}" --peer-name metricff21 \
      --peer "$PEERS_DIR/downward/fast-downward.py --alias lama-first --plan-file {plan} {domain} {problem}" \
      --peer-name lama-first

The set is --benchmarks DIR, else $OPTIO_BENCHMARKS_DIR, else ../shared/benchmarks
beside the repository (tests/corpus holds only the few problems the tests use).
PEERS_DIR is wherever the peer planners were built (outside the repository).

--peer and --peer-name may be given several times (names pair up in order).
--jobs N runs N domains at once (each domain's problems stay in order).
--no-optio runs only the peers; --summarize A.csv B.csv prints the table of
several runs' rows together.

Within a domain, problems run in increasing order; a planner's series stops
after --stop-after consecutive unsolved problems (the rest count as unsolved),
as in the set's baseline/ folder.

--cpu-limit S holds each planner's whole process tree to S CPU seconds (fair on
a loaded machine, where wall time is mostly waiting for a core); the wall limit
is then only a backstop (--wall-limit, default 5 S + 30). Without it,
--time-limit is a wall-clock limit, as in the earlier runs.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import re
import resource
import select
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def instance_number(name):
    m = re.search(r"(\d+)", name)
    return int(m.group(1)) if m else 0


CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def domain_of(folder, problem):
    """The problem's own instance-N-domain.pddl where the domain has one per
    problem (parc-printer, pathways in the wild set), else domain.pddl."""
    own = os.path.join(folder, problem[:-len(".pddl")] + "-domain.pddl")
    return own if os.path.isfile(own) else os.path.join(folder, "domain.pddl")


def problems_of(folder):
    """instance-N.pddl in increasing N, where a domain file goes with them."""
    problems = sorted((p for p in os.listdir(folder) if re.fullmatch(r"instance-\d+\.pddl", p)), key=instance_number)
    return [p for p in problems if os.path.isfile(domain_of(folder, p))]


def session_processes(sid):
    """(pid, CPU seconds) of every live process of session sid: its own time
    and that of the children it has reaped, so the tree's total is the sum."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:  # gone meanwhile
            continue
        # after the command name: state ppid pgrp session ... utime(12) stime cutime cstime
        if int(fields[3]) == sid:
            out.append((int(entry), sum(int(t) for t in fields[11:15]) / CLOCK_TICKS))
    return out


def run_one(optio, domain, problem, args, peer=None):
    # With --cpu-limit the planner's whole process tree (optio, and for a peer
    # its shell, driver and subprocesses) is held to that much CPU time; the
    # wall limit, given to optio as its own --time-limit, is only a backstop
    # so that a loaded machine does not count as the planner's slowness.
    wall_limit = args.wall_limit if args.cpu_limit else args.time_limit
    cmd = [optio, "plan", domain, problem, "--json", "--time-limit", f"{wall_limit:g}"]
    if args.memory_limit:
        cmd += ["--memory-limit", str(args.memory_limit)]
    if peer:
        cmd += ["--planner", "external", "--command", peer]
    elif args.search:
        cmd += ["--search", args.search]

    def limit_cpu():
        # Only a backstop: the poll below holds the tree (optio and a peer alike)
        # to the limit. On this VM the kernel's RLIMIT_CPU clock runs 5-12 % ahead
        # of the rusage and /proc times, so a limit of N + 1 s stopped optio at
        # 9.3-9.9 s of a 10 s budget while the polled peers got their full 10 s.
        seconds = int(2 * args.cpu_limit) + 5
        resource.setrlimit(resource.RLIMIT_CPU, (seconds, seconds + 1))

    start = time.monotonic()
    with tempfile.TemporaryFile("w+") as out_file:
        # A session of its own, so every descendant can be found and killed
        # (optio puts an external planner in a process group of its own).
        proc = subprocess.Popen(cmd, stdout=out_file, stderr=subprocess.DEVNULL, text=True,
                                start_new_session=True, preexec_fn=limit_cpu if args.cpu_limit else None)
        killed, tree_cpu = "", 0.0
        exited = os.pidfd_open(proc.pid)  # readable once optio ends: the wall time is not a poll late
        while True:
            select.select([exited], [], [], 0.1)  # ends at exit, else polls the process table
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid == proc.pid:
                break
            members = session_processes(proc.pid) if args.cpu_limit else [(proc.pid, 0.0)]
            tree_cpu = max(tree_cpu, sum(c for _, c in members))
            over_cpu = args.cpu_limit and tree_cpu > args.cpu_limit
            if over_cpu or time.monotonic() - start > wall_limit + 10:
                killed = "cpu_limit" if over_cpu else "time_limit"
                for member, _ in members:
                    try:
                        os.kill(member, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
                _, status, usage = os.wait4(proc.pid, 0)
                break
        seconds = time.monotonic() - start
        for member, _ in session_processes(proc.pid):  # strays whose parent is gone
            try:
                os.kill(member, signal.SIGKILL)
            except ProcessLookupError:
                pass
        os.close(exited)
        proc.returncode = 0
        out_file.seek(0)
        out = out_file.read()
    # wait4 gives this child's own CPU time (its waited-for descendants
    # included), so it stays right when several domains run at once; a killed
    # tree's descendants are never waited for, so take the polled total too.
    cpu = max(usage.ru_utime + usage.ru_stime, tree_cpu)
    row = {"status": "crashed", "seconds": seconds, "cpu_seconds": cpu, "plan_length": "", "expansions": "", "peak_memory_mb": ""}
    try:
        j = json.loads(out)
        row["status"] = j["status"]
        row["plan_length"] = j.get("length", "")
        row["expansions"] = j["statistics"].get("expansions", "") if not peer else ""
        row["peak_memory_mb"] = j["statistics"].get("peak_memory_mb", "")
    except (ValueError, KeyError):
        pass
    rlimit_hit = args.cpu_limit and os.WIFSIGNALED(status) and (
        os.WTERMSIG(status) == signal.SIGXCPU or (os.WTERMSIG(status) == signal.SIGKILL and cpu > args.cpu_limit))
    if killed or rlimit_hit:
        row["status"] = killed or "cpu_limit"
    if args.cpu_limit and row["status"] == "solved" and cpu > args.cpu_limit:
        row["status"] = "cpu_limit"  # ended between two polls, but over the limit
    row["solved"] = 1 if row["status"] == "solved" else 0
    return row


def print_summary(rows, domains, names, args):
    peers = names[1:]

    def cell(name, d):
        rs = [r for r in rows if r["planner"] == name and r["domain"] == d]
        solved = [float(r["seconds"]) for r in rs if int(r["solved"])]
        cpu = [float(r["cpu_seconds"]) for r in rs if int(r["solved"]) and r.get("cpu_seconds") not in ("", None)]
        med = f"{statistics.median(solved):.2f}" if solved else "-"
        if cpu:
            med += f" ({statistics.median(cpu):.2f} cpu)"
        return len(solved), len(rs), med

    def ratios(d, peer):
        def times(name, key):
            return {r["problem"]: float(r[key]) for r in rows
                    if r["planner"] == name and r["domain"] == d and int(r["solved"]) and r.get(key) not in ("", None)}
        out = []
        for key in ("seconds", "cpu_seconds"):
            ours, theirs = times("optio", key), times(peer, key)
            common = [ours[p] / max(theirs[p], 1e-3) for p in ours if p in theirs]
            out.append(f"{statistics.median(common):.2f}" if common else "-")
        return f" {out[0]}, {out[1]} |"

    limits = sorted(set(r.get("time_limit", "") for r in rows) - {""})
    limit = ", ".join(limits) if limits else f"{args.time_limit:g}"
    cpu_limits = sorted(set(r.get("cpu_limit") or "" for r in rows) - {""})
    cpu_limit = f"{', '.join(cpu_limits)} s CPU (wall backstop {limit} s)" if cpu_limits else f"{limit} s (wall)"
    print(f"\nper-problem time limit {cpu_limit}, memory {args.memory_limit} MB; "
          "cell = solved/problems, median wall s (median cpu s)\n")
    print("| domain |" + "".join(f" {n} |" for n in names) +
          "".join(f" optio/{p} (wall, cpu) |" for p in peers))
    print("|---|" + "---|" * (len(names) + len(peers)))
    totals = {name: 0 for name in names}
    for d in domains:
        line = f"| {d} |"
        for name in names:
            s, n, med = cell(name, d)
            totals[name] += s
            line += f" {s}/{n} {med} |"
        for peer in peers:
            line += ratios(d, peer)
        print(line)
    print("| **total** |" + "".join(f" {totals[name]} |" for name in names) + " |" * len(peers))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--optio", default=os.path.join(ROOT, "build", "src", "cli", "optio"))
    ap.add_argument("--benchmarks", default=os.environ.get("OPTIO_BENCHMARKS_DIR")
                    or os.path.join(os.path.dirname(ROOT), "shared", "benchmarks"),
                    help="the full benchmark set (default: $OPTIO_BENCHMARKS_DIR, else ../shared/benchmarks)")
    ap.add_argument("--time-limit", type=float, default=10.0,
                    help="wall seconds per problem (without --cpu-limit, the only limit)")
    ap.add_argument("--cpu-limit", type=float, default=0.0,
                    help="CPU seconds per problem for the planner's whole process tree (RLIMIT_CPU on optio, "
                         "and the tree's total polled); the wall limit is then --wall-limit")
    ap.add_argument("--wall-limit", type=float, default=None,
                    help="with --cpu-limit: wall seconds as a backstop (default: 5 x the CPU limit + 30)")
    ap.add_argument("--memory-limit", type=int, default=4096)
    ap.add_argument("--search", default="")
    ap.add_argument("--domains", nargs="*", default=None)
    ap.add_argument("--peer", action="append", default=[],
                    help='command template, e.g. "ff -o {domain} -f {problem}" (repeatable)')
    ap.add_argument("--peer-name", action="append", default=[], help="name of the peer at the same position")
    ap.add_argument("--jobs", type=int, default=1, help="domains run at once")
    ap.add_argument("--stop-after", type=int, default=3)
    ap.add_argument("--no-optio", action="store_true",
                    help="run only the peers (their rows can later be merged with --summarize)")
    ap.add_argument("--csv", default="planner-benchmarks.csv")
    ap.add_argument("--summarize", nargs="*", default=None, help="only print the table from these CSV files")
    args = ap.parse_args()
    if args.cpu_limit and args.wall_limit is None:
        args.wall_limit = 5 * args.cpu_limit + 30

    if args.summarize:
        rows = []
        for path in args.summarize:
            with open(path) as f:
                rows += list(csv.DictReader(f))
        names = list(dict.fromkeys(r["planner"] for r in rows))
        if "optio" in names:  # ratios are optio's against each peer, whatever order the files came in
            names = ["optio"] + [n for n in names if n != "optio"]
        domains = sorted(set(r["domain"] for r in rows))
        print_summary(rows, domains, names, args)
        return

    # Absolute: a peer runs in a directory of its own (optio plan --planner external).
    args.benchmarks = os.path.abspath(args.benchmarks)
    if not os.path.isdir(args.benchmarks):
        sys.exit(f"run_benchmarks.py: no benchmark set at {args.benchmarks}: "
                 "pass --benchmarks DIR or set OPTIO_BENCHMARKS_DIR (docs/benchmarks.md)")
    domains = args.domains or sorted(
        d for d in os.listdir(args.benchmarks)
        if os.path.isdir(os.path.join(args.benchmarks, d)) and problems_of(os.path.join(args.benchmarks, d)))
    names = args.peer_name + [f"peer{i + 1}" for i in range(len(args.peer_name), len(args.peer))]
    planners = ([] if args.no_optio else [("optio", None)]) + list(zip(names, args.peer))
    rows = []
    lock = threading.Lock()
    with open(args.csv, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["planner", "domain", "problem", "solved", "status", "seconds", "plan_length",
                         "expansions", "peak_memory_mb", "cpu_seconds", "time_limit", "cpu_limit"])

        def run_domain(d):
            folder = os.path.join(args.benchmarks, d)
            problems = problems_of(folder)
            misses = {name: 0 for name, _ in planners}
            for p in problems:
                for name, peer in planners:
                    if misses[name] >= args.stop_after:
                        row = {"status": "skipped", "solved": 0, "seconds": "", "cpu_seconds": "", "plan_length": "",
                               "expansions": "", "peak_memory_mb": ""}
                    else:
                        row = run_one(args.optio, domain_of(folder, p), os.path.join(folder, p), args, peer)
                        misses[name] = 0 if row["solved"] else misses[name] + 1
                    row.update(planner=name, domain=d, problem=p,
                               time_limit=f"{args.wall_limit if args.cpu_limit else args.time_limit:g}",
                               cpu_limit=f"{args.cpu_limit:g}" if args.cpu_limit else "")
                    with lock:
                        rows.append(row)
                        writer.writerow([name, d, p, row["solved"], row["status"],
                                         f"{row['seconds']:.3f}" if row["seconds"] != "" else "",
                                         row["plan_length"], row["expansions"], row["peak_memory_mb"],
                                         f"{row['cpu_seconds']:.3f}" if row["cpu_seconds"] != "" else "",
                                         row["time_limit"], row["cpu_limit"]])
                        f.flush()
                        print(f"{name:10} {d:20} {p:18} {row['status']:14} "
                              f"{row['seconds'] if row['seconds'] == '' else round(row['seconds'], 3)} "
                              f"len={row['plan_length']}", file=sys.stderr, flush=True)

        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            for future in [pool.submit(run_domain, d) for d in domains]:
                future.result()

    print_summary(rows, domains, [name for name, _ in planners], args)
    print(f"\nCSV: {args.csv}")


if __name__ == "__main__":
    main()
