#!/usr/bin/env python3
"""The spring's mean force does not depend on its stiffness.

usage: stiffness_agreement.py NSIGMA DIR...

Reads spring_force_N and spring_force_standard_error_N (batch means over
sub-windows) from each DIR/summary.json and checks every pair:
|F_a - F_b| <= NSIGMA * sqrt(se_a^2 + se_b^2). Prints the figures and the
pairs' distances in combined standard errors.
"""
import itertools, json, math, os, sys


def main(argv):
    nsigma, dirs = float(argv[0]), argv[1:]
    runs = []
    for d in dirs:
        with open(os.path.join(d, "summary.json")) as f:
            k = json.load(f)["key_figures"]
        runs.append((d, k["spring_stiffness_N_per_m"], k["spring_force_N"], k["spring_force_standard_error_N"]))
        print(f"  k = {runs[-1][1]} N/m: F_s = {runs[-1][2]:.4g} +- {runs[-1][3]:.2g} N "
              f"(extension {k['extension_mean_d']:.3g} d)")
    failed = False
    for (da, ka, fa, sa), (db, kb, fb, sb) in itertools.combinations(runs, 2):
        z = abs(fa - fb) / math.hypot(sa, sb)
        ok = z <= nsigma
        failed |= not ok
        print(f"  {'ok' if ok else 'FAIL'}: k = {ka} and {kb} N/m differ by {z:.2f} combined standard errors "
              f"(bound {nsigma})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
