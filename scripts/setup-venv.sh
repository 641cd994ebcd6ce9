#!/usr/bin/env bash
# Create the virtual environment and install the harness into it (editable, with the test
# tools), once per change of pyproject.toml or constraints.txt. constraints.txt pins every
# package to the versions the tests passed with, so a fresh install resolves the same set.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
venv="$repo/.venv"
stamp="$venv/.harness-pyproject-hash"
hash=$(cat "$repo/pyproject.toml" "$repo/constraints.txt" | sha1sum | cut -d' ' -f1)
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$hash" ] && [ -x "$venv/bin/harness" ]; then
  exit 0
fi
echo "setup: installing Python dependencies into .venv (log: build/venv.log)"
mkdir -p "$repo/build"
python=${PYTHON:-python3}
[ -x "$venv/bin/python" ] || "$python" -m venv "$venv"
if ! { "$venv/bin/python" -m pip install -q --upgrade pip \
       && "$venv/bin/python" -m pip install -q -c "$repo/constraints.txt" -e "$repo[dev]"; } \
     > "$repo/build/venv.log" 2>&1; then
  tail -30 "$repo/build/venv.log" >&2
  echo "setup: pip install failed; full log in build/venv.log" >&2
  exit 1
fi
echo "$hash" > "$stamp"
