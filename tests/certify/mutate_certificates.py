#!/usr/bin/env python3
"""Mutation test of the certificate checker: every committed certificate given, edited one value or
one structure at a time, must be answered by `cubemono check-certificate` with exit 1 (a claim
fails) or 2 (malformed), never 0, never a crash (a signal or another status) and never a hang.

Edits of a leaf value: integers +1, -1, 0, -1, 2^31, 2^32 + v, 2^63, 2^64 + 1, -2^63; strings: one
digit changed, a character appended, emptied; booleans flipped; numbers scaled. Structural edits:
each object field deleted, each array shortened by its last entry or emptied, a value replaced by
each wrong type. Edits that leave the value equal (0 -> 0) are not made; fields whose schema marks
them as prose for the reader (read by no check), the few edits that make another claim that holds
and that the checker verifies (OTHER_TRUE), and floating values moved by less than 1e-12 relative (below any tolerance a
numerical check states) are reported apart and not required to fail.

The edits of small certificates are all made; of a large one, a seeded sample of --sample leaf edits
and as many structural ones (--all makes every edit: some 10^5 runs for lattice.json alone).

Usage: mutate_certificates.py CUBEMONO PATH... [--sample N] [--all] [--jobs J] [--timeout S]
(a PATH that is a folder stands for its *.json files).
Exit status 0 when every edit was answered, 1 otherwise (the failures are listed).
"""
import argparse
import collections
import concurrent.futures
import copy
import json
import os
import random
import subprocess
import sys
import tempfile

# Schema descriptions of fields that no check reads (prose) or that the recheck replaces by its own
# run (a solver's report of itself).
ASIDE = ("prose for the reader; not read by the checker",
         "reported by the generating solver; not compared by the recheck, which makes its own run")

# Edits that change a value into another claim that holds, so PASS is the right answer: the range
# of the periodicity certificate's direct check, which the checker re-runs over the range stated
# (the law holds for every M, so any range within the schema's bound is a true claim).
OTHER_TRUE = {("periodicity", "/data/direct_check_Mmax")}


def other_true_decimal(kind, where, old, new):
    """An edit of a lowest-Landau-level certificate's decimal claim that leaves another true and
    tight claim, which the checker verifies against its own proof and may accept: a label radius
    within a factor of 10 (the checker accepts any radius between its own and 10^6 times it), an
    energy, mean, gap or width endpoint within 3 units of its digit (core/lll_rule.h)."""
    if kind != "lowest_landau_level" or not isinstance(old, str) or not isinstance(new, str):
        return False
    try:
        a, b = float(old), float(new)
    except ValueError:
        return False
    if where.endswith("/label_radius"):
        return a > 0 and a / 10 <= b <= a * 10
    digits = 9 if ("/energy/" in where or "/mean/" in where) else 6
    return abs(a - b) <= 3 * 10.0 ** (len(str(int(max(abs(a), 1.0)))) - digits)


def leaves(x, path=()):
    if isinstance(x, dict):
        for k, v in x.items():
            yield from leaves(v, path + (k,))
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from leaves(v, path + (i,))
    else:
        yield path, x


def containers(x, path=()):
    if isinstance(x, (dict, list)):
        yield path, x
        for k, v in (x.items() if isinstance(x, dict) else enumerate(x)):
            yield from containers(v, path + (k,))


def schema_at(schema, root, path):
    """The schema that describes the value at `path` (None if the schema does not reach it)."""
    s = schema
    for key in path:
        while "$ref" in s:
            s = root["$defs"][s["$ref"].split("/")[-1]]
        if isinstance(key, int):
            s = s.get("items")
        else:
            props = s.get("properties", {})
            s = props.get(key, s.get("additionalProperties") if isinstance(s.get("additionalProperties"), dict) else None)
        if s is None:
            return None
    while "$ref" in s:
        s = root["$defs"][s["$ref"].split("/")[-1]]
    return s


def value_edits(v):
    if isinstance(v, bool):
        return [not v]
    if isinstance(v, int):
        return [v + 1, v - 1, 0, -1, 2**31, 2**32 + v, 2**63, 2**64 + 1, -(2**63)]
    if isinstance(v, float):
        return [v * 1.5 + 1.0, -v - 1.0]
    if isinstance(v, str):
        out = [v + "x", ""]
        for i, ch in enumerate(v):
            if ch.isdigit():
                out.append(v[:i] + str((int(ch) + 1) % 10) + v[i + 1:])
                break
        return out
    if v is None:
        return [0]
    return []


WRONG_TYPES = [None, "s", 1.5, [], {}]


def within_tolerance(old, new):
    """A floating value moved by less than any tolerance a numerical check can state (1e-12 relative
    to 1 + |old|): such an edit is not required to fail."""
    def as_float(v):
        if isinstance(v, bool) or not isinstance(v, (int, float, str)):
            return None
        try:
            return float(v)
        except ValueError:
            return None
    a, b = as_float(old), as_float(new)
    if a is None or b is None or isinstance(old, int):
        return False
    return abs(a - b) <= 1e-12 * (1 + abs(a))


def set_at(doc, path, value):
    x = doc
    for k in path[:-1]:
        x = x[k]
    x[path[-1]] = value


def get_at(doc, path):
    x = doc
    for k in path:
        x = x[k]
    return x


def edits_of(doc, sample, rng, everything):
    """(description, edited document, changes a claimed value) for every edit of doc."""
    leaf_edits, structural = [], []
    for path, v in leaves(doc):
        for e in value_edits(v):
            if e != v or type(e) is not type(v):
                leaf_edits.append((path, "set", e))
    for path, c in containers(doc):
        if isinstance(c, dict):
            for k in c:
                structural.append((path + (k,), "delete", None))
        elif c:
            structural.append((path, "shorten", None))
            structural.append((path, "empty", None))
        if path:
            for w in WRONG_TYPES:
                structural.append((path, "set", w))
    if not everything and len(leaf_edits) > sample:
        leaf_edits = rng.sample(leaf_edits, sample)
    if not everything and len(structural) > sample:
        structural = rng.sample(structural, sample)
    for path, op, value in leaf_edits + structural:
        d = copy.deepcopy(doc)
        if op == "set":
            set_at(d, path, value)
        elif op == "delete":
            del get_at(d, path[:-1])[path[-1]]
        elif op == "shorten":
            get_at(d, path).pop()
        else:
            get_at(d, path).clear()
        # A JSON pointer (RFC 6901): irrep names such as G3/2 hold a "/", written ~1.
        yield "/" + "/".join(str(k).replace("~", "~0").replace("/", "~1") for k in path), op, value, d


def run_one(binary, text, timeout):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        f.write(text)
        name = f.name
    try:
        r = subprocess.run([binary, "check-certificate", name], capture_output=True, timeout=timeout)
        return r.returncode
    except subprocess.TimeoutExpired:
        return "hang"
    finally:
        os.unlink(name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("binary")
    ap.add_argument("paths", nargs="+", help="certificate files, or folders whose *.json files are taken")
    ap.add_argument("--sample", type=int, default=250, help="leaf and structural edits per large certificate")
    ap.add_argument("--all", action="store_true", help="every edit of every certificate")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds before an edit counts as a hang")
    ap.add_argument("--seed", type=int, default=13)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    files = []
    for p in args.paths:
        if os.path.isdir(p):
            files += sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith(".json"))
        else:
            files.append(p)
    schemas = {}
    tally = collections.Counter()
    failures = []
    for f in files:
        doc = json.load(open(f))
        kind = doc["kind"]
        if kind not in schemas:
            out = subprocess.run([args.binary, "check-certificate", "--schema", kind], capture_output=True, text=True, check=True)
            schemas[kind] = json.loads(out.stdout)
        jobs = []
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            for where, op, value, d in edits_of(doc, args.sample, rng, args.all):
                path = tuple(int(p) if p.isdigit() else p.replace("~1", "/").replace("~0", "~") for p in where[1:].split("/") if p)
                s = schema_at(schemas[kind], schemas[kind], path) if op == "set" else None
                described = s.get("description") if s is not None else None
                prose = {ASIDE[0]: "prose ", ASIDE[1]: "reported "}.get(described, "")
                weaker = (kind, where) in OTHER_TRUE and op == "set" and isinstance(value, int) and 0 <= value <= 100000
                weaker = weaker or (op == "set" and other_true_decimal(kind, where, get_at(doc, path), value))
                close = op == "set" and path and within_tolerance(get_at(doc, path), value)
                aside = "other true claim " if weaker else prose if prose else "within tolerance " if close else ""
                jobs.append((where, op, value, aside, pool.submit(run_one, args.binary, json.dumps(d), args.timeout)))
            counts = collections.Counter()
            for where, op, value, aside, fut in jobs:
                rc = fut.result()
                answer = {0: "PASS", 1: "exit 1", 2: "exit 2"}.get(rc, "hang" if rc == "hang" else "crash (%s)" % rc)
                key = aside + answer
                counts[key] += 1
                tally[key] += 1
                if answer in ("exit 1", "exit 2") or (aside and answer == "PASS"):
                    continue
                failures.append("%s %s %s %s: %s" % (f, where, op, json.dumps(value)[:40], answer))
        print("%-26s %5d edits: %s" % (os.path.relpath(f, os.path.commonpath(files) if len(files) > 1 else os.path.dirname(f)), len(jobs), ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    total = sum(tally.values())
    print("all: %d edits: %s" % (total, ", ".join("%s %d" % kv for kv in sorted(tally.items()))))
    for line in failures[:40]:
        print("  NOT ANSWERED:", line)
    if failures:
        print("%d edits passed, crashed or hung" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
