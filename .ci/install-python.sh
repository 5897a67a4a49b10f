#!/usr/bin/env bash
# Creates reference/.venv (if missing) and installs reference/requirements.txt into it.
# Idempotent: a venv that already has every pinned version is left as it is.
# Used by .ci/run before `reference/.venv/bin/python reference/compare.py`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/reference/.venv"
req="$root/reference/requirements.txt"

if [ ! -x "$venv/bin/python" ]; then
    if ! python3 -m venv "$venv" 2>/dev/null; then
        # Debian's python3 needs python3-venv for ensurepip
        apt-get update -qq && apt-get install -y -qq python3-venv
        rm -rf "$venv"
        python3 -m venv "$venv"
    fi
fi

# every pinned "name==version" already installed? then there is nothing to do
missing=0
while read -r line; do
    line="${line%%#*}"; line="${line// /}"
    [ -z "$line" ] && continue
    name="${line%%==*}"; want="${line##*==}"
    have="$("$venv/bin/python" -c "import importlib.metadata as m,sys
try: print(m.version(sys.argv[1]))
except m.PackageNotFoundError: print('')" "$name")"
    if [ "$have" != "$want" ]; then missing=1; break; fi
done < "$req"

if [ "$missing" = 1 ]; then
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
        --only-binary=:all: -r "$req"
fi
echo "reference/.venv ready ($("$venv/bin/python" --version))"
