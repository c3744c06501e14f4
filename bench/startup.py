#!/usr/bin/env python3
"""Start-up of commands that do not render: each run as a whole process,
once as built (the GL libraries, LLVM and GLFW opened only when a command
renders or opens a window) and once with those libraries preloaded, as
they were loaded when linked. Prints the median, min and max wall time of
N runs of each, paired.

  bench/startup.py [--runs 20]

Run from the repository root after `make build`.
"""
import argparse
import os
import statistics
import subprocess
import time

COMMANDS = [
    ["--version"],
    ["compare", "reference/sheet1/images/phong/knot.png",
     "reference/sheet1/images/phong/sphere-lowpoly.png"],
    ["validate", "reference/sheet1/phong.frag"],
]
AS_LINKED = "libOSMesa.so.8 libEGL.so.1 libglfw.so.3"


def wall(args, env, runs):
    times = []
    for _ in range(runs):
        start = time.monotonic()
        subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
        times.append(time.monotonic() - start)
    return statistics.median(times), min(times), max(times)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--binary", default="build/bin/shadergrade")
    args = parser.parse_args()
    preloaded = dict(os.environ, LD_PRELOAD=AS_LINKED)
    for command in COMMANDS:
        for name, env in (("as built", None), ("GL, LLVM, GLFW preloaded", preloaded)):
            median, low, high = wall([args.binary] + command, env, args.runs)
            print("%-10s %-26s median %.3f s (min %.3f, max %.3f)" % (command[0], name, median, low, high))


if __name__ == "__main__":
    main()
