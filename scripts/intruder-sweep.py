#!/usr/bin/env python3
"""The intruder sweep of the chute lift (thesis ch. 5): for every size ratio
d_I/d_p, density ratio rho_I/rho_p, spring stiffness and seed of a study
file, one dem_intruder_chute run; one table and the plots of the thesis'
Fig. 5.7 (normalised lift against d_I/d_p with the thermal-lift model and
the comparison models), Fig. 5.9 (dP/P_0 and dT/T_0 against d_I/d_p) and
Fig. 5.13 (the neutral-buoyancy map). A study that lists `Spring
stiffnesses` draws instead the lift against the stiffness (as the thesis'
Fig. 4.3 does for its vibrated box): <name>-stiffness.png/.csv.

  /usr/bin/python3 scripts/intruder-sweep.py params/dem-intruder-sweep.prm
  /usr/bin/python3 scripts/intruder-sweep.py params/dem-intruder-sweep.prm --report
      (table and plots from the runs that exist; none started)

Every run is one call of the granular binary with --set overrides of the
parameter file the study file names (its folder holds the usual
summary.json, CSV, PNG and ParaView output). What the sources are and how
they compare: docs/validation/segregation.md. Needs numpy and matplotlib.
"""
import math
import os
import statistics
import sys

import numpy as np

from study_runs import ROOT, fail, mean_err, number_list, plt, read_prm, run_scene, save_figure, write_table

REPORT_ONLY = "--report" in sys.argv

# Jing et al. (2020), thesis Eq. 5.7: f(D) = (1 - c1 e^{-D/a1})(1 + c2 e^{-D/a2}).
JING = (1.43, 3.55, 0.92, 2.94)
# van der Vaart et al. (2018), Eq. 5.5: a_0 b_0 [N/m], theirs and the
# thesis' refit; the sheared exponent of phi_I (Eq. 4.4).
SAFFMAN = {"van der Vaart (a0 b0 = 0.24 x 130)": 0.24 * 130.0, "van der Vaart, thesis refit (0.24 x 93)": 0.24 * 93.0}
PHI_I_EXPONENT = -1.35
# The thesis' own figures that the text states in numbers (Fig. 5.11, 24 deg):
# the mean pressure at the intruder against the hydrostatic P_0 = 1153 Pa,
# i.e. dP/P_0 = P_mean/P_0 - 1, at these d_I/d_p.
THESIS_PRESSURE = {1.0: 944.0, 1.5: 987.0, 2.0: 1097.0, 4.0: 1230.0}
THESIS_P0 = 1153.0


def read_study(path):
    if not os.path.isfile(path):
        fail(f"cannot read the study file '{path}'")
    e, here = read_prm(path), os.path.dirname(os.path.abspath(path))
    if "Study/Parameter file" not in e:
        fail(f"{path}: entry 'Study/Parameter file' is missing")
    prm = os.path.join(here, e["Study/Parameter file"])
    if not os.path.isfile(prm):
        fail(f"{path}: entry 'Study/Parameter file': no file '{prm}'")
    seeds = number_list(e.get("Study/Seeds", "1"), "Study/Seeds")
    if not all(s >= 0 and s == int(s) for s in seeds):
        fail(f"{path}: entry 'Study/Seeds' must list non-negative integers")
    return {
        "name": e.get("Study/Name", "dem-intruder-sweep"),
        "out": os.path.join(ROOT, e.get("Study/Output directory", "output/dem-intruder-sweep")),
        "report": os.path.join(ROOT, e.get("Study/Report directory", "docs/validation/figures")),
        "prm": prm,
        "set": {k.split("/", 2)[2]: v for k, v in e.items() if k.startswith("Study/Set/")},
        "sizes": number_list(e.get("Study/Size ratios", ""), "Study/Size ratios", 0),
        "densities": number_list(e.get("Study/Density ratios", ""), "Study/Density ratios", 0),
        "seeds": [int(s) for s in seeds],
        # None: the parameter file's stiffness, and the run folders' old names.
        "stiffnesses": (number_list(e["Study/Spring stiffnesses"], "Study/Spring stiffnesses", 0)
                        if "Study/Spring stiffnesses" in e else [None]),
    }


def run(study, size, density, seed, stiffness=None):
    k = "" if stiffness is None else f"-k{stiffness:g}"
    out = os.path.join(study["out"], f"D{size:g}-rho{density:g}{k}-seed{seed}")
    settings = dict(study["set"])
    settings.update({"DEM intruder chute/Intruder diameter ratio": f"{size:g}",
                     "DEM intruder chute/Intruder density ratio": f"{density:g}",
                     "DEM intruder chute/Seed": seed})
    if stiffness is not None:
        settings["DEM intruder chute/Spring stiffness"] = f"{stiffness:g}"
    return run_scene(out, study["prm"], settings, REPORT_ONLY,
                     f"d_I/d_p {size:g}, rho_I/rho_p {density:g}{', k ' + format(stiffness, 'g') + ' N/m' if k else ''}"
                     f", seed {seed}")


# ---------------------------------------------------------------------------
# The models as curves over d_I/d_p (each run's summary has them at its point)


def jing(D, phi):
    c1, c2, a1, a2 = JING
    return (1 - c1 * np.exp(-D / a1)) * (1 + c2 * np.exp(-D / a2)) * phi


def van_der_vaart(D, phi, inertial, mu, a0b0, rho_p, g_y, d_p):
    """F_lift/(rho_p g_y V_I) of Eq. 5.5 with phi_I of Eq. 4.4 (sheared)."""
    phi_I = (phi - 1) * D ** PHI_I_EXPONENT + 1
    V = math.pi / 6 * (D * d_p) ** 3
    saffman = -a0b0 * inertial * math.sqrt(mu) * (1 / D - 1) * (D * d_p) ** 2 / d_p
    return saffman / (rho_p * g_y * V) + phi / phi_I


# ---------------------------------------------------------------------------
# The table

COLUMNS = [
    ("lift_normalised", "lift_normalised"), ("lift_se", "lift_normalised_standard_error"),
    ("lift_over_rho_p_g_V", "lift_over_rho_p_g_V"), ("rises", "intruder_rises"),
    ("model_eq_5_33", "lift_normalised_model"), ("jing", "lift_normalised_jing"),
    ("van_der_vaart", "lift_normalised_van_der_vaart"),
    ("van_der_vaart_thesis_fit", "lift_normalised_van_der_vaart_thesis_fit"),
    ("classic_archimedes", "lift_normalised_classic_archimedes"),
    ("dP_over_P0", "pressure_change_relative"), ("dP_se", "pressure_change_standard_error"),
    ("dT_over_T0", "temperature_change_relative"), ("dT_se", "temperature_change_standard_error"),
    ("P0_Pa", "pressure_reference_Pa"), ("P_overburden_Pa", "pressure_overburden_Pa"),
    ("P1_Pa", "pressure_intruder_Pa"),
    ("neutral_density_ratio_model", "neutral_density_ratio_model"),
    ("phi", "solid_fraction_at_anchor"), ("inertial_number", "inertial_number_at_anchor"),
    ("friction", "friction_at_anchor"), ("shear_rate_per_s", "shear_rate_at_anchor_per_s"),
    ("U_m_per_s", "mean_velocity_m_per_s"), ("steady_at_tau", "steady_detected_tau"),
    ("spring_stiffness_N_per_m", "spring_stiffness_N_per_m"), ("extension_mean_d", "extension_mean_d"),
    ("n_spheres", "n_spheres"), ("wall_time_s", "wall_time_s"),
]


def sweep(study):
    runs = []  # (size, density, seed, key figures)
    for density in study["densities"]:
        for size in study["sizes"]:
            for stiffness in study["stiffnesses"]:
                for seed in study["seeds"]:
                    s = run(study, size, density, seed, stiffness)
                    if s is not None:
                        runs.append((size, density, seed, s))
    header = ["size_ratio", "density_ratio", "seed"] + [c for c, _ in COLUMNS]
    rows = [[D, r, seed] + [s.get(k, "") for _, k in COLUMNS] for D, r, seed, s in runs]
    if runs:  # a --report without runs keeps the table and plots that are there
        write_table(study["report"], study["name"] + ".csv", header, rows, quiet=True)
    total = len(study["sizes"]) * len(study["densities"]) * len(study["stiffnesses"]) * len(study["seeds"])
    print(f"{len(runs)} of {total} runs exist")
    print("  d_I/d_p rho_I/rho_p seed  F_lift/(m_I g_y)      model   Jing  dP/P_0          dT/T_0")
    for D, r, seed, s in runs:
        print(f"  {D:7g} {r:11g} {seed:4d}  {s['lift_normalised']:7.3f} +- {s['lift_normalised_standard_error']:5.3f}"
              f"  {s['lift_normalised_model']:7.3f} {s['lift_normalised_jing']:6.3f}"
              f"  {s['pressure_change_relative']:+6.3f} +- {s['pressure_change_standard_error']:5.3f}"
              f"  {s['temperature_change_relative']:+6.3f} +- {s['temperature_change_standard_error']:5.3f}")
    # Eq. 5.29: F_net-lift = F_nb / a, the slope through the origin over the
    # runs at rho_I = rho_p (the thesis: a = 0.55 +- 0.035, about phi).
    pairs = [((s["lift_normalised"] - 1), (1 - math.exp(-s["temperature_change_relative"] +
                                                      s["pressure_change_relative"])) * s["solid_fraction_at_anchor"])
             for _, r, _, s in runs if r == 1.0]
    if pairs and sum(nl * nb for nl, nb in pairs) != 0:
        a = sum(nb * nb for _, nb in pairs) / sum(nl * nb for nl, nb in pairs)
        print(f"Eq. 5.29 over {len(pairs)} runs at rho_I = rho_p: F_nb = a F_net-lift with a = {a:.3g} "
              f"(least squares of F_net-lift on F_nb through the origin; the thesis: 0.55 +- 0.035)")
        print("  (F_net-lift, F_nb)/(m_I g_y): " + ", ".join(f"({nl:+.3f}, {nb:+.3f})" for nl, nb in pairs))
    if runs and len(study["stiffnesses"]) > 1:  # the other figures would mix the stiffnesses
        plot_stiffness(study, runs)
    elif runs:
        material = read_prm(study["prm"])
        plot_lift(study, runs, material)
        plot_perturbation(study, runs)
        plot_neutral(study, runs)


def plot_stiffness(study, runs):
    """The lift against the spring's stiffness at each size and density,
    each point the mean over its seeds (mean_err), beside the runs' own
    points; <name>-stiffness.csv holds the means."""
    fig, ax = plt.subplots(figsize=(7, 5))
    rows = []
    for j, (D, rho) in enumerate(sorted({(D, r) for D, r, _, _ in runs})):
        ks = sorted({s["spring_stiffness_N_per_m"] for d, r, _, s in runs if (d, r) == (D, rho)})
        groups = {k: [s for d, r, _, s in runs if (d, r) == (D, rho) and s["spring_stiffness_N_per_m"] == k]
                  for k in ks}
        means = [mean_err(groups[k], "lift_normalised", "lift_normalised_standard_error") for k in ks]
        tag = f"d_I/d_p {D:g}, rho_I/rho_p {rho:g}"
        ax.errorbar(ks, [m for m, _ in means], yerr=[e for _, e in means], fmt="o-", color=f"C{j}", capsize=4,
                    label=f"DEM, mean over seeds, {tag}")
        for k in ks:
            ax.plot([k] * len(groups[k]), [s["lift_normalised"] for s in groups[k]], ".", color=f"C{j}", alpha=0.5)
        rows += [[D, rho, k, len(groups[k]), m, e,
                  statistics.mean(s["extension_mean_d"] for s in groups[k])] for k, (m, e) in zip(ks, means)]
    ax.set_xscale("log")
    ax.set_xlabel("spring stiffness k [N/m]")
    ax.set_ylabel("F_lift / (m_I g_y)")
    ax.set_title("Lift against the spring's stiffness (dots: single runs)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    write_table(study["report"], study["name"] + "-stiffness.csv",
                ["size_ratio", "density_ratio", "stiffness_N_per_m", "seeds", "lift_normalised", "error",
                 "extension_mean_d"], rows)
    save_figure(fig, study["report"], f"{study['name']}-stiffness.png")


def by_size(runs, density):
    """Per d_I/d_p at one density: the summaries of its runs (seeds)."""
    out = {}
    for D in sorted({D for D, r, _, _ in runs if r == density}):
        ss = [s for d, r, _, s in runs if d == D and r == density]
        out[D] = ss
    return out


def finish(study, fig, ax, ylabel, title, suffix):
    """Labels (x: d_I/d_p), grid and legend; <name>-<suffix>.png."""
    ax.set_xlabel("d_I / d_p")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1))  # beside the axes: no point hidden
    save_figure(fig, study["report"], f"{study['name']}-{suffix}.png")


def plot_lift(study, runs, material):
    """Fig. 5.7: F_lift/(rho_I g_y V_I) against d_I/d_p at rho_I = rho_p."""
    groups = by_size(runs, 1.0)
    if not groups:
        return
    sizes = sorted(groups)
    all_ss = [s for ss in groups.values() for s in ss]
    phi = statistics.mean(s["solid_fraction_at_anchor"] for s in all_ss)
    inertial = statistics.mean(s["inertial_number_at_anchor"] for s in all_ss)
    mu = statistics.mean(s["friction_at_anchor"] for s in all_ss)
    rho_p = float(material.get("DEM/Species 1/Density", 2500))
    d_p = float(material.get("DEM/Species 1/Diameter", 5e-3))
    theta = math.radians(all_ss[0]["inclination_deg"])
    g_y = 9.81 * math.cos(theta)
    fig, ax = plt.subplots(figsize=(7, 5))
    dem = [mean_err(groups[D], "lift_normalised", "lift_normalised_standard_error") for D in sizes]
    ax.errorbar(sizes, [m for m, _ in dem], yerr=[e for _, e in dem], fmt="x", color="k", ms=8, capsize=4,
                label="DEM, spring (batch-means SE)")
    model = [mean_err(groups[D], "lift_normalised_model") for D in sizes]
    ax.plot(sizes, [m for m, _ in model], "D", mfc="none", color="C0", ms=7,
            label="thermal-lift model, Eq. 5.32 (this run's dP, dT)")
    D = np.linspace(1, max(4.5, max(sizes) + 0.5), 200)
    ax.plot(D, jing(D, phi), "-", color="C1", label=f"Jing et al., Eq. 5.7 (phi = {phi:.3f})")
    for (label, a0b0), style in zip(SAFFMAN.items(), ["-.", "--"]):
        ax.plot(D, [van_der_vaart(x, phi, inertial, mu, a0b0, rho_p, g_y, d_p) for x in D], style, color="C2",
                label=f"{label}, I = {inertial:.3f}, mu = {mu:.2f}")
    ax.axhline(1, color="k", lw=0.8)
    ax.axhline(phi, color="grey", ls=":", label=f"continuum limit phi = {phi:.3f}")
    finish(study, fig, ax, "F_lift / (rho_I g_y V_I)", "Lift on an intruder, rho_I = rho_p (thesis Fig. 5.7)", "lift")


def plot_perturbation(study, runs):
    """Fig. 5.9: dP/P_0 and dT/T_0 against d_I/d_p, each density."""
    fig, ax = plt.subplots(figsize=(7, 5))
    densities = sorted({r for _, r, _, _ in runs})
    for j, density in enumerate(densities):
        groups = by_size(runs, density)
        sizes = sorted(groups)
        shift = 0.03 * (j - (len(densities) - 1) / 2)
        for key, se, marker, name in (("pressure_change_relative", "pressure_change_standard_error", "o", "dP/P_0"),
                                      ("temperature_change_relative", "temperature_change_standard_error", "s",
                                       "dT/T_0")):
            v = [mean_err(groups[D], key, se) for D in sizes]
            ax.errorbar([D + shift for D in sizes], [m for m, _ in v], yerr=[e for _, e in v], fmt=marker + "-",
                        color=f"C{j}", mfc="none" if marker == "s" else None, capsize=3, lw=0.8,
                        label=f"DEM {name}, rho_I/rho_p = {density:g}")
    # The thesis' Fig. 5.11 takes the hydrostatic P_0; ours is the CG one of
    # the reference window. The same ratio as the thesis': P_1 against the
    # weight of the layer above the anchor.
    groups = by_size(runs, 1.0)
    if groups:
        sizes = sorted(groups)
        ax.plot(sizes, [statistics.mean(s["pressure_intruder_Pa"] / s["pressure_overburden_Pa"] - 1 for s in groups[D])
                        for D in sizes], "k^:", mfc="none", label="DEM P_1/overburden - 1, rho_I/rho_p = 1")
    ax.plot(list(THESIS_PRESSURE), [p / THESIS_P0 - 1 for p in THESIS_PRESSURE.values()], "k*", ms=10,
            label="thesis Fig. 5.11: mean P at the intruder / hydrostatic - 1 (24 deg)")
    ax.axhline(0, color="k", lw=0.8)
    finish(study, fig, ax, "dP/P_0 (circles), dT/T_0 (squares)",
           "The intruder's disturbance of P and T (thesis Fig. 5.9)", "perturbation")


def plot_neutral(study, runs):
    """Fig. 5.13: the runs in the (d_I/d_p, rho_I/rho_p) plane, rising or
    sinking, with the neutral curve of Eq. 5.33 from each size's measured
    dP and dT (mean over its runs), Jing's (f(D) phi) and the DEM's own
    (F_lift/(rho_p g_y V_I), the density at which the measured lift would
    carry the weight)."""
    fig, ax = plt.subplots(figsize=(7, 5))
    # Filled: the lift is more than 2 standard errors from the weight.
    for rises, marker, color, word in ((True, "^", "C3", "rises"), (False, "v", "C0", "sinks")):
        for sure in (True, False):
            pts = [(D, r) for D, r, _, s in runs if (s["intruder_rises"] > 0.5) == rises and
                   (abs(s["lift_normalised"] - 1) > 2 * s["lift_normalised_standard_error"]) == sure]
            if pts:
                ax.plot(*zip(*pts), marker, color=color, ms=10, mfc=None if sure else "none",
                        label=f"DEM: {word}" + ("" if sure else " (within 2 SE of the weight)"))
    sizes = sorted({D for D, _, _, _ in runs})
    neutral = []
    for D in sizes:
        ss = [s for d, _, _, s in runs if d == D]
        x = statistics.mean(-s["temperature_change_relative"] + s["pressure_change_relative"] for s in ss)
        neutral.append(2 - math.exp(x))
    ax.plot(sizes, neutral, "k-", label="neutral curve of Eq. 5.33 (measured dP, dT)")
    own = []
    for D in sizes:
        ss = [s for d, _, _, s in runs if d == D]
        # Each run's error of F_lift/(rho_p g_y V_I) is its SE times rho_I/rho_p.
        errs = [s["lift_normalised_standard_error"] * s["density_ratio"] for s in ss]
        own.append((statistics.mean(s["lift_over_rho_p_g_V"] for s in ss),
                    math.sqrt(sum(e * e for e in errs)) / len(errs)))
    ax.errorbar(sizes, [m for m, _ in own], yerr=[e for _, e in own], fmt="k--", lw=0.8, capsize=3,
                label="DEM: F_lift/(rho_p g_y V_I), mean over its runs")
    phi = statistics.mean(s["solid_fraction_at_anchor"] for _, _, _, s in runs)
    D = np.linspace(1, max(sizes) + 0.5, 200)
    ax.plot(D, jing(D, phi), "-", color="C1", lw=0.8, label="neutral curve of Jing et al., f(D) phi")
    finish(study, fig, ax, "rho_I / rho_p", "Neutral buoyancy (thesis Fig. 5.13)", "neutral")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--report"]
    if len(args) != 1:
        fail("usage: intruder-sweep.py STUDY.prm [--report]")
    sweep(read_study(args[0]))
