#!/usr/bin/env python3
"""Plots `gridlight report error-vs-time` results: relmse against the path-traced reference versus time, log-log,
one curve per method (and per alpha/k for the LGH), each method's Pareto front marked.

usage: plot_error_vs_time.py results.json out.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def pareto(points):
    """The points no other point beats in both time and error, by time."""
    front, best = [], float("inf")
    for t, e, name in sorted(points):
        if e < best:
            front.append((t, e, name))
            best = e
    return front


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        data = json.load(f)
    groups = {}
    for c in data["configs"]:
        s = c["settings"]
        if c["method"] == "lgh":
            key = "LGH a=%s k=%s" % (s.get("lgh.alpha", "1"), s.get("shadow.samples", "4"))
            if s.get("interleave", "1") != "1":
                key += " %sx%s tiles" % (s["interleave"], s["interleave"])
            if c.get("frames", 1) > 1:
                key += " %d frames" % c["frames"]
        else:
            key = "brute-force IR"
        groups.setdefault(key, []).append((c["time_ms"], c["relmse"], c["name"]))
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for key, pts in sorted(groups.items()):
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-" if key != "brute-force IR" else "s--", label=key)
    for method, marker in (("lgh", "*"), ("ir", "D")):
        pts = [(c["time_ms"], c["relmse"], c["name"]) for c in data["configs"] if c["method"] == method]
        if pts:
            front = pareto(pts)
            ax.plot([p[0] for p in front], [p[1] for p in front], marker, markersize=14, mfc="none", color="black",
                    label="Pareto front (%s)" % method.upper())
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time of the indirect-light passes (ms, %s)" % data["device"].split(",")[0])
    ax.set_ylabel("relMSE against the path tracer (%d spp)" % data["reference"]["spp"])
    ax.set_title("%s, %dx%d: error against run time" % (data["scene"], data["size"][0], data["size"][1]))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
