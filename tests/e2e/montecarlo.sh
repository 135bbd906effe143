#!/bin/sh
# montecarlo and merge: zero spread is run, percentiles against the exact
# order statistics of --raw, statistical bounds of the draws, the same bytes
# for 1, 2 and 3 threads and for 4 merged shards, merge's refusals, the
# progress bar only on a terminal, and malformed [dispersion] entries.
#
# usage: montecarlo.sh CHUTEPERF REPO_ROOT RESTATE
set -u
exe=$1
root=$2
restate=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$root/tests/e2e/lib.sh"

# run WANT_STATUS ARGS...: lib.sh's expect
run() { expect "$@"; }
mc=$root/conf/examples/t10-montecarlo.ini
t10=$root/conf/systems/t10.ini
# the nominal T-10 without its dispersion section
nominal() { sed '/^\[dispersion\]/,$d' "$mc"; }

# ---- zero spread reproduces run exactly ----
{ nominal; printf '[dispersion]\nload.weight = normal(250 lb, 0 lb)\ncanopy.drag_coefficient = uniform(0.70, 0.70)\n'
  printf 'canopy.k_factor = lognormal(1.3, 0)\nlines.strength = triangular(375 lbf, 375 lbf, 375 lbf)\n'
  printf 'inflation.pflanz_n = truncnormal(2, 0, 1, 3)\natmosphere.temperature_offset = normal(0 K, 0 K)\n'; } >"$work/zero.ini"
run 0 run "$work/zero.ini" --format csv && cp "$work/out" "$work/run.csv" &&
    run 0 montecarlo "$work/zero.ini" --samples 300 --seed 5 --format csv && cp "$work/out" "$work/zero.csv" || bad "zero spread: ran"
same=1
for q in v_s:v_s_fts t_f:t_f_s f_o:f_o_lbf t_o:t_o_s v_e:v_e_fts t_t:t_t_s x:x t_dt:t_dt_s; do
    name=${q%%:*} column=${q#*:}
    want=$(col "$work/run.csv" "$column")
    line=$(awk -F, -v q="$name" '$6 == q && $23 == ""' "$work/zero.csv")
    # mean, min, p50 and max (fields 10, 12, 16, 20) are the run's value; sd is 0
    for f in 12 14 18 22; do [ "$(echo "$line" | cut -d, -f$f)" = "$want" ] || same=0; done
    [ "$(echo "$line" | cut -d, -f13)" = 0 ] || same=0
done
[ $same -eq 1 ] && ok "a dispersion with zero spread reproduces run exactly" || bad "zero spread"

# ---- percentiles against the exact order statistics of --raw (N = 1000) ----
run 0 montecarlo "$mc" --samples 1000 --seed 11 --raw "$work/raw.csv" --format csv &&
    cp "$work/out" "$work/mc.csv" || bad "raw: ran"
[ "$(wc -l <"$work/raw.csv")" -eq 1001 ] && head -n 1 "$work/raw.csv" | grep -q '^sample,case,load.weight_lb,conditions.speed_fts,' &&
    ok "--raw: a header and one row per sample" || bad "--raw rows"
fine=1
for q in v_s:v_s_fts t_f:t_f_s f_o:f_o_lbf v_e:v_e_fts t_t:t_t_s; do
    name=${q%%:*} column=${q#*:}
    c=$(head -n 1 "$work/raw.csv" | tr ',' '\n' | grep -nx "$column" | cut -d: -f1)
    tail -n +2 "$work/raw.csv" | cut -d, -f"$c" | sort -g >"$work/sorted"
    line=$(awk -F, -v q="$name" '$6 == q && $23 == ""' "$work/mc.csv")
    i=15
    for p in 0.001 0.01 0.05 0.5 0.95 0.99 0.999; do
        r=$(awk -v p=$p 'BEGIN { r = p * 1000; if (r > int(r)) r = int(r) + 1; print (r < 1 ? 1 : r) }')
        exact=$(sed -n "${r}p" "$work/sorted")
        got=$(echo "$line" | cut -d, -f$i)
        awk -v a="$got" -v b="$exact" 'BEGIN { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; exit !(d <= m * (2 ^ -11) + m * 2e-10) }' ||
            { echo "     $name p$p: $got, exact x_($r) = $exact"; fine=0; }
        i=$((i + 1))
    done
    # the mean of the raw rows is the report's (to the CSV's 10 digits)
    mean=$(awk '{ s += $1 } END { printf "%.12g", s / NR }' "$work/sorted")
    awk -v a="$(echo "$line" | cut -d, -f12)" -v b="$mean" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-8 * (b < 0 ? -b : b)) }' || fine=0
done
[ $fine -eq 1 ] && ok "percentiles within 2^-11 of the exact order statistics of --raw; the mean is --raw's" || bad "percentiles"

# ---- over several blocks (10,000 samples: 3 blocks of 4096): each
# quantity's mean, sd, min and max are --raw's, computed here independently
# (two-pass, in long double where awk has it); and the first failure of a
# case is --raw's first failing sample, whichever block it lies in ----
run 0 montecarlo "$mc" --samples 10000 --seed 13 --raw "$work/raw3.csv" --format csv &&
    cp "$work/out" "$work/mc3.csv" || bad "3 blocks: ran"
fine=1
for q in v_s:v_s_fts t_f:t_f_s f_o:f_o_lbf t_o:t_o_s v_e:v_e_fts t_t:t_t_s x:x t_dt:t_dt_s; do
    name=${q%%:*} column=${q#*:}
    c=$(head -n 1 "$work/raw3.csv" | tr ',' '\n' | grep -nx "$column" | cut -d: -f1)
    [ -n "$c" ] || { echo "     no raw column $column"; fine=0; continue; }
    set -- $(tail -n +2 "$work/raw3.csv" | cut -d, -f"$c" | awk '{ v[NR] = $1; s += $1 }
        END { m = s / NR; for (i = 1; i <= NR; i++) { d = v[i] - m; q += d * d; if (i == 1 || v[i] < lo) lo = v[i]; if (i == 1 || v[i] > hi) hi = v[i] }
              printf "%.12g %.12g %.12g %.12g\n", m, sqrt(q / (NR - 1)), lo, hi }')
    line=$(awk -F, -v q="$name" '$6 == q && $23 == ""' "$work/mc3.csv")
    for k in 1 2 3 4; do
        col=$((11 + k)); [ $k -eq 4 ] && col=22 # mean sd min ... max
        want=$(eval echo "\${$k}")
        got=$(echo "$line" | cut -d, -f$col)
        awk -v a="$got" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; exit !(d <= 2e-9 * m + 1e-12) }' ||
            { echo "     $name field $k: report $got, --raw $want"; fine=0; }
    done
done
[ $fine -eq 1 ] && ok "3 blocks: every quantity's mean, sd, min and max are --raw's (2e-9)" || bad "3 blocks: statistics against --raw"
sed 's/^atmosphere.temperature_offset.*/conditions.height_above_ground = uniform(1 ft, 300 ft)/' "$mc" >"$work/hag3.ini"
run 0 montecarlo "$work/hag3.ini" --samples 10000 --seed 5 --raw "$work/rawf.csv" --format csv && cp "$work/out" "$work/mcf.csv"
first=$(awk -F, 'NR > 1 && $NF != "" { print $1; exit }' "$work/rawf.csv")
n_failed=$(awk -F, 'NR > 1 && $NF != ""' "$work/rawf.csv" | wc -l)
blocks=$(awk -F, 'NR > 1 && $NF != "" { b[int($1 / 4096)] = 1 } END { n = 0; for (k in b) n++; print n }' "$work/rawf.csv")
"$exe" montecarlo "$work/hag3.ini" --samples 10000 --seed 5 >"$work/mcf.txt" 2>/dev/null
grep -q "^  first failure, sample $first: " "$work/mcf.txt" && grep -q "($n_failed of 10000 samples failed, " "$work/mcf.txt" && [ "$blocks" -eq 3 ] &&
    ok "failures in all 3 blocks: the report's first is --raw's first ($first), its count --raw's ($n_failed)" ||
    bad "first failure across blocks: raw first $first ($n_failed in $blocks blocks): $(grep 'first failure\|failed)' "$work/mcf.txt")"
for k in 1 2 3; do
    run 0 montecarlo "$mc" --samples 10000 --seed 13 --shard $k/3 -o "$work/b$k.state" || bad "shard $k of 3"
done
run 0 merge "$work/b3.state" "$work/b1.state" "$work/b2.state" --format csv && cmp -s "$work/out" "$work/mc3.csv" &&
    ok "3 shards of 3 blocks merged: the run's bytes (means merged across shards as across blocks)" || bad "merge of 3 blocks"

# ---- the draws' statistical bounds, at a fixed seed ----
n=20000
{ nominal; printf '[dispersion]\nload.weight = normal(250 lb, 15 lb)\nconditions.speed = uniform(110 kt, 130 kt)\n'
  printf 'canopy.k_factor = lognormal(1.3, 0.05)\ncanopy.drag_coefficient = triangular(0.6, 0.7, 0.9)\n'
  printf 'inflation.pflanz_n = truncnormal(2, 0.5, 1.5, 2.2)\n'; } >"$work/draws.ini"
run 0 montecarlo "$work/draws.ini" --samples $n --seed 99 --raw "$work/draws.csv" --format csv || bad "draws: ran"
# mean and sd of column C, with its min and max
stat() { tail -n +2 "$work/draws.csv" | cut -d, -f"$1" | awk '{ s += $1; q += $1 * $1; if (NR == 1 || $1 < lo) lo = $1; if (NR == 1 || $1 > hi) hi = $1 }
    END { m = s / NR; printf "%.10g %.10g %.10g %.10g\n", m, sqrt((q - NR * m * m) / (NR - 1)), lo, hi }'; }
within() { awk -v x="$1" -v c="$2" -v t="$3" 'BEGIN { d = x - c; if (d < 0) d = -d; exit !(d <= t) }'; }
set -- $(stat 3)
within "$1" 250 "$(awk -v n=$n 'BEGIN { print 4 * 15 / sqrt(n) }')" && within "$2" 15 "$(awk -v n=$n 'BEGIN { print 4 * 15 / sqrt(2 * n) }')" &&
    ok "normal(250 lb, 15 lb): sample mean and sd within 4 standard errors" || bad "normal draws: $*"
set -- $(stat 4)
kt=1.6878098571 # ft/s in a knot
within "$1" "$(awk -v k=$kt 'BEGIN { print 120 * k }')" "$(awk -v k=$kt -v n=$n 'BEGIN { print 4 * 20 * k / sqrt(12 * n) }')" &&
    awk -v lo="$3" -v hi="$4" -v k=$kt 'BEGIN { exit !(lo >= 110 * k - 1e-6 && hi <= 130 * k + 1e-6) }' &&
    ok "uniform(110 kt, 130 kt): mean within 4 standard errors, every draw inside" || bad "uniform draws: $*"
set -- $(tail -n +2 "$work/draws.csv" | cut -d, -f5 | awk '{ l = log($1 / 1.3); s += l; q += l * l } END { m = s / NR; print m, sqrt((q - NR * m * m) / (NR - 1)) }')
within "$1" 0 "$(awk -v n=$n 'BEGIN { print 4 * 0.05 / sqrt(n) }')" && within "$2" 0.05 "$(awk -v n=$n 'BEGIN { print 4 * 0.05 / sqrt(2 * n) }')" &&
    ok "lognormal(1.3, 0.05): ln(x / median) has mean 0 and sd 0.05 within 4 standard errors" || bad "lognormal draws: $*"
set -- $(stat 6)
within "$1" "$(awk 'BEGIN { print (0.6 + 0.7 + 0.9) / 3 }')" "$(awk -v n=$n 'BEGIN { a = 0.6; b = 0.9; c = 0.7; v = (a*a + b*b + c*c - a*b - a*c - b*c) / 18; print 4 * sqrt(v / n) }')" &&
    awk -v lo="$3" -v hi="$4" 'BEGIN { exit !(lo >= 0.6 && hi <= 0.9) }' &&
    ok "triangular(0.6, 0.7, 0.9): mean within 4 standard errors, every draw inside" || bad "triangular draws: $*"
set -- $(stat 7)
awk -v lo="$3" -v hi="$4" 'BEGIN { exit !(lo >= 1.5 && hi <= 2.2) }' &&
    ok "truncnormal(2, 0.5, 1.5, 2.2): every draw inside [1.5, 2.2]" || bad "truncnormal draws: $*"

# ---- the same bytes for 1, 2 and 3 threads, and for 4 merged shards ----
for t in 1 2 3; do
    "$exe" montecarlo "$mc" --samples 20000 --seed 3 --threads $t --format csv >"$work/t$t.csv" 2>"$work/err" || bad "threads $t: ran"
done
cmp -s "$work/t1.csv" "$work/t2.csv" && cmp -s "$work/t1.csv" "$work/t3.csv" &&
    ok "1, 2 and 3 threads: the same statistics, byte for byte" || bad "threads differ"
for k in 1 2 3 4; do
    run 0 montecarlo "$mc" --samples 20000 --seed 3 --threads $((k % 2 + 1)) --shard $k/4 -o "$work/s$k.state" || bad "shard $k"
done
head -n 1 "$work/s1.state" | grep -qx 'chuteperf-montecarlo-state 2' && ok "a shard's state is versioned" || bad "state version"
for fmt in csv table json; do
    run 0 montecarlo "$mc" --samples 20000 --seed 3 --format $fmt && cp "$work/out" "$work/one.$fmt" &&
        run 0 merge "$work/s3.state" "$work/s1.state" "$work/s4.state" "$work/s2.state" --format $fmt &&
        cmp -s "$work/out" "$work/one.$fmt" && ok "4 merged shards equal one run ($fmt)" || bad "merge $fmt"
done
run 0 montecarlo "$mc" --samples 20000 --seed 4 --shard 2/4 -o "$work/seed4.state"
run 2 merge "$work/s1.state" "$work/seed4.state" "$work/s3.state" "$work/s4.state" && has err "seed4.state is not a shard of the same run as .*s1.state: it has 'seed 4' where .*s1.state has 'seed 3'" &&
    [ ! -s "$work/out" ] && ok "merge refuses a shard of another seed" || bad "merge seed"
run 0 montecarlo "$mc" --samples 30000 --seed 3 --shard 2/4 -o "$work/n30.state"
run 2 merge "$work/s1.state" "$work/n30.state" "$work/s3.state" "$work/s4.state" && has err "it has 'samples 30000' where .* has 'samples 20000'" &&
    ok "merge refuses a shard of another sample count" || bad "merge samples"
run 0 montecarlo "$mc" --samples 20000 --seed 3 --set 'load.drag_area=7 ft^2' --shard 2/4 -o "$work/sys.state"
run 2 merge "$work/s1.state" "$work/sys.state" "$work/s3.state" "$work/s4.state" && has err "sys.state is not a shard of the same run as .*: it has 'system [0-9a-f]*' where" &&
    ok "merge refuses a shard of another system (--set)" || bad "merge system"
run 2 merge "$work/s1.state" "$work/s2.state" "$work/s2.state" "$work/s4.state" && has err "are both shard 2 of 4" &&
    ok "merge refuses a shard given twice" || bad "merge duplicate"
run 2 merge "$work/s1.state" "$work/s2.state" "$work/s4.state" && has err "shard 3 of 4 is missing" &&
    ok "merge refuses a missing shard" || bad "merge missing"
printf 'not a state\n' >"$work/junk.state"
run 2 merge "$work/junk.state" && has err "not a chuteperf Monte Carlo state file" && ok "merge refuses a file that is no state" || bad "merge junk"
run 2 montecarlo "$mc" --shard 2/4 && has err "give -o STATE" && ok "--shard needs -o" || bad "shard -o"
run 2 montecarlo "$mc" --shard 5/4 -o "$work/x" && has err "--shard K" && ok "--shard 5/4: refused" || bad "shard 5/4"

# a state whose bytes changed, or cut short, is refused (its checksum)
sed '0,/^B 0$/!{0,/^4096 /s/^4096 0x1\./4096 0x1.f/}' "$work/s1.state" >"$work/edited.state"
cmp -s "$work/edited.state" "$work/s1.state" && echo "     (the edit changed nothing)"
run 2 merge "$work/edited.state" "$work/s2.state" "$work/s3.state" "$work/s4.state" &&
    has err "edited.state: a damaged state file (its checksum does not match" && [ ! -s "$work/out" ] &&
    ok "merge refuses a state whose numbers were edited" || bad "merge edited"
head -c -40 "$work/s2.state" >"$work/cut.state"
run 2 merge "$work/s1.state" "$work/cut.state" "$work/s3.state" "$work/s4.state" &&
    has err "cut.state: a damaged state file" && ok "merge refuses a state cut short" || bad "merge cut"
# ---- behind the checksum: what a state says is checked value by value,
# and the shards of different runs are told apart by every header line ----
for opt in "--speeds=100 kt|--speeds=140 kt" "--altitudes=6500 ft|--altitudes=7000 ft"; do
    a=${opt%%|*} b=${opt#*|}
    nominal >"$work/cond.ini"
    printf '[dispersion]\nload.weight = normal(250 lb, 15 lb)\n' >>"$work/cond.ini"
    run 0 montecarlo "$work/cond.ini" --samples 9000 "$a" --shard 1/2 -o "$work/c1.state" &&
        run 0 montecarlo "$work/cond.ini" --samples 9000 "$b" --shard 2/2 -o "$work/c2.state" &&
        run 2 merge "$work/c1.state" "$work/c2.state" &&
        has err "c2.state is not a shard of the same run as .*c1.state: it has 'system" && [ ! -s "$work/out" ] &&
        ok "merge refuses shards run with $a and $b" || bad "merge $a $b"
    # the same, the hash made equal: the case lines still differ
    sed "s/^system .*/$(grep '^system ' "$work/c1.state")/" "$work/c2.state" >"$work/c2h.state" && "$restate" "$work/c2h.state"
    run 2 merge "$work/c1.state" "$work/c2h.state" && has err "it has 'case .*' where .* has 'case " &&
        ok "merge refuses them by their case lines too ($b)" || bad "merge case lines $b"
done
sed 's/^program .*/program chuteperf 0.9.0/' "$work/s2.state" >"$work/old.state" && "$restate" "$work/old.state"
run 2 merge "$work/s1.state" "$work/old.state" "$work/s3.state" "$work/s4.state" && has err "'program chuteperf 0.9.0' where" &&
    ok "merge refuses a shard of another program version" || bad "merge program version"
# an edited state (its checksum made right again) asks for no more memory
# than its size allows, and each of its values is checked
edit() { # edit NAME SED-EXPRESSION: s1.state edited into NAME.state
    sed "$2" "$work/s1.state" >"$work/$1.state" && "$restate" "$work/$1.state"
}
edit counts 's/^counts .*/counts 1000000000 900 900 5/'
# The memory bound: ulimit -v in a plain build; AddressSanitizer reserves
# terabytes of shadow address space at start, so under it the same 400 MB
# bound is its own hard_rss_limit_mb (the process dies past it).
if grep -q __asan_init "$exe" 2>/dev/null; then
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=400:allocator_may_return_null=1" \
        "$exe" merge "$work/counts.state" "$work/s2.state" "$work/s3.state" "$work/s4.state" >"$work/out" 2>"$work/err"
else
    (ulimit -v 400000; exec "$exe" merge "$work/counts.state" "$work/s2.state" "$work/s3.state" "$work/s4.state") >"$work/out" 2>"$work/err"
fi
[ $? -eq 2 ] && has err "counts.state:[0-9]*: a damaged state file (it declares 1000000000 cases, 900 quantities" &&
    ok "a state that declares more cases than its size holds: refused within 400 MB" || bad "edited counts: $(cat "$work/err")"
# a line longer than a state's 65,536 bytes (the checksum made good): refused
awk 'BEGIN { s = "x"; while (length(s) < 70000) s = s s } /^name / { print "name " s; next } { print }' \
    "$work/s1.state" >"$work/long.state" && "$restate" "$work/long.state"
run 2 merge "$work/long.state" "$work/s2.state" "$work/s3.state" "$work/s4.state" &&
    has err "long.state: a damaged state file (a line too long)" && [ ! -s "$work/out" ] &&
    ok "a state line over 65,536 bytes: refused, naming the file" || bad "long line: $(head -c 300 "$work/err")"
n=0
for e in 's/^samples 20000$/samples 0/' 's/^samples 20000$/samples /' 's/^samples 20000$/samples -5/' \
         's/^seed 3$/seed 3x/' 's/^design_factor .*/design_factor 0x1p+9/' 's/^design_factor .*/design_factor /' \
         's/^case \([^ ]*\) .*/case \1 nan nan/' 's/^case .*/case inf 0x1p+9 0x1p+5/' 's/^case .*/case 0x1p+11 0x1p+12 0x1p+5/' \
         's/^quantity \([^ ]*\) \([^ ]*\) .*/quantity \1 \2 99/' 's/^quantity \([^ ]*\) \([^ ]*\) .*/quantity \1 \2 /' \
         's/^event 3 /event 0 /' 's/^event \([0-9]*\) \([0-9]*\) [^ ]* /event \1 \2 -0x1p+9 /' \
         's/^event \([0-9]*\) \([0-9]*\) [^ ]* /event \1 \2 nan /' \
         's/^fail 0 0 /fail 99999999 0 /' 's/^fail 0 0 /fail  0 /' 's/^count \([0-9]*\) /count \1 99999999 /' \
         's/^count \([0-9]*\) [0-9]* /count \1  /' '0,/^H /s/^H \([0-9]*\) \([0-9]*\) .*/H \1 \2 0/' \
         '0,/^H /s/^H [0-9]* \([0-9]*\) /H 99999 \1 /' '0,/^H /s/^H \([0-9]*\) [0-9]* /H \1 99999999 /' \
         's/^B 0$/B 1/' '0,/^4096 /s/^4096 \([^ ]*\) /4096 nan /' '0,/^4096 /s/^4096 \([^ ]*\) [^ ]* /4096 \1 -0x1p+0 /' \
         '0,/^4096 /s/^4096 /4097 /' '0,/^4096 /s/^4096 /4096  /' 's/^blocks .*/blocks 0 2/' 's/^shard 1 4$/shard 1 3/' \
         's/^group 0 1$/group 0 2/' 's/^block 4096$/block 4095/' '/^path /d' '$!{/^fail /d}' \
         '0,/^fail /s/^fail \([0-9]*\) \([0-9]*\) msg /fail \1 \2 msgs /' \
         '0,/^fail /s/^fail \([0-9]*\) \([0-9]*\) msg /fail \1 \2 msg/' \
         's/^group 0 1$/group  0 1/' 's/^group 0 1$/group 0  1/' 's/^shard 1 4$/shard  1 4/' \
         's/^samples 20000$/samples  20000/' 's/^seed 3$/seed  3/' 's/^block 4096$/block  4096/' \
         's/^blocks /blocks  /' '0,/^H /s/^H /H  /' 's/^B 0$/B  0/' 's/^counts /counts  /' \
         's/^case /case  /' '0,/^quantity /s/^quantity /quantity  /' '0,/^event /s/^event /event  /' \
         '0,/^count /s/^count /count  /' '0,/^4096 /s/^4096 /4096 /;0,/^4096 /s/ \([^ ]*\)$/  \1/'; do
    n=$((n + 1))
    edit "v$n" "$e"
    cmp -s "$work/v$n.state" "$work/s1.state" && { bad "value edit $n changed nothing: $e"; continue; }
    run 2 merge "$work/v$n.state" "$work/s2.state" "$work/s3.state" "$work/s4.state"
    rc=$?
    if [ $rc -eq 0 ] && grep -q "v$n.state" "$work/err" && [ ! -s "$work/out" ]; then
        ok "state edit $n ($e): refused, naming the file"
    else
        bad "state edit $n ($e): $(head -c 300 "$work/err")"
    fi
done
# an event line whose member is not given as "member NAME": refused at that
# line, as damaged (not only because the shards' headers then differ)
for e in 's/^\(event .*\) member \(.*\)$/\1 \2/' 's/^\(event .*\) member .*$/\1 member/' \
         's/^\(event .*\) member /\1 members /' 's/^\(event .*\) member /\1 member/'; do
    n=$((n + 1))
    edit "v$n" "$e"
    run 2 merge "$work/v$n.state" "$work/s2.state" "$work/s3.state" "$work/s4.state" &&
        has err "v$n.state:[0-9]*: a damaged state file (at 'event " &&
        ok "state edit $n, an event's member: refused as damaged at its line" ||
        bad "state edit $n (event member): $(head -c 300 "$work/err")"
done
# ---- montecarlo knows the ground: a sample whose opening ends below its
# landing zone fails; a drawn landing zone is no nominal one ----
sed 's/^atmosphere.temperature_offset.*/conditions.height_above_ground = uniform(1 ft, 600 ft)/' "$mc" >"$work/hag.ini"
run 0 montecarlo "$work/hag.ini" --samples 2000 &&
    grep -q "^Case 1: release 6500 ft, landing zone dispersed (each sample's own, drawn), V_o dispersed ([1-9][0-9]* of 2000 samples failed, [0-9.]* %)" "$work/out" &&
    grep -q "first failure, sample [0-9]*: the canopy is not open before the load reaches the ground: by the closed form's own fall" "$work/out" &&
    ok "height_above_ground drawn down to 1 ft: the samples on the ground fail, the landing zone said dispersed" ||
    bad "montecarlo ground: $(head -c 300 "$work/err") $(sed -n 10p "$work/out")"
run 0 montecarlo "$work/hag.ini" --samples 2000 --format csv &&
    [ "$(col "$work/out" landing_altitude_ft)" = "" ] && [ "$(col "$work/out" release_altitude_ft)" = 6500 ] &&
    ok "CSV: a drawn landing zone is no number" || bad "montecarlo ground CSV: landing '$(col "$work/out" landing_altitude_ft)'"
# ---- failed samples count (issue 24): the probabilities over every sample,
# the failed ones as not exceeding and as exceeding, each from --raw; exit 0
# with a warning, 1 with --fail-on-sample-error (the report written) ----
sed 's/^strength = 375 lbf/strength = 70 lbf/' "$work/hag.ini" >"$work/weak.ini"
run 0 montecarlo "$work/weak.ini" --samples 3000 --seed 9 --format csv --raw "$work/weakraw.csv" &&
    has err "warning: .*weak.ini: some samples failed: the report counts them per case" && cp "$work/out" "$work/weak.csv"
# the strength of the lines: 30 x 70 lbf
awk -F, 'FNR == 1 { delete h; for (i = 1; i <= NF; i++) h[$i] = i; next }
    FILENAME ~ /weakraw/ { n++; if ($NF != "") f++; else if ($h["f_o_lbf"] > 2100) k++; next }
    $h["member"] == "suspension lines" && $h["quantity"] == "f_o" {
        lo = $h["p_exceed_failed_as_not"]; hi = $h["p_exceed_failed_as_exceeding"]; p = $h["p_exceed"]
        fr = $h["failed_fraction"]; nf = $h["failed"]; nt = $h["samples"]; l95 = $h["p_exceed_all_lo95"]; h95 = $h["p_exceed_all_hi95"] }
    function near(a, b) { return a - b < 1e-9 && b - a < 1e-9 }
    END { exit !(f > 0 && k > 0 && nf == f && nt == n - f && near(lo, k / n) && near(hi, (k + f) / n) &&
                 near(p, k / (n - f)) && near(fr, f / n) && l95 < lo && h95 > hi && lo < p && p < hi) }' \
    "$work/weakraw.csv" "$work/weak.csv" &&
    ok "failed samples: P(F_o > lines) over every sample, failed as not and as exceeding, --raw's counts; failed fraction" ||
    bad "failed samples bound: $(grep 'suspension' "$work/weak.csv")"
run 1 montecarlo "$work/weak.ini" --samples 3000 --seed 9 --fail-on-sample-error -o "$work/weak.txt" &&
    grep -q "with the [0-9]* failed samples as not exceeding / as exceeding: P(F_o > strength) = " "$work/weak.txt" &&
    has err "(--fail-on-sample-error: exit 1)" &&
    ok "--fail-on-sample-error: exit 1, the report written with its bounds" || bad "--fail-on-sample-error"
run 0 montecarlo "$mc" --samples 3000 --seed 9 --fail-on-sample-error &&
    ok "--fail-on-sample-error without a failure: exit 0" || bad "--fail-on-sample-error, no failure"
run 0 montecarlo "$work/weak.ini" --samples 3000 --seed 9 --shard 1/2 -o "$work/w1.state" &&
    run 0 montecarlo "$work/weak.ini" --samples 3000 --seed 9 --shard 2/2 -o "$work/w2.state" &&
    run 1 merge "$work/w1.state" "$work/w2.state" --fail-on-sample-error --format csv && cmp -s "$work/out" "$work/weak.csv" &&
    ok "merge --fail-on-sample-error: exit 1, the run's report" || bad "merge --fail-on-sample-error"
run 2 run "$work/weak.ini" --fail-on-sample-error && has err "fail-on-sample-error does not apply to run" &&
    ok "--fail-on-sample-error is montecarlo's and merge's" || bad "--fail-on-sample-error for run"
# A probability of 0 has a lower bound of exactly 0, in every run (issue 24).
zeros=
for n in 1000 2000 3000 7000; do
    run 0 montecarlo "$mc" --samples $n --seed 2 --format csv &&
        zeros="$zeros$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
            $h["member"] != "" { printf "%s/%s/%s ", $h["p_exceed"], $h["p_exceed_lo95"], $h["p_exceed_failed_as_not"] }' "$work/out")"
done
[ "$(printf '%s' "$zeros" | tr ' ' '\n' | grep -c '^0/0/0$')" -ge 4 ] && ! printf '%s' "$zeros" | grep -q 'e-' &&
    ok "P = 0: the lower bound exactly 0 at 1000, 2000, 3000 and 7000 samples ($zeros)" || bad "exact zero: $zeros"
# Percentiles over fewer than 100 samples say so.
run 0 montecarlo "$mc" --samples 60 &&
    grep -q '^F_o lbf \*' "$work/out" && grep -q '^\*: over fewer than 100 samples' "$work/out" &&
    run 0 montecarlo "$mc" --samples 60 --format csv && [ "$(col "$work/out" under_100_samples)" = yes ] &&
    run 0 montecarlo "$mc" --samples 100 && ! grep -q '^\*: over fewer' "$work/out" &&
    ok "percentiles over 60 samples: marked (table *, CSV under_100_samples); over 100: not" || bad "few samples: $(sed -n 9,12p "$work/out")"
run 2 montecarlo "$mc" --samples 100 --set 'load.weight=300 lb' && has err "\[dispersion\] draws 'load.weight'" &&
    ok "--set of a dispersed key: refused" || bad "--set of a dispersed key"
cp "$work/one.csv" "$work/prev.csv"
run 3 montecarlo "$mc" --samples 20000 --seed 3 --format csv --raw /dev/full -o "$work/prev.csv" &&
    cmp -s "$work/prev.csv" "$work/one.csv" && ok "--raw not written: exit 3, the report not replaced" || bad "--raw /dev/full"
run 2 montecarlo "$mc" --vary 'load.weight=1 lb, 2 lb' && has err "does not apply to montecarlo" &&
    ok "montecarlo refuses --vary" || bad "montecarlo --vary"

# ---- the progress bar: on a terminal only, never with --quiet ----
if command -v script >/dev/null 2>&1; then
    script -qec "'$exe' montecarlo '$mc' --samples 4000000 --seed 1 -o '$work/p.txt'" "$work/tty.log" >/dev/null 2>&1
    grep -q 'samples/s' "$work/tty.log" && ok "a progress bar on a terminal" || bad "no progress bar on a terminal"
    script -qec "'$exe' montecarlo '$mc' --samples 4000000 --seed 1 --quiet -o '$work/p.txt'" "$work/tty2.log" >/dev/null 2>&1
    ! grep -q 'samples/s' "$work/tty2.log" && ok "no progress bar with --quiet" || bad "progress bar with --quiet"
    "$exe" montecarlo "$mc" --samples 4000000 --seed 1 -o "$work/p.txt" 2>"$work/err"
    [ ! -s "$work/err" ] && ok "no progress bar when stderr is not a terminal" || bad "progress bar off a terminal"
else
    bad "script (util-linux) is not installed: the pseudo-terminal tests cannot run"
fi

# ---- a draw outside its range, failed samples, list items, the atmosphere ----
{ nominal; printf '[dispersion]\nload.weight = normal(250 lb, 3000 lb)\n'; } >"$work/wide.ini"
run 2 montecarlo "$work/wide.ini" --samples 1000 --seed 8 && has err "wide.ini:[0-9]*: \[dispersion\] 'load.weight' = normal(250 lb, 3000 lb): sample [0-9]* (seed 8) drew" &&
    [ ! -s "$work/out" ] && ok "a draw outside the range: an error naming the parameter, the sample and the seed" || bad "out of range draw"
a=$(sed -n 's/.*sample \([0-9]*\) (seed 8).*/\1/p' "$work/err")
run 2 montecarlo "$work/wide.ini" --samples 1000 --seed 8 --threads 1 && [ "$(sed -n 's/.*sample \([0-9]*\) (seed 8).*/\1/p' "$work/err")" = "$a" ] &&
    ok "the first bad sample is the same whatever the threads" || bad "bad sample differs with threads"
rs=$root/conf/examples/ringsail-3-stage.ini
{ cat "$rs"; printf '\n[dispersion]\nstaged_reefing.drag_area_ratios[0] = uniform(0.05, 0.07)\n'; } >"$work/list.ini"
run 0 montecarlo "$work/list.ini" --samples 50 --seed 2 --raw "$work/list.csv" --format csv &&
    head -n 1 "$work/list.csv" | grep -q 'staged_reefing.drag_area_ratios\[0\]' && ok "a list item dispersed" || bad "list item"
{ nominal; printf '[dispersion]\natmosphere.temperature_offset = uniform(20 K, 20 K)\n'; } >"$work/hot.ini"
run 0 montecarlo "$work/hot.ini" --samples 10 --format csv && v_e=$(awk -F, '$6 == "v_e" && $23 == ""' "$work/out" | cut -d, -f12) &&
    run 0 run "$mc" --set 'atmosphere.temperature_offset=20 K' --format csv && [ "$v_e" = "$(col "$work/out" v_e_fts)" ] &&
    ok "a temperature offset drawn is the same day as [atmosphere] temperature_offset" || bad "temperature offset"
run 0 run "$mc" --set 'atmosphere.temperature_offset=20 K' --format csv && hot=$(col "$work/out" v_e_fts) &&
    run 0 run "$mc" --format csv && awk -v h="$hot" -v c="$(col "$work/out" v_e_fts)" 'BEGIN { r = h / c; exit !(r > 1.03 && r < 1.04) }' &&
    ok "20 K warmer: V_e up by the square root of T ratio (3 to 4 %)" || bad "hot day V_e"

# ---- a sample is the run of its draws: each stage's update (or, for a stage
# without one, a new create) takes every value drawn ----
sample_is_run() { # LABEL FILE DISPERSION...
    label=$1
    file=$2
    shift 2
    { cat "$file"; printf '\n[dispersion]\n'; for d in "$@"; do printf '%s\n' "$d"; done; } >"$work/s.ini"
    if ! "$exe" montecarlo "$work/s.ini" --samples 3 --seed 21 --altitudes '6500 ft' --speeds '120 kt' \
        --raw "$work/s.csv" -o "$work/s.txt" 2>"$work/err"; then
        bad "$label: montecarlo"
        return
    fi
    good=1
    for row in 2 3 4; do
        sets=""
        i=3
        for d in "$@"; do
            key=${d%% =*}
            unit=$(head -n 1 "$work/s.csv" | cut -d, -f$i | sed 's/.*_//')
            case $unit in lb) u=lb ;; lbf) u=lbf ;; ft) u=ft ;; *) u="" ;; esac
            case $key in *drag_coefficient|*k_factor|*pflanz_n) u="" ;; esac
            sets="$sets --set $key=$(sed -n "${row}p" "$work/s.csv" | cut -d, -f$i)$u"
            i=$((i + 1))
        done
        # shellcheck disable=SC2086
        "$exe" run "$work/s.ini" --altitudes '6500 ft' --speeds '120 kt' --format csv $sets >"$work/r.csv" 2>"$work/err" || good=0
        for q in f_o_lbf v_e_fts t_f_s v_s_fts; do
            want=$(col "$work/r.csv" $q)
            got=$(col "$work/s.csv" $q $row)
            awk -v a="$got" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b != 0 && d <= 1e-7 * (b < 0 ? -b : b)) }' ||
                { echo "     $label row $row $q: sample $got, run $want"; good=0; }
        done
    done
    [ $good -eq 1 ] && ok "$label" || bad "$label"
}
sample_is_run "a sample of the T-10 is the run of its draws (stages updated)" "$t10" \
    'load.weight = normal(250 lb, 30 lb)' 'canopy.drag_coefficient = uniform(0.6, 0.8)' \
    'canopy.k_factor = uniform(1.1, 1.5)' 'lines.length = uniform(20 ft, 30 ft)'
sample_is_run "a sample of the G-11A (reefed) is the run of its draws" "$root/conf/systems/g11a.ini" \
    'load.weight = normal(2200 lb, 100 lb)' 'canopy.nominal_diameter = uniform(95 ft, 105 ft)' \
    'canopy.k_factor = uniform(1.1, 1.5)'
sample_is_run "a sample of staged reefing is the run of its draws" \
    "$root/conf/examples/cargo-reefed-staged.ini" 'load.weight = normal(2000 lb, 100 lb)' \
    'canopy.drag_coefficient = uniform(0.5, 0.6)'

# ---- malformed [dispersion] entries: file:line, exit 2 ----
disp_bad() { # LABEL ENTRY EXPECTED
    { nominal; printf '[dispersion]\n%s\n' "$2"; } >"$work/bad.ini"
    line=$(grep -c '' "$work/bad.ini")
    "$exe" check "$work/bad.ini" >"$work/out" 2>"$work/err"
    rc=$?
    if [ $rc -eq 2 ] && grep -qF -- "$work/bad.ini:$line: [dispersion] $3" "$work/err"; then ok "$1"; else bad "$1 (exit $rc)"; fi
}
disp_bad "dispersion: an unknown distribution" "load.weight = gauss(250 lb, 1 lb)" "'load.weight': 'gauss(250 lb, 1 lb)' is not a distribution"
disp_bad "dispersion: too few arguments" "load.weight = normal(250 lb)" "'load.weight': normal takes 2 arguments"
disp_bad "dispersion: too many arguments" "load.weight = uniform(1 lb, 2 lb, 3 lb)" "'load.weight': uniform takes 2 arguments"
disp_bad "dispersion: a bad unit" "load.weight = normal(250 lbx, 1 lb)" "'load.weight': normal argument 1 (mean, standard deviation): '250 lbx': unknown unit 'lbx'"
disp_bad "dispersion: a wrong dimension" "load.weight = normal(250 ft, 1 lb)" "'load.weight': normal argument 1"
disp_bad "dispersion: an unknown key" "load.wieght = normal(250 lb, 1 lb)" "'load.wieght': [load] unknown key 'wieght' (did you mean 'weight'?)"
disp_bad "dispersion: an unknown section" "lod.weight = normal(250 lb, 1 lb)" "'lod.weight': unknown section [lod] (did you mean [load]?)"
disp_bad "dispersion: not section.key" "weight = normal(250 lb, 1 lb)" "'weight': 'weight' is not section.key"
disp_bad "dispersion: a negative sd" "load.weight = normal(250 lb, -1 lb)" "'load.weight': normal: the standard deviation is negative"
disp_bad "dispersion: uniform min above max" "load.weight = uniform(3 lb, 2 lb)" "'load.weight': uniform: min is above max"
disp_bad "dispersion: triangular out of order" "canopy.drag_coefficient = triangular(0.7, 0.6, 0.8)" "'canopy.drag_coefficient': triangular: needs min <= mode <= max"
disp_bad "dispersion: a bounded one outside the range" "canopy.drag_coefficient = uniform(0.5, 4)" "'canopy.drag_coefficient': its values 0.5 to 4 reach outside the parameter's range, 0.01 to 3"
disp_bad "dispersion: a key that is no number" "inflation.mass = uniform(0, 1)" "'inflation.mass': [inflation] 'mass' is not a number"
disp_bad "dispersion: the grid's list" "conditions.speeds = uniform(1 kt, 2 kt)" "'conditions.speeds': [conditions] 'speeds' is the grid of cases"
disp_bad "dispersion: a list item not in the list" "canopy.k_factor[2] = uniform(1, 2)" "'canopy.k_factor[2]': [canopy] 'k_factor' is not a list"
disp_bad "dispersion: no closing parenthesis" "load.weight = normal(250 lb, 1 lb" "'load.weight': 'normal(250 lb, 1 lb': the arguments end with ')'"
disp_bad "dispersion: lognormal median zero" "canopy.k_factor = lognormal(0, 0.1)" "'canopy.k_factor': lognormal: the median must be above zero"
{ nominal; printf '[dispersion]\nload.weight = normal(250 lb, 1 lb)\nload.weight = normal(250 lb, 2 lb)\n'; } >"$work/dup.ini"
"$exe" check "$work/dup.ini" >"$work/out" 2>"$work/err"; [ $? -eq 2 ] && grep -q "dup.ini:[0-9]*: \[dispersion\] duplicate key 'load.weight'" "$work/err" &&
    ok "dispersion: a key given twice" || bad "dispersion duplicate"
run 2 montecarlo "$mc" --samples 0 && has err "'0' is not a whole number from 1" && ok "--samples 0: refused" || bad "samples 0"
run 2 montecarlo "$mc" --seed x && has err "--seed: 'x' is not a whole number" && ok "--seed x: refused" || bad "seed x"
run 2 montecarlo "$mc" --threads 0 && has err "--threads" && ok "--threads 0: refused" || bad "threads 0"
run 2 montecarlo "$mc" --altitude '6500 ft' && has err "give --altitudes" && ok "montecarlo --altitude: refused" || bad "mc --altitude"

echo "montecarlo: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
