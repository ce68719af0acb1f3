#!/usr/bin/env python3
"""The documentation holds together: every relative link and image in README.md,
ARCHITECTURE.md and docs/ resolves (a file, and the heading its #anchor names),
every `docs/...` path the pages name exists, every docs/ page is reached from
the README, and the README stays short (at most 250 lines).

Usage: doc_links.py SOURCE_DIR"""
import os
import re
import sys

root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
pages = ["README.md", "ARCHITECTURE.md"]
for d, _, files in os.walk(os.path.join(root, "docs")):
    pages += [os.path.relpath(os.path.join(d, f), root) for f in sorted(files) if f.endswith(".md")]

def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to dashes."""
    h = re.sub(r"[`*_]", "", heading.strip().lower())
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")

def anchors(path):
    out, fence = set(), False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            fence = not fence
        m = re.match(r"^(#+) (.*)", line)
        if m and not fence:
            out.add(slug(m.group(2)))
    return out

problems, checked, linked = [], 0, set()
for page in pages:
    text = open(os.path.join(root, page), encoding="utf-8").read()
    # Code blocks (indented or fenced) show commands, not links.
    prose = re.sub(r"```.*?```", "", text, flags=re.S)
    prose = "\n".join(l for l in prose.split("\n") if not l.startswith("    "))
    for m in re.finditer(r"\]\(([^)\s]+)\)", prose):
        target = m.group(1)
        if re.match(r"^[a-z]+:", target):
            continue
        path, _, frag = target.partition("#")
        full = os.path.normpath(os.path.join(root, os.path.dirname(page), path)) if path else os.path.join(root, page)
        checked += 1
        if not os.path.exists(full):
            problems.append(f"{page}: link to {target}: no such file {os.path.relpath(full, root)}")
            continue
        linked.add(os.path.relpath(full, root))
        if frag and full.endswith(".md") and frag not in anchors(full):
            problems.append(f"{page}: link to {target}: {os.path.relpath(full, root)} has no heading #{frag}")
    for m in re.finditer(r"(?<![\w./-])(docs/[\w./-]*\w)", text):
        checked += 1
        if not os.path.exists(os.path.join(root, m.group(1))):
            problems.append(f"{page}: names {m.group(1)}, which does not exist")

readme_lines = open(os.path.join(root, "README.md"), encoding="utf-8").read().count("\n")
if readme_lines > 250:
    problems.append(f"README.md is {readme_lines} lines (at most 250: the rest belongs in docs/)")
# Every page is reached: from the README, or from a page the README reaches.
reached, frontier = set(), ["README.md"]
while frontier:
    page = frontier.pop()
    if page in reached:
        continue
    reached.add(page)
    text = open(os.path.join(root, page), encoding="utf-8").read()
    for m in re.finditer(r"\]\(([^)#\s]+)(#[^)]*)?\)", text):
        p = os.path.relpath(os.path.normpath(os.path.join(root, os.path.dirname(page), m.group(1))), root)
        if p.endswith(".md") and os.path.exists(os.path.join(root, p)):
            frontier.append(p)
for page in pages:
    if page not in reached:
        problems.append(f"{page}: no link from the README reaches it")

for p in problems:
    print(p)
print(f"{len(pages)} pages, {checked} links and paths checked, {len(problems)} problems")
sys.exit(1 if problems or checked < 20 else 0)
