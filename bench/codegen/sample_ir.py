"""What the sample scripts of bench/codegen share: the samples, and their programs' IR."""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SAMPLES = ["mandelbrot", "spheres", "spheres-many", "cornell", "pathtracer"]


def run(cmd, script, cwd=None):
    """Runs a tool; on failure the calling script stops with its command and stderr."""
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        sys.exit(f"{script}: {' '.join(cmd)} failed:\n{r.stderr}")
    return r.stdout


def program_ir(bindir, name, out, script, debug=False):
    """The sample's linked program as trax-cc -O2 builds it, as LLVM IR text in out."""
    run([f"{bindir}/trax-cc", "-O2"] + (["-g"] if debug else []) +
        ["-emit-llvm", os.path.join(ROOT, "samples", name, name + ".cpp"), "-o", out],
        script)
