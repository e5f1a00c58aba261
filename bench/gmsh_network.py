# SPDX-License-Identifier: GPL-3.0-or-later
"""What the gmsh comparisons in bench/ share: the joint polygons of a network file and the
same polygons as gmsh OpenCASCADE plane surfaces (the scripts then fragment them their own way)."""


def read_polygons(path):
    """Polygons (lists of xyz) and the domain (xmin, ymin, zmin, xmax, ymax, zmax) of a PorePy CSV,
    None for JointMesh's CSV (joint_id, set_id, then the vertices' xyz)."""
    polys, domain = [], None
    with open(path) as f:
        lines = [line.strip() for line in f if line.strip()]
    if lines[0].startswith("joint_id"):
        rows = [[float(x) for x in line.split(",")[2:]] for line in lines[1:]]
    else:
        domain = [float(x) for x in lines[0].split(",")]
        rows = [[float(x) for x in line.split(",")] for line in lines[1:]]
    for v in rows:
        polys.append([v[i:i + 3] for i in range(0, len(v), 3)])
    return polys, domain


def plane_surfaces(occ, polys):
    """One OCC plane surface per polygon (gmsh.model.occ), in the polygons' order; their tags."""
    surfaces = []
    for poly in polys:
        pts = [occ.addPoint(*p) for p in poly]
        lines = [occ.addLine(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
        surfaces.append(occ.addPlaneSurface([occ.addCurveLoop(lines)]))
    return surfaces


def script_preamble():
    """The first line of a gmsh child script written to a temporary file: this folder on its path."""
    import os
    return "import sys; sys.path.insert(0, %r)\n" % os.path.dirname(os.path.abspath(__file__))
