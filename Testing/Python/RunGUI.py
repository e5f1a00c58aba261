# SPDX-License-Identifier: GPL-3.0-or-later
"""Starts the ParaView GUI on a virtual X display (Xvfb) with TestGUI.py and checks what it
reports: the plugin loaded, the filter ran on the network, and the displays its Apply created
are the plugin's defaults (Plugin/JointMesh.xml hints, the Mesh's active scalars): the Mesh
Surface (not With Edges) coloured by SetId on a categorical lookup table with the sets annotated
(Plugin/JointMeshSettings.cxx), no display for the Nodes (not shown), the Intersections as
Wireframe in solid black 3 px wide (Plugin/JointMeshDisplays.cxx), the same for Joint
Splitter's Intersections; and the view's screenshot is a picture (more than a few colours). Once the
script is done, the whole window is captured (ImageMagick's import) and the GUI is closed. The
pictures stay in --out as test artefacts."""
import argparse
import json
import os
import subprocess
import sys
import shutil
import tempfile
import time

p = argparse.ArgumentParser()
p.add_argument("--paraview", required=True)
p.add_argument("--plugin", required=True)
p.add_argument("--network", required=True)
p.add_argument("--out", required=True)
a = p.parse_args()
os.makedirs(a.out, exist_ok=True)
result_path = os.path.join(a.out, "gui_result.json")
view_shot = os.path.join(a.out, "gui_view.png")
window_shot = os.path.join(a.out, "gui_window.png")
for path in (result_path, view_shot, window_shot):
    if os.path.exists(path):
        os.remove(path)
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "TestGUI.py")

# Xvfb picks a free display and writes its number on the given file descriptor; -noreset, so
# that a client leaving does not reset the server under the next one (see RunOnXvfb.py).
xvfb = subprocess.Popen(["Xvfb", "-displayfd", "1", "-screen", "0", "1400x900x24", "-nolisten", "tcp", "-noreset"],
                        stdout=subprocess.PIPE, text=True)
display = ":" + xvfb.stdout.readline().strip()
# Fresh ParaView settings (none of the user's), without the welcome dialog over the window.
home = tempfile.mkdtemp(prefix="jointmesh-gui-")
os.makedirs(os.path.join(home, ".config", "ParaView"))
with open(os.path.join(home, ".config", "ParaView", "ParaView5.11.0.ini"), "w") as f:
    f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
env = dict(os.environ, DISPLAY=display, HOME=home, XDG_CONFIG_HOME=os.path.join(home, ".config"),
           JOINTMESH_PLUGIN=a.plugin, JOINTMESH_DATA=a.network, JOINTMESH_OUT=a.out)
gui = subprocess.Popen([a.paraview, "--script=" + script], env=env)
try:
    deadline = time.time() + 300
    while not os.path.exists(result_path) and gui.poll() is None and time.time() < deadline:
        time.sleep(0.5)
    time.sleep(3)  # let the window paint what the script did
    subprocess.run(["import", "-display", display, "-window", "root", window_shot], timeout=60, check=False)
finally:
    gui.terminate()
    try:
        gui.wait(timeout=30)
    except subprocess.TimeoutExpired:
        gui.kill()
    xvfb.terminate()
    xvfb.wait(timeout=30)
    shutil.rmtree(home, ignore_errors=True)

if not os.path.exists(result_path):
    print("FAIL: the GUI wrote no result")
    sys.exit(1)
r = json.load(open(result_path))
print(r)
failures = []
if not r.get("ok"):
    failures.append(r.get("error", "not ok"))
else:
    if r["triangles"] <= 0:
        failures.append("no triangles")
    mesh, nodes, lines = r["ports"]
    if mesh is None or mesh["visibility"] != 1:
        failures.append("the Mesh is not shown")
    else:
        if mesh["representation"] != "Surface":
            failures.append("Mesh representation " + mesh["representation"])
        if mesh["color"] != ["CELLS", "SetId"]:
            failures.append("Mesh coloured by %s" % mesh["color"])
        elif mesh.get("categorical") != 1 or "Set 1" not in mesh.get("annotations", []):
            failures.append("SetId's lookup table not categorical with the sets annotated (%s, %s)"
                            % (mesh.get("categorical"), mesh.get("annotations")))
        elif mesh.get("legend_present_only") != 1 or mesh.get("active_annotations") != ["1", "2"]:
            failures.append("the legend does not show the sets present only (%s, %s)"
                            % (mesh.get("legend_present_only"), mesh.get("active_annotations")))
    if nodes is not None and nodes["visibility"] != 0:
        failures.append("the Nodes are shown on Apply")
    if lines is None or lines["visibility"] != 1:
        failures.append("the Intersections are not shown")
    elif lines["representation"] != "Wireframe":
        failures.append("Intersections representation " + lines["representation"])

    def check_black_lines(what, state):
        if state is None or state["visibility"] != 1:
            failures.append("%s not shown" % what)
            return
        if state["color"][1] != "":
            failures.append("%s coloured by %s, not a solid colour" % (what, state["color"]))
        if state["diffuse"] != [0.0, 0.0, 0.0] or state["ambient"] != [0.0, 0.0, 0.0]:
            failures.append("%s not black (diffuse %s, ambient %s)" % (what, state["diffuse"], state["ambient"]))
        if not 2.0 <= state["line_width"] <= 3.0:
            failures.append("%s line width %s, not 2-3 px" % (what, state["line_width"]))
        if state["lines_as_tubes"] != 1:
            failures.append("%s not rendered as tubes (a flat line is covered by its joints)" % what)

    check_black_lines("the Intersections", lines)
    split_faces, split_lines = r["splitter_ports"]
    check_black_lines("Joint Splitter's Intersections", split_lines)
    if split_faces is None or split_faces["diffuse"] != [1.0, 1.0, 1.0] or split_faces["line_width"] != 1.0:
        failures.append("Joint Splitter's Faces not ParaView's default look: %s" % split_faces)


def colours(path):
    if not os.path.exists(path):
        return 0
    out = subprocess.run(["identify", "-format", "%k", path], capture_output=True, text=True).stdout.strip()
    return int(out) if out.isdigit() else 0


def dark_pixels(path):
    """Pixels whose brightest channel is below 12 %: only the black intersection line is that
    dark in the view (background, set colours, legend and axes are all brighter)."""
    if not os.path.exists(path):
        return 0
    out = subprocess.run(["convert", path, "-alpha", "off", "-separate", "-evaluate-sequence", "max",
                          "-threshold", "12%", "-negate", "-format", "%[fx:round(mean*w*h)]", "info:"],
                         capture_output=True, text=True).stdout.strip()
    return int(out) if out.isdigit() else 0


for path in (view_shot, window_shot):
    n = colours(path)
    if n < 16:
        failures.append("%s: %d colours" % (path, n))
# two_joints' one intersection line (4 units long, about 150 px in the 1000 x 700 view) shows
# over the faces: at 3 px, some hundreds of black pixels.
n = dark_pixels(view_shot)
print("black pixels in the view:", n)
if n < 60:
    failures.append("the intersection line is not visible in the view (%d black pixels)" % n)
for f in failures:
    print("FAIL:", f)
print("screenshots:", view_shot, window_shot)
sys.exit(1 if failures else 0)
