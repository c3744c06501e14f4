#!/usr/bin/env python3
"""Writes the procedural assets of Sheet 2 (run from this folder; the outputs
are committed, so this only needs to run when the assets change).

- ridges-height.png: 16-bit grey height map, tileable: fine parallel ridges
  along v (an anisotropic spread of slopes, as on brushed metal) under a
  scattering of round bumps of different sizes. Far away, many ridges and
  bumps fall into one pixel: that is what LEAN mapping filters.
"""
import math
import os
import random
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "sheet1", "assets"))
from make_assets import write_png  # noqa: E402  (Sheet 1's PNG writer)


def ridges_height(size=256, ridges=16, bumps=48, seed=7):
    rng = random.Random(seed)
    centres = [(rng.uniform(0, size), rng.uniform(0, size), rng.uniform(4, 12),
                rng.choice((-1, 1)) * rng.uniform(0.4, 1.0)) for _ in range(bumps)]
    rows = []
    for y in range(size):
        row = []
        for x in range(size):
            h = 0.18 * math.sin(2 * math.pi * ridges * (x + 0.5) / size)
            for cx, cy, radius, amplitude in centres:
                # wrapped distance, so the map tiles
                dx = min(abs(x + 0.5 - cx), size - abs(x + 0.5 - cx))
                dy = min(abs(y + 0.5 - cy), size - abs(y + 0.5 - cy))
                d = math.hypot(dx, dy) / radius
                if d < 1:
                    h += 0.5 * amplitude * math.cos(d * math.pi / 2) ** 2
            h = 0.5 + 0.45 * h
            row.append(max(0, min(65535, round(h * 65535))))
        rows.append(row)
    return rows


if __name__ == "__main__":
    write_png("ridges-height.png", 256, 256, 1, 16, ridges_height())
