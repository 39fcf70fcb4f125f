"""The paper's numerical studies through the FMU, each a module with `NAME` and `main(argv)`
(`--out DIR --quick --fmu PATH --jobs N --no-progress`, see `studies.parser`); `run_all` runs
them all and `report` writes REPORT.md. `maglev-bridge study NAME` runs one."""

import importlib

STUDIES = ("tables", "tr06", "ziegler_nichols", "speed_sweep", "seismic", "constraints", "section_6_5", "converged",
           "rail_seeds", "vertical")
COMMANDS = STUDIES + ("report", "all")


def study_module(name: str):
    """The module of study `name` (one of COMMANDS; "all" is `run_all`)."""
    if name not in COMMANDS:
        raise ValueError(f"no study {name!r}; the studies are {', '.join(COMMANDS)}")
    return importlib.import_module(f".{'run_all' if name == 'all' else name}", __name__)
