#!/usr/bin/env python3
"""The `shadergrade view` window's hot reload and its memory while orbiting.

Starts the real viewer on a virtual X display (Xvfb), on a copy of a sheet's
reference solutions as the student's folder, then

  reload: saves the task's fragment shader N times, each with a new comment,
          alternately a known mistake's (a visible difference) and the
          solution's, and measures from the save to the frame that shows it;
  orbit:  drags the camera (xdotool, the left button held) M times, one move
          at a time, and samples the viewer's resident memory (VmRSS) every
          100 moves.

The new frame is observed without polling the window: the viewer, started
with --frame-times, prints "view: frame at T s" once it has handed the frame
after a reload to the window, T on CLOCK_MONOTONIC, which time.monotonic()
reads too, so the time the line takes to reach this script is not counted.

  bench/viewer_reload.py [--mode both|reload|orbit] [--saves 20] [--moves 500]
                         [--task phong] [--mistake blinn] [--aside] [--moved 5]
                         [--backend egl]

Run from the repository root after `make build`; needs Xvfb and xdotool.
"""
import argparse
import os
import random
import re
import select
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

FRAME = re.compile(rb"view: frame at ([0-9.]+) s, ([0-9.]+) ms after the reload was noticed; (.*)")
VERDICT = re.compile(rb"view: rendered; (.*)")


class Lines:
    """The viewer's output, line by line, as it comes."""

    def __init__(self, stream):
        self.stream = stream
        self.buffer = b""

    def next(self, pattern, timeout, skipped=None):
        """The match of the first line that matches `pattern`; the lines before
        it that match VERDICT are appended to `skipped`."""
        deadline = time.monotonic() + timeout
        while True:
            while b"\n" in self.buffer:
                line, self.buffer = self.buffer.split(b"\n", 1)
                found = pattern.match(line)
                if found:
                    return found
                if skipped is not None and VERDICT.match(line):
                    skipped.append(line)
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("no line like %r" % pattern.pattern)
            ready, _, _ = select.select([self.stream], [], [], left)
            if ready:
                chunk = os.read(self.stream.fileno(), 65536)
                if not chunk:
                    raise EOFError("the viewer ended")
                self.buffer += chunk


def resident_kib(pid):
    with open("/proc/%d/status" % pid) as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return -1


def xdotool(display, *args):
    return subprocess.run(["xdotool", *args], env=dict(os.environ, DISPLAY=display),
                          check=True, capture_output=True, text=True).stdout


def save(path, text, aside):
    """Writes `text` to `path` in place, or aside and renamed over it."""
    target = path + ".new" if aside else path
    with open(target, "w") as out:
        out.write(text)
    if aside:
        os.rename(target, path)


def reloads(args, lines, student, right, wrong):
    latencies, noticed, costs = [], [], []
    fragment = os.path.join(student, args.task + ".frag")
    # A pause of its own before each save: a fixed one could fall in step with
    # a viewer that looks for saves at a fixed pace, and always miss or always
    # meet its look.
    pauses = random.Random(args.seed)
    for i in range(args.saves):
        time.sleep(args.pause + pauses.uniform(0, 0.5))
        wrong_one = i % 2 == 0
        text = (wrong if wrong_one else right) + "\n// save %d\n" % i
        saved = time.monotonic()
        save(fragment, text, args.aside)
        verdicts = []
        frame = lines.next(FRAME, 30, verdicts)
        latencies.append(float(frame.group(1)) - saved)
        noticed.append(latencies[-1] - float(frame.group(2)) / 1000)
        costs.append(frame.group(3).decode())
        expected = b"differs" if wrong_one else b"passes"
        if not verdicts or expected not in verdicts[-1]:
            print("save %d: expected '%s', the viewer said %r" % (i, expected.decode(), verdicts))
            return 1
    for i, latency in enumerate(latencies):
        print("save %2d (%s): %6.1f ms, noticed after %4.1f ms; %s" % (
            i, "mistake" if i % 2 == 0 else "correct", 1000 * latency, 1000 * noticed[i],
            costs[i]))
    print("save to frame: median %.1f ms, min %.1f ms, max %.1f ms over %d saves (%s)" % (
        1000 * statistics.median(latencies), 1000 * min(latencies), 1000 * max(latencies),
        len(latencies), "written aside and renamed" if args.aside else "written in place"))
    print("save to notice: median %.1f ms, max %.1f ms" % (
        1000 * statistics.median(noticed), 1000 * max(noticed)))
    return 0


def drag(lines, display, window, moves, every_100=None):
    """Orbits the camera one horizontal move at a time, back and forth, each
    move waited for until the viewer has drawn it."""
    xdotool(display, "mousemove", "--window", window, "150", "256")
    xdotool(display, "mousedown", "1")
    x, step = 150, 6
    try:
        for move in range(moves + 1):
            if every_100 and move % 100 == 0:
                every_100(move)
            if move == moves:
                break
            if not 100 <= x + step <= 400:
                step = -step
            x += step
            xdotool(display, "mousemove", "--window", window, str(x), "256")
            lines.next(VERDICT, 30)
    finally:
        xdotool(display, "mouseup", "1")


def orbit(args, lines, display, window, pid):
    series = []
    drag(lines, display, window, args.moves, lambda move: series.append((move, resident_kib(pid))))
    print("moves  rss_MiB")
    for move, kib in series:
        print("%5d  %7.1f" % (move, kib / 1024))
    warm = [kib for move, kib in series if move >= 100]
    if len(warm) > 1:
        print("growth after 100 moves: %+.1f MiB" % ((warm[-1] - warm[0]) / 1024))
    return 0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--mode", choices=["both", "reload", "orbit"], default="both")
    parser.add_argument("--sheet", default="exercises/sheet1")
    parser.add_argument("--task", default="phong")
    parser.add_argument("--scene", default="")
    parser.add_argument("--mistake", default="blinn")
    parser.add_argument("--saves", type=int, default=20)
    parser.add_argument("--moves", type=int, default=500)
    parser.add_argument("--moved", type=int, default=0,
                        help="orbit the camera by this many moves before the saves")
    parser.add_argument("--aside", action="store_true",
                        help="save as many editors do: a new file renamed over the old one")
    # Saves seconds apart, as a student makes them; each is a reload of its own.
    parser.add_argument("--pause", type=float, default=0.5)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--backend", default="auto")
    parser.add_argument("--threads", default="2", help="the viewer's threads for FLIP")
    parser.add_argument("--display", default=":%d" % (300 + os.getpid() % 200))
    parser.add_argument("--binary", default="build/bin/shadergrade")
    args = parser.parse_args()

    sheet_id = os.path.basename(os.path.normpath(args.sheet))
    reference = os.path.join("reference", sheet_id)
    right = open(os.path.join(reference, args.task + ".frag")).read()
    wrong = open(os.path.join(reference, "mistakes", args.task, args.mistake,
                              args.task + ".frag")).read()

    work = tempfile.mkdtemp(prefix="viewer-reload-")
    student = os.path.join(work, "student")
    os.mkdir(student)
    for name in os.listdir(reference):
        if name.endswith((".vert", ".frag")):
            shutil.copy(os.path.join(reference, name), student)
    xvfb = subprocess.Popen(["Xvfb", args.display, "-screen", "0", "800x600x24", "-nolisten",
                             "tcp"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    viewer = None
    try:
        socket = "/tmp/.X11-unix/X" + args.display[1:]
        deadline = time.monotonic() + 20
        while not os.path.exists(socket):
            if time.monotonic() > deadline:
                print("Xvfb did not start on " + args.display)
                return 2
            time.sleep(0.05)
        command = [args.binary, "view", args.task, "--sheet", args.sheet, "--student", student,
                   "--out", os.path.join(work, "out"), "--backend", args.backend, "--threads", args.threads,
                   "--frame-times"]
        if args.scene:
            command += ["--scene", args.scene]
        started = time.monotonic()
        viewer = subprocess.Popen(command, env=dict(os.environ, DISPLAY=args.display),
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        lines = Lines(viewer.stdout)
        lines.next(FRAME, 120)
        print("first frame after %.2f s (start-up, context, compiles)" % (
            time.monotonic() - started))
        window = xdotool(args.display, "search", "--sync", "--onlyvisible", "--name",
                         "shadergrade view").split()[-1]
        with open("/proc/loadavg") as load:
            print("load average: " + " ".join(load.read().split()[:3]))
        result = 0
        if args.mode in ("both", "reload"):
            if args.moved:
                # A view the sheet does not hold: its reference is drawn, not remembered.
                drag(lines, args.display, window, args.moved)
            result = reloads(args, lines, student, right, wrong)
        if result == 0 and args.mode in ("both", "orbit"):
            # The view moved by the drag is drawn from the last save's shaders.
            result = orbit(args, lines, args.display, window, viewer.pid)
        return result
    finally:
        if viewer:
            viewer.terminate()
            viewer.wait(timeout=30)
        xvfb.terminate()
        xvfb.wait(timeout=30)
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
