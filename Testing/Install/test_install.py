# SPDX-License-Identifier: GPL-3.0-or-later
"""`cmake --install` to a fresh prefix, then what a user does with it: `import mgm` in
/usr/bin/python3 with only the prefix on PYTHONPATH, and LoadPlugin in pvpython from the
prefix.   python3 test_install.py <build directory> <scratch directory>"""
import os
import shutil
import subprocess
import sys

build, scratch = sys.argv[1], sys.argv[2]
prefix = os.path.join(scratch, "mgm-install")
shutil.rmtree(prefix, ignore_errors=True)
subprocess.run(["cmake", "--install", build, "--prefix", prefix], check=True, stdout=subprocess.DEVNULL)
site = os.path.join(prefix, "lib", "python%d.%d" % sys.version_info[:2], "site-packages")
env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
env["PYTHONPATH"] = site
out = subprocess.run(["/usr/bin/python3", "-c", "import mgm; print(mgm.vtkMGMTear().GetClassName())"],
                     env=env, cwd=scratch, capture_output=True, text=True)
assert out.returncode == 0 and "vtkMGMTear" in out.stdout, out.stdout + out.stderr
plugin = os.path.join(prefix, "lib", "paraview-plugins", "MGMPlugin", "MGMPlugin.so")
script = os.path.join(scratch, "load_installed_plugin.py")
with open(script, "w") as f:
    f.write("from paraview.simple import LoadPlugin\n"
            "LoadPlugin(%r, remote=False, ns=globals())\n"
            "print('proxies', all(n in globals() for n in ('MGMFlood', 'MGMFilter', 'MGMMotionMap', 'MGMTear')))\n"
            % plugin)
out = subprocess.run(["pvpython", script], env=env, cwd=scratch, capture_output=True, text=True)
assert out.returncode == 0 and "proxies True" in out.stdout, out.stdout + out.stderr
print("installed to %s: import mgm and LoadPlugin work from there" % prefix)
