#!/usr/bin/env python3
"""Every relative link and every repository path a Markdown page names resolves.

    scripts/check-doc-links.py [FILE.md ...]     (default: every tracked .md file)

Checks Markdown links `[text](path)` against the page's folder, and backticked or command
paths that start at the repository root (`experiments/…`, `docs/…`, `scripts/…`, `models/…`,
`deploy/…`) against the root. Prints each broken one as FILE:LINE: PATH and exits 1 if any.
"""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LINK = re.compile(r"\]\(([^)\s]+)\)")
ROOTED = re.compile(r"(?<![\w./$-])((?:experiments|docs|scripts|models|deploy)/[\w./@-]*[\w@-])")
# A backticked relative path with a folder in it (`results/moves.md`, `../other/README.md`).
RELATIVE = re.compile(r"`((?:\.\./|[\w@-]+/)[\w./@-]*\.(?:md|svg|csv|sh|py|json))`")
# Paths that are made, not stored (build outputs) or placeholders in capitals.
MADE = ("deploy/dist", "out/")


def targets(line):
    for m in LINK.finditer(line):
        t = m.group(1).split("#")[0]
        if t and not re.match(r"^[a-z]+:", t):
            yield "link", t
    for m in ROOTED.finditer(line):
        yield "rooted", m.group(1)
    for m in RELATIVE.finditer(line):
        if not ROOTED.fullmatch(m.group(1)):
            yield "link", m.group(1)


def exists(path):
    # A checkpoint or model stem names NAME.json + NAME.safetensors.
    return path.exists() or path.with_name(path.name + ".json").exists()


def main():
    files = [Path(f) for f in sys.argv[1:]] or [
        ROOT / f for f in subprocess.run(["git", "ls-files", "*.md"], cwd=ROOT,
                                         capture_output=True, text=True, check=True).stdout.split()]
    broken = 0
    for f in files:
        for n, line in enumerate(f.read_text().splitlines(), 1):
            for kind, t in targets(line):
                base = f.parent if kind == "link" else ROOT
                if "*" in t or "{" in t or re.search(r"[A-Z]{3,}", t) or t.startswith(MADE):
                    continue
                if not exists(base / t):
                    print(f"{f.relative_to(ROOT)}:{n}: {t}")
                    broken += 1
    sys.exit(1 if broken else 0)


if __name__ == "__main__":
    main()
