#!/bin/sh
# Data never executes: system names (and chart file names) holding backquotes,
# quotes, backslashes, $(...), semicolons, gnuplot macros and commands are
# plotted; nothing runs, nothing but the chart is written, and the chart's
# title shows the name literally.  (A name with a line break cannot come from
# an INI file; test_plot checks that through the script writer itself.)
#
# usage: plot_hostile_names.sh CHUTEPERF REPO_ROOT
set -u
exe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"
if ! command -v gnuplot >/dev/null 2>&1; then
    echo "FAIL gnuplot is not installed: the chart tests cannot run"
    exit 1
fi
cd "$work" || exit 1
base=$root/tests/conf/base.ini

# The title as the SVG shows it, entities decoded.
svg_title() {
    grep -o "<text>[^<]*: opening and snatch forces</text>" "$1" | sed 's/^<text>//; s/<\/text>$//' |
        sed 's/&lt;/</g; s/&gt;/>/g; s/&quot;/"/g; s/&apos;/'"'"'/g; s/&amp;/\&/g'
}

n=0
while IFS= read -r name; do
    n=$((n + 1))
    mkdir "case$n"
    # The name goes into the file as it is (through the environment: awk's
    # -v would read its backslashes).
    NAME=$name awk '/^name = / { print "name = " ENVIRON["NAME"]; next } { print }' "$base" >"case$n/system.ini"
    (cd "case$n" && "$exe" plot system.ini -o chart.svg >out 2>err)
    rc=$?
    title=$(svg_title "case$n/chart.svg")
    files=$(cd "case$n" && ls | tr '\n' ' ')
    if [ $rc -eq 0 ] && [ "$title" = "$name: opening and snatch forces" ] &&
        [ "$files" = "chart.svg err out system.ini " ] && [ ! -e "$work/pwned" ] && [ ! -e /tmp/chuteperf-pwned ]; then
        ok "plot shows the name literally and runs nothing: $name"
    else
        bad "plot of '$name': exit $rc, title '$title', files '$files' $(cat "case$n/err")"
    fi
done <<'EOF'
x `touch pwned` `touch /tmp/chuteperf-pwned` y
$(touch pwned) and ${HOME} and $((1+1))
it's a 'quoted' "name" with '' and ""
back\slash \n \" \\ \' \`touch pwned\`
semi;colon;system("touch pwned");!touch pwned
@GPVAL_TERM @ARG0 and macros @x
set output 'evil.svg';plot 1;unset output;print "x"
load 'evil.gp';call 'x';shell;exit gnuplot
& <b>bold</b> {braces} ^sup _sub ~tilde %s %n
<script>x</script> ]]> <![CDATA[ ]]> "q" &amp;
EOF
# (svg_title decodes &gt;; a raw "]]>" would make the SVG ill-formed XML.)
for d in case*; do
    if grep -q ']]>' "$d/chart.svg" 2>/dev/null; then
        bad "$d/chart.svg holds ']]>' outside CDATA: not well-formed XML"
    fi
done

# A name as long as a line may be, in multi-byte UTF-8: the title whole.
long=$(awk 'BEGIN { s = "a"; for (i = 0; i < 400; i++) s = s "\344\270\255"; print s }')
NAME=$long awk '/^name = / { print "name = " ENVIRON["NAME"]; next } { print }' "$base" >long.ini
"$exe" plot long.ini -o long.svg >out 2>err
[ $? -eq 0 ] && [ "$(svg_title long.svg)" = "$long: opening and snatch forces" ] &&
    ok "a 1,201-byte UTF-8 name: the title whole" || bad "long UTF-8 name: $(cat err)"

# The chart's own file name is never given to gnuplot: any name works.
mkdir names
for chart in "q'uote.svg" "back\`touch pwned\`tick.svg" 'dollar$(touch pwned).svg' 'semi;colon.png'; do
    (cd names && "$exe" plot "$base" -o "$chart" >out 2>err)
    [ $? -eq 0 ] && [ -s "names/$chart" ] && [ ! -e names/pwned ] && [ ! -e pwned ] &&
        ok "chart file name '$chart'" || bad "chart file name '$chart': $(cat names/err)"
done
[ -z "$(find "$work" -name '.chuteperf-*')" ] && ok "no temporary file left" || bad "temporary files left"

# Timeline charts carry the name too.
awk '/^name = / { print "name = t `touch pwned` $(touch pwned) '"'"'q'"'"'"; next } { print }' "$base" >tl.ini
"$exe" plot tl.ini --timeline -o tl.svg >out 2>err
[ $? -eq 0 ] && grep -q "t \`touch pwned\` \$(touch pwned) 'q': speeds of load and canopy" tl.svg && [ ! -e pwned ] &&
    ok "timeline chart: the name literally" || bad "timeline chart: $(cat err)"

# The chart's data are the run's numbers in the output's units: a gnuplot
# that records its script (first on PATH) against the CSV of the same cases.
mkdir -p "$work/fakebin"
printf '#!/bin/sh\ncat >"%s/script.gp"\nprintf "<svg/>\\n"\n' "$work" >"$work/fakebin/gnuplot"
chmod +x "$work/fakebin/gnuplot"
for units in imperial si; do
    PATH="$work/fakebin:$PATH" "$exe" plot "$root/conf/systems/t10.ini" --units "$units" -o "$work/data.svg" 2>/dev/null &&
        "$exe" run "$root/conf/systems/t10.ini" --units "$units" --format csv >"$work/data.csv"
    # CSV: v0 (column 4) and F_o (12) of the first altitude's cases; the
    # chart's V_o is in kt (imperial) or m/s, its F_o in lbf or N.
    awk -F, -v u="$units" 'NR > 1 && $2 == 6500 || (u == "si" && NR > 1 && $2 == 1981.2) {
            v = u == "si" ? $4 : $4 * 0.3048 * 3600 / 1852; printf "%.6g %.6g\n", v, $12 }' "$work/data.csv" >"$work/want"
    sed -n '/^\$s0a0 << EOD$/,/^EOD$/p' "$work/script.gp" | sed '1d;$d' |
        awk '{ printf "%.6g %.6g\n", $1, $2 }' >"$work/got"
    # The chart sweeps finer than the file's speeds: each case of the CSV
    # is one of its points.
    if [ -s "$work/want" ] && [ "$(grep -cFxf "$work/got" "$work/want")" -eq "$(wc -l <"$work/want")" ]; then
        ok "chart data in $units units: the CSV's V_o and F_o among its points"
    else
        bad "chart data in $units: want $(tr '\n' ';' <"$work/want") got $(tr '\n' ';' <"$work/got")"
    fi
done

# "]]>" outside a CDATA section, even as the SVG's last bytes, is escaped
# (a gnuplot whose SVG ends so).
mkdir -p "$work/fakebin2"
printf '#!/bin/sh\ncat >/dev/null\nprintf "<svg><text>a]]>b</text></svg>]]>"\n' >"$work/fakebin2/gnuplot"
chmod +x "$work/fakebin2/gnuplot"
PATH="$work/fakebin2:$PATH" "$exe" plot "$root/conf/systems/t10.ini" -o "$work/cdata.svg" 2>/dev/null &&
    [ "$(cat "$work/cdata.svg")" = "<svg><text>a]]&gt;b</text></svg>]]&gt;" ] &&
    ok "']]>' escaped in the SVG, at its end too" || bad "']]>' in the SVG: $(cat "$work/cdata.svg")"

# F_s curves only where the chain computes F_s: none for the T-10 (the
# snatch force neglected), one per altitude for the T-10 reserve.
PATH="$work/fakebin:$PATH" "$exe" plot "$root/conf/systems/t10.ini" -o "$work/fs.svg" 2>/dev/null &&
    ! grep -q "F_s, release at" "$work/script.gp" &&
    PATH="$work/fakebin:$PATH" "$exe" plot "$root/conf/systems/t10-reserve.ini" -o "$work/fs.svg" 2>/dev/null &&
    [ "$(grep -o "F_s, release at" "$work/script.gp" | wc -l)" -eq "$(grep -o "F_o, release at" "$work/script.gp" | wc -l)" ] &&
    grep -q "F_s, release at" "$work/script.gp" &&
    ok "F_s curves where the chain computes F_s, and only there" || bad "F_s curves"

# The timeline chart's points are the timeline's events, every one and no more.
for units in imperial si; do
    PATH="$work/fakebin:$PATH" "$exe" plot "$root/conf/systems/t10.ini" --timeline --units "$units" -o "$work/tl.svg" 2>/dev/null &&
        "$exe" timeline "$root/conf/systems/t10.ini" --units "$units" --format csv >"$work/tl.csv"
    awk -F, 'NR > 1 { v = $4 == "" ? "NaN" : sprintf("%.6g", $4); w = $5 == "" ? "NaN" : sprintf("%.6g", $5)
        printf "%.6g %s %s\n", $3, v, w }' "$work/tl.csv" >"$work/want"
    sed -n '/^\$events << EOD$/,/^EOD$/p' "$work/script.gp" | sed '1d;$d' |
        awk '{ v = $2 == "nan" || $2 == "NaN" ? "NaN" : sprintf("%.6g", $2)
               w = $3 == "nan" || $3 == "NaN" ? "NaN" : sprintf("%.6g", $3); printf "%.6g %s %s\n", $1, v, w }' >"$work/got"
    if [ -s "$work/want" ] && cmp -s "$work/want" "$work/got"; then
        ok "timeline chart in $units units: the timeline's $(wc -l <"$work/want") events, no more"
    else
        bad "timeline chart in $units: want $(tr '\n' ';' <"$work/want") got $(tr '\n' ';' <"$work/got")"
    fi
done

# plot --opening: each case's A and C_k by method are the run's (its
# declared results), over 201 points of the closed forms' curves; a file
# that computes only haak is refused.
awk '{ print } /^\[inflation\]/ { print "opening_force = all" }' "$root/conf/systems/t10.ini" >"$work/t10m.ini"
PATH="$work/fakebin:$PATH" "$exe" plot "$work/t10m.ini" --opening -o "$work/ck.svg" 2>"$work/err" &&
    "$exe" run "$work/t10m.ini" --format csv >"$work/ck.csv" 2>>"$work/err"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
    { printf "%.6g %.6g %.6g %.6g %.6g %.6g\n", $h["mass_ratio_a"], $h["ck_haak"], $h["ck_infinite_mass"],
             $h["ck_pflanz"], $h["ck_ludtke"], $h["ck_momentum_impulse"] }' "$work/ck.csv" >"$work/want"
sed -n '/^\$cases << EOD$/,/^EOD$/p' "$work/script.gp" | sed '1d;$d' |
    awk '{ printf "%.6g %.6g %.6g %.6g %.6g %.6g\n", $1, $2, $3, $4, $5, $6 }' >"$work/got"
curve=$(sed -n '/^\$curves << EOD$/,/^EOD$/p' "$work/script.gp" | sed '1d;$d' | wc -l)
if [ "$(wc -l <"$work/want")" -eq 12 ] && cmp -s "$work/want" "$work/got" && [ "$curve" -eq 201 ] &&
    grep -q "^set logscale x" "$work/script.gp"; then
    ok "plot --opening: the 12 cases' A and C_k by method, over 201 points of the curves"
else
    bad "plot --opening: want $(head -2 "$work/want" | tr '\n' ';') got $(head -2 "$work/got" | tr '\n' ';'), $curve curve points"
fi
PATH="$work/fakebin:$PATH" "$exe" plot "$root/conf/systems/t10.ini" --opening -o "$work/ck2.svg" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && [ ! -e "$work/ck2.svg" ] && grep -q "computes no method beside haak under finite mass: give \[inflation\] (or \[reefed\]) opening_force = all" "$work/err" &&
    ok "plot --opening of a file computing haak alone: exit 2, nothing written" || bad "plot --opening haak only"

# ---- Charts a reader can read (read from --script, the real gnuplot) ----
t10=$root/conf/systems/t10.ini
# blocks NAME: the rows of the data block $NAME of script.gp
block() { sed -n "/^\\\$$1 << EOD\$/,/^EOD\$/p" "$2" | sed '1d;$d'; }
"$exe" plot "$t10" -o "$work/r.svg" --script "$work/r.gp" >"$work/out" 2>"$work/err"
top=$(sed -n 's/^set yrange \[0:\(.*\)\]$/\1/p' "$work/r.gp")
fmax=$(cat "$work/r.gp" | awk '/^\$s0[ac][0-9]* << EOD$/ { on = 1; next } /^EOD$/ { on = 0 } on && $2 + 0 > m { m = $2 + 0 } END { print m }')
if [ -s "$work/r.svg" ] && awk -v t="$top" -v m="$fmax" 'BEGIN { exit !(t >= m && t <= 1.2 * m && t < 11250) }' &&
    grep -q "Z P'.\"'\".' = 11250 lbf (above the chart)" "$work/r.gp" &&
    grep -q "design factor 1.5 = 7500 lbf (above the chart)" "$work/r.gp"; then
    ok "the y range follows the data (0 to $top lbf, the largest $fmax), the strengths said above it"
else
    bad "y range: top '$top', largest '$fmax'"
fi
grep -q '^set key at screen 0.5, screen [0-9.]* center bottom horizontal' "$work/r.gp" && ok "the legend sits below the chart" || bad "legend placement"

# Every chart kind, PNG and SVG: the legend below the chart (at the
# canvas's foot, the bottom margin deep enough for its rows) and set once
# (never over the title or the data); the font's size from the canvas's
# width (PNG points 4/3 px; 12 pt on 1000 px); each line of the title no
# wider than the canvas (0.55 em a character, DejaVu Sans' mean); two
# lines of title, where the opening chart's does not fit on one.
# layout F.gp: "" when the script lays the chart out so, else what is wrong
layout() {
    awk '
    /^set terminal / { w = $5; sub(/,.*/, "", w); w += 0; n = split($0, f, "DejaVu Sans,"); fs = f[2] + 0
        png = $3 == "pngcairo"; em = png ? fs * 4 / 3 : fs; term++ }
    /^set key / { keys++; key = $0 }
    /^set bmargin / { bm = $3 + 0 }
    /^set title '"'"'/ { t = substr($0, 11); gsub(/'"'"'\."\\n"\.'"'"'/, "\n", t); gsub(/'"'"'\.'"'"'/, "", t)
        gsub(/^'"'"'|'"'"'$/, "", t); titles = t }
    END {
        if (term != 1) { print "terminal set " term " times"; exit }
        if (keys != 1) { print "the key set " keys " times"; exit }
        if (key !~ /^set key at screen 0\.5, screen [0-9.]* center bottom horizontal box/) { print "key not below: " key; exit }
        if (!(bm >= 5)) { print "bottom margin " bm; exit }
        lo = png ? 0.75 * 16 : 16
        if (fs < lo - 0.5 || em < w / 62 - 1) { print "font " fs " on a canvas " w " wide"; exit }
        m = split(titles, tl, "\n")
        for (i = 1; i <= m; i++) if (length(tl[i]) * 0.55 * em > w) { print "title line " i " of " length(tl[i]) " chars over " w " px: " tl[i]; exit }
    }' "$1"
}
cargo28=$root/conf/examples/cargo-28ft-methods.ini
for ext in png svg; do
    for kind in one several timeline opening opening28 sweep; do
        case $kind in
        one) set -- "$t10" ;;
        several) set -- "$t10" "$root/conf/systems/g13.ini" "$root/conf/systems/g11a.ini" ;;
        timeline) set -- "$t10" --timeline ;;
        opening) set -- "$work/t10m.ini" --opening ;;
        opening28) set -- "$cargo28" --opening ;;
        sweep) set -- "$t10" --x canopy.nominal_diameter --vary 'canopy.nominal_diameter=30 ft:40 ft:5 ft' ;;
        esac
        rm -f "$work/k.gp" "$work/k.$ext"
        "$exe" plot "$@" -o "$work/k.$ext" --script "$work/k.gp" >/dev/null 2>"$work/err"
        why=$(layout "$work/k.gp" 2>&1)
        if [ -s "$work/k.$ext" ] && [ -z "$why" ]; then
            ok "$kind chart ($ext): legend below, font from the canvas, title within it"
        else
            bad "$kind chart ($ext): $why $(head -c 300 "$work/err")"
        fi
    done
done
# the long opening title: two lines, the canopy's constants on the second
"$exe" plot "$cargo28" --opening -o "$work/k.png" --script "$work/k.gp" >/dev/null 2>&1
grep -qF "'.\"\\n\".'(canopy type flat_circular, j = 2, C_x = 1.7)'" "$work/k.gp" &&
    ok "a long opening title: the canopy's constants on a second line" || bad "long opening title: $(grep '^set title' "$work/k.gp")"
# every curve its own colour and dash; its points the file's cases
styles=$(grep '^plot ' "$work/r.gp" | grep -o "with lines lw [0-9.]* lc rgb '[^']*' dt [^ ]*" | sed 's/.*lc rgb //')
if [ "$(echo "$styles" | wc -l)" -eq 3 ] && [ "$(echo "$styles" | sort -u | wc -l)" -eq 3 ] &&
    [ "$(echo "$styles" | sed 's/.* dt //' | sort -u | wc -l)" -eq 3 ]; then
    ok "three curves, each with its own colour and its own dash pattern"
else
    bad "curve styles: $styles"
fi
"$exe" run "$t10" --format csv | awk -F, 'NR > 1 && $2 == 6500 { printf "%.6g %.6g\n", $4 * 0.3048 * 3600 / 1852, $12 }' >"$work/cases"
block s0c0 "$work/r.gp" | awk '{ printf "%.6g %.6g\n", $1, $2 }' >"$work/pts"
cmp -s "$work/cases" "$work/pts" && ok "the points are the file's cases (6500 ft: $(wc -l <"$work/pts"))" ||
    bad "case points: want $(tr '\n' ';' <"$work/cases") got $(tr '\n' ';' <"$work/pts")"
# the strength inside the range: a labelled line across the chart
"$exe" plot "$t10" --set 'lines.strength=60 lbf' -o "$work/w.svg" --script "$work/w.gp" 2>/dev/null
if grep -q "^set arrow from graph 0, first 1800 to graph 1, first 1800 nohead" "$work/w.gp" &&
    grep -q "^set label 'line strength Z P'.\"'\".' = 1800 lbf' at graph 0.01, first 1800" "$work/w.gp"; then
    ok "a strength inside the range: a line across the chart, labelled"
else
    bad "strength inside the range"
fi
# several files on one chart: a curve per system and altitude
g13=$root/conf/systems/g13.ini
if "$exe" plot "$t10" "$g13" -o "$work/two.svg" --script "$work/two.gp" 2>"$work/err" &&
    [ "$(grep -c '^\$s0a[0-9] << EOD$' "$work/two.gp")" -eq 3 ] && [ "$(grep -c '^\$s1a[0-9] << EOD$' "$work/two.gp")" -eq 3 ] &&
    grep -q "F_o, T-10 personnel parachute, 6500 ft" "$work/two.gp" && grep -q "F_o, G-13 cargo parachute, 20000 ft" "$work/two.gp" &&
    grep -q "G-13 cargo parachute: Z P'.\"'\".' / design factor 1.5 = 5333 lbf" "$work/two.gp" &&
    [ "$(grep '^plot ' "$work/two.gp" | grep -o 'with lines ' | wc -l)" -eq 6 ]; then
    ok "two files on one chart: six curves, each system's strengths"
else
    bad "two files on one chart: $(head -2 "$work/err")"
fi
# a paired file: its pairs only
halo=$root/conf/systems/halo.ini
if "$exe" plot "$halo" -o "$work/halo.svg" --script "$work/halo.gp" 2>/dev/null &&
    ! grep -q '^\$s0a' "$work/halo.gp" && ! grep '^plot ' "$work/halo.gp" | grep -q 'with lines' &&
    [ "$(block s0c0 "$work/halo.gp" | wc -l)" -eq 3 ] &&
    [ "$(block s0c0 "$work/halo.gp" | awk '{ print $4 }' | tr '\n' ' ')" = "9000 14000 19000 " ]; then
    ok "a paired file: its three pairs as points, no curve"
else
    bad "paired chart"
fi
# the slips: a chart's name where a system file goes; several files with
# --timeline; --script the chart's own name
"$exe" plot "$t10" t10.svg >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "'t10.svg' is the name of a chart or a script, not of a system file: give the chart with -o" "$work/err" &&
    [ ! -e t10.svg ] && ok "plot t10.ini t10.svg: exit 2, the -o slip named" || bad "plot t10.svg slip: $(cat "$work/err")"
"$exe" plot "$t10" "$g13" --timeline -o "$work/tl.svg" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "plot --timeline takes one system file" "$work/err" && ok "plot --timeline of two files: exit 2" || bad "timeline two files"
"$exe" plot "$t10" -o "$work/same.svg" --script "$work/same.svg" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && [ ! -e "$work/same.svg" ] && ok "--script the chart's own name: exit 2" || bad "--script = -o"
"$exe" plot "$t10" "$t10" -o "$work/dup.svg" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "is given twice" "$work/err" && ok "plot of a file given twice: exit 2" || bad "plot twice"

echo "plot: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
