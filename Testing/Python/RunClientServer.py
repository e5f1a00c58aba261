# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 15's client-server test: starts `mpiexec -np 2 pvserver` on a free localhost port,
runs TestClientServer.py in pvpython against it, stops the server, and checks the report: 2
ranks (Rank 0 and 1), the whole network's counts on both, the fetched triangles all of them."""
import json
import os
import socket
import subprocess
import time

import mpi_runs

a = mpi_runs.parser("--pvserver", "--pvpython").parse_args()
os.makedirs(a.out, exist_ok=True)
with socket.socket() as s:
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
server = subprocess.Popen(mpi_runs.mpiexec(a, 2, a.pvserver, "--server-port=%d" % port), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, env=mpi_runs.environment())
failures = []
try:
    deadline = time.time() + 120
    for line in server.stdout:
        print("server:", line.rstrip(), flush=True)
        if "Accepting connection" in line or time.time() > deadline:
            break
    (js,) = mpi_runs.fresh_files(a.out, "client_server.json")
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "TestClientServer.py")
    rc = subprocess.run([a.pvpython, "--force-offscreen-rendering", script, "--plugin", a.plugin, "--data",
                         a.data, "--port", str(port), "--json", js], timeout=600).returncode
    if rc != 0 or not os.path.exists(js):
        failures.append("client failed (%d)" % rc)
    else:
        r = json.load(open(js))
        if r["NumberOfRanks"] != [2, 2]:
            failures.append("NumberOfRanks %s, not 2 on both ranks" % r["NumberOfRanks"])
        if r["Rank"] != [0, 1]:
            failures.append("Rank range %s, not 0..1" % r["Rank"])
        if r["NumberOfTriangles"][0] != r["NumberOfTriangles"][1] or r["fetched_triangles"] != r["NumberOfTriangles"][0]:
            failures.append("triangles: report %s, fetched %s" % (r["NumberOfTriangles"], r["fetched_triangles"]))
        if not r["has_global_ids"]:
            failures.append("no GlobalNodeIds on the fetched mesh")
finally:
    server.terminate()
    try:
        server.wait(timeout=30)
    except subprocess.TimeoutExpired:
        server.kill()
mpi_runs.finish(failures)
