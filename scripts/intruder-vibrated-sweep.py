#!/usr/bin/env python3
"""The intruder sweep of the vibrated box (thesis ch. 4): for every size
ratio d_I/d_p, density ratio rho_I/rho_p, peak acceleration Gamma, wall
friction and seed of a study file, one dem_intruder_vibrated run; one table
and the plot of the thesis' Fig. 4.9 (the buoyancy from the spring over
m_I g against d_I/d_p, with the generalised Archimedes model of Eq. 4.4,
c = -1.2, the hydrostatic one of Eq. 4.12 as Fig. 4.11 and the classic one)
beside Fig. 4.8 (the intruder's Voronoi solid fraction phi_I against the
fit); with wall friction on at two sizes or more, Fig. 4.13
(<name>-lift-size.png/.csv: the lift with convection against d_I/d_p beside
Eq. 4.4 and Eq. 4.14, beta = 0.59), and with more than one density ratio
Fig. 4.15 (<name>-lift-density.png/.csv: F_lift/(rho_p g V_I) against
rho_I/rho_p at each size, which Eq. 4.14 says does not depend on rho_I);
with more than one Gamma, <name>-lift-gamma.png/.csv (the lift, Eq. 4.4,
Eq. 4.12 and the bed centre's mean-square displacement against Gamma).

  /usr/bin/python3 scripts/intruder-vibrated-sweep.py params/dem-intruder-vibrated-sweep.prm
  /usr/bin/python3 scripts/intruder-vibrated-sweep.py params/dem-intruder-vibrated-sweep.prm --report
      (table and plot from the runs that exist; none started)

Every run is one call of the granular binary with --set overrides of the
parameter file the study file names. Discussion: docs/validation/segregation.md.
"""
import os
import sys

import numpy as np

from study_runs import ROOT, fail, mean_err, number_list, plt, read_prm, run_scene, save_figure, write_table

REPORT_ONLY = "--report" in sys.argv
SECTION = "DEM intruder vibrated"
# What the thesis states for its Fig. 4.8-4.9 (Gamma = 8): phi = 0.62 and
# c = -1.2; F_b/(m_I g) = 1 at d_I = d_p and -> phi for large intruders.
THESIS_PHI, THESIS_C = 0.62, -1.2
COLUMNS = ["lift_normalised", "lift_normalised_standard_error", "lift_normalised_generalised_fit",
           "lift_normalised_generalised_voronoi", "lift_normalised_classic_archimedes",
           "intruder_solid_fraction_voronoi", "intruder_solid_fraction_fit", "bulk_solid_fraction",
           "local_solid_fraction", "lift_normalised_convective_model", "lift_over_rho_p_g_V",
           "buoyancy_hydrostatic_over_weight", "buoyancy_hydrostatic_over_weight_standard_error",
           "pressure_gradient_over_rho_p_g", "extension_mean_d", "peak_acceleration_Gamma",
           "bed_msd_horizontal_centre_dp2", "bed_msd_horizontal_wall_dp2", "bed_diffusion_horizontal_centre_dp2_per_s",
           "bed_rise_centre_dp", "bed_rise_wall_dp", "bed_height_drift_dp", "wall_time_s"]


def read_study(path):
    if not os.path.isfile(path):
        fail(f"cannot read the study file '{path}'")
    e, here = read_prm(path), os.path.dirname(os.path.abspath(path))
    prm = os.path.join(here, e.get("Study/Parameter file", ""))
    if not os.path.isfile(prm):
        fail(f"{path}: entry 'Study/Parameter file': no file '{prm}'")
    return {
        "name": e.get("Study/Name", "dem-intruder-vibrated-sweep"),
        "out": os.path.join(ROOT, e.get("Study/Output directory", "output/dem-intruder-vibrated-sweep")),
        "report": os.path.join(ROOT, e.get("Study/Report directory", "docs/validation/figures")),
        "prm": prm,
        "set": {k.split("/", 2)[2]: v for k, v in e.items() if k.startswith("Study/Set/")},
        "sizes": number_list(e.get("Study/Size ratios", ""), "Study/Size ratios", 0, strict=False),
        "densities": number_list(e.get("Study/Density ratios", "1"), "Study/Density ratios", 0, strict=False),
        "gammas": number_list(e.get("Study/Peak accelerations", "8"), "Study/Peak accelerations", 0, strict=False),
        "frictions": number_list(e.get("Study/Wall frictions", "0"), "Study/Wall frictions", 0, strict=False),
        "seeds": [int(s) for s in number_list(e.get("Study/Seeds", "1"), "Study/Seeds", 0, strict=False)],
    }


def run(study, size, density, gamma, friction, seed):
    # rho_I = rho_p keeps the folder names the runs before the density sweep had.
    rho = "" if density == 1 else f"-rho{density:g}"
    out = os.path.join(study["out"], f"D{size:g}{rho}-G{gamma:g}-mu{friction:g}-seed{seed}")
    settings = dict(study["set"])
    settings.update({f"{SECTION}/Intruder diameter ratio": f"{size:g}", f"{SECTION}/Intruder density ratio": f"{density:g}",
                     f"{SECTION}/Peak acceleration": f"{gamma:g}", f"{SECTION}/Wall friction": f"{friction:g}",
                     f"{SECTION}/Seed": seed})
    return run_scene(out, study["prm"], settings, REPORT_ONLY,
                     f"d_I/d_p {size:g}, rho_I/rho_p {density:g}, Gamma {gamma:g}, wall friction {friction:g}, seed {seed}")


def generalised(D, phi, c):
    """F_b/(m_I g) of Eq. 4.4 at rho_I = rho_p: phi / phi_I, phi_I = (phi - 1) D^c + 1."""
    return phi / ((phi - 1.0) * D ** c + 1.0)


def label_axes(ax, xlabel, ylabel, title, ncol=2):
    """Labels, grid and the legend below the axes (no point hidden)."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=ncol)


def over_seeds(runs):
    """The runs grouped by (size, Gamma, wall friction, density) in order:
    each point's summaries, one per seed."""
    groups = {}
    for D, G, mu, _, s, rho in sorted(runs, key=lambda r: (r[5], r[2], r[1], r[0], r[3])):
        groups.setdefault((D, G, mu, rho), []).append(s)
    return groups


def seed_mean(ss, key, se_key=None):
    """mean_err over a point's seeds, or (nan, nan) when a run has not the
    key (a summary written before it existed, or a figure that only some
    set-ups report, as Eq. 4.14 with wall friction)."""
    if all(key in s and (se_key is None or se_key in s) for s in ss):
        return mean_err(ss, key, se_key)
    return np.nan, np.nan


def cell(value):
    """A table cell: empty where a figure does not exist."""
    return "" if isinstance(value, float) and np.isnan(value) else value


# The seed means table: per point the mean over its seeds, with errors from
# mean_err (the larger of the seeds' scatter and their batch errors).
MEAN_COLUMNS = [("lift_normalised", "lift_normalised_standard_error"), ("lift_normalised_generalised_voronoi", None),
                ("lift_normalised_generalised_fit", None), ("lift_normalised_classic_archimedes", None),
                ("lift_normalised_convective_model", None),
                ("buoyancy_hydrostatic_over_weight", "buoyancy_hydrostatic_over_weight_standard_error"),
                ("intruder_solid_fraction_voronoi", None), ("intruder_solid_fraction_fit", None),
                ("bulk_solid_fraction", None), ("bed_msd_horizontal_centre_dp2", None), ("bed_rise_centre_dp", None),
                ("bed_rise_wall_dp", None), ("extension_mean_d", None)]


def seed_means_table(study, runs):
    """<name>-seed-means.csv: every point's mean and error over its seeds."""
    header = ["size_ratio", "gamma", "wall_friction", "density_ratio", "seeds"]
    for key, _ in MEAN_COLUMNS:
        header += [key, key + "_error"]
    rows = []
    for (D, G, mu, rho), ss in over_seeds(runs).items():
        row = [D, G, mu, rho, len(ss)]
        for key, se in MEAN_COLUMNS:
            row += [cell(v) for v in seed_mean(ss, key, se)]
        rows.append(row)
    write_table(study["report"], study["name"] + "-seed-means.csv", header, rows, quiet=True)


def plot(study, runs):
    """Fig. 4.9 and 4.8 at rho_I = rho_p: each point the mean over its
    seeds, its error bar mean_err's."""
    groups = {k: ss for k, ss in over_seeds(runs).items() if k[3] == 1}
    if not groups:
        return
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 5.2))
    D = np.linspace(1.0, max(max(k[0] for k in groups), 4.0), 200)
    for (gamma, friction) in sorted({(k[1], k[2]) for k in groups}):
        pts = [(k[0], ss) for k, ss in groups.items() if k[1:3] == (gamma, friction)]
        x = [p[0] for p in pts]
        seeds = sorted({len(ss) for _, ss in pts})
        tag = f"Gamma {gamma:g}, wall friction {friction:g}"
        lift = [mean_err(ss, "lift_normalised", "lift_normalised_standard_error") for _, ss in pts]
        ax.errorbar(x, [m for m, _ in lift], yerr=[e for _, e in lift], fmt="o", capsize=3,
                    label=f"DEM spring, {tag} ({'/'.join(map(str, seeds))} seeds a point)")
        ax.plot(x, [mean_err(ss, "lift_normalised_generalised_voronoi")[0] for _, ss in pts], "s", mfc="none",
                label=f"Eq. 4.4 with the measured phi, phi_I ({tag})")
        h = [seed_mean(ss, "buoyancy_hydrostatic_over_weight", "buoyancy_hydrostatic_over_weight_standard_error")
             for _, ss in pts]
        if not all(np.isnan(m) for m, _ in h):  # Fig. 4.11: the CG pressure gradient times the Voronoi volume
            ax.errorbar(x, [m for m, _ in h], yerr=[e for _, e in h], fmt="D",
                        mfc="none", capsize=3, label=f"Eq. 4.12, -dP/dz V_Voronoi ({tag})")
        if friction > 0:  # the walls drive convection: Eq. 4.14's buoyancy plus slow drag (beta = 0.59)
            ax.plot(x, [seed_mean(ss, "lift_normalised_convective_model")[0] for _, ss in pts], "^", mfc="none",
                    label=f"Eq. 4.14, beta = 0.59 ({tag})")
        phi_I = [mean_err(ss, "intruder_solid_fraction_voronoi") for _, ss in pts]
        bx.errorbar(x, [m for m, _ in phi_I], yerr=[e for _, e in phi_I], fmt="o", capsize=3,
                    label=f"DEM Voronoi phi_I, {tag}")
    phi = float(np.mean([s["bulk_solid_fraction"] for ss in groups.values() for s in ss]))
    ax.plot(D, generalised(D, phi, THESIS_C), "-", label=f"Eq. 4.4, c = -1.2, our phi = {phi:.3f}")
    ax.plot(D, generalised(D, THESIS_PHI, THESIS_C), "--", label="thesis: Eq. 4.4 with phi = 0.62, c = -1.2 (Fig. 4.9)")
    ax.plot(D, np.full_like(D, phi), ":", label="classic phi rho_p g V_I")
    ax.axhline(1.0, color="grey", lw=0.8)
    bx.plot(D, (phi - 1.0) * D ** THESIS_C + 1.0, "-", label=f"fit, c = -1.2, phi = {phi:.3f}")
    bx.plot(D, (THESIS_PHI - 1.0) * D ** THESIS_C + 1.0, "--", label="thesis: phi = 0.62, c = -1.2 (Fig. 4.8)")
    label_axes(ax, "d_I / d_p", "F_lift / (m_I g)", "Buoyancy from the spring (Fig. 4.9)")
    label_axes(bx, "d_I / d_p", "phi_I = V_I / V_Voronoi", "Intruder solid fraction (Fig. 4.8)")
    save_figure(fig, study["report"], f"{study['name']}.png")


def lift_size_figure(study, runs):
    """Fig. 4.13: with the walls' friction on (convection), the spring's
    F_lift/(m_I g) against d_I/d_p beside the buoyancy alone (Eq. 4.4 with
    the measured phi_I; Eq. 4.12) and buoyancy plus slow drag (Eq. 4.14);
    each point the mean over its seeds."""
    groups = {k: ss for k, ss in over_seeds(runs).items() if k[2] > 0 and k[3] == 1}
    if len({k[0] for k in groups}) < 2:  # a curve against the size needs two sizes
        return
    fig, ax = plt.subplots(figsize=(6.5, 5.2))
    rows = []
    for (gamma, friction) in sorted({(k[1], k[2]) for k in groups}):
        pts = [(k[0], ss) for k, ss in groups.items() if k[1:3] == (gamma, friction)]
        x, tag = [p[0] for p in pts], f"Gamma {gamma:g}, wall friction {friction:g}"
        lift = [mean_err(ss, "lift_normalised", "lift_normalised_standard_error") for _, ss in pts]
        buoy = [mean_err(ss, "lift_normalised_generalised_voronoi")[0] for _, ss in pts]
        model = [seed_mean(ss, "lift_normalised_convective_model")[0] for _, ss in pts]
        hydro = [seed_mean(ss, "buoyancy_hydrostatic_over_weight")[0] for _, ss in pts]
        ax.errorbar(x, [m for m, _ in lift], yerr=[e for _, e in lift], fmt="o", capsize=3, label=f"DEM spring, {tag}")
        ax.plot(x, buoy, "s", mfc="none", label="Eq. 4.4, measured phi_I (buoyancy only)")
        ax.plot(x, model, "^", mfc="none", label="Eq. 4.14, beta = 0.59 (buoyancy + drag)")
        rows += [[D, gamma, friction, len(ss), l, e, b, cell(m), cell(h)]
                 for (D, ss), (l, e), b, m, h in zip(pts, lift, buoy, model, hydro)]
    D = np.linspace(1.0, max(4.0, max(k[0] for k in groups)), 200)
    ax.plot(D, generalised(D, THESIS_PHI, -1.35), "-", label="thesis' Fig. 4.13 line: Eq. 4.4, phi = 0.62, c = -1.35")
    ax.axhline(1.0, color="grey", ls="--", lw=0.8)
    label_axes(ax, "d_I / d_p", "F_lift / (m_I g)", "Lift with convection (Fig. 4.13)")
    write_table(study["report"], study["name"] + "-lift-size.csv",
                ["size_ratio", "gamma", "wall_friction", "seeds", "lift_normalised", "lift_normalised_standard_error",
                 "eq_4_4_voronoi", "eq_4_14", "eq_4_12_hydrostatic"], rows)
    save_figure(fig, study["report"], f"{study['name']}-lift-size.png")


def lift_density_figure(study, runs):
    """Fig. 4.15: F_lift/(rho_p g V_I) against rho_I/rho_p at each size,
    Gamma and wall friction: Eq. 4.14 makes the lift itself independent of
    rho_I (only its weight-normalised value falls as 1/rho_I); each point
    the mean over its seeds."""
    groups = over_seeds(runs)
    curves = sorted({k[:3] for k in groups if len({q[3] for q in groups if q[:3] == k[:3]}) > 1})
    if not curves:
        return
    fig, ax = plt.subplots(figsize=(6.5, 5.2))
    rows = []
    for (size, gamma, friction) in curves:
        pts = sorted((k[3], ss) for k, ss in groups.items() if k[:3] == (size, gamma, friction))
        x, tag = [p[0] for p in pts], f"d_I/d_p {size:g}, Gamma {gamma:g}, wall friction {friction:g}"
        # Over rho_p g V_I: the weight-normalised figures times rho_I/rho_p.
        lift = [mean_err(ss, "lift_normalised", "lift_normalised_standard_error") for _, ss in pts]
        lift = [(m * rho, e * rho) for (m, e), rho in zip(lift, x)]
        model = [seed_mean(ss, "lift_normalised_convective_model")[0] * rho for rho, ss in pts]
        buoy = [mean_err(ss, "lift_normalised_generalised_voronoi")[0] * rho for rho, ss in pts]
        ax.errorbar(x, [m for m, _ in lift], yerr=[e for _, e in lift], fmt="o", capsize=3, label=f"DEM spring, {tag}")
        ax.plot(x, model, "^--", mfc="none", label=f"Eq. 4.14, beta = 0.59 ({tag})")
        ax.plot(x, buoy, "s:", mfc="none", label=f"Eq. 4.4, measured phi_I ({tag})")
        rows += [[size, gamma, friction, rho, len(ss), l, e, cell(m), b]
                 for (rho, ss), (l, e), m, b in zip(pts, lift, model, buoy)]
    label_axes(ax, "rho_I / rho_p", "F_lift / (rho_p g V_I)", "Lift against the intruder's density (Fig. 4.15)", ncol=1)
    write_table(study["report"], study["name"] + "-lift-density.csv",
                ["size_ratio", "gamma", "wall_friction", "density_ratio", "seeds", "lift_over_rho_p_g_V",
                 "standard_error", "eq_4_14", "eq_4_4_voronoi"], rows)
    save_figure(fig, study["report"], f"{study['name']}-lift-density.png")


def lift_gamma_figure(study, runs):
    """The lift against the peak acceleration Gamma (the thesis varies it
    in Fig. 4.5-4.7 and 4.14): at each size, wall friction and density with
    two Gammas or more, the spring's F_lift/(m_I g) beside Eq. 4.4 and
    Eq. 4.12, and the centre's horizontal MSD over the window (is the bed
    fluid?); each point the mean over its seeds."""
    groups = over_seeds(runs)
    curves = sorted({(k[0], k[2], k[3]) for k in groups})
    curves = [c for c in curves if len({k[1] for k in groups if (k[0], k[2], k[3]) == c}) > 1]
    if not curves:
        return
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 5.2))
    rows = []
    for j, (size, friction, rho) in enumerate(curves):
        pts = sorted((k[1], ss) for k, ss in groups.items() if (k[0], k[2], k[3]) == (size, friction, rho))
        x, tag = [p[0] for p in pts], f"d_I/d_p {size:g}, wall friction {friction:g}, rho_I/rho_p {rho:g}"
        lift = [mean_err(ss, "lift_normalised", "lift_normalised_standard_error") for _, ss in pts]
        buoy = [mean_err(ss, "lift_normalised_generalised_voronoi")[0] for _, ss in pts]
        hydro = [seed_mean(ss, "buoyancy_hydrostatic_over_weight", "buoyancy_hydrostatic_over_weight_standard_error")
                 for _, ss in pts]
        msd = [mean_err(ss, "bed_msd_horizontal_centre_dp2")[0] for _, ss in pts]
        ax.errorbar(x, [m for m, _ in lift], yerr=[e for _, e in lift], fmt="o-", color=f"C{j}", capsize=3,
                    label=f"DEM spring, {tag}")
        ax.plot(x, buoy, "s:", color=f"C{j}", mfc="none", label="Eq. 4.4, measured phi_I")
        ax.errorbar(x, [m for m, _ in hydro], yerr=[e for _, e in hydro], fmt="D--", color=f"C{j}", mfc="none",
                    capsize=3, label="Eq. 4.12, -dP/dz V_Voronoi")
        bx.plot(x, msd, "o-", color=f"C{j}", label=tag)
        rows += [[size, friction, rho, G, len(ss), l, e, b, cell(h), cell(he), m]
                 for (G, ss), (l, e), b, (h, he), m in zip(pts, lift, buoy, hydro, msd)]
    ax.axhline(1.0, color="grey", lw=0.8)
    bx.axhline(1.0, color="grey", ls="--", lw=0.8, label="1 d_p^2: a diameter, past the cage")
    label_axes(ax, "Gamma = A w^2 / g", "F / (m_I g)", "Lift and buoyancy against Gamma", ncol=1)
    label_axes(bx, "Gamma = A w^2 / g", "horizontal MSD of the centre over the window [d_p^2]",
               "Is the bed's centre fluid?", ncol=1)
    write_table(study["report"], study["name"] + "-lift-gamma.csv",
                ["size_ratio", "wall_friction", "density_ratio", "gamma", "seeds", "lift_normalised",
                 "lift_normalised_error", "eq_4_4_voronoi", "eq_4_12_hydrostatic", "eq_4_12_error",
                 "msd_centre_dp2"], rows)
    save_figure(fig, study["report"], f"{study['name']}-lift-gamma.png")


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("--"):
        fail("usage: intruder-vibrated-sweep.py STUDY.prm [--report]")
    study = read_study(sys.argv[1])
    runs = []
    for friction in study["frictions"]:
        for gamma in study["gammas"]:
            for size in study["sizes"]:
                for density in study["densities"]:
                    for seed in study["seeds"]:
                        s = run(study, size, density, gamma, friction, seed)
                        if s is not None:
                            runs.append((size, gamma, friction, seed, s, density))
    total = (len(study["sizes"]) * len(study["densities"]) * len(study["gammas"]) * len(study["frictions"])
             * len(study["seeds"]))
    print(f"{len(runs)} of {total} runs exist")
    if not runs:  # a --report without runs keeps the table and plot that are there
        return
    rows = [[D, rho, G, mu, seed] + [s.get(k, "") for k in COLUMNS] for D, G, mu, seed, s, rho in runs]
    write_table(study["report"], study["name"] + ".csv",
                ["size_ratio", "density_ratio", "gamma", "wall_friction", "seed"] + COLUMNS, rows)
    seed_means_table(study, runs)
    plot(study, runs)
    lift_size_figure(study, runs)
    lift_density_figure(study, runs)
    lift_gamma_figure(study, runs)


if __name__ == "__main__":
    main()
