#!/usr/bin/env python3
"""Writes every ```cpp block of the given Markdown files into OUT_DIR as NAME_K.cpp and prints
the written names, one a line. Every block must be a whole program (it has `int main`): the
README and docs promise that what a user copies compiles and runs."""
import pathlib
import re
import sys

out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
for md in sys.argv[2:]:
    path = pathlib.Path(md)
    blocks = re.findall(r"^```cpp\n(.*?)^```", path.read_text(), re.S | re.M)
    for k, code in enumerate(blocks):
        if "int main" not in code:
            sys.exit(f"{md}: C++ block {k + 1} is not a whole program (no int main)")
        name = f"{path.stem.lower()}_{k + 1}"
        target = out / f"{name}.cpp"
        if not target.exists() or target.read_text() != code:
            target.write_text(code)
        print(name)
