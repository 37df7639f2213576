#!/usr/bin/env python3
"""Writes cs2-like.csv: the illustrative CS2-like section of docs/model.md §1 sampled every 1° of alpha
from -90° to 90° (full double precision, shortest round-trip repr).

    C_D = 1.10 + 0.10 cos 2alpha + 0.05 cos 4alpha
    C_L = -0.45 sin 2alpha + 0.35 sin 4alpha

Illustrative only: not Tunstall's wind-tunnel data (docs/model.md §1). Run from examples/:
    python3 cs2-like-csv.py > cs2-like.csv
"""
import math

print("alpha_deg,cd,cl")
for deg in range(-90, 91):
    a = math.radians(deg)
    cd = 1.10 + 0.10 * math.cos(2 * a) + 0.05 * math.cos(4 * a)
    cl = -0.45 * math.sin(2 * a) + 0.35 * math.sin(4 * a)
    print(f"{deg},{cd!r},{cl!r}")
