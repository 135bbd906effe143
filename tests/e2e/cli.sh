#!/bin/sh
# End-to-end tests of the chuteperf command line: every command, the CSV
# contract, output files, exit statuses, and every system in conf/systems.
#
# usage: cli.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"

# run WANT_STATUS ARGS...: stdout to $work/out, stderr to $work/err
run() {
    want=$1
    shift
    "$exe" "$@" >"$work/out" 2>"$work/err"
    rc=$?
    if [ "$rc" -eq "$want" ]; then return 0; fi
    echo "     chuteperf $*: exit $rc, want $want; stderr: $(cat "$work/err")"
    return 1
}
has() { grep -q -- "$2" "$work/$1"; }

t10=$root/conf/systems/t10.ini

run 0 --help && has out "usage: chuteperf" && has out "describe SECTION" && ok "--help" || bad "--help"

# A plugin path entry of 4,096 bytes (PATH_MAX with its NUL) is too long: exit 2.
long=/$(printf '%4095s' '' | tr ' ' a)
CHUTEPERF_PLUGIN_PATH="$long" run 2 list && has err "CHUTEPERF_PLUGIN_PATH: an entry is too long" &&
    ok "a plugin path entry of 4096 bytes: refused, exit 2" || bad "plugin path entry of 4096 bytes"

# A directory named twice in the plugin path is searched once.
mkdir "$work/pdir" && chmod 755 "$work/pdir"
CHUTEPERF_PLUGIN_PATH="$work/pdir:$work/pdir" run 0 list &&
    [ "$(grep '^searched:' "$work/out" | grep -o "$work/pdir" | wc -l)" -eq 1 ] &&
    ok "a directory twice in CHUTEPERF_PLUGIN_PATH: searched once" || bad "plugin path twice"
run 0 -V && has out "chuteperf .* (plugin ABI 1.6)" && ok "--version" || bad "--version"
run 2 && has err "no command given" && ok "no command" || bad "no command"
run 2 --frobnicate run "$t10" && has err "unknown option '--frobnicate'" && [ ! -s "$work/out" ] && ok "unknown option" || bad "unknown option"
run 2 frobnicate && has err "unknown command 'frobnicate'" && ok "unknown command" || bad "unknown command"
run 2 run && has err "run: no system file given" && ok "run without a file" || bad "run without a file"
run 2 --format xml run "$t10" && has err "'xml' is not one of: table, csv" && ok "bad --format" || bad "bad --format"
run 0 --format=csv run "$t10" && head -n 1 "$work/out" | grep -q '^system,release_altitude_ft' &&
    run 0 run "$t10" --units=si --format csv && head -n 1 "$work/out" | grep -q '^system,release_altitude_m' &&
    ok "--format=csv and --units=si (getopt_long)" || bad "--opt=value"
run 2 run "$t10" --format && has err "option '--format' needs a value" && ok "an option without its value" || bad "option without value"
run 2 -x run "$t10" && has err "unknown option '-x'" && ok "an unknown short option" || bad "unknown short option"
run 2 run "$t10" --sp=60kt && has err "ambiguous option '--sp': --speeds, --speed?" && [ ! -s "$work/out" ] &&
    ok "an ambiguous abbreviation names the options" || bad "ambiguous abbreviation"
run 0 run "$t10" --form=csv --un si && head -n 1 "$work/out" | grep -q '^system,release_altitude_m,' &&
    ok "long options abbreviated (--form=csv --un si)" || bad "abbreviated options"
run 2 --units furlongs run "$t10" && has err "'furlongs' is not one of: imperial (ft, ft/s, lbf), si (m, m/s, N)" && ok "bad --units" || bad "bad --units"

# A text cell a spreadsheet would evaluate (=, +, -, @, tab, CR first) is
# prefixed with ', in every CSV a command writes; numbers never are.
for lead in '=' '+' '-' '@'; do
    sed "s/^name = .*/name = ${lead}SUM(A1:A9)/" "$t10" >"$work/inject.ini"
    n_ok=0
    for cmd in "run" "sweep --vary load.weight=200lb:300lb:100lb" "simulate --altitude 6500ft --speed 90kt" "timeline"; do
        # shellcheck disable=SC2086
        "$exe" $cmd "$work/inject.ini" --format csv >"$work/inj.csv" 2>/dev/null
        grep -q "^'${lead}SUM(A1:A9)," "$work/inj.csv" && ! grep -q "^${lead}SUM" "$work/inj.csv" && n_ok=$((n_ok + 1))
    done
    "$exe" montecarlo "$root/conf/examples/t10-montecarlo.ini" --set "system.name=${lead}SUM(A1:A9)" --samples 20 --quiet --format csv >"$work/inj.csv" 2>/dev/null
    grep -q "^'${lead}SUM(A1:A9),1," "$work/inj.csv" && n_ok=$((n_ok + 1))
    [ $n_ok -eq 5 ] && ok "a name beginning with '$lead': every CSV cell of it begins with '" || bad "CSV injection '$lead': $n_ok of 5"
done
"$exe" run "$t10" --format csv >"$work/inj.csv" 2>/dev/null
! grep -q ",'-" "$work/inj.csv" && ok "numbers never get the prefix" || bad "a number prefixed"

# The CSV contract: exact column names, one row per case, altitude then speed.
run 0 run "$t10" --format csv --units imperial &&
    head -n 1 "$work/out" | grep -q '^system,release_altitude_ft,landing_altitude_ft,v0_fts,v_s_fts,v_e_fts,t_dt_s,t_f_s,t_o_s,t_t_s,f_s_lbf,f_o_lbf' &&
    [ "$(wc -l <"$work/out")" -eq 13 ] &&
    [ "$(sed -n 2p "$work/out" | cut -d, -f2,4)" = "6500,101.2685914" ] &&
    [ "$(sed -n 13p "$work/out" | cut -d, -f2,3)" = "20000,18500" ] &&
    [ "$(sed -n 2p "$work/out" | cut -d, -f11)" = "" ] &&
    ok "CSV imperial: header, 12 rows in order, F_s empty" || bad "CSV imperial"
run 0 run "$t10" --format csv --units si &&
    head -n 1 "$work/out" | grep -q '^system,release_altitude_m,landing_altitude_m,v0_ms,v_s_ms,v_e_ms,t_dt_s,t_f_s,t_o_s,t_t_s,f_s_n,f_o_n' &&
    [ "$(sed -n 2p "$work/out" | cut -d, -f2)" = "1981.2" ] &&
    ok "CSV SI header and units" || bad "CSV SI"
run 0 run "$t10" && has out "Release altitude 11500 ft, landing zone 10000 ft" && has out "V_o kt" &&
    has out "not computed by this chain" && ok "table grouped by altitude" || bad "table"
run 0 run "$t10" --units si && has out "Release altitude 1981 m" && has out "F_o N" && ok "table in SI" || bad "table SI"
run 0 run "$t10" --format csv --altitudes "2000 m" --speeds "40 m/s, 50 m/s" &&
    [ "$(wc -l <"$work/out")" -eq 3 ] && ok "--altitudes and --speeds override the file" || bad "--altitudes/--speeds"
run 2 run "$t10" --speeds "40" && has err "speeds: '40' has no unit" && [ ! -s "$work/out" ] && ok "bad --speeds" || bad "bad --speeds"

run 0 check "$t10" && has out "ok: T-10 personnel parachute; chain 3 stages; 12 cases" && ok "check" || bad "check"
run 0 list && has out "^static_line  *plugin" && has out "^inflation  *built-in" && has out "^descent  *built-in" && ok "list" || bad "list"
run 0 describe static_line && has out "^\[static_line\]" && has out "^length = $" && has out "one of: bag_on_load, canopy_first" && ok "describe static_line" || bad "describe static_line"
run 0 describe canopy && has out "^nominal_diameter = $" && ok "describe canopy" || bad "describe canopy"
run 0 describe inflation && has out "^pflanz_n = 2$" && ok "describe inflation (defaults)" || bad "describe inflation"
run 2 describe parachute_nope && has err "unknown method 'parachute_nope'" && ok "describe unknown" || bad "describe unknown"

# A template from describe, filled in, is a valid section.
{ sed -n '/^\[system\]/,/^\[static_line\]/p' "$root/tests/conf/base.ini" | sed '$d'
  "$exe" describe static_line | sed 's/^length = $/length = 15 ft/; s/^mode = $/mode = bag_on_load/'; } >"$work/described.ini"
run 0 check "$work/described.ini" && ok "describe's template parses" || bad "describe's template parses"

# -o writes the file atomically and keeps the old one on failure.
run 0 run "$t10" --format csv -o "$work/result.csv" && [ ! -s "$work/out" ] &&
    [ "$(wc -l <"$work/result.csv")" -eq 13 ] && ok "-o writes the file" || bad "-o writes"
cp "$work/result.csv" "$work/before.csv"
sed 's/^k_factor = 1.3/k_factor = x/' "$root/tests/conf/base.ini" >"$work/broken.ini"
run 2 run "$work/broken.ini" -o "$work/result.csv" && cmp -s "$work/result.csv" "$work/before.csv" &&
    [ -z "$(ls -A "$work" | grep chuteperf-)" ] && ok "-o keeps the previous file on bad input" || bad "-o on bad input"
run 3 run "$t10" -o "$work/no/such/dir/x.csv" && has err "does not exist" && ok "-o into a missing directory" || bad "-o missing dir"

# A case that cannot be computed: exit 1, the error named, the rest printed.
sed 's/^weight = 250 lb/weight = 0.5 lb/; s/^nominal_diameter = 35 ft/nominal_diameter = 300 ft/' \
    "$root/tests/conf/base.ini" >"$work/no_fill.ini"
run 1 run "$work/no_fill.ini" --speeds "60 kt" && has err "case 6500 ft, 60 kt: inflation: Eqn 3 has no root" &&
    has out "error: inflation" && ok "a failing case exits 1 and is named" || bad "failing case"
run 1 run "$work/no_fill.ini" --format csv && [ "$(wc -l <"$work/out")" -eq 5 ] &&
    sed -n 2p "$work/out" | grep -q "Eqn 3 has no root" && ok "a failing case in CSV" || bad "failing case CSV"

# A chain whose stages do not join is refused before any case runs, by
# check as by run: exit 2, file:line of the chain, the two stages named.
sed 's/^mode = bag_on_load/mode = canopy_first/' "$root/tests/conf/base.ini" >"$work/no_stretch.ini"
run 2 check "$work/no_stretch.ini" && [ ! -s "$work/out" ] &&
    has err "^$work/no_stretch.ini:3: \[system\] 'chain': 'inflation' cannot follow 'static_line': it starts from line stretch, and 'static_line' leaves line deployment" &&
    ok "check: no line stretch before inflation" || bad "check: no line stretch"
sed 's/^chain = .*/chain = descent, inflation, static_line/' "$root/tests/conf/base.ini" >"$work/misordered.ini"
run 2 check "$work/misordered.ini" && has err "^$work/misordered.ini:3: \[system\] 'chain': 'descent' cannot come first: it starts from full open" &&
    ok "check: a misordered chain" || bad "check: misordered"
sed 's/^chain = .*/chain = static_line, descent, inflation/' "$root/tests/conf/base.ini" >"$work/early_descent.ini"
run 2 run "$work/early_descent.ini" && [ ! -s "$work/out" ] &&
    has err "^$work/early_descent.ini:3: \[system\] 'chain': 'descent' cannot follow 'static_line': it starts from full open, and 'static_line' leaves line stretch" &&
    ok "run: descent before the canopy opens" || bad "run: early descent"
sed 's/^chain = .*/chain = static_line, line_deployment, inflation, descent/' "$root/tests/conf/base.ini" >"$work/twice_stretched.ini"
run 2 check "$work/twice_stretched.ini" && has err "'line_deployment' cannot follow 'static_line': it starts from line deployment (the pack off the load), and 'static_line' leaves line stretch" &&
    ok "check: line deployment after the bag stretched the lines" || bad "check: twice stretched"

# Deployments that cannot happen as modelled: an error for the case, named.
sed 's/^pack_drag_area = 3 ft^2/pack_drag_area = 0.01 ft^2/' "$root/conf/systems/t7a.ini" >"$work/never_stretch.ini"
run 1 run "$work/never_stretch.ini" --format csv &&
    has err "case 6500 ft, 60 kt: line_deployment: Eqn 9 has no root: the pack decelerates no faster than the load" &&
    [ "$(wc -l <"$work/out")" -eq 13 ] && ok "lines that never stretch: exit 1, reason per case" || bad "lines never stretch"
sed 's/^weight = 250 lb/weight = 0.5 lb/; s/^nominal_diameter = 35 ft/nominal_diameter = 300 ft/' "$root/tests/conf/base.ini" >"$work/no_root.ini"
run 1 run "$work/no_root.ini" && has err "inflation: Eqn 3 has no root: the canopy (D_o = 91.44 m) is larger than any filling time can fill" &&
    ok "a filling equation with no root: exit 1, reason" || bad "filling no root"

# Every method is listed and described.
run 0 list || bad "list"
for m in static_line pilot_chute free_fall extraction reefed line_deployment inflation descent; do
    grep -q "^$m " "$work/out" && "$exe" describe "$m" >"$work/describe" 2>&1 && grep -q "^\[$m\]" "$work/describe" &&
        ok "list and describe $m" || bad "list and describe $m"
done

# Paired conditions: one case per altitude.
run 0 run "$root/conf/systems/halo.ini" --format csv && [ "$(wc -l <"$work/out")" -eq 4 ] &&
    sed -n 2p "$work/out" | grep -q ",9000,5000,125," && sed -n 4p "$work/out" | grep -q ",19000,15000,155.4," && ok "paired conditions" || bad "paired conditions"
run 2 run "$root/conf/systems/halo.ini" --speeds "125 ft/s" && has err "give as many speeds as altitudes" &&
    ok "paired conditions refuse a --speeds of another length" || bad "paired --speeds"

# Structural margins: lines too weak for the opening force are flagged.
sed 's/^count = 30/count = 2/; s/^strength = 375 lbf/strength = 100 lbf/' "$root/tests/conf/base.ini" >"$work/weak.ini"
printf '[strength]\ndesign_factor = 2\n' >>"$work/weak.ini"
run 0 run "$work/weak.ini" && grep -q "^ *60 .* -0\.[0-9][0-9]!" "$work/out" &&
    has out "warning: $work/weak.ini: case 6500 ft, 60 kt: F_o .* lbf x design factor 2 exceeds the strength of the suspension lines, 200 lbf (margin of safety -0" &&
    has out "design factor 2 x force" && ok "negative margins: marker and warning in the table" || bad "negative margins table"
run 0 run "$work/weak.ini" --format csv && has err "chuteperf: warning: $work/weak.ini: case 6500 ft, 60 kt: F_o" &&
    head -n 1 "$work/out" | grep -q ',line_strength_lbf,margin_f_s,margin_f_o,' &&
    awk -F, 'NR > 1 { ms = $13 / (2 * $12) - 1; d = ms - $15; if ($13 != 200 || $14 != "" || d > 1e-8 || d < -1e-8 || $15 >= 0) bad = 1 }
             END { exit bad }' "$work/out" && ok "negative margins in CSV: values = Z P' / (2 F_o) - 1" || bad "negative margins CSV"
run 0 run "$work/weak.ini" --format csv --units si && head -n 1 "$work/out" | grep -q ',line_strength_n,margin_f_s,margin_f_o,' &&
    ok "margins in SI CSV" || bad "margins SI CSV"
run 0 run "$root/tests/conf/base.ini" && has out "no \[strength\] section: margins of safety not computed" &&
    ok "no [strength]: margins not computed, said so" || bad "no strength"

# Timeline of one case.
run 0 timeline "$root/conf/systems/t10-reserve.ini" --altitude 6500ft --speed 90kt &&
    has out "case 6500 ft, 90 kt" && has out "pilot chute open" && has out "lines stretched (snatch)" &&
    has out "canopy fully open" && has out "touchdown" && ok "timeline" || bad "timeline"
run 0 timeline "$root/conf/systems/g11a.ini" --format csv &&
    [ "$(cut -d, -f2 "$work/out" | tr '\n' '|')" = "event|release|lines stretched (snatch)|reefed inflation begins|disreef (reefing cutters fire)|canopy fully open (F_o: the peak of the filling)|touchdown|" ] &&
    ok "timeline CSV, events in order" || bad "timeline CSV"
run 0 timeline "$root/conf/systems/t10.ini" --format csv --units si &&
    [ "$(head -n 1 "$work/out")" = "system,event,t_from_release_s,v_load_ms,v_canopy_ms,force_n" ] &&
    run 0 timeline "$root/conf/systems/t10.ini" --format csv &&
    [ "$(head -n 1 "$work/out")" = "system,event,t_from_release_s,v_load_fts,v_canopy_fts,force_lbf" ] &&
    ok "timeline CSV header in both unit systems" || bad "timeline CSV header"
run 2 timeline "$root/conf/systems/t10.ini" --speed 90 && has err "speed: '90' has no unit" && ok "timeline bad --speed" || bad "timeline bad --speed"
# A value of nothing but UTF-8 continuation bytes is quoted cut, not read
# before its start.
run 2 run "$t10" --altitudes "$(head -c 100 /dev/zero | tr '\0' '\200')" &&
    has err "altitudes: '...' is not a number" && ok "--altitudes of 100 continuation bytes: exit 2, quoted cut" ||
    bad "--altitudes of continuation bytes"
# Any height above the landing zone above zero, however small.
sed 's/^height_above_ground = .*/height_above_ground = 0.5 m/' "$t10" >"$work/half_metre.ini"
run 0 check "$work/half_metre.ini" && ok "height_above_ground = 0.5 m is a height" ||
    bad "height_above_ground = 0.5 m"
# --altitude is held to release_altitudes' range and a landing zone on Earth:
# below sea level is a release altitude (the Dead Sea's shore), below -430 m
# a landing zone is not.
sed 's/^height_above_ground = .*/height_above_ground = 100 m/' "$t10" >"$work/low.ini"
run 0 timeline "$work/low.ini" --altitude=-200m --speed 90kt --format csv && has out ",release," &&
    run 2 timeline "$work/low.ini" --altitude=-400m --speed 90kt && has err "altitude" &&
    ok "timeline --altitude -200 m (landing zone at -300 m) runs, -400 m is refused" ||
    bad "timeline --altitude below sea level"

# Charts: valid, non-empty SVG and PNG; without -o a clear error.
if command -v gnuplot >/dev/null 2>&1; then
    run 0 plot "$root/conf/systems/t10-reserve.ini" -o "$work/chart.svg" && [ -s "$work/chart.svg" ] &&
        head -c 400 "$work/chart.svg" | grep -q "<svg" && tail -c 20 "$work/chart.svg" | grep -q "</svg>" &&
        grep -q "T-10 reserve parachute: opening and snatch forces" "$work/chart.svg" &&
        grep -q "line strength Z P' = 13200 lbf" "$work/chart.svg" &&
        grep -q "Z P' / design factor 1.5" "$work/chart.svg" && ok "plot SVG" || bad "plot SVG"
    # The strength line's value in its legend, in the other unit system too.
    run 0 plot "$root/conf/systems/t10-reserve.ini" --units si -o "$work/chart_si.svg" &&
        grep -q "line strength Z P' = 58717 N" "$work/chart_si.svg" && ok "plot in SI: the strength in N" ||
        bad "plot SI strength"
    run 0 plot "$root/conf/systems/t10.ini" -o "$work/chart.png" && [ -s "$work/chart.png" ] &&
        [ "$(head -c 8 "$work/chart.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] &&
        ok "plot PNG" || bad "plot PNG"
    run 0 plot "$root/conf/systems/g11a.ini" --timeline --speed 120kt -o "$work/timeline.svg" &&
        grep -q "speeds of load and canopy" "$work/timeline.svg" && ok "plot --timeline" || bad "plot --timeline"
    [ -z "$(ls -A "$work" | grep chuteperf-)" ] && ok "plot leaves no temporary file" || bad "plot temporary file"
else
    bad "gnuplot is not installed: the chart tests cannot run"
fi
run 2 plot "$root/conf/systems/t10.ini" && has err "give the chart's file with -o" && ok "plot without -o" || bad "plot without -o"
run 2 plot "$root/conf/systems/t10.ini" -o "$work/chart.pdf" && has err "ends in .svg or .png" && ok "plot to .pdf refused" || bad "plot .pdf"
env PATH=/nonexistent "$exe" plot "$root/conf/systems/t10.ini" -o "$work/c.svg" >"$work/out" 2>"$work/err"
[ $? -eq 3 ] && has err "gnuplot is not installed (Debian: apt-get install gnuplot-nox)" && [ ! -e "$work/c.svg" ] &&
    ok "plot without gnuplot names the package" || bad "plot without gnuplot"

# JSON: a document per run (its numbers are checked against the CSV by test_json).
run 0 run "$root/conf/systems/t10.ini" "$root/conf/systems/halo.ini" --format json &&
    [ "$(head -c 1 "$work/out")" = "{" ] && has out '"atmosphere": "US Standard Atmosphere 1976' &&
    [ "$(grep -c '"chain": ' "$work/out")" -eq 2 ] && ok "JSON: one document for two systems" || bad "JSON document"

# Every shipped system runs.
for f in "$root"/conf/systems/*.ini; do
    run 0 run "$f" --format csv && [ "$(wc -l <"$work/out")" -gt 1 ] && ok "run $(basename "$f")" || bad "run $(basename "$f")"
done
run 0 run "$root"/conf/systems/*.ini && ok "run conf/systems/*.ini together" || bad "run all"
# every option that takes one value is refused when given twice (exit 2,
# naming it), whichever the command; the lists --set and --vary may repeat
for spec in '--format csv' '--units si' '-o x.csv' '--output x.csv' '--altitudes 6500ft' \
    '--speeds 90kt' '--altitude 6500ft' '--speed 90kt' '--samples 10' '--seed 1' '--threads 1' \
    '--raw r.csv' '--shard 1/2' '--history h.csv' '--tolerance 1e-8' '--max-steps 5000' \
    '--require-margin 0.1' '--script s.gp' '--chain free_fall' '--canopy ringsail' \
    '--x load.weight'; do
    # shellcheck disable=SC2086
    set -- $spec
    name=$1
    [ "$name" = -o ] && name=--output
    run 2 run "$root/conf/systems/t10.ini" $spec $spec &&
        has err "option '$name' is given twice: give it once" && [ ! -s "$work/out" ] &&
        ok "$1 given twice: refused" || bad "$1 given twice"
done
run 0 run "$root/conf/systems/t10.ini" --set 'load.weight=260 lb' --set 'lines.count=31' &&
    ok "--set may repeat" || bad "--set twice"

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
