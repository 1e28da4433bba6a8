#!/usr/bin/env python3
# Copyright 2026 The OMU Authors
# SPDX-License-Identifier: Apache-2.0
"""Writes docs/performance.md and docs/perf/*.png from the results of scripts/bench.sh.

Python 3 standard library only; the plots are drawn by gnuplot (Debian package `gnuplot`).
The paper's figures are read from the paper's LaTeX source (Tables II-IV), not typed in.
"""
import argparse
import datetime
import json
import os
import platform
import re
import subprocess
import sys

WORKLOADS = [
    ("fr079", "FR-079 corridor"),
    ("campus", "Freiburg campus"),
    ("newcollege", "New College"),
]
FRAME = 320 * 240  # the paper's frame size for its frame rates


# --------------------------------------------------------------------------------------------
# The paper's tables
# --------------------------------------------------------------------------------------------
def latex_clean(s):
    s = s.replace("\\hline", "").replace("\\textbf", "").replace("\\NAME\\", "OMU").replace("\\NAME", "OMU")
    s = re.sub(r"\s*x\$10\^\{(\d+)\}\$", lambda m: " x 10^" + m.group(1), s)
    s = s.replace("( x 10^", "(x 10^")
    s = s.replace("$\\times$", "x").replace("$", "").replace("{", "").replace("}", "")
    return " ".join(s.split())


def paper_tables(path):
    """{label: (number, caption, {row name: [three cells]})} for every table of the paper."""
    tex = open(path, encoding="utf-8").read()
    out = {}
    for n, m in enumerate(re.finditer(r"\\begin\{table\}(.*?)\\end\{table\}", tex, re.S), start=1):
        body = m.group(1)
        lab = re.search(r"\\label\{([^}]*)\}", body)
        cap = re.search(r"\\caption\{(.*?)\}\n", body)
        tab = re.search(r"\\begin\{tabular\}\{[^}]*\}(.*?)\\end\{tabular\}", body, re.S)
        if not lab or not tab:
            continue
        rows = {}
        for line in tab.group(1).split("\\\\"):
            cells = [latex_clean(c) for c in line.split("&")]
            if len(cells) == 4 and cells[0]:
                rows[cells[0]] = cells[1:]
        out[lab.group(1)] = (n, latex_clean(cap.group(1)) if cap else "", rows)
    return out


def roman(n):
    return ["", "I", "II", "III", "IV", "V", "VI", "VII", "VIII"][n]


# --------------------------------------------------------------------------------------------
# Formatting
# --------------------------------------------------------------------------------------------
def fnum(x, digits=3):
    if x is None:
        return "n/a"
    if x == 0:
        return "0"
    a = abs(x)
    if a >= 100:
        return f"{x:,.0f}"
    if a >= 10:
        return f"{x:.1f}"
    if a >= 1:
        return f"{x:.2f}"
    return f"{x:.{digits}g}"


def mega(x):
    return "n/a" if x is None else f"{x / 1e6:,.2f}"


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def git_commit():
    """The commit the bench ran on (with -dirty for uncommitted changes), or n/a."""
    try:
        return subprocess.run(["git", "describe", "--always", "--dirty", "--abbrev=10"], capture_output=True, text=True,
                              check=True, cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "n/a"


def host_cpu():
    try:
        for line in open("/proc/cpuinfo", encoding="utf-8"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


# --------------------------------------------------------------------------------------------
# Plots (gnuplot)
# --------------------------------------------------------------------------------------------
def plots(res, bench, plot_dir):
    os.makedirs(plot_dir, exist_ok=True)
    # per-scan cycles per update
    for key, _ in WORKLOADS:
        omu = res[key]["omu"]
        with open(os.path.join(bench, f"{key}_per_scan.dat"), "w") as f:
            f.write("# scan cycles voxel_updates cycles_per_update\n")
            if omu:
                first = int(res[key]["subset"]["scans"].split(":")[0])
                for i, s in enumerate(omu.get("per_scan", [])):
                    if s["voxel_updates"]:
                        f.write(f"{first + i} {s['cycles']} {s['voxel_updates']} {s['cycles'] / s['voxel_updates']:.4f}\n")
    with open(os.path.join(bench, "pe_load.dat"), "w") as f:
        f.write("# pe " + " ".join(f"{k}_busy {k}_share" for k, _ in WORKLOADS) + "\n")
        for p in range(8):
            cols = []
            for key, _ in WORKLOADS:
                omu = res[key]["omu"]
                if omu:
                    tot = sum(omu["pe_updates"]) or 1
                    cols += [f"{omu['pe_busy'][p]:.3f}", f"{100.0 * omu['pe_updates'][p] / tot:.3f}"]
                else:
                    cols += ["0", "0"]
            f.write(f"{p} " + " ".join(cols) + "\n")
    titles = {k: t for k, t in WORKLOADS}
    gp = []
    gp.append("set terminal pngcairo size 1500,460 font 'DejaVu Sans,11'")
    gp.append(f"set output '{os.path.join(plot_dir, 'cycles_per_update.png')}'")
    gp.append("set multiplot layout 1,3 title 'Simulated cycles per voxel update, per scan (omu-sim, ray semantics, 0.2 m, 8 PEs)'")
    gp.append("set grid; set key off; set xlabel 'scan'; set ylabel 'cycles / voxel update'")
    for key, _ in WORKLOADS:
        sub = res[key]["subset"]
        every = sub["every"]
        pts = "all points" if every == 1 else f"1 point in {every}"
        gp.append(f"set title '{titles[key]}: scans {sub['scans']}, {pts}'")
        n = len(res[key]["omu"].get("per_scan", [])) if res[key]["omu"] else 0
        style = "linespoints pt 7 ps 1.2" if n <= 20 else "points pt 7 ps 0.3"
        gp.append("set yrange [0:*]")
        gp.append("set xtics 1" if n <= 12 else "set xtics autofreq")
        gp.append(f"set xrange [{int(sub['scans'].split(':')[0]) - 0.5}:{int(sub['scans'].split(':')[0]) + max(n, 1) - 0.5}]" if n <= 12 else "set xrange [*:*]")
        gp.append(f"plot '{os.path.join(bench, key + '_per_scan.dat')}' using 1:4 with {style} lc rgb '#1f77b4'")
    gp.append("unset multiplot")
    gp.append("set terminal pngcairo size 1300,460 font 'DejaVu Sans,11'")
    gp.append(f"set output '{os.path.join(plot_dir, 'pe_load.png')}'")
    gp.append("set multiplot layout 1,2 title 'Per-PE load (omu-sim on the simulated subsets; PE = first-level octant of the key)'")
    gp.append("set style data histogram; set style histogram cluster gap 1; set style fill solid 0.8 border -1")
    gp.append("set boxwidth 0.9; set grid ytics; set key top left; set xlabel 'PE'; set yrange [0:100]")
    dat = os.path.join(bench, "pe_load.dat")
    for title, off, ylab in (("PE busy (% of cycles)", 2, "busy %"), ("share of the voxel updates (%)", 3, "% of updates")):
        gp.append(f"set title '{title}'; set ylabel '{ylab}'")
        series = []
        for i, (key, name) in enumerate(WORKLOADS):
            col = off + 2 * i
            series.append(f"'{dat}' using {col}:xtic(1) title '{name}'")
        gp.append("plot " + ", ".join(series))
    gp.append("unset multiplot")
    gp.append("set terminal pngcairo size 1500,520 font 'DejaVu Sans,11'")
    gp.append(f"set output '{os.path.join(plot_dir, 'trajectories.png')}'")
    gp.append("set multiplot layout 1,3 title 'Trajectories of the virtual sensor (omu-scangen), map frame; colour = scan index'")
    gp.append("set style data points; set grid; set key off; set xrange [*:*]; set yrange [*:*]; set xtics autofreq")
    gp.append("set xlabel 'x (m)'; set ylabel 'y (m)'; set palette rgbformulae 33,13,10; unset colorbox")
    for key, name in WORKLOADS:
        gp.append(f"set title '{name}'" + ("; set size noratio; set yrange [-4:4]" if key == "fr079" else "; set size ratio -1; set yrange [*:*]"))
        gp.append(f"plot '{os.path.join(bench, key + '.poses.txt')}' using 2:3:1 with points pt 7 ps 0.4 palette")
    gp.append("unset multiplot")
    gp_path = os.path.join(bench, "plots.gp")
    with open(gp_path, "w") as f:
        f.write("\n".join(gp) + "\n")
    subprocess.run(["gnuplot", gp_path], check=True)


# --------------------------------------------------------------------------------------------
# The report
# --------------------------------------------------------------------------------------------
def load_results(bench):
    """The JSON results of every workload; exits if a required one is missing."""
    res = {}
    for key, _ in WORKLOADS:
        r = {
            "gen": load(os.path.join(bench, f"{key}.scangen.json")),
            "cpu": load(os.path.join(bench, f"{key}.octomap.json")),
            "cpu_sub": load(os.path.join(bench, f"{key}_sim.octomap.json")),
            "omu": load(os.path.join(bench, f"{key}_sim.omu.json")),
            "subset": load(os.path.join(bench, f"{key}_sim.subset.json")),
        }
        if not (r["gen"] and r["cpu"] and r["cpu_sub"] and r["subset"]):
            sys.exit(f"bench_report: results of {key} missing in {bench}")
        res[key] = r
    return res


def derived_figures(res):
    """Per workload: rates, times, speed-ups and estimates computed from the results."""
    d = {}
    for key, _ in WORKLOADS:
        r = res[key]
        cpu, sub, omu = r["cpu"], r["cpu_sub"], r["omu"]
        x = {}
        x["scans"] = cpu["scans"]
        x["points"] = cpu["points"]
        x["pps"] = cpu["points"] / cpu["scans"]
        x["upd_ray"] = cpu["ray"]["voxel_updates"]
        x["upd_cloud"] = cpu["cloud"]["voxel_updates"]
        x["cpu_ray_s"] = cpu["ray"]["median_s"]
        x["cpu_cloud_s"] = cpu["cloud"]["median_s"]
        x["cpu_ray_fps"] = cpu["points"] / FRAME / x["cpu_ray_s"]
        x["cpu_cloud_fps"] = cpu["points"] / FRAME / x["cpu_cloud_s"]
        x["sub_scans"] = sub["scans"]
        x["sub_points"] = sub["points"]
        x["sub_upd_cpu"] = sub["ray"]["voxel_updates"]
        x["sub_cpu_ray_s"] = sub["ray"]["median_s"]
        x["sub_cpu_cloud_s"] = sub["cloud"]["median_s"]
        if omu:
            x["ok"] = omu.get("exit_code", 1) == 0 and omu.get("mismatches", 1) == 0
            x["sub_upd"] = omu["voxel_updates"]
            x["cycles"] = omu["cycles"]
            x["cpu_upd"] = omu["cycles"] / omu["voxel_updates"] if omu["voxel_updates"] else None
            x["sub_t"] = omu["cycles"] / (omu["clock_ghz"] * 1e9)
            x["sub_fps"] = omu["points"] / FRAME / x["sub_t"]
            x["sub_speedup_ray"] = x["sub_cpu_ray_s"] / x["sub_t"]
            x["sub_speedup_cloud"] = x["sub_cpu_cloud_s"] / x["sub_t"]
            # The whole workload simulated: its figures are measured, not extrapolated.
            x["full"] = x["sub_scans"] == x["scans"] and x["sub_points"] == x["points"]
            x["est_cycles"] = omu["cycles"] if x["full"] else x["upd_ray"] * x["cpu_upd"]
            x["lab"] = "sim" if x["full"] else "est."
            x["est_t"] = x["est_cycles"] / (omu["clock_ghz"] * 1e9)
            x["est_fps"] = x["points"] / FRAME / x["est_t"]
            x["est_speedup_ray"] = x["cpu_ray_s"] / x["est_t"]
            x["est_speedup_cloud"] = x["cpu_cloud_s"] / x["est_t"]
            x["sim_rate"] = omu["cycles"] / omu["sim_wall_s"] if omu["sim_wall_s"] else None
            x["sim_build"] = omu.get("sim_build", "checked")
        d[key] = x
    return d


class Report:
    """What the sections of the report share: the arguments, the paper's tables, the results
    (res), the derived figures (d), the workload keys (K) and the accelerator's configuration."""

    def __init__(self, a, paper, res, d):
        self.a, self.paper, self.res, self.d = a, paper, res, d
        self.t2 = paper["tab:map_details"]
        self.t3 = paper["tab:latency_table"]
        self.t4 = paper["tab:throughput_table"]
        self.K = [k for k, _ in WORKLOADS]
        omu0 = next((res[k]["omu"] for k, _ in WORKLOADS if res[k]["omu"]), None)
        self.rows_per_bank = omu0["rows"] if omu0 else "n/a"
        self.clock = omu0["clock_ghz"] if omu0 else 1.0
        self.sim_exe = "omu-sim-fast" if omu0 and omu0.get("sim_build") == "fast" else "omu-sim"

    def P(self, lab, row, i):
        """Cell i of a row of one of the paper's tables ("n/a" if the row is missing)."""
        return self.paper[lab][2].get(row, ["n/a"] * 3)[i]


def row(name, vals):
    return "| " + name + " | " + " | ".join(vals) + " |"


def section_intro(c):
    """Title, provenance and the configuration of both sides."""
    a, res, K, clock, rows_per_bank = c.a, c.res, c.K, c.clock, c.rows_per_bank
    L = []
    L.append("<!--\nCopyright 2026 The OMU Authors\nSPDX-License-Identifier: Apache-2.0\n-->")
    L.append("# OMU performance: the paper's environments, simulated\n")
    L.append(
        f"Generated by `make bench` (`scripts/bench.sh build`) on {datetime.date.today().isoformat()} from commit "
        f"`{a.commit or git_commit()}`; "
        f"do not edit by hand. Bench wall time: **{a.wall / 60:.1f} min** on this host "
        f"({host_cpu()}, {os.cpu_count()} cores, shared with other jobs). "
        "Workloads: virtual scans of the published final maps of the paper's three environments "
        "(see [Workloads](#workloads): they are *not* the paper's scan graphs, which are not available).\n"
    )
    if a.note:
        L.append(a.note + "\n")
    L.append(
        f"Accelerator: `omu_top` RTL verilated (`{c.sim_exe}`, built with `-DOMU_SIM_ROWS` rows per bank), driven over AXI4-Lite, **ray semantics** "
        f"(OctoMap `insertRay` per point), resolution **0.2 m**, **8 PEs** (first-level octant partition), "
        f"**{rows_per_bank} rows per bank**, cycles from the `CYCLES` register, times at **{clock:g} GHz** "
        "(the paper's sign-off clock). Each simulated map was checked against OctoMap (`--check final`). "
        f"CPU baseline: OctoMap {res[K[0]]['cpu']['octomap_version']} (Debian, single-threaded) on this host, same "
        f".graph, same resolution and max range, **median of {a.runs} runs**. Frames/s are the paper's "
        "320x240-equivalent: points / 76,800 / time.\n"
    )
    return L


def section_summary(c):
    """The main table, shaped like the paper's Tables II-IV."""
    res, d, K, P, t2, t3, t4, clock = c.res, c.d, c.K, c.P, c.t2, c.t3, c.t4, c.clock
    L = []
    L.append("## Summary (shaped like the paper's Tables II-IV)\n")
    L.append(
        f"Paper figures are quoted from the paper's LaTeX source: Table {roman(t2[0])} (\"{t2[1]}\"), "
        f"Table {roman(t3[0])} (\"{t3[1]}\"), Table {roman(t4[0])} (\"{t4[1]}\"). "
        "**sim** = measured by cycle-accurate simulation on the subset named in the row; "
        "**est.** = an estimate: the full workload's voxel updates (OctoMap's own `computeRayKeys` count) x the "
        "simulated cycles per update of the subset; where the subset is the whole workload, the full-workload rows "
        "are the simulation's own figures and marked **sim**.\n"
    )
    L.append("| | " + " | ".join(n for _, n in WORKLOADS) + " |")
    L.append("|---|" + "---|" * len(WORKLOADS))
    L.append(row(f"Scans: paper (Table {roman(t2[0])}) / ours", [f"{P('tab:map_details', 'Scan Number', i)} / {d[k]['scans']:,}" for i, k in enumerate(K)]))
    L.append(row(f"Points per scan: paper / ours", [f"{P('tab:map_details', 'Average Points / Scan', i)} / {d[k]['pps']:,.0f}" for i, k in enumerate(K)]))
    L.append(row(f"Point cloud (x 10^6): paper / ours", [f"{P('tab:map_details', 'Point Cloud (x 10^6)', i)} / {d[k]['points'] / 1e6:.2f}" for i, k in enumerate(K)]))
    L.append(row(f"Voxel updates (x 10^6): paper / ours, ray semantics", [f"{P('tab:map_details', 'Voxel Update (x 10^6)', i)} / {mega(d[k]['upd_ray'])}" for i, k in enumerate(K)]))
    L.append(row("Voxel updates (x 10^6), ours, scan semantics (insertPointCloud, per-scan dedup)", [mega(d[k]["upd_cloud"]) for k in K]))
    L.append(row(f"CPU latency (s): paper i9-9940X (Table {roman(t3[0])})", [P("tab:latency_table", "Intel i9 CPU", i) for i in range(3)]))
    L.append(row(f"CPU latency (s): paper Arm A57 (Table {roman(t3[0])})", [P("tab:latency_table", "Arm A57 CPU", i) for i in range(3)]))
    L.append(row("CPU latency (s): OctoMap here, ray form (insertRay per point)", [fnum(d[k]["cpu_ray_s"]) for k in K]))
    L.append(row("CPU latency (s): OctoMap here, insertPointCloud", [fnum(d[k]["cpu_cloud_s"]) for k in K]))
    L.append(row(f"CPU frames/s: paper i9 (Table {roman(t4[0])})", [P("tab:throughput_table", "Intel i9 CPU", i) for i in range(3)]))
    L.append(row("CPU frames/s: OctoMap here, ray form / insertPointCloud", [f"{d[k]['cpu_ray_fps']:.2f} / {d[k]['cpu_cloud_fps']:.2f}" for k in K]))
    def subname(k):
        s = res[k]["subset"]
        pts = "all points" if s["every"] == 1 else f"1 point in {s['every']}"
        return f"scans {s['scans']} ({d[k]['sub_scans']} of {d[k]['scans']:,}), {pts}: {d[k]['sub_points']:,} points"
    L.append(row("**Simulated subset**", [subname(k) for k in K]))
    L.append(row("sim: voxel updates (VOXEL_UPDATES)", [f"{d[k].get('sub_upd', 0):,}" if 'sub_upd' in d[k] else "n/a" for k in K]))
    L.append(row("sim: cycles (CYCLES)", [f"{d[k]['cycles']:,}" if 'cycles' in d[k] else "n/a" for k in K]))
    L.append(row("sim: cycles per voxel update", [f"{d[k]['cpu_upd']:.2f}" if d[k].get('cpu_upd') else "n/a" for k in K]))
    L.append(row("sim: PE busy cycles per update the PEs executed (`pe_cycles_per_update`)", [f"{res[k]['omu']['pe_cycles_per_update']:.2f}" if res[k]["omu"] and res[k]["omu"].get("pe_cycles_per_update") is not None else "n/a" for k in K]))
    L.append(row("sim: bank words read / written per update", [f"{res[k]['omu']['bank_rd_words_per_update']:.2f} / {res[k]['omu']['bank_wr_words_per_update']:.2f}" if res[k]["omu"] and res[k]["omu"].get("bank_rd_words_per_update") is not None else "n/a" for k in K]))
    L.append(row(f"sim: latency at {clock:g} GHz (s) / frames/s", [f"{fnum(d[k]['sub_t'])} / {d[k]['sub_fps']:.1f}" if 'sub_t' in d[k] else "n/a" for k in K]))
    L.append(row("OctoMap here on the same subset, ray form / insertPointCloud (s)", [f"{fnum(d[k]['sub_cpu_ray_s'])} / {fnum(d[k]['sub_cpu_cloud_s'])}" for k in K]))
    L.append(row("sim: speed-up over OctoMap here, ray form / insertPointCloud", [f"{d[k]['sub_speedup_ray']:.1f}x / {d[k]['sub_speedup_cloud']:.1f}x" if 'sub_t' in d[k] else "n/a" for k in K]))
    L.append(row("sim: map check against OctoMap", [("0 mismatches" if d[k].get("ok") else "**FAILED**") if res[k]["omu"] else "not run" for k in K]))
    L.append(row("**Full workload**", ["" for _ in K]))
    L.append(row(f"OMU latency (s): paper (Table {roman(t3[0])}) / ours (sim or est.)", [f"{P('tab:latency_table', 'OMU accelerator', i)} / {fnum(d[k]['est_t'])} {d[k]['lab']}" if 'est_t' in d[k] else "n/a" for i, k in enumerate(K)]))
    L.append(row(f"OMU cycles at {clock:g} GHz: ours (sim or est.)", [f"{d[k]['est_cycles'] / 1e9:.3g} x 10^9 {d[k]['lab']}" if 'est_t' in d[k] else "n/a" for k in K]))
    L.append(row(f"OMU frames/s: paper from Table {roman(t2[0])} points / 76,800 / Table {roman(t3[0])} latency", [f"{float(P('tab:map_details', 'Point Cloud (x 10^6)', i)) * 1e6 / FRAME / float(P('tab:latency_table', 'OMU accelerator', i)):.1f}" for i in range(3)]))
    L.append(row(f"OMU frames/s: paper (Table {roman(t4[0])}) / ours (sim or est.)", [f"{P('tab:throughput_table', 'OMU accelerator', i)} / {d[k]['est_fps']:.1f} {d[k]['lab']}" if 'est_t' in d[k] else "n/a" for i, k in enumerate(K)]))
    L.append(row(f"Speed-up: paper over i9 (Table {roman(t3[0])}) / ours (sim or est.) over OctoMap here, ray form", [f"{P('tab:latency_table', 'Speedup over i9', i)} / {d[k]['est_speedup_ray']:.1f}x {d[k]['lab']}" if 'est_t' in d[k] else "n/a" for i, k in enumerate(K)]))
    L.append(row("Speed-up: ours (sim or est.) over OctoMap here, insertPointCloud", [f"{d[k]['est_speedup_cloud']:.1f}x {d[k]['lab']}" if 'est_t' in d[k] else "n/a" for k in K]))
    L.append("")
    L.append(
        "Paper cycles per voxel update, for comparison (Table III latency x 1 GHz / Table II voxel updates): "
        + ", ".join(
            f"{n} {float(P('tab:latency_table', 'OMU accelerator', i)) * 1e9 / (float(P('tab:map_details', 'Voxel Update (x 10^6)', i)) * 1e6):.1f}"
            for i, (_, n) in enumerate(WORKLOADS)
        )
        + ".\n"
    )
    return L


def section_observations(c):
    """Observations computed from the figures."""
    res, d, K, P, t4, rows_per_bank = c.res, c.d, c.K, c.P, c.t4, c.rows_per_bank
    L = []
    L.append("## Observations\n")
    ob = []
    upp = ", ".join(f"{n} {d[k]['upd_ray'] / d[k]['points']:.1f} (paper {float(P('tab:map_details', 'Voxel Update (x 10^6)', i)) / float(P('tab:map_details', 'Point Cloud (x 10^6)', i)):.1f})" for i, (k, n) in enumerate(WORKLOADS))
    ob.append(f"Voxel updates per point at 0.2 m, ours (paper): {upp}. The virtual workloads have about the paper's scans and points per scan; the updates per point follow from the ranges (mean range of the points: " + ", ".join(f"{n} {res[k]['gen']['mean_range']:.1f} m" for k, n in WORKLOADS) + ").")
    cu = ", ".join(f"{n} {d[k]['cpu_upd']:.1f}" for k, n in WORKLOADS if d[k].get("cpu_upd"))
    pcu = ", ".join(f"{n} {res[k]['omu']['pe_cycles_per_update']:.2f}" for k, n in WORKLOADS if res[k]["omu"] and res[k]["omu"].get("pe_cycles_per_update") is not None)
    ob.append(f"Simulated chip-cycles per voxel update: {cu}; the paper's Table III latency over its Table II voxel updates gives 13.0-14.5 at 1 GHz. "
              + (f"The PEs' own busy cycles per update they executed (`pe_cycles_per_update`; the path-cached PE, docs/pe.md): {pcu}. " if pcu else "")
              + "The chip rate is about the busiest PE's: the voxel stream is processed in order and consecutive voxels of a ray mostly fall into the same first-level octant, so the eight PEs rarely work in parallel (next point); a faster PE shows in the chip's cycles only through the one or two PEs that carry the stream, and the ray caster yields at most one voxel per cycle.")
    par = ", ".join(f"{n} {sum(res[k]['omu']['pe_busy']) / 100:.2f} (busiest PE {max(res[k]['omu']['pe_updates']) * 100.0 / (sum(res[k]['omu']['pe_updates']) or 1):.0f} % of the updates)" for k, n in WORKLOADS if res[k]["omu"])
    ob.append(f"Average number of busy PEs (sum of PE busy %): {par}. The octant partition splits the map at the map origin: a map that lies almost entirely in one octant (New College: x, y, z > 0) uses one PE.")
    pf = []
    for i, (k, n) in enumerate(WORKLOADS):
        pts = float(P('tab:map_details', 'Point Cloud (x 10^6)', i)) * 1e6
        pf.append(f"{n} {pts / FRAME / float(P('tab:latency_table', 'OMU accelerator', i)):.1f} (Table {roman(t4[0])}: {P('tab:throughput_table', 'OMU accelerator', i)})")
    ob.append("The paper's frame rates are not points / 76,800 / latency of its own tables: from Table II points and Table III OMU latency, that formula gives " + "; ".join(pf) + ". Our estimated frame rates use the formula, and are close to those derived values.")
    over = [n for k, n in WORKLOADS if res[k]["omu"] and max(res[k]["omu"]["rows_used"]) > 16384]
    mem = ", ".join(f"{n} {res[k]['cpu']['ray']['nodes'] - res[k]['cpu']['ray']['leaves']:,}" for k, n in WORKLOADS)
    ob.append(f"Memory: a PE row holds the 8 children of one inner node, so a map needs about one row per inner node. OctoMap's full-workload trees (ray form) have {mem} inner nodes; the paper's PE (256 kB = 4,096 rows x 8 banks x 64 bit) gives 8 x 4,096 = 32,768 rows in all, so only the FR-079 map would fit. The simulated subsets needed up to {max(max(res[k]['omu']['rows_used']) for k in K if res[k]['omu']):,} rows in one PE, hence the bench's omu-sim with {rows_per_bank:,} rows per bank (rows do not change the cycle count" + ("; the default omu-sim's 16,384 rows would overflow on " + ", ".join(over) if over else "") + ").")
    cpu = ", ".join(f"{n} {res[k]['cpu']['ray']['updates_per_s'] / 1e6:.1f} M/s" for k, n in WORKLOADS)
    pi9 = ", ".join(f"{float(P('tab:map_details', 'Voxel Update (x 10^6)', i)) / float(P('tab:latency_table', 'Intel i9 CPU', i)):.1f} M/s" for i in range(3))
    ob.append(f"OctoMap here, ray form: {cpu} voxel updates per second; the paper's i9 (Table II updates / Table III latency): {pi9}. OctoMap on this host is faster per update than the paper's i9 figures: at the same cycles per update, a speed-up over OctoMap here is smaller than one over the paper's i9.")
    cmp_ = ", ".join(f"{n} {d[k]['cpu_cloud_s'] / d[k]['cpu_ray_s']:.2f}x the ray form's time for {d[k]['upd_cloud'] / d[k]['upd_ray'] * 100:.1f} % of its updates" for k, n in WORKLOADS)
    ob.append(f"insertPointCloud (scan semantics: each voxel once per scan, occupied wins) takes {cmp_}. It wins where the rays of a scan overlap heavily (FR-079's corridor), and loses on the two large outdoor maps here despite its far fewer updates (not profiled further; its trees are also larger: see the node counts below). The accelerator implements the ray form only (docs/architecture.md); the insertPointCloud speed-ups are the ones a graph2tree user would compare with.")
    full = [n for k, n in WORKLOADS if d[k].get("full")]
    part = [n for k, n in WORKLOADS if res[k]["omu"] and not d[k].get("full")]
    if full:
        ob.append("Simulated whole (every scan, every point; the full-workload rows are measured): " + ", ".join(full) + ".")
    if part:
        ob.append("The estimates assume the subset's cycles per update hold for the whole workload (" + ", ".join(part) + "): a subset of the first poses of a path may have another PE balance than the rest; the per-scan plot shows how much cycles per update vary from scan to scan.")
    for o in ob:
        L.append("- " + o)
    L.append("")
    return L


def section_pe_load(c):
    """Per-PE load balance."""
    res, K = c.res, c.K
    L = []
    L.append("## Per-PE load balance\n")
    L.append("![per-PE load](perf/pe_load.png)\n")
    L.append(
        "PE busy = `PE_BUSY` / `CYCLES`; share = the PE's `PE_UPDATES` / all updates. The scheduler sends a voxel "
        "to the PE of its first-level octant (the sign of x, y, z relative to the map origin), and the voxel stream is "
        "in order, so a full queue of one PE stalls the others (`PE_STALL`).\n"
    )
    L.append("| PE | " + " | ".join(f"{n}: busy % / share %" for _, n in WORKLOADS) + " |")
    L.append("|---|" + "---|" * len(WORKLOADS))
    for p in range(8):
        vals = []
        for k in K:
            o = res[k]["omu"]
            if o:
                tot = sum(o["pe_updates"]) or 1
                vals.append(f"{o['pe_busy'][p]:.1f} / {100.0 * o['pe_updates'][p] / tot:.1f}")
            else:
                vals.append("n/a")
        L.append(row(str(p), vals))
    vals = []
    for k in K:
        o = res[k]["omu"]
        vals.append(f"{sum(o['pe_busy']):.1f} % / 100 %: {sum(o['pe_busy']) / 100:.2f} PEs busy on average" if o else "n/a")
    L.append(row("sum", vals))
    L.append("")
    L.append("![cycles per update per scan](perf/cycles_per_update.png)\n")
    return L


def section_sim_speed(c):
    """Simulation speed."""
    res, d, K = c.res, c.d, c.K
    L = []
    L.append("## Simulation speed\n")
    L.append("The simulations of the summary (with the OctoMap check), by the build named in the first row "
             "(`omu-sim-fast`: no SystemVerilog assertions, the same cycles and map as `omu-sim`; docs/user-guide.md, `--fast`).\n")
    L.append("| | " + " | ".join(n for _, n in WORKLOADS) + " |")
    L.append("|---|" + "---|" * len(WORKLOADS))
    L.append(row("build", [f"`{d[k]['sim_build']}`" if d[k].get("sim_build") else "n/a" for k in K]))
    L.append(row("simulated cycles", [f"{res[k]['omu']['cycles']:,}" if res[k]["omu"] else "n/a" for k in K]))
    L.append(row("host seconds simulating the scans (`sim_wall_s`)", [f"{res[k]['omu']['sim_wall_s']:.0f}" if res[k]["omu"] else "n/a" for k in K]))
    L.append(row("host seconds, whole omu-sim run (with the OctoMap check)", [f"{res[k]['omu']['wall_s']:.0f}" if res[k]["omu"] else "n/a" for k in K]))
    L.append(row("simulated cycles per host second", [f"{d[k]['sim_rate'] / 1e3:.0f} k" if d[k].get("sim_rate") else "n/a" for k in K]))
    L.append(row("full workload at that rate", [("simulated whole" if d[k].get("full") else f"{d[k]['est_cycles'] / d[k]['sim_rate'] / 3600:.1f} h (estimate)") if d[k].get("sim_rate") else "n/a" for k in K]))
    L.append("")
    L.append(
        "Workloads not simulated whole would take the hours in the last row at that rate "
        "(one core, the host shared with other jobs).\n"
    )
    L += speed_table(c)
    return L


def speed_table(c):
    """The checked and the fast build side by side on the same inputs (bench.sh step 5)."""
    runs = load(os.path.join(c.a.bench, "speed.json"))
    if not runs:
        return ["Side-by-side speed of the two builds: not measured in this run (BENCH_SPEED=0, or step 5 of bench.sh did not complete).\n"]
    by = {}
    for r in runs:
        rep = load(os.path.join(c.a.bench, r["report"]))
        if rep:
            by.setdefault(r["input"], {})[r["build"]] = (rep, r["load_before"])
    names = dict(WORKLOADS)
    L = ["### The checked and the fast build, side by side\n"]
    L.append(
        "Each input simulated by `omu-sim` (checked build: assertions, trace support) and then by `omu-sim-fast` (no "
        "assertions, no trace support, compiled at `-O3`, or with profile-guided optimisation when configured with `-DOMU_SIM_PGO=ON`), back "
        "to back, `--check none`; the rate is simulated cycles per host second of the simulation of the scans "
        "(`sim_wall_s`, wall time: the host is shared, so the load average before each run is given). Both builds must "
        "report the same cycles, updates and nodes (checked here: a difference fails the bench).\n"
    )
    L.append("| input | cycles | voxel updates | nodes | checked build: k cycles/s (load) | fast build: k cycles/s (load) | fast / checked |")
    L.append("|---|---:|---:|---:|---:|---:|---:|")
    for key in ["main"] + [k for k, _ in WORKLOADS]:
        if key not in by or "checked" not in by[key] or "fast" not in by[key]:
            continue
        (c_rep, c_load), (f_rep, f_load) = by[key]["checked"], by[key]["fast"]
        for fld in ("cycles", "voxel_updates", "nodes"):
            if c_rep[fld] != f_rep[fld]:
                sys.exit(f"bench_report: {key}: {fld} differs between the checked ({c_rep[fld]}) and the fast build ({f_rep[fld]})")
        rc = c_rep["cycles"] / c_rep["sim_wall_s"] if c_rep["sim_wall_s"] else 0
        rf = f_rep["cycles"] / f_rep["sim_wall_s"] if f_rep["sim_wall_s"] else 0
        if key == "main":
            label = "main job (embedded scan.dat, 88,206 points)"
        else:
            label = f"{names[key]} subset, scans {c_rep['scan_range']}: {c_rep['points']:,} points"
        L.append(f"| {label} | {c_rep['cycles']:,} | {c_rep['voxel_updates']:,} | {c_rep['nodes']:,} | "
                 f"{rc / 1e3:.0f} ({c_load:.1f}) | {rf / 1e3:.0f} ({f_load:.1f}) | {rf / rc if rc else 0:.2f}x |")
    L.append("")
    L.append("Where the host time goes and what each build option and RTL change is worth: docs/simulator-speed.md.\n")
    return L


def section_octomap(c):
    """OctoMap on this host."""
    res, K = c.res, c.K
    L = []
    L.append("## OctoMap on this host\n")
    L.append(
        "`build/omu-octomap-bench` (harness/tools/omu_octomap_bench.cpp): the .graph is read with `octomap::ScanGraph` and "
        "mapped to the world frame as `insertPointCloud(const ScanNode&)` (graph2tree) does it, outside the timing. "
        "**Ray form**: `insertRay(origin, point, maxrange)` for every point in order (the accelerator's semantics). "
        "**insertPointCloud**: `insertPointCloud(cloud, origin, maxrange)` per scan (OctoMap's default scan semantics: "
        "each voxel once per scan, occupied wins). A fresh `OcTree(0.2)` per run. Voxel updates are counted in a "
        "separate pass with OctoMap's `computeRayKeys` (ray form) and `computeUpdate` (insertPointCloud); those passes "
        "are timed too (the ray-casting share).\n"
    )
    L.append("| | " + " | ".join(n for _, n in WORKLOADS) + " |")
    L.append("|---|" + "---|" * len(WORKLOADS))
    L.append(row("max range (m)", [f"{res[k]['cpu']['max_range']:g}" for k in K]))
    L.append(row("ray form: runs (s)", [", ".join(f"{v:.2f}" for v in res[k]["cpu"]["ray"]["runs_s"]) for k in K]))
    L.append(row("ray form: computeRayKeys alone (s)", [f"{res[k]['cpu']['ray']['raycast_only_s']:.2f}" for k in K]))
    L.append(row("ray form: updates per second", [f"{res[k]['cpu']['ray']['updates_per_s'] / 1e6:.2f} M" for k in K]))
    L.append(row("ray form: rays truncated at max range", [f"{res[k]['cpu']['ray']['truncated']:,}" for k in K]))
    L.append(row("ray form: final tree (nodes)", [f"{res[k]['cpu']['ray']['nodes']:,}" for k in K]))
    L.append(row("insertPointCloud: runs (s)", [", ".join(f"{v:.2f}" for v in res[k]["cpu"]["cloud"]["runs_s"]) for k in K]))
    L.append(row("insertPointCloud: computeUpdate alone (s)", [f"{res[k]['cpu']['cloud']['computeupdate_only_s']:.2f}" for k in K]))
    L.append(row("insertPointCloud: final tree (nodes)", [f"{res[k]['cpu']['cloud']['nodes']:,}" for k in K]))
    L.append("")
    return L


def section_cross_checks(c):
    """Cross-checks between the accelerator and OctoMap."""
    res, d, K = c.res, c.d, c.K
    L = []
    L.append("## Cross-checks\n")
    L.append("| | " + " | ".join(n for _, n in WORKLOADS) + " |")
    L.append("|---|" + "---|" * len(WORKLOADS))
    vals = []
    for k in K:
        o = res[k]["omu"]
        if not o:
            vals.append("n/a")
            continue
        diff = o["voxel_updates"] - d[k]["sub_upd_cpu"]
        vals.append(f"{o['voxel_updates']:,} vs {d[k]['sub_upd_cpu']:,} ({diff:+,})")
    L.append(row("subset voxel updates: accelerator vs OctoMap computeRayKeys", vals))
    L.append(row("omu-sim result", [res[k]["omu"]["result"] if res[k]["omu"] else "not run" for k in K]))
    L.append(row("voxels compared (front door) / leaves (back door)", [f"{res[k]['omu']['voxels_compared']:,} / {res[k]['omu']['leaves_compared']:,}" if res[k]["omu"] else "n/a" for k in K]))
    L.append(row("rows used, busiest PE (of rows per bank)", [f"{max(res[k]['omu']['rows_used']):,} of {res[k]['omu']['rows']:,}" if res[k]["omu"] else "n/a" for k in K]))
    L.append("")
    L.append(
        "Differences between the accelerator's voxel-update count and `computeRayKeys` come from the ray caster's "
        "near-tie rays (docs/ray_caster.md); the map check compares the accelerator with OctoMap fed the accelerator's "
        "own keys.\n"
    )
    return L


def section_workloads(c):
    """How the workloads were made."""
    res, d, K, P = c.res, c.d, c.K, c.P
    L = []
    L.append("## Workloads\n")
    L.append(
        "The paper's input scan graphs (OctoMap 3D scan dataset) are not available; the published final maps of the "
        "same three environments are (`../shared/data/octomap_dataset_maps/{fr_079,fr_campus,new_college}.bt`, "
        "see `../shared/data/PROVENANCE.md`). `build/omu-scangen --preset NAME` (harness/tools/omu_scangen.cpp, "
        "harness/src/scangen/scangen.cpp) turns each into a scan graph:\n"
    )
    L.append(
        "- **Trajectory through free space.** The map is rasterised at its resolution; each column's ground is its "
        "lowest known voxel (the maps' floors are not always occupied voxels: FR-079's are mostly free); a column is "
        "traversable where the sensor voxel (ground + sensor height) is free and nothing is occupied between 0.25 m above "
        "the ground and 0.3 m above the sensor. Planning cells are 0.2 m (4 x 4 columns of the 0.05 m FR-079 map; one "
        "stray voxel does not block a cell), unseen gaps inside free space (the strip under the real robot's path, "
        "floor holes) are closed, and the path is the clearance-weighted longest shortest path (double Dijkstra sweep) "
        "through the largest component that keeps the preset's clearance from obstacles, smoothed over +-0.5 m. Poses "
        "are spread evenly over one pass, or (New College) one every 2.5 cm back and forth. Heading = the path direction.\n"
        "- **Beams** are cast with `OcTree::castRay` (unknown cells transparent, the preset's max range); a return is "
        "the face of the first occupied voxel (`getRayIntersection`) + 1 mm + Gaussian range noise (seeded SplitMix64, "
        "Box-Muller; deterministic). Beams without an occupied voxel within range give no point.\n"
        "- **Output**: an OctoMap ScanGraph, points in the sensor frame, node pose = sensor pose (x, y, z, yaw), edges "
        "between consecutive scans. Read by `octomap::ScanGraph`, graph2tree and omu-sim.\n"
    )
    L.append("![trajectories](perf/trajectories.png)\n")
    L.append("| | " + " | ".join(n for _, n in WORKLOADS) + " |")
    L.append("|---|" + "---|" * len(WORKLOADS))
    g = {k: res[k]["gen"] for k in K}
    L.append(row("map", [f"`{os.path.basename(g[k]['map'])}` ({g[k]['map_resolution']:g} m)" for k in K]))
    L.append(row("sensor", [f"{g[k]['sensor']}" for k in K]))
    def beams(k):
        x = g[k]
        if x["sensor"] == "tilting":
            return f"{x['h_beams']} beams over {x['h_fov_deg']:g} deg per line x {x['v_beams']} tilts {x['v_min_deg']:g}..{x['v_max_deg']:g} deg"
        if x["sensor"] == "spherical":
            return f"{x['h_beams']} azimuths over {x['h_fov_deg']:g} deg x {x['v_beams']} elevations {x['v_min_deg']:g}..{x['v_max_deg']:g} deg"
        return f"one vertical fan of {x['v_beams']} beams {x['v_min_deg']:g}..{x['v_max_deg']:g} deg, left / right alternately"
    L.append(row("beams", [beams(k) for k in K]))
    L.append(row("max range, range noise (1 sigma)", [f"{g[k]['max_range']:g} m, {g[k]['noise_sigma'] * 100:g} cm" for k in K]))
    L.append(row("sensor height, clearance", [f"{g[k]['sensor_height']:g} m, {g[k]['clearance']:g} m" for k in K]))
    L.append(row("path length; scan spacing", [f"{g[k]['path_length']:.1f} m; " + (f"{g[k]['spacing'] * 100:g} cm back and forth" if g[k]["spacing"] > 0 else f"{g[k]['path_length'] / g[k]['scans']:.2f} m") for k in K]))
    L.append(row("path start -> end (m)", [f"({g[k]['path_start'][0]:.1f}, {g[k]['path_start'][1]:.1f}) -> ({g[k]['path_end'][0]:.1f}, {g[k]['path_end'][1]:.1f})" for k in K]))
    L.append(row("scans; points; returns", [f"{g[k]['scans']:,}; {g[k]['points']:,}; {100.0 * g[k]['points'] / g[k]['beams']:.1f} % of beams" for k in K]))
    L.append(row("mean range of the points", [f"{g[k]['mean_range']:.2f} m" for k in K]))
    L.append(row("ray voxel updates per point at 0.2 m", [f"{d[k]['upd_ray'] / d[k]['points']:.1f}" for k in K]))
    L.append(row("paper: voxel updates per point (Table II)", [f"{float(P('tab:map_details', 'Voxel Update (x 10^6)', i)) / float(P('tab:map_details', 'Point Cloud (x 10^6)', i)):.1f}" for i in range(3)]))
    L.append(row("generation time (s)", [f"{g[k]['wall_s']:.0f}" for k in K]))
    L.append("")
    L.append(
        "**How they differ from the real datasets.** The scans are simulated from the *final* maximum-likelihood maps, "
        "so they see only what the maps contain: no dynamic objects, no glass or multi-path, surfaces quantised to the "
        "map voxels (5 cm FR-079, 20 cm campus and New College), unknown space transparent (a real beam would hit "
        "something there, so some far returns are missing or land farther). The trajectories are planned paths, not the "
        "recorded ones: FR-079 walks about 27 m of the corridor (the far end is cut off by cells the map blocks); the "
        "campus path runs across the campus rather than the recorded loop; New College uses the quad and the path "
        "through it, not the whole college, and walks it back and forth. Beam patterns are generic (the real FR-079 and "
        "campus scans come from a SICK laser on a pan-tilt unit; New College from two vertical side lasers); beam counts "
        "were chosen so that the points per scan are near Table II, but the ranges, hence voxel updates per point, "
        "follow from the maps and the ranges. The full workloads are the presets' own scan counts (66, 81, 92,361).\n"
    )
    return L


def section_reproduce(c):
    """The commands that reproduce the bench."""
    L = []
    L.append("## Reproduce\n")
    L.append(
        "```\nmake bench                       # = scripts/bench.sh build\n"
        "BENCH_RUNS=5 scripts/bench.sh build                  # more OctoMap runs\n"
        "BENCH_SUB_CAMPUS='0:1 4' scripts/bench.sh build      # another simulated subset: scans A:B, every K-th point\n"
        "build/omu-scangen --preset fr079 -o fr079.graph       # one workload (--help for the sensor options)\n"
        "build/omu-octomap-bench fr079.graph --max-range 30 --runs 3\n"
        "build/omu-sim fr079.graph --max-range 30 --scans 0:1 --json fr079.json\n```\n"
    )
    L.append(
        "Intermediate results stay in `build/bench/` (workloads `*.graph`, `*.scangen.json`, `*.octomap.json`, "
        "`*_sim.omu.json`, omu-sim reports `*_sim.omu.txt`, plot data and `plots.gp`). Workloads are regenerated only "
        "when omu-scangen's sources change (or `BENCH_REGEN=1`); everything else is rerun each time.\n"
    )
    return L


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--plots", required=True)
    ap.add_argument("--paper", required=True)
    ap.add_argument("--wall", type=float, default=0)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--commit", default="", help="the commit the bench was built from (default: git describe now)")
    ap.add_argument("--note", default="", help="a sentence for the report's opening (e.g. what was re-run after the bench)")
    a = ap.parse_args()

    paper = paper_tables(a.paper)
    res = load_results(a.bench)
    plots(res, a.bench, a.plots)
    c = Report(a, paper, res, derived_figures(res))
    L = []
    for section in (section_intro, section_summary, section_observations, section_pe_load, section_sim_speed,
                    section_octomap, section_cross_checks, section_workloads, section_reproduce):
        L += section(c)
    os.makedirs(os.path.dirname(os.path.abspath(a.doc)), exist_ok=True)
    with open(a.doc, "w", encoding="utf-8") as f:
        f.write("\n".join(L))
    print(f"bench_report: wrote {a.doc} and {a.plots}/cycles_per_update.png, pe_load.png, trajectories.png")


if __name__ == "__main__":
    main()
