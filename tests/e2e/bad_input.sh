#!/bin/sh
# Bad system files: each case edits tests/conf/base.ini (a valid system) with
# sed, runs `chuteperf run` on the result and asserts exit status 2, nothing
# on stdout, and the expected "file:line: message" on stderr.
#
# usage: bad_input.sh CHUTEPERF REPO_ROOT BROKEN_PLUGIN_DIR
set -u
exe=$1
root=$2
broken=$3
base=$root/tests/conf/base.ini
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the counters, ok and bad (tests/e2e/lib.sh)
. "$root/tests/e2e/lib.sh"

# expect NAME MESSAGE: run the prepared $work/NAME.ini
expect() {
    name=$1 want=$2
    file=$work/$name.ini
    "$exe" run "$file" >"$work/out" 2>"$work/err"
    rc=$?
    msg=$(cat "$work/err")
    if [ "$rc" -ne 2 ]; then
        echo "FAIL $name: exit status $rc, want 2 ($msg)"; fail=$((fail + 1)); return
    fi
    if [ -s "$work/out" ]; then
        echo "FAIL $name: stdout is not empty"; fail=$((fail + 1)); return
    fi
    case $msg in
    *"$file$want"*) echo "ok   $name: $msg"; pass=$((pass + 1)) ;;
    *) echo "FAIL $name: stderr '$msg' lacks '$file$want'"; fail=$((fail + 1)) ;;
    esac
}

# edit NAME SED-SCRIPT MESSAGE: base.ini through sed, then expect
edit() {
    sed "$2" "$base" >"$work/$1.ini"
    expect "$1" "$3"
}

# The base itself is valid.
"$exe" check "$base" >/dev/null 2>&1 || { echo "FAIL base.ini does not pass check"; fail=$((fail + 1)); }

edit unknown_section 's/^\[load\]/[laod]/' ':8: unknown section [laod] (did you mean [load]?)'
edit unknown_section_far 's/^\[load\]/[zzzzzz]/' ':8: unknown section [zzzzzz]: expected [system]'
edit unknown_key 's/^nominal_diameter/nominal_diamter/' ":13: [canopy] unknown key 'nominal_diamter' (did you mean 'nominal_diameter'?)"
edit unknown_key_far 's/^count = 30/colour = 30/' ":20: [lines] unknown key 'colour'"
# A key of 64 characters is a key (an unknown one here); one of 65 is too long.
edit key_64 's/^count = 30/kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk = 30/' ":20: [lines] unknown key 'kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk'"
edit key_65 's/^count = 30/kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk = 30/' ":20: [lines] key 'kkkkkkkkkkkkkkkkkkkk...' is longer than 64 characters"
edit missing_key '/^drag_coefficient/d' ":11: [canopy] missing required key 'drag_coefficient'"
edit missing_section '/^\[static_line\]/,$d' ": missing section [static_line]: the method 'static_line' requires 'length'"
edit no_unit 's/^nominal_diameter = 35 ft/nominal_diameter = 35/' ":13: [canopy] 'nominal_diameter': '35' has no unit; a length needs one"
edit wrong_dimension 's/^nominal_diameter = 35 ft/nominal_diameter = 35 lbf/' ":13: [canopy] 'nominal_diameter': '35 lbf': 'lbf' is not a unit of length"
edit unknown_unit 's/^weight = 250 lb/weight = 250 lbz/' ":9: [load] 'weight': '250 lbz': unknown unit 'lbz' (did you mean 'lb'?)"
edit out_of_range 's/^nominal_diameter = 35 ft/nominal_diameter = -35 ft/' ":13: [canopy] 'nominal_diameter': '-35 ft' is below the minimum 0.01 m"
edit above_range 's/^elongation = 32 %/elongation = 320 %/' ":23: [lines] 'elongation': '320 %' is above the maximum 2"
edit malformed_number 's/^drag_area = 6.0 ft^2/drag_area = 6..0 ft^2/' ":10: [load] 'drag_area': '6..0 ft^2': expected one number followed by a unit"
edit not_a_number 's/^k_factor = 1.3/k_factor = high/' ":15: [canopy] 'k_factor': 'high' is not a number"
edit nan_value 's/^k_factor = 1.3/k_factor = nan/' ":15: [canopy] 'k_factor': 'nan' is not a number"
edit inf_value 's/^k_factor = 1.3/k_factor = inf/' ":15: [canopy] 'k_factor': 'inf' is not a number"
edit overflow 's/^k_factor = 1.3/k_factor = 1e999/' ":15: [canopy] 'k_factor': '1e999' is out of the range of a number"
edit not_whole 's/^count = 30/count = 30.5/' ":20: [lines] 'count': '30.5' is not a whole number"
edit bad_enum 's/^type = extended_skirt/type = extended_skrit/' ":12: [canopy] 'type': unknown canopy type 'extended_skrit' (did you mean 'extended_skirt'?): not built in, and no extended_skrit.canopy.so in /"
edit duplicate_key '/^k_factor/a k_factor = 1.4' ":16: [canopy] duplicate key 'k_factor' (first given at line 15)"
edit duplicate_section '$a [load]' ":27: duplicate section [load] (first at line 8)"
edit unknown_method 's/^chain = .*/chain = static_lnie, inflation, descent/' ":3: [system] 'chain': unknown method 'static_lnie': not built in, and no static_lnie.so in"
edit path_method 's|^chain = .*|chain = ../evil, inflation, descent|' ":3: [system] 'chain': '../evil' is not a method id: an id is [a-z0-9_]+, never a path"
edit abs_path_method 's|^chain = .*|chain = /tmp/evil.so, inflation|' ":3: [system] 'chain': '/tmp/evil.so' is not a method id"
edit empty_chain 's/^chain = .*/chain =/' ":3: [system] 'chain': empty item 1"
edit empty_chain_item 's/^chain = .*/chain = static_line,, descent/' ":3: [system] 'chain': empty item 2"
edit twice_in_chain 's/^chain = .*/chain = static_line, inflation, inflation/' ":3: [system] 'chain': 'inflation' appears twice"
edit section_not_in_chain 's/^chain = .*/chain = static_line, inflation/; $a [descent]' ":27: section [descent] configures a method that is not in the chain"
edit key_outside_section '1i stray = 1' ":1: 'stray' is outside any section"
edit syntax_error 's/^drag_area = 6.0 ft^2/drag_area 6.0 ft^2/' ":10: syntax error: expected '[section]', 'key = value' or a comment"
edit empty_list_item 's/^speeds = .*/speeds = 60 kt,, 90 kt/' ":7: [conditions] 'speeds': empty item 2 in the list '60 kt,, 90 kt'"
edit empty_item_long_list 's/^speeds = .*/speeds = 60 kt, 70 kt, 80 kt, 90 kt, 100 kt, 110 kt, 120 kt, 130 kt,, 150 kt/' ":7: [conditions] 'speeds': empty item 9 in the list '60 kt, 70 kt, 80 kt, 90 kt, 100 kt, 110 kt, 120 kt, 130 kt,,...'"
edit list_no_unit 's/^speeds = .*/speeds = 60 kt, 90/' ":7: [conditions] 'speeds': '90' has no unit; a speed needs one"
edit empty_value 's/^drag_area = .*/drag_area =/' ":10: [load] 'drag_area': no value given"
edit canopy_heavier 's/^canopy_weight = .*/canopy_weight = 20 lb/' ":16: [canopy] 'canopy_weight': the canopy cannot weigh more than the complete parachute"
edit paired_mismatch 's/^speeds = .*/speeds = 60 kt, 90 kt, 150 kt/; /^speeds = /a combine = paired' ":8: [conditions] 'combine': paired needs as many speeds as release altitudes (3 speeds, 2 altitudes)"
edit bad_combine '/^speeds = /a combine = zip' ":8: [conditions] 'combine': 'zip' is not one of: cross, paired"
edit landing_below_model 's/^height_above_ground = .*/height_above_ground = 30000 ft/' ":6: [conditions] 'height_above_ground': a release at 6500 ft (1981.2 m) MSL, 30000 ft ([conditions] height_above_ground) above the landing zone, puts the landing zone at -23500 ft (-7162.8 m), below the lowest land on Earth (-1411 ft"

edit empty_key '1a = 5' ":2: a key is missing before '='"
edit unterminated_section 's/^\[load\]/[load/' ":8: syntax error: expected '[section]', 'key = value' or a comment"
# A list in a file holds as many items as its line (64 KiB): 9,000 speeds.
# (5,000 different speeds: a speed given twice is refused, as it would make
# each of its cases twice)
sed "s/^speeds = .*/speeds = $(awk 'BEGIN { for (i = 0; i < 5000; i++) printf "%s%.1f kt", (i ? "," : ""), 60 + i / 2 }')/" "$base" >"$work/long_list.ini"
"$exe" check "$work/long_list.ini" >"$work/out" 2>"$work/err" && grep -q "; 10000 cases" "$work/out" &&
    { echo "ok   a list of 5,000 speeds"; pass=$((pass + 1)); } || { echo "FAIL long list: $(cat "$work/err")"; fail=$((fail + 1)); }
edit long_chain "s/^chain = .*/chain = $(printf 'x, %.0s' $(seq 16))x/" ":3: [system] 'chain': 17 stages, more than the 16 a chain may have"
edit underflow 's/^k_factor = 1.3/k_factor = 1e-999/' ":15: [canopy] 'k_factor': '1e-999' is too small to represent"
edit hex_number 's/^k_factor = 1.3/k_factor = 0x10/' ":15: [canopy] 'k_factor': '0x10' is a hexadecimal number"
edit offset_unit 's/^weight = 250 lb/weight = 250 degC/' ":9: [load] 'weight': '250 degC': 'degC' is not a unit of mass: it is a unit with an offset"
edit number_as_unit 's/^weight = 250 lb/weight = 250 2/' ":9: [load] 'weight': '250 2': expected one number followed by a unit"
edit empty_enum 's/^mode = bag_on_load/mode =/' ":26: [static_line] 'mode': no value given"
edit negative_count 's/^count = 30/count = -30/' ":20: [lines] 'count': '-30' is below the minimum 1"
edit bad_boolean 's/^chain = .*/chain = static_line, line_deployment, inflation/; s/^mode = bag_on_load/mode = canopy_first/; $a [line_deployment]\nsnatch_force = maybe' ":28: [line_deployment] 'snatch_force': 'maybe' is not a boolean: expected yes or no"
edit bad_list_item 's/^release_altitudes = .*/release_altitudes = 6500 ft, high/' ":5: [conditions] 'release_altitudes': 'high' is not a number"

# A value is a number and one unit: no arithmetic, constants, offsets,
# logarithms or angles in the unit; the common slips named.
edit unit_scale_factor 's/^nominal_diameter = 35 ft/nominal_diameter = 35 ft 2/' ":13: [canopy] 'nominal_diameter': '35 ft 2': a number after the unit ('2')"
edit unit_at_offset 's/^nominal_diameter = 35 ft/nominal_diameter = 25 ft @ 10/' ":13: [canopy] 'nominal_diameter': '25 ft @ 10': '@ 10' is an offset"
edit unit_constant 's/^nominal_diameter = 35 ft/nominal_diameter = 35 pi ft/' ":13: [canopy] 'nominal_diameter': '35 pi ft': 'pi' is a pure number, not a unit"
edit unit_logarithm 's/^nominal_diameter = 35 ft/nominal_diameter = 3 lg(re 1 m)/' ":13: [canopy] 'nominal_diameter': '3 lg(re 1 m)': 'lg(re 1 m)' is a logarithm"
edit unit_huge_power 's/^weight = 250 lb/weight = 250 lb^4294967297/' ":9: [load] 'weight': '250 lb^4294967297': the power in 'lb^4294967297' is out of range"
edit unit_zero_power 's/^drag_area = 6.0 ft^2/drag_area = 6.0 ft^0/' ":10: [load] 'drag_area': '6.0 ft^0': the power in 'ft^0' is out of range"
edit unit_number_inside 's/^drag_area = 6.0 ft^2/drag_area = 6.0 ft2/' ":10: [load] 'drag_area': '6.0 ft2': a number inside the unit ('ft2'): a power is written 'ft^2'"
edit unit_parentheses 's/^weight = 250 lb/weight = 250 (lb)/' ":9: [load] 'weight': '250 (lb)': '(lb)': parentheses are not part of a unit"
edit unit_second_slash 's|^speeds = .*|speeds = 60 kt, 101 ft/s/s|' ":7: [conditions] 'speeds': '101 ft/s/s': a second '/' ('/s')"
edit unit_trailing_operator 's|^nominal_diameter = 35 ft|nominal_diameter = 35 ft/|' ":13: [canopy] 'nominal_diameter': '35 ft/': the unit ends in '/'"
edit unit_offset_degF 's/^height_above_ground = 1500 ft/height_above_ground = 1500 degF/' ":6: [conditions] 'height_above_ground': '1500 degF': 'degF' is not a unit of length: it is a unit with an offset"
edit angle_dimensionless 's/^drag_coefficient = 0.70/drag_coefficient = 40 degree/' ":14: [canopy] 'drag_coefficient': '40 degree': 'degree' is an angular unit: a dimensionless value is a plain number or a percentage"
edit angle_in_length 's/^nominal_diameter = 35 ft/nominal_diameter = 35 ft rad/' ":13: [canopy] 'nominal_diameter': '35 ft rad': 'rad' is an angular unit, never part of a length"
edit unit_dimensionless 's/^k_factor = 1.3/k_factor = 1.3 ft/' ":15: [canopy] 'k_factor': '1.3 ft': a dimensionless value takes no unit ('ft')"
edit count_percent 's/^count = 30/count = 3000 %/' ":20: [lines] 'count': '3000 %': a count is a plain whole number, never a percentage"
edit count_unit 's/^count = 30/count = 30 lines/' ":20: [lines] 'count': '30 lines': a count is a plain whole number, without a unit ('lines')"
edit comment_no_blank 's/^length = 15 ft/length = 15 ft;note/' ":25: [static_line] 'length': '15 ft;note': ';note' looks like a comment without a blank before its ';'"
edit comment_no_blank_hash 's/^k_factor = 1.3/k_factor = 1.3#K/' ":15: [canopy] 'k_factor': '1.3#K': '#K' looks like a comment without a blank before its '#'"
edit list_missing_comma 's/^release_altitudes = .*/release_altitudes = 1000 ft 2000 ft/' ":5: [conditions] 'release_altitudes': '1000 ft 2000 ft': two values, '1000 ft' and '2000 ft': is a comma missing?"
edit decimal_comma 's/^nominal_diameter = 35 ft/nominal_diameter = 35,5 ft/' ":13: [canopy] 'nominal_diameter': '35,5 ft': a comma in a single value (',5 ft')"
edit unit_case_slip 's/^nominal_diameter = 35 ft/nominal_diameter = 35 FT/' ":13: [canopy] 'nominal_diameter': '35 FT': unknown unit 'FT' (did you mean 'ft'?)"
edit unit_unknown_far 's/^strength = 375 lbf/strength = 375 zzz/' ":21: [lines] 'strength': '375 zzz': unknown unit 'zzz' (units of force: lbf, kip, N, kN, daN, kgf)"
edit mass_as_force 's/^strength = 375 lbf/strength = 375 lbs/' ":21: [lines] 'strength': '375 lbs': 'lbs' is not a unit of force but of mass (did you mean 'lbf'?)"
edit mph_as_length 's/^nominal_diameter = 35 ft/nominal_diameter = 35 mph/' ":13: [canopy] 'nominal_diameter': '35 mph': 'mph' is not a unit of length but of speed"

# A stage's refusal points at the key it is about (chute_host.refuse_key): the
# key's line where the file gives it, its section's where it is missing.
edit refuse_present_key 's/^chain = .*/chain = static_line, inflation, descent/; $a [inflation]\nmass = infinite\nxk = 1\nx = 0.2' ":30: [inflation] 'x': stage 'inflation' refused the system: for mass = infinite give 'xk', the product x K"
edit refuse_missing_key 's/^chain = .*/chain = static_line, inflation, descent/; $a [inflation]\nmass = infinite' ":27: [inflation] 'xk': stage 'inflation' refused the system: required when mass = infinite"

# Broken plugins named by a chain: refused, naming the file and the reason.
plugin_case() {
    name=$1 want=$2
    sed "s/^chain = .*/chain = $name, inflation, descent/" "$base" >"$work/$name.ini"
    CHUTEPERF_PLUGIN_PATH=$broken "$exe" run "$work/$name.ini" >"$work/out" 2>"$work/err"
    rc=$?
    msg=$(cat "$work/err")
    if [ "$rc" -eq 2 ] && [ ! -s "$work/out" ]; then
        case $msg in
        *":3: [system] 'chain': "*"'$broken/$name.so'"*"$want"*) echo "ok   plugin $name: $msg"; pass=$((pass + 1)); return ;;
        esac
    fi
    echo "FAIL plugin $name: exit $rc, stderr '$msg' lacks '$want'"; fail=$((fail + 1))
}
plugin_case no_entry "is not a chuteperf plugin: no symbol 'chute_plugin_entry_v1'"
# this host's ABI (chuteperf -V: "... (plugin ABI 1.N)"), and the minor after it
abi=$("$exe" -V | sed -n 's/.*(plugin ABI \([0-9]*\.[0-9]*\)).*/\1/p')
next_minor=$(( ${abi#*.} + 1 ))
plugin_case wrong_major "needs plugin ABI 2.0; this host provides $abi"
plugin_case newer_minor "needs plugin ABI 1.$next_minor; this host provides $abi"
plugin_case size_too_small "smaller than the"
plugin_case no_run "missing mandatory callback 'run'"
plugin_case dup_key "duplicate parameter key 'a'"
plugin_case bad_default "default 50 is outside its range"
plugin_case wrong_id "declares the id 'another_id'"

# An unknown method with a search path longer than the message can hold:
# the list of directories is cut, never written past the message.
long_path=$(i=0; while [ $i -lt 60 ]; do printf '%s/tmp/%s%d' "${sep:-}" "$(printf 'd%.0s' $(seq 90))" $i; sep=:; i=$((i + 1)); done)
sed 's/^chain = .*/chain = static_lnie, inflation, descent/' "$base" >"$work/long_path.ini"
CHUTEPERF_PLUGIN_PATH=$long_path "$exe" run "$work/long_path.ini" >"$work/out" 2>"$work/err"
if [ $? -eq 2 ] && [ ! -s "$work/out" ] && grep -q ":3: \[system\] 'chain': unknown method 'static_lnie': not built in, and no static_lnie.so in /tmp/ddd" "$work/err"; then
    echo "ok   unknown method, 60 long search directories: the message cut"; pass=$((pass + 1))
else
    echo "FAIL long search path: $(head -c 300 "$work/err")"; fail=$((fail + 1))
fi

# A relative directory in CHUTEPERF_PLUGIN_PATH is refused.
CHUTEPERF_PLUGIN_PATH=relative/dir "$exe" run "$base" >"$work/out" 2>"$work/err"
if [ $? -eq 2 ] && [ ! -s "$work/out" ] && grep -q "CHUTEPERF_PLUGIN_PATH: 'relative/dir' is a relative directory" "$work/err"; then
    echo "ok   relative plugin path"; pass=$((pass + 1))
else
    echo "FAIL relative plugin path: $(cat "$work/err")"; fail=$((fail + 1))
fi

# Files that are not system files at all.
: >"$work/empty.ini"
expect empty ": no sections: not a system file"
printf '[system]\nname = x\0y\n' >"$work/nul.ini"
expect nul ":2: NUL byte in the file"
{ printf '[system]\nname = '; head -c 70000 /dev/zero | tr '\0' a; printf '\n'; } >"$work/long_line.ini"
expect long_line ":2: line is longer than 65536 characters"
{ printf '['; head -c 60 /dev/zero | tr '\0' s; printf ']\n'; } >"$work/long_section.ini"
expect long_section ":1: section name is longer than 48 characters"
mkdir "$work/directory.ini"
expect directory ": is a directory, not a system file"
expect missing_file ": cannot open: No such file or directory"
head -c 4096 /dev/urandom | tr -d '\000' >"$work/binary.ini"
"$exe" run "$work/binary.ini" >"$work/out" 2>"$work/err"
if [ $? -eq 2 ] && [ ! -s "$work/out" ] && grep -q "^$work/binary.ini:[0-9]*: " "$work/err"; then
    echo "ok   binary: $(cat "$work/err")"; pass=$((pass + 1))
else
    echo "FAIL binary: $(cat "$work/err")"; fail=$((fail + 1))
fi
# Unreadable: a file whose read fails (root reads any file, so chmod 000 does
# not do here; /proc/self/mem refuses a read at offset 0 with EIO).
"$exe" run /proc/self/mem >"$work/out" 2>"$work/err"
if [ $? -eq 2 ] && [ ! -s "$work/out" ] && grep -q "^/proc/self/mem: read error: " "$work/err"; then
    echo "ok   unreadable: $(cat "$work/err")"; pass=$((pass + 1))
else
    echo "FAIL unreadable: $(cat "$work/err")"; fail=$((fail + 1))
fi
# Valid despite appearances: a UTF-8 byte-order mark, CRLF line ends, and a
# comment after a value.
printf '\357\273\277' | cat - "$base" | sed 's/$/\r/; s/^k_factor = 1.3/k_factor = 1.3 ; K of Eqn 4/' >"$work/bom_crlf.ini"
if "$exe" check "$work/bom_crlf.ini" >/dev/null 2>"$work/err"; then
    echo "ok   BOM, CRLF and inline comment accepted"; pass=$((pass + 1))
else
    echo "FAIL BOM, CRLF and inline comment: $(cat "$work/err")"; fail=$((fail + 1))
fi

# A landing zone on Earth: above zero height, not below the Dead Sea shore.
edit zero_height 's/^height_above_ground = .*/height_above_ground = 0 ft/' ":6: [conditions] 'height_above_ground': the height of release above the landing zone must be above zero (got 0 m)"
edit negative_height 's/^height_above_ground = .*/height_above_ground = -10 m/' ":6: [conditions] 'height_above_ground': '-10 m' is below the minimum 0 m"
edit landing_below_dead_sea 's/^release_altitudes = .*/release_altitudes = 100 m/; s/^height_above_ground = .*/height_above_ground = 531 m/' ":6: [conditions] 'height_above_ground': a release at 328.084 ft (100 m) MSL, 1742.13 ft ([conditions] height_above_ground) above the landing zone, puts the landing zone at -1414.04 ft (-431 m), below the lowest land on Earth"
sed 's/^release_altitudes = .*/release_altitudes = 100 m/; s/^height_above_ground = .*/height_above_ground = 530 m/' "$base" >"$work/dead_sea.ini"
if "$exe" check "$work/dead_sea.ini" >/dev/null 2>"$work/err"; then
    echo "ok   a landing zone at -430 m is accepted"; pass=$((pass + 1))
else
    echo "FAIL a landing zone at -430 m: $(cat "$work/err")"; fail=$((fail + 1))
fi
# The same limits on the command line.
"$exe" run "$base" --altitudes "1000 ft, 0 m" >"$work/out" 2>"$work/err"
if [ $? -eq 2 ] && [ ! -s "$work/out" ] && grep -q "^chuteperf: --altitudes: item 2: a release at 0 ft (0 m) MSL, 1500 ft (\[conditions\] height_above_ground) above the landing zone, puts the landing zone at -1500 ft (-457.2 m), below the lowest land" "$work/err"; then
    echo "ok   --altitudes below the lowest land"; pass=$((pass + 1))
else
    echo "FAIL --altitudes below the lowest land: $(cat "$work/err")"; fail=$((fail + 1))
fi

# Text a system file may not hold: bytes that are not UTF-8, control characters.
printf '[system]\nname = caf\351\n' >"$work/latin1.ini"
expect latin1 ":2: byte 0xE9 at column 11 is not UTF-8: a system file is UTF-8 text"
printf '[system]\nname = caf\351 au lait\n' >"$work/latin1_mid.ini"
expect latin1_mid ":2: byte 0xE9 at column 11 is not UTF-8: a system file is UTF-8 text"
printf '[system]\nname = \357\277\275 ok \300\200\n' >"$work/overlong.ini"
expect overlong ":2: byte 0xC0 at column 15 is not UTF-8"
printf '[system]\nname = a\033[31mred\n' >"$work/escape.ini"
expect escape ":2: control character U+001B at column 9: a system file is text"
printf '[system]\nname = a\302\233b\n' >"$work/c1.ini"
expect c1 ":2: control character U+009B at column 9"
printf '[system]\nname = a\rb\n' >"$work/bare_cr.ini"
expect bare_cr ":2: a carriage return at column 9, not at a line's end: lines that end in CR alone"
printf '[system]\nname = abc\342\200\256fed\n' >"$work/bidi.ini"
expect bidi ":2: invisible formatting character U+202E at column 11: a system file is text"
printf '[system]\nname = zero\342\200\213width\n' >"$work/zero_width.ini"
expect zero_width ":2: invisible formatting character U+200B at column 12"
# what shows as nothing is refused as the others are (one definition of
# printable text): the soft hyphen, the Arabic letter mark, the Mongolian
# vowel separator, the interlinear annotation marks, the Hangul filler, a tag
for cp in '\302\255:00AD' '\330\234:061C' '\341\240\216:180E' '\357\277\271:FFF9' '\357\277\272:FFFA' \
          '\357\277\273:FFFB' '\343\205\244:3164' '\363\240\200\201:E0001' '\363\240\201\277:E007F'; do
    bytes=${cp%%:*} code=${cp#*:}
    printf "[system]\nname = ab${bytes}cd\n" >"$work/invisible_$code.ini"
    expect "invisible_$code" ":2: invisible formatting character U+$code at column 10: a system file is text"
done
# the syntax inih would let by
# a case given twice
edit twice_altitude 's/^release_altitudes = .*/release_altitudes = 6500 ft, 3000 ft, 6500 ft/' ":4: [conditions]: release altitudes 1 and 3 are both 6500 ft (1981.2 m): each case would be computed twice; give each once"
edit twice_speed 's/^speeds = .*/speeds = 60 kt, 90 kt, 60 kt/' ":4: [conditions]: speeds 1 and 3 are both 60 kt"
printf '[system]\nname = x\n[load] extra text\nweight = 3 lb\n' >"$work/section_text.ini"
expect section_text ":3: text after the section's name: '[load] extra text'"
printf '[system]\nname = x\n[load]]\n' >"$work/section_bracket.ini"
expect section_bracket ":3: text after the section's name: '[load]]'"
printf '[system]\nname = x\n[lo[ad]\n' >"$work/section_open.ini"
expect section_open ":3: a section's name holds '['"
printf '[system]\nname = x\n[load]\nweight: 3 lb\n' >"$work/colon.ini"
expect colon ":4: 'weight: 3 lb': a key and its value are joined by '=' (key = value), not ':'"
printf '[system] ; the system\nname = x\n' >"$work/section_comment.ini"
"$exe" run "$work/section_comment.ini" >"$work/out" 2>"$work/err"
grep -q "missing required key 'chain'" "$work/err" && { echo "ok   a section line with a comment after it is read"; pass=$((pass + 1)); } ||
    { echo "FAIL section with a comment: $(cat "$work/err")"; fail=$((fail + 1)); }
printf '[system]\rname = x\rchain = static_line\r' >"$work/cr_only.ini"
expect cr_only ":1: a carriage return at column 9, not at a line's end: lines that end in CR alone (old Mac OS)"
# the line limit exact: 65536 characters (a multibyte one is one), not 65537
for n in 65537 65538 100000; do
    awk -v n="$n" 'BEGIN { printf "[system]\nname = "; for (i = 7; i < n; i++) printf "a"; printf "\n" }' >"$work/long_$n.ini"
    expect "long_$n" ":2: line is longer than 65536 characters"
done
awk 'BEGIN { printf "[system]\nname = "; for (i = 7; i < 65536; i++) printf "a"; printf "\n" }' >"$work/long_65536.ini"
"$exe" check "$work/long_65536.ini" >"$work/out" 2>"$work/err"
grep -q ":2: line is longer" "$work/err" && { echo "FAIL a 65536-character line refused"; fail=$((fail + 1)); } ||
    { echo "ok   a line of 65536 characters is read"; pass=$((pass + 1)); }
awk 'BEGIN { printf "[system]\nname = "; for (i = 7; i < 65536; i++) printf "\303\251"; printf "\n" }' >"$work/long_utf8.ini"
"$exe" check "$work/long_utf8.ini" >"$work/out" 2>"$work/err"
grep -q "line is longer" "$work/err" && { echo "FAIL 65536 two-byte characters refused"; fail=$((fail + 1)); } ||
    { echo "ok   a line of 65536 two-byte characters is read"; pass=$((pass + 1)); }
printf '[system]\nname = x\n\357\273\277y = 1\n' >"$work/bom_inside.ini"
expect bom_inside ":3: invisible formatting character U+FEFF at column 1"
utf8=$(printf 'caf\303\251 \316\251 \320\224 \337\277 \342\200\224 \360\237\252\202')  # e-acute, Omega, De, U+07FF, dash, parachute
sed "s/^name = .*/name = T-10, $utf8/" "$base" >"$work/utf8.ini"
if "$exe" check "$work/utf8.ini" >"$work/out" 2>"$work/err" && grep -q "T-10, $utf8; chain" "$work/out"; then
    echo "ok   UTF-8 text accepted"; pass=$((pass + 1))
else
    echo "FAIL UTF-8 text: $(cat "$work/err")"; fail=$((fail + 1))
fi

# More lines than a system file has: refused after the limit, however many
# more follow (2^31 and beyond would overflow inih's count).
yes ';' | head -n 2147483650 | "$exe" run /dev/stdin >"$work/out" 2>"$work/err"
rc=$?
if [ $rc -eq 2 ] && [ ! -s "$work/out" ] && grep -q "^/dev/stdin: more than 1000000 lines: not a system file" "$work/err"; then
    echo "ok   2^31 lines: $(cat "$work/err")"; pass=$((pass + 1))
else
    echo "FAIL 2^31 lines: exit $rc: $(cat "$work/err")"; fail=$((fail + 1))
fi
{ cat "$base"; yes ';' | head -n 999000; } >"$work/long_file.ini"
if "$exe" check "$work/long_file.ini" >/dev/null 2>"$work/err"; then
    echo "ok   a file of 999,026 lines is accepted"; pass=$((pass + 1))
else
    echo "FAIL a long file: $(cat "$work/err")"; fail=$((fail + 1))
fi

# Parsing is linear: 80,000 distinct keys are refused (at the first unknown
# key) as fast as a small file; 80,000 duplicate-free keys in sections of
# the chain's stages are checked without comparing every pair.
{ sed '/^\[static_line\]/,$d' "$base"; echo '[static_line]'; echo 'length = 15 ft'; echo 'mode = bag_on_load';
  i=0; while [ $i -lt 80000 ]; do echo "[s$i]"; i=$((i + 1)); done; } >"$work/many_sections.ini"
expect many_sections ":42: section [s15]: more than 16 sections besides the host's (one per stage of a chain at most)"
awk 'BEGIN { print "[system]\nname = x\nchain = inflation"; for (i = 0; i < 80000; i++) printf "k%d = %d\n", i, i }' >"$work/many_keys.ini"
expect many_keys ":4: [system] unknown key 'k0'"
{ cat "$base"; awk 'BEGIN { for (i = 0; i < 80000; i++) printf "k%d = %d\n", i, i; print "k79999 = again" }'; } >"$work/duplicate_after_80000.ini"
n=$(wc -l <"$base")
expect duplicate_after_80000 ":$((n + 80001)): [static_line] duplicate key 'k79999' (first given at line $((n + 80000)))"
# A host section's unknown key is refused as it is read, not after the rest
# of the file is stored; what a stage's sections store is bounded.
{ sed '/^\[load\]/q' "$base"; awk 'BEGIN { for (i = 0; i < 200000; i++) printf "k%d = %d\n", i, i }'; } >"$work/host_key_early.ini"
expect host_key_early ":9: [load] unknown key 'k0'"
{ cat "$base"; awk 'BEGIN { v = "x"; for (i = 0; i < 12; i++) v = v v; for (i = 0; i < 5000; i++) printf "k%d = %s\n", i, substr(v, 1, 4000) }'; } >"$work/text_bound.ini"
expect text_bound ":4201: the keys and values up to here exceed 16 MiB: not a system file"

# A refusal in another method's create, about a key of [load]: the message
# names that key and points at the line that asked for the computation.
sed -e 's/^drag_area = .*/drag_area = 0 ft^2/' -e 's/^terminal_velocity = .*/terminal_velocity = computed/' \
    "$root/conf/systems/halo.ini" >"$work/free_fall_no_drag.ini"
n=$(grep -n '^terminal_velocity' "$work/free_fall_no_drag.ini" | cut -d: -f1)
expect free_fall_no_drag ":$n: [free_fall] 'terminal_velocity': stage 'free_fall' refused the system: a computed terminal velocity needs a positive [load] 'drag_area' (it is 0)"

# The reefed method's inlet-area curve, point by point (the G-11A's file).
sed 's/^inlet_curve_time = 0, 0.113, 1/inlet_curve_time = 0, 0.5, 0.4/' "$root/conf/systems/g11a.ini" >"$work/curve_time.ini"
expect curve_time ":83: [reefed] 'inlet_curve_time': stage 'reefed' refused the system: point 3 does not rise"
sed 's/^inlet_curve_area = 0, 0.0042580, 1/inlet_curve_area = 0, 0.5, 0.4/' "$root/conf/systems/g11a.ini" >"$work/curve_area.ini"
expect curve_area ":84: [reefed] 'inlet_curve_area': stage 'reefed' refused the system: point 3 does not rise"

echo "bad_input: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
