"""The command line of the maglev-bridge package.

`maglev-bridge COMMAND`: the demo, the paper's studies, the Dask sweep and its plots, and the
packaged FMUs' paths; `maglev-bridge COMMAND --help` describes each."""

import argparse
import sys
from typing import List, Optional

from . import __version__

COMMANDS = {
    "demo": "the README's demo (four crossings, figures and summary) into a folder",
    "study": "one of the paper's studies (REPORT.md's), or all of them",
    "sweep": "a parameter study (TOML) on Dask: a local cluster or --scheduler ADDR",
    "sweep-plots": "the standard plots of a sweep's output folder",
    "fmu": "the packaged FMUs: --path prints where one is, for other tools",
}


def _top_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="maglev-bridge", description=__doc__.splitlines()[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="commands:\n" + "\n".join(f"  {n:12s} {h}" for n, h in COMMANDS.items()))
    p.add_argument("--version", action="version", version=f"maglev-bridge {__version__}")
    p.add_argument("command", choices=list(COMMANDS), metavar="COMMAND", help="one of the commands below")
    p.add_argument("arguments", nargs=argparse.REMAINDER, help="the command's own (COMMAND --help)")
    return p


def study(argv: List[str]) -> int:
    """`maglev-bridge study NAME [the study's options]`."""
    from .paper_studies import COMMANDS as STUDIES, study_module

    p = argparse.ArgumentParser(prog="maglev-bridge study",
                                description="Runs one of the paper's studies through the packaged FMU, or 'all' "
                                            "(then REPORT.md too); `maglev-bridge study NAME --help` lists its options "
                                            "(--out DIR, --quick, --jobs N, --fmu PATH, ...).")
    p.add_argument("name", choices=STUDIES, metavar="NAME", help=", ".join(STUDIES))
    p.add_argument("options", nargs=argparse.REMAINDER, help="the study's own options")
    args = p.parse_args(argv)
    module = study_module(args.name)
    sys.argv[0] = f"maglev-bridge study {args.name}"  # the study's own parser names itself by it
    module.main(args.options)  # a study's main returns its summary, not an exit code
    return 0


def fmu(argv: List[str]) -> int:
    """`maglev-bridge fmu [--path] [--model M] [--fmi-version V]`."""
    from .fmus import FOLDERS, MODELS, fmu_path, missing_binaries

    p = argparse.ArgumentParser(prog="maglev-bridge fmu",
                                description="The FMUs of this package (FMI 2.0 and 3.0, every platform's binary "
                                            "inside): --path prints one's path, else a list of them all.")
    p.add_argument("--path", action="store_true", help="print only the path of the FMU chosen below")
    p.add_argument("--model", default="MaglevBridge", choices=MODELS)
    p.add_argument("--fmi-version", default="2.0", choices=list(FOLDERS))
    args = p.parse_args(argv)
    if args.path:
        print(fmu_path(args.model, args.fmi_version))
        return 0
    for model in MODELS:
        for version in FOLDERS:
            try:
                path = fmu_path(model, version)
            except FileNotFoundError as e:
                print(f"{model} FMI {version}: {e}")
                continue
            missing = missing_binaries(path, version)
            print(f"{model} FMI {version}: {path}" + (f" (lacks {', '.join(missing)})" if missing else ""))
    return 0


# The extra that brings each optional module (pyproject.toml's optional-dependencies).
EXTRAS = {"matplotlib": "plots", "scipy": "plots", "dask": "dask", "distributed": "dask", "pyarrow": "dask",
          "bokeh": "dask", "libcosimpy": "cosim"}


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point of the console script; returns the exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = _top_parser().parse_args(argv)
    try:
        return _run(args.command, args.arguments)
    except ModuleNotFoundError as e:
        top = (e.name or "").split(".")[0]
        if top not in EXTRAS:
            raise
        print(f"maglev-bridge {args.command}: needs {top}, in the package's [{EXTRAS[top]}] extra: "
              f"pip install \"maglev-bridge[{EXTRAS[top]}]\" (or the wheel with [{EXTRAS[top]}])", file=sys.stderr)
        return 1


def _run(command: str, rest: List[str]) -> int:
    if command == "demo":
        from .demo import main as demo

        return demo(rest)
    if command == "study":
        return study(rest)
    if command == "sweep":
        from .sweep.cli import main as sweep

        return sweep(rest)
    if command == "sweep-plots":
        from .sweep.plots import main as plots

        return plots(rest)
    return fmu(rest)


if __name__ == "__main__":
    sys.exit(main())
