#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reads a .msh written by jointmesh::WriteGmsh with the real gmsh (Debian's python3-gmsh) and
checks it against the MeshResult's counts: nodes, triangles, lines, the physical groups and their
names, and that every node of an intersection line is a node of triangles of both its joints (the
shared nodes are one node). Also used by the pvpython test of the ParaView writer (check_msh).

Usage: TestGmshRead.py --tool MeshToGmsh --network case.csv --out dir [--radius r] [--grouping set]
"""
import argparse
import csv
import json
import os
import subprocess
import sys

import gmsh


def fail(message):
    print("TestGmshRead: FAIL: " + message)
    sys.exit(1)


def expect(condition, message):
    if not condition:
        fail(message)


def node_tags_of_group(dim, tag, element_type):
    """The node tags of the elements of @p element_type in the physical group (dim, tag)."""
    nodes = set()
    for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
        types, _, node_tags = gmsh.model.mesh.getElements(dim, entity)
        for t, tags in zip(types, node_tags):
            expect(t == element_type, f"group ({dim}, {tag}) has elements of type {t}")
            nodes.update(int(n) for n in tags)
    return nodes


def check_msh(path, nodes, triangles, lines, names2d, pairs):
    """Opens @p path with gmsh (initialized) and checks it; returns {(dim, name): physical tag}."""
    try:
        gmsh.open(path)
    except Exception as e:  # gmsh raises plain Exceptions
        fail(f"gmsh could not read {path}: {e}")
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    expect(len(node_tags) == nodes, f"{len(node_tags)} nodes in the file, {nodes} in the mesh")
    expect(len(set(node_tags)) == nodes, "a node tag appears twice")
    points = {tuple(coords[3 * i:3 * i + 3]) for i in range(len(node_tags))}
    expect(len(points) == nodes, f"{nodes - len(points)} nodes repeat the position of another")
    tri_tags, _ = gmsh.model.mesh.getElementsByType(2)
    expect(len(tri_tags) == triangles, f"{len(tri_tags)} triangles read, {triangles} written")
    line_tags, _ = gmsh.model.mesh.getElementsByType(1)
    expect(len(line_tags) == lines, f"{len(line_tags)} lines read, {lines} written")

    groups = gmsh.model.getPhysicalGroups()
    named = {(d, gmsh.model.getPhysicalName(d, t)): t for d, t in groups}
    expect(len(named) == len(groups), "two physical groups share a name")
    got2d = sorted(n for d, n in named if d == 2)
    expect(got2d == sorted(names2d), f"2D groups {got2d}, expected {sorted(names2d)}")
    names1d = sorted(f"intersection_{a}_{b}" for a, b in pairs)
    got1d = sorted(n for d, n in named if d == 1)
    expect(got1d == names1d, f"1D groups {got1d[:5]}..., expected {names1d[:5]}...")
    expect(len({t for _, t in groups}) == len(groups), "a physical tag is used by two groups")
    return named


def check_shared_nodes(named, joint_group):
    """Every node of intersection_a_b's lines is a node of triangles of joint a and of joint b."""
    checked = 0
    for (dim, name), tag in named.items():
        if dim != 1:
            continue
        a, b = (int(x) for x in name[len("intersection_"):].split("_"))
        line_nodes = node_tags_of_group(1, tag, 1)
        expect(line_nodes, f"{name} has no nodes")
        for joint in (a, b):
            tri_nodes = joint_group(joint)
            missing = line_nodes - tri_nodes
            expect(not missing, f"{len(missing)} nodes of {name} are not nodes of joint {joint}'s triangles")
        checked += len(line_nodes)
    return checked


def joint_triangle_nodes(named, by_set, csv_rows):
    """A function joint id -> node tags of that joint's triangles."""
    def nodes_of(joint):
        if not by_set:
            return node_tags_of_group(2, named[(2, f"joint_{joint}")], 2)
        # Grouped by set: the joint is its own surface entity, one per joint in increasing id.
        joints = sorted(int(r["joint_id"]) for r in csv_rows)
        entity = joints.index(joint) + 1
        _, _, node_tags = gmsh.model.mesh.getElements(2, entity)
        return {int(n) for n in node_tags[0]}
    return nodes_of


def model_contents():
    """Everything gmsh holds of the opened file: nodes, elements per entity, physical groups."""
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    order = sorted(range(len(node_tags)), key=lambda i: node_tags[i])
    nodes = [(int(node_tags[i]), tuple(coords[3 * i:3 * i + 3])) for i in order]
    elements = []
    for dim, tag in gmsh.model.getEntities():
        types, tags, nodes_of = gmsh.model.mesh.getElements(dim, tag)
        elements.append((dim, tag, [int(t) for t in types], [list(map(int, t)) for t in tags],
                         [list(map(int, n)) for n in nodes_of]))
    groups = sorted((d, t, gmsh.model.getPhysicalName(d, t), list(gmsh.model.getEntitiesForPhysicalGroup(d, t)))
                    for d, t in gmsh.model.getPhysicalGroups())
    return nodes, elements, groups


def check_binary_same(ascii_path, binary_path):
    """The binary file holds exactly what the ASCII one does (coordinates bit for bit)."""
    gmsh.clear()
    gmsh.open(ascii_path)
    ascii = model_contents()
    gmsh.clear()
    gmsh.open(binary_path)
    binary = model_contents()
    expect(ascii == binary, f"gmsh reads {binary_path} differently from {ascii_path}")
    gmsh.clear()
    gmsh.open(ascii_path)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--tool", required=True)
    parser.add_argument("--network", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--radius", default="0")
    parser.add_argument("--grouping", default="joint", choices=("joint", "set"))
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    name = os.path.splitext(os.path.basename(args.network))[0]
    msh = os.path.join(args.out, f"{name}_{args.grouping}.msh")
    subprocess.run([args.tool, args.network, msh, args.radius, args.grouping], check=True)
    with open(msh + ".json") as f:
        counts = json.load(f)
    with open(msh + ".csv", newline="") as f:
        rows = list(csv.DictReader(f))
    by_set = args.grouping == "set"
    names2d = [f"set_{s}" for s in counts["sets"]] if by_set else [f"joint_{j}" for j in counts["joints"]]
    expect(sorted(int(r["joint_id"]) for r in rows) == counts["joints"], "the CSV does not list every joint once")
    expect(sorted({r["name"] for r in rows}) == sorted(names2d), "the CSV names differ from the groups")
    expect(counts["pairs"], "the mesh has no intersection (the case should have some)")

    gmsh.initialize(["gmsh", "-v", "0"])
    named = check_msh(msh, counts["nodes"], counts["triangles"], counts["lines"], names2d, counts["pairs"])
    for r in rows:
        expect(named.get((2, r["name"])) == int(r["tag"]), f"CSV tag of {r['name']} is not its physical tag")
    shared = check_shared_nodes(named, joint_triangle_nodes(named, by_set, rows))
    check_binary_same(msh, msh + ".binary.msh")
    gmsh.finalize()
    print(f"TestGmshRead: OK (ASCII and binary) {msh}: {counts['nodes']} nodes, {counts['triangles']} triangles, "
          f"{counts['lines']} lines, {len(named)} physical groups, {shared} intersection nodes on both joints")


if __name__ == "__main__":
    main()
