#!/usr/bin/env python3
"""`shadergrade compare` against NVIDIA's FLIP command-line tool (its C++
CPU build, `flip`) on one pair of PNGs: the wall time of each whole
process, from start to exit, the two run alternately, after two warm-up
runs of each. Prints the median, min and max of each, the ratio of the
medians (shadergrade / FLIP), and the mean FLIP error each one printed
with their difference; exits 1 if the means differ by more than 1e-3.

Both do LDR-FLIP at the same pixels per degree (shadergrade's default,
67.0206, given to FLIP with -ppd). FLIP is run with -nerm, so it writes
no error map (by default it writes flip.<ref>.<test>.67ppd.ldr.png into
its working directory), and -v 1, so it prints only the mean and its
total time; it runs in a scratch directory all the same. shadergrade
also builds its 1-pixel position-tolerant mask, which FLIP does not, and
exits 1 when the images differ beyond its tolerance. Both use every core
by default (shadergrade --threads 2, FLIP one OpenMP thread a core).

  bench/compare_vs_flip.py --flip FLIP_BUILD/flip [--runs 20] REF.png TEST.png

FLIP_BUILD: a Release build of the src/ folder of NVIDIA's FLIP sources
(`cmake -S flip/src -B FLIP_BUILD -DCMAKE_BUILD_TYPE=Release`), for the
measurement only.

Run from the repository root after `make build`.
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile
import time

DEFAULT_PPD = "67.0206"  # `shadergrade compare --help`
WARM_UP = 2


def run(args, cwd=None):
    start = time.monotonic()
    done = subprocess.run(args, capture_output=True, text=True, cwd=cwd)
    return time.monotonic() - start, done


def mean_of(pattern, done, name):
    found = re.search(pattern, done.stdout, re.MULTILINE)
    if not found:
        raise SystemExit("%s printed no mean (exit %d):\n%s%s"
                         % (name, done.returncode, done.stdout, done.stderr))
    return float(found.group(1))


def summary(name, times):
    return "%-12s median %.4f s (min %.4f, max %.4f)" % (
        name, statistics.median(times), min(times), max(times))


def size(path):
    with open(path, "rb") as f:  # a PNG's IHDR: width and height after 16 bytes
        head = f.read(24)
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--binary", default="build/bin/shadergrade")
    parser.add_argument("--flip", required=True, help="FLIP's C++ tool")
    parser.add_argument("--ppd", default=DEFAULT_PPD)
    parser.add_argument("reference")
    parser.add_argument("test")
    args = parser.parse_args()

    ours = [args.binary, "compare", "--ppd", args.ppd, args.reference, args.test]
    with tempfile.TemporaryDirectory() as scratch:
        # FLIP runs in the scratch directory: absolute paths.
        flip = [os.path.abspath(args.flip), "-r", os.path.abspath(args.reference),
                "-t", os.path.abspath(args.test), "-ppd", args.ppd, "-nerm", "-v", "1"]
        times = {"shadergrade": [], "FLIP": []}
        for i in range(WARM_UP + args.runs):
            t_ours, done_ours = run(ours)
            t_flip, done_flip = run(flip, cwd=scratch)
            if i >= WARM_UP:
                times["shadergrade"].append(t_ours)
                times["FLIP"].append(t_flip)
    ours_mean = mean_of(r"^\s*mean\s+([0-9.eE+-]+)", done_ours, "shadergrade")
    flip_mean = mean_of(r"^\s*Mean:\s+([0-9.eE+-]+)", done_flip, "FLIP")

    print("%d runs each, alternating, after %d warm-up runs; %s, ppd %s"
          % (args.runs, WARM_UP, "x".join(map(str, size(args.reference))), args.ppd))
    for name, t in times.items():
        print(summary(name, t))
    ratio = statistics.median(times["shadergrade"]) / statistics.median(times["FLIP"])
    print("ratio        shadergrade / FLIP of the medians: %.3f" % ratio)
    difference = abs(ours_mean - flip_mean)
    print("mean FLIP    shadergrade %.6f, FLIP %.6f, difference %.1e (%s 1e-3)"
          % (ours_mean, flip_mean, difference, "within" if difference <= 1e-3 else "NOT within"))
    if difference > 1e-3:
        raise SystemExit(1)


if __name__ == "__main__":
    main()
