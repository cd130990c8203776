#!/usr/bin/env python3
"""The continuum-versus-DEM onset comparison (thesis ch. 6): for every
configuration of a study file, the DEM fingering runs (several seeds), the
DEM calibration of both media, the continuum rayleigh_taylor run with those
calibrated constants, the continuum run with the stability module's
(eta, g_eff) calibration (with the gas' drag and the vibration; optionally
also the drag-free one beside it), the linear theory for the same box, and
the thesis' figures where the configuration matches; one table and its
plots.

  /usr/bin/python3 scripts/onset-comparison.py params/onset-comparison.prm
  /usr/bin/python3 scripts/onset-comparison.py params/onset-comparison.prm --report
      (table and plots from the runs that exist; none started)

What each source is and why it differs from the others:
docs/validation/onset-comparison.md. Every run is one call of the granular
binary with --set overrides of the parameter files the study file names, so
each of them can be rerun or inspected alone (its folder holds the usual
summary.json, CSV, PNG and ParaView output). Needs numpy and matplotlib.
"""
import csv
import math
import os
import statistics
import sys

from study_runs import ROOT, fail, plt, read_prm, run_scene, save_figure, write_table

REPORT_ONLY = "--report" in sys.argv

# The thesis' figures (ch. 6), as reference rows where a configuration
# matches: CFD-DEM of the 200 mm bed (lambda_c = 66.7 mm, n = 1.67 +- 0.05
# 1/s), the wide beds (l_x >= 400 mm: ~100 mm, 1.45 1/s), frictionless
# particles (n ~ 5.3 1/s, 400 mm bed) and the critical yield parameter
# Y_c = 15.7 +- 1.98 (fig. 6.12). Each entry: (applies, label, figures).
def thesis_gas(c):
    """The thesis' U = 1.13 m/s is 0.95 U_mf of its heavy (frictional)
    medium, and it kept that U when it changed mu_p: a configuration at the
    U of another one is at the thesis' gas if that one is."""
    if c["u_from"] is not None:
        return thesis_gas(c["u_from"])
    return abs(c["u_over_umf"] - 0.95) < 0.01


THESIS_ROWS = [
    (lambda c: thesis_gas(c) and abs(c["width"] - 0.2) < 1e-9 and c["friction"] > 0,
     "thesis CFD-DEM, l_x = 200 mm", {"lambda": (66.7, None), "n": (1.67, 0.05), "Y": (15.7, 1.98)}),
    (lambda c: thesis_gas(c) and c["width"] >= 0.4 - 1e-9 and c["friction"] > 0,
     "thesis CFD-DEM, l_x >= 400 mm", {"lambda": (100.0, None), "n": (1.45, None), "Y": (15.7, 1.98)}),
    (lambda c: thesis_gas(c) and c["friction"] == 0,
     "thesis CFD-DEM, mu_p = 0 (400 mm bed)", {"n": (5.3, None)}),
]


def number(entries, key, study, low, high):
    if key not in entries:
        fail(f"{study}: entry '{key}' is missing")
    try:
        v = float(entries[key])
    except ValueError:
        fail(f"{study}: entry '{key}' = '{entries[key]}' is not a number")
    if not low <= v <= high:
        fail(f"{study}: entry '{key}' = {v:g} is outside [{low:g}, {high:g}]")
    return v


def read_study(path):
    """The study file: shared settings and the list of configurations."""
    if not os.path.isfile(path):
        fail(f"cannot read the study file '{path}'")
    e, here = read_prm(path), os.path.dirname(os.path.abspath(path))

    def file_entry(key):
        if key not in e:
            fail(f"{path}: entry '{key}' is missing")
        f = os.path.join(here, e[key])
        if not os.path.isfile(f):
            fail(f"{path}: entry '{key}': no file '{f}'")
        return f

    def seed_list(text, where):
        seeds = [s.strip() for s in text.split(",") if s.strip()]
        if not seeds or not all(s.isdigit() for s in seeds):
            fail(f"{path}: entry '{where}' = '{text}' must list non-negative integers")
        return [int(s) for s in seeds]

    study = {
        "name": e.get("Study/Name", "onset-comparison"),
        "out": os.path.join(ROOT, e.get("Study/Output directory", "output/onset-comparison")),
        "report": os.path.join(ROOT, e.get("Study/Report directory", "docs/validation")),
        "seeds": seed_list(e.get("Study/Seeds", "1"), "Study/Seeds"),
        "dem_prm": file_entry("DEM fingering/Parameter file"),
        "dem_set": {k.split("/", 2)[2]: v for k, v in e.items() if k.startswith("DEM fingering/Set/")},
        "heavy_calibration_prm": file_entry("DEM calibration/Heavy parameter file"),
        "light_calibration_prm": file_entry("DEM calibration/Light parameter file"),
        "calibration_set": {k.split("/", 2)[2]: v for k, v in e.items() if k.startswith("DEM calibration/Set/")},
        "continuum_prm": file_entry("Continuum/Parameter file"),
        "theory_prm": file_entry("Continuum/Theory-calibrated parameter file"),
        # Optional: the drag-free (eta, g_eff) calibration, reported beside it.
        "theory_drag_free_prm": (file_entry("Continuum/Drag-free theory-calibrated parameter file")
                                 if "Continuum/Drag-free theory-calibrated parameter file" in e else None),
        "continuum_set": {k.split("/", 2)[2]: v for k, v in e.items() if k.startswith("Continuum/Set/")},
        "cell": number(e, "Continuum/Coarse cell size", path, 1e-5, 1),
        "yield_mu_s": number(e, "Study/Yield criterion static friction", path, 1e-6, 10),
        "configurations": [],
    }
    names = sorted({k.split("/")[0] for k in e if k.startswith("Configuration ")},
                   key=lambda s: int(s.split()[1]) if s.split()[1].isdigit() else 0)
    if not names:
        fail(f"{path}: no 'subsection Configuration N'")
    for n in names:
        c = {k[len(n) + 1:]: v for k, v in e.items() if k.startswith(n + "/")}
        # The gas: a multiple of the bed's own U_mf,H, or the U that an
        # earlier configuration's DEM runs had (the thesis' way of varying
        # mu_p: one U for every friction).
        u_from = None
        if "Superficial velocity from" in c:
            earlier = {d["name"]: d for d in study["configurations"]}
            u_from = earlier.get(c["Superficial velocity from"])
            if u_from is None:
                fail(f"{path}, {n}/Superficial velocity from: '{c['Superficial velocity from']}' is not the Name "
                     f"of an earlier configuration ({', '.join(earlier) or 'none'})")
            if "Superficial velocity over U_mf" in c:
                fail(f"{path}, {n}: set either 'Superficial velocity over U_mf' or 'Superficial velocity from'")
        study["configurations"].append({
            "name": c.get("Name", n.lower().replace(" ", "")),
            "width": number(c, "Width", f"{path}, {n}", 1e-3, 10),
            "friction": number(c, "Friction", f"{path}, {n}", 0, 10),
            "u_over_umf": None if u_from else number(c, "Superficial velocity over U_mf", f"{path}, {n}", 0, 10),
            "u_from": u_from,
            "seeds": seed_list(c["Seeds"], f"{n}/Seeds") if "Seeds" in c else None,
            "gas_flow": c.get("Gas flow", "columns"),
            # Optional: the bed's layers and the simulated time of this
            # configuration (DEM and continuum alike), e.g. the thesis' size.
            "heavy_height": number(c, "Heavy layer height", f"{path}, {n}", 1e-3, 10) if "Heavy layer height" in c
            else None,
            "light_height": number(c, "Light layer height", f"{path}, {n}", 1e-3, 10) if "Light layer height" in c
            else None,
            "end_time": number(c, "End time", f"{path}, {n}", 1e-3, 1e4) if "End time" in c else None,
        })
        if study["configurations"][-1]["gas_flow"] not in ("columns", "darcy"):
            fail(f"{path}, {n}/Gas flow: columns or darcy, got '{c['Gas flow']}'")
    return study


# ---------------------------------------------------------------------------
# The runs


def calibration(study, friction, medium):
    """dem_shear_cell of one medium at particle friction mu_p: the path of its
    calibration.prm and its key figures."""
    prm = study[f"{medium}_calibration_prm"]
    out = os.path.join(study["out"], "calibration", f"{medium}-mu{friction:g}")
    settings = dict(study["calibration_set"])
    settings["DEM/Species 1/Friction"] = friction
    s = run_scene(out, prm, settings, REPORT_ONLY, f"calibration {medium}, mu_p {friction:g}")
    return (os.path.join(out, "calibration.prm") if s is not None else None), s


def dem_run(study, c, seed, velocity=None):
    """One seed of a configuration; velocity [m/s] where its U is that of
    another configuration."""
    out = os.path.join(study["out"], "dem", f"{c['name']}-seed{seed}")
    settings = dict(study["dem_set"])
    settings.update({"DEM fingering/Width": c["width"], "DEM fingering/Seed": seed,
                     "DEM/Species 1/Friction": c["friction"], "DEM/Species 2/Friction": c["friction"],
                     "Yield criterion/Static friction": study["yield_mu_s"]})
    if velocity is None:
        settings["Fluidization/Superficial velocity over U_mf"] = c["u_over_umf"]
    else:
        settings.update({"Fluidization/Superficial velocity over U_mf": 0,
                         "Fluidization/Superficial velocity": f"{velocity:.6g}"})
    if c["gas_flow"] != "columns":  # only then: the column runs already made stay reusable
        settings["Fluidization/Gas flow"] = c["gas_flow"]
    if c["heavy_height"] is not None:
        settings["DEM fingering/Heavy layer height"] = c["heavy_height"]
    if c["light_height"] is not None:
        settings["DEM fingering/Light layer height"] = c["light_height"]
    if c["end_time"] is not None:
        settings["DEM fingering/End time"] = c["end_time"]
    return run_scene(out, study["dem_prm"], settings, REPORT_ONLY, f"DEM {c['name']}, seed {seed}"), out


def layer_heights(study, c):
    """The heavy and light layers of a configuration's bed [m]."""
    dem = read_prm(study["dem_prm"])
    dem.update(study["dem_set"])
    heavy, light = float(dem["DEM fingering/Heavy layer height"]), float(dem["DEM fingering/Light layer height"])
    return (c["heavy_height"] if c["heavy_height"] is not None else heavy,
            c["light_height"] if c["light_height"] is not None else light)


def dem_vibration(study):
    """The DEM bed's container vibration: amplitude [m] (0: none) and frequency [Hz]."""
    dem = read_prm(study["dem_prm"])
    dem.update(study["dem_set"])
    return float(dem.get("Fluidization/Vibration amplitude", 0)), float(dem.get("Fluidization/Vibration frequency", 10))


def box_settings(study, c):
    """The continuum box of a configuration: the DEM bed's width and layers."""
    h_heavy, h_light = layer_heights(study, c)
    cells_x = max(1, round(c["width"] / study["cell"]))
    cells_z = max(1, round((h_heavy + h_light) / study["cell"]))
    modes = max(4, round(24 * c["width"] / 0.2))  # the main job's noise band, modes down to ~17 mm
    return {"Rayleigh-Taylor/Width": c["width"], "Rayleigh-Taylor/Heavy layer height": h_heavy,
            "Rayleigh-Taylor/Light layer height": h_light, "Rayleigh-Taylor/Coarse cells": f"{cells_x}, {cells_z}",
            "Rayleigh-Taylor/Theory modes": modes, "Initial interface/Random modes": modes,
            "Yield criterion/Static friction": study["yield_mu_s"]}


def continuum_dem_calibrated(study, c, dem_figures, calibrations):
    """rayleigh_taylor with both media's mu(I) constants from the DEM shear
    cell, the DEM bed's solid fraction, and Koch-Hill drag at the DEM run's
    superficial velocity: the gas carries the share of each weight it
    carries in the DEM (the same correlation, docs/theory/two_phase.md §2),
    and the gas flows as in the DEM run (columns, or the Darcy gas that
    channels: docs/theory/two_phase.md §2c), in the DEM bed's vibrated
    container (its amplitude and frequency; the laws' pressure floored at
    the agitation pressure in the unloaded half-period,
    docs/theory/two_phase.md §2b)."""
    settings = box_settings(study, c)
    for medium, path in calibrations.items():
        section = "Heavy medium" if medium == "heavy" else "Light medium"
        for key, value in read_prm(path).items():
            if key.startswith("Rheology/mu(I)/"):
                settings[f"{section}/{key}"] = value
        settings[f"{section}/Solid fraction"] = dem_figures["gas_solid_fraction"]
    settings.update({"Fluidization/Model": "drag", "Fluidization/Gas pressure gradient": 0,
                     "Fluidization/Superficial velocity": dem_figures["superficial_velocity_m_per_s"]})
    if c["gas_flow"] != "columns":  # only then: the column runs already made stay reusable
        settings["Fluidization/Gas flow"] = c["gas_flow"]
    amplitude, frequency = dem_vibration(study)
    if amplitude > 0:
        settings.update({"Fluidization/Vibration amplitude": amplitude, "Fluidization/Vibration frequency": frequency})
    settings.update(study["continuum_set"])
    settings.update(configuration_time(c))
    out = os.path.join(study["out"], "continuum", f"{c['name']}-dem-calibrated")
    return run_scene(out, study["continuum_prm"], settings, REPORT_ONLY, f"continuum {c['name']}, DEM-calibrated"), out


def configuration_time(c):
    """A configuration's own End time for the continuum runs (else the study's)."""
    return {} if c["end_time"] is None else {"Time stepping/End time": c["end_time"]}


# The theory-calibrated runs: (parameter-file key, run-folder suffix, source
# label, note of its row, note of its linear-theory row). The drag-free runs
# keep the folder they always had, so finished ones are reused.
THEORY_RUNS = [
    ("theory_prm", "theory-calibrated-gas", "continuum (theory-calibrated)",
     "(eta, g_eff) of the stability module with the gas' drag and the vibration",
     "fastest box mode (Floquet), the same calibration, drag and vibration"),
    ("theory_drag_free_prm", "theory-calibrated", "continuum (theory-calibrated, drag-free)",
     "drag-free (eta, g_eff) of the stability module", "fastest box mode, the drag-free calibration"),
]


def column_gas_twin(study, c):
    """The configuration of the study that differs from c only by its gas
    flow (the column gas), or None."""
    same = ("width", "friction", "u_over_umf", "heavy_height", "light_height", "end_time")
    for d in study["configurations"]:
        if d is not c and d["gas_flow"] == "columns" and all(d[k] == c[k] for k in same) and \
                (d["u_from"] or {}).get("name") == (c["u_from"] or {}).get("name"):
            return d
    return None


def continuum_theory_calibrated(study, c, prm, suffix, label):
    """rayleigh_taylor with one of the stability module's (eta, g_eff)
    calibrations in the same box; its summary also carries the linear theory
    of that box."""
    out = os.path.join(study["out"], "continuum", f"{c['name']}-{suffix}")
    return run_scene(out, prm, {**box_settings(study, c), **configuration_time(c)}, REPORT_ONLY,
                     f"{label}, {c['name']}"), out


# ---------------------------------------------------------------------------
# The table

FIGURES = [("onset", "onset_time_s"), ("lambda", "lambda_c_mm"), ("n", "n_c_per_s"), ("Y", "Y_at_onset")]
# Columns of the table: the fitted figures, then Y over the linear regime.
COLUMNS = [k for k, _ in FIGURES] + ["Ylin"]


def yield_figure(s, key):
    """Y of a run with the whole density contrast phi (rho_H - rho_L) g (the
    thesis' definition): both scenes write it as <key>_full_contrast. The
    DEM's own Y is that one, so a DEM summary written before the key existed
    (it has particle counts) gives it under the plain key."""
    if key + "_full_contrast" in s:
        return s[key + "_full_contrast"]
    return s.get(key) if "particles_light" in s else None


def fitted(s):
    """The figures of one run's summary, or None where the analysis found no
    fingering mode it could fit."""
    if s is None or not s.get("fingering") or not s.get("n_c_per_s"):
        return None
    out = {k: (yield_figure(s, key) if k == "Y" else s.get(key)) for k, key in FIGURES}
    out["lambda"] = s.get("lambda_c_interpolated_mm", s.get("lambda_c_mm"))
    return out


def over_seeds(runs):
    """Mean and standard deviation over the seeds that fitted (sample std;
    one seed: its fit error for n, none for the rest)."""
    ok = [f for f in (fitted(s) for s in runs) if f is not None]
    row = {}
    for k, _ in FIGURES:
        values = [f[k] for f in ok if f.get(k) is not None]
        if not values:
            row[k] = (None, None)
        elif len(values) == 1:
            row[k] = (values[0], None)
        else:
            row[k] = (statistics.mean(values), statistics.stdev(values))
    if len(ok) == 1 and row["n"][0] is not None:
        s = [s for s in runs if fitted(s) is not None][0]
        row["n"] = (row["n"][0], s.get("n_c_error_per_s"))
    # Y over the linear regime: from every run, fingering or not.
    values = [v for v in (yield_figure(s, "Y_linear_regime_median") for s in runs if s is not None) if v is not None]
    row["Ylin"] = ((statistics.mean(values), statistics.stdev(values)) if len(values) > 1 else
                   (values[0], None) if values else (None, None))
    return row, len(ok)


def single(s):
    return over_seeds([s])[0]


def cell(value):
    v, e = value
    if v is None:
        return ""
    return f"{v:.4g}" if e is None else f"{v:.4g} +- {e:.2g}"


def compare(study):
    rows, curves = [], []
    frictions = sorted({c["friction"] for c in study["configurations"]})
    calibrations = {}
    for f in frictions:
        calibrations[f] = {m: calibration(study, f, m) for m in ("heavy", "light")}
    velocities = {}  # configuration name -> mean U of its DEM runs [m/s]
    for c in study["configurations"]:
        velocity = None
        if c["u_from"] is not None:
            velocity = velocities.get(c["u_from"]["name"])
            gas = f"U {velocity:.3f} m/s of {c['u_from']['name']}" if velocity else f"U of {c['u_from']['name']}"
        else:
            gas = f"U/U_mf,H {c['u_over_umf']:g}"
        label = f"{c['name']}: l_x {1e3 * c['width']:g} mm, mu_p {c['friction']:g}, {gas}"
        if c["gas_flow"] != "columns":
            label += f", {c['gas_flow']} gas"
        if c["heavy_height"] is not None or c["light_height"] is not None:
            h_heavy, h_light = layer_heights(study, c)
            label += f", layers {1e3 * h_heavy:g}/{1e3 * h_light:g} mm"
        if c["end_time"] is not None:
            label += f", {c['end_time']:g} s"
        seeds = c["seeds"] or study["seeds"]
        if c["u_from"] is not None and velocity is None:
            dem = [(None, None)] * len(seeds)  # --report before that configuration ran
        else:
            dem = [dem_run(study, c, seed, velocity) for seed in seeds]
        dem_figures = [s for s, _ in dem if s is not None]
        if dem_figures:
            velocities[c["name"]] = statistics.mean(s["superficial_velocity_m_per_s"] for s in dem_figures)
        row, n_ok = over_seeds(dem_figures)
        rows.append([label, "DEM", n_ok, len(dem_figures)] + [cell(row[k]) for k in COLUMNS] + [
            f"U = {dem_figures[0]['superficial_velocity_m_per_s']:.3f} m/s, U/U_mf,L "
            f"{dem_figures[0]['U_over_U_mf_light']:.3f}" +
            (f", U/U_mf,H {dem_figures[0]['U_over_U_mf_heavy']:.3f}" if c["u_from"] is not None else "")
            if dem_figures else "not run"])
        curves += [(c["name"], "DEM", out, s) for s, out in dem if s is not None]

        # The DEM-calibrated continuum runs the DEM row's gas flow; the
        # theory-calibrated ones have their own gas (the column gas, fitted
        # g_eff), so a configuration that differs from another only by the
        # gas flow (darcy) shares that one's theory rows, and one without
        # such a twin (the thesis-size bed) gets its own.
        cal = calibrations[c["friction"]]
        if dem_figures and all(p for p, _ in cal.values()):
            s, out = continuum_dem_calibrated(study, c, dem_figures[0], {m: p for m, (p, _) in cal.items()})
            if s is not None:
                mu = {m: read_prm(p)["Rheology/mu(I)/Static friction coefficient"] for m, (p, _) in cal.items()}
                rows.append([label, "continuum (DEM-calibrated)", int(fitted(s) is not None), 1] +
                            [cell(single(s)[k]) for k in COLUMNS] +
                            [f"mu_s H {float(mu['heavy']):.3f}, L {float(mu['light']):.3f}; support H "
                             f"{s['support_fraction_heavy']:.3f}, L {s['support_fraction_light']:.3f}; gas "
                             f"{s.get('gas_flow', 'columns')}"])
                curves.append((c["name"], "continuum (DEM-calibrated)", out, s))

        for key, suffix, source, note, theory_note in THEORY_RUNS:
            if study[key] is None or (c["gas_flow"] != "columns" and column_gas_twin(study, c)):
                continue
            s, out = continuum_theory_calibrated(study, c, study[key], suffix, source)
            if s is not None:
                rows.append([label, source, int(fitted(s) is not None), 1] +
                            [cell(single(s)[k]) for k in COLUMNS] + [note])
                curves.append((c["name"], source, out, s))
                if "theory_n_c_per_s" in s:
                    rows.append([label, source.replace("continuum (theory-calibrated", "linear theory (box"), 1, 1,
                                 "", f"{s['theory_lambda_c_mm']:.4g}", f"{s['theory_n_c_per_s']:.4g}", "", "",
                                 theory_note])

        for applies, source, figures in THESIS_ROWS:
            if applies(c):
                rows.append([label, source, "", ""] + [cell(figures.get(k, (None, None))) for k in COLUMNS] +
                            ["reference"])
    header = ["configuration", "source", "runs_fitted", "runs", "onset_time_s", "lambda_c_mm", "n_c_per_s",
              "Y_at_onset", "Y_linear_regime", "note"]
    write_table(study["report"], study["name"] + ".csv", header, rows, quiet=True)
    write_markdown(study, header, rows)
    plot_figures(study, rows)
    plot_amplitudes(study, curves)


def write_markdown(study, header, rows):
    path = os.path.join(study["report"], study["name"] + "-table.md")
    with open(path, "w") as f:
        f.write("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n")
        for r in rows:
            f.write("| " + " | ".join(str(v) for v in r) + " |\n")
    print(f"table: {path}")
    with open(path) as f:
        print(f.read())


def parse_cell(text):
    if not text:
        return None, None
    v, _, e = text.partition(" +- ")
    return float(v), (float(e) if e else None)


def plot_figures(study, rows):
    """n(k_c) and lambda_c per configuration and source, with error bars; a
    source that ran but found no growing mode is marked with an x."""
    group = lambda src: "thesis CFD-DEM" if src.startswith("thesis") else src  # noqa: E731
    configs = list(dict.fromkeys(r[0] for r in rows))
    sources = list(dict.fromkeys(group(r[1]) for r in rows))
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.8))
    width = 0.8 / max(1, len(sources))
    for j, src in enumerate(sources):
        color = f"C{j}"
        for ax, col in ((axes[0], 6), (axes[1], 5)):
            xs, ys, es, locked = [], [], [], []
            for i, conf in enumerate(configs):
                x = i + (j - (len(sources) - 1) / 2) * width
                for r in rows:
                    if r[0] == conf and group(r[1]) == src:
                        if r[col]:
                            v, e = parse_cell(r[col])
                            xs.append(x), ys.append(v), es.append(e or 0)
                        elif r[3] and not r[2]:
                            locked.append(x)
            if xs:
                ax.bar(xs, ys, width, yerr=es, capsize=3, color=color, label=src)
            if locked:
                ax.plot(locked, [ax.get_ylim()[0] if ax is axes[1] else 0.5] * len(locked), "x", color=color,
                        ms=10, mew=2, label=f"{src}: no growing mode")
    for ax, title in ((axes[0], "n(k_c) [1/s]"), (axes[1], "lambda_c [mm]")):
        ax.set_xticks(range(len(configs)))
        tilt = len(configs) > 4  # long names would overlap side by side
        ax.set_xticklabels([c.split(":")[0] for c in configs], rotation=30 if tilt else 0,
                           ha="right" if tilt else "center")
        ax.set_ylabel(title)
        ax.grid(True, axis="y", alpha=0.3)
    axes[0].set_yscale("log")
    axes[0].legend(fontsize=7)
    fig.suptitle("Onset of fingering: DEM, continuum and linear theory per configuration")
    save_figure(fig, study["report"], study["name"] + ".png")


def mode_amplitude(out, summary):
    """t and A(k, t) [mm] of a run's fitted k_c (or, where nothing was fitted,
    of the dominant mode at the end of the linear regime), from its
    spectrum.csv; and that wavelength [mm]."""
    lam = summary.get("lambda_c_mm") if summary.get("fingering") else summary.get("dominant_lambda_mm_at_linear_end")
    path = os.path.join(out, "spectrum.csv")
    if not lam or not os.path.exists(path):
        return [], [], None
    k = 1e3 / lam
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if abs(float(r["k_per_m"]) - k) < 1e-6 * k]
    return [float(r["time_s"]) for r in rows], [1e3 * float(r["amplitude_m"]) for r in rows], lam


def plot_amplitudes(study, curves):
    configs = list(dict.fromkeys(c[0] for c in curves))
    if not configs:
        return
    cols = min(2, len(configs))
    fig, axes = plt.subplots(math.ceil(len(configs) / cols), cols, figsize=(6 * cols, 4 * math.ceil(len(configs) / cols)),
                             squeeze=False)
    styles = {"DEM": "-", "continuum (DEM-calibrated)": "--", "continuum (theory-calibrated)": ":",
              "continuum (theory-calibrated, drag-free)": "-."}
    for ax, conf in zip(axes.flat, configs):
        for name, src, out, summary in curves:
            if name == conf:
                t, a, lam = mode_amplitude(out, summary)
                if t:
                    ax.semilogy(t, a, styles.get(src, "-"), label=f"{src}: {os.path.basename(out)}, {lam:.3g} mm")
        ax.set_title(conf)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("A(k_c, t) [mm]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(configs):]:
        ax.axis("off")
    fig.suptitle("Amplitude of the characteristic mode (fitted k_c; else the dominant mode at the linear end)")
    save_figure(fig, study["report"], study["name"] + "-amplitude.png")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--report"]
    if len(args) != 1:
        fail("usage: onset-comparison.py STUDY.prm [--report]")
    compare(read_study(args[0]))
