#!/usr/bin/python3
"""The largest mean radius ratio any tetrahedralization of a small closed shell can have.

    /usr/bin/python3 scripts/optimal_mean.py --endo endo.vtp --epi epi.vtp \
        [--mesh ours.vtu ...] [--target 0.653 ...] [--write best.vtu] [--json]

Among the meshes whose points are the two surfaces' points (no interior point) and whose
boundary faces are the surfaces' triangles, it finds the one with the largest mean radius ratio
(3 r / R), as an integer program over every tetrahedron of four of those points that can lie in
the shell, and checks the mesh it finds. With --target it also says whether a linear-programming
bound alone rules out a mean of that much. With --mesh it checks the given meshes against the
optimum: each tet must be one of the candidates, each mean at most the optimum.

Why the constraints hold for every tetrahedralization: each surface triangle is a face of
exactly one tet (inside the shell), each other triangle is a face of as many tets on one side as
on the other (none or one each), and the tets' volumes add up to the shell's. So the linear
program over them bounds every mesh, and its integer optimum, once checked to be a mesh, is the
best one. A candidate is dropped only where it certainly leaves the shell (a point near its
centre or a face outside, a surface point inside it, an edge through a surface triangle or a
surface edge through one of its faces, each beyond a tolerance), or where it is flat to rounding
(radius ratio under 1e-12, the core's RoundingFlatRadiusRatio: MyoMesh returns no mesh with such
a tet), so the bound holds for every mesh MyoMesh can return.

The work grows as the fourth power of the number of points: it is meant for the paper's
coarsest quadric (43 points, 123 410 quadruples, about 9 s) and shells of that size.
Needs scipy (python3-scipy, installed by scripts/setup.sh) and ParaView's VTK.
"""
import argparse
import itertools
import json
import os
import sys
import time

import numpy as np
from scipy.optimize import Bounds, LinearConstraint, linprog, milp
from scipy.sparse import coo_matrix, csr_matrix, vstack
from vtkmodules.vtkCommonCore import VTK_DOUBLE, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark import quality, read_surface, read_vtu  # the benchmark's reading and scoring

MAXIMUM_POINTS = 80  # 1.6 million quadruples
ROUNDING_FLAT = 1e-12  # the core's RoundingFlatRadiusRatio: no mesh MyoMesh returns has a tet below it


def det3(a, b, c):
    return np.einsum("...i,...i->...", a, np.cross(b, c))


def orient(a, b, c, d):
    return det3(b - a, c - a, d - a)


def radius_ratio(P, T):
    return quality(P, T)[1]


def winding_numbers(P, F, q):
    """Per query point and face: the face's solid angle over 4 pi (van Oosterom and Strackee)."""
    A, B, C = (P[F[:, i]][None] - q[:, None] for i in range(3))
    a, b, c = (np.linalg.norm(X, axis=2) for X in (A, B, C))
    dot = lambda u, v: np.einsum("...i,...i->...", u, v)
    den = a * b * c + dot(A, B) * c + dot(B, C) * a + dot(C, A) * b
    return 2 * np.arctan2(det3(A, B, C), den) / (4 * np.pi)


def in_shell(P, F, on_epi, q, chunk=20000):
    out = np.empty(len(q), bool)
    for s in range(0, len(q), chunk):
        w = winding_numbers(P, F, q[s:s + chunk])
        out[s:s + chunk] = (np.abs(w[:, on_epi].sum(1)) > 0.5) & (np.abs(w[:, ~on_epi].sum(1)) < 0.5)
    return out


def crosses(s0, s1, t0, t1, t2, tol):
    """Segment s0 s1 through triangle t0 t1 t2, both interiors, every sign beyond tol."""
    o1, o2 = orient(t0, t1, t2, s0), orient(t0, t1, t2, s1)
    a, b, c = orient(s0, s1, t0, t1), orient(s0, s1, t1, t2), orient(s0, s1, t2, t0)
    through = ((a > tol) & (b > tol) & (c > tol)) | ((a < -tol) & (b < -tol) & (c < -tol))
    return (o1 * o2 < 0) & (np.abs(o1) > tol) & (np.abs(o2) > tol) & through


def candidate_tets(P, F, on_epi):
    scale = float(np.ptp(P, axis=0).max())
    tol = 1e-9 * scale ** 3  # signs beyond this are sure
    T = np.array(list(itertools.combinations(range(len(P)), 4)), dtype=np.int64)
    V, RR, _ = quality(P, T)
    # Only tets flat to rounding are dropped here: slivers far flatter than any the mesher keeps
    # stay candidates.
    T, V, RR = T[RR >= ROUNDING_FLAT], V[RR >= ROUNDING_FLAT], RR[RR >= ROUNDING_FLAT]
    flip = V < 0
    T[flip, 0], T[flip, 1] = T[flip, 1].copy(), T[flip, 0].copy()
    # The inside test on points of the tet, only where those points are clearly off the
    # surfaces; thinner tets are judged by the crossing tests alone.
    inside = RR < 1e-6
    probe = ~inside
    probe[probe] = in_shell(P, F, on_epi, P[T[probe]].mean(1))
    for k in range(4):  # a point near each face, inside the tet
        others = [j for j in range(4) if j != k]
        idx = np.where(probe)[0]
        probe[idx] = in_shell(P, F, on_epi, 0.9 * P[T[idx][:, others]].mean(1) + 0.1 * P[T[idx, k]])
    T = T[inside | probe]
    edges = np.array(sorted({tuple(sorted((f[i], f[(i + 1) % 3]))) for f in F for i in range(3)}))
    bad = np.zeros(len(T), bool)
    chunk = max(1, 2000000 // max(len(F), len(edges), len(P)))  # bounds the arrays broadcast below
    for s in range(0, len(T), chunk):
        C = T[s:s + chunk]
        for i, j in itertools.combinations(range(4), 2):
            bad[s:s + chunk] |= crosses(P[C[:, i]][:, None], P[C[:, j]][:, None],
                                        P[F[:, 0]][None], P[F[:, 1]][None], P[F[:, 2]][None], tol).any(1)
        for face in itertools.combinations(range(4), 3):
            t0, t1, t2 = (P[C[:, i]][:, None] for i in face)
            bad[s:s + chunk] |= crosses(P[edges[:, 0]][None], P[edges[:, 1]][None], t0, t1, t2, tol).any(1)
        a, b, c, d = (P[C[:, i]][:, None] for i in range(4))
        q = P[None]
        o = np.stack([orient(q, b, c, d), orient(a, q, c, d), orient(a, b, q, d), orient(a, b, c, q)])
        bad[s:s + chunk] |= (o > tol).all(0).any(1)
    return T[~bad]


def face_system(P, F, T, on_epi):
    """Rows: surface triangles (sum over their tets = 1), then the other triangles (tets on the
    one side minus the other = 0), then the volume. Also the one-side rows (each <= 1)."""
    # The side of a face a tet is on follows from the tet's positive orientation: the sign of
    # (sorted face, apex) is the parity of that order of the tet's vertices.
    index, rows, cols, signs = {}, [], [], []
    for t, tet in enumerate(T):
        for k in range(4):
            f = tuple(sorted(tet[j] for j in range(4) if j != k))
            order = [list(tet).index(v) for v in f] + [k]
            inversions = sum(order[i] > order[j] for i in range(4) for j in range(i + 1, 4))
            rows.append(index.setdefault(f, len(index)))
            cols.append(t)
            signs.append(-1.0 if inversions % 2 else 1.0)
    surface = {tuple(sorted(f)) for f in F}
    on_surface = np.zeros(len(index), bool)
    for f, r in index.items():
        on_surface[r] = f in surface
    if on_surface.sum() != len(F):
        sys.exit("optimal_mean: %d surface triangles are a face of no candidate tet: not a shell"
                 % (len(F) - on_surface.sum()))
    M = coo_matrix((signs, (rows, cols)), shape=(len(index), len(T))).tocsr()
    volumes = np.abs(orient(*(P[T[:, i]] for i in range(4)))) / 6
    shell_volume = abs(det3(*(P[F[on_epi, i]] for i in range(3))).sum() / 6) - \
        abs(det3(*(P[F[~on_epi, i]] for i in range(3))).sum() / 6)
    A_eq = vstack([abs(M)[np.where(on_surface)[0]], M[np.where(~on_surface)[0]], csr_matrix(volumes[None])]).tocsr()
    b_eq = np.concatenate([np.ones(on_surface.sum()), np.zeros((~on_surface).sum()), [shell_volume]])
    side = lambda keep: coo_matrix(((np.array(signs) == keep).astype(float), (rows, cols)), shape=M.shape)
    A_ub = vstack([side(1), side(-1)]).tocsr()
    return A_eq, b_eq, A_ub, shell_volume


def check_mesh(P, F, T, shell_volume):
    """A mesh: positive tets, each face once on a surface or twice oppositely inside, the
    surface faces exactly F, the volume the shell's. Returns what is wrong, or None."""
    V = orient(*(P[T[:, i]] for i in range(4)))
    if np.any(V <= 0):
        return "%d tets not positive" % np.sum(V <= 0)
    uses = {}
    for tet in T:
        for k in range(4):
            f = [tet[j] for j in range(4) if j != k]
            uses.setdefault(tuple(sorted(f)), []).append(tet[k])
    surface = {tuple(sorted(f)) for f in F}
    for f, apexes in uses.items():
        if f in surface:
            if len(apexes) != 1:
                return "surface face %s has %d tets" % (f, len(apexes))
        elif len(apexes) != 2 or np.sign(orient(*P[list(f)], P[apexes[0]])) == np.sign(orient(*P[list(f)], P[apexes[1]])):
            return "inner face %s is not shared by two tets on its two sides" % (f,)
    if not surface <= set(uses):
        return "%d surface faces are no tet's face" % len(surface - set(uses))
    if abs(V.sum() / 6 - shell_volume) > 1e-9 * shell_volume:
        return "volume %.12g, shell %.12g" % (V.sum() / 6, shell_volume)
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--endo", required=True)
    ap.add_argument("--epi", required=True)
    ap.add_argument("--mesh", action="append", default=[], help="a mesh of the shell to check")
    ap.add_argument("--target", type=float, action="append", default=[],
                    help="a mean radius ratio to rule out by the LP bound (repeatable)")
    ap.add_argument("--write", help="write the best mesh (.vtu)")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--time-limit", type=float, default=600.0, help="seconds per integer program")
    args = ap.parse_args()
    started = time.time()
    (Pn, Fn), (Pe, Fe) = read_surface(args.endo), read_surface(args.epi)
    P = np.vstack([Pn, Pe])
    F = np.vstack([Fn, Fe + len(Pn)])
    on_epi = np.r_[np.zeros(len(Fn), bool), np.ones(len(Fe), bool)]
    for name, faces in (("endocardium", Fn), ("epicardium", Fe)):
        edges = np.sort(np.vstack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
        if np.any(np.unique(edges, axis=0, return_counts=True)[1] != 2):
            sys.exit("optimal_mean: the %s is not closed (an edge not in two triangles): only "
                     "closed shells are handled" % name)
    if len(P) > MAXIMUM_POINTS:
        sys.exit("optimal_mean: %d points; at most %d are handled (the work grows as n^4)" % (len(P), MAXIMUM_POINTS))
    T = candidate_tets(P, F, on_epi)
    RR = radius_ratio(P, T)
    A_eq, b_eq, A_ub, shell_volume = face_system(P, F, T, on_epi)
    out = {"points": int(len(P)), "quadruples": int(len(P) * (len(P) - 1) * (len(P) - 2) * (len(P) - 3) // 24),
           "candidate_tets": int(len(T)), "shell_volume": shell_volume}
    failures = []

    def lp_value(lam):
        r = linprog(-(RR - lam), A_ub=A_ub, b_ub=np.ones(A_ub.shape[0]), A_eq=A_eq, b_eq=b_eq,
                    bounds=(0, 1), method="highs")
        if r.status != 0:
            failures.append("linear program at %g: %s" % (lam, r.message))
            return float("nan")
        return -r.fun
    # No mesh has a mean of `target` or more when even the LP's sum of (RR - target) is negative.
    out["targets"] = []
    for target in args.target:
        value = lp_value(target)
        out["targets"].append({"target": target, "lp_max_of_sum_rr_minus_target": value,
                               "ruled_out_by_lp": bool(value < 0)})  # False when the LP failed (NaN)

    # Dinkelbach: maximise sum (RR - lam) x; the best mesh's mean is the next lam, until 0.
    volume_slack = 1e-9 * shell_volume
    lower = b_eq.copy(); upper = b_eq.copy()
    lower[-1] -= volume_slack; upper[-1] += volume_slack
    constraints = [LinearConstraint(A_eq, lower, upper), LinearConstraint(A_ub, -np.inf, np.ones(A_ub.shape[0]))]
    # The value of a mesh is taken from its rounded choice, not from the solver's objective, which
    # counts choices fractional within its integrality tolerance; no relative gap is allowed.
    lam, best, converged = 0.0, None, False
    for _ in range(20):
        r = milp(-(RR - lam), constraints=constraints, integrality=np.ones(len(T)), bounds=Bounds(0, 1),
                 options={"time_limit": args.time_limit, "mip_rel_gap": 0.0})
        if r.x is None or r.status != 0:
            failures.append("integer program: %s" % r.message)
            break
        chosen = r.x > 0.5
        best = T[chosen]
        mean = float(RR[chosen].mean())
        if float((RR[chosen] - lam).sum()) <= 1e-9 or mean <= lam + 1e-12:
            converged = True
            break
        lam = mean
    if best is not None and not converged:
        failures.append("Dinkelbach's iteration did not settle in 20 integer programs: the mean is not proven best")
    if best is not None:
        problem = check_mesh(P, F, best, shell_volume)
        if problem:
            failures.append("the integer program's tets are not a mesh (%s): the value is only a bound" % problem)
        rr = radius_ratio(P, best)
        out.update(optimum_mean=float(rr.mean()), optimum_tets=int(len(best)), optimum_min=float(rr.min()),
                   optimum_is_mesh=problem is None)
        if args.write:
            grid, points = vtkUnstructuredGrid(), vtkPoints()
            points.SetDataType(VTK_DOUBLE)
            for p in P:
                points.InsertNextPoint(*p)
            grid.SetPoints(points)
            for tet in best:
                grid.InsertNextCell(VTK_TETRA, 4, [int(v) for v in tet])
            writer = vtkXMLUnstructuredGridWriter()
            writer.SetFileName(args.write)
            writer.SetInputData(grid)
            writer.Write()

    candidates = {tuple(sorted(t)) for t in T}
    out["meshes"] = []
    for path in args.mesh:
        X, C = read_vtu(path)
        ids = np.full(len(X), -1)
        lookup = {tuple(p): i for i, p in enumerate(P)}
        for i, x in enumerate(X):
            ids[i] = lookup.get(tuple(x), -1)
        entry = {"mesh": path, "tets": int(len(C))}
        if np.any(ids < 0):
            entry["interior_points"] = int(np.sum(ids < 0))
            failures.append("%s has %d points that are not surface points" % (path, np.sum(ids < 0)))
        else:
            tets = ids[C]
            entry["mean"] = float(radius_ratio(P, tets).mean())
            entry["not_candidates"] = sum(tuple(sorted(t)) not in candidates for t in tets)
            if entry["not_candidates"]:
                failures.append("%s: %d tets are not candidates: the candidate filter dropped a valid tet"
                                % (path, entry["not_candidates"]))
            if best is not None and entry["mean"] > out["optimum_mean"] + 1e-12:
                failures.append("%s: mean %.9f above the optimum %.9f" % (path, entry["mean"], out["optimum_mean"]))
            if best is not None:
                entry["fraction_of_optimum"] = entry["mean"] / out["optimum_mean"]
        out["meshes"].append(entry)
    out["seconds"] = time.time() - started
    out["failures"] = failures
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        print("%d points, %d candidate tets" % (out["points"], out["candidate_tets"]))
        for t in out["targets"]:
            print("a mean of %.4f is %s by the LP bound (max of sum(RR - target) = %.4f)" % (
                t["target"], "ruled out" if t["ruled_out_by_lp"] else "not ruled out",
                t["lp_max_of_sum_rr_minus_target"]))
        if best is not None:
            print("best mesh: %d tets, mean radius ratio %.6f, minimum %.4f%s" % (
                out["optimum_tets"], out["optimum_mean"], out["optimum_min"],
                "" if out["optimum_is_mesh"] else " (NOT a mesh: a bound only)"))
        for e in out["meshes"]:
            if "mean" in e:
                print("%s: %d tets, mean %.6f (%.2f %% of the best)" % (
                    e["mesh"], e["tets"], e["mean"], 100 * e.get("fraction_of_optimum", float("nan"))))
    for f in failures:
        print("FAILED: " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
