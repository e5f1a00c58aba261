# SPDX-License-Identifier: GPL-3.0-or-later
"""What the MPI runner scripts share (they run in the system python and start pvbatch or
pvserver under mpiexec): their common arguments, the mpiexec command line, one run with a
timeout (a rank left waiting at a collective would hang), the per-rank report checks against the
one-rank report and the comparison of the merged dumps with the one-rank dump."""
import argparse
import filecmp
import os
import subprocess
import sys


def parser(*programs):
    """--mpiexec, --plugin, --data, --out and the given programs (e.g. "--pvbatch"), all required."""
    p = argparse.ArgumentParser()
    for name in ("--mpiexec",) + programs + ("--plugin", "--data", "--out"):
        p.add_argument(name, required=True)
    return p


def mpiexec(a, ranks, *command):
    """The command line running `command` on `ranks` ranks (oversubscribed: the machine may have fewer cores)."""
    return [a.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + [str(c) for c in command]


def environment(**extra):
    """One OpenMP thread per rank, plus `extra`."""
    return dict(os.environ, OMP_NUM_THREADS="1", **extra)


def run(cmd, timeout, env=None):
    """Runs cmd, echoing it and its output; None when it did not end in `timeout` seconds."""
    print(" ".join(cmd), flush=True)
    try:
        done = subprocess.run(cmd, timeout=timeout, env=env or environment(), stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, errors="replace")
    except subprocess.TimeoutExpired:
        return None
    print(done.stdout, flush=True)
    return done


def fresh_files(folder, *names):
    """The paths of `names` in `folder` (made if missing), none of them left from an earlier run."""
    os.makedirs(folder, exist_ok=True)
    paths = [os.path.join(folder, n) for n in names]
    for f in paths:
        if os.path.exists(f):
            os.remove(f)
    return paths


def check_reports(what, ranks, reports, reference, exact, seconds_key):
    """Every rank's report against the one-rank report: the `exact` fields equal, the mean quality
    (a sum in another order) to 1e-12, NumberOfRanks and Rank, and `seconds_key` (e.g.
    "RankSecondsTotal") holding one time per rank, the slowest being the reported one."""
    if len(reports) != ranks:
        return ["%s: %d reports" % (what, len(reports))]
    bad = []
    for k, rep in enumerate(reports):
        for n in exact:
            if rep[n] != reference[n]:
                bad.append("%s, rank %d: %s %r, one rank %r" % (what, k, n, rep[n], reference[n]))
        if abs(rep["QualityMean"] - reference["QualityMean"]) > 1e-12 * reference["QualityMean"]:
            bad.append("%s, rank %d: QualityMean %r, one rank %r" % (what, k, rep["QualityMean"],
                                                                  reference["QualityMean"]))
        if rep["NumberOfRanks"] != ranks or rep["Rank"] != k:
            bad.append("%s, rank %d: NumberOfRanks %r Rank %r" % (what, k, rep["NumberOfRanks"], rep["Rank"]))
        seconds = rep[seconds_key] or []
        slowest = seconds_key.replace("Rank", "", 1)
        if len(seconds) != ranks or max(seconds) != rep[slowest]:
            bad.append("%s, rank %d: %s %r, %s %r" % (what, k, seconds_key, seconds, slowest, rep[slowest]))
    return bad


def compare_dumps(dumps, one_rank_key, describe):
    """Each dump (a file per run key) byte for byte against the one-rank run's; describe(key) names a run."""
    one = dumps.get(one_rank_key)
    if not one:
        return ["no one-rank mesh to compare with"]
    return ["%s: the union differs from the one-rank mesh (%s vs %s)" % (describe(key), dump, one)
            for key, dump in dumps.items() if key != one_rank_key and not filecmp.cmp(one, dump, shallow=False)]


def finish(failures):
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)
