#!/usr/bin/env python3
"""Writes every ```cpp and ```python block of the given Markdown files into OUT_DIR (NAME_K.cpp,
NAME_py_K.py) and prints "cpp NAME_K" or "python NAME_py_K", one a line. Every C++ block must be a
whole program (it has `int main`), every Python block a whole script: the README and docs promise
that what a user copies compiles and runs."""
import pathlib
import re
import sys

out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)


def write(target, code):
    if not target.exists() or target.read_text() != code:
        target.write_text(code)


for md in sys.argv[2:]:
    path = pathlib.Path(md)
    text = path.read_text()
    for k, code in enumerate(re.findall(r"^```cpp\n(.*?)^```", text, re.S | re.M)):
        if "int main" not in code:
            sys.exit(f"{md}: C++ block {k + 1} is not a whole program (no int main)")
        name = f"{path.stem.lower()}_{k + 1}"
        write(out / f"{name}.cpp", code)
        print(f"cpp {name}")
    for k, code in enumerate(re.findall(r"^```python\n(.*?)^```", text, re.S | re.M)):
        if "import ardl" not in code:
            sys.exit(f"{md}: Python block {k + 1} is not a whole script (no import ardl)")
        name = f"{path.stem.lower()}_py_{k + 1}"
        write(out / f"{name}.py", code)
        print(f"python {name}")
