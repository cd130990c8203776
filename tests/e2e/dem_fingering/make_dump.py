#!/usr/bin/env python3
"""Writes a LAMMPS/LIGGGHTS `dump custom` series of a manufactured fingering
interface, for the dump mode of the dem_fingering scene: 2D disks (d = 2 mm,
columns of spacing d, each shifted by a random fraction of d, every disk
jittered by +-0.1 d, z = 0) in a 200 mm x 100 mm box, type 2
(heavy) above the interface h(x, t) = 50 mm + sum_m A_m(t) cos(m pi x / W),
type 1 below. Modes m = 2, 3, 5 (k = 5, 7.5, 12.5 1/m) sit on a plateau of
0.4 mm until their onsets and then grow at n = 1.2, 1.8, 1.0 1/s: the
analysis must find k_c = 7.5 1/m (lambda 133 mm), n = 1.8 1/s, onset 0.4 s.

usage: make_dump.py OUTPUT_FILE
"""
import math
import random
import sys

W, H, D = 0.2, 0.1, 2e-3
MODES = [(2, 0.4e-3, 1.2, 0.3), (3, 0.4e-3, 1.8, 0.4), (5, 0.4e-3, 1.0, 0.2)]
DT = 1e-5  # s per step
STEPS_PER_FRAME = 5000  # 0.05 s


def height(x, t):
    h = 0.05
    for m, a, n, t_on in MODES:
        h += a * math.exp(n * max(0.0, t - t_on)) * math.cos(math.pi * m * x / W)
    return h


def main(path):
    rng = random.Random(3)
    nx, nz = int(W / D), int(H / D)
    with open(path, "w") as f:
        for frame in range(46):
            step = frame * STEPS_PER_FRAME
            t = step * DT
            f.write("ITEM: TIMESTEP\n%d\n" % step)
            f.write("ITEM: NUMBER OF ATOMS\n%d\n" % (nx * (nz - 1)))
            f.write("ITEM: BOX BOUNDS ff ff pp\n0 %g\n0 %g\n-0.002 0.002\n" % (W, H))
            f.write("ITEM: ATOMS id type x y z vx vy vz radius mass\n")
            i = 0
            for a in range(nx):
                # Each column shifted by a random fraction of d, redrawn every
                # frame: a lattice in register with the interface would
                # quantise its height to whole rows.
                shift = rng.uniform(0, 1) * D
                for b in range(nz - 1):
                    x = (a + 0.5) * D + rng.uniform(-0.1, 0.1) * D
                    y = (b + 0.5) * D + shift + rng.uniform(-0.1, 0.1) * D
                    kind = 2 if y > height(x, t) else 1
                    i += 1
                    f.write("%d %d %.7g %.7g 0 0 0 0 %g %g\n" % (i, kind, x, y, 0.45 * D, 1e-6))


if __name__ == "__main__":
    main(sys.argv[1])
