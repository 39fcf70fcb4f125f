"""Provenance of generated data: the FMU (GUID, version, sha256), the tools' versions, the git
commit of the project, the command line, and writers of CSV files that carry it in their header.

A CSV written by `write_csv` starts with lines `# key: value` (read it with
`numpy.genfromtxt(..., comments="#", delimiter=",", names=True)` or
`pandas.read_csv(..., comment="#")`), then one header row of column names, then the rows."""

import csv
import datetime
import hashlib
import json
import os
import platform
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def _git(*args):
    try:
        out = subprocess.run(["git", "-C", ROOT, *args], capture_output=True, text=True, timeout=10)
        return out.stdout.strip() if out.returncode == 0 else ""
    except (OSError, subprocess.SubprocessError):
        return ""


def environment(fmu_path):
    """Facts about the FMU and the tools that produced a data file."""
    import fmpy
    import matplotlib
    import numpy
    from fmpy import read_model_description

    md = read_model_description(fmu_path)
    with open(fmu_path, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    commit = _git("rev-parse", "HEAD")
    dirty = bool(_git("status", "--porcelain", "--untracked-files=no"))
    return {
        "fmu": os.path.relpath(os.path.abspath(fmu_path), ROOT) if os.path.abspath(fmu_path).startswith(ROOT)
        else os.path.abspath(fmu_path),
        "fmu_guid": md.guid,
        "fmu_version": md.version,
        "fmu_generation_tool": md.generationTool,
        "fmu_sha256": digest,
        "fmi_version": md.fmiVersion,
        "project_commit": commit + (" (with uncommitted changes)" if dirty else ""),
        "python": platform.python_version(),
        "fmpy": fmpy.__version__,
        "numpy": numpy.__version__,
        "matplotlib": matplotlib.__version__,
        "platform": platform.platform(),
        "command": " ".join([os.path.basename(sys.argv[0])] + sys.argv[1:]),
        "created": datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat(),
    }


def _format(value):
    if isinstance(value, float):
        return f"{value:.8g}"
    if isinstance(value, (dict, list, tuple)):
        return json.dumps(value, sort_keys=True, default=str)
    return str(value)


def write_csv(path, columns, rows, provenance):
    """Writes `rows` (sequences in the order of `columns`) under a `# key: value` header."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="", encoding="utf-8") as f:
        for key, value in provenance.items():
            text = _format(value).replace("\n", " ")
            f.write(f"# {key}: {text}\n")
        writer = csv.writer(f)
        writer.writerow(columns)
        for row in rows:
            writer.writerow([_format(v) if isinstance(v, float) else v for v in row])
    return path


def read_csv_header(path):
    """The `# key: value` header of a file written by `write_csv`, as a dict of strings."""
    header = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.startswith("# "):
                break
            key, _, value = line[2:].rstrip("\n").partition(": ")
            header[key] = value
    return header
