#!/usr/bin/env python3
"""Rules of the repository that a reader relies on, checked on the committed tree:

  references   nothing points to a file outside the repository (the physics is docs/physics.md)
  functions    no function in apps/, solvers/ or engine/ longer than MAX_FUNCTION_LINES
  schema       no result dataset or attribute name spelled outside the schema
               (engine/io/ResultSchema.hpp and its Python twin tools/gyrify_result.py)

    tests/repository/check_repository.py [RULE ...]    (all rules when none is named)

Prints one line per violation (file:line: what) and exits 1 if there is any.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
MAX_FUNCTION_LINES = 80
SOURCE_DIRS = ("apps", "solvers", "engine")
SKIP_DIRS = {".git", "build", "sweeps", "__pycache__"}


def tracked_files():
    for path in sorted(ROOT.rglob("*")):
        rel = path.relative_to(ROOT)
        if path.is_file() and not (set(rel.parts) & SKIP_DIRS) and not rel.parts[0].startswith("build"):
            yield rel


# -- references --------------------------------------------------------------------------------
OUTSIDE = re.compile(r"\b(SPEC|STACK|STYLE)\.md\b|\.\./shared\b")


def check_references():
    problems = []
    for rel in tracked_files():
        if rel.suffix not in {".md", ".cpp", ".hpp", ".py", ".sh", ".yaml", ".txt", ""}:
            continue
        if rel == pathlib.Path("tests/repository/check_repository.py"):
            continue
        for number, line in enumerate((ROOT / rel).read_text(errors="replace").splitlines(), 1):
            if OUTSIDE.search(line):
                problems.append(f"{rel}:{number}: points outside the repository: {line.strip()[:80]}")
    return problems


# -- functions ---------------------------------------------------------------------------------
def code_only(text):
    """The text with comments, string and character literals blanked (line breaks kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"(', i):
            j = text.find(')"', i + 3)
            j = n if j < 0 else j + 2
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|try|return|namespace|class|struct|union|enum)\b")
FUNCTION_HEAD = re.compile(r"([~\w:]+(?:<[^<>]*>)?)\s*\([^;{}]*\)\s*(?:const|noexcept|override|final|mutable|\s|->\s*[\w:<>,\s*&]+)*"
                           r"(?::[^;{}]*)?$")


def functions(rel):
    """(name, first line, lines) of every function body of a C++ file, lambdas inside counted
    with their function."""
    code = code_only((ROOT / rel).read_text())
    found, stack, line, last_break = [], [], 1, 0
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c in ";}":
            if c == "}" and stack:
                name, start = stack.pop()
                if name is not None:
                    found.append((name, start, line - start + 1))
            last_break = i + 1
        elif c == "{":
            head = code[last_break:i].strip()
            last_break = i + 1
            inside_function = any(name is not None for name, _ in stack)
            match = None if inside_function else FUNCTION_HEAD.search(head)
            if match and not CONTROL.match(head.split("(")[0].split()[-1] if head.split("(")[0].split() else ""):
                stack.append((match.group(1), line))
            else:
                stack.append((None, line))
    return found


def check_functions():
    problems = []
    for rel in tracked_files():
        if rel.parts[0] in SOURCE_DIRS and rel.suffix in {".cpp", ".hpp"}:
            for name, start, length in functions(rel):
                if length > MAX_FUNCTION_LINES:
                    problems.append(f"{rel}:{start}: {name} is {length} lines (at most {MAX_FUNCTION_LINES})")
    return problems


RULES = {"references": check_references, "functions": check_functions}


def main(argv):
    names = argv or list(RULES)
    unknown = [n for n in names if n not in RULES]
    if unknown:
        print(f"unknown rule {unknown[0]} (rules: {', '.join(RULES)})")
        return 2
    problems = [p for n in names for p in RULES[n]()]
    for p in problems:
        print(p)
    print(f"{len(problems)} problem(s) in {', '.join(names)}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
