#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Size limits of the solver: files under Solver/ of at most MAX_FILE_LINES lines, functions of at
most MAX_FUNCTION_LINES body lines and MAX_PARAMETERS parameters.

Usage: scripts/check-size.py [--root DIR] [--report] [--exceptions FILE]

The root is --root, else $JOINTMESH_STYLE_ROOT, else the repository this script is in. A heuristic
parser, good enough for this codebase: comments, string and character literals and preprocessor
lines are blanked; the braces are matched; a `{` at namespace or class scope whose statement
looks like `name(parameters) qualifiers` (or a constructor's `name(...) : inits`) opens a
function. Function bodies are not searched further (a lambda or a local class counts in its
enclosing function); namespace, class, struct and union bodies are; enum bodies and brace
initialisers are skipped. Lines: from the first line of the signature to the line of the
closing `}`, both included. Parameters: the top-level commas of the parameter list, plus one.

Exceptions: scripts/size-exceptions.txt, one per line, `path:function-name  reason` (path from
the root, the function's name as the report prints it; `path:*` exempts the file's length). Each
exception honoured is printed. Exit status: 0 when nothing is over the limits, 1 otherwise, 2 on
a bad exceptions file.
"""

import argparse
import bisect
import os
import re
import sys

MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 150
MAX_PARAMETERS = 7
CXX_SUFFIXES = (".cpp", ".cxx", ".cc", ".h", ".hpp", ".hxx")

KEYWORDS_NOT_NAMES = {
    "if", "for", "while", "switch", "catch", "return", "sizeof", "alignof", "alignas", "decltype",
    "noexcept", "static_assert", "__attribute__", "__declspec", "void", "int", "char", "bool",
    "double", "float", "long", "short", "unsigned", "signed", "auto", "throw", "new", "delete",
    "typeid", "defined", "requires",
}
# What may follow a function's parameter list before its body.
TRAILING = re.compile(
    r"^(\s+|const\b|volatile\b|override\b|final\b|noexcept\b|throw\s*\(\s*\)|&&|&|->.*"
    r"|\(.*\)|\[\[.*?\]\])*$",
    re.S,
)


def strip_code(text):
    """Blanks comments, string and character literals and preprocessor lines, keeping every
    newline (so that offsets give the same line numbers)."""
    out = []
    i, n = 0, len(text)
    at_line_start = True  # only blanks since the last newline
    while i < n:
        c = text[i]
        if c == "\n":
            out.append(c)
            at_line_start = True
            i += 1
            continue
        if at_line_start and c == "#":
            # A preprocessor directive, with its continuation lines.
            j = i
            while j < n:
                if text[j] == "\n" and text[j - 1] != "\\":
                    break
                if text.startswith("/*", j):
                    k = text.find("*/", j + 2)
                    j = n if k < 0 else k + 2
                    continue
                j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if not c.isspace():
            at_line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c == '"' or c == "'":
            prefix = re.search(r"[A-Za-z0-9_]*$", text[max(0, i - 8) : i]).group(0)
            if c == "'" and prefix not in ("", "L", "u", "U", "u8"):
                out.append(c)  # a digit separator (1'000)
                i += 1
                continue
            if c == '"' and prefix.endswith("R") and prefix in ("R", "LR", "uR", "UR", "u8R"):
                m = re.match(r'"([^()\\\s]{0,16})\(', text[i:])
                if m:
                    end = text.find(")" + m.group(1) + '"', i)
                    j = n if end < 0 else end + len(m.group(1)) + 2
                    out.append(c + re.sub(r"[^\n]", " ", text[i + 1 : j - 1]) + c)
                    i = j
                    continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * max(0, j - i - 2) + (c if j - i >= 2 else ""))
            i = j
            continue
        out.append(c)
        i += 1
    return "".join(out)


def match_close(code, i, open_ch, close_ch):
    """Index of the bracket closing the one at i (or len(code) when unbalanced)."""
    depth = 0
    for j in range(i, len(code)):
        if code[j] == open_ch:
            depth += 1
        elif code[j] == close_ch:
            depth -= 1
            if depth == 0:
                return j
    return len(code)


def paren_groups(header):
    """(start, end) of the top-level parenthesised groups of a statement."""
    groups, depth, start = [], 0, 0
    for j, ch in enumerate(header):
        if ch == "(":
            if depth == 0:
                start = j
            depth += 1
        elif ch == ")" and depth > 0:
            depth -= 1
            if depth == 0:
                groups.append((start, j))
    return groups


def strip_template_prefix(header):
    """The statement without its leading `template <...>` clauses."""
    h = header.lstrip()
    while h.startswith("template"):
        m = re.match(r"template\s*<", h)
        if not m:
            break
        depth, j = 0, m.end() - 1
        while j < len(h):
            if h[j] == "<":
                depth += 1
            elif h[j] == ">":
                depth -= 1
                if depth == 0:
                    break
            j += 1
        h = h[j + 1 :].lstrip()
    return h


NAME_BEFORE_PAREN = re.compile(
    r"((?:[A-Za-z_]\w*\s*(?:<[^;{}()]*>)?\s*::\s*)*"
    r"(?:operator\s*(?:\(\s*\)|\[\s*\]|[^\s\w(]+|[A-Za-z_][\w:<>\s*&]*?)|~?\s*[A-Za-z_]\w*))\s*$"
)


def function_signature(header):
    """(name, parameter text) when the statement before a `{` is a function's signature."""
    h = strip_template_prefix(header)
    if re.match(r"(typedef\s+)?(class|struct|union|enum|namespace)\b", h) or re.match(r"extern\s*$", h):
        return None
    for start, end in paren_groups(h):
        m = NAME_BEFORE_PAREN.search(h[:start])
        if not m:
            continue
        name = re.sub(r"\s+", "", m.group(1))
        if name.split("::")[-1] in KEYWORDS_NOT_NAMES or name.endswith("operator"):
            continue  # (the `()` of `operator()` is part of the name)
        before = h[: m.start(1)]
        # An initialiser (`T x = ...`) is not a function: a top-level `=` before the name.
        if re.search(r"(?<![=!<>])=(?!=)", re.sub(r"\([^()]*\)", "", before)):
            return None
        if TRAILING.match(h[end + 1 :]):
            return name, h[start + 1 : end]
    return None


def count_parameters(params):
    text = params.strip()
    if not text or text == "void":
        return 0
    depth, commas = 0, 0
    for ch in text:
        if ch in "(<[{":
            depth += 1
        elif ch in ")>]}":
            depth = max(0, depth - 1)
        elif ch == "," and depth == 0:
            commas += 1
    return commas + 1


class Function:
    def __init__(self, path, name, line, lines, params):
        self.path, self.name, self.line, self.lines, self.params = path, name, line, lines, params


def skip_init_list(code, i):
    """From just after a constructor's `:`, the index of its body's `{` (or -1)."""
    n = len(code)
    while i < n:
        m = re.compile(r"\s*[A-Za-z_][\w:]*\s*(<[^;{}()]*>)?\s*(\.\.\.)?\s*").match(code, i)
        if not m or m.end() >= n:
            return -1
        j = m.end()
        if code[j] == "(":
            j = match_close(code, j, "(", ")") + 1
        elif code[j] == "{":
            j = match_close(code, j, "{", "}") + 1
        else:
            return -1
        while j < n and code[j].isspace():
            j += 1
        if j < n and code[j] == ",":
            i = j + 1
            continue
        if j < n and code[j] == "{":
            return j
        return -1
    return -1


def find_functions(path, code):
    """Every function defined at namespace or class scope of `code` (stripped)."""
    functions = []
    newlines = [m.start() for m in re.finditer("\n", code)]

    def line(offset):
        """1-based line of an offset."""
        return bisect.bisect_right(newlines, offset - 1) + 1

    def scan(begin, end):
        stmt = begin
        i = begin
        while i < end:
            c = code[i]
            if c == ";" or c == "}":
                stmt = i + 1
            elif c == "(":
                i = match_close(code, i, "(", ")")
            elif c == "[" and code.startswith("[[", i):
                i = code.find("]]", i) + 1 or end
            elif c == ":" and not code.startswith("::", i) and code[i - 1] != ":":
                header = code[stmt:i]
                if re.fullmatch(r"\s*(public|private|protected)\s*", header):
                    stmt = i + 1
                elif re.search(r"\)\s*(noexcept\b\s*(\([^()]*\))?)?\s*$", header):
                    sig = function_signature(header)
                    body = skip_init_list(code, i + 1)
                    if sig and body >= 0:
                        close = match_close(code, body, "{", "}")
                        add(sig, stmt, body, close)
                        i = close
                        stmt = close + 1
            elif c == "{":
                header = code[stmt:i]
                close = match_close(code, i, "{", "}")
                h = strip_template_prefix(header)
                if re.match(r"(namespace\b|extern\s*$|extern\s+\"\s*\"\s*$)", h) or re.fullmatch(
                    r"(inline\s+)?namespace\s*[\w:]*\s*", h
                ):
                    scan(i + 1, close)
                elif re.match(r"(typedef\s+)?(class|struct|union)\b", h) and "(" not in re.sub(
                    r"alignas\s*\([^()]*\)", "", h
                ):
                    scan(i + 1, close)
                else:
                    sig = function_signature(header)
                    if sig:
                        add(sig, stmt, i, close)
                    # else: an enum body, a brace initialiser, ...: skipped
                i = close
                stmt = close + 1
            i += 1

    def add(sig, stmt, open_brace, close):
        name, params = sig
        header = code[stmt:open_brace]
        first = line(stmt + len(header) - len(header.lstrip()))
        functions.append(Function(path, name, first, line(close) - first + 1, count_parameters(params)))

    scan(0, len(code))
    return functions


def read_exceptions(path):
    exceptions = {}
    if not os.path.exists(path):
        return exceptions
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, 1):
            text = raw.strip()
            if not text or text.startswith("#"):
                continue
            m = re.match(r"(\S+?):(\S+)\s+(\S.*)$", text)
            if not m:
                print(f"{path}:{number}: bad exception (want `path:function-name  reason`): {text}")
                sys.exit(2)
            exceptions[(m.group(1), m.group(2))] = m.group(3).strip()
    return exceptions


def solver_files(root):
    top = os.path.join(root, "Solver")
    for dirpath, dirnames, filenames in os.walk(top):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
        for name in sorted(filenames):
            full = os.path.join(dirpath, name)
            yield os.path.relpath(full, root).replace(os.sep, "/"), full


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", default=os.environ.get("JOINTMESH_STYLE_ROOT") or os.path.dirname(here))
    parser.add_argument("--report", action="store_true", help="print the 15 longest functions")
    parser.add_argument("--exceptions", help="default: ROOT/scripts/size-exceptions.txt")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    exceptions = read_exceptions(args.exceptions or os.path.join(root, "scripts", "size-exceptions.txt"))
    used = set()
    violations = []
    functions = []

    def excepted(path, name, what):
        key = (path, name)
        if key in exceptions:
            if key not in used:
                print(f"size exception honoured: {path}:{name} ({what}): {exceptions[key]}")
            used.add(key)
            return True
        return False

    for rel, full in solver_files(root):
        with open(full, encoding="utf-8", errors="replace") as f:
            text = f.read()
        n_lines = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
        if n_lines > MAX_FILE_LINES and not excepted(rel, "*", f"{n_lines} lines"):
            violations.append(f"{rel}: {n_lines} lines (limit {MAX_FILE_LINES})")
        if not rel.endswith(CXX_SUFFIXES):
            continue
        for fn in find_functions(rel, strip_code(text)):
            functions.append(fn)
            where = f"{rel}:{fn.line}: function {fn.name}"
            too_long = fn.lines > MAX_FUNCTION_LINES
            too_many = fn.params > MAX_PARAMETERS
            if (too_long or too_many) and excepted(rel, fn.name, f"{fn.lines} lines, {fn.params} parameters"):
                continue
            if too_long:
                violations.append(f"{where}: {fn.lines} lines (limit {MAX_FUNCTION_LINES})")
            if too_many:
                violations.append(f"{where}: {fn.params} parameters (limit {MAX_PARAMETERS})")

    for key in sorted(set(exceptions) - used):
        print(f"warning: size exception not needed (nothing over the limits): {key[0]}:{key[1]}")

    if args.report:
        print(f"The 15 longest functions under Solver/ (of {len(functions)}):")
        print(f"{'lines':>6} {'params':>6}  function  (file:line)")
        for fn in sorted(functions, key=lambda f: (-f.lines, f.path, f.line))[:15]:
            print(f"{fn.lines:>6} {fn.params:>6}  {fn.name}  ({fn.path}:{fn.line})")

    for v in violations:
        print(f"size: {v}")
    if violations:
        print(
            f"size check FAILED: {len(violations)} violation(s) (files <= {MAX_FILE_LINES} lines, functions <= "
            f"{MAX_FUNCTION_LINES} lines and <= {MAX_PARAMETERS} parameters; exceptions: scripts/size-exceptions.txt)"
        )
        return 1
    print(f"size check OK ({len(functions)} functions under Solver/)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
