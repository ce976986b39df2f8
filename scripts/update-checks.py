#!/usr/bin/env python3
"""Regenerates the FileCheck lines of TRaX lit tests from the output of the tools they run.

Like LLVM's update_llc_test_checks.py / update_mc_test_checks.py (not shipped by Debian):

  scripts/update-checks.py [--build DIR] tests/lit/CodeGen/foo.ll tests/lit/MC/TRaX/bar.s

For each `RUN: <command> | FileCheck %s [--check-prefix=P]` line of a test, the command is run
(with the lit substitutions %s, %t, %llc, %trax_src, %python and the tools of DIR/bin first on
PATH) and the old check lines of that prefix are replaced:

- `.ll` tests (llc output): per function, `; P-LABEL: name:` after its `define` line, then
  `; P-NEXT:` for each instruction, data word, label and `# %bb.N:` line of its body
  (directives such as `.p2align`/`.cfi_*` are left out; the line after an omitted one is a
  plain `P:`). A prefix whose output is not assembly (trax-objdump, trax-sim) keeps its
  hand-written checks.
- `.s` tests (assembler output with `-show-encoding`): one `# P: <instruction> # encoding: ...`
  under each source instruction when the counts match, else one block at the end of the file.
- anything else: the whole output as `P:` / `P-NEXT:` lines at the end of the file (a plain
  `P:` after each blank output line).

Run it after a deliberate output change and review the diff: it records what the tools do,
it cannot know what they should do.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHECK_SUFFIXES = r"(?:-NEXT|-LABEL|-SAME|-EMPTY|-NOT|-DAG|-COUNT-\d+)?"


def comment_prefix(path):
    return ";" if path.endswith(".ll") else "#"


def run_lines(lines):
    """Joins RUN: lines continued with a trailing backslash."""
    runs, current = [], ""
    for line in lines:
        m = re.search(r"RUN:\s?(.*)$", line)
        if not m:
            continue
        text = m.group(1).rstrip()
        if text.endswith("\\"):
            current += text[:-1] + " "
            continue
        runs.append(current + text)
        current = ""
    return runs


def prefixes_of(filecheck_args):
    prefixes = []
    args = shlex.split(filecheck_args)
    for i, arg in enumerate(args):
        for opt in ("--check-prefix", "-check-prefix", "--check-prefixes", "-check-prefixes"):
            if arg.startswith(opt + "="):
                prefixes += arg.split("=", 1)[1].split(",")
            elif arg == opt and i + 1 < len(args):
                prefixes += args[i + 1].split(",")
    return prefixes or ["CHECK"]


def substitute(command, test, build, tmp):
    lib = os.path.join(build, "lib")
    subs = [
        ("%llc", "llc -load=%s -mtriple=trax-unknown-elf" % os.path.join(lib, "libTRaX.so")),
        ("%trax_src", ROOT),
        ("%trax_lib", lib),
        ("%python", sys.executable),
        ("%shared", os.path.join(os.path.dirname(ROOT), "shared")),
        ("%s", test),
        ("%S", os.path.dirname(test)),
        ("%t", tmp),
    ]
    for key, value in subs:
        command = command.replace(key, value)
    return command


def run_tool(command, build):
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([os.path.join(build, "bin"), "/usr/lib/llvm-19/bin", env["PATH"]])
    result = subprocess.run(command, shell=True, env=env, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("update-checks: `%s` failed (exit %d):\n%s" % (command, result.returncode, result.stderr))
    return result.stdout.splitlines()


SCRATCH = "\x00scratch\x00"


def escape(text):
    """FileCheck treats {{ and [[ specially; everything else is literal."""
    text = text.replace("{{", "{{[{][{]}}").replace("[[", "{{\\[\\[}}")
    text = re.sub(r"\S*" + SCRATCH + r"\S*", "{{.*}}", text)
    return re.sub(r"\s+", " ", text.strip())


def is_check_line(line, prefixes, cp):
    pattern = r"^\s*%s+\s*(?:%s)%s:" % (re.escape(cp), "|".join(map(re.escape, prefixes)), CHECK_SUFFIXES)
    return re.match(pattern, line) is not None


def function_bodies(output):
    """Maps function name -> list of (kept line, whether a line was dropped before it)."""
    bodies, name, body, dropped = {}, None, [], False
    for raw in output:
        line = raw.rstrip()
        label = re.match(r"^([A-Za-z_$.][\w$.]*):", line)
        if label and not label.group(1).startswith(".L"):
            name, body, dropped = label.group(1), [], False
            bodies[name] = body
            continue
        if name is None:
            continue
        stripped = line.strip()
        if re.match(r"^\.Lfunc_end\d+:", stripped) or stripped.startswith(".size"):
            name = None
            continue
        # Data in a function's body is code (llvm.trap's all-zero word: `.long 0`).
        keep = (re.match(r"^\.L[\w$.]+:", stripped) or re.match(r"^#\s*%bb\.\d+:", stripped)
                or re.match(r"^\.(long|word|half|short|byte)\s", stripped)
                or (stripped and not stripped.startswith(".") and not stripped.startswith("#")))
        if keep:
            body.append((stripped, dropped))
            dropped = False
        else:
            dropped = True
    return bodies


def update_ll(lines, output, prefix):
    bodies = function_bodies(output)
    result = []
    for line in lines:
        result.append(line)
        m = re.match(r"^define\b.*@(\"[^\"]+\"|[\w$.]+)\s*\(", line)
        if m and m.group(1).strip('"') in bodies:
            name = m.group(1).strip('"')
            result.append("; %s-LABEL: %s:" % (prefix, name))
            for text, dropped in bodies[name]:
                result.append("; %s%s: %s" % (prefix, "" if dropped else "-NEXT", escape(text)))
    return result


def is_source_instruction(line):
    code = re.split(r"#|//", line, 1)[0].strip()
    if not code or code.startswith(".") or re.match(r"^[\w$.]+:$", code):
        return False
    return "RUN:" not in line


def update_s(lines, output, prefix):
    encoded = [escape(l) for l in output if "encoding:" in l]
    sources = [i for i, l in enumerate(lines) if is_source_instruction(l)]
    if encoded and len(encoded) == len(sources):
        result, next_check = [], 0
        for i, line in enumerate(lines):
            result.append(line)
            if next_check < len(sources) and sources[next_check] == i:
                result.append("# %s: %s" % (prefix, encoded[next_check]))
                next_check += 1
        return result
    return update_block(lines, output, prefix, "#")


def update_block(lines, output, prefix, cp):
    result = list(lines)
    while result and not result[-1].strip():
        result.pop()
    result.append("")
    plain = True  # the first line, and any after a skipped blank one, is a plain check
    for line in output:
        if not line.strip():
            plain = True
            continue
        result.append("%s %s%s: %s" % (cp, prefix, "" if plain else "-NEXT", escape(line)))
        plain = False
    return result


def update_test(test, build):
    test = os.path.abspath(test)
    with open(test) as f:
        lines = f.read().splitlines()
    cp = comment_prefix(test)
    changed = False
    # RUN lines run in order in one scratch directory: the ones without `FileCheck %s`
    # prepare files (%t.o ...) for the later ones.
    with tempfile.TemporaryDirectory() as tmp:
        scratch = os.path.join(tmp, "t")
        for run in run_lines(lines):
            stages = [s.strip() for s in run.split("|")]
            fc = [i for i, s in enumerate(stages) if s.startswith("FileCheck") and "%s" in s]
            if not fc:
                if not run.strip().startswith("not "):
                    run_tool(substitute(run, test, build, scratch), build)
                continue
            prefixes = prefixes_of(stages[fc[0]][len("FileCheck"):].replace("%s", ""))
            command = " | ".join(stages[:fc[0]])
            output = run_tool(substitute(command, test, build, scratch), build)
            # Scratch file names differ from run to run (and from lit's %t).
            output = [l.replace(scratch, SCRATCH).replace(test, SCRATCH) for l in output]
            if test.endswith(".ll") and not function_bodies(output):
                # Not llc's assembly (an objdump or a simulator run of the test): its
                # hand-written checks stay.
                print("update-checks: %s: %s: not assembly output, checks left as they are"
                      % (test, prefixes[0]), file=sys.stderr)
                continue
            lines = [l for l in lines if not is_check_line(l, prefixes, cp)]
            if test.endswith(".ll"):
                lines = update_ll(lines, output, prefixes[0])
            elif test.endswith(".s"):
                lines = update_s(lines, output, prefixes[0])
            else:
                lines = update_block(lines, output, prefixes[0], cp)
            changed = True
    if not changed:
        print("update-checks: %s: no `RUN: ... | FileCheck %%s` line" % test, file=sys.stderr)
        return False
    with open(test, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("update-checks: updated %s" % test)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("tests", nargs="+")
    parser.add_argument("--build", default=os.environ.get("TRAX_BUILD_DIR", os.path.join(ROOT, "build")),
                        help="build directory whose bin/ and lib/ hold the tools (default: build)")
    args = parser.parse_args()
    ok = all([update_test(t, os.path.abspath(args.build)) for t in args.tests])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
