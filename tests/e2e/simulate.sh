#!/bin/sh
# simulate: the run columns and the simulation's own, --history (its
# columns, time rising, touchdown at the landing zone), a stage without
# simulation callbacks refused (exit 2, saying which), a canopy not open
# before the ground (exit 0, "no", a warning naming the case), halving the
# tolerance, the closed form's limits, memory that does not grow with the
# cases, and the misuses of the options.
#
# usage: simulate.sh CHUTEPERF REPO_ROOT ABI_PLUGIN_DIR SIM_DEFECTS_DIR
set -u
exe=$1
root=$2
abi_plugins=$3
sim_defects=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"
t10=$root/conf/systems/t10.ini
one="--altitude 6500ft --speed 120kt"

# ---- the columns: run's first, then the simulation's ----
if expect 0 simulate "$t10" $one --format csv; then
    head -1 "$work/out" >"$work/sim.head"
    "$exe" run "$t10" --altitudes 6500ft --speeds 120kt --format csv 2>/dev/null >"$work/run.csv"
    drop_closed_form "$work/run.csv" # (run's closed-form indicators are its own)
    head -1 "$work/run.csv" >"$work/run.head"
    runcols=$(cat "$work/run.head")
    case $(cat "$work/sim.head") in
    "$runcols",f_max_lbf,f_max_cause,t_f_max_from_release_s,altitude_loss_ft,path_angle_line_stretch_deg,path_angle_open_deg,*opens_above_ground)
        ok "the CSV has run's columns, then the simulation's" ;;
    *) bad "columns: $(cat "$work/sim.head")" ;;
    esac
    for c in peak_tension_inflation_lbf t_peak_tension_inflation_from_release_s; do
        if grep -q ",$c," "$work/sim.head"; then ok "column $c"; else bad "no column $c"; fi
    done
    cp "$work/out" "$work/t10.csv"
    loss=$(col "$work/t10.csv" altitude_loss_ft)
    opens=$(col "$work/t10.csv" opens_above_ground)
    fo=$(col "$work/t10.csv" f_o_lbf)
    if awk -v l="$loss" -v f="$fo" 'BEGIN { exit !(l > 10 && l < 500 && f > 500 && f < 20000) }' && [ "$opens" = yes ]; then
        ok "T-10 at 6500 ft, 120 kt: opens above the ground, $loss ft lost, F_o $fo lbf"
    else
        bad "T-10: loss '$loss', opens '$opens', F_o '$fo'"
    fi
else
    bad "simulate t10"
fi

# ---- every shipped system simulates, every case opening above the ground
# with its F_o and t_o ----
for f in "$root"/conf/systems/*.ini "$root"/conf/examples/*.ini; do
    "$exe" simulate "$f" --format csv >"$work/out" 2>"$work/err"
    rc=$?
    # (a quoted name, which may hold commas, is set aside first)
    sed 's/^"[^"]*"/name/' "$work/out" >"$work/out.plain"
    if [ $rc -eq 0 ] && awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
            { n++; if ($c["opens_above_ground"] != "yes" || !($c["f_o_lbf"] > 0) || !($c["t_o_s"] > 0)) bad = 1 }
            END { exit bad || n == 0 }' "$work/out.plain"; then
        ok "$(basename "$f"): simulated, $(($(wc -l <"$work/out") - 1)) cases open with F_o and t_o"
    else
        bad "$(basename "$f"): exit $rc"
    fi
done
for fmt in table json; do
    if expect 0 simulate "$t10" $one --format $fmt && has out altitude_loss; then
        ok "--format $fmt has the simulation's quantities"
    else
        bad "--format $fmt"
    fi
done
if expect 0 simulate "$t10" $one --format json && has out '"simulation": {"f_max": {"value": [0-9.]*, "unit": "lbf"}' &&
    has out '"altitude_loss": {"value": [0-9.]*, "unit": "ft"}' && has out '"opens_above_ground": true'; then
    ok "JSON: simulation.opens_above_ground true, altitude_loss in ft"
else
    bad "JSON's simulation object"
fi

# ---- a stage without simulation callbacks (the ABI 1.3 test stage) ----
sed 's/^chain = .*/chain = static_line, inflation, load_share, descent/' "$t10" >"$work/nosim.ini"
export CHUTEPERF_PLUGIN_PATH="${CHUTEPERF_PLUGIN_PATH:+$CHUTEPERF_PLUGIN_PATH:}$abi_plugins"
if expect 2 simulate "$work/nosim.ini" && has err "stage 'load_share' takes no part in the simulation" && [ ! -s "$work/out" ]; then
    ok "a stage without callbacks: exit 2, named, nothing printed"
else
    bad "load_share refusal"
fi
if expect 0 run "$work/nosim.ini"; then ok "... and run still computes it"; else bad "run load_share"; fi

# ---- the aircraft as the primary (an extraction chute's own deployment):
# held at V_o, no altitude lost; the history's load columns are the
# aircraft's (level, x = V_o t) while the canopy falls behind it ----
ex=$root/conf/systems/extraction-15ft.ini
if expect 0 simulate "$ex" --altitude 6500ft --speed 150kt --history "$work/ex.csv" --format csv &&
    [ "$(col "$work/out" altitude_loss_ft)" = 0 ] &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        NR == 2 { v = $c["v_load_fts"]; if (!(v > 253.17 && v < 253.18)) bad = 1 }
        { d = $c["x_load_ft"] - v * $1; if ($c["v_load_fts"] != v || $c["z_load_ft"] != 6500 || d * d > 1e-6) bad = 1
          if ($c["tension_lbf"] > 0) taut = 1; if ($c["z_canopy_ft"] < 6499) fell = 1 }
        END { exit bad || !taut || !fell }' "$work/ex.csv"; then
    ok "extraction chute: the aircraft at V_o on its level path in every row, 0 ft lost, the canopy below it"
else
    bad "extraction chute held"
fi
# ... and a descent after it is refused, saying why (nothing descends)
sed 's/^chain = .*/chain = extraction, line_deployment, inflation, descent/' "$ex" >"$work/exd.ini"
printf '[load]\nweight = 500 lb\ndrag_area = 5 ft^2\n' >>"$work/exd.ini"
if expect 1 run "$work/exd.ini" --altitudes 6500ft --speeds 120kt && has err "nothing descends" &&
    expect 1 simulate "$work/exd.ini" --altitude 6500ft --speed 120kt && has err "nothing descends"; then
    ok "an extraction chute's chain with a descent: each case fails, saying nothing descends"
else
    bad "extraction chute descent"
fi

# ---- reefed cutters that fire before the canopy reaches the reefed inlet:
# the disreef event at the delay, not held; the closed form's t_f ----
if expect 0 timeline --simulate "$root/conf/systems/g11a.ini" --altitude 6500ft --speed 60kt --set 'reefed.delay=0.001 s'; then
    ls=$(awk 'index($0, "lines stretched") { print $1; exit }' "$work/out")
    dr=$(awk 'index($0, "disreef (reefing cutters fire)") { print $1; exit }' "$work/out")
    if awk -v a="$ls" -v b="$dr" 'BEGIN { d = b - a - 0.001; exit !(d * d < 1.1e-6) }' &&
        expect 0 timeline "$root/conf/systems/g11a.ini" --altitude 6500ft --speed 60kt --set 'reefed.delay=0.001 s' &&
        awk 'index($0, "lines stretched") { a = $1 } index($0, "disreef (reefing") { b = $1 } END { d = b - a - 0.001; exit !(d * d < 1.1e-6) }' "$work/out"; then
        ok "reefed.delay 0.001 s: disreef 0.001 s after line stretch, simulated ($ls -> $dr s) and closed form"
    else
        bad "reefed short delay: line stretch '$ls', disreef '$dr'"
    fi
else
    bad "timeline --simulate g11a short delay"
fi

# ---- a canopy not open before the ground still has its opening's load
# as F_o, and the margins are taken against f_max, the largest line
# tension of the deployment ----
if expect 0 simulate "$root/conf/examples/ringsail-3-stage.ini" --speed 400kt --altitude 11500ft \
    --set conditions.height_above_ground=1500ft --format csv &&
    [ "$(col "$work/out" opens_above_ground)" = no ] &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i } NR == 2 {
        ms = 80 * 1500 / (1.5 * $c["f_max_lbf"]) - 1; d = ms - $c["margin_f_o"]
        exit !($c["f_o_lbf"] > 0 && $c["f_max_lbf"] >= $c["f_o_lbf"] &&
               $c["f_max_lbf"] == $c["peak_tension_staged_reefing_lbf"] && d * d < 1e-12 && $c["margin_f_o"] < 0) }' "$work/out"; then
    ok "not open before the ground: F_o $(col "$work/out" f_o_lbf) lbf, the margin against f_max $(col "$work/out" f_max_lbf) lbf"
else
    bad "F_o of a canopy not open"
fi
# ---- staged reefing whose last stage does not over-inflate (o = 1): full
# open at the first full open, whatever its decay time ----
ring=$root/conf/examples/ringsail-3-stage.ini
if expect 0 timeline --simulate "$ring" --set 'staged_reefing.overinflation=1.1, 1.1, 1' \
    --set 'staged_reefing.overinflation_decay=0.5 s, 0.5 s, 1 s' && ! has out "settles" &&
    expect 0 simulate "$ring" --set 'staged_reefing.overinflation=1.1, 1.1, 1' \
    --set 'staged_reefing.overinflation_decay=0.5 s, 0.5 s, 1 s' --format csv &&
    awk -v t="$(col "$work/out" t_o_s)" -v ls="$(col "$work/out" t_dt_s)" -v f="$(col "$work/out" t_f_s)" \
        'BEGIN { d = t - ls - f; exit !(d * d < 1e-12) }'; then
    ok "staged, o = 1 on the last stage: no settling, t_o = t_Dt + t_f"
else
    bad "staged o = 1"
fi

# ---- the descent: one body, the lines carrying the load's weight, the
# canopy drawn above the load (no jump at full open) ----
if expect 0 simulate "$root/conf/systems/g11a.ini" --altitude 6500ft --speed 120kt --history "$work/gd.csv" -o /dev/null &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        { dz = $c["z_canopy_ft"] - $c["z_load_ft"]; if (NR > 2 && (pz - dz) * (pz - dz) > 400) jump = 1; pz = dz; last = $c["tension_lbf"]; gap = dz }
        END { exit jump || !(last > 3400 && last < 3600) || !(gap > 90 && gap < 110) }' "$work/gd.csv"; then
    ok "descent: no jump of the canopy, the lines at the load's weight on the ground, the canopy 95 ft above"
else
    bad "descent history"
fi

# ---- reefed: the cutters fire `delay` after line stretch, the drag area
# held at the reefed inlet until they do ----
event_time() { awk -v what="$2" 'index($0, what) { print $1; exit }' "$1"; }
g11=$root/conf/systems/g11a.ini
if expect 0 timeline --simulate "$g11" --altitude 6500ft --speed 150kt; then
    ls=$(event_time "$work/out" "lines stretched")
    dr=$(event_time "$work/out" "disreef (reefing cutters fire)")
    op=$(event_time "$work/out" "canopy fully open")
    if awk -v a="$ls" -v b="$dr" -v c="$op" 'BEGIN { d = b - a - 2; exit !(a > 0 && d < 0.0011 && d > -0.0011 && c > b) }'; then
        ok "g11a: disreef 2 s after line stretch ($ls s, $dr s), full open after ($op s)"
    else
        bad "g11a events: line stretch '$ls', disreef '$dr', open '$op'"
    fi
    if expect 0 simulate "$g11" --altitude 6500ft --speed 150kt --history "$work/g11.csv" -o /dev/null &&
        awk -F, -v ls="$ls" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
            $1 > ls + 1.2 && $1 < ls + 1.95 { if (held == "") held = $c["drag_area_ft2"]; else if ($c["drag_area_ft2"] != held) bad = 1; n++ }
            $1 > ls + 2.5 && $1 < ls + 3 && !($c["drag_area_ft2"] > 2 * held) { bad = 1 }
            END { exit bad || n < 2 || !(held > 12.25) }' "$work/g11.csv"; then
        ok "g11a: the drag area held at the reefed inlet until disreef, growing after"
    else
        bad "g11a reefed hold"
    fi
else
    bad "timeline --simulate g11a"
fi

# ---- staged reefing: each stage's cutters at their times after line
# stretch; stage 1 holds lambda_1 (C_D S)_0 once its over-inflation decays ----
rs=$root/conf/examples/ringsail-3-stage.ini
if expect 0 timeline --simulate "$rs"; then
    ls=$(event_time "$work/out" "lines stretched")
    c1=$(event_time "$work/out" "reefed stage 1's cutters fire")
    c2=$(event_time "$work/out" "reefed stage 2's cutters fire")
    if awk -v a="$ls" -v b="$c1" -v c="$c2" 'BEGIN { d = b - a - 10; e = c - a - 16; exit !(a > 0 && d * d < 1.3e-6 && e * e < 1.3e-6) }' &&
        expect 0 simulate "$rs" --history "$work/rs.csv" -o /dev/null &&
        awk -F, -v ls="$ls" 'BEGIN { want = 0.06 * 0.80 * atan2(0, -1) / 4 * 116 * 116 }
            NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
            $1 > ls + 5 && $1 < ls + 9.9 { d = $c["drag_area_ft2"] / want - 1; if (d * d > 1e-12) bad = 1; n++ }
            END { exit bad || n < 1 }' "$work/rs.csv"; then
        ok "ringsail: cutters 10 s and 16 s after line stretch ($c1 s, $c2 s); stage 1 at 0.06 (C_D S)_0"
    else
        bad "ringsail stages: line stretch '$ls', cutters '$c1' '$c2'"
    fi
else
    bad "timeline --simulate ringsail"
fi

# ---- where the closed form's opening fails (the ringsail would reach the
# ground reefed), the simulation still flies the case: exit 0, "no", a
# warning ----
low="--altitudes 6500ft --speeds 120kt --set conditions.height_above_ground=1500ft"
if expect 1 run "$rs" $low && has err "reaches the ground before the canopy is open" &&
    expect 0 simulate "$rs" $low --format csv && [ "$(col "$work/out" opens_above_ground)" = no ] &&
    has err "case 6500 ft, 120 kt: the canopy is not open before the load reaches the ground"; then
    ok "ringsail 1500 ft above the ground: run fails the case, simulate gives 'no' with a warning"
else
    bad "ringsail low"
fi

# ---- --history ----
if expect 0 simulate "$t10" $one --history "$work/h.csv" -o /dev/null; then
    want="t_from_release_s,x_load_ft,z_load_ft,v_load_fts,x_canopy_ft,z_canopy_ft,v_canopy_fts,tension_lbf,drag_area_ft2,q_psf,vx_load_fts,vz_load_fts,vx_canopy_fts,vz_canopy_fts"
    if [ "$(head -1 "$work/h.csv")" = "$want" ]; then ok "--history: the columns"; else bad "--history header: $(head -1 "$work/h.csv")"; fi
    if awk -F, 'NR > 2 && $1 <= prev { bad = 1 } NR > 1 { prev = $1 } END { exit bad }' "$work/h.csv"; then
        ok "--history: time rises row by row ($(wc -l <"$work/h.csv") rows)"
    else
        bad "--history: time not rising"
    fi
    last=$(tail -1 "$work/h.csv" | cut -d, -f3)
    if awk -v z="$last" 'BEGIN { d = z - 5000; exit !(d < 0.01 && d > -0.01) }'; then
        ok "--history: touchdown at the landing zone (z = $last ft)"
    else
        bad "--history: last altitude $last ft, not 5000"
    fi
    first=$(sed -n 2p "$work/h.csv" | cut -d, -f1-3)
    if [ "$first" = "0,0,6500" ]; then ok "--history: from the release point"; else bad "--history first row $first"; fi
else
    bad "--history"
fi
if expect 0 simulate "$t10" $one --history "$work/h.si.csv" --units si -o /dev/null &&
    [ "$(head -1 "$work/h.si.csv")" = "t_from_release_s,x_load_m,z_load_m,v_load_ms,x_canopy_m,z_canopy_m,v_canopy_ms,tension_n,drag_area_m2,q_pa,vx_load_ms,vz_load_ms,vx_canopy_ms,vz_canopy_ms" ]; then
    ok "--history --units si: SI names"
else
    bad "--history --units si"
fi
if expect 2 simulate "$t10" --history "$work/many.csv" && has err "history of one case" && [ ! -e "$work/many.csv" ]; then
    ok "--history of a grid: refused, nothing written"
else
    bad "--history of a grid"
fi
if expect 2 simulate "$t10" $one --history "$work/same.csv" -o "$work/same.csv" && has err "same destination"; then
    ok "--history and -o the same file: refused"
else
    bad "--history = -o"
fi
if expect 2 run "$t10" --history "$work/x.csv" && has err "does not apply to run"; then
    ok "--history does not apply to run"
else
    bad "run --history"
fi
if expect 2 simulate "$t10" $one --altitudes 6500ft && has err "not both"; then
    ok "--altitude with --altitudes: refused"
else
    bad "--altitude and --altitudes"
fi
for tol in 0 1e-2 1e-14 abc; do
    if expect 2 simulate "$t10" $one --tolerance $tol && has err "tolerance"; then ok "--tolerance $tol: refused"; else bad "--tolerance $tol"; fi
done

# ---- not open before the ground: exit 0, "no", a warning naming the case ----
if expect 0 simulate "$t10" $one --set 'conditions.height_above_ground=40 ft' --format csv &&
    [ "$(col "$work/out" opens_above_ground)" = no ] &&
    has err "warning: .*t10.ini: case 6500 ft, 120 kt: the canopy is not open before the load reaches the ground"; then
    ok "a 40 ft drop: opens_above_ground no, a warning naming the case, exit 0"
else
    bad "40 ft drop: $(cat "$work/out" | tail -1)"
fi

# ---- halving the tolerance moves peak forces and times by under 0.5 %: the
# T-10, an extraction chute behind the aircraft, a reefed and a staged canopy ----
halve() { # FILE COLUMNS...
    f=$1
    shift
    "$exe" simulate "$f" $one --format csv --tolerance 1e-8 >"$work/a.csv" 2>/dev/null
    "$exe" simulate "$f" $one --format csv --tolerance 5e-9 >"$work/b.csv" 2>/dev/null
    for c in "$@"; do
        a=$(col "$work/a.csv" $c)
        b=$(col "$work/b.csv" $c)
        if awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b > 0 && d <= 0.005 * b) }'; then
            ok "$(basename "$f"): tolerance halved: $c $a -> $b"
        else
            bad "$(basename "$f"): tolerance halved: $c $a -> $b"
        fi
    done
}
halve "$t10" f_s_lbf f_o_lbf t_dt_s t_f_s t_o_s t_t_s altitude_loss_ft t_peak_tension_inflation_from_release_s
halve "$ex" f_s_lbf f_o_lbf t_dt_s t_f_s t_o_s t_peak_tension_inflation_from_release_s
halve "$g11" f_s_lbf f_o_lbf t_dt_s t_f_s t_o_s t_t_s altitude_loss_ft t_peak_tension_reefed_from_release_s
one_saved=$one
one="--altitude 10000ft --speed 150kt"
halve "$rs" f_s_lbf f_o_lbf t_dt_s t_f_s t_o_s t_t_s altitude_loss_ft t_peak_tension_staged_reefing_from_release_s
one=$one_saved

# ---- a steep path: the load's path at line stretch is steeper still ----
if expect 0 simulate "$t10" $one --set 'conditions.path_angle=45 deg' --format csv; then
    a=$(col "$work/out" path_angle_line_stretch_deg)
    if awk -v a="$a" 'BEGIN { exit !(a > 45 && a < 90) }'; then ok "path_angle 45 deg: line stretch at $a deg"; else bad "steep: $a deg"; fi
else
    bad "steep path"
fi

# ---- memory does not grow with the cases ----
alts=$(i=0; while [ $i -lt 8 ]; do printf '%s%d ft' "${sep:-}" $((2000 + 500 * i)); sep=', '; i=$((i + 1)); done)
sep=
s16=$(i=0; while [ $i -lt 16 ]; do printf '%s%d kt' "${sep:-}" $((70 + 5 * i)); sep=', '; i=$((i + 1)); done)
sep=
s256=$(i=0; while [ $i -lt 256 ]; do printf '%s%d.%d kt' "${sep:-}" $((70 + i / 4)) $((i % 4 * 25)); sep=', '; i=$((i + 1)); done)
# (not under ASan: its allocator's own pools warm up over the first few
# thousand cases, 22 MB at 128 cases to 23.5 MB from 4,096 on, level after;
# the gcc build's process is the program's memory, and is measured)
if nm -D "$exe" 2>/dev/null | grep -q __asan_init || ldd "$exe" 2>/dev/null | grep -q libasan; then
    echo "skip memory growth under AddressSanitizer (measured in the gcc build)"
elif [ -x /usr/bin/time ]; then
    /usr/bin/time -f %M -o "$work/m1" "$exe" simulate "$t10" --altitudes "$alts" --speeds "$s16" --format csv -o /dev/null
    /usr/bin/time -f %M -o "$work/m2" "$exe" simulate "$t10" --altitudes "$alts" --speeds "$s256" --format csv -o /dev/null
    m1=$(tail -1 "$work/m1")
    m2=$(tail -1 "$work/m2")
    if [ "$m2" -le $((m1 + 1024)) ]; then ok "128 and 2,048 cases: $m1 and $m2 KiB"; else bad "memory grows: $m1 -> $m2 KiB"; fi
fi


# ---- run --ground-check: the closed form's columns, then the simulation's three ----
if expect 0 run "$t10" --ground-check --format csv &&
    head -1 "$work/out" | grep -q ',file,error,v0_kt,altitude_loss_ft,opens_above_ground,t_t_ground_checked_s$' &&
    [ "$(col "$work/out" opens_above_ground 3)" = yes ]; then
    "$exe" run "$t10" --format csv >"$work/plain.csv"
    if [ "$(col "$work/out" f_o_lbf 3)" = "$(col "$work/plain.csv" f_o_lbf 3)" ]; then
        ok "run --ground-check: run's numbers, then altitude_loss_ft and opens_above_ground"
    else
        bad "--ground-check changed run's numbers"
    fi
else
    bad "run --ground-check"
fi
if expect 0 run "$t10" --ground-check --set 'conditions.height_above_ground=100 ft' --altitudes 6500ft --format csv &&
    [ "$(col "$work/out" opens_above_ground)" = no ] && has err "not open before the load reaches the ground (simulated)"; then
    ok "run --ground-check: a 100 ft drop flagged by the simulation, exit 0"
else
    bad "--ground-check 100 ft"
fi
# the closed form's own fall (at least V_e's descent after a fall at g)
# already puts a 60 ft drop at 60 kt on the ground: the case fails
if expect 1 run "$t10" --ground-check --set 'conditions.height_above_ground=60 ft' --altitudes 6500ft --format csv &&
    [ "$(col "$work/out" opens_above_ground 4)" = no ] && has err "case 6500 ft, 60 kt: the canopy is not open before the load reaches the ground: by the closed form's own fall"; then
    ok "run --ground-check: a 60 ft drop fails by the closed form's own fall, exit 1"
else
    bad "--ground-check 60 ft"
fi
if expect 2 run "$work/nosim.ini" --ground-check && has err "ground-check simulates every case: stage 'load_share'"; then
    ok "run --ground-check of a chain that cannot be simulated: exit 2"
else
    bad "--ground-check load_share"
fi
if expect 2 simulate "$t10" --ground-check && has err "does not apply to simulate"; then ok "--ground-check is run's"; else bad "simulate --ground-check"; fi

# ---- timeline --simulate: the simulated events, from release to the ground ----
if expect 0 timeline "$t10" --simulate --altitude 6500ft --speed 120kt --format csv &&
    [ "$(sed -n 2p "$work/out" | cut -d, -f2)" = release ] &&
    grep -q ',lines stretched,' "$work/out" && grep -q ',"canopy fully open' "$work/out" &&
    [ "$(tail -1 "$work/out" | cut -d, -f2)" = "the load on the ground" ]; then
    ok "timeline --simulate: release, line stretch, full open, the ground"
else
    bad "timeline --simulate: $(tr '\n' ';' <"$work/out")"
fi

# ---- the charts: no line across what the closed form does not model ----
mkdir -p "$work/fakebin"
printf '#!/bin/sh\ncat >"%s/script.gp"\nprintf "<svg/>\\n"\n' "$work" >"$work/fakebin/gnuplot"
chmod +x "$work/fakebin/gnuplot"
if PATH="$work/fakebin:$PATH" "$exe" plot "$t10" --timeline -o "$work/tl.svg" 2>"$work/err" &&
    grep -q '^plot \$events using 1:2 with points' "$work/script.gp" && ! grep -q 'lines' "$work/script.gp"; then
    ok "plot --timeline (closed form): the events as points, no line between them"
else
    bad "plot --timeline draws lines: $(grep '^plot' "$work/script.gp")"
fi
if PATH="$work/fakebin:$PATH" "$exe" plot "$t10" --timeline --simulate -o "$work/tl.svg" 2>"$work/err" &&
    grep -q 'plot \$history using 1:4 with lines' "$work/script.gp" &&
    [ "$(sed -n '/^\$history << EOD$/,/^EOD$/p' "$work/script.gp" | wc -l)" -gt 100 ]; then
    ok "plot --timeline --simulate: the history's lines ($(sed -n '/^\$history << EOD$/,/^EOD$/p' "$work/script.gp" | wc -l) rows)"
else
    bad "plot --timeline --simulate"
fi
if expect 2 plot "$t10" --simulate -o "$work/x.svg" && has err "give --timeline"; then ok "plot --simulate without --timeline: refused"; else bad "plot --simulate alone"; fi

# ---- a plugin's simulation that would crash or run forever fails its
# case, naming the stage (tests/plugins/sim_defects.c) ----
for d in bad_event_name:"gave an event name that" heap_event_name:"gave an event name that" \
         never_clears:"its events came 10000 times" stalls:"the integration took"; do
    name=${d%%:*} want=${d#*:}
    sed "s/^chain = .*/chain = static_line, inflation, sim_$name/" "$t10" >"$work/defect.ini"
    CHUTEPERF_PLUGIN_PATH=$sim_defects "$exe" simulate "$work/defect.ini" $one --max-steps 200000 \
        >"$work/out" 2>"$work/err"
    rc=$?
    if [ $rc -eq 1 ] && grep -q "case 6500 ft, 120 kt: sim_$name: .*$want" "$work/err"; then
        ok "sim_$name: the case fails naming the stage ($want)"
    else
        bad "sim_$name: exit $rc, $(grep -v warning "$work/err" | head -c 300)"
    fi
done
# more events than are kept: said, with how many
sed "s/^chain = .*/chain = static_line, inflation, sim_many_events/" "$t10" >"$work/many.ini"
for cmd in simulate "timeline --simulate"; do
    # shellcheck disable=SC2086
    CHUTEPERF_PLUGIN_PATH=$sim_defects "$exe" $cmd "$work/many.ini" $one >"$work/out" 2>"$work/err"
    rc=$?
    [ $rc -eq 0 ] && grep -q "warning: .*case 6500 ft, 120 kt: [0-9]* events and 0 tension peaks beyond the 256 and 128 kept are not shown" "$work/err" &&
        ok "$cmd: 300 events of a stage, more than kept: a warning says how many are not shown" ||
        bad "$cmd many events: exit $rc, $(grep -v 'warning: .*lines' "$work/err" | head -c 300)"
done
# the step budget: --max-steps, its bounds
CHUTEPERF_PLUGIN_PATH=$sim_defects "$exe" simulate "$work/defect.ini" $one --max-steps 5000 >"$work/out" 2>"$work/err"
[ $? -eq 1 ] && grep -q "sim_stalls: the integration took 5001 steps .*--max-steps" "$work/err" &&
    ok "--max-steps 5000: the case fails at 5001 steps, saying so" || bad "--max-steps 5000: $(grep -v warning "$work/err" | head -c 300)"
for v in 999 x "" 1e6 -5 1000000001; do
    if expect 2 simulate "$t10" $one --max-steps "$v" && has err "max-steps"; then
        ok "--max-steps '$v': refused"
    else
        bad "--max-steps '$v'"
    fi
done
expect 2 sweep "$t10" --vary 'load.weight=200 lb:300 lb:50 lb' --max-steps 5000 && has err "max-steps" &&
    ok "--max-steps does not apply to sweep" || bad "--max-steps sweep"

# ---- the hostile review's cases ----
# (a simulation that fails: a stage that gives an event name no string of
# its own; the closed form is fine)
sed "s/^chain = .*/chain = static_line, inflation, sim_bad_event_name/" "$t10" >"$work/fails.ini"
if CHUTEPERF_PLUGIN_PATH=$sim_defects expect 1 run "$work/fails.ini" --altitudes 2500ft --speeds 120kt --ground-check --format csv &&
    tail -1 "$work/out" | grep -q -- '--ground-check: sim_bad_event_name: its bodies callback gave an event name that' && has err "ground-check: sim_bad_event_name"; then
    ok "run --ground-check: a simulation that fails fails the case, its row saying why (exit 1)"
else
    bad "ground-check failure: $(tail -1 "$work/out" | cut -c1-200)"
fi
if CHUTEPERF_PLUGIN_PATH=$sim_defects expect 1 simulate "$work/fails.ini" --altitude 2500ft --speed 120kt --history "$work/failed.csv" -o "$work/failed.out" &&
    [ ! -e "$work/failed.csv" ] && has err "no history is written" && ! has err "nan"; then
    ok "a failed case: no history written, no NaN in the message"
else
    bad "failed case's history: $(head -c 300 "$work/err")"
fi
if expect 1 simulate "$t10" $one --set 'canopy.pack_drag_area=700 ft^2' && has err "pack's drag area"; then
    ok "a pack drag area above the inflated canopy's: the case fails, saying why"
else
    bad "pack drag area: $(head -c 200 "$work/err")"
fi
"$exe" simulate "$t10" --altitude 6500ft --speed 60kt --set 'lines.strength=1 lbf' --format csv >"$work/soft.csv" 2>/dev/null
if [ -n "$(col "$work/soft.csv" f_o_lbf)" ] &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i } NR == 2 { exit !($c["f_o_lbf"] > 0 && $c["f_o_lbf"] <= $c["f_max_lbf"] && $c["f_o_lbf"] <= $c["peak_tension_inflation_lbf"] * (1 + 1e-12)) }' "$work/soft.csv"; then
    ok "soft lines that cannot carry the rigid lines' load: F_o the most they carry in the opening ($(col "$work/soft.csv" f_o_lbf) lbf)"
else
    bad "soft lines: F_s '$(col "$work/soft.csv" f_s_lbf)' F_o '$(col "$work/soft.csv" f_o_lbf)'"
fi
for a in 0.1 20; do
    "$exe" simulate "$t10" $one --set "load.drag_area=$a ft^2" --format csv >"$work/ve$a.csv" 2>/dev/null
done
if [ "$(col "$work/ve0.1.csv" v_e_fts)" != "$(col "$work/ve20.csv" v_e_fts)" ]; then
    ok "the descent counts the load's drag: V_e $(col "$work/ve0.1.csv" v_e_fts) and $(col "$work/ve20.csv" v_e_fts) ft/s"
else
    bad "V_e does not change with the load's drag area"
fi
if expect 0 simulate "$t10" $one --set 'conditions.height_above_ground=40 ft' --format csv &&
    [ -z "$(col "$work/out" altitude_loss_ft)" ] && [ -n "$(col "$work/out" t_t_s)" ]; then
    ok "not open: no altitude loss to full open, t_T the time to the ground"
else
    bad "not open: loss '$(col "$work/out" altitude_loss_ft)', t_T '$(col "$work/out" t_t_s)'"
fi
: >"$work/rep.csv"
ln -s "$work/rep.csv" "$work/link.csv"
if expect 2 simulate "$t10" $one --history "$work/link.csv" -o "$work/rep.csv" && has err "same destination"; then
    ok "--history a link to the report: refused"
else
    bad "--history link"
fi
if expect 2 simulate "$t10" $one --history - && has err "same destination"; then ok "--history - with the report on stdout: refused"; else bad "--history -"; fi
echo keep >"$work/keep.csv"
if [ -w /dev/full ] && expect 3 simulate "$t10" $one --history /dev/full -o "$work/keep.csv" &&
    [ "$(cat "$work/keep.csv")" = keep ]; then
    ok "--history unwritable: exit 3, the report's file left as it was"
elif [ ! -w /dev/full ]; then
    ok "(no /dev/full here)"
else
    bad "--history /dev/full: keep.csv now '$(head -c 80 "$work/keep.csv")'"
fi
if expect 0 timeline "$t10" --simulate $one --format csv && grep -q ',opening force F_o: the largest load of the inflation' "$work/out" &&
    grep -q '"line tension peak (F_s, snatch)"' "$work/out"; then
    ok "timeline --simulate lists the opening force and the snatch's peak"
else
    bad "timeline --simulate peaks"
fi

echo "simulate: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
