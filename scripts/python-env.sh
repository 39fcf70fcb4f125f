#!/usr/bin/env bash
# Creates (once) the project's Python virtual environment in .venv with pinned packages, and
# puts it first on PATH. Source it: `source scripts/python-env.sh`.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
stamp="$venv/.requirements"
if [ ! -x "$venv/bin/python" ] || ! cmp -s "$root/requirements.txt" "$stamp"; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --disable-pip-version-check -r "$root/requirements.txt"
    cp "$root/requirements.txt" "$stamp"
fi
export PATH="$venv/bin:$PATH"
