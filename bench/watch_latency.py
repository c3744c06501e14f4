#!/usr/bin/env python3
"""The latency of `shadergrade check --watch`: from a save of one task's
fragment shader to the summary that shows its new verdict.

Runs the watch on a copy of a sheet's reference solutions as a student's kit
has them (--baked: the references and the known mistakes' images from the
baked files), then saves one shader N times, each with a new comment (so no
cached render of the student's can serve), alternating with a known mistake's
shader so that the verdict flips. Prints each latency and the median.

  bench/watch_latency.py [--sheet exercises/sheet1] [--task phong] [--saves 20] [--pause 1.5]

Run from the repository root after `make build`.
"""
import argparse
import os
import select
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

PROMPT = b"for saves; Enter: the full report, q Enter: quit"


def read_until(stream, marker, timeout):
    """Bytes from `stream` up to and including `marker`."""
    seen = b""
    deadline = time.monotonic() + timeout
    while marker not in seen:
        left = deadline - time.monotonic()
        if left <= 0:
            raise TimeoutError(seen.decode(errors="replace"))
        ready, _, _ = select.select([stream], [], [], left)
        if ready:
            chunk = os.read(stream.fileno(), 65536)
            if not chunk:
                raise EOFError(seen.decode(errors="replace"))
            seen += chunk
    return seen


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--sheet", default="exercises/sheet1")
    parser.add_argument("--task", default="phong")
    parser.add_argument("--mistake", default="blinn")
    parser.add_argument("--saves", type=int, default=20)
    parser.add_argument("--binary", default="build/bin/shadergrade")
    # A student saves seconds apart; the watch matches the last failing render
    # against the known mistakes after its summary, and a save that comes
    # before that is done waits for it.
    parser.add_argument("--pause", type=float, default=1.5)
    args = parser.parse_args()

    sheet_id = os.path.basename(os.path.normpath(args.sheet))
    reference = os.path.join("reference", sheet_id)
    fragment = args.task + ".frag"
    right = open(os.path.join(reference, fragment)).read()
    wrong_path = os.path.join(reference, "mistakes", args.task, args.mistake, fragment)
    wrong = open(wrong_path).read()

    work = tempfile.mkdtemp(prefix="watch-latency-")
    student = os.path.join(work, "student")
    os.mkdir(student)
    for name in os.listdir(reference):
        if name.endswith((".vert", ".frag")):
            shutil.copy(os.path.join(reference, name), student)
    watch = subprocess.Popen(
        [args.binary, "check", "--watch", "--baked", "--sheet", args.sheet, "--student", student,
         "--out", os.path.join(work, "out"), "--color", "never", "--images", "none"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        start = time.monotonic()
        read_until(watch.stdout, PROMPT, 120)
        print("first summary after %.3f s (start-up, context, every task)" % (time.monotonic() - start))
        latencies = []
        for i in range(args.saves):
            time.sleep(args.pause)
            text = (wrong if i % 2 == 0 else right) + "\n// save %d\n" % i
            saved = time.monotonic()
            with open(os.path.join(student, fragment), "w") as out:
                out.write(text)
            shown = read_until(watch.stdout, PROMPT, 60)
            latencies.append(time.monotonic() - saved)
            expected = b"FAIL" if i % 2 == 0 else b"PASS"
            line = [l for l in shown.splitlines() if l.strip().startswith(args.task.encode())]
            if not line or expected not in line[-1]:
                print("unexpected summary:\n" + shown.decode(errors="replace"))
                return 1
        for i, latency in enumerate(latencies):
            print("save %2d (%s): %.3f s" % (i, "mistake" if i % 2 == 0 else "correct", latency))
        print("median %.3f s, min %.3f s, max %.3f s over %d saves" % (
            statistics.median(latencies), min(latencies), max(latencies), len(latencies)))
    finally:
        watch.stdin.write(b"q\n")
        watch.stdin.close()
        watch.wait(timeout=30)
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
