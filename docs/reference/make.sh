#!/bin/sh
# Rewrites the --help blocks of the command reference (docs/reference/*.md) from the tool itself:
# the text between each `<!-- help: dodgebench COMMAND -->` and `<!-- end help -->` line, and
# nothing else. Run from anywhere after building: docs/reference/make.sh [path/to/dodgebench]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
tool=${1:-$root/build/bin/dodgebench}
exec python3 "$root/tests/docs/make_reference.py" --root "$root" --tool "$tool"
