#!/bin/sh
# What ABI 1.1 gives plugins, through the real program: a plugin built
# against the 1.0 headers runs (its LIST parameter, more than 16 events); a
# 1.1 plugin's declared results reach the table, CSV and JSON in both unit
# systems and its load the margins; a refusal points at the key; two stages
# may not declare one name; a member's strength needs a load declared on it;
# lists of any length, in files and on the command line.
#
# usage: abi_plugins.sh CHUTEPERF REPO_ROOT ABI_PLUGIN_DIR
set -u
exe=$1
root=$2
plugins=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad, and the helpers of tests/e2e/lib.sh
. "$root/tests/e2e/lib.sh"
export CHUTEPERF_PLUGIN_PATH="$plugins"
base=$root/tests/conf/base.ini
# (run's trailing closed-form columns, tested in tests/validity.sh, are set
# aside so that the columns before them keep their places)
run() {
    "$exe" "$@" >"$work/out" 2>"$work/err"
    rc_=$?
    drop_closed_form "$work/out"
    return $rc_
}
drop_closed_form() {
    if head -n 1 "$1" | grep -q ',closed_form_valid,closed_form_reason$'; then
        awk -F, 'BEGIN { OFS = "," } { NF -= 5; print }' "$1" >"$1.cf" && mv "$1.cf" "$1"
    fi
}

# A plugin built against ABI 1.0's headers, in place of inflation: the same
# numbers, and every one of its 20 events.
sed 's/^chain = .*/chain = static_line, abi_1_0, descent/' "$base" >"$work/old.ini"
printf '[abi_1_0]\nholds = 0 s, 0 s\n' >>"$work/old.ini"
run run "$work/old.ini" --format csv && cut -d, -f2-13 "$work/out" >"$work/old.csv" &&
    run run "$base" --format csv && cut -d, -f2-13 "$work/out" >"$work/new.csv" &&
    cmp -s "$work/old.csv" "$work/new.csv" && ok "a 1.0 plugin runs, with inflation's numbers" ||
    bad "1.0 plugin: numbers"
run timeline "$work/old.ini" --format csv &&
    [ "$(grep -c 'abi 1.0 plugin: a tick of the hold' "$work/out")" -eq 20 ] &&
    ok "a 1.0 plugin's 20 events all kept (1.0 kept 16)" || bad "1.0 plugin: events"
run list && grep -q '^abi_1_0 *plugin' "$work/out" && ok "list: the 1.0 plugin" || bad "list 1.0"
# A canopy type of a later ABI (a law the 1.0 stage does not know): every
# case fails, saying why, rather than filling by the wrong law.
sed 's/^type = .*/type = ringsail/' "$work/old.ini" >"$work/old_ringsail.ini"
run run "$work/old_ringsail.ini" --format csv
[ $? -eq 1 ] && [ "$(grep -c "fills by a law other than Haak's equation, which this stage (built before plugin ABI 1.2) does not know" "$work/out")" -eq 4 ] &&
    ok "a 1.0 stage and a canopy type filled by t_f = n D_o / V_s: each case fails, saying why" ||
    bad "1.0 plugin, ringsail"

# A declared load: table, CSV, JSON, both unit systems, margins.
sed 's/^chain = .*/chain = static_line, inflation, load_cell, descent/' "$base" >"$work/cell.ini"
printf '[strength]\ndesign_factor = 1.5\ndrogue_bridle_strength = 1000 lbf\n' >>"$work/cell.ini"
run run "$work/cell.ini" --format csv &&
    head -n 1 "$work/out" | grep -q ',file,error,v0_kt,f_drogue_lbf,margin_f_drogue,fill_share,weight_count$' &&
    awk -F, 'NR > 1 { f = $12 / 2; if (($25 - f) / f > 1e-9 || (f - $25) / f > 1e-9) bad = 1;
                      ms = 1000 / (1.5 * $25) - 1; if ((ms - $26) > 1e-8 || ($26 - ms) > 1e-8) bad = 1;
                      r = $8 / $9; if (r - $27 > 1e-9 || $27 - r > 1e-9 || $28 != "") bad = 1; n++ }
             END { exit bad || n != 4 }' "$work/out" &&
    ok "CSV: the declared results after the contract's columns, the load's margin" || bad "CSV declared"
run run "$work/cell.ini" --format csv --units si &&
    head -n 1 "$work/out" | grep -q ',file,error,f_drogue_n,margin_f_drogue,fill_share,weight_count$' &&
    ok "CSV in SI: f_drogue_n" || bad "CSV SI declared"
run run "$work/cell.ini" && grep -q 'F_drogue lbf' "$work/out" && grep -q 'MS other' "$work/out" &&
    grep -q 'F_drogue [0-9]* lbf x design factor 1.5 exceeds the strength of the drogue_bridle, 1000 lbf' "$work/out" &&
    ok "table: the declared column, its margin, the warning" || bad "table declared"
run run "$work/cell.ini" --format json &&
    grep -q '"f_drogue": {"value": [0-9.e+]*, "unit": "lbf"}' "$work/out" &&
    grep -q '"f_drogue": {"strength": {"value": 1000.0, "unit": "lbf"}, "margin": ' "$work/out" &&
    grep -q '"fill_share": {"value": [0-9.e+]*, "unit": ""}' "$work/out" &&
    grep -q '"weight_count": null' "$work/out" &&
    grep -q '"drogue_bridle_strength": {"value": 1000.0, "unit": "lbf"}' "$work/out" &&
    ok "JSON: declared results and the load's margin" || bad "JSON declared"
run run "$work/cell.ini" --format json --units si && grep -q '"f_drogue": {"value": [0-9.e+]*, "unit": "N"}' "$work/out" &&
    ok "JSON in SI" || bad "JSON SI declared"
# Files with and without the results: one header, the union of the columns.
run run "$base" "$work/cell.ini" --format csv && [ "$(grep -c '^system,' "$work/out")" -eq 1 ] &&
    sed -n 2p "$work/out" | grep -q ',,[0-9.]*,,,,$' && ok "CSV of two files: one header, empty where a system has none" ||
    bad "CSV union"

cp "$work/cell.ini" "$work/cell2.ini" # (the same file twice is refused)
run run "$work/cell.ini" "$work/cell2.ini" --format csv &&
    [ "$(head -n 1 "$work/out" | tr ',' '\n' | grep -c '^f_drogue_lbf$')" -eq 1 ] &&
    [ "$(head -n 1 "$work/out" | tr ',' '\n' | grep -c '^fill_share$')" -eq 1 ] &&
    ok "CSV of two files declaring the same results: each column once" || bad "CSV union, same results"

# A list of any length: 1,000 values in a file.
weights=$(awk 'BEGIN { for (i = 0; i < 1000; i++) printf "%s%d", i ? ", " : "", i }')
{ cat "$work/cell.ini"; printf '[load_cell]\nweights = %s\n' "$weights"; } >"$work/long.ini"
run run "$work/long.ini" --format csv && sed -n 2p "$work/out" | grep -q ',1000$' &&
    ok "a plugin's list of 1,000 values in a file" || bad "long list"
# 5,000 speeds on the command line: 5,000 cases per altitude.
speeds=$(awk 'BEGIN { for (i = 0; i < 5000; i++) printf "%s%.2f kt", i ? ", " : "", 60 + i * 0.01 }')
run run "$base" --format csv --altitudes "6500 ft" --speeds "$speeds" && [ "$(wc -l <"$work/out")" -eq 5001 ] &&
    ok "--speeds with 5,000 values: 5,000 cases" || bad "5,000 speeds"

# A refusal about a key points at its line.
{ cat "$work/cell.ini"; printf '[load_cell]\n; the share\nshare = 0.95\n'; } >"$work/share.ini"
line=$(grep -n '^share = ' "$work/share.ini" | cut -d: -f1)
run check "$work/share.ini"
[ $? -eq 2 ] && grep -q "^$work/share.ini:$line: \[load_cell\] 'share': stage 'load_cell' refused the system: a share of 0.95 is more than a bridle carries" "$work/err" &&
    ok "create's refusal points at the key's line" || bad "refuse_key"

# Two stages may not declare one result.
sed 's/^chain = .*/chain = static_line, inflation, load_cell, load_cell_twin, descent/' "$base" >"$work/twins.ini"
run check "$work/twins.ini"
[ $? -eq 2 ] && grep -q "stage 'load_cell_twin' refused the system: result 'f_drogue' is declared by stage 'load_cell' already" "$work/err" &&
    ok "one result name, two stages: refused, both named" || bad "twins"

# A member's strength without a load on it.
sed 's/^chain = .*/chain = static_line, inflation, descent/' "$work/cell.ini" >"$work/orphan.ini"
line=$(grep -n '^drogue_bridle_strength' "$work/orphan.ini" | cut -d: -f1)
run check "$work/orphan.ini"
[ $? -eq 2 ] && grep -q "^$work/orphan.ini:$line: \[strength\] unknown key 'drogue_bridle_strength': no stage of the chain declares a load on a member 'drogue_bridle'" "$work/err" &&
    ok "a member's strength with no load declared on it" || bad "orphan member"

# ABI 1.2: a stage and a canopy module built against the released 1.2
# headers load and run: the module as [canopy] type (Eqn 18, so the
# flat circular type's numbers), the stage's set of choices, the canopy
# constants it reads and its case warning.
sed 's/^chain = .*/chain = static_line, inflation, canopy_report, descent/; s/^type = .*/type = abi_canopy_1_2/' "$base" >"$work/r12.ini"
printf '[canopy_report]\nreport = cx, growth_exponent\nlimit = 1000 lbf\n' >>"$work/r12.ini"
run run "$work/r12.ini" --format csv
[ $? -eq 0 ] && head -1 "$work/out" | grep -q ',canopy_j,canopy_cx$' &&
    [ "$(awk -F, 'NR == 2 { print $(NF - 1) "/" $NF }' "$work/out")" = "2/1.6" ] &&
    [ "$(grep -c 'inflation' "$work/err")" -eq 0 ] &&
    [ "$(grep -c "warning: $work/r12.ini: case .*: canopy_report: F_o is above the limit" "$work/err")" -eq 2 ] &&
    ok "1.2 stage and canopy module: the set, the module's constants, a warning per case above the limit" ||
    bad "1.2 plugin and module"
sed 's/^type = .*/type = flat_circular/' "$work/r12.ini" >"$work/r12_builtin.ini"
run run "$work/r12.ini" --format csv && cut -d, -f2-13 "$work/out" >"$work/m.csv" &&
    run run "$work/r12_builtin.ini" --format csv && cut -d, -f2-13 "$work/out" >"$work/b.csv" &&
    cmp -s "$work/m.csv" "$work/b.csv" && ok "the 1.2 module selecting Eqn 18: flat_circular's numbers" ||
    bad "1.2 module numbers"
run list && grep -q '^canopy_report  *plugin' "$work/out" && grep -q '^abi_canopy_1_2  *module' "$work/out" &&
    ok "list: the 1.2 plugin and module" || bad "list 1.2"

# A 1.2 stage has no update callback: montecarlo makes it anew for each
# sample, and each sample is still the run of its draws.
{ cat "$work/r12.ini"; printf '\n[dispersion]\nload.weight = uniform(200 lb, 300 lb)\n'; } >"$work/mc12.ini"
run montecarlo "$work/mc12.ini" --samples 3 --seed 5 --threads 1 --altitudes '6500 ft' --speeds '90 kt' \
    --raw "$work/raw12.csv" -o "$work/mc12.txt"
rc=$?
w=$(sed -n 2p "$work/raw12.csv" | cut -d, -f3)
fo=$(sed -n 2p "$work/raw12.csv" | cut -d, -f"$(head -1 "$work/raw12.csv" | tr ',' '\n' | grep -nx f_o_lbf | cut -d: -f1)")
run run "$work/r12.ini" --set "load.weight=${w}lb" --altitudes '6500 ft' --speeds '90 kt' --format csv
want=$(awk -F, -v c="$(head -1 "$work/out" | tr ',' '\n' | grep -nx f_o_lbf | cut -d: -f1)" 'NR == 2 { print $c }' "$work/out")
[ $rc -eq 0 ] && awk -v a="$fo" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b > 0 && d <= 1e-7 * b) }' &&
    ok "a 1.2 stage (no update) in montecarlo: made anew per sample, the sample the run of its draws" ||
    bad "1.2 stage in montecarlo (F_o $fo, run $want)"

# ABI 1.3: a stage built against the released 1.3 headers, with an update
# callback: run reports F_o over the load's weight; montecarlo updates the
# one instance per sample (its count rises: 2, 3, 4 with one thread) and the
# share follows each sample's drawn weight.
sed 's/^chain = .*/chain = static_line, inflation, load_share, descent/' "$base" >"$work/s13.ini"
run run "$work/s13.ini" --format csv --altitudes '6500 ft' --speeds '90 kt'
[ $? -eq 0 ] && head -1 "$work/out" | grep -q ',load_share,updates$' &&
    awk -F, 'NR == 2 { exit !($NF == 1 && $(NF - 1) > 4 && $(NF - 1) < 6) }' "$work/out" &&
    ok "1.3 stage: loads and runs" || bad "1.3 stage run"
printf '\n[dispersion]\nload.weight = uniform(200 lb, 300 lb)\n' >>"$work/s13.ini"
run montecarlo "$work/s13.ini" --samples 3 --seed 4 --threads 1 --altitudes '6500 ft' --speeds '90 kt' \
    --raw "$work/raw13.csv" -o "$work/mc13.txt"
[ $? -eq 0 ] && [ "$(cut -d, -f1,"$(head -1 "$work/raw13.csv" | tr ',' '\n' | grep -nx updates | cut -d: -f1)" "$work/raw13.csv" | tail -n +2 | tr '\n' ' ')" = "0,2 1,3 2,4 " ] &&
    awk -F, -v c="$(head -1 "$work/raw13.csv" | tr ',' '\n' | grep -nx load_share | cut -d: -f1)" \
        -v f="$(head -1 "$work/raw13.csv" | tr ',' '\n' | grep -nx f_o_lbf | cut -d: -f1)" \
        'NR > 1 { r = $f / $3 / $c; if (r < 0.9999999 || r > 1.0000001) bad = 1 } END { exit bad }' "$work/raw13.csv" &&
    ok "1.3 stage: montecarlo updates it per sample, with each sample's weight" || bad "1.3 update"

# ABI 1.5: a stage built against the released 1.5 headers that deploys at a
# speed of its own (contract: it ignores and replaces the launch speed) and
# has notes: `new` writes its typical speed and no [conditions] speeds (no
# stage reads them), run shows its speed as V_o, describe its notes.
own="own_speed,pilot_chute,line_deployment,inflation,descent"
run new --chain "$own" -o "$work/own.ini"
[ $? -eq 0 ] && grep -q '^speed = 130 ft/s$' "$work/own.ini" && grep -q '^; speeds = ' "$work/own.ini" &&
    run run "$work/own.ini" --format csv && [ "$(sed -n 2p "$work/out" | cut -d, -f4)" = 130 ] &&
    head -1 "$work/out" | grep -q ',v0_input_fts$' && ! grep -q warning "$work/err" &&
    ok "1.5 stage: its own speed is V_o, no speeds needed, its notes give new its typical value" ||
    bad "1.5 stage own_speed"
run describe own_speed
[ $? -eq 0 ] && grep -q "optional; required when speed = 200 ft/s or more" "$work/out" &&
    grep -q "typical: 2 ft; source: the ABI 1.5 test stage" "$work/out" &&
    ok "1.5 stage: describe gives its notes" || bad "1.5 describe"
sed 's/^; speeds = .*/speeds = 90 kt/' "$work/own.ini" >"$work/own2.ini"
run run "$work/own2.ini"
[ $? -eq 0 ] && grep -q "own2.ini:[0-9]*: \[conditions\] 'speeds' is ignored: no stage of the chain reads the launch speed (own_speed deploys" "$work/err" &&
    ok "1.5 stage: speeds given anyway are warned about" || bad "1.5 ignored speeds"

# ABI 1.6: a stage built against the released 1.6 headers, on the filling's
# clock with Ludtke's over-inflation, its events of a kind: simulate names its
# cutters' peak the disreef's and puts full open (t_o) at its first full
# open, before its over-inflation settles; the clock by time (growth_by =
# time) moves the opening; the lines' damping reaches it from [lines].
sed 's/^chain = .*/chain = static_line, reef_probe, descent/' "$base" >"$work/r16.ini"
run timeline --simulate "$work/r16.ini" --altitude 6500ft --speed 120kt --format csv
[ $? -eq 0 ] && grep -q ',reef_probe: the cutters fire,' "$work/out" &&
    grep -q ',line tension peak (disreef peak),' "$work/out" &&
    awk -F, '/reef_probe: the cutters fire/ { c = $3 } /disreef peak/ { d = $3 }
             END { exit !(c > 0 && d > c) }' "$work/out" &&
    run simulate "$work/r16.ini" --altitude 6500ft --speed 120kt --format csv &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i } NR == 2 { exit !($c["t_o_s"] > 0 && $c["f_o_lbf"] > 0) }' "$work/out" &&
    ok "1.6 stage: simulated on its clock, its cutters' peak the disreef's" || bad "1.6 stage reef_probe"
run simulate "$work/r16.ini" --altitude 6500ft --speed 120kt --format csv
tl=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "t_o_s") c = i } NR == 2 { print $c }' "$work/out")
run timeline --simulate "$work/r16.ini" --altitude 6500ft --speed 120kt --format csv
fo=$(awk -F, '/reef_probe: fully open/ { print $3 }' "$work/out")
[ -n "$fo" ] && awk -v a="$fo" -v b="$tl" 'BEGIN { d = a - b; exit !(d * d < 1e-12) }' &&
    ok "1.6 stage: t_o at its first full open ($tl s)" || bad "1.6 t_o '$tl' first full open '$fo'"
run simulate "$work/r16.ini" --altitude 6500ft --speed 120kt --format csv --set canopy.growth_by=time
tt=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "t_o_s") c = i } NR == 2 { print $c }' "$work/out")
run simulate "$work/r16.ini" --altitude 6500ft --speed 120kt --format csv --set lines.damping_ratio=0.5
f5=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "f_s_lbf") c = i } NR == 2 { print $c }' "$work/out")
run simulate "$work/r16.ini" --altitude 6500ft --speed 120kt --format csv --set lines.damping_ratio=0.05
f05=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "f_s_lbf") c = i } NR == 2 { print $c }' "$work/out")
awk -v a="$tt" -v b="$tl" -v s="$f5" -v t="$f05" 'BEGIN { d = (t - s) / s; exit !(a > 0 && (a - b) * (a - b) > 1e-6 && s > 0 && d * d > 1e-4) }' &&
    ok "1.6 stage: growth_by = time moves its opening ($tl s, $tt s); the lines' damping its snatch ($f05, $f5 lbf)" ||
    bad "1.6 growth_by '$tt' damping '$f05' '$f5'"

echo "abi: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
