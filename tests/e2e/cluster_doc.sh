#!/bin/sh
# docs/cluster.md's GNU parallel block, run as it stands with N=4 shards (and
# fewer samples), in a scratch directory: its merged report must equal one
# unsharded run, byte for byte.
#
# usage: cluster_doc.sh CHUTEPERF REPO_ROOT
set -u
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
if ! command -v parallel >/dev/null 2>&1; then
    echo "FAIL GNU parallel is not installed (Debian package parallel): the docs' line cannot run"
    exit 1
fi
# the block after the marker, N=4, 40,000 samples
awk '/tests\/e2e\/cluster_doc.sh runs this block/ { on = 1; next } on && /^```sh/ { inblock = 1; next }
     inblock && /^```/ { exit } inblock { print }' "$root/docs/cluster.md" |
    sed 's/^N=100$/N=4/; s/--samples 10000000/--samples 40000/' >"$work/block.sh"
grep -q '^N=4$' "$work/block.sh" && grep -q '^parallel ' "$work/block.sh" && grep -q '^chuteperf merge ' "$work/block.sh" ||
    { echo "FAIL docs/cluster.md: the GNU parallel block is not where the test looks"; cat "$work/block.sh"; exit 1; }
mkdir "$work/bin" "$work/run"
ln -s "$exe" "$work/bin/chuteperf"
mkdir -p "$work/run/conf/examples"
cp "$root/conf/examples/t10-montecarlo.ini" "$work/run/conf/examples/"
(cd "$work/run" && PATH="$work/bin:$PATH" HOME="$work" sh -e "$work/block.sh") >"$work/log" 2>&1 &&
    ok "the docs' parallel block runs" || { bad "the docs' parallel block failed:"; cat "$work/log"; }
[ "$(ls "$work/run"/shard-*.state 2>/dev/null | wc -l)" -eq 4 ] && ok "4 shard states written" ||
    bad "shard states"
(cd "$work/run" && "$exe" montecarlo conf/examples/t10-montecarlo.ini --samples 40000 --seed 42 --quiet -o one.txt)
cmp -s "$work/run/report.txt" "$work/run/one.txt" && ok "the merged report of the docs' 4 shards equals one run" ||
    bad "merged report differs from one run"
echo "cluster_doc: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
