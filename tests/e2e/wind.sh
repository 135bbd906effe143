#!/bin/sh
# Winds and soundings end to end (docs/wind.md): run's landing columns
# against the closed form by hand (a constant wind drifts the load by the
# wind times t_T; AFMAN 11-231's D = K A V with K from the system's own
# V_e), the track's axes, the SI columns, the sounding's density in the
# loads, and every malformed [wind], [atmosphere] sounding and heading
# refused with file:line (exit 2), a case beyond the sounding failed (exit 1).
#
# usage: wind.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"

t10=$root/conf/systems/t10.ini
KT=1.6878098571011957 # ft/s in a knot (1852/3600 m/s over 0.3048 m)

# a T-10 in a constant wind of W kt from FROM, the track HEADING
constant() { # NAME W FROM HEADING
    sed "s/^height_above_ground = 1500 ft/height_above_ground = 1500 ft\nheading = $4 deg/" "$t10" >"$work/$1.ini"
    printf '\n[wind]\nspeed = %s kt\nfrom = %s deg\n' "$2" "$3" >>"$work/$1.ini"
}
# LABEL FILE COND: COND (awk, on a row's columns by name, c["name"]) holds on every row
check_rows() { # LABEL FILE AWK-CONDITION (on the row, by c["name"])
    awk -F, "NR == 1 { for (i = 1; i <= NF; i++) c[\$i] = i; next }
             { n++; if (!($3)) { bad++; print \"     row \" NR \": \" \$0 > \"/dev/stderr\" } }
             END { exit !(n > 0 && bad == 0) }" "$2" && ok "$1" || bad "$1"
}
near() { echo "(($1) - ($2) <= 1e-9 * (($2) < 0 ? -($2) : ($2)) + 1e-9 && ($2) - ($1) <= 1e-9 * (($2) < 0 ? -($2) : ($2)) + 1e-9)"; }

# A constant wind from the west, the track due east: all downrange, exactly
# the wind times t_T (the opening phase at the release wind, then Eqn 7's
# descent); AFMAN's D = K A V with K = 1 / V_e for the descent.
constant west 20 270 90
expect 0 run "$work/west.ini" --format csv &&
    check_rows "constant wind: drift = wind x t_T, every case" "$work/out" \
        "$(near '$c["drift_ft"]' "20 * $KT * \$c[\"t_t_s\"]")" &&
    check_rows "constant wind: all of it downrange along a track with the wind" "$work/out" \
        "$(near '$c["downrange_ft"]' '$c["drift_ft"]') && \$c[\"crossrange_ft\"] == 0" &&
    check_rows "the opening phase: the release wind x t_o" "$work/out" \
        "$(near '$c["opening_drift_ft"]' "20 * $KT * \$c[\"t_o_s\"]")" &&
    check_rows "AFMAN 11-231 D = K A V, K = 1 / V_e: the descent's drift" "$work/out" \
        "$(near '$c["drift_ft"] - $c["opening_drift_ft"]' "(\$c[\"release_altitude_ft\"] - \$c[\"landing_altitude_ft\"]) / \$c[\"v_e_fts\"] * 20 * $KT")" ||
    bad "constant wind run"
cp "$work/out" "$work/west.csv"
# the landing's columns, last, in this order (the checks above read them by name)
head -n 1 "$work/west.csv" | grep -q ',closed_form_reason,downrange_ft,crossrange_ft,drift_ft,opening_drift_ft,landing_speed_fts,landing_vertical_speed_fts,landing_horizontal_speed_fts,landing_energy_ftlbf,landing_energy_vertical_ftlbf,landing_energy_horizontal_ftlbf$' &&
    head -n 1 "$work/west.csv" | grep -q ',t_t_s,' && head -n 1 "$work/west.csv" | grep -q ',v_e_fts,' &&
    ok "the landing's columns after the closed form's" || bad "the landing's columns"
# the landing: the wind across, Eqn 6's rate at the landing zone down; the energy the load's
check_rows "the landing's horizontal speed is the wind's" "$work/west.csv" \
    "$(near '$c["landing_horizontal_speed_fts"]' "20 * $KT")"
check_rows "landing speed and energy from their components" "$work/west.csv" \
    "$(near '$c["landing_speed_fts"]^2' '$c["landing_vertical_speed_fts"]^2 + $c["landing_horizontal_speed_fts"]^2') && $(near '$c["landing_energy_ftlbf"]' '$c["landing_energy_vertical_ftlbf"] + $c["landing_energy_horizontal_ftlbf"]') && $(near '$c["landing_energy_horizontal_ftlbf"]' "0.5 * 250 / 32.17404855643044 * (20 * $KT)^2")"
# the track due north: the east is to the right; due south: to the left
constant north 20 270 0
expect 0 run "$work/north.ini" --format csv &&
    check_rows "track north: a wind toward the east lands right of the track" "$work/out" \
        "$(near '$c["crossrange_ft"]' '$c["drift_ft"]') && \$c[\"downrange_ft\"] == 0" ||
    bad "track north"
constant south 20 270 180
expect 0 run "$work/south.ini" --format csv &&
    check_rows "track south: left of the track" "$work/out" \
        "$(near '$c["crossrange_ft"]' '-$c["drift_ft"]')" || bad "track south"
# no wind: no landing columns (the goldens hold the rest byte for byte)
expect 0 run "$t10" --format csv && ! head -n 1 "$work/out" | grep -q "downrange" &&
    ok "no wind: no landing columns" || bad "no wind"
# a calm [wind] (0 kt) lands under the release point
constant calm 0 0 90
expect 0 run "$work/calm.ini" --format csv &&
    check_rows "a calm wind: no drift" "$work/out" '$c["drift_ft"] == 0' || bad "calm"
# SI: the same landing in m, m/s and J
expect 0 run "$work/west.ini" --format csv --units si &&
    paste -d, "$work/west.csv" "$work/out" >"$work/both.csv" &&
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if (!($i in c)) c[$i] = i; next }
        { n++
          d = $c["drift_m"] - $c["drift_ft"] * 0.3048; if (d < 0) d = -d; if (d > 1e-6 * $c["drift_m"]) b++
          e = $c["landing_energy_j"] - $c["landing_energy_ftlbf"] * 1.3558179483314004
          if (e < 0) e = -e; if (e > 1e-6 * $c["landing_energy_j"]) b++
          s = $c["landing_speed_ms"] - $c["landing_speed_fts"] * 0.3048; if (s < 0) s = -s
          if (s > 1e-6 * $c["landing_speed_ms"]) b++ }
        END { exit !(n > 0 && b == 0) }' "$work/both.csv" &&
    ok "SI: drift in m, landing speed in m/s, energy in J" || bad "SI landing columns"
# JSON: a landing object in each case
expect 0 run "$work/west.ini" --format json && has out '"landing"' && has out '"downrange"' &&
    ok "JSON: each case's landing object" || bad "JSON landing"
# JSON: the wind and the air each system's numbers were computed in
expect 0 run "$work/west.ini" --format json && has out '"wind": {' && has out '"source": "\[wind\]"' &&
    has out '"heading": {"value": 90' && ok "JSON: the system's wind and heading" || bad "JSON wind"
expect 0 run "$root/conf/examples/t10-sounding.ini" --format json &&
    has out '"sounding": "[^"]*standard-sounding.txt"' && ok "JSON: the system's sounding" ||
    bad "JSON sounding"
# the table: a line under each case
expect 0 run "$work/west.ini" && has out "downrange .* ft, crossrange 0 ft, landing_speed" &&
    ok "the table's landing line" || bad "table landing line"

# sweep: each variant's landing is run's of the same file (its first variant
# is the file's own weight), and a heavier load drifts less
lw=$root/conf/examples/t10-layered-wind.ini
drifts() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "drift_ft") k = i; next } { print $k }' "$1"; }
expect 0 run "$lw" --format csv && drifts "$work/out" >"$work/run.drift" &&
    expect 0 sweep "$lw" --vary 'load.weight=250 lb, 300 lb' --format csv &&
    drifts "$work/out" >"$work/sweep.drift" && n=$(wc -l <"$work/run.drift") &&
    head -n "$n" "$work/sweep.drift" | cmp -s - "$work/run.drift" &&
    awk -v n="$n" 'NR <= n { a[NR] = $1; next } { m++; if (!($1 < a[NR - n])) bad++ }
                   END { exit !(m == n && bad == 0) }' "$work/sweep.drift" &&
    ok "sweep: a variant's landing is run's; a heavier load drifts less" || bad "sweep landing"
# The shipped examples: a layered wind and a sounding run; the sounding's
# loads are the standard day's within its rounding (0.1 hPa, 0.1 K)
for f in t10-layered-wind t10-sounding; do
    expect 0 run "$root/conf/examples/$f.ini" --format csv && has out "downrange_ft" &&
        ok "conf/examples/$f.ini runs with its landing" || bad "conf/examples/$f.ini"
done
expect 0 run "$root/conf/examples/t10-sounding.ini" --format csv && cp "$work/out" "$work/snd.csv" &&
    expect 0 run "$t10" --format csv &&
    awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) if ($i == "f_o_lbf") k = i; next }
        NR == FNR { std[FNR] = $k; next }
        { n++; a = std[FNR]; d = ($k - a) / a; if (d < 0) d = -d; if (d > 2e-3 || d == 0) bad++ }
        END { exit !(n > 0 && bad == 0) }' "$work/out" "$work/snd.csv" &&
    ok "the sounding's density moves F_o, by under 0.2 %" || bad "sounding density in the loads"

# Refusals: exit 2, file:line and why
refuse() { # NAME EXPECTED-TEXT (the file is $work/NAME.ini)
    "$exe" check "$work/$1.ini" >"$work/out" 2>"$work/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -qF -- "$2" "$work/err" && [ ! -s "$work/out" ]; then
        ok "$1: exit 2, $2"
    else
        bad "$1: exit $rc, want 2 and '$2'"
    fi
}
wind_file() { # NAME [wind] BODY (printf format, no heading unless NOHEAD)
    sed "s/^height_above_ground = 1500 ft/height_above_ground = 1500 ft\nheading = 45 deg/" "$t10" >"$work/$1.ini"
    printf "\n[wind]\n$2" >>"$work/$1.ini"
}
cp "$t10" "$work/nohead.ini"; printf '\n[wind]\nspeed = 5 kt\nfrom = 10 deg\n' >>"$work/nohead.ini"
refuse nohead "nohead.ini:11: [conditions] missing 'heading'"
wind_file nofrom 'speed = 5 kt\n'
refuse nofrom "[wind] missing 'from'"
wind_file from400 'speed = 5 kt\nfrom = 400 deg\n'
refuse from400 "[wind] 'from': '400 deg': expected a direction from 0 deg to 360 deg"
wind_file fromempty 'altitudes = 0 ft, 30000 ft\nspeeds = 5 kt, 6 kt\nfrom = 10 deg,\n'
refuse fromempty "[wind] 'from': an empty item"
wind_file onelayer 'altitudes = 5000 ft\nspeeds = 20 kt\nfrom = 270 deg\n'
refuse onelayer "[wind] 'altitudes': layers need two altitudes or more"
wind_file twofrom 'speed = 5 kt\nfrom = 10 deg, 20 deg\n'
refuse twofrom "[wind] 'from': a constant wind has one direction, not 2"
wind_file longfrom "speed = 5 kt\nfrom = 270.$(printf '%075d' 0) deg\n"
expect 0 check "$work/longfrom.ini" && ok "a long direction is read whole" || bad "long from"
wind_file count 'altitudes = 0 ft, 30000 ft\nspeeds = 5 kt, 6 kt\nfrom = 10 deg\n'
refuse count "[wind]: 2 altitudes, 2 speeds and 1 directions"
wind_file both 'speed = 5 kt\nspeeds = 5 kt\nfrom = 10 deg\n'
refuse both "[wind]: a constant wind is speed and from"
wind_file low 'altitudes = 0 ft, 10000 ft\nspeeds = 5 kt, 6 kt\nfrom = 10 deg, 20 deg\n'
refuse low "[wind] 'altitudes': the winds cover 0 m (0 ft) to 3048 m (10000 ft)"
wind_file order 'altitudes = 30000 ft, 0 ft\nspeeds = 5 kt, 6 kt\nfrom = 10 deg, 20 deg\n'
refuse order "[wind] 'altitudes': '30000 ft, 0 ft': the altitudes must increase strictly (altitude 2,"
wind_file unknown 'speed = 5 kt\nfrom = 10 deg\ndirection = 10 deg\n'
refuse unknown "[wind] unknown key 'direction'"
wind_file negative 'speed = -5 kt\nfrom = 10 deg\n'
refuse negative "[wind] 'speed'"
wind_file heading400 'speed = 5 kt\nfrom = 10 deg\n'
sed -i 's/^heading = 45 deg/heading = 400 deg/' "$work/heading400.ini"
refuse heading400 "[conditions] 'heading': '400 deg': expected 0 deg to 360 deg"
cp "$root/conf/examples/standard-sounding.csv" "$work/"
wind_file profboth 'profile = standard-sounding.csv\nspeed = 5 kt\n'
refuse profboth "[wind] 'speed': a profile file"
# a sounding: beside the system file, and refused when it does not cover the drops
printf 'altitude (m),pressure (hPa),temperature (K),wind_speed (kt),wind_direction (deg)\n0,1013,288,5,10\n1000,900,281,6,20\n' >"$work/low.csv"
sed 's/^height_above_ground = 1500 ft/height_above_ground = 1500 ft\nheading = 45 deg/' "$t10" >"$work/sound-low.ini"
printf '\n[atmosphere]\nsounding = low.csv\n' >>"$work/sound-low.ini"
refuse sound-low "[atmosphere] 'sounding': $work/low.csv:3: its temperature and pressure cover 0 m (0 ft) to 1000 m (3281 ft)"
sed 's/sounding = low.csv/sounding = missing.csv/' "$work/sound-low.ini" >"$work/sound-missing.ini"
refuse sound-missing "[atmosphere] 'sounding': $work/missing.csv: cannot open"
printf 'altitude (m),pressure (hPa),temperature (K)\n0,1013,288\n9000,300,230\n8000,350,235\n' >"$work/bad.csv"
sed 's/sounding = low.csv/sounding = bad.csv/' "$work/sound-low.ini" >"$work/sound-bad.ini"
refuse sound-bad "bad.csv:4: altitude 8000 m after 9000 m (line 3)"
sed 's/sounding = low.csv/sounding = standard-sounding.csv\ntemperature_offset = 5 K/' "$work/sound-low.ini" >"$work/sound-offset.ini"
refuse sound-offset "[atmosphere] 'sounding': give it or temperature_offset"
sed 's/sounding = low.csv/sounding = standard-sounding.csv/' "$work/sound-low.ini" >"$work/sound-ok.ini"
# a dispersion of the temperature offset would change nothing with a sounding: refused
cp "$work/sound-ok.ini" "$work/sound-disp.ini"
printf '\n[dispersion]\natmosphere.temperature_offset = normal(0 K, 5 K)\n' >>"$work/sound-disp.ini"
refuse sound-disp "[atmosphere] 'sounding': give it or [dispersion] atmosphere.temperature_offset (line"
# a key given by --set is named by it, not by a line
expect 2 check "$work/sound-ok.ini" --set 'atmosphere.temperature_offset=10 K' &&
    has err "give it or temperature_offset (--set 'atmosphere.temperature_offset=10 K')" &&
    ok "--set's key named by its option in the message" || bad "--set named"
expect 0 check "$work/sound-ok.ini" && ok "a sounding beside the system file, by its name" || bad "sounding beside"
# a case beyond the sounding (--altitudes): that case fails with why, exit 1
expect 1 run "$work/sound-ok.ini" --altitudes '6500 ft, 45000 ft' --format csv &&
    has err "its temperature and pressure cover" && [ "$(col "$work/out" f_o_lbf 2)" != "" ] &&
    [ "$(col "$work/out" f_o_lbf 8)" = "" ] &&
    ok "--altitudes beyond the sounding: that case fails (exit 1), the others computed" ||
    bad "a case beyond the sounding"
# the day's air is not varied or dispersed
expect 2 sweep "$work/west.ini" --vary 'wind.speed=1 kt:3 kt:1 kt' &&
    has err "\[wind\] 'speed' cannot be varied" && ok "--vary wind.speed refused" ||
    bad "--vary wind.speed"
echo "wind: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
