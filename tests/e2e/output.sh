#!/bin/sh
# What -o may replace, through the real program: devices and FIFOs are
# written through in place, a symbolic link's target is replaced and the link
# kept, an existing file keeps its mode and owner, hard links stay linked, an
# input file is never overwritten, a failed case still writes the file, and
# no temporary file is left behind.  Every command that writes a file
# (run, check, timeline, list, describe, plot) goes through the same code.
#
# usage: output.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
t10=$root/conf/systems/t10.ini
cd "$work" || exit 1
no_temp() { [ -z "$(find "$work" -name '.chuteperf-*')" ]; }

# Devices: written through, still devices afterwards.
"$exe" run "$t10" --format csv -o /dev/null >out 2>err
[ $? -eq 0 ] && [ -c /dev/null ] && [ ! -s out ] && ok "-o /dev/null: exit 0, still a device" || bad "-o /dev/null: $(cat err)"
if [ -c /dev/full ]; then
    "$exe" run "$t10" --format csv -o /dev/full >out 2>err
    [ $? -eq 3 ] && [ -c /dev/full ] && grep -q "^chuteperf: '/dev/full': cannot write the results: No space left on device" err &&
        ok "-o /dev/full: exit 3, ENOSPC named, still a device" || bad "-o /dev/full: $(cat err)"
    for cmd in "check $t10" "timeline $t10" "list" "describe static_line"; do
        # shellcheck disable=SC2086
        "$exe" $cmd -o /dev/full >out 2>err
        [ $? -eq 3 ] && grep -q "No space left on device" err && ok "$cmd -o /dev/full: exit 3" || bad "$cmd -o /dev/full: $(cat err)"
    done
fi

# A FIFO: written through to its reader, still a FIFO.
mkfifo fifo
cat fifo >from_fifo &
reader=$!
"$exe" run "$t10" --format csv -o fifo 2>err
rc=$?
wait $reader
[ $rc -eq 0 ] && [ -p fifo ] && [ "$(wc -l <from_fifo)" -eq 13 ] && ok "-o FIFO: written through, still a FIFO" || bad "-o FIFO: exit $rc $(cat err)"

# A symbolic link: the target is replaced, the link kept; a dangling link
# is refused (it would create a file wherever it points).
mkdir dir
echo old >dir/target
ln -s dir/target link
"$exe" run "$t10" --format csv -o link 2>err
[ $? -eq 0 ] && [ -L link ] && [ "$(readlink link)" = dir/target ] && [ "$(wc -l <dir/target)" -eq 13 ] &&
    ok "-o symlink: target replaced, link kept" || bad "-o symlink: $(cat err)"
ln -s dir/new dangling
"$exe" run "$t10" --format csv -o dangling 2>err
[ $? -eq 3 ] && [ -L dangling ] && [ ! -e dir/new ] && grep -q "'dangling': a symbolic link to 'dir/new', which does not exist" err &&
    ok "-o dangling symlink: refused (exit 3), nothing created" || bad "-o dangling symlink: $(cat err)"
ln -s dangling to_dangling
"$exe" run "$t10" --format csv -o to_dangling 2>err
[ $? -eq 3 ] && [ ! -e dir/new ] && ok "-o a link to a dangling link: refused" || bad "-o link to dangling: $(cat err)"
ln -s "$work/link" link2
"$exe" run "$t10" --format csv --units si -o link2 2>err
[ $? -eq 0 ] && [ -L link2 ] && [ -L link ] && grep -q '^system,release_altitude_m' dir/target &&
    ok "-o link to a link: the final target replaced" || bad "-o link to a link: $(cat err)"

# An existing file keeps its mode, and (as root) its owner.
echo old >private
chmod 0600 private
"$exe" run "$t10" -o private 2>err
[ $? -eq 0 ] && [ "$(stat -c %a private)" = 600 ] && ok "-o keeps mode 0600" || bad "-o mode: $(stat -c %a private) $(cat err)"
chmod 0640 private
"$exe" run "$t10" -o private 2>err
[ "$(stat -c %a private)" = 640 ] && ok "-o keeps mode 0640" || bad "-o mode 0640: $(stat -c %a private)"
if [ "$(id -u)" -eq 0 ]; then
    chown 65534:65534 private
    "$exe" run "$t10" -o private 2>err
    [ $? -eq 0 ] && [ "$(stat -c %u:%g private)" = 65534:65534 ] && ok "-o keeps the owner (as root)" ||
        bad "-o owner: $(stat -c %u:%g private) $(cat err)"
fi
umask 077
"$exe" run "$t10" -o new_file 2>err
[ "$(stat -c %a new_file)" = 600 ] && ok "a new file gets the umask's mode" || bad "new file mode $(stat -c %a new_file)"
umask 022

# A file of one link is replaced whole (renamed over): a reader that has it
# open keeps reading the old file, never a half-written one.
echo old >single
exec 3<single
"$exe" run "$t10" --format csv -o single 2>err
[ $? -eq 0 ] && [ "$(cat <&3)" = old ] && [ "$(wc -l <single)" -eq 13 ] &&
    ok "-o a file of one link: replaced by rename, an open reader sees the old one" || bad "-o single link: $(cat err)"
exec 3<&-

# Hard links stay linked and both see the new content.
echo old >hard1
ln hard1 hard2
"$exe" run "$t10" --format csv -o hard2 2>err
[ $? -eq 0 ] && [ "$(stat -c %h hard1)" -eq 2 ] && [ "$(wc -l <hard1)" -eq 13 ] && cmp -s hard1 hard2 &&
    ok "-o hard link: rewritten in place, still linked" || bad "-o hard link: $(cat err)"

# An input file is never the output: refused with exit 2, before anything
# is written, whichever name reaches it.
cp "$t10" input.ini
cp input.ini input.orig
ln -s input.ini input_link
ln input.ini input_hard
for target in input.ini input_link input_hard "./input.ini"; do
    "$exe" run "$t10" input.ini -o "$target" >out 2>err
    [ $? -eq 2 ] && cmp -s input.ini input.orig && [ ! -s out ] &&
        grep -q "^chuteperf: '$target' is the input file 'input.ini': refusing to write the results over it" err &&
        ok "-o $target (the input): exit 2, untouched" || bad "-o $target: $(cat err)"
done
"$exe" timeline input.ini -o input_link >out 2>err
[ $? -eq 2 ] && cmp -s input.ini input.orig && ok "timeline -o the input: exit 2" || bad "timeline -o input: $(cat err)"
if command -v gnuplot >/dev/null 2>&1; then
    cp input.ini chart.svg
    "$exe" plot chart.svg -o chart.svg >out 2>err
    [ $? -eq 2 ] && cmp -s chart.svg input.orig && ok "plot -o the input: exit 2" || bad "plot -o input: $(cat err)"
fi

# Exit 1 (a case failed): the file is written, the failed cases carry their
# error.
sed 's/^weight = 250 lb/weight = 0.5 lb/; s/^nominal_diameter = 35 ft/nominal_diameter = 300 ft/' \
    "$root/tests/conf/base.ini" >no_fill.ini
echo old >partial.csv
"$exe" run no_fill.ini --format csv -o partial.csv 2>err
[ $? -eq 1 ] && [ "$(wc -l <partial.csv)" -eq 5 ] && [ "$(grep -c 'Eqn 3 has no root' partial.csv)" -eq 4 ] &&
    ok "exit 1: the file is written, each failed row with its error" || bad "exit 1 output: $(cat err)"

# Not a file: a directory; a missing directory.
"$exe" run "$t10" -o dir >out 2>err
[ $? -eq 3 ] && grep -q "'dir': is a directory" err && [ -d dir ] && ok "-o a directory: exit 3" || bad "-o dir: $(cat err)"
"$exe" run "$t10" -o no/such/file >out 2>err
[ $? -eq 3 ] && grep -q "'no/such/file': its directory 'no' does not exist" err && ok "-o in a missing directory: exit 3" || bad "-o missing dir: $(cat err)"

# The process's own descriptors: written through, as the shell set them up.
"$exe" run "$t10" --format csv -o /dev/stdout 2>err | cat >piped
[ "$(wc -l <piped)" -eq 13 ] && ok "-o /dev/stdout into a pipe" || bad "-o /dev/stdout | cat: $(cat err)"
"$exe" run "$t10" --format csv -o /dev/stderr 2>stderr_copy >stdout_copy
[ "$(grep -vc '^chuteperf: warning: ' stderr_copy)" -eq 13 ] && [ ! -s stdout_copy ] &&
    grep -v '^chuteperf: warning: ' stderr_copy | head -n 1 | grep -q '^system,' &&
    ok "-o /dev/stderr: the CSV on standard error" || bad "-o /dev/stderr"
echo PREVIOUS >log.txt
"$exe" check "$t10" -o /dev/stdout >>log.txt 2>err
[ $? -eq 0 ] && [ "$(head -n 1 log.txt)" = PREVIOUS ] && [ "$(wc -l <log.txt)" -eq 2 ] &&
    ok "-o /dev/stdout >> log: appended, not replaced" || bad "-o /dev/stdout >> log: $(cat log.txt) $(cat err)"
"$exe" check "$t10" -o /dev/fd/3 3>>log.txt 2>err
[ $? -eq 0 ] && [ "$(wc -l <log.txt)" -eq 3 ] && ok "-o /dev/fd/3 3>>log: appended" || bad "-o /dev/fd/3: $(cat err)"
"$exe" check "$t10" -o /dev/fd/x >out 2>err
[ $? -eq 3 ] && [ ! -s out ] && grep -q "^chuteperf: '/dev/fd/x': cannot create a temporary file beside it" err &&
    ok "-o /dev/fd/x: not a descriptor, not stdin" || bad "-o /dev/fd/x: $(cat err)"
# With standard input closed, the descriptor -o /dev/stdout is given is 0.
"$exe" check "$t10" -o /dev/stdout <&- >out 2>err
[ $? -eq 0 ] && grep -q ': ok: T-10' out && ok "-o /dev/stdout with stdin closed" || bad "-o /dev/stdout, stdin closed: $(cat err)"
"$exe" check "$t10" -o /dev/fd/0000000001 >out 2>err
[ $? -eq 0 ] && grep -q ': ok: T-10' out && ok "-o /dev/fd/0000000001: standard output" || bad "-o /dev/fd/0000000001: $(cat err)"
"$exe" check "$t10" -o /proc/self/fd/2147483648 >out 2>err
[ $? -eq 3 ] && [ ! -s out ] && ok "-o /proc/self/fd/2147483648: no such descriptor, refused" || bad "-o /proc/self/fd/2147483648: $(cat err)"
"$exe" check "$t10" -o /dev/fd/123456789012 >out 2>err
[ $? -eq 3 ] && [ ! -s out ] && ok "-o /dev/fd/<too many digits>: refused" || bad "-o /dev/fd/long: $(cat err)"
"$exe" check "$t10" -o /proc/self/fd/7 2>err
[ $? -eq 3 ] && grep -q "'/proc/self/fd/7': descriptor 7 is not open" err && ok "-o a closed descriptor: exit 3" || bad "closed fd: $(cat err)"
cp "$t10" own.ini
"$exe" run own.ini -o /dev/stdout >>own.ini 2>err
[ $? -eq 2 ] && cmp -s own.ini "$t10" && ok "-o /dev/stdout >> the input: refused" || bad "-o /dev/stdout >> input: $(cat err)"

# What the program runs is never the output: a plugin it loads, itself.
plugin_dir=$(dirname "$exe")/plugins
if [ -f "$plugin_dir/static_line.so" ]; then
    cp "$plugin_dir/static_line.so" plugin.before
    "$exe" run "$root/tests/conf/base.ini" -o "$plugin_dir/static_line.so" >out 2>err
    [ $? -eq 2 ] && cmp -s plugin.before "$plugin_dir/static_line.so" &&
        grep -q "is the input file '.*static_line.so'" err && ok "-o a plugin the chain loads: exit 2" ||
        bad "-o a loaded plugin: $(cat err)"
    "$exe" describe static_line -o "$plugin_dir/static_line.so" >out 2>err
    [ $? -eq 2 ] && cmp -s plugin.before "$plugin_dir/static_line.so" && ok "describe -o its plugin: exit 2" ||
        bad "describe -o its plugin: $(cat err)"
fi
cp "$exe" exe.before
"$exe" run "$t10" -o "$exe" >out 2>err
[ $? -eq 2 ] && cmp -s exe.before "$exe" && grep -q "is the input file 'the program itself'" err &&
    ok "-o the program itself: exit 2" || bad "-o the program: $(cat err)"

# Names: as long as the file system allows; messages that say what is wrong.
long=$(printf 'a%.0s' $(seq 250)).csv
"$exe" run "$t10" --format csv -o "$long" 2>err
[ $? -eq 0 ] && [ "$(wc -l <"$long")" -eq 13 ] && ok "a 254-byte file name" || bad "long name: $(cat err)"
"$exe" run "$t10" -o input.ini/x >out 2>err
[ $? -eq 3 ] && grep -q "^chuteperf: 'input.ini/x': Not a directory" err && ok "-o FILE/x: 'Not a directory'" || bad "-o FILE/x: $(cat err)"
"$exe" run "$t10" -o new.csv/ >out 2>err
[ $? -eq 3 ] && grep -q "'new.csv/': not a file name (it ends in '/')" err && ok "-o NAME/: refused" || bad "-o NAME/: $(cat err)"

# /dev/fd/2147483647 names a descriptor (INT_MAX), which is not open: exit 3,
# said so; one more is no descriptor, and is a path.
"$exe" run "$t10" --format csv -o /dev/fd/2147483647 >/dev/null 2>"$work/err"
[ $? -eq 3 ] && grep -q "'/dev/fd/2147483647': descriptor 2147483647 is not open" "$work/err" &&
    ok "-o /dev/fd/INT_MAX: a descriptor that is not open, exit 3" || bad "/dev/fd/INT_MAX: $(cat "$work/err")"

# With standard input closed the temporary file may be descriptor 0: a
# descriptor, written and renamed as any other.
rm -f "$work/closed.csv"
"$exe" run "$t10" --format csv -o "$work/closed.csv" 0<&- 2>"$work/err" &&
    [ "$(wc -l <"$work/closed.csv")" -eq 13 ] && ok "standard input closed: -o written (13 lines)" ||
    bad "stdin closed: $(cat "$work/err")"

# A shared sticky directory (as /tmp): another user's link there is not
# followed, even by root, whose writes the kernel's fs.protected_symlinks
# would not stop when it is off; the caller's own link is.
mkdir shared && chmod 1777 shared
echo private >private_target
chmod 600 private_target
ln -s "$work/private_target" shared/own_link
"$exe" run "$t10" --format csv -o shared/own_link 2>err
[ $? -eq 0 ] && [ "$(wc -l <private_target)" -eq 13 ] && ok "sticky directory: the caller's own link followed" ||
    bad "sticky own link: $(cat err)"
echo private >private_target
if [ "$(id -u)" -eq 0 ]; then
    ln -s "$work/private_target" shared/planted
    chown -h 65534:65534 shared/planted
    for cmd in "run $t10" "check $t10" "describe static_line" "list"; do
        # shellcheck disable=SC2086
        "$exe" $cmd -o shared/planted >out 2>err
        [ $? -eq 3 ] && [ "$(cat private_target)" = private ] && grep -q "'shared/planted': the symbolic link 'planted' is in a sticky directory.*uid 65534.*not followed" err &&
            ok "$cmd -o another user's link in a sticky directory: refused, exit 3" || bad "$cmd -o planted link: $(cat err)"
    done
    mkdir private_dir && chmod 700 private_dir && echo secret >private_dir/file
    ln -s "$work/private_dir" shared/planted_dir
    chown -h 65534:65534 shared/planted_dir
    "$exe" run "$t10" -o shared/planted_dir/file >out 2>err
    [ $? -eq 3 ] && [ "$(cat private_dir/file)" = secret ] && grep -q "not followed" err &&
        ok "another user's link to a directory, on the way: refused" || bad "planted dir link: $(cat err)"
    ln -s "$work/private_dir/new" shared/planted_new
    chown -h 65534:65534 shared/planted_new
    "$exe" run "$t10" -o shared/planted_new >out 2>err
    [ $? -eq 3 ] && [ ! -e private_dir/new ] && ok "another user's dangling link: refused, nothing created" || bad "planted dangling: $(cat err)"
fi

# A read-only file is not replaced without --force; with it, it keeps its mode.
echo old >readonly.csv
chmod 444 readonly.csv
"$exe" run "$t10" --format csv -o readonly.csv >out 2>err
[ $? -eq 3 ] && [ "$(cat readonly.csv)" = old ] && grep -q "'readonly.csv' is read-only (mode 0444): not replaced (--force replaces it)" err &&
    ok "-o a 0444 file: refused, exit 3" || bad "-o 0444: $(cat err)"
"$exe" run "$t10" --format csv -o readonly.csv --force >out 2>err
[ $? -eq 0 ] && [ "$(wc -l <readonly.csv)" -eq 13 ] && [ "$(stat -c %a readonly.csv)" = 444 ] &&
    ok "--force: replaced, still 0444" || bad "--force: $(cat err)"

# Two outputs of one command: told apart by identity, whatever the names,
# before anything is written; installed together.
mc=$root/conf/examples/t10-montecarlo.ini
echo previous >rep.csv
for pair in "rep.csv ./rep.csv" "rep.csv $work/rep.csv" "rep.csv dir/../rep.csv" "new_rep.csv ./new_rep.csv" "- /dev/stdout"; do
    set -- $pair
    "$exe" montecarlo "$mc" --samples 20 --quiet -o "$1" --raw "$2" >out 2>err
    [ $? -eq 2 ] && [ "$(cat rep.csv)" = previous ] && [ ! -e new_rep.csv ] && grep -q "the same destination" err &&
        ok "montecarlo -o $1 --raw $2: refused, exit 2" || bad "montecarlo -o $1 --raw $2: $(cat err)"
done
ln -s rep.csv rep_link.csv
"$exe" montecarlo "$mc" --samples 20 --quiet -o rep_link.csv --raw rep.csv >out 2>err
[ $? -eq 2 ] && [ "$(cat rep.csv)" = previous ] && ok "montecarlo -o LINK --raw its target: refused" || bad "mc link: $(cat err)"
rm -f x
"$exe" simulate "$t10" --altitude '1000 ft' --speed '130 kt' -o x --history ./x >out 2>err
[ $? -eq 2 ] && [ ! -e x ] && grep -q "the same destination" err && ok "simulate -o x --history ./x, x new: refused" || bad "simulate -o x --history ./x: $(cat err)"
# A second output that cannot be finished leaves the first as it was: the
# samples past `ulimit -f` (SIGXFSZ, whose handler removes every temporary
# file) do not replace the report.
echo previous >rep.csv
(ulimit -f 8; exec "$exe" montecarlo "$mc" --samples 2000 --quiet -o rep.csv --raw raw.csv) >out 2>err
rc=$?
[ $rc -ne 0 ] && [ "$(cat rep.csv)" = previous ] && [ ! -e raw.csv ] && no_temp &&
    ok "montecarlo --raw past ulimit -f (exit $rc): neither output written, no temporary file" ||
    bad "ulimit -f: exit $rc, rep $(head -c 40 rep.csv), raw $(ls -l raw.csv 2>&1) $(find "$work" -name '.chuteperf-*')"
# The samples through a pipe its reader closed (SIGPIPE): the report of -o
# is not installed and its temporary file is removed.
rm -f rep.csv
"$exe" montecarlo "$mc" --samples 3000 --quiet -o rep.csv --raw - 2>err | head -c 1 >/dev/null
[ ! -e rep.csv ] && no_temp && ok "SIGPIPE on --raw -: the report not installed, no temporary file" ||
    bad "SIGPIPE: $(ls -l rep.csv 2>&1) $(find "$work" -name '.chuteperf-*')"

no_temp && ok "no temporary file is left" || bad "temporary files left: $(find "$work" -name '.chuteperf-*')"

echo "output: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
