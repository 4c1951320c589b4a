#!/usr/bin/env python3
"""Generates Data/porous_scaffold.vtk: a synthetic tissue-engineering scaffold, the kind of
porous volume that micro-CT scans of bone or of printed scaffolds give.

The scalar is a gyroid (a triply periodic minimal surface, the usual model of such scaffolds)
whose wall thickness grows towards the bottom, plus low-frequency noise as a scanner would
leave; its isosurface at 0 is a porous solid that lets light through its channels. 64^3
float32 samples over a 4 x 4 x 4 unit box, written as a legacy binary VTK structured-points file.
Deterministic (seeded) so the file is reproducible: `python3 Data/generate_scaffold.py`.
"""
import os
import numpy as np

N = 64
EXTENT = 4.0
PERIODS = 2.0

rng = np.random.default_rng(20140314)
axis = np.linspace(0.0, EXTENT, N)
z, y, x = np.meshgrid(axis, axis, axis, indexing="ij")
k = 2.0 * np.pi * PERIODS / EXTENT
gyroid = (np.sin(k * x) * np.cos(k * y) + np.sin(k * y) * np.cos(k * z)
          + np.sin(k * z) * np.cos(k * x))
thickness = 0.35 + 0.35 * (1.0 - y / EXTENT)  # y is up: thicker walls at the bottom
# Smooth noise: random values on a coarse 5^3 grid, trilinearly upsampled.
coarse = rng.standard_normal((5, 5, 5))
idx = axis / EXTENT * 4.0
i0 = np.clip(np.floor(idx).astype(int), 0, 3)
f = idx - i0
def lerp_axis(a, ax):
    i = i0.reshape([-1 if d == ax else 1 for d in range(3)])
    w = f.reshape([-1 if d == ax else 1 for d in range(3)])
    lo = np.take(a, i0, axis=ax)
    hi = np.take(a, i0 + 1, axis=ax)
    return lo * (1.0 - w) + hi * w
noise = lerp_axis(lerp_axis(lerp_axis(coarse, 0), 1), 2)
field = (np.abs(gyroid) - thickness + 0.08 * noise).astype(">f4")

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "porous_scaffold.vtk")
spacing = EXTENT / (N - 1)
with open(out, "wb") as fh:
    fh.write(b"# vtk DataFile Version 3.0\n")
    fh.write(b"synthetic porous scaffold (gyroid), see generate_scaffold.py\n")
    fh.write(b"BINARY\nDATASET STRUCTURED_POINTS\n")
    fh.write(f"DIMENSIONS {N} {N} {N}\n".encode())
    fh.write(f"ORIGIN {-EXTENT / 2} 0 {-EXTENT / 2}\n".encode())
    fh.write(f"SPACING {spacing} {spacing} {spacing}\n".encode())
    fh.write(f"POINT_DATA {N ** 3}\nSCALARS wall float 1\nLOOKUP_TABLE default\n".encode())
    # Arrays are indexed [z][y][x], so C order has x fastest, then y, then z: VTK's order.
    fh.write(field.tobytes())
print(out)
