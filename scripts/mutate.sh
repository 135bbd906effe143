#!/bin/sh
# Mutation testing (scripts/mutate.py): seeded single-token bugs planted one
# at a time in a copy of sdk/src, plugins and host, each built and tested;
# prints the kill rate and the survivors.  Run by hand after setup.sh, not in
# CI: about 20 s a mutant on 2 cores (--coverage: a coverage pass first,
# then each mutant by the tests that execute its line).
#
#   sh scripts/mutate.sh --seed 1 --count 150
set -eu
cd "$(dirname "$0")/.."
if ! command -v python3 >/dev/null 2>&1; then
    echo "mutate: needs python3 (Debian: apt-get install python3)" >&2
    exit 2
fi
exec python3 scripts/mutate.py "$@"
