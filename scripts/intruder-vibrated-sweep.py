#!/usr/bin/env python3
"""The intruder sweep of the vibrated box (thesis ch. 4): for every size
ratio d_I/d_p, peak acceleration Gamma, wall friction and seed of a study
file, one dem_intruder_vibrated run; one table and the plot of the thesis'
Fig. 4.9 (the buoyancy from the spring over m_I g against d_I/d_p, with the
generalised Archimedes model of Eq. 4.4, c = -1.2, and the classic one)
beside Fig. 4.8 (the intruder's Voronoi solid fraction phi_I against the fit).

  /usr/bin/python3 scripts/intruder-vibrated-sweep.py params/dem-intruder-vibrated-sweep.prm
  /usr/bin/python3 scripts/intruder-vibrated-sweep.py params/dem-intruder-vibrated-sweep.prm --report
      (table and plot from the runs that exist; none started)

Every run is one call of the granular binary with --set overrides of the
parameter file the study file names. Discussion: docs/validation/segregation.md.
"""
import os
import sys

import numpy as np

from study_runs import ROOT, fail, number_list, plt, read_prm, run_scene, save_figure, write_table

REPORT_ONLY = "--report" in sys.argv
SECTION = "DEM intruder vibrated"
# What the thesis states for its Fig. 4.8-4.9 (Gamma = 8): phi = 0.62 and
# c = -1.2; F_b/(m_I g) = 1 at d_I = d_p and -> phi for large intruders.
THESIS_PHI, THESIS_C = 0.62, -1.2
COLUMNS = ["lift_normalised", "lift_normalised_standard_error", "lift_normalised_generalised_fit",
           "lift_normalised_generalised_voronoi", "lift_normalised_classic_archimedes",
           "intruder_solid_fraction_voronoi", "intruder_solid_fraction_fit", "bulk_solid_fraction",
           "local_solid_fraction", "lift_normalised_convective_model", "extension_mean_d", "peak_acceleration_Gamma",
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
        "gammas": number_list(e.get("Study/Peak accelerations", "8"), "Study/Peak accelerations", 0, strict=False),
        "frictions": number_list(e.get("Study/Wall frictions", "0"), "Study/Wall frictions", 0, strict=False),
        "seeds": [int(s) for s in number_list(e.get("Study/Seeds", "1"), "Study/Seeds", 0, strict=False)],
    }


def run(study, size, gamma, friction, seed):
    out = os.path.join(study["out"], f"D{size:g}-G{gamma:g}-mu{friction:g}-seed{seed}")
    settings = dict(study["set"])
    settings.update({f"{SECTION}/Intruder diameter ratio": f"{size:g}", f"{SECTION}/Peak acceleration": f"{gamma:g}",
                     f"{SECTION}/Wall friction": f"{friction:g}", f"{SECTION}/Seed": seed})
    return run_scene(out, study["prm"], settings, REPORT_ONLY,
                     f"d_I/d_p {size:g}, Gamma {gamma:g}, wall friction {friction:g}, seed {seed}")


def generalised(D, phi, c):
    """F_b/(m_I g) of Eq. 4.4 at rho_I = rho_p: phi / phi_I, phi_I = (phi - 1) D^c + 1."""
    return phi / ((phi - 1.0) * D ** c + 1.0)


def plot(study, runs):
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 5.2))
    D = np.linspace(1.0, max(max(r[0] for r in runs), 4.0), 200)
    for (gamma, friction) in sorted({(r[1], r[2]) for r in runs}):
        pts = sorted((r[0], r[4]) for r in runs if r[1] == gamma and r[2] == friction)
        x = [p[0] for p in pts]
        tag = f"Gamma {gamma:g}, wall friction {friction:g}"
        ax.errorbar(x, [s["lift_normalised"] for _, s in pts], yerr=[s["lift_normalised_standard_error"] for _, s in pts],
                    fmt="o", capsize=3, label=f"DEM spring, {tag}")
        ax.plot(x, [s["lift_normalised_generalised_voronoi"] for _, s in pts], "s", mfc="none",
                label=f"Eq. 4.4 with the measured phi, phi_I ({tag})")
        if friction > 0:  # the walls drive convection: Eq. 4.14's buoyancy plus slow drag (beta = 0.59)
            ax.plot(x, [s.get("lift_normalised_convective_model", np.nan) for _, s in pts], "^", mfc="none",
                    label=f"Eq. 4.14, beta = 0.59 ({tag})")
        bx.plot(x, [s["intruder_solid_fraction_voronoi"] for _, s in pts], "o", label=f"DEM Voronoi phi_I, {tag}")
    phi = float(np.mean([s["bulk_solid_fraction"] for *_, s in runs]))
    ax.plot(D, generalised(D, phi, THESIS_C), "-", label=f"Eq. 4.4, c = -1.2, our phi = {phi:.3f}")
    ax.plot(D, generalised(D, THESIS_PHI, THESIS_C), "--", label="thesis: Eq. 4.4 with phi = 0.62, c = -1.2 (Fig. 4.9)")
    ax.plot(D, np.full_like(D, phi), ":", label="classic phi rho_p g V_I")
    ax.axhline(1.0, color="grey", lw=0.8)
    bx.plot(D, (phi - 1.0) * D ** THESIS_C + 1.0, "-", label=f"fit, c = -1.2, phi = {phi:.3f}")
    bx.plot(D, (THESIS_PHI - 1.0) * D ** THESIS_C + 1.0, "--", label="thesis: phi = 0.62, c = -1.2 (Fig. 4.8)")
    for a, yl, t in ((ax, "F_lift / (m_I g)", "Buoyancy from the spring (Fig. 4.9)"),
                     (bx, "phi_I = V_I / V_Voronoi", "Intruder solid fraction (Fig. 4.8)")):
        a.set_xlabel("d_I / d_p")
        a.set_ylabel(yl)
        a.set_title(t)
        a.grid(True, alpha=0.3)
        a.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)  # below: no point hidden
    save_figure(fig, study["report"], f"{study['name']}.png")


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("--"):
        fail("usage: intruder-vibrated-sweep.py STUDY.prm [--report]")
    study = read_study(sys.argv[1])
    runs = []
    for friction in study["frictions"]:
        for gamma in study["gammas"]:
            for size in study["sizes"]:
                for seed in study["seeds"]:
                    s = run(study, size, gamma, friction, seed)
                    if s is not None:
                        runs.append((size, gamma, friction, seed, s))
    total = len(study["sizes"]) * len(study["gammas"]) * len(study["frictions"]) * len(study["seeds"])
    print(f"{len(runs)} of {total} runs exist")
    if not runs:  # a --report without runs keeps the table and plot that are there
        return
    rows = [[D, G, mu, seed] + [s.get(k, "") for k in COLUMNS] for D, G, mu, seed, s in runs]
    write_table(study["report"], study["name"] + ".csv", ["size_ratio", "gamma", "wall_friction", "seed"] + COLUMNS, rows)
    plot(study, runs)


if __name__ == "__main__":
    main()
