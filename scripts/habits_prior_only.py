#!/usr/bin/python3
"""Diagnostic variant of a learned scenario (scripts/reproduce-habits.sh): its
transitions replaced by the matrix without preferences (P(b | a) proportional
to one weight x_b per destination) whose stationary distribution is the
learned matrix's, pi. The search's prior stays the learned one; which
destination people prefer next from where is gone. x comes from Sinkhorn
scaling of the all-ones matrix (zero diagonal) to row and column sums pi:
F_ab = x_a x_b, P(b | a) = F_ab / pi_a, so sum_a pi_a P(b | a) = pi_b. Together with the
balanced transitions (the learned preferences under a uniform prior) it tells
which of the two a slower search comes from (docs/habits.md).

Reads the scenario with yaml.safe_load; writes the `transitions:` block as
`foresight learn-habits` writes it (one flow map per destination) and copies
every other line as it is.
"""
import argparse

import yaml


def read_transitions(text):
    doc = yaml.safe_load(text)
    names = [d["name"] for d in doc.get("destinations") or []]
    rows = {a: {b: float(q) for b, q in row.items()} for a, row in (doc.get("transitions") or {}).items()}
    if not names or set(rows) != set(names):
        raise SystemExit("habits_prior_only.py: no transitions block for every destination")
    return names, [[rows[a].get(b, 0.0) for b in names] for a in names]


def stationary(p, sweeps=20000):
    d = len(p)
    pi = [1.0 / d] * d
    for _ in range(sweeps):  # lazy power iteration: converges for periodic chains too
        pi = [0.5 * pi[j] + 0.5 * sum(pi[i] * p[i][j] for i in range(d)) for j in range(d)]
    return pi


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("input")
    ap.add_argument("output")
    args = ap.parse_args()
    with open(args.input) as f:
        text = f.read()
    names, p = read_transitions(text)
    lines = text.splitlines()
    pi = stationary(p)
    d = len(names)
    f = [[0.0 if a == b else 1.0 for b in range(d)] for a in range(d)]
    for _ in range(20000):
        for a in range(d):
            r = sum(f[a])
            f[a] = [v * pi[a] / r for v in f[a]]
        for b in range(d):
            c = sum(f[a][b] for a in range(d))
            for a in range(d):
                f[a][b] *= pi[b] / c
    prior_only = [[v / sum(row) for v in row] for row in f]
    out, skip = [], False
    for line in lines:
        if line.startswith("transitions:"):
            out.append(line)
            for i, name in enumerate(names):
                others = [j for j in range(len(names)) if j != i]
                probs = [round(prior_only[i][j], 6) for j in others]
                probs[-1] = round(1.0 - sum(probs[:-1]), 6)
                out.append(f"  {name}: {{" + ", ".join(f"{names[j]}: {q:.6f}" for j, q in zip(others, probs)) + "}")
            skip = True
            continue
        if skip and line[:1].strip():  # the next top-level key
            skip = False
        if not skip:
            out.append(line)
    with open(args.output, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
