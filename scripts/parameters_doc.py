#!/usr/bin/python3
"""Writes docs/parameters.md, the reference of every `triaxial run` parameter, from the output
of `triaxial print-parameters` (a deal.II ParameterHandler file: per entry its documentation and
a "Default: ...; range: ..." comment, then `set Entry = default`, inside nested subsections).

    /usr/bin/python3 scripts/parameters_doc.py build/app/triaxial           # writes the file
    /usr/bin/python3 scripts/parameters_doc.py --check build/app/triaxial   # compares only

--check exits 1 when docs/parameters.md differs from what the executable documents (the CTest
test docs_parameters_current).  --output FILE writes or checks another file.  Standard library
only; the output depends on the executable's text alone (no date, no version, no path).
"""

import argparse
import difflib
import os
import re
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_OUTPUT = os.path.join(REPO, "docs", "parameters.md")
MAX_INT = 2147483647  # deal.II's Patterns::Integer without an upper bound prints INT_MAX


class Entry:
    def __init__(self, name, value, documentation, default, pattern):
        self.name, self.value = name, value
        self.documentation, self.default, self.pattern = documentation, default, pattern


class Section:
    def __init__(self, path):
        self.path = path  # ["Membrane", "Mesh"]
        self.entries = []
        self.children = []


def parse(text):
    """The tree of sections and entries of print-parameters' output."""
    root = Section([])
    stack = [root]
    comments = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("#"):
            comments.append(line[1:].strip())
            continue
        if line.startswith("subsection "):
            child = Section(stack[-1].path + [line[len("subsection "):].strip()])
            stack[-1].children.append(child)
            stack.append(child)
            comments = []
            continue
        if line == "end":
            if len(stack) == 1:
                raise ValueError("line %d: 'end' without a subsection" % number)
            stack.pop()
            comments = []
            continue
        match = re.match(r"set (.+?) = ?(.*)$", line)
        if not match:
            raise ValueError("line %d: not a comment, subsection, end or set: %r" % (number, raw))
        name, value = match.group(1).strip(), match.group(2).strip()
        # The last comment paragraph is "Default: X; range: P" (wrapped over lines).
        starts = [i for i, c in enumerate(comments) if c.startswith("Default:")]
        if not starts:
            raise ValueError("line %d: entry %r has no 'Default: ...; range: ...' comment" % (number, name))
        split = starts[-1]
        documentation = " ".join(comments[:split])
        tail = " ".join(comments[split:])
        m = re.match(r"Default:(.*?); range: (.*)$", tail)
        if not m:
            raise ValueError("line %d: entry %r: cannot read %r" % (number, name, tail))
        stack[-1].entries.append(Entry(name, value, documentation, m.group(1).strip(), m.group(2).strip()))
        comments = []
    if len(stack) != 1:
        raise ValueError("subsection %r is not closed" % "/".join(stack[-1].path))
    return root


def unbounded(text, limit):
    """Whether a pattern's upper bound is the type's largest value (MAX_DOUBLE, INT_MAX, ...)."""
    if text.upper() in ("MAX_DOUBLE", "MAX_INT", "MAX_UNSIGNED_INT", "INF", "INFINITY"):
        return True
    try:
        return float(text) >= limit
    except ValueError:
        return False


def allowed(pattern, plural=False):
    """A deal.II pattern description in words: [Double 0...1 (inclusive)] -> real in [0, 1]."""
    p = pattern.strip()
    if p.startswith("[") and p.endswith("]"):
        p = p[1:-1].strip()
    real, integer = ("reals", "integers") if plural else ("real", "integer")
    m = re.match(r"Double (\S+?)\.\.\.(\S+?) \(inclusive\)$", p)
    if m:
        lo, hi = m.group(1), m.group(2)
        if unbounded(hi, 1e308):
            return "%s ≥ %s" % (real, lo)
        return "%s in [%s, %s]" % (real, lo, hi)
    m = re.match(r"Integer range (\S+?)\.\.\.(\S+?) \(inclusive\)$", p)
    if m:
        lo, hi = m.group(1), m.group(2)
        if unbounded(hi, MAX_INT):
            return "%s ≥ %s" % (integer, lo)
        return "%s in [%s, %s]" % (integer, lo, hi)
    m = re.match(r"Selection (.*)$", p)
    if m:
        options = [o.strip() for o in m.group(1).split("|") if o.strip()]
        return "one of " + ", ".join("`%s`" % o for o in options)
    m = re.match(r"List of <(.*)> of length (\S+?)\.\.\.(\S+?) \(inclusive\)(?: separated by <(.*)>)?$", p)
    if m:
        inner, lo, hi, separator = m.group(1), m.group(2), m.group(3), m.group(4)
        if separator in (None, ","):
            words = "comma-separated list of %s" % allowed(inner, plural=True)
        else:
            words = "list of %s separated by `%s`" % (allowed(inner, plural=True), separator)
        if unbounded(hi, MAX_INT):
            if lo not in ("0", "1"):
                words += ", at least %s" % lo
        elif lo == hi:
            words += ", exactly %s" % lo
        else:
            words += ", %s to %s of them" % (lo, hi)
        return words
    if p == "Anything":
        return "any text"
    if p.startswith("FileName"):
        return "a file name"
    if p == "Bool":
        return "`true` or `false`"
    return "`%s`" % p


def escape(text):
    """Plain text in a Markdown table cell: |, *, \\, ` and word-edge underscores escaped, < before a tag."""
    out = []
    for i, c in enumerate(text):
        if c in "|*\\`":
            out.append("\\" + c)
        elif c == "_":
            before = text[i - 1] if i > 0 else " "
            after = text[i + 1] if i + 1 < len(text) else " "
            out.append("_" if before.isalnum() and after.isalnum() else "\\_")
        elif c == "<" and i + 1 < len(text) and (text[i + 1].isalpha() or text[i + 1] in "/!?"):
            out.append("&lt;")  # would open an HTML tag
        else:
            out.append(c)
    return "".join(out)


def cell_code(text):
    if text == "":
        return "(empty)"
    return "`%s`" % text.replace("|", "\\|")


def anchor(title):
    """GitHub's heading anchor: lower case, spaces to '-', punctuation other than '-' and '_' dropped."""
    a = title.strip().lower()
    a = re.sub(r"[^\w\- ]", "", a)
    return a.replace(" ", "-")


def sections(section):
    for child in section.children:
        yield child
        yield from sections(child)


def render(root):
    out = []
    w = out.append
    w("# Parameter reference")
    w("")
    w("Every entry of `triaxial run`'s parameter file: its default, the values its pattern allows, and")
    w("its documentation, as `triaxial print-parameters` prints them. This file is generated by")
    w("`scripts/parameters_doc.py` from that output; do not edit it by hand. The test")
    w("`docs_parameters_current` fails when it no longer matches the program; regenerate it with")
    w("")
    w("```sh")
    w("/usr/bin/python3 scripts/parameters_doc.py build/app/triaxial")
    w("```")
    w("")
    w("An entry is set in a section of the file (`subsection Loading` … `set Strain rate = 0.5` …")
    w("`end`) or on the command line as `--set \"Loading/Strain rate=0.5\"`; nested sections are")
    w("joined with `/` (`Membrane/Mesh/Element size`). Units are SI. Where a pattern admits 0 but the")
    w("documentation says \"> 0\", the program refuses 0 after parsing (exit code 2). How the entries")
    w("work together: [user-guide.md](user-guide.md).")
    w("")
    w("Sections:")
    w("")
    for s in sections(root):
        title = "/".join(s.path)
        indent = "  " * (len(s.path) - 1)
        w("%s- [%s](#%s)" % (indent, title, anchor(title)))
    if root.entries:
        raise ValueError("entries outside any subsection: %s" % ", ".join(e.name for e in root.entries))
    for s in sections(root):
        title = "/".join(s.path)
        w("")
        w("%s %s" % ("#" * min(len(s.path) + 1, 4), title))
        w("")
        if s.children and not s.entries:
            w("Subsections: %s." % ", ".join("[%s](#%s)" % ("/".join(c.path), anchor("/".join(c.path)))
                                             for c in s.children))
            continue
        w("| Entry | Default | Allowed | Meaning |")
        w("|---|---|---|---|")
        for e in s.entries:
            w("| %s | %s | %s | %s |" % (escape(e.name), cell_code(e.default), allowed(e.pattern).replace("|", "\\|"),
                                         escape(e.documentation)))
        if s.children:
            w("")
            w("Subsections: %s." % ", ".join("[%s](#%s)" % ("/".join(c.path), anchor("/".join(c.path)))
                                             for c in s.children))
    w("")
    return "\n".join(out)


def main():
    parser = argparse.ArgumentParser(description="Write (or --check) docs/parameters.md from `triaxial print-parameters`.")
    parser.add_argument("triaxial", help="the triaxial executable, e.g. build/app/triaxial")
    parser.add_argument("--check", action="store_true", help="compare instead of writing; exit 1 when they differ")
    parser.add_argument("--output", default=DEFAULT_OUTPUT, help="the Markdown file (default: docs/parameters.md)")
    args = parser.parse_args()

    try:
        run = subprocess.run([args.triaxial, "print-parameters"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             universal_newlines=True, check=False)
    except OSError as e:
        print("parameters_doc.py: cannot run '%s': %s" % (args.triaxial, e), file=sys.stderr)
        return 2
    if run.returncode != 0:
        print("parameters_doc.py: '%s print-parameters' exited with %d:\n%s" % (args.triaxial, run.returncode,
                                                                              run.stderr), file=sys.stderr)
        return 2
    try:
        text = render(parse(run.stdout))
    except ValueError as e:
        print("parameters_doc.py: cannot read the output of '%s print-parameters': %s" % (args.triaxial, e),
              file=sys.stderr)
        return 2

    relative = os.path.relpath(args.output, REPO) if args.output == DEFAULT_OUTPUT else args.output
    if args.check:
        try:
            with open(args.output, encoding="utf-8") as f:
                current = f.read()
        except OSError as e:
            print("%s is missing (%s): run scripts/parameters_doc.py build/app/triaxial" % (relative, e.strerror),
                  file=sys.stderr)
            return 1
        if current != text:
            diff = difflib.unified_diff(current.splitlines(), text.splitlines(), relative + " (committed)",
                                        relative + " (from the program)", lineterm="", n=1)
            print("%s is stale: run scripts/parameters_doc.py build/app/triaxial" % relative, file=sys.stderr)
            for k, line in enumerate(diff):
                if k == 40:
                    print("...", file=sys.stderr)
                    break
                print(line, file=sys.stderr)
            return 1
        print("%s is current" % relative)
        return 0
    with open(args.output, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    print("wrote %s" % relative)
    return 0


if __name__ == "__main__":
    sys.exit(main())
