"""What a tool needs from the Python and the machine it runs on, in one place (tools/README.md):

  require("numpy", "yaml")   the third-party modules, imported; a missing one ends the tool with
                             one line on stderr saying how to get it, exit MISSING (2)
  pyplot()                   matplotlib.pyplot drawing to files (the Agg backend)
  gyrify_program()           the gyrify program a tool runs unless --gyrify names one
  checkout()                 the repository the tool runs from, for its configs/ and docs/

While a tool prints its --help a missing module does not end it: require() hands out a stand-in,
and only a use of it does.
"""
import importlib
import os
import shutil
import sys

# import name: (Debian 12 package, package-registry name); tools/install-deps.sh installs the
# Debian ones and pyproject.toml declares the registry ones (tests/repository/check_tools.py).
MODULES = {
    "numpy": ("python3-numpy", "numpy"),
    "h5py": ("python3-h5py", "h5py"),
    "matplotlib": ("python3-matplotlib", "matplotlib"),
    "yaml": ("python3-yaml", "PyYAML"),
    "paraview": ("python3-paraview", None),  # ParaView's own Python: the tool runs under pvbatch
    "vtk": ("python3-paraview", None),
}
MISSING = 2  # the exit code of a tool that lacks a module or the checkout (as for a usage error)

# The folder that holds the package: the repository in a checkout (or an editable install), the
# site-packages folder in a copied install.
ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))


def tool_name():
    return os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "gyrify tool"


def asks_for_help(argv=None):
    """-h, --help or an abbreviation of it before any "--"."""
    for arg in sys.argv[1:] if argv is None else argv:
        if arg == "--":
            return False
        if arg == "-h" or (len(arg) > 3 and "--help".startswith(arg)):
            return True
    return False


def stop(line):
    print(f"{tool_name()}: {line}", file=sys.stderr)
    sys.exit(MISSING)


def how_to_get(names):
    debian = " ".join(dict.fromkeys(MODULES.get(n.split(".")[0], (f"python3-{n}", n))[0] for n in names))
    registry = [MODULES.get(n.split(".")[0], (None, n))[1] for n in names]
    if None in registry:  # ParaView's modules come with its own interpreter
        return f"Debian: apt install {debian}, and run the tool with pvbatch"
    return (f"Debian: apt install {debian} and run the tool with /usr/bin/python3, or in a venv made by "
            f"/usr/bin/python3 -m venv --system-site-packages ENV; another Python: pip install "
            f"{' '.join(dict.fromkeys(registry))}")


class Absent:
    """Stands for a module that is missing while the tool prints its --help: a use of it ends the
    tool with the line require() would have printed."""

    def __init__(self, line):
        self._line = line

    def __getattr__(self, name):
        stop(self._line)


def require(*names):
    """The modules named (dotted names too), imported: one module for one name, else a tuple."""
    modules, missing, broken = [], [], []
    for name in names:
        try:
            modules.append(importlib.import_module(name))
            continue
        except ModuleNotFoundError as e:  # this module, or one it imports (numpy for h5py), is not there
            top = (e.name or name).split(".")[0]
            if top == name.split(".")[0] or top in MODULES:
                missing.append(top)
            else:
                broken.append(f"{name} does not import ({e})")
        except ImportError as e:  # there, but it fails to load (another numpy than it was built for)
            broken.append(f"{name} does not import ({str(e).splitlines()[0] if str(e) else 'ImportError'})")
        modules.append(None)
    if missing or broken:
        missing = list(dict.fromkeys(missing))
        line = "; ".join(([f"needs {', '.join(missing)}"] if missing else []) + broken)
        line += f" ({how_to_get(missing or [n for n, m in zip(names, modules) if m is None])})"
        if not asks_for_help():
            stop(line)
        modules = [Absent(line) if m is None else m for m in modules]
    return modules[0] if len(names) == 1 else tuple(modules)


def pyplot():
    """matplotlib.pyplot on the Agg backend (pictures to files, no display), through require."""
    matplotlib = require("matplotlib")
    if isinstance(matplotlib, Absent):
        return matplotlib
    matplotlib.use("Agg")
    return require("matplotlib.pyplot")


def gyrify_program():
    """The gyrify program: $GYRIFY, else build/gyrify of the checkout the tool runs from, else
    gyrify on PATH (else the name, for the error to show)."""
    if os.environ.get("GYRIFY"):
        return os.environ["GYRIFY"]
    built = os.path.join(ROOT, "build", "gyrify")
    if os.access(built, os.X_OK):
        return built
    return shutil.which("gyrify") or (built if checkout(needed=False) else "gyrify")


def checkout(needed=True):
    """The repository the tool runs from (its configs/, docs/, build/). A tool installed as a copy
    (pip install without -e) has none: where it is needed, one line and exit MISSING; with
    needed=False, None."""
    if os.path.isdir(os.path.join(ROOT, "configs")) and os.path.isfile(os.path.join(ROOT, "tools", "_require.py")):
        return ROOT
    if needed and not asks_for_help():
        stop("needs the gyrify repository's configs/ and docs/: install the tools with pip install -e CHECKOUT "
             "(tools/README.md), or run CHECKOUT/tools/... from a checkout")
    return None if not needed else ROOT


def add_gyrify_option(parser):
    """--gyrify PATH, its default gyrify_program()."""
    parser.add_argument("--gyrify", default=gyrify_program(), metavar="PATH",
                        help="the gyrify program (default: $GYRIFY, else build/gyrify of the checkout, else gyrify "
                             "on PATH)")
