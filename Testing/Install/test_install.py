# SPDX-License-Identifier: GPL-3.0-or-later
"""`cmake --install` to a fresh prefix, then what a user does with it: `import mgm` in
/usr/bin/python3 with only the prefix on PYTHONPATH; LoadPlugin in pvpython from the
prefix, and the plugin loaded at start-up through PV_PLUGIN_PATH; a project of its own
built against the install with find_package(MGM) (Testing/Install/consumer).
    python3 test_install.py <build directory> <scratch directory>"""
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

# PV_PLUGIN_PATH: the plugin loads at start-up, no LoadPlugin; and the configuration file lists it
with open(script, "w") as f:
    f.write("from paraview.simple import *\nflood = MGMFlood()\nprint('started with', flood.GetXMLLabel())\n")
started = dict(env, PV_PLUGIN_PATH=os.path.dirname(plugin))
out = subprocess.run(["pvpython", script], env=started, cwd=scratch, capture_output=True, text=True)
assert out.returncode == 0 and "started with MGM Flood" in out.stdout, out.stdout + out.stderr
config = open(os.path.join(prefix, "lib", "paraview-plugins", "MGM.plugins.xml")).read()
assert 'name="MGMPlugin" auto_load="1"' in config, config

# find_package(MGM) from another project
consumer = os.path.join(scratch, "consumer-build")
shutil.rmtree(consumer, ignore_errors=True)
source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "consumer")
for command in (["cmake", "-S", source, "-B", consumer, "-G", "Ninja", "-DCMAKE_PREFIX_PATH=" + prefix,
                 "-DCMAKE_BUILD_TYPE=Release"], ["cmake", "--build", consumer]):
    out = subprocess.run(command, capture_output=True, text=True)
    assert out.returncode == 0, " ".join(command) + "\n" + out.stdout + out.stderr
out = subprocess.run([os.path.join(consumer, "mgm_consumer")], capture_output=True, text=True, env=env)
assert out.returncode == 0 and "consumer: flooded 4 vertices" in out.stdout, out.stdout + out.stderr
# a prefix that cannot be written: one message naming it, what to do, and nothing installed
not_a_directory = os.path.join(scratch, "a-file")
open(not_a_directory, "w").close()
read_only = os.path.join(scratch, "read-only")
shutil.rmtree(read_only, ignore_errors=True)
os.makedirs(read_only)
os.chmod(read_only, 0o555)
# as root a mode protects nothing: the install runs without root's power to override file
# modes, like any other user (still root, so a build tree in a private directory stays readable)
as_user = ["setpriv", "--bounding-set=-dac_override,-dac_read_search", "--"] if os.geteuid() == 0 else []
for denied, command_prefix in ((os.path.join(not_a_directory, "prefix"), []), (os.path.join(read_only, "prefix"), as_user)):
    out = subprocess.run(command_prefix + ["cmake", "--install", build, "--prefix", denied], capture_output=True,
                         text=True, cwd=scratch)
    message = " ".join((out.stdout + out.stderr).split())
    assert out.returncode != 0 and "MGM: cannot install to '%s'" % denied in message and "Nothing was installed" in message \
        and "--prefix $HOME/.local" in message, message
    assert not os.path.exists(denied), "something was installed to " + denied
print("an unwritable prefix: refused with a message, nothing installed")
print("installed to %s: import mgm, LoadPlugin, PV_PLUGIN_PATH and find_package(MGM) work from there" % prefix)
