#!/usr/bin/env python3
"""Kaza & Kielb 1981, fig. 6 through the Python bindings: the torsional flutter speed of NASA
Rotor 12 (56 blades, torsion only) against the level of alternating mistuning of omega_alpha,
without and with structural damping (zeta_alpha = 0.002), plotted with Matplotlib (Agg).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig06_flutter.py [-o fig06.png]

(no PYTHONPATH after scripts/rotor12.sh, which installs the module; README "Python").
Prints the same numbers as scripts/rotor12.sh's fig. 6 lines (examples/rotor12/fig06.toml).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import bladerow as br  # noqa: E402

LEVELS = [0.0, 0.0025, 0.005, 0.0075, 0.01, 0.015, 0.02, 0.03, 0.05, 0.075, 0.1]


def flutter_speeds(zeta_alpha):
    geometry = br.CascadeGeometry(0.534, stagger_deg=55.6)  # the paper's 34.4 deg to the cascade line
    blade = br.BladeProperties(mu=258.5, r_alpha=0.5774, omega_h=0.357, zeta_alpha=zeta_alpha)
    tuned = br.tuned_row(56, blade, "torsion-only")
    speeds = []
    for level in LEVELS:
        row = br.mistune(tuned, "alternating", level=level)  # even blades +level/2, odd -level/2
        result = br.solve_flutter(br.Problem(row, geometry, k_range=(0.2, 1.5, 30)))
        if not result.usable:
            raise SystemExit(f"level {level}: {result.brief_report()}")
        speeds.append(result.flutter_speed)  # V_F / (b omega0)
    return speeds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="fig06_flutter.png")
    args = parser.parse_args()
    curves = {"undamped": flutter_speeds(0.0), "damped": flutter_speeds(0.002)}
    fig, ax = plt.subplots(figsize=(6, 4))
    for (name, speeds), style in zip(curves.items(), ("o-", "s--")):
        ax.plot([100 * v for v in LEVELS], speeds, style,
                label="no damping" if name == "undamped" else r"$\zeta_\alpha$ = 0.002")
    ax.set_xlabel("alternating mistuning of $\\omega_\\alpha$ [%]")
    ax.set_ylabel("flutter speed $V_F / (b\\,\\omega_0)$")
    ax.set_title("Rotor 12, torsion only (Kaza & Kielb 1981, fig. 6)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print("Flutter speed V_F/(b omega0), fig. 6 (torsion only, alternating mistuning level):")
    for name, speeds in curves.items():
        cells = " ".join(f"{100 * v:g}%:{s:.3f}" for v, s in zip(LEVELS, speeds))
        print(f"  {name:<9} {cells}")
    print(f"figure: {args.output}")


if __name__ == "__main__":
    main()
