#!/usr/bin/env python3
"""Checks extract_snippets.py on a Markdown file written here: only ```cpp blocks become units,
each starting with a #line that names the README line of its first code line; cpp-nocompile,
other languages, indented fences and tildes are handled; a block dropped from the README is
removed from the output; an unterminated block is an error naming the file and line.

    extract_snippets_test.py EXTRACTOR WORK_DIR
"""
import os
import shutil
import subprocess
import sys

extractor, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
md = os.path.join(work, "README.md")
out = os.path.join(work, "out")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def run(text):
    with open(md, "w") as f:
        f.write(text)
    return subprocess.run([sys.executable, extractor, "--root", work, "--out", out, md],
                          capture_output=True, text=True)


doc = """# Title

```sh
echo not C++
```

```cpp
int compiled_one() { return 1; }
```

```cpp-nocompile
this is not C++ at all
```

- a list item with an indented block:

  ```cpp
  int compiled_two() { return 2; }
  ```

~~~cpp
int compiled_three() { return 3; }
~~~
"""
r = run(doc)
check(r.returncode == 0, f"extractor failed: {r.stderr}")
files = r.stdout.split()
check(len(files) == 3, f"expected 3 units, got {files}")
texts = [open(f).read() for f in files] if len(files) == 3 else []
if texts:
    check(texts[0] == f'#line 8 "{os.path.abspath(md)}"\nint compiled_one() {{ return 1; }}\n', repr(texts[0]))
    check(texts[1].startswith("#line 18 ") and "\nint compiled_two()" in texts[1], repr(texts[1]))
    check(texts[2].startswith("#line 22 ") and "compiled_three" in texts[2], repr(texts[2]))
    check(all("not C++" not in t for t in texts), "a non-cpp block was extracted")

# The same README without its first C++ block: that unit must disappear.
r = run(doc.replace("```cpp\nint compiled_one() { return 1; }\n```\n", ""))
check(r.returncode == 0, f"extractor failed: {r.stderr}")
check(len(r.stdout.split()) == 2, f"expected 2 units, got {r.stdout.split()}")
left = sorted(f for f in os.listdir(out) if f.endswith(".cpp"))
check(len(left) == 2, f"stale units left: {left}")

r = run("text\n\n```cpp\nint open_block;\n")
check(r.returncode != 0 and "README.md:3: unterminated" in (r.stderr + r.stdout), f"unterminated: {r.stderr}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
