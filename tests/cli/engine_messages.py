#!/usr/bin/env python3
"""The engine knows no command line: no string literal in engine/ names a
command-line flag ("--something"), so no engine message or file it writes
tells a user to pass one. The programs add their own hints."""
import os
import re
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
LITERAL = re.compile(r'"(?:[^"\\\n]|\\.)*"')
FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]+")
problems = []
files = 0
for folder, _, names in os.walk(os.path.join(ROOT, "engine")):
    for name in sorted(names):
        if not name.endswith((".cpp", ".h")):
            continue
        files += 1
        path = os.path.join(folder, name)
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                if line.strip().startswith("//"):  # a comment may name a flag
                    continue
                for literal in LITERAL.findall(line):
                    for flag in FLAG.findall(literal):
                        problems.append(f"{os.path.relpath(path, ROOT)}:{number}: names the flag {flag}: {literal}")
for p in problems:
    print(p)
print(f"engine_messages: {files} engine sources, {len(problems)} string(s) naming a command-line flag")
sys.exit(1 if problems else 0)
