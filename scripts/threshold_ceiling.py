#!/usr/bin/env python3
"""What a recognition set allows at best: every test of a manifest is queried (srs query
--json, seed 0) against a database of its references, and for the candidate score G_cand
(and N%) this prints the share of positives whose candidate is an expected reference
(rank-1) and the P_overall (eq 7.2) of the best fixed threshold, chosen after the fact.
A decision rule cannot do better than that ceiling with the same score.

    scripts/threshold_ceiling.py MANIFEST DB [--params P.json] [--srs build/release/app/cli/srs]

DB must hold the manifest's references (srs db add DB --manifest MANIFEST --params P.json).
Only the Python standard library is used."""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("manifest")
    a.add_argument("db")
    a.add_argument("--params", default="")
    a.add_argument("--srs", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                 "release", "app", "cli", "srs"))
    a.add_argument("--jobs", type=int, default=2)
    o = a.parse_args()
    manifest = json.load(open(o.manifest))
    base = os.path.dirname(os.path.abspath(o.manifest))

    def query(test):
        with tempfile.NamedTemporaryFile(suffix=".json") as out:
            cmd = [o.srs, "query", o.db] + [os.path.join(base, f) for f in test["frames"]]
            cmd += ["--json", out.name, "--quiet", "--threads", "1"]
            if o.params:
                cmd += ["--params", o.params]
            r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if r.returncode != 0:
                sys.exit(f"{test['id']}: srs query failed: {r.stderr.strip()}")
            return test, json.load(open(out.name))["pi"]

    with concurrent.futures.ThreadPoolExecutor(o.jobs) as pool:
        results = list(pool.map(query, manifest["tests"]))
    for name, key in (("G_cand", "Gc"), ("N%", "N%")):
        positives, negatives = [], []
        for test, pi in results:
            expect = test.get("expect")
            expect = [expect] if isinstance(expect, str) else (expect or [])
            # the candidate: the largest score, the first row on a tie (as decideScene)
            best = max(range(len(pi)), key=lambda i: (pi[i][key] or 0.0, -i))
            score = pi[best][key] or 0.0
            if expect:
                positives.append((score, pi[best]["id"] in expect))
            else:
                negatives.append(score)
        total = len(positives) + len(negatives)
        best = (0.0, None)
        for t in sorted({s for s, _ in positives} | set(negatives)) + [float("inf")]:
            right = sum(1 for s, ok in positives if s >= t and ok) + sum(1 for s in negatives if s < t)
            best = max(best, (100.0 * right / total, t))
        rank1 = 100.0 * sum(ok for _, ok in positives) / max(len(positives), 1)
        print(f"{name}: rank-1 {rank1:.1f} % of {len(positives)} positives; best threshold "
              f"{best[1]:.6g} gives P_overall {best[0]:.1f} ({total} tests)")


if __name__ == "__main__":
    main()
