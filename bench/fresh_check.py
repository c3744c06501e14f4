#!/usr/bin/env python3
"""A check of freshly edited Sheet 1 shaders against the bare-OSMesa floor.

Each round runs, in turn, as whole processes:
- build/bin/osmesa_floor on the reference solutions (a context, Sheet 1's
  four programs compiled, 16 float targets of 512x512 drawn and read back),
  whose sources Mesa has seen before: its on-disk shader cache, keyed by
  the source text, serves their compiled code;
- the same floor on a copy whose every shader file has just been given a
  new comment, so that Mesa compiles all four programs afresh;
- `shadergrade check -q` on another such copy, freshly edited as well, so
  that neither a cached render of the student's shaders nor Mesa's cache
  can serve (the references' renders stay cached, as in a student's
  session).
The turns spread the machine's load over all three alike. Prints the
median, min and max wall time and the median CPU time (user + system, all
threads) of each, and the check's ratio to each floor.

  bench/fresh_check.py [--runs 15] [--sheet exercises/sheet1]

Run from the repository root after `make build`.
"""
import argparse
import pathlib
import resource
import shutil
import statistics
import subprocess
import tempfile
import time


def timed(command, cpu=None):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    result = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    elapsed = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if cpu is not None:
        cpu.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    if result.returncode != 0:
        raise SystemExit("%s failed (%d): %s" % (command[0], result.returncode,
                                                  result.stderr.decode()[-400:]))
    return elapsed


def summary(name, times, cpu):
    return "%-36s median %.3f s (min %.3f, max %.3f), CPU %.3f s" % (
        name, statistics.median(times), min(times), max(times), statistics.median(cpu))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=15)
    parser.add_argument("--binary", default="build/bin/shadergrade")
    parser.add_argument("--floor", default="build/bin/osmesa_floor")
    parser.add_argument("--solutions", default="reference/sheet1")
    args = parser.parse_args()

    work = pathlib.Path(tempfile.mkdtemp(prefix="fresh-check-"))
    shaders = [p for p in pathlib.Path(args.solutions).iterdir()
               if p.suffix in (".vert", ".frag")]
    copies = {}
    for name in ("floor", "check"):
        copies[name] = work / name
        copies[name].mkdir()
        for shader in shaders:
            shutil.copy(shader, copies[name] / shader.name)
    check = [args.binary, "check", "--student", str(copies["check"]),
             "--out", str(work / "out"), "-q"]
    cached_floor = [args.floor, args.solutions]
    fresh_floor = [args.floor, str(copies["floor"])]

    def edit(folder, round_number):
        for shader in folder.iterdir():
            with open(shader, "a") as f:
                f.write("// edited, round %d\n" % round_number)

    # Warm-up: the references' renders cached, the libraries in the page cache.
    timed(check)
    timed(cached_floor)
    runs = {name: ([], []) for name in ("cached", "fresh", "check")}
    for round_number in range(args.runs):
        runs["cached"][0].append(timed(cached_floor, runs["cached"][1]))
        edit(copies["floor"], round_number)
        runs["fresh"][0].append(timed(fresh_floor, runs["fresh"][1]))
        edit(copies["check"], round_number)
        runs["check"][0].append(timed(check, runs["check"][1]))
    shutil.rmtree(work)

    print(summary("floor, sources Mesa has cached", *runs["cached"]))
    print(summary("floor, freshly edited sources", *runs["fresh"]))
    print(summary("check of freshly edited shaders", *runs["check"]))
    check_median = statistics.median(runs["check"][0])
    for name, label in (("cached", "the cached floor"), ("fresh", "the fresh floor")):
        print("check / %s: %.2f" % (label, check_median / statistics.median(runs[name][0])))


if __name__ == "__main__":
    main()
