#!/usr/bin/env python3
"""`tcc stn solve` on a 10,001-event plan STN (5,000 steps in 50 chains with durations,
precedence, maximum gaps, cross-chain waits, release times and deadlines; bench/stn_gen.py,
seeded) against NetworkX's two Bellman–Ford passes (from the origin on G and on reversed G).

tcc is timed as a whole process (read, parse, solve, print); NetworkX only for the two
passes, after the graphs are built. Both must give the same earliest and latest times.
Targets (issue 11): tcc under 50 ms whole process, and at least 20x faster than NetworkX."""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import repeat, table  # noqa: E402
from stn_gen import make_stn  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def networkx_passes(stn):
    import networkx as nx

    g = nx.DiGraph()
    g.add_nodes_from(stn["events"])

    def edge(a, b, w):  # parallel constraints: keep the tighter bound
        if g.has_edge(a, b):
            g[a][b]["weight"] = min(g[a][b]["weight"], w)
        else:
            g.add_edge(a, b, weight=w)

    for c in stn["constraints"]:
        if c["max"] is not None:
            edge(c["from"], c["to"], c["max"])
        if c["min"] is not None:
            edge(c["to"], c["from"], -c["min"])
    reverse = g.reverse(copy=True)
    origin = stn["events"][0]
    start = time.perf_counter()
    latest = nx.single_source_bellman_ford_path_length(g, origin)
    to_origin = nx.single_source_bellman_ford_path_length(reverse, origin)
    seconds = time.perf_counter() - start
    return seconds, latest, to_origin, g.number_of_edges()


def compare(stn, out, latest, to_origin):
    bad = 0
    for e in stn["events"]:
        want_latest = latest.get(e)
        want_earliest = -to_origin[e] if e in to_origin else None
        for got, want in ((out["latest"][e], want_latest), (out["earliest"][e], want_earliest)):
            if (got is None) != (want is None) or (got is not None and abs(got - want) > 1e-6):
                bad += 1
    return bad


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"))
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    tcc = os.path.join(args.bin, "tcc")
    stn = make_stn(seed=args.seed, steps=args.steps)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "plan_stn.json")
        with open(path, "w") as f:
            json.dump(stn, f, indent=1)
        size_mib = os.path.getsize(path) / 2**20
        p = subprocess.run([tcc, "stn", "solve", path], capture_output=True, text=True)
        if p.returncode != 0:
            raise SystemExit("tcc stn solve failed:\n" + p.stderr)
        out = json.loads(p.stdout)
        r = repeat([tcc, "stn", "solve", path], args.runs)
    nx_seconds, latest, to_origin, nx_edges = networkx_passes(stn)
    mismatches = compare(stn, out, latest, to_origin)
    speedup = nx_seconds / r["median_s"]
    print(f"STN: {len(stn['events'])} events, {len(stn['constraints'])} constraints, "
          f"{nx_edges} distance-graph edges, {size_mib:.2f} MiB JSON (seed {args.seed})")
    rows = [
        ("tcc stn solve (whole process)", f"{r['median_s'] * 1000:.1f}", f"{r['min_s'] * 1000:.1f}",
         f"{r['peak_rss_mib']:.1f}"),
        ("networkx 2x single_source_bellman_ford_path_length", f"{nx_seconds * 1000:.1f}", "-", "-"),
    ]
    print(table(rows, ["", "median ms", "min ms", "peak RSS MiB"]))
    print(f"speedup {speedup:.0f}x; answers differ at {mismatches} of {2 * len(stn['events'])} times")
    ok = mismatches == 0 and r["median_s"] < 0.05 and speedup >= 20
    print("targets (same answers, < 50 ms, >= 20x):", "met" if ok else "MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
