#!/usr/bin/env python3
"""Extracts the C++ blocks of Markdown files into one translation unit each (tests/docs/README.md).

    extract_snippets.py --root SRC --out DIR FILE.md...

A block fenced with ```cpp is a complete translation unit; ```cpp-nocompile is not compiled.
Each unit starts with a #line directive, so a compile error names the README and its line.
Prints the paths written, one per line; a file is rewritten only when its text changes (no
needless rebuilds). Exits 1 on an unterminated block, naming the file and line.
"""
import argparse
import os
import re
import sys

FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})\s*([^`\s]*)")


def blocks(path):
    """Yields (first_code_line_number, info_word, code) for each fenced block of a Markdown file."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, fence, info = m.group(1), m.group(2), m.group(3)
        start = i + 1
        j = start
        while j < len(lines):
            close = lines[j].strip()
            if close.startswith(fence[0] * len(fence)) and close.strip(fence[0]) == "":
                break
            j += 1
        if j == len(lines):
            sys.exit(f"{path}:{i + 1}: unterminated code block")
        code = [l[len(indent):] if l.startswith(indent) else l for l in lines[start:j]]
        yield start + 1, info, "\n".join(code) + "\n"
        i = j + 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    written = []
    for md in sorted(a.files):
        rel = os.path.relpath(md, a.root)
        stem = re.sub(r"[^A-Za-z0-9]+", "_", rel).strip("_")
        for n, (line, info, code) in enumerate(blocks(md)):
            if info != "cpp":
                continue  # cpp-nocompile, other languages, plain blocks
            out = os.path.join(a.out, f"{stem}_{n}.cpp")
            text = f'#line {line} "{os.path.abspath(md)}"\n{code}'
            old = None
            if os.path.exists(out):
                with open(out, encoding="utf-8") as f:
                    old = f.read()
            if old != text:
                with open(out, "w", encoding="utf-8") as f:
                    f.write(text)
            written.append(out)
    # A block removed from a README must not stay compiled from an earlier run.
    for f in os.listdir(a.out):
        p = os.path.join(a.out, f)
        if f.endswith(".cpp") and p not in written:
            os.remove(p)
    print("\n".join(written))


if __name__ == "__main__":
    main()
