#!/usr/bin/env python3
"""Fuzz test of the program's input handling (label "fuzz", both builds).

1. `froude check` over every shipped case, mutated: numbers (zero, negative, huge, tiny, NaN, inf, scaled),
   strings (empty, long, garbage, unterminated), tables (removed, duplicated, renamed, [[array]] <-> [table]),
   arrays (an element dropped or added) and lines (removed, duplicated, swapped, garbage, the file cut short).
2. `froude analyse` over a small finished flume run, its files mutated: CSV rows dropped, duplicated or
   reordered, numbers changed, a file cut short, summary.json and resolved.toml edited; and directed
   mutations with a known answer (half of wall_forces_mean.csv, the end of series.csv, an edited
   resolved.toml, another run's summary.json) that must be refused.

Every input runs under a time limit (a hang fails). Its exit code must be 0 or 2 (never a signal, 1 or 3),
with no sanitizer report; every exit-2 message must name a key path (check) or a file (analyse).
Deterministic: a fixed seed; the counts are fixed (FUZZ_CHECK_INPUTS, FUZZ_ANALYSE_INPUTS), and a total
time budget (--budget, s) stops early with a note, never with a failure.

Usage: fuzz_inputs.py FROUDE CASES_DIR [--budget S] [--check N] [--analyse N] [--seed N] [--keep DIR]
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

SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:")
# A key path: "numerics.dx", "fluid[0].min", "flume.porous.rows", "wall[1].points[0][1]", or a bare table name.
KEY_PATH = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\[\d+\])*(\.[A-Za-z0-9_]+(\[\d+\])*)*: ")
RUN_FILES = ("resolved.toml", "summary.json", "series.csv", "jump_profile.csv", "wall_forces_mean.csv", "--set")

# Guards for `check`: a mutation that asks for a huge particle set is refused by the budget, not built.
GUARDS = ["--set", "numerics.max_particles=60000", "--set", "numerics.max_memory_gb=0.5"]

NUMBERS = ["0", "-1", "-0.0", "1e300", "-1e300", "1e-300", "nan", "inf", "-inf", "1e10", "123456789012345678901234567890",
           "9223372036854775808", "-9223372036854775809", "0x7fffffff", "1_000", "2.5e-9", "true", '"1"', "[1, 2]", "{}"]
STRINGS = ['""', '"' + "x" * 2000 + '"', '"\\u00e9\\u4e2d"', '"no such option"', '"a\\tb"', "'single'", '"unterminated',
           "42", "[\"a\", \"b\"]", '"../../../etc/passwd"', '"' + "\\\\" * 10 + '"']
GARBAGE_LINES = ["= = =", "[", "[[", "]]", "key", "a.b.c.d.e = 1", "x = 1\nx = 2", "\x00\x01\x02", "[numerics]",
                 "[[fluid]]", "[flume]", "[jump]", "dx = 1e-9", "end = 1e9", "\ufeff", "#" * 5000, "k = [[[[[[[[1]]]]]]]]"]


class Failure(Exception):
    pass


def run(cmd, timeout):
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "", "", time.monotonic() - t0
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace"), time.monotonic() - t0


def judge(what, rc, err, allowed, names_ok):
    """Raises Failure for a crash, a hang, a sanitizer report, an unexpected exit code or an unnamed error."""
    if rc is None:
        raise Failure(f"{what}: hang (time limit)")
    if SANITIZER.search(err):
        raise Failure(f"{what}: sanitizer report:\n{err[-3000:]}")
    if rc < 0:
        raise Failure(f"{what}: killed by signal {-rc}:\n{err[-2000:]}")
    if rc not in allowed:
        raise Failure(f"{what}: exit code {rc} (allowed {sorted(allowed)}):\n{err[-2000:]}")
    if rc == 2 and not names_ok(err):
        raise Failure(f"{what}: exit 2 without a key path or file name:\n{err[-2000:]}")


# ---- case mutations -----------------------------------------------------------------------------------

VALUE_LINE = re.compile(r"^(\s*[A-Za-z0-9_\"\.]+\s*=\s*)(.+?)(\s*(#.*)?)$")
NUMBER = re.compile(r"(?<![A-Za-z_\"])[-+]?(\d+\.?\d*([eE][-+]?\d+)?|\.\d+)(?![A-Za-z_\"])")
STRING = re.compile(r'"[^"\n]*"')


def mutate_number(lines, rng):
    spots = [(i, m) for i, l in enumerate(lines) if VALUE_LINE.match(l) for m in NUMBER.finditer(VALUE_LINE.match(l).group(2))]
    if not spots:
        return False
    i, m = rng.choice(spots)
    vm = VALUE_LINE.match(lines[i])
    value = vm.group(2)
    try:
        x = float(m.group(0))
        scaled = [repr(x * f) for f in (2.0, 0.5, 10.0, 0.1, -1.0, 1e6, 1e-6)] + [repr(x + 1e-12), repr(int(x) + 1)]
    except ValueError:
        scaled = []
    new = rng.choice(NUMBERS + scaled)
    lines[i] = vm.group(1) + value[:m.start()] + new + value[m.end():] + vm.group(3)
    return True


def mutate_string(lines, rng):
    spots = [(i, m) for i, l in enumerate(lines) if VALUE_LINE.match(l) for m in STRING.finditer(l)]
    if not spots:
        return False
    i, m = rng.choice(spots)
    lines[i] = lines[i][:m.start()] + rng.choice(STRINGS) + lines[i][m.end():]
    return True


def mutate_table(lines, rng):
    heads = [i for i, l in enumerate(lines) if l.strip().startswith("[")]
    if not heads:
        return False
    i = rng.choice(heads)
    end = next((k for k in heads if k > i), len(lines))
    kind = rng.randrange(5)
    h = lines[i].strip()
    if kind == 0:
        del lines[i:end]  # the whole table
    elif kind == 1:
        lines[end:end] = lines[i:end]  # duplicated
    elif kind == 2:
        lines[i] = h[:-1] + "x]" if not h.startswith("[[") else h[:-2] + "x]]"  # renamed
    elif kind == 3:
        lines[i] = ("[" + h + "]") if not h.startswith("[[") else h[1:-1]  # [table] <-> [[array]]
    else:
        del lines[i]  # the header only: its keys join the table before
    return True


def mutate_array(lines, rng):
    spots = [i for i, l in enumerate(lines) if VALUE_LINE.match(l) and "[" in VALUE_LINE.match(l).group(2)]
    if not spots:
        return False
    i = rng.choice(spots)
    vm = VALUE_LINE.match(lines[i])
    v = vm.group(2)
    kind = rng.randrange(4)
    if kind == 0:
        v = re.sub(r",[^,\[\]]*\]", "]", v, count=1)  # an element dropped
    elif kind == 1:
        v = v.replace("]", ", 0.5]", 1)  # one added
    elif kind == 2:
        v = "[]"
    else:
        v = "[" + v + "]"
    lines[i] = vm.group(1) + v + vm.group(3)
    return True


def mutate_line(lines, rng):
    if not lines:
        return False
    i = rng.randrange(len(lines))
    kind = rng.randrange(5)
    if kind == 0:
        del lines[i]
    elif kind == 1:
        lines.insert(i, lines[i])
    elif kind == 2:
        j = rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    elif kind == 3:
        lines.insert(i, rng.choice(GARBAGE_LINES))
    else:
        cut = rng.randrange(len(lines[i]) + 1)
        del lines[i + 1:]
        lines[i] = lines[i][:cut]
    return True


MUTATORS = [mutate_number, mutate_number, mutate_number, mutate_string, mutate_table, mutate_array, mutate_line]


def mutate_case(text, rng):
    lines = text.split("\n")
    for _ in range(1 + (rng.random() < 0.3)):
        for _ in range(10):
            if rng.choice(MUTATORS)(lines, rng):
                break
    return "\n".join(lines)


def check_names_key(path):
    prefix = f"error in case {path}: "

    def ok(err):
        for line in err.splitlines():
            if line.startswith(prefix):
                rest = line[len(prefix):]
                return bool(KEY_PATH.match(rest)) or rest.startswith(path)  # a key path, or a TOML syntax error's file:line
        return False

    return ok


def coarse_base(froude, case, text, work, timeout):
    """The case as shipped, or coarsened (dx x 2, x 1.5) when it is above the fuzz's particle guard."""
    dx = re.search(r"^(dx\s*=\s*)([0-9.eE+-]+)", text, re.M)
    for factor in (1.0, 1.5, 2.0, 3.0):
        t = text if factor == 1.0 or not dx else text[:dx.start(2)] + repr(float(dx.group(2)) * factor) + text[dx.end(2):]
        path = os.path.join(work, "base_" + os.path.basename(case))
        with open(path, "w") as f:
            f.write(t)
        rc, _, err, _ = run([froude, "check", path] + GUARDS, timeout)
        judge(f"shipped case {case} (dx x {factor})", rc, err, {0, 2}, check_names_key(path))
        if rc == 0:
            return t
    return text


# ---- run-folder mutations ------------------------------------------------------------------------------

def csv_mutate(text, rng):
    lines = text.split("\n")
    body = [i for i in range(1, len(lines)) if lines[i]]
    kind = rng.randrange(7)
    if kind == 0 and body:
        k = rng.randrange(1, max(2, len(body) // 2 + 1))
        for i in sorted(rng.sample(body, min(k, len(body))), reverse=True):
            del lines[i]
    elif kind == 1 and body:
        i = rng.choice(body)
        lines.insert(i, lines[i])
    elif kind == 2 and len(body) > 1:
        i, j = rng.sample(body, 2)
        lines[i], lines[j] = lines[j], lines[i]
    elif kind == 3 and body:
        i = rng.choice(body)
        cells = lines[i].split(",")
        c = rng.randrange(len(cells))
        cells[c] = rng.choice(["nan", "inf", "-1e300", "", "x", "1e999", "0", "--1", cells[c] + "0"])
        lines[i] = ",".join(cells)
    elif kind == 4:
        cut = rng.randrange(len(text) + 1)
        return text[:cut]
    elif kind == 5:
        cells = lines[0].split(",")
        cells[rng.randrange(len(cells))] = "renamed"
        lines[0] = ",".join(cells)
    elif body:
        i = rng.choice(body)
        lines[i] = lines[i] + ",1"
    return "\n".join(lines)


def text_mutate(text, rng):
    kind = rng.randrange(4)
    if kind == 0:
        return text[:rng.randrange(len(text) + 1)]
    if kind == 1:
        nums = list(NUMBER.finditer(text))
        if nums:
            m = rng.choice(nums)
            return text[:m.start()] + rng.choice(NUMBERS) + text[m.end():]
    if kind == 2:
        strs = list(STRING.finditer(text))
        if strs:
            m = rng.choice(strs)
            return text[:m.start()] + rng.choice(STRINGS) + text[m.end():]
    i = rng.randrange(len(text) + 1)
    return text[:i] + rng.choice(GARBAGE_LINES) + text[i:]


def analyse_names_file(err):
    return any(f in err for f in RUN_FILES)


def make_run(froude, cases, out, t_end, timeout):
    """A short run of the quick porous flume (coarse, no frames): the folder analyse reads."""
    rc, _, err, secs = run([froude, "run", os.path.join(cases, "porous_jump_quick.toml"), "--out", out, "--quiet",
                            "--no-frames", "--threads", "1", "--set", "time.end=" + t_end, "--set", "time.average_from=0.004",
                            "--set", "time.series_interval=0.002", "--set", "time.output_interval=" + t_end], timeout)
    if rc != 0:
        raise Failure(f"the flume run for the analyse fuzz failed (exit {rc}):\n{err[-2000:]}")
    return out, secs


def copy_run(src, dst):
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(src, dst)


def read(path):
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        return f.read()


def write(path, text):
    with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(text)


def directed(froude, run_dir, work, timeout):
    """Mutations with a known answer: each must be refused (exit 2) naming the file."""
    other = os.path.join(work, "other")
    results = []

    def expect(label, mutate, file):
        d = os.path.join(work, "directed")
        copy_run(run_dir, d)
        mutate(d)
        rc, _, err, _ = run([froude, "analyse", d], timeout)
        judge(f"analyse, {label}", rc, err, {2}, lambda e: file in e)
        results.append(label)

    def half_wall_forces(d):
        p = os.path.join(d, "wall_forces_mean.csv")
        lines = read(p).split("\n")
        write(p, "\n".join(lines[:1 + (len(lines) - 1) // 2]) + "\n")

    def cut_series(d):
        p = os.path.join(d, "series.csv")
        lines = [l for l in read(p).split("\n") if l]
        write(p, "\n".join(lines[:-2]) + "\n")

    def edit_resolved(d):
        p = os.path.join(d, "resolved.toml")
        write(p, read(p).replace("cfl = ", "cfl = 0.0", 1) if "cfl = " in read(p) else read(p) + "\n# edited\n")

    def half_wall_forces_no_summary(d):
        half_wall_forces(d)
        os.remove(os.path.join(d, "summary.json"))

    def other_summary(d):
        shutil.copy(os.path.join(other, "summary.json"), os.path.join(d, "summary.json"))

    expect("half of wall_forces_mean.csv's rows", half_wall_forces, "wall_forces_mean.csv")
    expect("half of wall_forces_mean.csv's rows, no summary.json", half_wall_forces_no_summary, "wall_forces_mean.csv")
    expect("series.csv's last rows cut", cut_series, "series.csv")
    expect("resolved.toml edited", edit_resolved, "resolved.toml")
    expect("another run's summary.json", other_summary, "summary.json")
    return results


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("froude")
    ap.add_argument("cases")
    ap.add_argument("--budget", type=float, default=90.0)
    ap.add_argument("--check", type=int, default=int(os.environ.get("FUZZ_CHECK_INPUTS", "160")))
    ap.add_argument("--analyse", type=int, default=int(os.environ.get("FUZZ_ANALYSE_INPUTS", "40")))
    ap.add_argument("--seed", type=int, default=18)
    ap.add_argument("--timeout", type=float, default=30.0, help="per input, s")
    ap.add_argument("--keep", help="keep failing inputs in this folder")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    t0 = time.monotonic()
    work = tempfile.mkdtemp(prefix="froude_fuzz_")
    failures, counts, slowest = [], {0: 0, 2: 0}, (0.0, "")
    n_check, n_analyse, done, stopped, run_secs = 0, 0, [], None, 0.0

    def record(label, rc, secs):
        nonlocal slowest
        counts[rc] = counts.get(rc, 0) + 1
        if secs > slowest[0]:
            slowest = (secs, label)

    def fail(msg, text=None, name=None):
        failures.append(msg)
        print("FAIL:", msg[:4000], flush=True)
        if a.keep and text is not None:
            os.makedirs(a.keep, exist_ok=True)
            write(os.path.join(a.keep, name), text)

    try:
        # 1. analyse over a run folder (first: its directed mutations are assertions that always run).
        run_dir, run_secs = make_run(a.froude, a.cases, os.path.join(work, "run"), "0.02", 10 * a.timeout)
        make_run(a.froude, a.cases, os.path.join(work, "other"), "0.01", 10 * a.timeout)  # another run
        rc, out, err, _ = run([a.froude, "analyse", run_dir], a.timeout)
        judge("analyse of the intact run", rc, err, {0}, analyse_names_file)
        if "warning" in err:
            fail(f"analyse of the intact run warns:\n{err}")
        done = directed(a.froude, run_dir, work, a.timeout)
        files = ["series.csv", "jump_profile.csv", "wall_forces_mean.csv", "summary.json", "resolved.toml"]
        for k in range(a.analyse):
            if time.monotonic() - t0 > a.budget * 0.45:
                stopped = f"analyse: stopped at input {k} of {a.analyse} by the time budget"
                break
            d = os.path.join(work, "mut")
            copy_run(run_dir, d)
            name = files[k % len(files)]
            p = os.path.join(d, name)
            text = read(p)
            new = csv_mutate(text, rng) if name.endswith(".csv") else text_mutate(text, rng)
            write(p, new)
            if name != "summary.json" and rng.random() < 0.3:
                os.remove(os.path.join(d, "summary.json"))  # the files' own checks, without the run's record
            rc, _, err, secs = run([a.froude, "analyse", d], a.timeout)
            n_analyse += 1
            try:
                judge(f"analyse input {k} ({name} mutated)", rc, err, {0, 2}, analyse_names_file)
                # resolved.toml is covered by the run's record (its hash): an edit must not pass.
                if rc == 0 and name == "resolved.toml" and new != text and os.path.exists(os.path.join(d, "summary.json")):
                    raise Failure(f"analyse input {k}: an edited resolved.toml was accepted")
                record(f"analyse {k} {name}", rc, secs)
            except Failure as e:
                fail(str(e), new, f"analyse_{k}_{name}")

        # 2. check over the shipped cases, each coarsened first when it is above the particle guard.
        cases = sorted(os.path.join(a.cases, f) for f in os.listdir(a.cases) if f.endswith(".toml"))
        bases = {}
        for k in range(a.check):
            if time.monotonic() - t0 > a.budget:
                stopped = (stopped + "; " if stopped else "") + f"check: stopped at input {k} of {a.check} by the time budget"
                break
            c = cases[k % len(cases)]
            if c not in bases:
                try:
                    bases[c] = coarse_base(a.froude, c, read(c), work, a.timeout)
                except Failure as e:
                    fail(str(e))
                    bases[c] = read(c)
            text = mutate_case(bases[c], rng)
            path = os.path.join(work, f"m{k}_{os.path.basename(c)}")
            write(path, text)
            rc, _, err, secs = run([a.froude, "check", path] + GUARDS, a.timeout)
            try:
                judge(f"check input {k} (from {os.path.basename(c)})", rc, err, {0, 2}, check_names_key(path))
                record(path, rc, secs)
            except Failure as e:
                fail(str(e), text, os.path.basename(path))
            n_check += 1
    except Failure as e:
        fail(str(e))
    finally:
        shutil.rmtree(work, ignore_errors=True)

    total = time.monotonic() - t0
    print(f"fuzz: {n_check} check inputs, {n_analyse} analyse inputs + {len(done)} directed; "
          f"exit 0: {counts.get(0, 0)}, exit 2: {counts.get(2, 0)}; slowest {slowest[0]:.2f} s ({os.path.basename(slowest[1])}); "
          f"the flume run {run_secs:.1f} s; {total:.1f} s in all; {len(failures)} failure(s)")
    if stopped:
        print("note:", stopped)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
