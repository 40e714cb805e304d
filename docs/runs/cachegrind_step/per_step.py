"""Per particle-step counts of each function from two cachegrind runs of S1 and S2 steps:
(counts(S2) − counts(S1)) / ((S2 − S1)·N), the setup of both runs cancelling.

    python3 per_step.py CG_S1.out CG_S2.out N STEPS_BETWEEN D1 LL > per_step_N.md
"""
import sys
from collections import defaultdict


def per_function(path):
    events, totals, fn = None, defaultdict(lambda: None), None
    for line in open(path, encoding="utf-8", errors="replace"):
        if line.startswith("events:"):
            events = line.split()[1:]
        elif line.startswith("fn="):
            fn = line[3:].strip()
        elif line[:1].isdigit() and fn is not None:
            counts = [int(x) for x in line.split()[1:]]
            counts += [0] * (len(events) - len(counts))
            t = totals[fn]
            totals[fn] = counts if t is None else [a + b for a, b in zip(t, counts)]
    return events, totals


def main():
    a_path, b_path, n, steps = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    d1_cache, ll_cache = sys.argv[5], sys.argv[6]  # size,ways,line
    events, a = per_function(a_path)
    _, b = per_function(b_path)
    diff = {}
    for fn, counts in b.items():
        before = a.get(fn) or [0] * len(events)
        diff[fn] = [(x - y) / (steps * n) for x, y in zip(counts, before)]
    total = [sum(d[k] for d in diff.values()) for k in range(len(events))]
    col = {e: k for k, e in enumerate(events)}
    show = ["Ir", "Dr", "D1mr", "DLmr", "Dw", "D1mw", "DLmw"]
    cache = lambda c: f"{int(c.split(',')[0]) // 1024} kB {c.split(',')[1]}-way"
    print(f"Per particle-step, N = {n}, over {steps} steps (cachegrind, D1 {cache(d1_cache)}, LL {cache(ll_cache)})\n")
    print("| function | " + " | ".join(show) + " | share of D1 misses | share of LL misses |")
    print("|---|" + "---|" * (len(show) + 2))
    d1 = lambda d: d[col["D1mr"]] + d[col["D1mw"]]
    ll = lambda d: d[col["DLmr"]] + d[col["DLmw"]]
    rows = sorted(diff.items(), key=lambda kv: -(d1(kv[1]) + 10 * ll(kv[1])))
    for fn, d in rows[:14]:
        if d1(d) <= 0 and d[col["Ir"]] <= 0:
            continue
        name = fn if len(fn) < 70 else fn[:67] + "..."
        print(f"| `{name}` | " + " | ".join(f"{d[col[e]]:.2f}" for e in show) +
              f" | {100 * d1(d) / max(d1(total), 1e-30):.0f} % | {100 * ll(d) / max(ll(total), 1e-30):.0f} % |")
    print("| **all** | " + " | ".join(f"**{total[col[e]]:.2f}**" for e in show) + " | 100 % | 100 % |")


if __name__ == "__main__":
    main()
