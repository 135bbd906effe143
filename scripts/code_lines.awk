# Lines of code of a C file: a line counts when something other than white
# space is left on it once comments are removed (block comments across
# lines, line comments; comment markers inside string and character
# literals ignored), so blank lines and comment-only lines do not.  A line
# of code with a comment beside it counts, as cloc counts it.
#
# usage: awk -f scripts/code_lines.awk FILE   (prints the count)
{
    line = $0; out = ""; i = 1; n = length(line)
    while (i <= n) {
        c = substr(line, i, 1); c2 = substr(line, i, 2)
        if (incomment) {
            if (c2 == "*/") { incomment = 0; i += 2 } else i++
            continue
        }
        if (instr) {
            out = out c
            if (c == "\\") { out = out substr(line, i + 1, 1); i += 2; continue }
            if (c == q) instr = 0
            i++; continue
        }
        if (c2 == "/*") { incomment = 1; i += 2; continue }
        if (c2 == "//") break
        if (c == "\"" || c == "'") { instr = 1; q = c }
        out = out c; i++
    }
    instr = 0
    if (out ~ /[^ \t\r]/) code++
}
END { print code + 0 }
