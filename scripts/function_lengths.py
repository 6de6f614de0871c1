#!/usr/bin/env python3
"""Function lengths of the C++ sources, measured with Universal Ctags.

Usage: scripts/function_lengths.py [DIR ...] [--top N] [--max LINES]

A function's length is its line count from the signature's line to the
closing brace's (ctags' `line` and `end` fields). Lambdas and local classes'
member functions are part of the function around them and are not counted
on their own. With --max, exits 1 when a function is longer (a CI check).
"""
import argparse
import os
import statistics
import subprocess
import sys


def functions(paths):
    cmd = ["ctags", "-R", "--languages=C++", "--c++-kinds=f", "--fields=+neS", "-o", "-"] + paths
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        parts = line.split("\t")
        fields = dict(p.split(":", 1) for p in parts[3:] if ":" in p)
        if parts[0].startswith("__anon") or fields.get("function"):
            continue  # a lambda, or a function inside a function
        if "line" in fields and "end" in fields:
            yield parts[1], parts[0], int(fields["line"]), int(fields["end"]) - int(fields["line"]) + 1


def percentile(values, p):
    values = sorted(values)
    return values[min(len(values) - 1, int(p * len(values)))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dirs", nargs="*", default=["kernel", "robust", "algorithms", "tools"])
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("--max", type=int, default=0)
    a = ap.parse_args()
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    os.chdir(root)
    fs = list(functions(a.dirs))
    if not fs:
        sys.exit("no function found in " + " ".join(a.dirs))
    lengths = [f[3] for f in fs]
    print(f"{len(fs)} functions in {' '.join(a.dirs)}: median {statistics.median(lengths):g} lines, "
          f"p90 {percentile(lengths, 0.9)}, longest {max(lengths)}, over 40: {sum(n > 40 for n in lengths)}, "
          f"over 100: {sum(n > 100 for n in lengths)}")
    for path, name, line, n in sorted(fs, key=lambda f: -f[3])[: a.top]:
        print(f"  {n:4d}  {name}  {path}:{line}")
    if a.max and max(lengths) > a.max:
        sys.exit(f"a function is longer than {a.max} lines")


if __name__ == "__main__":
    main()
