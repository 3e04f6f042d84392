#!/usr/bin/env python3
"""Checks that keep the documentation (README.md and docs/**/*.md) true.

  links          every relative link and image resolves to a file or folder of the repository,
                 and every `#anchor` into a Markdown file names one of its headings (GitHub's
                 rules); http(s) and mailto links are not followed
  commands       every `dodgebench ...` / `build/bin/dodgebench ...` command in a fenced code block
                 parses: its subcommand exists, every `--flag` and `-x` it uses is listed by that
                 subcommand's `--help`, its REQUIRED options are there
  readme-budget  README.md has at most --max-readme-lines lines (default 250)
  reference      every subcommand has its page docs/reference/<command>.md, listed in
                 docs/reference/README.md, with a help block for it and for each of its own
                 subcommands, and every help block equals the tool's current `--help` output
  selftest       runs the checks on a small tree with one known fault of each kind and fails
                 unless each fault is reported (and a clean tree passes)

Each problem is printed as FILE:LINE: what is wrong; the exit status is 1 if there are any.
Usage: check_docs.py [--root REPO] [--tool build/bin/dodgebench] CHECK [CHECK ...]
Standard library only.
"""

import argparse
import os
import re
import shlex
import shutil
import sys
import tempfile
import urllib.parse

sys.dont_write_bytecode = True            # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_reference  # noqa: E402  (the help blocks' generator, tests/docs/make_reference.py)

REGENERATE = "run docs/reference/make.sh to regenerate it"


# ---------------------------------------------------------------------------------------------
# Markdown files, fenced blocks, headings

def markdown_files(root):
    """README.md and docs/**/*.md (not under node_modules), relative to root, sorted."""
    files = []
    if os.path.isfile(os.path.join(root, "README.md")):
        files.append("README.md")
    docs = os.path.join(root, "docs")
    for dirpath, dirnames, filenames in os.walk(docs):
        dirnames[:] = sorted(d for d in dirnames if d != "node_modules" and not d.startswith("."))
        for name in sorted(filenames):
            if name.endswith(".md"):
                files.append(os.path.relpath(os.path.join(dirpath, name), root))
    return files


FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})(.*)$")


def split_fences(lines):
    """Yields ("text", index, line) for lines outside fenced code blocks and
    ("block", start index, info string, [(index, line), ...]) for each fenced block."""
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m and not (m.group(2)[0] == "`" and "`" in m.group(3)):
            fence, info = m.group(2), m.group(3).strip()
            body = []
            j = i + 1
            while j < len(lines):
                c = FENCE.match(lines[j])
                if c and c.group(2)[0] == fence[0] and len(c.group(2)) >= len(fence) \
                        and not c.group(3).strip():
                    break
                body.append((j, lines[j]))
                j += 1
            yield ("block", i, info, body)
            i = j + 1
            continue
        yield ("text", i, lines[i])
        i += 1


def read_lines(path):
    with open(path, encoding="utf-8") as f:
        return f.read().splitlines()


ATX = re.compile(r"^ {0,3}(#{1,6})(?:[ \t]+(.*?))?(?:[ \t]+#+)?[ \t]*$")


def heading_text(raw):
    """The text GitHub renders for a heading's Markdown (what its anchor is made from)."""
    text = re.sub(r"!\[([^\]]*)\]\([^)]*\)", r"\1", raw)        # images: their alt text
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)        # links: their text
    text = re.sub(r"\[([^\]]*)\]\[[^\]]*\]", r"\1", text)       # reference links
    text = re.sub(r"<[^>]+>", "", text)                         # inline HTML
    text = re.sub(r"(`+)(.*?)\1", lambda m: m.group(2), text)   # code spans: their content
    text = text.replace("*", "")                                # emphasis
    text = re.sub(r"(?<![\w])_+|_+(?![\w])", "", text)          # _emphasis_, not snake_case
    return text.strip()


def slug(text):
    """GitHub's anchor for a heading's text (github-slugger): lower case, everything but letters,
    digits, `_`, `-` and spaces dropped, each space a `-`."""
    return re.sub(r"[^\w\- ]", "", text.lower()).replace(" ", "-")


def anchors(lines):
    """Every anchor of a Markdown file: its headings' (duplicates get -1, -2, ...) and explicit
    `<a name=...>` / `id=...` ones."""
    seen, out = {}, set()
    previous = None
    for item in split_fences(lines):
        if item[0] == "block":
            previous = None
            continue
        _, i, line = item
        text = None
        m = ATX.match(line)
        if m:
            text = heading_text(m.group(2) or "")
        elif previous is not None and previous.strip() and re.match(r"^ {0,3}(=+|-+)\s*$", line) \
                and not re.match(r"^\s*([-*+]|\d+[.)])\s", previous) \
                and not previous.lstrip().startswith(("|", ">", "#")):
            text = heading_text(previous.strip())          # a setext heading (=== or --- under it)
        if text is not None:
            base = slug(text)
            n = seen.get(base, 0)
            seen[base] = n + 1
            out.add(base if n == 0 else "%s-%d" % (base, n))
        for a in re.findall(r"""<a\s[^>]*(?:name|id)\s*=\s*["']([^"']+)["']""", line):
            out.add(a)
        previous = line
    return out


# ---------------------------------------------------------------------------------------------
# links

def strip_code_spans(line):
    """The line with its inline code spans blanked (same length, so columns stay)."""
    return re.sub(r"(`+)(.+?)\1", lambda m: " " * len(m.group(0)), line)


def link_targets(line):
    """The link and image destinations of a line of Markdown text (code spans excluded)."""
    line = strip_code_spans(line)
    out = []
    for m in re.finditer(r"\]\(", line):
        k = m.end()
        while k < len(line) and line[k] in " \t":
            k += 1
        if k < len(line) and line[k] == "<":
            end = line.find(">", k)
            if end > 0:
                out.append(line[k + 1:end])
            continue
        depth, start = 0, k
        while k < len(line):
            c = line[k]
            if c == "\\":
                k += 2
                continue
            if c in " \t":
                break
            if c == "(":
                depth += 1
            elif c == ")":
                if depth == 0:
                    break
                depth -= 1
            k += 1
        if k > start:
            out.append(line[start:k])
    m = re.match(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)", line)     # [name]: target
    if m:
        out.append(m.group(1).strip("<>"))
    out += re.findall(r"""<(?:img|a|source)\s[^>]*?(?:src|href)\s*=\s*["']([^"']*)["']""", line)
    return out


def check_links(root):
    problems = []
    root = os.path.realpath(root)
    anchor_cache = {}
    for rel in markdown_files(root):
        path = os.path.join(root, rel)
        lines = read_lines(path)
        for item in split_fences(lines):
            if item[0] != "text":
                continue
            _, i, line = item
            for target in link_targets(line):
                where = "%s:%d" % (rel, i + 1)
                if re.match(r"^(https?|mailto):", target, re.I):
                    continue
                if re.match(r"^[A-Za-z][A-Za-z0-9+.-]*:", target):
                    problems.append("%s: link '%s': only relative links and http(s)/mailto links "
                                    "are allowed" % (where, target))
                    continue
                raw_path, _, anchor = target.partition("#")
                raw_path = raw_path.split("?", 1)[0]
                file_path = urllib.parse.unquote(raw_path)
                if not file_path:
                    dest = path
                elif file_path.startswith("/"):
                    dest = os.path.join(root, file_path.lstrip("/"))
                else:
                    dest = os.path.join(os.path.dirname(path), file_path)
                dest = os.path.realpath(dest)
                if dest != root and not dest.startswith(root + os.sep):
                    problems.append("%s: link '%s' points outside the repository"
                                    % (where, target))
                    continue
                if not os.path.exists(dest):
                    problems.append("%s: broken link '%s': %s does not exist"
                                    % (where, target, os.path.relpath(dest, root)))
                    continue
                if not anchor:
                    continue
                anchor = urllib.parse.unquote(anchor)
                md = dest
                if os.path.isdir(dest):
                    md = os.path.join(dest, "README.md")
                if not md.endswith(".md") or not os.path.isfile(md):
                    continue                        # anchors into other files (#L10) not checked
                if md not in anchor_cache:
                    anchor_cache[md] = anchors(read_lines(md))
                if anchor not in anchor_cache[md]:
                    hint = ""
                    if anchor.lower() in anchor_cache[md]:
                        hint = " (anchors are lower case: #%s)" % anchor.lower()
                    problems.append("%s: link '%s': %s has no heading with the anchor #%s%s"
                                    % (where, target, os.path.relpath(md, root), anchor, hint))
    return problems


# ---------------------------------------------------------------------------------------------
# the tool's --help, parsed

class Help:
    """What `dodgebench WORDS... --help` says: options (name -> takes a value), required options,
    required positionals, subcommands."""

    def __init__(self, text):
        self.options, self.required, self.subcommands = {}, [], []
        self.required_positionals = 0
        section = None
        for line in text.splitlines():
            header = re.match(r"^(\w[\w ]*):\s*$", line)
            if header:
                section = header.group(1)
                continue
            if not re.match(r"^  \S", line):
                continue
            # The name column is 30 wide: a name that fits is padded to it, a longer one is alone
            # on its line.
            column = line[:30] if len(line) > 30 and line[29] == " " else line
            words = column.split()
            if section == "Subcommands":
                self.subcommands.append(words[0])
            elif section == "Positionals":
                if "REQUIRED" in words:
                    self.required_positionals += 1
            elif section in ("Options", "Flags") and words[0].startswith("-"):
                takes_value = re.match(r"^  \S+ \S", line) is not None
                names = [n for n in words[0].split(",") if n.startswith("-")]
                for n in names:
                    self.options[n] = takes_value
                if "REQUIRED" in words:
                    self.required.append(names)


def get_help(tool, words):
    status, text = make_reference.help_text(tool, tuple(words))
    return (Help(text) if status == 0 else None), text


# ---------------------------------------------------------------------------------------------
# commands in code blocks

SHELL_INFO = {"", "sh", "bash", "shell", "zsh", "console", "shell-session", "shellsession"}
OPERATORS = {"|", "||", "&&", ";", "&", "(", ")", ";;", "|&"}
REDIRECTS = re.compile(r"^[0-9]*(>|>>|<|<<|>&|&>|<&|<<<)$")
PREFIXES = {"time", "do", "then", "else", "exec", "nohup", "env", "!", "{"}
TOOL = re.compile(r"^(dodgebench|(\./)?build[^/\s]*/bin/dodgebench)$")


def logical_lines(body):
    """Joins backslash continuations: yields (first index, text)."""
    out, start, parts = [], None, []
    for i, line in body:
        if start is None:
            start = i
        if line.endswith("\\"):
            parts.append(line[:-1])
            continue
        parts.append(line)
        out.append((start, " ".join(parts)))
        start, parts = None, []
    if parts:
        out.append((start, " ".join(parts)))
    return out


def shell_words(text):
    lexer = shlex.shlex(text, posix=True, punctuation_chars=";&|()<>")
    lexer.whitespace_split = True
    lexer.commenters = "#"
    return list(lexer)


def tool_commands(words):
    """The simple commands of a shell line that start with the tool, each as its words after the
    tool (redirections dropped)."""
    segments, current = [], []
    for w in words:
        if w in OPERATORS:
            segments.append(current)
            current = []
        else:
            current.append(w)
    segments.append(current)
    out = []
    for seg in segments:
        while seg and (seg[0] in PREFIXES or re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", seg[0])):
            seg = seg[1:]
        if not seg or not TOOL.match(seg[0]):
            continue
        args, skip = [], False
        for w in seg[1:]:
            if skip:
                skip = False
                continue
            if REDIRECTS.match(w) or w in (">", ">>", "<"):
                skip = True
                continue
            args.append(w)
        out.append(args)
    return out


def command_name(path):
    return "dodgebench" + "".join(" " + p for p in path)


def check_command(tool, args):
    """The problems of one `dodgebench ARGS...` command line, as strings."""
    problems = []
    path = []
    help_, text = get_help(tool, path)
    if help_ is None:
        return ["`dodgebench --help` fails: %s" % text.strip()]
    asks_help = any(a in ("-h", "--help", "--version") for a in args)
    positionals = 0
    expect_value = False
    for raw in args:
        word = raw
        if word.startswith("[") or word.endswith("]"):       # [--option VALUE] in a synopsis
            word = word.strip("[]")
            if not word:
                continue
        if expect_value:
            expect_value = False
            continue
        if word == "--":
            break
        if word.startswith("--"):
            name, eq, _ = word.partition("=")
            if name not in help_.options:
                problems.append("`%s` is not an option of `%s` (see `%s --help`)"
                                % (name, command_name(path), command_name(path)))
            elif help_.options[name] and not eq:
                expect_value = True
            continue
        if re.match(r"^-[A-Za-z]+$", word):
            for letter in word[1:]:
                if "-" + letter not in help_.options:
                    problems.append("`-%s` is not an option of `%s`"
                                    % (letter, command_name(path)))
            continue
        if help_.subcommands:
            if word not in help_.subcommands:
                problems.append("`%s` is not a subcommand of `%s` (it has: %s)"
                                % (word, command_name(path), ", ".join(help_.subcommands)))
                return problems
            path.append(word)
            help_, text = get_help(tool, path)
            if help_ is None:
                return problems + ["`%s --help` fails: %s" % (command_name(path), text.strip())]
            continue
        positionals += 1
    if asks_help:
        return problems
    if help_.subcommands:
        problems.append("`%s` needs a subcommand (one of: %s)"
                        % (command_name(path), ", ".join(help_.subcommands)))
        return problems
    used = {a.strip("[]").partition("=")[0] for a in args}
    for names in help_.required:
        if not any(n in used for n in names):
            problems.append("`%s` requires %s" % (command_name(path), names[-1]))
    if positionals < help_.required_positionals:
        problems.append("`%s` requires %d positional argument(s), found %d"
                        % (command_name(path), help_.required_positionals, positionals))
    return problems


def check_commands(root, tool):
    problems = []
    command_tree(tool)                      # every --help at once, in parallel
    for rel in markdown_files(root):
        lines = read_lines(os.path.join(root, rel))
        for item in split_fences(lines):
            if item[0] != "block":
                continue
            _, start, info, body = item
            lang = info.split()[0].lower() if info.split() else ""
            lang = lang.strip("{}.")
            if lang not in SHELL_INFO:
                continue
            for i, text in logical_lines(body):
                stripped = text.strip()
                prompt = stripped.startswith("$ ")
                if prompt:
                    stripped = stripped[2:]
                elif lang in ("console", "shell-session", "shellsession"):
                    continue                                 # output lines of a session
                first = stripped.split(None, 1)[0] if stripped.split() else ""
                if not TOOL.match(first) and not re.search(
                        r"(^|[\s;&|(])(dodgebench|(\./)?build[^/\s]*/bin/dodgebench)(\s|$)",
                        stripped):
                    continue
                try:
                    words = shell_words(stripped)
                except ValueError as e:
                    if TOOL.match(first):
                        problems.append("%s:%d: cannot split `%s` into words: %s"
                                        % (rel, i + 1, stripped, e))
                    continue
                for args in tool_commands(words):
                    for p in check_command(tool, args):
                        hint = ""
                        if "is not a subcommand" in p:
                            hint = "; if the block shows output, not commands, mark it ```text"
                        problems.append("%s:%d: %s (in `dodgebench %s`%s)"
                                        % (rel, i + 1, p, " ".join(args), hint))
    return problems


# ---------------------------------------------------------------------------------------------
# README budget, reference pages

def check_readme_budget(root, max_lines):
    path = os.path.join(root, "README.md")
    if not os.path.isfile(path):
        return ["README.md: missing"]
    n = len(read_lines(path))
    if n > max_lines:
        return ["README.md:%d: %d lines, over the budget of %d: move the detail into docs/ and "
                "link to it" % (max_lines + 1, n, max_lines)]
    return []


def command_tree(tool, path=()):
    """Every command path under `path` (itself included) that the tool's --help lists, parents
    before children; each level's --help calls run in parallel."""
    out, level = [], [tuple(path)]
    while level:
        make_reference.prefetch(tool, level)
        out += level
        children = []
        for p in level:
            help_, _ = get_help(tool, list(p))
            if help_ is not None:
                children += [p + (sub,) for sub in help_.subcommands]
        level = children
    return out


def check_reference(root, tool):
    problems = []
    top, text = get_help(tool, [])
    if top is None:
        return ["`dodgebench --help` fails: %s" % text.strip()]
    command_tree(tool)
    ref_dir = os.path.join(root, "docs", "reference")
    index = os.path.join(ref_dir, "README.md")
    index_text = open(index, encoding="utf-8").read() if os.path.isfile(index) else None
    if index_text is None:
        problems.append("docs/reference/README.md: missing (the list of commands)")
    # Every help block in the docs, wherever it is, equals the tool's output.
    blocks_of = {}
    for rel in markdown_files(root):
        lines = read_lines(os.path.join(root, rel))
        blocks, malformed = make_reference.find_blocks(lines)
        problems += ["%s:%d: %s" % (rel, n, p) for n, p in malformed]
        for command, begin, end in blocks:
            blocks_of.setdefault(rel, []).append(command)
            name = "dodgebench " + " ".join(command)
            try:
                want = make_reference.help_block(tool, command).splitlines()
            except ValueError as e:
                problems.append("%s:%d: help block of `%s`: %s" % (rel, begin + 1, name, e))
                continue
            have = lines[begin + 1:end]
            if have != want:
                k = next((k for k in range(min(len(have), len(want))) if have[k] != want[k]),
                         min(len(have), len(want)))
                problems.append("%s:%d: the help block of `%s` differs from `%s --help` (first at "
                                "line %d of the block: %r, the tool says %r); %s"
                                % (rel, begin + 2 + k, name, name, k + 1,
                                   have[k] if k < len(have) else "<end>",
                                   want[k] if k < len(want) else "<end>", REGENERATE))
    # Every subcommand has its page, listed in the index, with a block for each of its commands.
    for sub in top.subcommands:
        rel = "docs/reference/%s.md" % sub
        if not os.path.isfile(os.path.join(root, rel)):
            problems.append("%s: missing: `dodgebench %s` has no reference page" % (rel, sub))
            continue
        if index_text is not None and not re.search(r"\]\(\s*(\./)?%s\.md[)#\s]" % re.escape(sub),
                                                    index_text):
            problems.append("docs/reference/README.md: does not link to %s.md (`dodgebench %s`)"
                            % (sub, sub))
        have = set(blocks_of.get(rel, []))
        for path in command_tree(tool, (sub,)):
            if path not in have:
                problems.append("%s: no help block for `dodgebench %s` (add the lines "
                                "`<!-- help: dodgebench %s -->` and `<!-- end help -->`, then %s)"
                                % (rel, " ".join(path), " ".join(path),
                                   REGENERATE.replace(" it", " the block")))
    return problems


# ---------------------------------------------------------------------------------------------
# selftest: each check must catch its fault

def selftest(tool, max_lines):
    failures = []
    tmp = tempfile.mkdtemp(prefix="dodgebench-docs-check-")
    try:
        def write(rel, text):
            path = os.path.join(tmp, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)

        command_tree(tool)
        top, _ = get_help(tool, [])
        if top is None or "version" not in top.subcommands:
            return ["selftest: `dodgebench --help` does not list `version`"]
        pages = {}
        for sub in top.subcommands:
            blocks = "".join("<!-- help: dodgebench %s -->\n<!-- end help -->\n" % " ".join(p)
                             for p in command_tree(tool, (sub,)))
            pages[sub] = "# dodgebench %s\n\n%s" % (sub, blocks)
        index = "# Commands\n\n" + "".join("- [%s](%s.md)\n" % (s, s) for s in top.subcommands)

        def clean_tree():
            if os.path.exists(tmp):
                shutil.rmtree(tmp)
            write("README.md", "# Title\n\n## A section\n\nSee [the guide](docs/guide.md#usage), "
                               "[here](#a-section) and ![a picture](docs/pic.png).\n")
            write("docs/guide.md", "# Guide\n\n## Usage\n\n```sh\nbuild/bin/dodgebench version "
                                   "--check   # --no-such-flag in a comment\n```\n")
            write("docs/pic.png", "")
            write("docs/reference/README.md", index)
            for sub, text in pages.items():
                write("docs/reference/%s.md" % sub, make_reference.rewrite(text, tool))

        def expect(name, problems, needle):
            if not any(needle in p for p in problems):
                failures.append("selftest: %s was not reported (expected a problem mentioning "
                                "%r; got %r)" % (name, needle, problems))

        clean_tree()
        for name, found in (("links", check_links(tmp)), ("commands", check_commands(tmp, tool)),
                            ("readme-budget", check_readme_budget(tmp, max_lines)),
                            ("reference", check_reference(tmp, tool))):
            if found:
                failures.append("selftest: the clean tree fails `%s`: %r" % (name, found))

        write("docs/guide.md", "# Guide\n\n[gone](missing.md) [bad anchor](../README.md#nowhere) "
                               "[up](../../outside.md)\n")
        found = check_links(tmp)
        expect("a broken link", found, "docs/guide.md:3: broken link 'missing.md'")
        expect("a missing anchor", found, "has no heading with the anchor #nowhere")
        expect("a link out of the repository", found, "points outside the repository")

        clean_tree()
        write("docs/guide.md", "# Guide\n\n```sh\n$ build/bin/dodgebench version \\\n    "
                               "--chek\ndodgebench versoin\ndodgebench scenario stats "
                               "--csv x.csv\nbuild/bin/dodgebench run -q | less\n"
                               "cd /tmp && dodgebench export-dodgedrone a.yaml\n"
                               "dodgebench train --help && dodgebench train\n```\n")
        found = check_commands(tmp, tool)
        expect("a bad flag", found, "docs/guide.md:4: `--chek` is not an option of "
                                    "`dodgebench version`")
        expect("an unknown subcommand", found, "docs/guide.md:6: `versoin` is not a subcommand")
        expect("a missing positional", found, "docs/guide.md:7: `dodgebench scenario stats` "
                                              "requires 1 positional")
        expect("a bad short flag", found, "docs/guide.md:8: `-q` is not an option")
        expect("a missing required option", found, "docs/guide.md:9: `dodgebench export-dodgedrone` "
                                                    "requires --out")
        expect("a missing subcommand", found, "docs/guide.md:10: `dodgebench train` needs a "
                                              "subcommand")

        clean_tree()
        write("README.md", "line\n" * (max_lines + 1))
        expect("a long README", check_readme_budget(tmp, max_lines), "over the budget")

        clean_tree()
        stale = make_reference.rewrite(pages["version"], tool).replace(
            "Run a known computation", "Run an old computation")
        write("docs/reference/version.md", stale)
        os.remove(os.path.join(tmp, "docs/reference/generate.md"))
        write("docs/reference/README.md", index.replace("(report.md)", "(x.md)"))
        found = check_reference(tmp, tool)
        expect("a stale help block", found, "the help block of `dodgebench version` differs")
        expect("a missing page", found, "docs/reference/generate.md: missing")
        expect("a page not in the index", found, "does not link to report.md")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return failures


# ---------------------------------------------------------------------------------------------

def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(
        description="Checks the documentation (see the top of this file).")
    parser.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")))
    parser.add_argument("--tool", default=None, help="default: ROOT/build/bin/dodgebench")
    parser.add_argument("--max-readme-lines", type=int, default=250)
    parser.add_argument("checks", nargs="+",
                        choices=["links", "commands", "readme-budget", "reference", "selftest"])
    args = parser.parse_args(argv)
    root = os.path.abspath(args.root)
    tool = args.tool or os.path.join(root, "build", "bin", "dodgebench")
    needs_tool = {"commands", "reference", "selftest"} & set(args.checks)
    if needs_tool and not os.access(tool, os.X_OK):
        print("check_docs.py: %s is not an executable (build the dodgebench target)" % tool,
              file=sys.stderr)
        return 2
    problems = []
    for check in args.checks:
        if check == "links":
            problems += check_links(root)
        elif check == "commands":
            problems += check_commands(root, tool)
        elif check == "readme-budget":
            problems += check_readme_budget(root, args.max_readme_lines)
        elif check == "reference":
            problems += check_reference(root, tool)
        elif check == "selftest":
            problems += selftest(tool, args.max_readme_lines)
    for p in problems:
        print(p)
    if problems:
        print("%d problem(s) (%s)" % (len(problems), ", ".join(args.checks)), file=sys.stderr)
        return 1
    print("ok: %s" % ", ".join(args.checks))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
