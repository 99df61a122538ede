#!/usr/bin/env python3
"""The summary table of `imucal experiment --all -o DIR` (docs/experiments.md): one Markdown row per
test of every experiment, the thesis's own result beside the thesis-style network, imucal's best
method and the oracle (the simulator's true error model inverted: the floor of noise), read from
DIR/NAME/experiment.json (format imucal.experiment, version 1; docs/interfaces.md 6.7).

    python3 experiments/summary.py DIR > summary.md

Units are the tables' own (deg/h, ug, %, deg); "imucal best" is the named table column where the
experiment has one, else the lowest of the named imucal columns, with its name. Only the Python
standard library; a missing experiment or table is an error naming the file and what is missing.
"""
import json
import math
import os
import sys

# (experiment, table id, thesis figure, what the thesis reported, thesis-style columns,
#  imucal columns (the lowest wins; one name: taken as is), oracle column, metric); the thesis's
#  result is one text for every row or a list, one per row)
ROWS = [
    ("static-lstm", "static_gyro_bias", "5.3.1, Fig. 5.7 c/d", "noise suppressed, bias compensated",
     ["thesis-style network"], ["imucal best (classical lsq)"], "oracle", "mean error, x"),
    ("static-lstm", "static_accel_bias", "5.3.1, Fig. 5.7 a/b", "noise suppressed, bias compensated",
     ["thesis-style network"], ["imucal best (classical lsq)"], "oracle", "mean error, z"),
    ("dynamic-lstm", "dynamic_gyro", "5.3.2, Fig. 5.13", "crosses the +-700 deg/h bounds",
     ["thesis-style LSTM"], ["imucal best (classical lsq)"], "oracle", "RMS of 1 s means, x"),
    ("dynamic-lstm", "dynamic_accel", "5.3.2, Fig. 5.11", "within the +-5000 ug bounds, not zero",
     ["thesis-style LSTM"], ["imucal best (classical lsq)"], "oracle", "RMS of 1 s means, y"),
    ("fnn-lm", "dynamic_gyro", "5.3.3, Figs. 5.15-5.17", "FNN overfits; LSTM->FNN, FNN->LSTM: bias not fully removed",
     ["FNN 60 (LM)", "LSTM -> FNN", "FNN -> LSTM"], ["imucal best (classical lsq)"], "oracle",
     "RMS of 1 s means, x"),
    ("step-rates", "unseen_tests_gyro", "5.3.4, Figs. 5.21-5.25", "LSTM and FNN poor on every unseen test",
     ["thesis-style network"], ["imucal best"], "oracle", "RMS of 1 s means, xyz"),
    ("strapdown", "table_5_7", "5.5.1, Table 5.7, Figs. 5.30-5.32", ["very good", "good", "good"],
     ["thesis-style network"], ["classical lsq", "hybrid (lsq + strapdown residual)"],
     "oracle (true error model)", "RMS heading error"),
    ("strapdown", "table_5_7_rate", "5.5.1, Table 5.7", "(rates not shown)",
     ["thesis-style network"], ["imucal best"], "oracle", "RMS of 1 s means, z"),
    ("heading-steps", "heading_error", "5.5.2, Table 5.8, Fig. 5.34", "difference close to zero",
     ["thesis-style, trained once", "thesis-style, trained twice"],
     ["classical lsq", "hybrid (lsq + strapdown residual)"], "oracle (true error model)", "RMS heading error"),
]


def fail(msg):
    sys.stderr.write("summary.py: " + msg + "\n")
    sys.exit(1)


def load(run, name):
    path = os.path.join(run, name, "experiment.json")
    if not os.path.exists(path):
        fail(path + ": missing; run `imucal experiment --all -o " + run + "` first")
    with open(path) as f:
        doc = json.load(f)
    if doc.get("format") != "imucal.experiment" or doc.get("version") != 1:
        fail(path + ": expected format imucal.experiment version 1")
    return path, doc


def table(path, doc, tid):
    for t in doc["tables"]:
        if t["id"] == tid:
            return t
    fail(path + ": no table '" + tid + "' (tables: " + ", ".join(t["id"] for t in doc["tables"]) + ")")


def col(path, t, name):
    names = [c["name"] for c in t["columns"]]
    if name not in names:
        fail(path + ": table '" + t["id"] + "' has no column '" + name + "' (columns: " + ", ".join(names) + ")")
    return names.index(name)


def fmt(v):
    if not isinstance(v, (int, float)) or v is None or not math.isfinite(v):
        return "n/a"
    a = abs(v)
    if a >= 1000:
        return "{:,.0f}".format(v)
    if a >= 10:
        return "{:.1f}".format(v)
    if a >= 0.01:
        return "{:.3g}".format(v)
    return "{:.2g}".format(v)


def spst_rows(run):
    path, doc = load(run, "spst")
    out = []
    for tid, what in (("table_5_2_gyro_bias", "gyro bias"), ("table_5_2_accel_bias", "accel bias"),
                      ("table_5_2_scale", "scale factor")):
        t = table(path, doc, tid)
        unit = t["columns"][col(path, t, "truth")]["unit"]
        q, tr, est, err, sig, th = (col(path, t, n) for n in ("quantity", "truth", next(
            c["name"] for c in t["columns"] if c["name"].startswith("estimate")), "error", "1-sigma", "thesis"))
        for r in t["rows"]:
            out.append("| spst | 5.2, Table 5.2: {} | {} | (no network) | {} lsq (error {}, {:.1f} sigma) | {} (truth) | {} |".format(
                r[q], fmt(r[th]), fmt(r[est]), fmt(r[err]),
                abs(r[err]) / r[sig] if r[sig] else float("nan"), fmt(r[tr]), unit))
    return out


def main():
    if len(sys.argv) != 2:
        fail("usage: summary.py DIR (the folder of `imucal experiment --all -o DIR`)")
    run = sys.argv[1]
    print("| experiment | thesis | thesis's result | thesis-style network | imucal best | oracle | unit |")
    print("|---|---|---|---|---|---|---|")
    for line in spst_rows(run):
        print(line)
    for name, tid, fig, thesis, nets, ours, oracle, metric in ROWS:
        path, doc = load(run, name)
        t = table(path, doc, tid)
        unit = t["columns"][col(path, t, nets[0])]["unit"]
        ni = [col(path, t, n) for n in nets]
        oi = [col(path, t, n) for n in ours]
        ki = col(path, t, oracle)
        mi = col(path, t, "imucal best: method") if ours == ["imucal best"] else None
        for k, r in enumerate(t["rows"]):
            said = thesis[k] if isinstance(thesis, list) else thesis
            net = "; ".join((nets[k] + " " if len(nets) > 1 else "") + fmt(r[i]) for k, i in enumerate(ni))
            best = min(oi, key=lambda i: abs(r[i]) if isinstance(r[i], (int, float)) else math.inf)
            method = r[mi] if mi is not None else t["columns"][best]["name"].replace("imucal best ", "").strip("()")
            print("| {} | {}: {} | {} | {} | {} ({}) | {} | {}, {} |".format(
                name, fig, r[0], said, net, fmt(r[best]), method, fmt(r[ki]), unit, metric))


if __name__ == "__main__":
    main()
