"""The figures of a [statistics] study (issue 14), drawn by plot_results.py for every run that
wrote samples.csv and statistics.csv:

  PREFIX_statistics_amplification.png   amplification against sigma per engine order R: the
                                        samples, the median and the 95th / 99th percentiles
                                        (with their order-statistic intervals), the tuned
                                        level 1 and Whitehead's bound (1 + sqrt N) / 2
  PREFIX_statistics_QUANTITY[_RR].png   histogram and empirical CDF of one quantity, one
                                        series per level
  PREFIX_statistics_flutter.png         probability of flutter at or below a speed,
                                        P(V_F <= V), one curve per level (censored samples:
                                        V_F = inf never counts, V_F = 0 always does)
"""
import math
import os


def finite(values):
    return [v for v in values if math.isfinite(v)]


def read_samples(rows):
    """{(quantity, R): {level: [values]}} from samples.csv's rows (nan values left out)."""
    out = {}
    for r in rows:
        v = float(r["value"])
        if math.isnan(v):
            continue
        key = (r["quantity"], r["R"])
        out.setdefault(key, {}).setdefault(float(r["level"]), []).append(v)
    return out


def key_name(key):
    quantity, R = key
    return quantity if R == "nan" else "%s_R%s" % (quantity, R)


LABELS = {"amplification": "amplification (peak / tuned peak)",
          "mu_bar": "least stable mu_bar", "localisation": "1/IPR of the least stable mode",
          "flutter_speed": "flutter speed V_F/(b omega0)"}


def plot_amplification(np, plt, colors, stats_rows, samples, bound, title, path, save):
    orders = sorted({r["R"] for r in stats_rows if r["quantity"] == "amplification"}, key=int)
    if not orders:
        return
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for i, R in enumerate(orders):
        c = colors[i % len(colors)]
        rows = sorted((r for r in stats_rows if r["quantity"] == "amplification" and r["R"] == R),
                      key=lambda r: float(r["level"]))
        sig = np.array([100 * float(r["level"]) for r in rows])
        for level, values in samples.get(("amplification", R), {}).items():
            ax.plot(np.full(len(values), 100 * level), values, ".", color=c, alpha=0.15, ms=3)
        p50 = np.array([float(r["p50"]) for r in rows])
        ax.plot(sig, p50, "-o", color=c, ms=4, label="R = %s: median" % R)
        for name, style in (("p95", "--"), ("p99", ":")):
            v = np.array([float(r[name]) for r in rows])
            ax.plot(sig, v, style, color=c, label="R = %s: %s %%" % (R, name[1:]))
            lo = np.array([float(r[name + "_lower"]) for r in rows])
            hi = np.array([float(r[name + "_upper"]) for r in rows])
            ok = np.isfinite(lo) & np.isfinite(hi)
            if ok.any():
                ax.fill_between(sig[ok], lo[ok], hi[ok], color=c, alpha=0.08, lw=0)
    ax.axhline(1.0, color="k", lw=0.8, label="tuned")
    ax.axhline(bound, color="0.4", lw=1.0, ls="-.", label="Whitehead (1 + sqrt N)/2 = %.3g" % bound)
    ax.set_xlabel("sigma [%]")
    ax.set_ylabel(LABELS["amplification"])
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    save(fig, path)


def plot_distribution(np, plt, colors, key, by_level, title, path, save):
    fig, (h, e) = plt.subplots(1, 2, figsize=(10, 4))
    for i, level in enumerate(sorted(by_level)):
        values = np.sort(np.array(finite(by_level[level])))
        if values.size == 0:
            continue
        c = colors[i % len(colors)]
        label = "sigma = %g %%" % (100 * level)
        h.hist(values, bins=min(40, max(5, values.size // 5)), histtype="step", color=c,
               label=label)
        n = len(by_level[level])
        e.step(values, np.arange(1, values.size + 1) / n, where="post", color=c, label=label)
    name = LABELS.get(key[0], key[0]) + ("" if key[1] == "nan" else ", R = " + key[1])
    for ax, y in ((h, "samples"), (e, "empirical CDF")):
        ax.set_xlabel(name)
        ax.set_ylabel(y)
        ax.grid(alpha=0.3)
    e.legend(fontsize=7)
    fig.suptitle(title, fontsize=9)
    save(fig, path)


def plot_flutter_probability(np, plt, colors, by_level, title, path, save):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    speeds = finite(v for values in by_level.values() for v in values)
    top = max(speeds) * 1.1 if speeds else 1.0
    grid = np.linspace(0.0, top, 400)
    for i, level in enumerate(sorted(by_level)):
        values = np.array(by_level[level])
        p = [(values <= v).mean() for v in grid]
        ax.plot(grid, p, color=colors[i % len(colors)], label="sigma = %g %%" % (100 * level))
    ax.set_xlabel("speed V/(b omega0)")
    ax.set_ylabel("P(flutter at or below V)")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(title, fontsize=9)
    save(fig, path)


def plot_study(np, plt, colors, read_rows, save, run_dir, run, title, out, prefix):
    """Every statistics figure of one run (its folder `run_dir`)."""
    samples = read_samples(read_rows(os.path.join(run_dir, "samples.csv")))
    stats_rows = read_rows(os.path.join(run_dir, "statistics.csv"))
    study = run["analyses"]["statistics"]
    plot_amplification(np, plt, colors, stats_rows, samples, float(study["whitehead_bound"]), title,
                       os.path.join(out, prefix + "_statistics_amplification.png"), save)
    for key, by_level in samples.items():
        plot_distribution(np, plt, colors, key, by_level, title,
                          os.path.join(out, "%s_statistics_%s.png" % (prefix, key_name(key))), save)
    if ("flutter_speed", "nan") in samples:
        plot_flutter_probability(np, plt, colors, samples[("flutter_speed", "nan")], title,
                                 os.path.join(out, prefix + "_statistics_flutter.png"), save)
