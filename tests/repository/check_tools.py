#!/usr/bin/python3
"""The one rule of the Python tools (tools/README.md), checked on the committed tree:

  rule             every tool under tools/ names /usr/bin/python3 (the pvbatch script pvbatch),
                   can run as a file, imports no third-party module but through tools/_require.py,
                   and has its command in pyproject.toml; the reader imports none at the top; the
                   modules _require.py names are the ones pyproject.toml declares and
                   tools/install-deps.sh installs
  without_modules  under a Python that has none of numpy, h5py, matplotlib, PyYAML and ParaView
                   (a venv without the system's packages), every tool's --help exits 0, and a run
                   ends with one line naming what is missing and exit 2, never a traceback
  package          the package installs offline into a venv made with --system-site-packages, as
                   tools/README.md says (a copy and an editable install), every command answers
                   --help, the installed plot and comparison tools read a result file, and the
                   gyrify program is found through $GYRIFY and PATH

    tests/repository/check_tools.py [RULE ...]    (all rules when none is named)

Prints one line per violation and exits 1 if there is any; 77 (ctest: skipped) when the package
rule finds no venv or pip (tools/install-deps.sh installs python3-venv and python3-pip).
"""
import ast
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib

import check_repository

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOOLS = ROOT / "tools"
INTERPRETER = "#!/usr/bin/python3"
PVBATCH = {pathlib.Path("tools/render_paraview.py"): "#!/usr/bin/env pvbatch"}
# Tools that need none of the modules (the standard library and the gyrify program only): run
# without arguments they do their work, so only their --help is run here.
NO_MODULES = {pathlib.Path("tools/key_tables.py")}
NOT_INSTALLED = ("tools/bench/",)  # stays in the checkout (tools/README.md)
SKIPPED = 77


def tracked_python():
    return [rel for rel in check_repository.tracked_files() if rel.parts[0] == "tools" and rel.suffix == ".py"]


def is_tool(rel):
    return 'if __name__ == "__main__":' in (ROOT / rel).read_text()


def tools():
    return [rel for rel in tracked_python() if is_tool(rel)]


def third_party_imports(tree, top_level_only):
    """(line, module) of every absolute import of a module outside the standard library."""
    nodes = tree.body if top_level_only else ast.walk(tree)
    found = []
    for node in nodes:
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            names = [node.module]
        found += [(node.lineno, n) for n in names if n.split(".")[0] not in sys.stdlib_module_names]
    return found


def project():
    """The [project] table of pyproject.toml (empty without one)."""
    if not (ROOT / "pyproject.toml").is_file():
        return {}
    with open(ROOT / "pyproject.toml", "rb") as f:
        return tomllib.load(f).get("project", {})


def entry_points():
    """{command: "gyrify_tools.module:function"} of pyproject.toml."""
    return project().get("scripts", {})


def command_of(rel):
    """The command of a tool and its entry point: tools/study/map_cost.py -> gyrify-map-cost,
    gyrify_tools.study.map_cost:main."""
    module = ".".join(("gyrify_tools",) + rel.with_suffix("").parts[1:])
    return "gyrify-" + rel.stem.replace("_", "-"), f"{module}:main"


def required_modules():
    """{import name: (Debian package, registry name)} of tools/_require.py (empty without it)."""
    if not (TOOLS / "_require.py").is_file():
        return {}
    sys.path.insert(0, str(TOOLS))
    import _require
    return _require.MODULES


# -- rule --------------------------------------------------------------------------------------
def check_tool(rel):
    text = (ROOT / rel).read_text()
    problems = []
    first = text.splitlines()[0]
    wanted = PVBATCH.get(rel, INTERPRETER)
    if first != wanted:
        problems.append(f"{rel}:1: the first line is {first!r}, the rule says {wanted!r} (tools/README.md)")
    mode = subprocess.run(["git", "ls-files", "-s", str(rel)], cwd=ROOT, capture_output=True, text=True).stdout.split()
    if rel not in PVBATCH and mode and mode[0] != "100755":
        problems.append(f"{rel}: not executable (git mode {mode[0]}), yet run as {rel} ...")
    tree = ast.parse(text)
    for line, module in third_party_imports(tree, top_level_only=False):
        problems.append(f"{rel}:{line}: imports {module} itself: through tools/_require.py (require, pyplot)")
    if "\nif not __package__:" not in text:
        problems.append(f"{rel}: no `if not __package__:` lines: it cannot run as a file (tools/README.md)")
    if not any(isinstance(n, ast.FunctionDef) and n.name == "main" for n in tree.body):
        problems.append(f"{rel}: no main(): the command's entry point")
    return problems


def check_rule():
    problems = []
    found = tools()
    if not found:
        return ["tools/: no tool found"]
    for rel in found:
        problems += check_tool(rel)
    for rel in tracked_python():
        if rel not in found and rel.name != "__init__.py" and rel != pathlib.Path("tools/_require.py"):
            problems += [f"{rel}:{line}: a module the tools import imports {module} at its top: import it where "
                         "it is used, so that the names need nothing"
                         for line, module in third_party_imports(ast.parse((ROOT / rel).read_text()), True)]
    scripts = entry_points()
    wanted = {command_of(rel) for rel in found if rel not in PVBATCH and not str(rel).startswith(NOT_INSTALLED)}
    for command, target in sorted(wanted - set(scripts.items())):
        problems.append(f"pyproject.toml: [project.scripts] lacks {command} = \"{target}\"")
    for command, target in sorted(set(scripts.items()) - wanted):
        problems.append(f"pyproject.toml: [project.scripts] {command} = \"{target}\" is no tool of tools/")
    modules = required_modules()
    declared = set(project().get("dependencies", []))
    registry = {name for _, name in modules.values() if name}
    if declared != registry:
        problems.append(f"pyproject.toml: dependencies {sorted(declared)}, tools/_require.py names {sorted(registry)}")
    install = set(re.findall(r"[\w.+-]+", (ROOT / "tools/install-deps.sh").read_text()))
    for package in sorted({debian for debian, _ in modules.values()} |
                          {"python3-venv", "python3-pip", "python3-setuptools", "python3-wheel"}):
        if package not in install:
            problems.append(f"tools/install-deps.sh: does not install {package} (tools/_require.py, tools/README.md)")
    return problems


# -- without_modules ---------------------------------------------------------------------------
def bare_python(folder):
    """A venv of /usr/bin/python3 without the system's packages: no numpy, h5py, matplotlib, yaml."""
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--without-pip", folder], check=True)
    return os.path.join(folder, "bin", "python")


# The environment of every run: without the variables that would hand a venv's Python modules
# from elsewhere.
CLEAN = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "PYTHONUSERBASE", "GYRIFY")}


def run(cmd, cwd, env=None):
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=60, env=env or CLEAN)


def check_without_modules():
    problems = []
    with tempfile.TemporaryDirectory() as work:
        python = bare_python(os.path.join(work, "bare"))
        absent = [m for m in ("numpy", "h5py", "matplotlib", "yaml", "paraview")
                  if run([python, "-c", f"import {m}"], work).returncode == 0]
        if absent:
            return [f"the bare venv has {', '.join(absent)}: it cannot show what a tool does without them"]
        for rel in tools():
            name = rel.name
            out = run([python, str(ROOT / rel), "--help"], work)
            if out.returncode != 0 or not out.stdout.startswith("usage:") or "Traceback" in out.stdout + out.stderr:
                problems.append(f"{rel} --help without numpy: exit {out.returncode}, "
                                f"{(out.stderr.strip() or out.stdout.strip()).splitlines()[-1:]}")
            if rel in NO_MODULES:
                continue
            out = run([python, str(ROOT / rel)], work)
            lines = out.stderr.strip().splitlines()
            needs = "paraview" if rel in PVBATCH else "numpy"
            if out.returncode != 2 or len(lines) != 1 or not lines[0].startswith(f"{name}: needs ") or \
                    needs not in lines[0] or out.stdout or "Traceback" in out.stderr:
                problems.append(f"{rel} without numpy: exit {out.returncode}, stderr {lines[-3:]}: expected exit 2 "
                                f"and one line '{name}: needs ... {needs} ...'")
        reader = run([python, "-c", "import sys; sys.path.insert(0, sys.argv[1]); import gyrify_result as gr; "
                                    "print(gr.step.theta, gr.exit_code.usage)", str(TOOLS)], work)
        if reader.stdout.split() != ["theta", "2"]:
            problems.append(f"tools/gyrify_result.py: its names do not import without numpy: {reader.stderr.strip()}")
    return problems


# -- package -----------------------------------------------------------------------------------
def venv_with_pip(folder):
    """A venv made with --system-site-packages, as tools/README.md makes it; None without venv/pip."""
    made = subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", folder],
                          capture_output=True, text=True)
    python = os.path.join(folder, "bin", "python")
    if made.returncode != 0 or run([python, "-m", "pip", "--version"], folder).returncode != 0:
        return None
    return python


def copy_of_checkout(folder):
    """The files pip needs (pyproject.toml, tools/) and configs/, so that the copy is a checkout."""
    ignore = shutil.ignore_patterns("__pycache__")
    shutil.copy(ROOT / "pyproject.toml", folder)
    for name in ("tools", "configs"):
        shutil.copytree(ROOT / name, os.path.join(folder, name), ignore=ignore)


def tiny_result(python, path, work):
    """A result file of two cells and two stored fields, enough for gyrify-plot-run to draw."""
    script = """
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "w") as f:
    f["scene"] = np.bytes_("geometry: {width: 2.0, height: 1.0}\\n")
    f["status"] = np.bytes_("converged")
    f.attrs["theta_c"], f.attrs["theta_bifurcation"], f.attrs["curvature_threshold"] = 1.5, np.nan, 1.0
    f["mesh/nodes"] = np.array([[0, 0], [1, 0], [0, 1], [1, 1], [0, 2], [1, 2]], float)
    f["mesh/cells"] = np.array([[0, 1, 3, 2], [2, 3, 5, 4]], np.int64)
    f["mesh/region"] = np.array([0, 1], np.int32)
    f["fields/theta"] = np.array([1.0, 2.0])
    f["fields/displacement"] = np.zeros((2, 6, 2))
    f["steps/theta"] = np.array([1.0, 1.5, 2.0])
    f["steps/mean_sq_curvature"] = np.array([0.1, 1.0, 2.0])
"""
    return run([python, "-c", script, path], work)


def check_installed(python, work, problems, how):
    bin_dir = os.path.dirname(python)
    for command in sorted(entry_points()):
        out = run([os.path.join(bin_dir, command), "--help"], work)
        if out.returncode != 0 or not out.stdout.startswith("usage:"):
            problems.append(f"{how}: {command} --help: exit {out.returncode}, {out.stderr.strip()[-300:]}")
    result = os.path.join(work, "tiny.h5")
    made = tiny_result(python, result, work)
    if made.returncode != 0:
        return problems.append(f"{how}: writing a result with the venv's h5py failed: {made.stderr.strip()[-300:]}")
    out = run([os.path.join(bin_dir, "gyrify-plot-run"), result, "-o", os.path.join(work, "tiny")], work)
    if out.returncode != 0 or not all(os.path.exists(os.path.join(work, f"tiny_{k}.png")) for k in ("shapes",
                                                                                                   "observables")):
        problems.append(f"{how}: gyrify-plot-run drew nothing: exit {out.returncode}, {out.stderr.strip()[-300:]}")
    out = run([os.path.join(bin_dir, "gyrify-compare-results"), result, result], work)
    if out.returncode != 0 or "0 differ" not in out.stdout:
        problems.append(f"{how}: gyrify-compare-results of a file with itself: exit {out.returncode}, {out.stdout}")
    reader = run([python, "-c", "import gyrify_result as gr; import sys\n"
                                "with gr.Result(sys.argv[1]) as r: print(r.status, r.theta_c)", result], work)
    if reader.stdout.split() != ["converged", "1.5"]:
        problems.append(f"{how}: import gyrify_result in the venv: {reader.stdout.strip()} {reader.stderr.strip()}")


def gyrify_found(python, work, env):
    code = "from gyrify_tools._require import gyrify_program; print(gyrify_program())"
    return run([python, "-c", code], work, env).stdout.strip()


def check_package():
    problems = []
    pip = ["-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-deps", "--no-cache-dir", "--quiet"]
    env = dict(CLEAN, PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_INPUT="1")
    if not project():
        return ["pyproject.toml: none, so there is no package to install (tools/README.md)"]
    with tempfile.TemporaryDirectory() as work:
        python = venv_with_pip(os.path.join(work, "copy-env"))
        if python is None:
            print("SKIPPED: /usr/bin/python3 -m venv or pip is not there: tools/install-deps.sh installs python3-venv "
                  "and python3-pip")
            sys.exit(SKIPPED)
        source = os.path.join(work, "checkout")
        os.makedirs(source)
        copy_of_checkout(source)
        out = subprocess.run([python, *pip, source], cwd=work, capture_output=True, text=True, env=env)
        if out.returncode != 0:
            return [f"pip install (a copy) into a --system-site-packages venv failed: {out.stderr.strip()[-500:]}"]
        check_installed(python, work, problems, "installed copy")
        out = run([os.path.join(os.path.dirname(python), "gyrify-reproduce"), "--list"], work)
        if out.returncode != 2 or len(out.stderr.strip().splitlines()) != 1 or "checkout" not in out.stderr:
            problems.append(f"installed copy: gyrify-reproduce --list without a checkout: exit {out.returncode}, "
                            f"{out.stderr.strip()[-300:]}: expected one line and exit 2")
        # The lookup order (PATH, then $GYRIFY over it): an executable named gyrify in a folder put
        # first on PATH is found, never run (an empty script is enough for shutil.which).
        path_dir = os.path.join(work, "bin")
        os.makedirs(path_dir)
        with open(os.path.join(path_dir, "gyrify"), "w") as f:
            f.write("#!/bin/sh\n")
        os.chmod(os.path.join(path_dir, "gyrify"), 0o755)
        on_path = dict(env, PATH=path_dir + os.pathsep + env.get("PATH", ""))
        if gyrify_found(python, work, on_path) != os.path.join(path_dir, "gyrify"):
            problems.append("installed copy: gyrify on PATH is not the default gyrify program")
        if gyrify_found(python, work, dict(on_path, GYRIFY="/opt/gyrify/bin/gyrify")) != "/opt/gyrify/bin/gyrify":
            problems.append("installed copy: $GYRIFY is not the default gyrify program")

        python = venv_with_pip(os.path.join(work, "editable-env"))
        out = subprocess.run([python, *pip, "-e", source], cwd=work, capture_output=True, text=True, env=env)
        if out.returncode != 0:
            return problems + [f"pip install -e into a --system-site-packages venv failed: {out.stderr.strip()[-500:]}"]
        check_installed(python, work, problems, "editable install")
        where = run([python, "-c", "from gyrify_tools import _require; print(_require.checkout(needed=False))"], work)
        if os.path.realpath(where.stdout.strip()) != os.path.realpath(source):
            problems.append(f"editable install: its checkout is {where.stdout.strip() or where.stderr.strip()}, "
                            f"not {source}")
        if os.path.exists(os.path.join(source, "tools", "gyrify_tools.egg-info")):
            problems.append("pip install -e left gyrify_tools.egg-info in tools/ (pyproject.toml: build/python/)")
    return problems


RULES = {"rule": check_rule, "without_modules": check_without_modules, "package": check_package}

if __name__ == "__main__":
    sys.exit(check_repository.main(sys.argv[1:], RULES))
