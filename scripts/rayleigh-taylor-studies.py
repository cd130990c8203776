#!/usr/bin/env python3
"""The rayleigh_taylor validation studies: sets of runs of one scene that
differ in a few entries, their key figures gathered into one table (CSV)
and plot (PNG) in docs/validation/ (docs/theory/two_phase.md §8 discusses
them).

  python3 scripts/rayleigh-taylor-studies.py growth   # validation 1: single modes, 3 wavelengths,
                                                      #   Stokes and inertia, refinement + uniform
  python3 scripts/rayleigh-taylor-studies.py drag     # the same with interphase drag: Stokes + drag,
                                                      #   inertia + drag, the Darcy limit
  python3 scripts/rayleigh-taylor-studies.py yield    # validation 3: a Bingham yield-stress sweep, Y_c
  python3 scripts/rayleigh-taylor-studies.py width    # validation 4: l_x = 200, 400, 600 mm
  python3 scripts/rayleigh-taylor-studies.py all
  python3 scripts/rayleigh-taylor-studies.py --report growth   # table and plot of the runs done so far

Each run writes into output/studies/<study>/<run>/; a run whose summary.json
says "ok" is not run again (delete its folder to redo it), so an
interrupted study resumes (scripts/study_runs.py). The binary is
build/bin/granular; GRANULAR_BIN overrides it. Needs numpy and matplotlib.
"""
import math
import os
import sys

from study_runs import plt, run_scene, save_figure, write_table as write_csv, ROOT

# --report: tables and plots from the runs that exist, none started.
REPORT_ONLY = "--report" in sys.argv
HERE = ROOT
OUT = os.path.join(HERE, "output", "studies")
DOCS = os.path.join(HERE, "docs", "validation")
SINGLE = os.path.join(HERE, "tests", "e2e", "rayleigh_taylor", "single-mode.prm")
MULTI = os.path.join(HERE, "params", "rayleigh-taylor-newtonian.prm")


def run(study, name, prm, settings):
    """Runs one configuration (or reuses a completed run); returns its summary."""
    return run_scene(os.path.join(OUT, study, name), prm, settings, REPORT_ONLY, f"{study}/{name}")


def write_table(name, header, rows):
    write_csv(DOCS, name, header, rows)


def save(fig, name):
    save_figure(fig, DOCS, name)


# ---------------------------------------------------------------------------
# Validation 1: single-mode growth against the box theory, three wavelengths
# (the longest-but-one, the fastest k_c, a short one), Stokes and inertia, a
# refinement ladder in which the finest cell, the interface width and the
# largest time step halve together; the uniform mesh beside the adaptive one
# at the two coarser levels.
WAVELENGTH_MODES = {"100": 4, "66.7": 6, "40": 10}  # cosine mode m: lambda = 2 l_x / m
LADDER = [(2, 0.002, 0.02), (3, 0.001, 0.01), (4, 0.0005, 0.005)]  # level, width, dt_max


def growth_settings(m, level, width, dt, inertia, adaptive=True):
    amplitude = 0.00005 if inertia else 0.0005
    s = {
        "Initial interface/Function": f"0.1 + {amplitude}*cos({m}*pi*x/0.2)",
        "Initial interface/Width": width,
        "Rayleigh-Taylor/Seeded wavelength": 0.4 / m,
        "Adaptive refinement/Maximum level": level,
        "Adaptive refinement/Enabled": "true" if adaptive else "false",
        "Time stepping/Maximum time step": dt,
        "Time stepping/Initial time step": min(dt, 0.005),
    }
    if inertia:
        # From rest the decaying eigenmode dies out after ~1 s; the fits stay
        # below 0.05 lambda, where the growth is linear.
        s.update({"Time stepping/Inertia": "true", "Time stepping/End time": 2.5,
                  "Rayleigh-Taylor/Fit start time": 1.0, "Rayleigh-Taylor/Fit amplitude limit": 0.05,
                  "Rayleigh-Taylor/Output interval": 0.05})
    return s


def single_mode_rows(study, regimes, settings, with_uniform=False, extra=None):
    """Runs every (regime, wavelength, level) of a single-mode study; one row each
    (plus extra(regime, m, key figures) at its end when given)."""
    rows = []
    for regime in regimes:
        for lam, m in WAVELENGTH_MODES.items():
            for level, width, dt in LADDER:
                # uniform beside adaptive: the Stokes 66.7 mm mode at levels 2, 3
                uniform = with_uniform and level < 4 and lam == "66.7" and regime == "stokes"
                meshes = ["adaptive"] + (["uniform"] if uniform else [])
                for mesh in meshes:
                    name = f"{regime}-lambda{lam}-level{level}-{mesh}"
                    prm = settings(regime, m, level, width, dt, mesh == "adaptive")
                    s = run(study, name, SINGLE, prm)
                    if s is None:
                        continue
                    rows.append([regime, float(s["seeded_mode_lambda_mm"]), level, mesh, 1e3 * width,
                                 1e3 * prm["Time stepping/Maximum time step"],
                                 s["dofs_max"], s["steps"], s["wall_time_s"], s["seeded_mode_n_per_s"],
                                 s["seeded_mode_n_error_per_s"], s["seeded_mode_n_theory_per_s"],
                                 s["seeded_mode_relative_error"], s["volume_error_heavy"]]
                                + ([extra(regime, m, s)] if extra else []))
    return rows


SINGLE_MODE_HEADER = ["regime", "lambda_mm", "max_level", "mesh", "interface_width_mm", "dt_max_ms", "dofs_max",
                      "steps", "wall_time_s", "n_per_s", "n_fit_error_per_s", "n_theory_per_s", "relative_error",
                      "volume_error_heavy"]


def plot_single_mode(rows, regimes, titles, name, title):
    fig, axes = plt.subplots(1, len(regimes), figsize=(5.5 * len(regimes), 4.2), sharey=True)
    for ax, regime in zip(axes, regimes):
        for lam in WAVELENGTH_MODES:
            for mesh, style in (("adaptive", "o-"), ("uniform", "s--")):
                pts = [(r[8], 100 * abs(r[12])) for r in rows
                       if r[0] == regime and abs(r[1] - float(lam)) < 1 and r[3] == mesh]
                if pts:
                    ax.loglog(*zip(*pts), style, label=f"lambda {lam} mm, {mesh}")
        ax.axhline(1.0, color="grey", lw=0.8, ls=":")
        ax.set_title(titles[regime])
        ax.set_xlabel("wall time [s]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("|n - n_theory| / n_theory [%]")
    axes[-1].legend(fontsize=8)
    fig.suptitle(title)
    save(fig, name)


def growth_study():
    def settings(regime, m, level, width, dt, adaptive):
        return growth_settings(m, level, width, dt, regime == "inertia", adaptive)

    rows = single_mode_rows("growth", ("stokes", "inertia"), settings, with_uniform=True)
    write_table("rayleigh-taylor-growth-study.csv", SINGLE_MODE_HEADER, rows)
    plot_single_mode(rows, ("stokes", "inertia"), {"stokes": "Stokes limit", "inertia": "with inertia"},
                     "rayleigh-taylor-growth-study.png",
                     "Single-mode growth rate against the box theory: levels 2-4 (cell, width, dt halve together)")


# ---------------------------------------------------------------------------
# Validation 1 with the interphase drag: the same three modes and ladder
# with a prescribed isotropic drag in both media, against the stability
# module's layered theory with that drag. beta = 5000 kg/(m^3 s) more than
# halves the creeping rate (Stokes + drag) and slows the inertial one;
# beta = 1e6 is the Darcy regime (beta is 390 times eta k^2 at 66.7 mm),
# whose limit is n = dw k / (beta_H coth k h_H + beta_L coth k h_L), ~0.018
# 1/s at 66.7 mm; the theory lies 5 % below it there (the viscous boundary
# layer at the interface, of relative size k / sqrt(k^2 + beta/eta)). The
# Darcy runs keep the ladder's n dt (the split step's error) and run to 2/n.
DRAG_MODERATE, DRAG_DARCY = 5000.0, 1.0e6
DRIVING_WEIGHT = 3500 * 0.6 * 0.18478314  # (rho_H - rho_L) phi g_eff of single-mode.prm [N/m^3]


def darcy_limit_rate(m, beta=DRAG_DARCY, height=0.1, driving_weight=DRIVING_WEIGHT):
    """The Darcy limit for cosine mode m of the 200 mm box with layers of
    `height`: before a run, from the file's values (its length and step);
    in the table, from the weights the run reports."""
    k = m * math.pi / 0.2
    coth = 1 / math.tanh(k * height)
    return driving_weight * k / (2 * beta * coth)


def reported_darcy_limit(regime, m, s):
    if regime != "darcy":
        return float("nan")
    weight = s["net_weight_heavy_N_per_m3"] - s["net_weight_light_N_per_m3"]
    return darcy_limit_rate(m, s["drag_heavy_vertical_kg_per_m3_s"], driving_weight=weight)


def drag_settings(regime, m, level, width, dt, adaptive):
    s = growth_settings(m, level, width, dt, regime == "inertia-drag", adaptive)
    beta = DRAG_DARCY if regime == "darcy" else DRAG_MODERATE
    s.update({"Fluidization/Drag on grain motion": "prescribed", "Fluidization/Heavy drag coefficient": beta,
              "Fluidization/Light drag coefficient": beta})
    if regime == "stokes-drag":
        s.update({"Time stepping/End time": 1.5})
    if regime == "darcy":
        n = darcy_limit_rate(m)
        s.update({"Time stepping/End time": 2 / n, "Time stepping/Maximum time step": dt * 3.55 / n,
                  "Rayleigh-Taylor/Output interval": 0.05 / n})
    return s


DRAG_REGIMES = ("stokes-drag", "inertia-drag", "darcy")


def drag_study():
    rows = single_mode_rows("drag", DRAG_REGIMES, drag_settings,
                            extra=reported_darcy_limit)
    write_table("rayleigh-taylor-drag-study.csv", SINGLE_MODE_HEADER + ["n_darcy_limit_per_s"], rows)
    plot_single_mode(rows, DRAG_REGIMES, {"stokes-drag": "Stokes + drag 5000 kg/(m^3 s)",
                                          "inertia-drag": "inertia + drag 5000 kg/(m^3 s)",
                                          "darcy": "Darcy regime, drag 1e6 kg/(m^3 s)"},
                     "rayleigh-taylor-drag-study.png",
                     "Single-mode growth with interphase drag against the layered theory with drag: levels 2-4")


# ---------------------------------------------------------------------------
# Validation 3: the yield criterion. Both media Bingham with the calibrated
# viscosity as plastic viscosity; the yield stress tau_y sets
# Y = (rho_H - rho_L) phi g_eff lambda / tau_y for the seeded lambda = 66.7 mm.
# Bercovier-Engelman regularisation: where the material does not yield it
# creeps at the viscosity tau_y / eps, so an unyielded bed's growth rate is
# proportional to eps, a yielded one's is not. Each tau_y runs at two eps
# (1e-3 and 3e-3 1/s): the ratio of the two rates, 3 for a bed that does not
# yield and 1 for one that flows, says which side of Y_c a run is on.
YIELD_STRESSES = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0]
YIELD_EPSILONS = [1e-3, 3e-3]
# A flat interface is in equilibrium under any yield stress: what drives the
# deviatoric stress is the perturbation, Delta rho g a. So the threshold is
# checked at a second seed amplitude a (4x): if it is set by a, tau_y at the
# threshold moves 4x with it.
YIELD_AMPLITUDE_RUNS = [(0.002, 0.1), (0.002, 0.25)]  # (a [m], tau_y [Pa])


def yield_settings(tau, eps, amplitude=0.0005):
    s = {"Time stepping/End time": 1.5, "Time stepping/Maximum time step": 0.02}
    if amplitude != 0.0005:
        s["Initial interface/Function"] = f"0.1 + {amplitude}*cos(6*pi*x/0.2)"
    for medium in ("Heavy medium", "Light medium"):
        s.update({f"{medium}/Rheology/Law": "bingham", f"{medium}/Rheology/Regularization": "bercovier-engelman",
                  f"{medium}/Rheology/Regularization shear rate": eps,
                  f"{medium}/Rheology/Bingham/Yield stress": tau,
                  f"{medium}/Rheology/Bingham/Plastic viscosity": 0.2899186})
    return s


def yield_study():
    rows = []
    weight = (6000 - 2500) * 0.6 * 0.18478314  # (rho_H - rho_L) phi g_eff [Pa/m]
    lam = 0.2 / 3
    newtonian = run("yield", "newtonian", SINGLE, {"Time stepping/Maximum time step": 0.02})
    if newtonian is None:
        return
    n0 = newtonian["seeded_mode_n_per_s"]
    cases = [(0.0005, tau) for tau in YIELD_STRESSES] + YIELD_AMPLITUDE_RUNS
    for amplitude, tau in cases:
        n = []
        for eps in YIELD_EPSILONS:
            name = f"tau{tau:g}" + ("" if eps == 1e-3 else f"-eps{eps:g}") + \
                ("" if amplitude == 0.0005 else f"-a{1e3 * amplitude:g}mm")
            s = run("yield", name, SINGLE, yield_settings(tau, eps, amplitude))
            if s is None:
                break
            n.append(s["seeded_mode_n_per_s"])
            growth = s["interface_amplitude_final_m"] / s["interface_amplitude_initial_m"]
        if len(n) < len(YIELD_EPSILONS):
            continue
        ratio = n[1] / n[0] if n[0] != 0 else float("nan")
        rows.append([1e3 * amplitude, tau, weight * lam / tau, tau / (weight * amplitude), n[0], n[1], ratio,
                     n[0] / n0, growth, s["v_rms_max"], "flows" if abs(ratio - 1) < 0.5 else "creeps"])
    write_table("rayleigh-taylor-yield-sweep.csv",
                ["seed_amplitude_mm", "yield_stress_Pa", "Y", "tau_over_drho_g_a", "n_eps_1e-3_per_s",
                 "n_eps_3e-3_per_s", "n_ratio", "n_over_newtonian", "amplitude_growth_eps_3e-3",
                 "v_rms_max_m_per_s_eps_3e-3", "bed"], rows)
    for a in sorted({r[0] for r in rows}):
        flows = [r[2] for r in rows if r[0] == a and r[10] == "flows"]
        creeps = [r[2] for r in rows if r[0] == a and r[10] == "creeps"]
        if flows and creeps:
            print(f"a = {a:g} mm: flows for Y >= {min(flows):.4g}, creeps for Y <= {max(creeps):.4g}")
    base = [r for r in rows if r[0] == 0.5]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    axes[0].loglog([r[2] for r in base], [max(r[7], 1e-6) for r in base], "o-", label="eps = 1e-3 1/s")
    axes[0].loglog([r[2] for r in base], [max(r[5] / n0, 1e-6) for r in base], "s--", label="eps = 3e-3 1/s")
    axes[0].set_ylabel("n / n_Newtonian (seeded 66.7 mm mode, a = 0.5 mm)")
    for a, style in ((0.5, "o-"), (2.0, "s")):
        sel = [r for r in rows if r[0] == a]
        axes[1].semilogx([r[2] for r in sel], [r[6] for r in sel], style, label=f"seed amplitude {a:g} mm")
    axes[1].axhline(1, color="grey", ls=":")
    axes[1].axhline(3, color="grey", ls=":")
    axes[1].set_ylabel("n(eps 3e-3) / n(eps 1e-3): 1 flows, 3 creeps")
    for ax in axes:
        ax.axvspan(15.7 - 1.98, 15.7 + 1.98, color="orange", alpha=0.3, label="thesis Y_c = 15.7 +- 1.98 (DEM)")
        ax.set_xlabel("Y = (rho_H - rho_L) phi g lambda / tau_y")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Bingham two-phase RT (Bercovier-Engelman): where the bed starts to flow")
    save(fig, "rayleigh-taylor-yield-sweep.png")


# ---------------------------------------------------------------------------
# Validation 4: the width study, the multimode Newtonian run at l_x = 200,
# 400 and 600 mm with the same noise band (modes down to 16.7 mm), against
# the box theory and the thesis, with two calibrations of the stability
# module (dispersion scene, Viscosity/Source = calibrate, finite box): the
# 200 mm bed's (lambda_c, n) = (66.7 mm, 1.67 1/s) and the wide beds'
# (100 mm, 1.45 1/s). Each run uses one of them for every width.
CALIBRATIONS = {
    "narrow": ("(66.7 mm, 1.67 1/s)", 0.2899186, 0.18478314),
    "wide": ("(100 mm, 1.45 1/s)", 0.566382336449653, 0.2089567718843122),
}


def width_settings(width, calibration):
    _, eta, g = CALIBRATIONS[calibration]
    cells, modes = 25 * width // 200, 24 * width // 200
    return {"Rayleigh-Taylor/Width": width / 1000, "Rayleigh-Taylor/Coarse cells": f"{cells}, 25",
            "Rayleigh-Taylor/Theory modes": modes, "Initial interface/Random modes": modes,
            "Heavy medium/Rheology/Newtonian/Viscosity": eta, "Light medium/Rheology/Newtonian/Viscosity": eta,
            "Fluidization/Effective gravity": g}


def width_study():
    rows = []
    for calibration in CALIBRATIONS:
        for width in (200, 400, 600):
            name = f"width{width}" + ("" if calibration == "narrow" else f"-{calibration}")
            s = run("width", name, MULTI, width_settings(width, calibration))
            if s is None:
                continue
            rows.append([calibration, width, s.get("lambda_c_mm", 0.0), s.get("lambda_c_interpolated_mm", 0.0),
                         s.get("theory_lambda_c_mm", 0.0), s.get("n_c_per_s", 0.0), s.get("n_c_error_per_s", 0.0),
                         s.get("theory_n_c_per_s", 0.0), s.get("n_c_relative_error_to_theory", 0.0),
                         s["dofs_max"], s["steps"], s["wall_time_s"]])
    write_table("rayleigh-taylor-width-study.csv",
                ["calibration", "width_mm", "lambda_c_mm", "lambda_c_interpolated_mm", "theory_lambda_c_mm",
                 "n_c_per_s", "n_c_fit_error_per_s", "theory_n_c_per_s", "n_c_relative_error", "dofs_max", "steps",
                 "wall_time_s"], rows)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for calibration, (label, _, _) in CALIBRATIONS.items():
        sel = [r for r in rows if r[0] == calibration]
        w = [r[1] for r in sel]
        axes[0].plot(w, [r[2] for r in sel], "o-", label=f"simulation, calibration {label}")
        axes[0].plot(w, [r[4] for r in sel], "s--", label=f"box theory, calibration {label}")
        axes[1].plot(w, [r[5] for r in sel], "o-", label=f"simulation, calibration {label}")
        axes[1].plot(w, [r[7] for r in sel], "s--", label=f"box theory, calibration {label}")
    axes[0].plot([200, 400, 600], [66.7, 100, 100], "k^:", label="thesis (DEM)")
    axes[1].plot([200, 400, 600], [1.67, 1.45, 1.45], "k^:", label="thesis (DEM)")
    axes[0].set_ylabel("lambda_c [mm] (fastest box mode)")
    axes[1].set_ylabel("n(k_c) [1/s]")
    for ax in axes:
        ax.set_xlabel("box width l_x [mm]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    save(fig, "rayleigh-taylor-width-study.png")


STUDIES = {"growth": growth_study, "drag": drag_study, "yield": yield_study, "width": width_study}

if __name__ == "__main__":
    names = [a for a in sys.argv[1:] if a != "--report"] or ["all"]
    if names == ["all"]:
        names = list(STUDIES)
    for n in names:
        if n not in STUDIES:
            sys.exit(f"unknown study '{n}': growth, drag, yield, width or all")
        STUDIES[n]()
