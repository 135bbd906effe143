#!/bin/sh
# The reference against the program: every command and every option
# docs/cli.md documents is named by `chuteperf --help` (in its Commands and
# Options lists) and by the man page as built (a .TP entry of its COMMANDS
# and OPTIONS), every one --help lists is in docs/cli.md, the exit statuses
# of docs/cli.md are the man page's and --help's, and every key `describe`
# prints for a section is in docs/ini-format.md.
#
# usage: cli_reference.sh CHUTEPERF REPO_ROOT MANPAGE
set -u
exe=$1
root=$2
page=$3
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
: >"$work/err"
ref=$root/docs/cli.md

"$exe" --help >"$work/help" 2>"$work/err" || bad "chuteperf --help exits non-zero"
# --help's Commands: and Options: lists (an entry starts two blanks in; its
# option names come before the blanks that start its description)
awk '/^Commands:/ { on = 1; next } /^$/ { on = 0 } on' "$work/help" >"$work/help.cmds"
awk '/^Options:/ { on = 1; next } /^$/ { on = 0 } on' "$work/help" >"$work/help.opts"
sed -n 's/^  \([a-z][a-z]*\)\( .*\)*$/\1/p' "$work/help.cmds" | sort -u >"$work/help.cmd.list"
grep '^  -' "$work/help.opts" | sed 's/^  //; s/   *.*//' | grep -o -- '-\{1,2\}[A-Za-z][A-Za-z-]*' |
    sort -u >"$work/help.opt.list"
# docs/cli.md: a command is a '### `NAME ...`' heading under '## Commands'; an
# option, a '- `-x ...`' item under '## Options', its names in the backquoted
# specs before its ': '
awk '/^## / { sec = $0 } sec == "## Commands" && /^### `/' "$ref" |
    sed 's/^### `\([a-z]*\).*/\1/' | sort -u >"$work/ref.cmd.list"
awk '/^## / { sec = $0 } sec == "## Options" && /^- `-/' "$ref" |
    sed 's/`: .*//' | grep -o -- '`-\{1,2\}[A-Za-z][A-Za-z-]*' | tr -d '`' | sort -u >"$work/ref.opt.list"
# the man page: roff's escaped hyphens plain; the tag line after each .TP
sed 's/\\-/-/g; s/\\(em/-/g' "$page" >"$work/man"
awk '/^\.SH / { sec = $0; next } sec == ".SH COMMANDS" && tp { print; tp = 0; next }
     /^\.TP/ { tp = (sec == ".SH COMMANDS"); next }' "$work/man" >"$work/man.cmds"
awk '/^\.SH / { sec = $0; tp = 0; next } sec == ".SH OPTIONS" && tp { print; tp = 0; next }
     /^\.TP/ { tp = (sec == ".SH OPTIONS"); next }' "$work/man" >"$work/man.opts"

n_cmd=$(wc -l <"$work/ref.cmd.list")
n_opt=$(wc -l <"$work/ref.opt.list")
[ "$n_cmd" -ge 11 ] && ok "docs/cli.md documents $n_cmd commands" ||
    bad "docs/cli.md: only $n_cmd commands found under '## Commands'"
[ "$n_opt" -ge 30 ] && ok "docs/cli.md documents $n_opt options" ||
    bad "docs/cli.md: only $n_opt options found under '## Options'"

# a word of the line: not part of a longer name
named() { grep -q -- "\(^\|[^-A-Za-z]\)$1\([^-A-Za-z]\|$\)" "$2"; }
for c in $(cat "$work/ref.cmd.list"); do
    grep -qx -- "$c" "$work/help.cmd.list" && ok "--help lists the command $c" ||
        bad "--help's Commands do not list '$c', which docs/cli.md documents"
    grep -q "^\.BR* *\"*$c\([ \"]\|$\)\|^\.BI *\"*$c\([ \"]\|$\)" "$work/man.cmds" &&
        ok "the man page documents the command $c" ||
        bad "the man page's COMMANDS have no entry for '$c', which docs/cli.md documents"
done
for o in $(cat "$work/ref.opt.list"); do
    grep -qx -- "$o" "$work/help.opt.list" && ok "--help lists $o" ||
        bad "--help's Options do not list $o, which docs/cli.md documents"
    named "$o" "$work/man.opts" && ok "the man page documents $o" ||
        bad "the man page's OPTIONS have no entry for $o, which docs/cli.md documents"
done
# and the other way: nothing --help lists is missing from the reference
for c in $(cat "$work/help.cmd.list"); do
    grep -qx -- "$c" "$work/ref.cmd.list" ||
        bad "docs/cli.md does not document the command '$c' of --help"
done
for o in $(cat "$work/help.opt.list"); do
    grep -qx -- "$o" "$work/ref.opt.list" || bad "docs/cli.md does not document $o of --help"
done
ok "docs/cli.md documents every command and option --help lists (unless said above)"

# Exit statuses: the table of docs/cli.md, the man page's EXIT STATUS, --help's
awk '/^## / { sec = $0 } sec == "## Errors and exit codes" && /^\| [0-9] \|/ { print $2 }' "$ref" >"$work/ref.rc"
awk '/^\.SH / { sec = $0; next } sec == ".SH EXIT STATUS" && /^\.B [0-9]$/ { print $2 }' "$work/man" >"$work/man.rc"
sed -n '/^Exit status:/,$p' "$work/help" | grep -o '\(^\|[:;] \|^\)[0-9] ' | grep -o '[0-9]' >"$work/help.rc"
for f in man help; do
    if [ -s "$work/ref.rc" ] && cmp -s "$work/ref.rc" "$work/$f.rc"; then
        ok "the exit statuses of docs/cli.md ($(tr '\n' ' ' <"$work/ref.rc")) are the $f's"
    else
        bad "exit statuses: docs/cli.md has $(tr '\n' ' ' <"$work/ref.rc"), the $f $(tr '\n' ' ' <"$work/$f.rc")"
    fi
done

# Every key of every section describe prints, in docs/ini-format.md's tables
"$exe" describe >"$work/sections" 2>"$work/err" || bad "describe exits non-zero"
missing=0
for s in $(sed -n 's/^  \([a-z_][a-z_0-9]*\)  .*/\1/p' "$work/sections"); do
    [ "$s" = dispersion ] && continue # its keys are the other sections'
    "$exe" describe "$s" >"$work/keys" 2>"$work/err" || { bad "describe $s exits non-zero"; continue; }
    awk -v s="[$s]" '$0 == "`" s "`" { on = 1; next } on && /^`\[/ { on = 0 } on' \
        "$root/docs/ini-format.md" >"$work/table"
    for k in $(sed -n 's/^\([a-z_][a-z_0-9]*\) = .*/\1/p' "$work/keys"); do
        grep -q "^| \`$k\` |" "$work/table" || {
            bad "docs/ini-format.md: [$s] does not list the key '$k' describe prints"; missing=1; }
    done
done
[ "$missing" -eq 0 ] && ok "docs/ini-format.md lists every key describe prints"

echo "cli_reference: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
