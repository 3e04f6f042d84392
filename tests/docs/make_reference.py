#!/usr/bin/env python3
"""Rewrites the `--help` blocks of the command reference (docs/reference/*.md).

A block is everything between the marker lines

    <!-- help: dodgebench <command> [<subcommand>] -->
    <!-- end help -->

and becomes a fenced `text` block holding `dodgebench <command> [<subcommand>] --help`, exactly as
the tool prints it (each line's trailing spaces and the trailing empty lines dropped). The prose
around the blocks is left as it is. tests/docs/check_docs.py (the ctest `Docs.*` tests) checks
that every block equals the tool's current output.

Usage: make_reference.py [--tool build/bin/dodgebench] [--root REPO] [FILE.md ...]
(default: every .md file in docs/reference/). Standard library only.
"""

import argparse
import concurrent.futures
import os
import re
import subprocess
import sys

BEGIN = re.compile(r"^<!-- help: dodgebench((?: [A-Za-z0-9][A-Za-z0-9_-]*)*) -->\s*$")
END = re.compile(r"^<!-- end help -->\s*$")

_help_cache = {}


def help_text(tool, command):
    """`dodgebench COMMAND... --help`, with argv[0] set to `dodgebench` so that the usage line does
    not depend on where the tool lies. `command` is a tuple of words. Returns (status, text)."""
    key = (tool, tuple(command))
    if key not in _help_cache:
        env = dict(os.environ, LC_ALL="C")
        proc = subprocess.run(["dodgebench", *command, "--help"], executable=tool,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env,
                              universal_newlines=True, timeout=60)
        lines = [line.rstrip() for line in proc.stdout.splitlines()]
        while lines and not lines[-1]:
            lines.pop()
        _help_cache[key] = (proc.returncode, "\n".join(lines) + "\n")
    return _help_cache[key]


def prefetch(tool, commands):
    """Runs `--help` for several commands at once (each call loads LibTorch: about half a
    second), filling the cache that help_text reads."""
    todo = [tuple(c) for c in commands if (tool, tuple(c)) not in _help_cache]
    if len(todo) > 1:
        with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
            list(pool.map(lambda c: help_text(tool, c), todo))


def help_block(tool, command):
    """The fenced block that goes between a page's markers, or raises ValueError."""
    status, text = help_text(tool, command)
    if status != 0:
        raise ValueError("`dodgebench %s --help` exits with status %d: %s"
                         % (" ".join(command), status, text.strip().splitlines()[-1:]))
    return "```text\n" + text + "```\n"


def find_blocks(lines):
    """The help blocks of a file as (command words, begin index, end index) with lines[begin] the
    begin marker and lines[end] the end marker, and a list of (line number, problem)."""
    blocks, problems = [], []
    i = 0
    while i < len(lines):
        m = BEGIN.match(lines[i])
        if m:
            command = tuple(m.group(1).split())
            j = i + 1
            while j < len(lines) and not END.match(lines[j]) and not BEGIN.match(lines[j]):
                j += 1
            if j == len(lines) or BEGIN.match(lines[j]):
                problems.append((i + 1, "help block of `dodgebench %s` has no `<!-- end help -->` "
                                        "line" % " ".join(command)))
                i = j
                continue
            blocks.append((command, i, j))
            i = j + 1
            continue
        if END.match(lines[i]):
            problems.append((i + 1, "`<!-- end help -->` without a `<!-- help: dodgebench ... -->` "
                                    "line before it"))
        elif lines[i].lstrip().startswith("<!-- help:"):
            problems.append((i + 1, "malformed help marker (expected `<!-- help: dodgebench "
                                    "COMMAND -->`): %s" % lines[i].strip()))
        i += 1
    return blocks, problems


def rewrite(text, tool):
    """`text` with every help block regenerated; raises ValueError on a malformed page."""
    lines = text.splitlines(keepends=True)
    blocks, problems = find_blocks([line.rstrip("\n") for line in lines])
    if problems:
        raise ValueError("; ".join("line %d: %s" % p for p in problems))
    prefetch(tool, [command for command, _, _ in blocks])
    out, at = [], 0
    for command, begin, end in blocks:
        out.extend(lines[at:begin + 1])
        out.append(help_block(tool, command))
        at = end
    out.extend(lines[at:])
    return "".join(out)


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")))
    parser.add_argument("--tool", default=None, help="default: ROOT/build/bin/dodgebench")
    parser.add_argument("files", nargs="*")
    args = parser.parse_args(argv)
    tool = args.tool or os.path.join(args.root, "build", "bin", "dodgebench")
    if not os.access(tool, os.X_OK):
        print("make_reference.py: %s is not an executable (build the dodgebench target first)"
              % tool, file=sys.stderr)
        return 2
    files = args.files
    if not files:
        ref = os.path.join(args.root, "docs", "reference")
        files = sorted(os.path.join(ref, f) for f in os.listdir(ref) if f.endswith(".md"))
    status = 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            old = f.read()
        try:
            new = rewrite(old, tool)
        except ValueError as e:
            print("%s: %s" % (os.path.relpath(path, args.root), e), file=sys.stderr)
            status = 1
            continue
        if new != old:
            with open(path, "w", encoding="utf-8") as f:
                f.write(new)
            print("updated %s" % os.path.relpath(path, args.root))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
