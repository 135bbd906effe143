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
pass=0
fail=0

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
edit missing_key '/^drag_coefficient/d' ":11: [canopy] missing required key 'drag_coefficient'"
edit missing_section '/^\[static_line\]/,$d' ": missing section [static_line]: the method 'static_line' requires 'length'"
edit no_unit 's/^nominal_diameter = 35 ft/nominal_diameter = 35/' ":13: [canopy] 'nominal_diameter': '35' has no unit; a length needs one"
edit wrong_dimension 's/^nominal_diameter = 35 ft/nominal_diameter = 35 lbf/' ":13: [canopy] 'nominal_diameter': '35 lbf': 'lbf' is not a unit of length"
edit unknown_unit 's/^weight = 250 lb/weight = 250 lbs/' ":9: [load] 'weight': '250 lbs': unknown unit 'lbs'"
edit out_of_range 's/^nominal_diameter = 35 ft/nominal_diameter = -35 ft/' ":13: [canopy] 'nominal_diameter': '-35 ft' is below the minimum 0.01 m"
edit above_range 's/^elongation = 32 %/elongation = 320 %/' ":23: [lines] 'elongation': '320 %' is above the maximum 2"
edit malformed_number 's/^drag_area = 6.0 ft^2/drag_area = 6..0 ft^2/' ":10: [load] 'drag_area': '6..0 ft^2': expected one number followed by a unit"
edit not_a_number 's/^k_factor = 1.3/k_factor = high/' ":15: [canopy] 'k_factor': 'high' is not a number"
edit nan_value 's/^k_factor = 1.3/k_factor = nan/' ":15: [canopy] 'k_factor': 'nan' is not a number"
edit inf_value 's/^k_factor = 1.3/k_factor = inf/' ":15: [canopy] 'k_factor': 'inf' is not a number"
edit overflow 's/^k_factor = 1.3/k_factor = 1e999/' ":15: [canopy] 'k_factor': '1e999' is out of the range of a number"
edit not_whole 's/^count = 30/count = 30.5/' ":20: [lines] 'count': '30.5' is not a whole number"
edit bad_enum 's/^type = extended_skirt/type = extended_skrit/' ":12: [canopy] 'type': 'extended_skrit' is not one of: extended_skirt, flat_circular, hemispherical, ringslot (did you mean 'extended_skirt'?)"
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
edit empty_list_item 's/^speeds = .*/speeds = 60 kt,, 90 kt/' ":7: [conditions] 'speeds': empty item 2 in the list"
edit list_no_unit 's/^speeds = .*/speeds = 60 kt, 90/' ":7: [conditions] 'speeds': '90' has no unit; a speed needs one"
edit empty_value 's/^drag_area = .*/drag_area =/' ":10: [load] 'drag_area': no value given"
edit canopy_heavier 's/^canopy_weight = .*/canopy_weight = 20 lb/' ":16: [canopy] 'canopy_weight': the canopy cannot weigh more than the complete parachute"
edit paired_mismatch 's/^speeds = .*/speeds = 60 kt, 90 kt, 150 kt/; /^speeds = /a combine = paired' ":8: [conditions] 'combine': paired needs as many speeds as release altitudes (3 speeds, 2 altitudes)"
edit bad_combine '/^speeds = /a combine = zip' ":8: [conditions] 'combine': 'zip' is not one of: cross, paired"
edit landing_below_model 's/^height_above_ground = .*/height_above_ground = 30000 ft/' ":6: [conditions] 'height_above_ground': the landing zone would be below"

edit empty_key '1a = 5' ":2: a key is missing before '='"
edit unterminated_section 's/^\[load\]/[load/' ":8: syntax error: expected '[section]', 'key = value' or a comment"
edit long_list "s/^speeds = .*/speeds = $(printf '60 kt, %.0s' $(seq 64))60 kt/" ":7: [conditions] 'speeds': the list has more than 64 items"
edit long_chain "s/^chain = .*/chain = $(printf 'x, %.0s' $(seq 16))x/" ":3: [system] 'chain': 17 stages, more than the 16 a chain may have"
edit underflow 's/^k_factor = 1.3/k_factor = 1e-999/' ":15: [canopy] 'k_factor': '1e-999' is too small to represent"
edit hex_number 's/^k_factor = 1.3/k_factor = 0x10/' ":15: [canopy] 'k_factor': '0x10': unknown unit 'x10'"
edit offset_unit 's/^weight = 250 lb/weight = 250 degC/' ":9: [load] 'weight': '250 degC': 'degC' is not a unit of mass"
edit number_as_unit 's/^weight = 250 lb/weight = 250 2/' ":9: [load] 'weight': '250 2': expected one number followed by a unit"
edit empty_enum 's/^mode = bag_on_load/mode =/' ":26: [static_line] 'mode': no value given"
edit negative_count 's/^count = 30/count = -30/' ":20: [lines] 'count': '-30' is below the minimum 1"
edit bad_boolean 's/^chain = .*/chain = static_line, line_deployment, inflation/; s/^mode = bag_on_load/mode = canopy_first/; $a [line_deployment]\nsnatch_force = maybe' ":28: [line_deployment] 'snatch_force': 'maybe' is not a boolean: expected yes or no"
edit bad_list_item 's/^release_altitudes = .*/release_altitudes = 6500 ft, high/' ":5: [conditions] 'release_altitudes': 'high' is not a number"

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
plugin_case wrong_major "needs plugin ABI 2.0; this host provides 1.0"
plugin_case newer_minor "needs plugin ABI 1.1; this host provides 1.0"
plugin_case size_too_small "smaller than the"
plugin_case no_run "missing mandatory callback 'run'"
plugin_case dup_key "duplicate parameter key 'a'"
plugin_case bad_default "default 50 is outside its range"
plugin_case wrong_id "declares the id 'another_id'"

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
{ printf '[system]\nname = '; head -c 5000 /dev/zero | tr '\0' a; printf '\n'; } >"$work/long_line.ini"
expect long_line ":2: line is longer than 4096 characters"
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

echo "bad_input: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
