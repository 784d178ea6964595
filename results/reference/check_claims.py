#!/usr/bin/python3
"""Independent check of results/reference/claims.yaml against the committed reference sweeps.

For each claim: select the rows of results/reference/<sweep>/summary.csv whose columns equal every
`where` value (numerically when both parse as numbers, else as strings); the selected rows may then
differ only in `seed` among the parameter columns (seed, grove.*, platform.*, sensors.*,
pipeline.*). Per row the value is `metric`, or metric / versus (combine: ratio) or metric − versus
(combine: difference), its magnitude with `absolute: true`; empty, null or non-finite values are
left out. One value: itself, no
interval; several: mean ± t(0.975, n−1)·s/√n. `scale` multiplies mean and half-width. Verdict:
interval entirely inside the test's region → reproduced, entirely outside → refuted, otherwise
inconclusive; nothing left to measure, or `not_measurable` → not measurable.

With `crowns: {name: folder, ...}` the sweeps of each crown structure lie in its folder beside
claims.yaml ("." for beside it); the first crown's are the claims' own, and each other crown that
has a claim's sweep adds a line for it, its id followed by "@" and the crown's name.

Usage: check_claims.py [claims.yaml]   (default: the claims.yaml beside this script)
Prints one line per claim: id, n, measure, half-width, verdict; exits 1 if the file is malformed.
Stdlib plus python3-yaml.
"""
import csv
import math
import os
import re
import sys

import yaml

# Student-t 97.5 % quantiles, df 1..30.
T975 = [12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836, 2.446911851,
        2.364624252, 2.306004135, 2.262157163, 2.228138852, 2.200985160, 2.178812830,
        2.160368656, 2.144786688, 2.131449546, 2.119905299, 2.109815578, 2.100922040,
        2.093024054, 2.085963447, 2.079613845, 2.073873068, 2.068657610, 2.063898562,
        2.059538553, 2.055529439, 2.051830516, 2.048407142, 2.045229642, 2.042272456]

PARAM_PREFIXES = ("grove.", "platform.", "sensors.", "pipeline.", "scan.")
KEYS = {"id", "chapter", "published_in", "claim", "quote", "published", "published_value", "unit",
        "sweep", "where", "metric", "versus", "combine", "absolute", "scale", "test", "test_reason",
        "conditions", "not_measurable"}


def t975(df):
    if df < 1:
        return float("nan")
    if df <= 30:
        return T975[df - 1]
    return 1.959963985 + 2.4 / df  # close enough past the table (not used by the reference sweeps)


def as_number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def equal(cell, wanted):
    a, b = as_number(cell), as_number(wanted if not isinstance(wanted, bool) else None)
    if a is not None and b is not None:
        return a == b
    return str(cell).strip() == str(wanted).strip()


def is_param(column):
    return column == "seed" or column.startswith(PARAM_PREFIXES)


def region_of(test):
    if not isinstance(test, dict) or len(test) != 1:
        raise ValueError("test must be one of {at_least: x}, {at_most: x}, {within: [lo, hi]}")
    (kind, arg), = test.items()
    if kind == "at_least":
        return float(arg), math.inf
    if kind == "at_most":
        return -math.inf, float(arg)
    if kind == "within":
        lo, hi = float(arg[0]), float(arg[1])
        if not lo <= hi:
            raise ValueError("within: lo > hi")
        return lo, hi
    raise ValueError("unknown test " + kind)


def verdict(lo_m, hi_m, region):
    lo, hi = region
    if lo_m >= lo and hi_m <= hi:
        return "reproduced"
    if hi_m < lo or lo_m > hi:
        return "refuted"
    return "inconclusive"


def lint(claim, problems):
    cid = claim.get("id", "?")
    for key in claim:
        if key not in KEYS:
            problems.append(f"{cid}: unknown key {key}")
    for key in ("id", "chapter", "published_in", "claim", "quote", "published", "unit"):
        if key not in claim:
            problems.append(f"{cid}: missing {key}")
    if not re.fullmatch(r"[a-z0-9-]+", str(cid)):
        problems.append(f"{cid}: id not [a-z0-9-]")
    if len(str(claim.get("quote", ""))) > 300:
        problems.append(f"{cid}: quote longer than 300 characters ({len(claim['quote'])})")
    pv = claim.get("published_value")
    if pv is not None:
        text = f"{claim.get('quote', '')} {claim.get('published', '')}"
        if f"{pv:g}" not in text and str(pv) not in text:
            problems.append(f"{cid}: published_value {pv} not in quote or published")
    if "not_measurable" in claim:
        return
    for key in ("sweep", "where", "metric", "test", "test_reason", "conditions"):
        if key not in claim:
            problems.append(f"{cid}: missing {key}")
    if "versus" in claim and claim.get("combine") not in ("ratio", "difference"):
        problems.append(f"{cid}: versus without combine: ratio | difference")
    if "combine" in claim and "versus" not in claim:
        problems.append(f"{cid}: combine without versus")


def measure(claim, root):
    """(n, mean, half_width, verdict) for one claim."""
    if "not_measurable" in claim:
        return 0, None, None, "not measurable"
    path = os.path.join(root, claim["sweep"], "summary.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    where = claim.get("where") or {}
    header = rows[0].keys() if rows else []
    for key in where:
        if key not in header:
            raise ValueError(f"{claim['id']}: where key {key} is not a column of {path}")
    chosen = [r for r in rows if r.get("status", "done") == "done" and all(equal(r[k], v) for k, v in where.items())]
    if not chosen:
        raise ValueError(f"{claim['id']}: where selects no row of {path}")
    for col in header:
        if col != "seed" and is_param(col) and len({r[col] for r in chosen}) > 1:
            raise ValueError(f"{claim['id']}: selected rows differ in {col} (add it to where)")
    metric, versus, combine = claim["metric"], claim.get("versus"), claim.get("combine")
    if metric not in header or (versus and versus not in header):
        return 0, None, None, "not measurable"
    values = []
    for r in chosen:
        a = as_number(r[metric])
        if a is None:
            continue
        if versus:
            b = as_number(r[versus])
            if b is None:
                continue
            if combine == "ratio":
                if b == 0:
                    continue
                a = a / b
            else:
                a = a - b
        if claim.get("absolute") is True:
            a = abs(a)
        if math.isfinite(a):
            values.append(a)
    n = len(values)
    if n == 0:
        return 0, None, None, "not measurable"
    scale = float(claim.get("scale", 1))
    mean = sum(values) / n
    if n > 1:
        sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
        half = t975(n - 1) * sd / math.sqrt(n)
    else:
        half = 0.0
    mean, half = mean * scale, half * abs(scale)
    return n, mean, half, verdict(mean - half, mean + half, region_of(claim["test"]))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "claims.yaml")
    root = os.path.dirname(os.path.abspath(path))
    with open(path) as f:
        doc = yaml.safe_load(f)
    claims = doc.get("claims") if isinstance(doc, dict) else None
    if not isinstance(claims, list) or not claims:
        print("claims.yaml: no claims list", file=sys.stderr)
        return 1
    problems, seen = [], set()
    for c in claims:
        if not isinstance(c, dict):
            problems.append(f"a claim that is not a map: {c!r}")
            continue
        lint(c, problems)
        if c.get("id") in seen:
            problems.append(f"{c.get('id')}: duplicate id")
        seen.add(c.get("id"))
    chapters = {c.get("chapter") for c in claims if isinstance(c, dict)}
    for ch in range(5, 10):
        if ch not in chapters:
            problems.append(f"no claim for chapter {ch}")
    crowns = doc.get("crowns") or {}
    if not isinstance(crowns, dict):
        problems.append("crowns: expected a map of crown: folder")
        crowns = {}
    folders = [(name, os.path.join(root, str(folder))) for name, folder in crowns.items()] or [("", root)]
    counts = {}
    print(f"{'id':44} {'n':>2} {'measure':>12} {'±95%':>10}  verdict")
    for c in claims:
        if not isinstance(c, dict):
            continue
        for k, (crown, folder) in enumerate(folders):
            if k > 0 and ("not_measurable" in c or
                          not os.path.isfile(os.path.join(folder, c.get("sweep", ""), "summary.csv"))):
                continue  # not run on this crown yet
            try:
                n, mean, half, v = measure(c, folder)
            except (OSError, ValueError, KeyError) as e:
                problems.append(str(e))
                continue
            if k == 0:
                counts[v] = counts.get(v, 0) + 1
            m = "—" if mean is None else f"{mean:.4g}"
            h = "—" if half is None else ("" if n == 1 else f"{half:.3g}")
            name = c['id'] + (f"@{crown}" if k > 0 else "")
            print(f"{name:44} {n:>2} {m:>12} {h:>10}  {v}")
    print(", ".join(f"{k}: {counts[k]}" for k in
                    ("reproduced", "refuted", "inconclusive", "not measurable") if k in counts))
    for p in problems:
        print("problem: " + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
