#!/usr/bin/env python3
"""The library's layers: no header or source of a layer includes one of a layer above it.

The layers, bottom up: spatial algebra, model, workspace and kernels, algorithms; regressors;
learning; identification and control; io; sim. Each rule below names what a folder of
include/ardl/ and src/ must not include (a `#include "..."` naming ardl/<folder>/ or
../<folder>/). Prints every offending line and exits 1 if there is one.
"""
import pathlib
import re
import sys

BASE = ["spatial", "model", "core", "kernels", "workspace", "algorithms"]
ABOVE_ALGORITHMS = ["regressors", "identification", "control", "learning", "io", "sim"]
FORBIDDEN = {folder: ABOVE_ALGORITHMS for folder in BASE}
FORBIDDEN["regressors"] = ["identification", "control", "learning", "io", "sim"]
FORBIDDEN["learning"] = ["identification", "control", "io", "sim"]
FORBIDDEN["identification"] = ["control", "sim"]
FORBIDDEN["control"] = ["identification", "sim"]
FORBIDDEN["io"] = ["sim"]

INCLUDE = re.compile(r'^\s*#\s*include\s+"(?:ardl/|\.\./)([a-z_]+)/')


def offences(root):
    found = []
    for folder, forbidden in FORBIDDEN.items():
        for top in (root / "include" / "ardl" / folder, root / "src" / folder):
            for path in sorted(top.glob("*.[ch]pp")) if top.is_dir() else []:
                for number, line in enumerate(path.read_text().splitlines(), 1):
                    m = INCLUDE.match(line)
                    if m and m.group(1) in forbidden:
                        found.append(f"{path.relative_to(root)}:{number}: {folder} includes "
                                     f"{m.group(1)}: {line.strip()}")
    return found


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    if not (root / "include" / "ardl").is_dir():
        print(f"check_layers: {root} has no include/ardl", file=sys.stderr)
        return 2
    found = offences(root)
    for line in found:
        print(line)
    print(f"check_layers: {len(found)} include(s) against the layers")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
