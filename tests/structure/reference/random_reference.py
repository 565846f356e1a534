#!/usr/bin/env python3
"""Independent reference for lib/include/bladerow/structure/random_normal.hpp.

Re-implements splitmix64 seeding, xoshiro256** 1.0, the (0, 1] uniform and Box-Muller from the
published algorithm descriptions (pure Python, arbitrary-precision integers masked to 64 bits)
and prints the C++ initialisers pasted into test_random_normal.cpp:

    python3 tests/structure/reference/random_reference.py
"""
import math

MASK = (1 << 64) - 1


def splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & MASK
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return state, z ^ (z >> 31)


def rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & MASK


class Xoshiro:
    def __init__(self, seed):
        self.s = []
        state = seed
        for _ in range(4):
            state, z = splitmix64(state)
            self.s.append(z)

    def next(self):
        s = self.s
        result = (rotl((s[1] * 5) & MASK, 7) * 9) & MASK
        t = (s[1] << 17) & MASK
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = rotl(s[3], 45)
        return result

    def uniform(self):
        return ((self.next() >> 11) + 1) * 2.0**-53


def normals(seed, count):
    g = Xoshiro(seed)
    out = []
    while len(out) < count:
        u1, u2 = g.uniform(), g.uniform()
        r = math.sqrt(-2.0 * math.log(u1))
        out.append(r * math.cos(2.0 * math.pi * u2))
        if len(out) < count:
            out.append(r * math.sin(2.0 * math.pi * u2))
    return out


if __name__ == "__main__":
    state = 0
    sm = []
    for _ in range(3):
        state, z = splitmix64(state)
        sm.append(z)
    print("splitmix64(seed 0):", ", ".join("0x%016XULL" % z for z in sm))
    g = Xoshiro(42)
    print("xoshiro256**(seed 42):", ", ".join("0x%016XULL" % g.next() for _ in range(5)))
    print("normals(seed 2024, 7):", ", ".join(repr(v) for v in normals(2024, 7)))
