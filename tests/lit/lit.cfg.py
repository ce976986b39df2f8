# lit configuration for the TRaX compiler and tool tests.
import os
import lit.formats

config.name = "TRaX"
config.test_format = lit.formats.ShTest(not lit_config.isWindows)
config.suffixes = [".ll", ".s", ".c", ".cpp", ".test", ".txt"]
config.excludes = ["Inputs", "CMakeLists.txt", "lit.cfg.py", "lit.site.cfg.py", "README.txt"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = os.path.join(config.trax_obj_root, "tests", "lit")

# Our tools first, then LLVM's (FileCheck, not, count, llc-19 ...).
config.environment["PATH"] = os.pathsep.join(
    [config.trax_tools_dir, config.llvm_tools_dir, config.environment.get("PATH", "")])
config.substitutions.append(("%trax_lib", config.trax_lib_dir))
config.substitutions.append(("%trax_src", config.trax_src_root))
config.substitutions.append(("%python", config.python_executable))
config.substitutions.append(("%shared", os.path.join(os.path.dirname(config.trax_src_root), "shared")))
if os.path.exists(os.path.join(config.trax_lib_dir, "libTRaX.so")):
    config.available_features.add("trax-backend")
    # A sanitizer build's plugin needs the sanitizer runtime in (uninstrumented) llc; llc's
    # own allocations are not ours to leak-check.
    llc = "llc"
    preload = getattr(config, "trax_sanitizer_preload", "")
    if preload:
        llc = "env LD_PRELOAD='%s' ASAN_OPTIONS=detect_leaks=0 llc" % preload
        config.available_features.add("sanitizer")
    config.substitutions.append(("%llc", "%s -load=%s -mtriple=trax-unknown-elf"
                                 % (llc, os.path.join(config.trax_lib_dir, "libTRaX.so"))))
    # llvm-mca has no -load: preloading the library registers the target (its static
    # constructor), so llvm-mca reports the compiled scheduling model.
    config.substitutions.append(("%mca", "env LD_PRELOAD='%s' ASAN_OPTIONS=detect_leaks=0 "
                                 "llvm-mca -mtriple=trax-unknown-elf -mcpu=trax"
                                 % " ".join(filter(None, [preload, os.path.join(
                                     config.trax_lib_dir, "libTRaX.so")]))))
# The runtime bitcode trax-cc links (trax-llc compiles it for tests that link with trax-ld).
if os.path.exists(os.path.join(config.trax_lib_dir, "trax", "libtrax_rt.bc")):
    config.available_features.add("trax-runtime")
for tool in ["trax-sim", "trax-cc", "trax-as", "trax-objdump", "trax-ld", "trax-llc"]:
    if os.path.exists(os.path.join(config.trax_tools_dir, tool)):
        config.available_features.add(tool)
