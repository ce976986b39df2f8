"""Includes every header of trax-cc's refused-header table (read from
compiler/driver/RefusedHeaders.cpp, so the test follows the table) from a user file, one
compile each, and checks that each is one fatal error at the user's #include line naming it.
Usage: every_refused_header.py TRAX_CC RefusedHeaders.cpp WORKDIR"""
import os
import re
import subprocess
import sys

trax_cc, table, work = sys.argv[1:4]
source = open(table).read()
body = source[source.index("refusedHeaderReason(std::string_view name)"):]
body = body[:body.index(".Default(")]
names = re.findall(r'"([^"]+)"', body)
assert len(names) > 50, names
os.makedirs(work, exist_ok=True)
failures = 0
for name in names:
    path = os.path.join(work, "uses.cpp")
    with open(path, "w") as f:
        f.write("// user code\n#include <%s>\nvoid trax_main() {}\n" % name)
    run = subprocess.run([trax_cc, "-fsyntax-only", path], capture_output=True, text=True)
    expected = "uses.cpp:2:10: fatal error: <%s> cannot be used in TRaX code: " % name
    errors = run.stderr.count("error:")
    if run.returncode == 0 or expected not in run.stderr or errors != 1:
        failures += 1
        print("FAIL <%s>: exit %d, %d errors\n%s" % (name, run.returncode, errors, run.stderr))
print("%d refused headers checked, %d failures" % (len(names), failures))
sys.exit(1 if failures else 0)
