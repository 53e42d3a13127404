#!/usr/bin/env python3
"""Summarise bench/run.sh's measurements: a Markdown table on stdout and in
OUT/table.md (or OUT/callgrind.md), and for timings a bar chart of the
ratios in OUT/ratios.png when matplotlib is importable.

    report.py results.tsv|callgrind.tsv OUT

Ratios follow issue 14: Mesa time / softgl time, so above 1 softgl is
faster; each is the ratio of the two medians over the interleaved rounds.
"""
import statistics
import sys
from collections import defaultdict
from pathlib import Path

IMPLS = ["softgl-1t", "softgl", "llvmpipe-2t", "llvmpipe-1t", "softpipe"]
# (numerator, denominator, label): Mesa time over softgl time.
RATIOS = [
    ("llvmpipe-2t", "softgl-1t", "llvmpipe-2t / softgl-1t"),
    ("llvmpipe-2t", "softgl", "llvmpipe-2t / softgl"),
    ("llvmpipe-1t", "softgl-1t", "llvmpipe-1t / softgl-1t"),
    ("softpipe", "softgl", "softpipe / softgl"),
]
# unit: (rate label, items per ms in one of these)
RATE_UNITS = {"px": ("Mpix/s", 1e3), "tri": ("Mtri/s", 1e3), "line": ("Mlines/s", 1e3),
              "point": ("Mpoints/s", 1e3), "frame": ("frames/s", 1e-3)}


def read(path):
    meta, rows = [], []
    header = None
    for line in Path(path).read_text().splitlines():
        if line.startswith("#"):
            meta.append(line[1:].strip())
        elif header is None:
            header = line.split("\t")
        elif line.strip():
            rows.append(dict(zip(header, line.split("\t"))))
    return meta, header, rows


def fmt(x, nd=2):
    return "-" if x is None else f"{x:.{nd}f}"


def md_table(head, body):
    out = ["| " + " | ".join(head) + " |", "|" + "|".join(" --- " for _ in head) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(out)


def scene_info(rows):
    """Scene order as measured, and per scene its fragments, primitives,
    unit and target (from the first implementation that reported them)."""
    order, info = [], {}
    for r in rows:
        s = r["scene"]
        if s not in info:
            order.append(s)
            info[s] = r
    return order, info


def timings(meta, rows, out):
    times = defaultdict(list)
    for r in rows:
        times[r["impl"], r["scene"]].append(float(r["ms"]))
    med = {k: statistics.median(v) for k, v in times.items()}
    order, info = scene_info(rows)
    impls = [i for i in IMPLS if any((i, s) in med for s in order)]
    ratios = [r for r in RATIOS if r[0] in impls and r[1] in impls]
    nrounds = max(len(v) for v in times.values())

    def ratio(num, den, s):
        if (num, s) in med and (den, s) in med and med[den, s] > 0:
            return med[num, s] / med[den, s]
        return None

    head = ["scene"] + [f"{i} ms" for i in impls] + [lab for _, _, lab in ratios] + ["target", "holds"]
    body, notes = [], []
    for s in order:
        tgt = float(info[s]["target"])
        main = ratio("llvmpipe-2t", "softgl", s)
        holds = "-" if main is None else ("yes" if main >= tgt else "no")
        body.append([s] + [fmt(med.get((i, s)), 2) for i in impls] + [fmt(ratio(n, d, s)) for n, d, _ in ratios]
                    + [f">= {tgt:g}", holds])
    fill1 = ratio("llvmpipe-2t", "softgl-1t", "fill")
    if fill1 is not None:
        notes.append(f"single-threaded softgl >= llvmpipe-2t on fill (issue 14): "
                     f"{'yes' if fill1 >= 1 else 'no'} ({fill1:.2f})")

    rhead = ["scene", "rate"] + impls
    rbody = []
    for s in order:
        unit = info[s]["unit"]
        count = float(info[s]["fragments"] if unit == "px" else info[s]["primitives"])
        if count <= 0:
            continue
        label, per_ms = RATE_UNITS.get(unit, (unit, 1e3))
        rbody.append([s, label] + [fmt(count / med[i, s] / per_ms, 2) if (i, s) in med else "-" for i in impls])

    text = "\n".join(
        [f"- {m}" for m in meta] + ["",
         f"Median ms/frame over {nrounds} interleaved rounds; ratios are Mesa time / softgl time "
         "(above 1: softgl faster); target and holds: llvmpipe-2t / softgl (default threads).", "",
         md_table(head, body), ""] + [f"- {n}" for n in notes] + ["", "Rates (median):", "", md_table(rhead, rbody), ""])
    print(text)
    (out / "table.md").write_text(text)
    chart(meta, order, info, ratio, [r for r in ratios if r[0] != "softpipe"], out / "ratios.png")


def chart(meta, order, info, ratio, series, path):
    """Bars of the llvmpipe ratios per scene (softpipe's are off the scale),
    with each scene's target as a red dash."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"(no matplotlib: {path} not written; tools/setup-deps.sh bench installs it)")
        return
    fig, ax = plt.subplots(figsize=(13, 5.5), dpi=100)
    width = 0.8 / len(series)
    colors = ["#4c72b0", "#55a868", "#c28e0d"]
    for k, (num, den, lab) in enumerate(series):
        xs, ys = [], []
        for j, s in enumerate(order):
            v = ratio(num, den, s)
            if v is not None:
                xs.append(j - 0.4 + width * (k + 0.5))
                ys.append(v)
        bars = ax.bar(xs, ys, width, label=lab, color=colors[k])
        for b, v in zip(bars, ys):
            ax.annotate(f"{v:.2f}", (b.get_x() + b.get_width() / 2, v), ha="center", va="bottom", fontsize=7)
    for j, s in enumerate(order):
        ax.hlines(float(info[s]["target"]), j - 0.45, j + 0.45, colors="#c44e52", linewidth=2,
                  label="target (llvmpipe-2t / softgl)" if j == 0 else None)
    ax.axhline(1, color="black", linewidth=0.8)
    ax.set_yscale("log")
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, 0.5), max(hi, 1.4 * max(float(info[s]["target"]) for s in order)))
    # Powers of two read better than 10^k on a range of about 0.1 to 10.
    ticks = [2.0 ** e for e in range(-6, 7)]
    lo, hi = ax.get_ylim()
    ticks = [t for t in ticks if lo <= t <= hi]
    ax.set_yticks(ticks)
    ax.set_yticklabels([f"{t:g}" for t in ticks])
    ax.minorticks_off()
    ax.set_xticks(range(len(order)))
    ax.set_xticklabels(order, rotation=20, ha="right")
    ax.set_ylabel("llvmpipe time / softgl time (log; > 1: softgl faster)")
    ax.set_title("softgl vs llvmpipe, median per scene\n" + "; ".join(meta[:3]), fontsize=9)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    print(f"chart: {path}")


def instructions(meta, rows, out):
    ir = {(r["impl"], r["scene"]): float(r["instructions"]) for r in rows if r["instructions"]}
    order, info = scene_info(rows)
    a, b = "softgl-1t", "llvmpipe-1t"
    head = ["scene", f"{a} instr/frame", f"{b} instr/frame", f"{a} /px", f"{b} /px", f"{a} /prim", f"{b} /prim",
            f"{b} / {a}"]
    body = []
    for s in order:
        px, prims = float(info[s]["fragments"]), float(info[s]["primitives"])
        x, y = ir.get((a, s)), ir.get((b, s))

        def per(v, n):
            return fmt(v / n, 1) if v is not None and n > 0 else "-"
        # Per primitive only where primitives are many (not fill's 16 triangles).
        prims = prims if prims >= 1000 else 0
        body.append([s, fmt(x, 0), fmt(y, 0), per(x, px), per(y, px), per(x, prims), per(y, prims),
                     fmt(y / x if x and y else None)])
    text = "\n".join([f"- {m}" for m in meta] + ["",
                      "Instructions (callgrind Ir, all threads) of one frame after the warm-up frames; "
                      "per pixel written and per primitive.", "", md_table(head, body), ""])
    print(text)
    (out / "callgrind.md").write_text(text)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: report.py results.tsv|callgrind.tsv OUT")
    meta, header, rows = read(sys.argv[1])
    out = Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    if not rows:
        sys.exit(f"report.py: no measurements in {sys.argv[1]}")
    (instructions if "instructions" in header else timings)(meta, rows, out)


if __name__ == "__main__":
    main()
