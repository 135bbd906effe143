#!/bin/sh
# A plugin cannot crash or fool the host, through the real program: `list`
# over directories holding FIFOs, directories named *.so, garbage plugins,
# untrusted directories and files, and a shadowed id; and chains that name a
# plugin that is only in an untrusted place.  Each case asserts the exit
# status, what is on stdout, and the message on stderr.  The trees are made
# here with explicit modes: the umask of whoever runs the tests does not
# matter.
#
# usage: plugin_trust.sh CHUTEPERF REPO_ROOT BROKEN_PLUGIN_DIR
set -u
exe=$1
abi=$("$exe" -V | sed -n 's/.*(plugin ABI \([0-9]*\.[0-9]*\)).*/\1/p')
root=$2
broken=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chmod 0755 "$work"
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
esc=$(printf '\033')

bad() { echo "FAIL $1"; sed 's/^/     out: /' "$work/out"; sed 's/^/     err: /' "$work/err"; fail=$((fail + 1)); }

# A FIFO must not make the program wait: give up after 30 s.
if command -v timeout >/dev/null 2>&1; then limit="timeout 30"; else limit=; fi

# run STATUS PLUGIN_PATH ARGS...: 0 when the program exits with STATUS.
run() {
    want=$1 path=$2
    shift 2
    CHUTEPERF_PLUGIN_PATH=$path $limit "$exe" "$@" >"$work/out" 2>"$work/err"
    rc=$?
    [ "$rc" -eq "$want" ] || { echo "     exit status $rc, want $want"; return 1; }
}
has() { grep -q -- "$2" "$work/$1"; }
has_fixed() { grep -q -F -- "$2" "$work/$1"; }
lacks() { ! grep -q -- "$2" "$work/$1"; }

# mkd NAME MODE: a directory of exactly that mode.
mkd() { mkdir "$work/$1" && chmod "$2" "$work/$1"; }
# put PLUGIN DIR [AS [MODE]]: a copy of a test plugin.
put() { cp "$broken/$1.so" "$work/$2/${3:-$1}.so" && chmod "${4:-0644}" "$work/$2/${3:-$1}.so"; }

mkd mixed 0755
put good mixed
put garbage mixed
put garbage_body mixed
put tiny_entry mixed
put function_entry mixed
put summary_escape mixed
put canopy mixed
put utf8_ok mixed
mkfifo "$work/mixed/x.so" && chmod 0644 "$work/mixed/x.so"
# Files that are no ELF object at all.
head -c 4096 /dev/urandom >"$work/mixed/noise.so" && chmod 0644 "$work/mixed/noise.so"
: >"$work/mixed/empty.so" && chmod 0644 "$work/mixed/empty.so"
mkdir "$work/mixed/y.so" && chmod 0755 "$work/mixed/y.so"
put good mixed UPPER
put good mixed "a b"
put good mixed "Long_name_0123456789_0123456789_0123456789_tail"
mkd open 0777
put good open
mkd sticky 01777
put good sticky
mkd gw 0755
put good gw good 0664
mkd first 0755
put good first
mkd second 0755
put good second
mkd fifo 0755
mkfifo "$work/fifo/x.so" && chmod 0644 "$work/fifo/x.so"
mkd dirso 0755
mkdir "$work/dirso/y.so" && chmod 0755 "$work/dirso/y.so"
m=$work/mixed

# -- list ---------------------------------------------------------------------

# A .so whose name is no id: never loaded, and said so.
run 0 "$m" list && has err "'$m/UPPER.so': its name is not <id>.so with an id of \[a-z0-9_\]+" &&
    has err "'$m/a b.so': its name is not <id>.so" && lacks out "UPPER" &&
    ok "list: a .so named UPPER.so or 'a b.so' is a warning, not a plugin" || bad "list: ids of bad names"
# A long name is quoted to its first 40 bytes and an ellipsis.
run 0 "$m" list && has_fixed err "'$m/Long_name_0123456789_0123456789_01234567...': its name is not" &&
    ok "list: a long bad name is shown cut, with '...'" || bad "list: a long bad name: $(grep Long "$work/err")"

# Bad files among good ones: the good are listed, the bad refused with why,
# the non-regular skipped with a warning; exit 0, and nothing raw on stdout.
run 0 "$m" list &&
    has out "^good  *plugin  *a deliberately broken plugin" &&
    has out "^utf8_ok  *plugin  *valid UTF-8" &&
    has out "^static_line  *plugin" && has out "^inflation  *built-in" &&
    has_fixed out "garbage          refused   '$m/garbage.so' needs plugin ABI 44510.61374; this host provides $abi" &&
    has_fixed out "garbage_body     refused   '$m/garbage_body.so': its id (0x4141414141414141) points outside the plugin's mapped segments" &&
    has_fixed out "tiny_entry       refused   '$m/tiny_entry.so': its entry symbol 'chute_plugin_entry_v1' is 4 bytes, smaller than a plugin header" &&
    has_fixed out "function_entry   refused   '$m/function_entry.so': its entry symbol 'chute_plugin_entry_v1' is a function, not a data object" &&
    has_fixed out "summary_escape   refused   '$m/summary_escape.so': its summary has a control character (0x1b) at byte 33" &&
    has_fixed out "canopy           refused   '$m/canopy.so': the id 'canopy' is the name of a host section; choose another" &&
    has_fixed out "noise            refused   cannot load '$m/noise.so': " &&
    has_fixed out "empty            refused   cannot load '$m/empty.so': " &&
    lacks out "^x " && lacks out "^y " && lacks out "$esc" &&
    has_fixed err "chuteperf: warning: '$m/x.so' is not a regular file but a FIFO; skipped" &&
    has_fixed err "chuteperf: warning: '$m/y.so' is not a regular file but a directory; skipped" &&
    has_fixed err "chuteperf: warning: '$m/garbage.so' needs plugin ABI" &&
    lacks err "$esc" &&
    ok "list: garbage among good plugins, a FIFO and a directory named .so" || bad "list: mixed directory"

# A world-writable directory (no sticky bit) is not searched.
run 0 "$work/open" list &&
    lacks out "^good " && has out "^static_line  *plugin" &&
    has_fixed out "searched: $work/open (skipped)," &&
    has_fixed err "chuteperf: warning: plugin directory '$work/open' is not trusted: writable by group and others without the sticky bit (mode 0777); skipped" &&
    ok "list: a world-writable directory is skipped with a warning" || bad "list: world-writable directory"

# With the sticky bit it may be: others cannot replace what they do not own.
run 0 "$work/sticky" list && has out "^good  *plugin" && [ ! -s "$work/err" ] &&
    ok "list: a sticky world-writable directory is searched" || bad "list: sticky directory"

# A group-writable .so is skipped; the rest of its directory is not.
put good gw other_name 0644
run 0 "$work/gw" list &&
    lacks out "^good " &&
    has_fixed out "other_name       refused   '$work/gw/other_name.so' declares the id 'good'" &&
    has_fixed err "chuteperf: warning: '$work/gw/good.so' is not trusted: it is writable by group (mode 0664); skipped" &&
    ok "list: a group-writable .so is skipped with a warning" || bad "list: group-writable .so"
rm -f "$work/gw/other_name.so"

# The same id twice: which file wins, which is shadowed.
run 0 "$work/first:$work/second" list &&
    has out "^good  *plugin  *a deliberately broken plugin" &&
    has_fixed out "good             shadowed  '$work/second/good.so' is shadowed by '$work/first/good.so'" &&
    [ "$(grep -c '^good ' "$work/out")" -eq 2 ] &&
    ok "list: a shadowed id names the file that wins" || bad "list: shadowed id"

# An untrusted directory first does not shadow a trusted one after it.
run 0 "$work/open:$work/first" list &&
    has out "^good  *plugin" && lacks out "shadowed" &&
    ok "list: the trusted directory after an untrusted one has the id" || bad "list: untrusted then trusted"

# Only FIFOs: no hang.
run 0 "$work/fifo" list && lacks out "^x " &&
    has_fixed err "'$work/fifo/x.so' is not a regular file but a FIFO; skipped" &&
    ok "list: a directory of FIFOs does not hang" || bad "list: FIFO"

# -- chains -------------------------------------------------------------------

# system NAME ID: the base system with its chain ID, inflation, descent.
system() {
    sed "s/^chain = .*/chain = $2, inflation, descent/; /^\[static_line\]/,\$d" \
        "$root/tests/conf/base.ini" >"$work/$1.ini"
}

# chain_refused NAME ID PLUGIN_PATH MESSAGE: exit 2, nothing on stdout, the
# chain key's file:line and the message on stderr.
chain_refused() {
    system "$1" "$2"
    if run 2 "$3" run "$work/$1.ini" && [ ! -s "$work/out" ] &&
        has_fixed err "$work/$1.ini:3: [system] 'chain': $4"; then
        ok "chain: $1"
    else
        bad "chain: $1 (want '$4')"
    fi
}

chain_refused untrusted_dir good "$work/open" \
    "'$work/open/good.so' is not trusted: its directory '$work/open' is writable by group and others without the sticky bit (mode 0777)"
chain_refused untrusted_file good "$work/gw" \
    "'$work/gw/good.so' is not trusted: it is writable by group (mode 0664)"
chain_refused untrusted_both good "$work/open:$work/gw" \
    "'$work/open/good.so' is not trusted: its directory '$work/open' is writable"
chain_refused fifo x "$work/fifo" "'$work/fifo/x.so' is not a regular file but a FIFO"
chain_refused directory y "$work/dirso" "'$work/dirso/y.so' is not a regular file but a directory"
chain_refused garbage garbage "$m" "'$m/garbage.so' needs plugin ABI 44510.61374; this host provides $abi"
chain_refused garbage_body garbage_body "$m" "'$m/garbage_body.so': its id (0x4141414141414141) points outside"
chain_refused host_section canopy "$m" "'$m/canopy.so': the id 'canopy' is the name of a host section; choose another"
chain_refused host_section_no_file lines "$work/first" "'lines' is a host section, not a method"

# An untrusted directory that has the id refuses it, even where a trusted
# directory later in the path has it too: the user's path names that copy,
# and another plugin than it would run (exit 2, naming the distrusted file).
system later_trusted good
for cmd in check run simulate; do
    run 2 "$work/open:$work/gw:$work/first" $cmd "$work/later_trusted.ini" && [ ! -s "$work/out" ] &&
        has_fixed err "'$work/open/good.so' is not trusted" && has err "comes first in the search path for 'good'" &&
        ok "$cmd: an untrusted directory first in the path with the id: refused, not passed over" ||
        bad "$cmd: later trusted: $(cat "$work/err")"
done
# one without the id is no matter: the id is found in the trusted one
system trusted_only good
mkdir "$work/empty_open" && chmod 0777 "$work/empty_open"
run 0 "$work/empty_open:$work/first" check "$work/trusted_only.ini" && has out "ok: base system" &&
    ok "an untrusted directory without the id: the later trusted one gives it" || bad "untrusted dir without the id: $(cat "$work/err")"

# describe goes through the same checks.
run 2 "$m" describe garbage_body && [ ! -s "$work/out" ] &&
    has_fixed err "chuteperf: describe: '$m/garbage_body.so': its id (0x4141414141414141) points outside" &&
    ok "describe: a garbage plugin is refused" || bad "describe garbage_body"

# What dlopen says is quoted cleaned, its UTF-8 kept (a directory "café").
mkd "café" 0755
head -c 4096 /dev/urandom >"$work/café/noise.so" && chmod 0644 "$work/café/noise.so"
run 0 "$work/café" list &&
    has_fixed out "cannot load '$work/café/noise.so': $work/café/noise.so: invalid ELF header" &&
    ok "dlopen's message keeps its UTF-8" || bad "dlopen's message and UTF-8"

# Another user trusts root's plugins (and not a third user's).
as_nobody() { setpriv --reuid=65534 --regid=65534 --clear-groups "$@"; }
if [ "$(id -u)" -eq 0 ] && command -v setpriv >/dev/null 2>&1 &&
    as_nobody "$exe" --version >/dev/null 2>&1; then
    mkd third 0755
    put good third
    chown 12345 "$work/third/good.so"
    as_nobody env CHUTEPERF_PLUGIN_PATH="$m:$work/third" "$exe" list >"$work/out" 2>"$work/err"
    has out "^good  *plugin" && has out "^utf8_ok  *plugin" &&
        has_fixed err "'$work/third/good.so' is not trusted: it is owned by uid 12345, neither root nor the effective user (uid 65534)" &&
        ok "as uid 65534: root's plugins trusted, uid 12345's not" || bad "as another user"
else
    echo "SKIP as another user: not root, no setpriv, or uid 65534 cannot run $exe (a private build directory)"
fi

# Installed: the program finds <exe>/../<libdir>/chuteperf/plugins by itself
# (CHUTEPERF_PLUGIN_RELDIR, from CMake, names it).
if [ -n "${CHUTEPERF_PLUGIN_RELDIR:-}" ]; then
    mkdir -p "$work/prefix/bin" "$work/prefix/$CHUTEPERF_PLUGIN_RELDIR"
    chmod -R 0755 "$work/prefix"
    cp "$exe" "$work/prefix/bin/chuteperf"
    cp "$broken/good.so" "$work/prefix/$CHUTEPERF_PLUGIN_RELDIR/good.so"
    (unset CHUTEPERF_PLUGIN_PATH; "$work/prefix/bin/chuteperf" list >"$work/out" 2>"$work/err")
    has out "^good  *plugin" && has_fixed out "$work/prefix/$CHUTEPERF_PLUGIN_RELDIR" &&
        ok "installed: plugins in <exe>/../$CHUTEPERF_PLUGIN_RELDIR are found" ||
        bad "installed plugin directory"
else
    bad "CHUTEPERF_PLUGIN_RELDIR is not set (run through ctest)"
fi

# The unit database beside the program is trusted as a plugin is: a copy
# of the program whose units.xml, or its directory, others may write is
# refused (exit 2), naming the file; trusted again, it runs.
exe_dir=$(dirname "$exe")
if [ -f "$exe_dir/share/chuteperf/units.xml" ]; then
    mkdir -p "$work/prog/share/chuteperf"
    cp "$exe" "$work/prog/chuteperf"
    cp "$exe_dir/share/chuteperf/units.xml" "$work/prog/share/chuteperf/units.xml"
    chmod 0755 "$work/prog" "$work/prog/share" "$work/prog/share/chuteperf"
    plugins=$(cd "$exe_dir" && pwd)/plugins
    for how in file dir; do
        if [ $how = file ]; then chmod 0666 "$work/prog/share/chuteperf/units.xml"; else chmod 0777 "$work/prog/share/chuteperf"; fi
        CHUTEPERF_PLUGIN_PATH=$plugins "$work/prog/chuteperf" run "$root/conf/systems/t10.ini" >"$work/out" 2>"$work/err"
        rc=$?
        [ $rc -eq 2 ] && [ ! -s "$work/out" ] && has_fixed err "chuteperf: the unit database: '$work/prog/share/chuteperf/units.xml' is not trusted" &&
            ok "a unit database whose $how others may write: refused, exit 2" || bad "units.xml $how writable: exit $rc"
        chmod 0644 "$work/prog/share/chuteperf/units.xml"
        chmod 0755 "$work/prog/share/chuteperf"
    done
    CHUTEPERF_PLUGIN_PATH=$plugins "$work/prog/chuteperf" run "$root/conf/systems/t10.ini" >"$work/out" 2>"$work/err" &&
        ok "the same database trusted again: run" || bad "units.xml trusted: $(cat "$work/err")"
    chmod 0666 "$work/prog/share/chuteperf/units.xml"
    UDUNITS2_XML_PATH=$work/prog/share/chuteperf/units.xml "$exe" run "$root/conf/systems/t10.ini" >"$work/out" 2>"$work/err"
    [ $? -eq 2 ] && has err "the unit database: .* is not trusted" && ok "UDUNITS2_XML_PATH naming a writable database: refused" ||
        bad "UDUNITS2_XML_PATH writable"
fi

echo "plugin_trust: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
