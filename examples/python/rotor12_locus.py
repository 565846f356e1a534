# README's ten-line script: a mistuned Rotor-12 row, its flutter speed, its root locus plotted.
import bladerow as br, matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
blade = br.BladeProperties(mu=258.5, r_alpha=0.5774, omega_h=0.357)
row = br.mistune(br.tuned_row(56, blade, "torsion-only"), "alternating", level=0.01)
problem = br.Problem(row, br.CascadeGeometry(0.534, stagger_deg=55.6), k_range=(0.2, 1.5, 30))
result = br.solve_flutter(problem, keep_locus=True)
print(result.brief_report(), "V_F/(b omega0) =", result.flutter_speed)
locus = result.search.locus
plt.plot(locus.mu_bar, locus.nu_bar, ".", ms=2); plt.axvline(0, color="k", lw=0.5)
plt.xlabel("mu_bar"); plt.ylabel("nu_bar"); plt.savefig("rotor12_locus.png", dpi=120)
