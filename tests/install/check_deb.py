"""The .deb that CPack makes: built with `cpack -G DEB` from the build folder into WORK_DIR, then read back
with dpkg-deb. It must hold the glskin command, the public headers (and no internal one), the libraries,
the CMake package config and the pkg-config file, and declare every Debian package they need. What they
need is worked out here from the package's own files, never from the list in cmake/GlskinInstall.cmake:
the shared libraries its ELF files load (readelf NEEDED -> ldconfig -> dpkg -S), and for the -dev side every
find_dependency / pkg_check_modules of the installed glskinConfig.cmake and every Requires module and -l
library of glskin.pc, each located on this machine and mapped to its package with dpkg -S.

usage: check_deb.py BUILD_DIR WORK_DIR VERSION"""
import glob
import os
import re
import shutil
import subprocess
import sys

build, work, version = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def run(*args, **kw):
    return subprocess.run(args, check=True, capture_output=True, text=True, **kw).stdout


def fail(message):
    sys.exit(f"FAIL: {message}")


run("cpack", "-G", "DEB", "-B", work, "--config", os.path.join(build, "CPackConfig.cmake"))
debs = glob.glob(os.path.join(work, "*.deb"))
if len(debs) != 1:
    fail(f"expected one .deb in {work}, found {debs}")
deb = debs[0]

info = run("dpkg-deb", "--field", deb, "Package", "Version", "Architecture", "Depends")
fields = dict(line.split(": ", 1) for line in info.strip().split("\n"))
arch = run("dpkg", "--print-architecture").strip()
if (fields["Package"], fields["Version"], fields["Architecture"]) != ("glskin", version, arch):
    fail(f"package {fields['Package']} {fields['Version']} {fields['Architecture']}, expected glskin {version} {arch}")
# "a (>= 1), b | c" -> [{"a"}, {"b", "c"}]
depends = [{alt.split()[0] for alt in item.split("|")} for item in fields["Depends"].split(",")]

files = {line.split()[-1].lstrip(".") for line in run("dpkg-deb", "--contents", deb).splitlines()}
prefix = "/usr"
for path in ["/bin/glskin", "/lib/pkgconfig/glskin.pc", "/lib/cmake/glskin/glskinConfig.cmake",
             "/lib/cmake/glskin/glskinConfigVersion.cmake", "/lib/cmake/glskin/glskinTargets.cmake",
             "/lib/libglskin_anim.a", "/lib/libglskin_gltf.a", "/lib/libglskin_skin.a", "/lib/libglskin_gpu.a",
             "/include/glskin/anim/evaluator.hpp", "/include/glskin/gltf/load.hpp", "/include/glskin/skin/lbs.hpp",
             "/include/glskin/anim/blend/blend_evaluator.hpp", "/include/glskin/anim/ik/ik.hpp",
             "/include/glskin/gpu/renderer.hpp"]:
    if prefix + path not in files:
        fail(f"the package lacks {prefix + path}")
for internal in ["app/cli.hpp", "gltf/validate.hpp", "gltf/accessor.hpp", "gpu/id_pass.hpp"]:
    if f"{prefix}/include/glskin/{internal}" in files:
        fail(f"the package ships the internal header {internal}")

root = os.path.join(work, "root")
run("dpkg-deb", "--extract", deb, root)
if not os.access(os.path.join(root, "usr/bin/glskin"), os.X_OK):
    fail("usr/bin/glskin is not executable")


def package_of(path):
    """The Debian package that owns `path` on this machine (dpkg -S), without the :arch suffix."""
    out = subprocess.run(["dpkg", "-S", path], capture_output=True, text=True)
    if out.returncode != 0:
        out = subprocess.run(["dpkg", "-S", os.path.realpath(path)], capture_output=True, text=True)
    if out.returncode != 0:
        fail(f"no package owns {path}")
    return out.stdout.split(":")[0].split(",")[0].strip()


needed = {}  # package -> why

# Run time: every shared library an ELF file of the package loads directly (NEEDED), where the dynamic
# loader finds it for that file (ldd: the file's own architecture).
for dirpath, _, names in os.walk(root):
    for name in names:
        path = os.path.join(dirpath, name)
        if open(path, "rb").read(4) != b"\x7fELF":
            continue
        ldd = run("ldd", path)
        resolved = dict(re.findall(r"^\s*(\S+) => (/\S+)", ldd, re.M))
        resolved.update((os.path.basename(p), p) for p in re.findall(r"^\s*(/\S+) \(", ldd, re.M))  # the loader
        for lib in re.findall(r"\(NEEDED\)\s+Shared library: \[(.+)\]", run("readelf", "-d", path)):
            if lib not in resolved:
                fail(f"{os.path.relpath(path, root)} loads {lib}, which this machine does not have")
            needed.setdefault(package_of(resolved[lib]), f"{os.path.relpath(path, root)} loads {lib}")

# Build time: what the installed package config and pkg-config file look up.
config = open(os.path.join(root, "usr/lib/cmake/glskin/glskinConfig.cmake")).read()
cmake_dirs = ["/usr/lib/*/cmake", "/usr/lib/cmake", "/usr/share/cmake", "/usr/share"]
# CMake's own Find modules: what each looks for.
find_modules = {"ZLIB": "/usr/include/zlib.h", "PkgConfig": shutil.which("pkg-config")}
for name in re.findall(r"^find_dependency\((\w+)", config, re.M):
    if name in find_modules:
        target = find_modules[name]
    else:
        found = [f for d in cmake_dirs for pattern in (f"{name}Config.cmake", f"{name.lower()}-config.cmake")
                 for f in glob.glob(f"{d}/{name}*/{pattern}") + glob.glob(f"{d}/{name}*/*/{pattern}")]
        if not found:
            fail(f"find_dependency({name}): no {name}Config.cmake on this machine")
        target = found[0]
    needed.setdefault(package_of(target), f"glskinConfig.cmake: find_dependency({name})")
pc = open(os.path.join(root, "usr/lib/pkgconfig/glskin.pc")).read()
modules = re.findall(r"pkg_check_modules\(\w+ REQUIRED IMPORTED_TARGET ([\w-]+)\)", config)
modules += re.search(r"^Requires: (.*)$", pc, re.M).group(1).split()
for module in modules:
    pcfile = os.path.join(run("pkg-config", "--variable=pcfiledir", module).strip(), module + ".pc")
    needed.setdefault(package_of(pcfile), f"pkg-config module {module}")
toolchain = {"dl", "m", "pthread", "rt"}  # libc's own: the compiler's C library, not a dependency to name
for lib in re.findall(r"-l(\S+)", re.search(r"^Libs: (.*)$", pc, re.M).group(1)):
    if lib.startswith("glskin_") or lib in toolchain:
        continue
    so = glob.glob(f"/usr/lib/*/lib{lib}.so") + glob.glob(f"/usr/lib/lib{lib}.so")
    if not so:
        fail(f"glskin.pc links -l{lib}: no lib{lib}.so on this machine")
    needed.setdefault(package_of(so[0]), f"glskin.pc: -l{lib}")

# The Python module: where Debian's python3 finds it once the package is installed under /usr, and NumPy,
# which the module imports, among the run-time packages.
modules_py = [f for f in files if re.fullmatch(r"/usr/lib/.*/glskin\.cpython-[^/]*\.so", f)]
if len(modules_py) != 1:
    fail(f"expected one Python module glskin.cpython-*.so under /usr/lib, found {modules_py}")
search = run("/usr/bin/python3", "-c", "import sys; print('\\n'.join(sys.path))").split()
if os.path.dirname(modules_py[0]) not in search:
    fail(f"{modules_py[0]} is not on /usr/bin/python3's path ({', '.join(p for p in search if p.startswith('/usr'))})")
needed.setdefault(package_of(os.path.dirname(run("/usr/bin/python3", "-c", "import numpy; print(numpy.__file__)").strip())),
                  "the Python module imports numpy")

missing = [f"{p} ({why})" for p, why in sorted(needed.items()) if not any(p in alts for alts in depends)]
if missing:
    fail("Depends lacks " + "; ".join(missing) + f"\n  Depends: {fields['Depends']}")
print(f"ok: {os.path.basename(deb)}: {len(files)} entries; Depends covers all {len(needed)} packages its "
      "files need")
