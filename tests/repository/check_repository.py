#!/usr/bin/env python3
"""Rules of the repository that a reader relies on, checked on the committed tree:

  references   nothing points to a file outside the repository (the physics is docs/physics.md)
  paths        every repository file the docs, configs, tools and sources name is tracked (a file
               only on one machine, e.g. caught by a .gitignore pattern, is absent from a clone)
  functions    no function in apps/, solvers/, engine/ or jobs/ longer than MAX_FUNCTION_LINES
  schema       no result dataset or attribute name spelled outside the schema
               (engine/io/ResultSchema.hpp and its Python twin tools/gyrify_result.py)
  quoted       the install and run figures README.md and the quickstart scene quote are those
               of the latest fresh-machine run recorded in docs/install.md

    tests/repository/check_repository.py [RULE ...]    (all rules when none is named)

Prints one line per violation (file:line: what) and exits 1 if there is any.
"""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
MAX_FUNCTION_LINES = 60
SOURCE_DIRS = ("apps", "solvers", "engine", "jobs")


def tracked_files():
    """The files git tracks (the committed tree, plus what is staged)."""
    listing = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    return [pathlib.Path(line) for line in listing.splitlines() if (ROOT / line).is_file()]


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


# -- paths -------------------------------------------------------------------------------------
NAMED_PATH = re.compile(r"(?<![\w/.-])((?:apps|configs|docs|engine|jobs|solvers|tests|tools|\.ci)/[\w./+-]*\w"
                        r"\.(?:yaml|py|md|cpp|hpp|sh|png|txt|cmake))\b")


def check_paths():
    tracked = set(tracked_files())
    problems = []
    for rel in sorted(tracked):
        if rel.suffix not in {".md", ".cpp", ".hpp", ".py", ".sh", ".yaml", ".txt"}:
            continue
        for number, line in enumerate((ROOT / rel).read_text(errors="replace").splitlines(), 1):
            problems += [f"{rel}:{number}: names {m.group(1)}, which git does not track"
                         for m in NAMED_PATH.finditer(line) if pathlib.Path(m.group(1)) not in tracked]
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
            stack.append((match.group(1), line) if match and not CONTROL.search(head.split("(")[0]) else (None, line))
    return found


def check_functions():
    problems = []
    for rel in tracked_files():
        if rel.parts[0] in SOURCE_DIRS and rel.suffix in {".cpp", ".hpp"}:
            for name, start, length in functions(rel):
                if length > MAX_FUNCTION_LINES:
                    problems.append(f"{rel}:{start}: {name} is {length} lines (at most {MAX_FUNCTION_LINES})")
    return problems


# -- schema ------------------------------------------------------------------------------------
SCHEMA_HEADER = pathlib.Path("engine/io/ResultSchema.hpp")
SCHEMA_TWIN = pathlib.Path("tools/gyrify_result.py")
# Literals that equal a schema name but mean something else there (file, literal): the scene's
# observable groups, its keys, and the names of sweep axes and parameters.
OTHER_MEANINGS = {
    ("jobs/SlurmScript.cpp", "points"),  # the sweep's points/ folder
    ("jobs/SweepPoints.cpp", "points"),
    ("jobs/SweepSpec.cpp", "ranks"),  # the sweep key resources.ranks
    ("solvers/EnergyMerit.hpp", "energy"),  # the merit function's name in NOX
}


def header_schema():
    """{group: {name: value}} of the C++ header (string constants, string arrays, the enums)."""
    text = (ROOT / SCHEMA_HEADER).read_text()
    groups, namespaces = {}, []
    for line in text.splitlines():
        s = line.strip()
        if m := re.match(r"namespace (\w+) \{$", s):
            namespaces.append(m.group(1))
        elif re.match(r"\}  // namespace \w+$", s):
            namespaces.pop()
        elif m := re.match(r'inline constexpr char (\w+)\[\] = "([^"]*)";', s):
            groups.setdefault(".".join(namespaces) or "top", {})[m.group(1)] = m.group(2)
    # String arrays, of literals or of the names of their namespace's constants.
    for m in re.finditer(r"inline constexpr const char\* (\w+)\[\] = \{([^}]*)\};", text):
        opened = re.findall(r"^namespace (\w+) \{$|^\}  // namespace (\w+)$", text[:m.start()], re.M)
        stack = []
        for name_open, name_close in opened:
            stack.append(name_open) if name_open else stack.pop()
        group = ".".join(stack)
        items = re.findall(r'"([^"]*)"|(\w+)', m.group(2))
        groups.setdefault(group, {})[m.group(1)] = tuple(lit or groups[group][ident] for lit, ident in items)
    states = re.search(r"enum class PointState \{([^}]*)\}", text).group(1)
    groups["point_state"] = {k: int(v) for k, v in re.findall(r"(\w+) = (\d+)", states)}
    methods = re.search(r"enum class ExtrapolationMethod \{([^}]*)\}", text).group(1)
    groups["extrapolation_method"] = {k: int(v) for k, v in re.findall(r"(\w+) = (\d+)", methods)}
    exits = re.search(r"enum ExitCode : int \{(.*?)\};", text, re.S).group(1)
    groups["exit_code"] = {k[len("kExit"):].lower(): int(v) for k, v in re.findall(r"(kExit\w+) = (\d+)", exits)}
    return groups


def twin_schema():
    sys.path.insert(0, str(ROOT / "tools"))
    import gyrify_result as twin

    groups = {}
    for group in ("dataset", "step", "attribute", "timing", "term", "group", "status", "bifurcation_method",
                  "phase_map", "plate", "bilayer", "point_state", "extrapolation_method", "exit_code"):
        cls = getattr(twin, group)
        groups[group] = {k: v for k, v in vars(cls).items() if not k.startswith("_")}
    groups["top"] = {"status_codes_text": twin.status_codes_text,
                     "extrapolation_codes_text": twin.extrapolation_codes_text}
    return groups


def check_schema():
    problems = []
    header, twin = header_schema(), twin_schema()
    for group in sorted(set(header) | set(twin)):
        h, p = header.get(group, {}), twin.get(group, {})
        for name in sorted(set(h) | set(p)):
            if h.get(name) != p.get(name):
                problems.append(f"{SCHEMA_TWIN}: {group}.{name} is {p.get(name)!r}, the header says {h.get(name)!r}")
    names = {v for g in ("dataset", "step", "attribute", "phase_map", "plate", "bilayer") for v in header[g].values()
             if isinstance(v, str) and len(v) > 2}
    for rel in tracked_files():
        if rel.parts[0] not in SOURCE_DIRS or rel.suffix not in {".cpp", ".hpp"} or rel == SCHEMA_HEADER:
            continue
        for number, line in enumerate((ROOT / rel).read_text().splitlines(), 1):
            code = line.split("//")[0]
            for literal in re.findall(r'"((?:[^"\\]|\\.)*)"', code):
                if literal in names and (str(rel), literal) not in OTHER_MEANINGS:
                    problems.append(f'{rel}:{number}: "{literal}" is a result name: use engine/io/ResultSchema.hpp')
    return problems


# -- quoted ------------------------------------------------------------------------------------
# The latest "- Run N ..." bullet of docs/install.md, where the fresh-machine figures are recorded.
# Within one bullet: the gaps never cross the next "- Run N".
WITHIN = r"(?:(?!- Run \d).)*?"
RUN_FIGURES = (r"- Run (?P<run>\d+) " + WITHIN + r"exit 0 after (?P<total>\d+) s, ctest (?P<ctest>\d+) s \(unit (?P<unit>\d+), "
               r"integration (?P<integration>\d+), stability (?P<stability>\d+), slurm (?P<slurm>\d+)\)" + WITHIN +
               r"the quickstart converged, (?P<steps>\d+) steps, (?P<cuts>\d+) cuts, (?P<seconds>[\d.]+) s")
# Where they are quoted: (file, text with the figures' names in braces), whitespace-insensitive.
QUOTES = [
    ("README.md", "command (b) from scratch took {total} s"),
    ("README.md", "(run {run} of [docs/install.md](docs/install.md): ctest {ctest} s"),
    ("README.md", "the integration tests, {integration} s, and the stability tests, {stability} s"),
    ("README.md", "the SLURM sweep {slurm} s"),
    ("README.md", "{steps} steps, {cuts} step cuts, {seconds} s in the latest measurement (run {run} of"),
    ("configs/scenes/quickstart.yaml", "{steps} steps, {cuts} cuts, {seconds} s on one core"),
    ("configs/scenes/quickstart.yaml", "(docs/install.md, run {run})"),
]


def check_quoted():
    install = " ".join((ROOT / "docs/install.md").read_text().split())
    runs = list(re.finditer(RUN_FIGURES, install))
    if not runs:
        return ["docs/install.md: no '- Run N ...' bullet with the fresh-machine figures"]
    figures = max(runs, key=lambda m: int(m.group("run"))).groupdict()
    problems = []
    for rel, template in QUOTES:
        text = " ".join(re.sub(r"^# ?", "", line) for line in (ROOT / rel).read_text().splitlines())
        text = " ".join(text.split())
        if template.format(**figures) not in text:
            problems.append(f"{rel}: does not say '{template.format(**figures)}' (docs/install.md, run {figures['run']})")
    return problems


RULES = {"references": check_references, "paths": check_paths, "functions": check_functions, "schema": check_schema,
         "quoted": check_quoted}


def main(argv, rules=RULES):
    """Runs the rules named in argv (all when none is), one line per problem; tests/repository/
    check_tools.py runs its own rules through it."""
    names = argv or list(rules)
    unknown = [n for n in names if n not in rules]
    if unknown:
        print(f"unknown rule {unknown[0]} (rules: {', '.join(rules)})")
        return 2
    problems = [p for n in names for p in rules[n]()]
    for p in problems:
        print(p)
    print(f"{len(problems)} problem(s) in {', '.join(names)}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
