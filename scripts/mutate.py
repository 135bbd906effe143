#!/usr/bin/env python3
"""Mutation testing of chuteperf: does the test suite notice a bug?

Plants seeded single-token bugs, one at a time, in a copy of the source
tree (sdk/src, plugins, host): a relational operator swapped (< <= > >= ==
!=), an arithmetic one (+ - * /), a logical one (&& ||), a numeric constant
changed (0 and 1 swapped, other whole numbers + 1, reals x 1.5).  Two
kinds of site are skipped as the same program by construction: the start
and growth factor of a growing array (cap ? 2 * cap : 32), and a mutant
its line's comment names, with the reason ("mutate: '<' -> '<=' is the same
program: <why>"; grep the tree for "mutate: '" to review them).  Each mutant is built incrementally and the tests run (all but
valgrind, the fuzzers and the install test); a mutant is killed when a test
fails, survives when all pass, and is left out when it does not compile.

With --coverage (the quick way), a coverage build (gcc --coverage, -O0)
first runs each test alone and records which tests execute each line; a
mutant is then tested by the tests that execute its line only (the others
cannot see it: they never reach it), one on a line no test executes
survives without a build ("not executed"), and one on a line gcov counts
no code on (a table, a declaration) gets every test.  Coverage can only
miss a test (a process killed by a signal writes no counts), never add
one, so the quick way can only lose kills; --recheck LOG then re-tests a
run's survivors with every test.
The copy is built with gcc and the sanitizers (ASan, UBSan, LSan), as the
suite's sanitizer build runs, so a mutant that overruns a buffer or leaks
is caught as it would be there.
Prints every mutant, the kill rate and the survivors with file:line.

    sh scripts/mutate.sh [--seed S] [--count N] [--keep] [--plain] [--coverage]
    sh scripts/mutate.sh --seed S --count N [--plain] --recheck LOG

--recheck re-tests, with today's tests (every one of them), only the
mutants an earlier run of the same seed and count over the same sources
(sdk/src, plugins, host unchanged: the script refuses otherwise) left
alive, and prints the run's score with them: for tests written after a
run, and for the survivors of a --coverage run.

Run by hand (an hour for 150 mutants on 2 cores), not in CI.
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOTS = ("sdk/src", "plugins", "host")

RELATIONAL = {"<": ["<=", ">"], "<=": ["<", ">="], ">": [">=", "<"], ">=": [">", "<="],
              "==": ["!="], "!=": ["=="]}
ARITHMETIC = {"+": ["-"], "-": ["+"], "*": ["/"], "/": ["*"]}
LOGICAL = {"&&": ["||"], "||": ["&&"]}

# A binary operator, written with a blank on each side as the project's
# style does (so unary minus, pointer stars and casts are never taken).
OPERATOR = re.compile(r"(?<= )(<=|>=|==|!=|&&|\|\||<|>|\+|-|\*|/)(?= )")
NUMBER = re.compile(r"(?<![\w.])(\d+\.\d*(?:[eE][+-]?\d+)?|\d*\.\d+(?:[eE][+-]?\d+)?|"
                    r"\d+[eE][+-]?\d+|\d+)(?![\w.])")


def code_only(line, in_comment):
    """The line with comments and string and character literals blanked
    (same length, so columns stay), and whether a comment stays open."""
    out = []
    i = 0
    while i < len(line):
        if in_comment:
            end = line.find("*/", i)
            if end < 0:
                out.append(" " * (len(line) - i))
                return "".join(out), True
            out.append(" " * (end + 2 - i))
            i = end + 2
            in_comment = False
            continue
        c = line[i]
        if line.startswith("/*", i):
            in_comment = True
            continue
        if line.startswith("//", i):
            out.append(" " * (len(line) - i))
            break
        if c in "\"'":
            j = i + 1
            while j < len(line) and line[j] != c:
                j += 2 if line[j] == "\\" else 1
            out.append(" " * (min(j + 1, len(line)) - i))
            i = j + 1
            continue
        out.append(c)
        i += 1
    return "".join(out), in_comment


def sites(root):
    """Every (file, line number, column, token, replacement) of the tree."""
    found = []
    for top in ROOTS:
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith(".c"):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                in_comment = False
                with open(path, encoding="utf-8") as f:
                    for n, line in enumerate(f, 1):
                        code, in_comment = code_only(line.rstrip("\n"), in_comment)
                        if code.lstrip().startswith("#include"):
                            continue
                        # A mutant the line's comment names as the same
                        # program, with its reason ("mutate: '<' -> '<=' is
                        # the same program: <why>"), is left out; grep the
                        # tree for "mutate: '" to read them all.
                        same = set()
                        for note in re.findall(r"mutate: ((?:'[^']+' -> '[^']+'(?:, )?)+) is the same program:", line):
                            same.update(re.findall(r"'([^']+)' -> '([^']+)'", note))
                        for m in OPERATOR.finditer(code):
                            tok = m.group(1)
                            for table in (RELATIONAL, ARITHMETIC, LOGICAL):
                                for rep in table.get(tok, []):
                                    if (tok, rep) not in same:
                                        found.append((rel, n, m.start(1), tok, rep))
                        for m in NUMBER.finditer(code):
                            tok = m.group(1)
                            # The size of an array in its declaration (char
                            # msg[512], struct pollfd pf[2], char a[8], b[72])
                            # is left alone:
                            # one element more is the same program.
                            before = code[:m.start(1)].rstrip()
                            after = code[m.end(1):].lstrip()
                            if before.endswith("[") and after.startswith("]") and \
                                    re.match(r"\s*(static\s+)?(const\s+)?(unsigned\s+|struct\s+)?\w+\s+"
                                             r"(\**\w+\s*\[[^\]]*\]\s*,\s*)*\**\w+\s*\[$", before):
                                continue
                            # The start and growth factor of an array that
                            # grows (cap ? 2 * cap : 32) only change how
                            # often it is reallocated.
                            if re.search(r"\?\s*2\s*\*\s*[\w>.-]+\s*:\s*\d+\s*[;}]", code) and \
                                    after[:1] in ("*", ";", "}"):
                                continue
                            # 0 and 1 swap (flags, first elements, empty
                            # results), other whole numbers grow by one,
                            # reals by half.
                            if "." in tok or "e" in tok.lower():
                                value = float(tok)
                                rep = repr(value * 1.5) if value != 0 else "1.0"
                            else:
                                rep = {"0": "1", "1": "0"}.get(tok, str(int(tok) + 1))
                            if (tok, rep) not in same:
                                found.append((rel, n, m.start(1), tok, rep))
    return found


def run(cmd, cwd, timeout):
    try:
        return subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, timeout=timeout).returncode
    except subprocess.TimeoutExpired:
        return -1


def coverage_map(work, tests):
    """Which tests execute each line: {(rel, line): set(test)}, the lines
    gcov counts code on (executable), and the tests that failed in the
    coverage build (they are run for every mutant)."""
    import glob
    import json
    cov = os.path.join(work, "build-cov")
    if run(["cmake", "-S", work, "-B", cov, "-DCHUTEPERF_WERROR=OFF",
            "-DCHUTEPERF_SANITIZE=OFF", "-DCMAKE_BUILD_TYPE=Debug",
            "-DCMAKE_C_FLAGS=--coverage -fprofile-update=atomic"], work, 600) != 0 or \
            run(["cmake", "--build", cov, "-j2"], work, 3600) != 0:
        sys.exit("mutate: the coverage build failed")
    # the tests run the program as another user too: the folders of its
    # counts must be writable by it (those alone: the program refuses a unit
    # database or a plugin others can write)
    for d in sorted({os.path.dirname(g) for g in
                     glob.glob(os.path.join(cov, "**", "*.gcno"), recursive=True)}):
        os.chmod(d, 0o777)
    covered, executable, always = {}, set(), set()
    for t in tests:
        for g in glob.glob(os.path.join(cov, "**", "*.gcda"), recursive=True):
            os.unlink(g)
        if run(["ctest", "-R", "^" + re.escape(t) + "$", "--timeout", "900"], cov, 1800) != 0:
            always.add(t)
        for g in glob.glob(os.path.join(cov, "**", "*.gcda"), recursive=True):
            out = subprocess.run(["gcov", "-j", "-t", g], cwd=os.path.dirname(g),
                                 capture_output=True, text=True).stdout
            try:
                doc = json.loads(out)
            except ValueError:
                continue
            for f in doc.get("files", []):
                rel = os.path.relpath(os.path.realpath(f["file"]), os.path.realpath(work))
                if rel.startswith(".."):
                    continue
                for ln in f["lines"]:
                    key = (rel, ln["line_number"])
                    executable.add(key)
                    if ln["count"] > 0:
                        covered.setdefault(key, set()).add(t)
        print(f"mutate: coverage of {t}{' (failed: run for every mutant)' if t in always else ''}",
              flush=True)
    return covered, executable, always


def sources_digest(root):
    """A digest of the files mutants are planted in: a rechecked run must
    have the same."""
    import hashlib
    h = hashlib.sha256()
    for top in ROOTS:
        for dirpath, dirs, files in sorted(os.walk(os.path.join(root, top))):
            dirs.sort()
            for name in sorted(files):
                if name.endswith((".c", ".h")):
                    path = os.path.join(dirpath, name)
                    h.update(os.path.relpath(path, root).encode())
                    with open(path, "rb") as f:
                        h.update(f.read())
    return h.hexdigest()


def read_log(path, seed, count):
    """What an earlier run printed: its verdicts by mutant number."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"^mutate: seed (\d+),", text, re.M)
    if not m or int(m.group(1)) != seed:
        sys.exit(f"mutate: --recheck: {path} is not a run of seed {seed}")
    d = re.search(r"^mutate: sources ([0-9a-f]+)", text, re.M)
    if not d:
        sys.exit(f"mutate: --recheck: {path} does not say which sources it ran on")
    verdicts = {int(k): v for k, v in re.findall(r"^\[\s*(\d+)\] (\S+)", text, re.M)}
    if sorted(verdicts) != list(range(1, count + 1)):
        sys.exit(f"mutate: --recheck: {path} is not a complete run of {count} mutants")
    return {"digest": d.group(1),
            "survived": {k for k, v in verdicts.items() if v == "SURVIVED"},
            "killed": sum(1 for v in verdicts.values() if v == "killed"),
            "broken": sum(1 for v in verdicts.values() if v == "no-compile")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=150, help="mutants to try")
    ap.add_argument("--keep", action="store_true", help="keep the work tree")
    ap.add_argument("--plain", action="store_true",
                    help="build without the sanitizers (about 3 times faster; a mutant "
                         "only a sanitizer would catch then survives)")
    ap.add_argument("--coverage", action="store_true",
                    help="test each mutant by the tests that execute its line only (a "
                         "coverage build first); survivors are worth a --recheck")
    ap.add_argument("--recheck", metavar="LOG",
                    help="re-test only the survivors of an earlier run's output LOG "
                         "(same seed, count and sources)")
    args = ap.parse_args()
    earlier = None
    if args.recheck:
        earlier = read_log(args.recheck, args.seed, args.count)
    repo = subprocess.run(["git", "rev-parse", "--show-toplevel"], capture_output=True,
                          text=True, check=True).stdout.strip()
    work = tempfile.mkdtemp(prefix="chuteperf-mutate-")
    os.chmod(work, 0o755)  # as a checkout is: the tests run the program as another user too
    # The working tree as it is, tracked files only.
    files = subprocess.run(["git", "ls-files", "-z"], cwd=repo, capture_output=True,
                           check=True).stdout.decode().split("\0")
    for rel in filter(None, files):
        dst = os.path.join(work, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copy2(os.path.join(repo, rel), dst)
    build = os.path.join(work, "build")
    print(f"mutate: seed {args.seed}, work tree {work}", flush=True)
    print(f"mutate: sources {sources_digest(work)}", flush=True)
    # -Werror off: a mutant that only draws a warning still counts as one.
    # AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer (gcc,
    # optimised): a bug that overruns a buffer or leaks is a bug the suite
    # catches in its sanitizer build.
    os.environ["ASAN_OPTIONS"] = "detect_leaks=1"
    os.environ["LSAN_OPTIONS"] = "suppressions=" + os.path.join(work, "tests/fuzz/lsan.supp")
    sanitize = "OFF" if args.plain else "ON"
    print(f"mutate: sanitizers {sanitize}", flush=True)
    if run(["cmake", "-S", work, "-B", build, "-DCHUTEPERF_WERROR=OFF",
            f"-DCHUTEPERF_SANITIZE={sanitize}", "-DCMAKE_BUILD_TYPE=RelWithDebInfo"],
           work, 600) != 0 or \
            run(["cmake", "--build", build, "-j2"], work, 1800) != 0:
        sys.exit("mutate: the unmutated tree does not build")
    # Two passes: the quick tests first (most mutants die there), then, for
    # a mutant they leave alive, the slow ones; a mutant is killed when
    # either fails.
    slow = "montecarlo|simulate$|simulate_fidelity"
    quick = ["ctest", "-E", "memcheck|fuzz_|install|" + slow, "-j2", "--timeout", "300",
             "--stop-on-failure"]
    slow_tests = ["ctest", "-R", slow, "-E", "memcheck|fuzz_|install", "-j2", "--timeout",
                  "300", "--stop-on-failure"]
    tests = quick
    if run(quick, build, 1800) != 0 or run(slow_tests, build, 1800) != 0:
        sys.exit("mutate: the unmutated tree fails its tests")
    covered = executable = always = None
    if args.coverage and not args.recheck:
        listing = subprocess.run(["ctest", "-N"], cwd=build, capture_output=True,
                                 text=True).stdout
        names = [m for m in re.findall(r"Test\s+#\d+: (\S+)", listing)
                 if not re.search(r"memcheck|fuzz_|install", m)]
        covered, executable, always = coverage_map(work, names)
        print(f"mutate: coverage: {len(executable)} lines with code, "
              f"{len(covered)} executed by some test", flush=True)
    candidates = sites(work)
    rng = random.Random(args.seed)
    rng.shuffle(candidates)
    killed, survived, broken = [], [], 0
    start = time.time()
    if earlier:
        fingerprint = sources_digest(work)
        if fingerprint != earlier["digest"]:
            sys.exit("mutate: --recheck: sdk/src, plugins or host changed since the run "
                     f"({earlier['digest'][:12]} then, {fingerprint[:12]} now)")
    for k, (rel, n, col, tok, rep) in enumerate(candidates[:args.count], 1):
        if earlier and k not in earlier["survived"]:
            continue
        path = os.path.join(work, rel)
        with open(path, encoding="utf-8") as f:
            original = f.read()
        lines = original.split("\n")
        line = lines[n - 1]
        lines[n - 1] = line[:col] + rep + line[col + len(tok):]
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines))
        where = f"{rel}:{n}: '{tok}' -> '{rep}': {line.strip()[:70]}"
        chosen = None  # None: every test
        if covered is not None and (rel, n) in executable:
            chosen = sorted(covered.get((rel, n), set()) | always)
        if run(["cmake", "--build", build, "-j2"], work, 900) != 0:
            broken += 1
            verdict = "no-compile"
        elif chosen == []:
            survived.append(where + " (not executed by any test)")
            verdict = "SURVIVED"
        elif chosen is not None and run(["ctest", "-R", "^(" + "|".join(map(re.escape, chosen)) +
                                         ")$", "-j2", "--timeout", "300", "--stop-on-failure"],
                                        build, 3600) != 0:
            killed.append(where)
            verdict = "killed"
        elif chosen is None and (run(tests, build, 1800) != 0 or
                                 run(slow_tests, build, 1800) != 0):
            killed.append(where)
            verdict = "killed"
        else:
            survived.append(where)
            verdict = "SURVIVED"
        with open(path, "w", encoding="utf-8") as f:
            f.write(original)
        shown = where if chosen is None or verdict == "no-compile" else \
            f"{where} [no test executes it]" if not chosen else \
            f"{where} [{len(chosen)} test{'s' if len(chosen) != 1 else ''}]"
        print(f"[{k:3d}] {verdict:10s} {shown}", flush=True)
    run(["cmake", "--build", build, "-j2"], work, 900)
    if earlier:
        print(f"mutate: --recheck of {args.recheck}: {len(killed)} of its "
              f"{len(earlier['survived'])} survivors now killed")
        killed = [None] * (earlier["killed"] + len(killed))
        broken = earlier["broken"]
    total = len(killed) + len(survived)
    print(f"\nmutate: seed {args.seed}: {total} compiling mutants ({broken} did not compile), "
          f"{len(killed)} killed, {len(survived)} survived: kill rate "
          f"{100.0 * len(killed) / total if total else 0:.1f} % "
          f"({time.time() - start:.0f} s)")
    # the score of each folder mutants were planted in
    if not earlier:
        for top in ROOTS:
            k = sum(1 for w in killed if w and w.startswith(top + "/"))
            v = sum(1 for w in survived if w.startswith(top + "/"))
            if k + v:
                print(f"mutate: seed {args.seed}: {top}: {k + v} compiling mutants, {k} killed, "
                      f"{v} survived: {100.0 * k / (k + v):.1f} %")
    for s in survived:
        print(f"  survivor {s}")
    if not args.keep:
        shutil.rmtree(work)
    sys.exit(0)


if __name__ == "__main__":
    main()
