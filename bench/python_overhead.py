#!/usr/bin/env python3
"""Issue 17's calling overhead: the 56 coefficient sets of one k (Rotor 12's cascade,
cascade_coefficients_all) through the Python module against the same C++ call, both timed in
CPU seconds per call in one run, in alternating rounds (the minimum of each side is kept: the
machine is shared). Target: Python <= 1.2 x C++.

    PYTHONPATH=BUILD/python /usr/bin/python3 bench/python_overhead.py BUILD/python/bladerow_aero_call_timing
"""
import subprocess
import sys
import time

import bladerow as br

K, BLADES, REPS, ROUNDS = 0.642, 56, 200, 5


def python_seconds_per_call(geometry):
    br.cascade_coefficients_all(geometry, K, BLADES)  # warm-up
    start = time.process_time()
    for _ in range(REPS):
        table = br.cascade_coefficients_all(geometry, K, BLADES)
    assert table.shape == (BLADES, 6)
    return (time.process_time() - start) / REPS


def cpp_seconds_per_call(exe):
    out = subprocess.run([exe, str(K), str(REPS)], check=True, capture_output=True, text=True)
    return float(out.stdout.split()[1])


def main():
    exe = sys.argv[1]
    geometry = br.CascadeGeometry(0.534, stagger_deg=55.6)
    cpp, py = [], []
    for _ in range(ROUNDS):
        cpp.append(cpp_seconds_per_call(exe))
        py.append(python_seconds_per_call(geometry))
    c, p = min(cpp), min(py)
    print(f"C++    cascade_coefficients_all(56 blades, k = {K}): {c * 1e3:.3f} ms CPU per call "
          f"(rounds: {', '.join(f'{v * 1e3:.3f}' for v in cpp)})")
    print(f"Python bladerow.cascade_coefficients_all:              {p * 1e3:.3f} ms CPU per call "
          f"(rounds: {', '.join(f'{v * 1e3:.3f}' for v in py)})")
    print(f"ratio Python / C++ = {p / c:.3f} (target <= 1.2)")


if __name__ == "__main__":
    main()
