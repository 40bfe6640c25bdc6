#!/usr/bin/env python3
"""Accuracy against cost from convergence batches (tools/convergence.py output).

usage: report.py DIR [DIR ...] [-o docs/accuracy-cost.md] [--metric NAME] [--section NAME]
Writes a markdown page with, per batch: the runs (particles, wall time, particle-steps/s, where they ran,
errors), the fitted convergence order of the error against dp per formulation (least squares on log|e|
against log dp), the cost of each refinement and of each formulation ("halving the error costs N x the
time"), and PNG plots next to the page: error against dp and error against wall time, with the Pareto
front (runs no other run beats in both error and time). A batch that varies h/dp (--hdp with several values)
gets the effect of h/dp at equal dp as its own table; its series are then (formulation, h/dp), so that a
refinement or a formulation's cost is always taken at equal h/dp, and with a single dp the plot's x axis is h/dp.
With --section NAME the page is not rewritten: the batches' sections replace what lies between the lines
`<!-- report:NAME begin -->` and `<!-- report:NAME end -->` of the existing page (appended at its end with those
markers if it has none), and the plots are img/accuracy_cost_NAME_<i>.png, so that prose written around the
generated tables survives a regeneration.
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

METRICS = ["H_error", "front_error_rms", "hydrostatic_error", "ke_error", "velocity_l2_error", "energy_decay_error",
           "div_u_rms"]  # the last: what divergence cleaning is for, where a case has no reference to compare with


def load(dirs):
    batches = []
    for d in dirs:
        with open(os.path.join(d, "results.json")) as f:
            b = json.load(f)
        b["dir"] = d
        batches.append(b)
    return batches


def primary_metric(runs, wanted=None):
    if wanted:
        return wanted
    for m in METRICS:
        if any(m in r for r in runs):
            return m
    return None


def fit_order(dps, errors):
    """Slope p of log|e| = p log dp + c (None with fewer than two usable points)."""
    pts = [(math.log(d), math.log(abs(e))) for d, e in zip(dps, errors) if e is not None and abs(e) > 0]
    if len(pts) < 2:
        return None
    x, y = np.array(pts).T
    return float(np.polyfit(x, y, 1)[0])


def pareto(runs, metric):
    """Runs that no other run beats in both |error| and wall time."""
    pts = [(abs(r[metric]), r["wall_s"], r["run"]) for r in runs if metric in r]
    front = []
    for e, w, name in pts:
        if not any((e2 <= e and w2 <= w) and (e2 < e or w2 < w) for e2, w2, _ in pts):
            front.append(name)
    return set(front)


def series_names(runs):
    """Each run's series: its formulation, with ", h/dp X" where the batch runs that formulation at several h/dp."""
    hdps = {}
    for r in runs:
        hdps.setdefault(r["formulation"], set()).add(r.get("hdp"))
    return {r["run"]: r["formulation"] + (f", h/dp {r['hdp']:g}" if len(hdps[r["formulation"]]) > 1 else "")
            for r in runs}


def hdp_effect(runs, metric):
    """Rows (formulation, dp, hdp, error, wall, time factor, |error| factor) for every formulation and dp run at
    several h/dp, largest h/dp first; the factors are against that first row (None for it)."""
    groups = {}
    for r in runs:
        if metric in r and r.get("hdp") is not None:
            groups.setdefault((r["formulation"], r["dp"]), []).append(r)
    rows = []
    for (f, dp), rs in sorted(groups.items(), key=lambda kv: (kv[0][0], -kv[0][1])):
        if len({r["hdp"] for r in rs}) < 2:
            continue
        rs = sorted(rs, key=lambda r: -r["hdp"])
        first = rs[0]
        for r in rs:
            same = r is first
            ef = None if same or not r[metric] else abs(first[metric]) / abs(r[metric])
            rows.append((f, dp, r["hdp"], r[metric], r["wall_s"], None if same else r["wall_s"] / first["wall_s"], ef))
    return rows


def halving_cost(e1, w1, e2, w2):
    """Time factor for halving the error, extrapolated from two runs: (w2/w1)^(log 2 / log(e1/e2))."""
    if e1 is None or e2 is None or abs(e2) <= 0 or abs(e1) <= abs(e2) or w1 <= 0:
        return None
    return (w2 / w1) ** (math.log(2) / math.log(abs(e1) / abs(e2)))


def refinement_lines(runs, names, metric):
    """The refinement table: per series, the fitted order in dp and the cost of each refinement; none where no
    series has two dps (an h/dp study at one dp has no refinement to show)."""
    forms = sorted(set(names.values()))
    if not any(len({r["dp"] for r in runs if names[r["run"]] == f and metric in r}) > 1 for f in forms):
        return []
    lines = ["| formulation | fitted order in dp | refinement | time factor | abs. error factor | "
             "halving the error costs |", "|---|---|---|---|---|---|"]
    for f in forms:
        rs = sorted([r for r in runs if names[r["run"]] == f and metric in r], key=lambda r: -r["dp"])
        order = fit_order([r["dp"] for r in rs], [r[metric] for r in rs])
        o = f"{order:.2f}" if order is not None else "-"
        if len(rs) < 2:
            lines.append(f"| {f} | {o} | - | - | - | - |")
        for a, c in zip(rs[:-1], rs[1:]):
            hc = halving_cost(a[metric], a["wall_s"], c[metric], c["wall_s"])
            ef = abs(a[metric]) / abs(c[metric]) if c[metric] else float("inf")
            # Below a 1.2x gain the extrapolation to a halving is meaningless (it diverges as the gain -> 1).
            verdict = "no gain" if not hc else ("too little gain to extrapolate" if ef < 1.2 else "%.1f× the time" % hc)
            lines.append(f"| {f} | {o} | dp {a['dp']:g} → {c['dp']:g} | {c['wall_s'] / a['wall_s']:.2f}× | "
                         f"{ef:.2f}× | {verdict} |")
    return lines + [""]


def section(b, metric, img_dir, page_dir, tag):
    runs = b["runs"]
    lines = [f"## {os.path.basename(b['case'])} — batch `{b['dir']}`", "",
             f"Machine: {b.get('machine', '?')}. Error metric: `{metric}` (signed where the metric is; the order and the "
             "Pareto front use |error|).", ""]
    front = pareto(runs, metric) if metric else set()
    cols = ["run", "formulation", "dp", "hdp", "particles", "steps", "wall_s", "particle_steps_per_s", "backend"]
    extra = [m for m in METRICS + ["phase_error_deg", "height_decay", "front_error_max"] if any(m in r for r in runs)]
    lines.append("| " + " | ".join(cols + extra + ["Pareto"]) + " |")
    lines.append("|" + "---|" * (len(cols) + len(extra) + 1))
    for r in sorted(runs, key=lambda r: (r["formulation"], -r["dp"], -(r.get("hdp") or 0))):
        vals = []
        for c in cols + extra:
            v = r.get(c, "")
            if c == "backend":
                v = str(v).split(":")[0]
            vals.append(f"{v:.4g}" if isinstance(v, float) else str(v))
        lines.append("| " + " | ".join(vals) + " | " + ("yes" if r["run"] in front else "") + " |")
    lines.append("")
    if metric:
        names = series_names(runs)
        effect = hdp_effect(runs, metric)
        if effect:
            lines += ["Effect of h/dp at the same dp (factors against the largest h/dp of the row's formulation and dp):",
                      "", f"| formulation | dp | h/dp | {metric} | wall_s | time factor | abs. error factor |",
                      "|---|---|---|---|---|---|---|"]
            for f, dp, hdp, e, w, tf, ef in effect:
                lines.append(f"| {f} | {dp:g} | {hdp:g} | {e:.4g} | {w:.4g} | {'-' if tf is None else f'{tf:.2f}×'} | "
                             f"{'-' if ef is None else f'{ef:.2f}×'} |")
            lines.append("")
        lines += refinement_lines(runs, names, metric)
        plain = sorted({r["formulation"] for r in runs})
        ref = next((f for f in ("base", "std") if f in plain), plain[0])
        base = {(r["dp"], r.get("hdp")): r for r in runs if r["formulation"] == ref}
        others = [r for r in runs if r["formulation"] != ref and (r["dp"], r.get("hdp")) in base]
        if others:
            lines += [f"Cost of each formulation against `{ref}` at the same dp and h/dp:", "",
                      "| formulation | dp | h/dp | time ratio | abs. error ratio |", "|---|---|---|---|---|"]
            for r in sorted(others, key=lambda r: (r["formulation"], -r["dp"], -(r.get("hdp") or 0))):
                b0 = base[(r["dp"], r.get("hdp"))]
                er = abs(r[metric]) / abs(b0[metric]) if metric in r and metric in b0 and b0[metric] else float("nan")
                hdp = r.get("hdp")
                lines.append(f"| {r['formulation']} | {r['dp']:g} | {'' if hdp is None else f'{hdp:g}'} | "
                             f"{r['wall_s'] / b0['wall_s']:.2f} | {er:.2f} |")
            lines.append("")
        png = plot(runs, metric, front, img_dir, tag)
        if png:
            lines += [f"![error against dp and wall time]({os.path.relpath(png, page_dir)})", ""]
    return lines


def plot(runs, metric, front, img_dir, tag):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    os.makedirs(img_dir, exist_ok=True)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    # With one dp and several h/dp the left panel shows the error against h/dp, a series per formulation.
    by_hdp = len({r["dp"] for r in runs}) == 1 and len({r.get("hdp") for r in runs}) > 1
    names = {r["run"]: r["formulation"] for r in runs} if by_hdp else series_names(runs)
    x = "hdp" if by_hdp else "dp"
    for f in sorted(set(names.values())):
        rs = sorted([r for r in runs if names[r["run"]] == f and metric in r], key=lambda r: r[x])
        if not rs:
            continue
        (a1.semilogy if by_hdp else a1.loglog)([r[x] for r in rs], [abs(r[metric]) for r in rs], "o-", label=f)
        a2.loglog([r["wall_s"] for r in rs], [abs(r[metric]) for r in rs], "o-", label=f)
    fr = sorted([r for r in runs if r["run"] in front], key=lambda r: r["wall_s"])
    if fr:
        a2.loglog([r["wall_s"] for r in fr], [abs(r[metric]) for r in fr], "k--", lw=1, label="Pareto front")
    a1.set_xlabel("h/dp" if by_hdp else "dp (m)")
    a2.set_xlabel("wall time (s)")
    for a in (a1, a2):
        a.set_ylabel(f"|{metric}|")
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(img_dir, f"accuracy_cost_{tag}.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("-o", "--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs",
                                                       "accuracy-cost.md"))
    ap.add_argument("--metric", default=None)
    ap.add_argument("--intro", default="", help="a paragraph placed under the title (what the batches are)")
    ap.add_argument("--section", default=None, help="replace only this marked section of the existing page")
    args = ap.parse_args(argv)
    page_dir = os.path.dirname(os.path.abspath(args.out))
    img_dir = os.path.join(page_dir, "img")
    if args.section is not None and not re.fullmatch(r"[A-Za-z0-9_-]+", args.section):
        print(f"report: --section '{args.section}': use letters, digits, '-' and '_' only", file=sys.stderr)
        return 2
    body = [args.intro, ""] if args.intro else []
    for i, b in enumerate(load(args.dirs)):
        tag = f"{args.section}_{i}" if args.section else str(i)
        body += section(b, primary_metric(b["runs"], args.metric), img_dir, page_dir, tag)
    if args.section is None:
        text = "\n".join(["# Accuracy against cost", "",
                          "Generated by `tools/report.py` from `tools/convergence.py` batches; times are wall seconds "
                          "of whole runs on the machine named in each section, so compare within a section.", ""]
                         + body) + "\n"
    else:
        try:
            with open(args.out) as f:
                text = f.read()
        except OSError as e:
            print(f"report: {args.out}: cannot read the page to put section '{args.section}' in ({e.strerror}); "
                  "create it first, or leave out --section to write a new page", file=sys.stderr)
            return 2
        text = with_section(text, args.section, "\n".join(body).rstrip("\n"), args.out)
        if text is None:
            return 2
    with open(args.out, "w") as f:
        f.write(text)
    print("report:", args.out)
    return 0


def with_section(text, name, body, path):
    """text with the lines between NAME's begin and end markers replaced by body (appended if it has none)."""
    begin, end = f"<!-- report:{name} begin -->", f"<!-- report:{name} end -->"
    lines = text.split("\n")
    b = [i for i, l in enumerate(lines) if l.strip() == begin]
    e = [i for i, l in enumerate(lines) if l.strip() == end]
    if not b and not e:
        return text.rstrip("\n") + f"\n\n{begin}\n{body}\n{end}\n"
    if len(b) != 1 or len(e) != 1 or e[0] < b[0]:
        line = min(b + e) + 1
        print(f"report: {path}:{line}: section '{name}' needs exactly one '{begin}' line followed by one '{end}' "
              f"line (found {len(b)} and {len(e)}); fix the markers by hand", file=sys.stderr)
        return None
    return "\n".join(lines[:b[0] + 1] + [body] + lines[e[0]:])


if __name__ == "__main__":
    sys.exit(main())
