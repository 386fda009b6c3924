"""The gyrify tools as one package: `gyrify_tools` when installed (pyproject.toml), the folder
tools/ of a checkout, whose scripts import it as `tools` (tools/README.md)."""
