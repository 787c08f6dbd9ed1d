#!/usr/bin/python3
"""MyoMesh against TetGen and gmsh on the same surfaces, in one run (issue 5).

Every case is a pair of nested triangle surfaces (endocardium inside epicardium). The script writes
the inputs of each tool itself (endo.vtp/epi.vtp for myomesh, a .smesh PLC for TetGen, an .msh
surface file and a .geo with surface loops for gmsh), runs the tools one after the other as external
programs with a timeout, and scores every mesh with the same code (radius ratio 3 r_in / R_circ,
dihedral angles, validity). A tool that fails, crashes or times out is a row of the table.

    nice /usr/bin/python3 scripts/benchmark.py                  # every case (long: hours)
    nice /usr/bin/python3 scripts/benchmark.py --quick          # small cases, a few minutes
    nice /usr/bin/python3 scripts/benchmark.py --cases ico-m land-m --tools myomesh tetgen-pY
    nice /usr/bin/python3 scripts/benchmark.py --cases scaling --timeout 900
    nice /usr/bin/python3 scripts/benchmark.py --cases /data/patient7   # your own surfaces

A case that is a directory is meshed from the surfaces in it: endo.* and epi.* (.vtp, .vtk, .stl,
.ply or .obj; MyoMesh reads the files themselves, TetGen and gmsh get them with exactly
coincident points merged, so STL triangle soup works), named after the directory. The shared shells.py writes such directories.

Tools: myomesh (`myomesh --endo E --epi P -o OUT.vtu --json`), tetgen-pY (`tetgen -pY`: boundary
preserved, no refinement), tetgen-pq (`tetgen -pq1.4/15Y`), gmsh-del3d and gmsh-hxt (`gmsh -3 -algo
del3d|hxt`, one thread unless --gmsh-threads). Wall seconds and peak memory (maximum resident set
size, from wait4's rusage) are those of the whole process, reading and writing files included.
Prints markdown tables; --json/--csv keep every row and the scaling plot (seconds per tet against
tets, every tool) is written to --plot when the run has at least two cases of the scaling series.
"""
import argparse
import csv
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# ------------------------------------------------------------------------------------ surfaces


def uv_ellipsoid(n_around, n_rings, a, b, c):
    """UV sphere with n_around meridians and n_rings parallels counting both poles
    (2 n_around (n_rings - 2) triangles, the face counts of the paper's Table 1), scaled to the
    ellipsoid of semi-axes a, b, c. Normals point outwards."""
    pts = [(0.0, 0.0, 1.0)]
    for i in range(1, n_rings - 1):
        th = math.pi * i / (n_rings - 1)
        for j in range(n_around):
            ph = 2 * math.pi * j / n_around
            pts.append((math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)))
    pts.append((0.0, 0.0, -1.0))
    south = len(pts) - 1
    ring = lambda i, j: 1 + (i - 1) * n_around + (j % n_around)  # noqa: E731
    tris = []
    for j in range(n_around):
        tris.append((0, ring(1, j), ring(1, j + 1)))
        tris.append((south, ring(n_rings - 2, j + 1), ring(n_rings - 2, j)))
    for i in range(1, n_rings - 2):
        for j in range(n_around):
            tris.append((ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)))
            tris.append((ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)))
    p = np.array(pts) * [a, b, c]
    return p, orient_outward(p, np.array(tris, np.int64))


def icosphere(level):
    """Unit icosahedron subdivided `level` times (20 * 4^level triangles), points on the sphere."""
    g = (1 + 5 ** 0.5) / 2
    v = np.array([(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g), (0, -1, -g),
                  (0, 1, -g), (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)], float)
    f = np.array([(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
                  (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
                  (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)], np.int64)
    for _ in range(level):
        # one midpoint per edge, found with a unique over the sorted edge keys (vectorised)
        e = np.vstack([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
        e.sort(axis=1)
        key = e[:, 0] * len(v) + e[:, 1]
        uk, inv = np.unique(key, return_inverse=True)
        a, b = uk // len(v), uk % len(v)
        mid = len(v) + inv.reshape(3, -1)  # midpoints of edges 01, 12, 20 of every face
        v = np.vstack([v, 0.5 * (v[a] + v[b])])
        m01, m12, m20 = mid
        f = np.vstack([np.c_[f[:, 0], m01, m20], np.c_[f[:, 1], m12, m01], np.c_[f[:, 2], m20, m12],
                       np.c_[m01, m12, m20]])
    v /= np.linalg.norm(v, axis=1)[:, None]
    return v, orient_outward(v, f)


def orient_outward(p, t):
    """Flip the triangles of a surface star-shaped about the origin whose normal points inwards."""
    n = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    flip = np.einsum("ij,ij->i", n, p[t].mean(axis=1)) < 0
    t = t.copy()
    t[flip] = t[flip][:, ::-1]
    return t


def stitch_rings(ia, pa, ib, pb):
    """Triangulate the band between two closed loops around the z axis (ids ia/ib, points pa/pb),
    advancing along both by angle; returns triangles over the given ids."""
    ang_a = np.arctan2(pa[:, 1], pa[:, 0])
    ang_b = np.arctan2(pb[:, 1], pb[:, 0])
    oa, ob = np.argsort(ang_a), np.argsort(ang_b)
    ia, ib, ang_a, ang_b = np.asarray(ia)[oa], np.asarray(ib)[ob], ang_a[oa], ang_b[ob]
    na, nb = len(ia), len(ib)
    # start both at their first point; unwrap the next angles past the end
    i = j = 0
    tris = []
    while i < na or j < nb:
        next_a = ang_a[(i + 1) % na] + (2 * math.pi if i + 1 >= na else 0)
        next_b = ang_b[(j + 1) % nb] + (2 * math.pi if j + 1 >= nb else 0)
        if j >= nb or (i < na and next_a <= next_b):
            tris.append((ia[i % na], ia[(i + 1) % na], ib[j % nb]))
            i += 1
        else:
            tris.append((ia[i % na], ib[(j + 1) % nb], ib[j % nb]))
            j += 1
    return np.array(tris, np.int64)


def truncated_ellipsoid(rs, rl, z_base, h):
    """Prolate spheroid x^2/rs^2 + y^2/rs^2 + z^2/rl^2 = 1 cut at the plane z = z_base (apex at
    z = -rl, open at the base), triangulated with edges of about h: parallels equally spaced in arc
    length along the meridian, each with round(circumference / h) points. Returns points, outward
    triangles and the base loop (point ids)."""
    u_base = math.acos(z_base / rl)
    us = np.linspace(math.pi, u_base, 2001)
    seg = np.hypot(np.diff(rs * np.sin(us)), np.diff(rl * np.cos(us)))
    arc = np.r_[0, np.cumsum(seg)]
    n_par = max(2, int(round(arc[-1] / (h * math.sqrt(3) / 2))))
    u_par = np.interp(np.linspace(0, arc[-1], n_par + 1)[1:], arc, us)
    pts = [np.array([[0.0, 0.0, -rl]])]
    rings, count = [], 1
    for k, u in enumerate(u_par):
        r = rs * math.sin(u)
        n = max(6, int(round(2 * math.pi * r / h)))
        ph = (np.arange(n) + 0.5 * (k % 2)) * 2 * math.pi / n
        pts.append(np.c_[r * np.cos(ph), r * np.sin(ph), np.full(n, rl * math.cos(u))])
        rings.append(np.arange(count, count + n))
        count += n
    p = np.vstack(pts)
    p[rings[-1], 2] = z_base  # exactly on the base plane
    tris = [np.c_[np.zeros(len(rings[0]), np.int64), rings[0], np.roll(rings[0], -1)]]
    for a, b in zip(rings, rings[1:]):
        tris.append(stitch_rings(a, p[a], b, p[b]))
    t = np.vstack(tris)
    # outward: the normal has a positive component along the spheroid's gradient
    c = p[t].mean(axis=1)
    n = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    flip = np.einsum("ij,ij->i", n, c / [rs * rs, rs * rs, rl * rl]) < 0
    t[flip] = t[flip][:, ::-1]
    return p, t, rings[-1]


def bumps(p, amplitude, seed):
    """Smooth radial displacement by a few random plane waves over the direction (same field for
    both walls, so they stay nested)."""
    rng = np.random.default_rng(seed)
    d = p / np.linalg.norm(p, axis=1)[:, None]
    field = np.zeros(len(p))
    for _ in range(5):
        k = rng.normal(size=3)
        field += np.cos(rng.uniform(2, 5) * (d @ (k / np.linalg.norm(k))) + rng.uniform(0, 2 * math.pi))
    return p + (amplitude * field / math.sqrt(5))[:, None] * d


def base_loop(p, t):
    """The boundary loop of an open surface (the base), as ordered point ids, or None if closed."""
    e = np.vstack([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    s = np.sort(e, axis=1)
    _, inv, cnt = np.unique(s[:, 0] * len(p) + s[:, 1], return_inverse=True, return_counts=True)
    b = e[cnt[inv] == 1]
    if len(b) == 0:
        return None
    nxt = dict(zip(b[:, 0], b[:, 1]))
    loop = [b[0, 0]]
    while nxt[loop[-1]] != loop[0]:
        loop.append(nxt[loop[-1]])
    return np.array(loop)


# ------------------------------------------------------------------------------------ cases
ICO = {"ico-s": (2, 2), "ico-m": (4, 3), "ico-l": (5, 5), "ico-xl": (6, 6),
       "ico-3": (3, 3), "ico-4": (4, 4), "ico-7": (7, 7)}
LAND_H = {"land-s": 2.0, "land-m": 0.8, "land-l": 0.4, "land-xl": 0.18}  # edge length, mm
PAPER = {"paper-quadric1": ((8, 5), (5, 5)),       # 48 / 30 faces (epi / endo)
         "paper-phantom": ((20, 16), (10, 9)),     # 560 / 140
         "paper-quadric2": ((17, 31), (15, 11))}   # 986 / 270
BUMPY = {"bumpy-1": (4, 1), "bumpy-2": (4, 2)}
PHANTOM = {"phantom-24": 24, "phantom-64": 64}
MAIN = list(PAPER) + ["ico-s", "ico-m", "ico-l", "ico-xl"] + list(LAND_H) + list(BUMPY) + list(PHANTOM)
SCALING = ["ico-s", "ico-3", "ico-4", "ico-l", "ico-xl", "ico-7"]  # equal levels on both walls
QUICK = ["paper-quadric1", "paper-phantom", "paper-quadric2", "ico-s", "ico-3", "land-s", "land-m", "phantom-24"]
ALL = MAIN + [c for c in SCALING if c not in MAIN]
TOOLS = ["myomesh", "myomesh-delaunay", "myomesh-quality", "tetgen-pY", "tetgen-pq", "gmsh-del3d", "gmsh-hxt"]


SURFACE_EXTENSIONS = (".vtp", ".vtk", ".stl", ".ply", ".obj")


def read_surface(path):
    """Triangles of a surface file, exactly coincident points merged (as the mesher does), the
    points kept in the order of their first occurrence: a file without duplicates reads as it is."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter
    from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
    from vtkmodules.vtkIOPLY import vtkPLYReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    readers = dict(zip(SURFACE_EXTENSIONS, (vtkXMLPolyDataReader, vtkPolyDataReader, vtkSTLReader,
                                            vtkPLYReader, vtkOBJReader)))
    r = readers[os.path.splitext(path)[1].lower()]()
    r.SetFileName(path)
    tf = vtkTriangleFilter()
    tf.SetInputConnection(r.GetOutputPort())
    tf.Update()
    pd = tf.GetOutput()
    if pd.GetNumberOfPolys() == 0:
        raise SystemExit("%s: no triangles" % path)
    p = vtk_to_numpy(pd.GetPoints().GetData()).astype(float)
    t = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3).astype(np.int64)
    _, first, inverse = np.unique(p, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first)  # merged points in order of first occurrence
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    used = np.unique(t)
    if len(first) == len(p) and len(used) == len(p):
        return p, t
    new_id = rank[inverse.ravel()]
    return p[first[order]], new_id[t]


def surface_file(directory, stem):
    found = [f for f in sorted(os.listdir(directory))
             if os.path.splitext(f)[0] == stem and os.path.splitext(f)[1].lower() in SURFACE_EXTENSIONS]
    if not found:
        raise SystemExit("%s: no %s.vtp/.vtk/.stl/.ply/.obj" % (directory, stem))
    return os.path.join(directory, found[0])


def case_name(spec):
    """The table's name of a case: a directory case is named after the directory."""
    return os.path.basename(os.path.normpath(spec)) if os.path.isdir(spec) else spec


def make_case(name, myomesh, work):
    """dict(endo=(p, t), epi=(p, t), open=bool, note=str)."""
    if os.path.isdir(name):
        endo, epi = surface_file(name, "endo"), surface_file(name, "epi")
        ip, it = read_surface(endo)
        ep, et = read_surface(epi)
        # MyoMesh reads the user's files as they are (its own merging and point order); the
        # arrays, cleaned, are for TetGen, gmsh and the scoring, which matches points by coordinates.
        return dict(endo=(ip, it), epi=(ep, et), open=base_loop(ip, it) is not None,
                    note="%s, %s" % (os.path.abspath(endo), os.path.basename(epi)), source=os.path.abspath(name),
                    files=(os.path.abspath(endo), os.path.abspath(epi)))
    if name in PAPER:
        (ta, pa), (tb, pb) = PAPER[name]
        return dict(epi=uv_ellipsoid(ta, pa, 25.0, 25.0, 40.0), endo=uv_ellipsoid(tb, pb, 15.0, 15.0, 30.0),
                    open=False, note="UV ellipsoids, the paper's Table 1 face counts")
    if name in ICO:
        lo, li = ICO[name]
        po, to = icosphere(lo)
        pi_, ti = icosphere(li)
        return dict(epi=(po * [25, 25, 40], to), endo=(pi_ * [16, 16, 31], ti), open=False,
                    note="icosphere ellipsoids, levels %d/%d" % (lo, li))
    if name in LAND_H:
        h = LAND_H[name]
        ep, et, _ = truncated_ellipsoid(10.0, 20.0, 5.0, h)
        ip, it, _ = truncated_ellipsoid(7.0, 17.0, 5.0, h)
        return dict(epi=(ep, et), endo=(ip, it), open=True,
                    note="Land et al. 2015 truncated ellipsoid LV, edge %.2f mm" % h)
    if name in BUMPY:
        lvl, seed = BUMPY[name]
        po, to = icosphere(lvl)
        pi_, ti = icosphere(lvl - 1)
        return dict(epi=(bumps(po * [25, 25, 40], 2.5, seed), to), endo=(bumps(pi_ * [17, 17, 31], 2.5, seed), ti),
                    open=False, note="bumpy icosphere ellipsoids, levels %d/%d, seed %d" % (lvl, lvl - 1, seed))
    if name in PHANTOM:
        d = os.path.join(work, "phantom-surfaces")
        subprocess.run([myomesh, "--phantom", "--no-perfusion", "--phantom-resolution", str(PHANTOM[name]),
                        "--write-surfaces", d, "--max-steps", "0", "-o", os.path.join(work, "unused.vtu")],
                       check=True, capture_output=True)
        endo, epi = read_surface(os.path.join(d, "endo.vtp")), read_surface(os.path.join(d, "epi.vtp"))
        return dict(endo=endo, epi=epi, open=base_loop(*endo) is not None,
                    note="myomesh --phantom --phantom-resolution %d surfaces" % PHANTOM[name])
    raise SystemExit("unknown case %s (known: %s)" % (name, " ".join(ALL)))


def annulus(case):
    """Triangles closing the base between the endocardial and epicardial base loops, as
    (points, triangles over indices into [endo points, epi points])."""
    ip, it = case["endo"]
    ep, et = case["epi"]
    li, le = base_loop(ip, it), base_loop(ep, et)
    return stitch_rings(li, ip[li], le + len(ip), ep[le])


# ------------------------------------------------------------------------------------ I/O
def write_vtp(path, p, t):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(p, float), deep=True))
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtk(np.arange(0, 3 * len(t) + 1, 3, dtype=np.int64), deep=True),
                  numpy_to_vtk(np.ascontiguousarray(t.ravel(), np.int64), deep=True))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    w.SetDataModeToBinary()
    if not w.Write():
        raise RuntimeError("cannot write " + path)


def fmt_points(f, p, first):
    np.savetxt(f, np.c_[np.arange(first, first + len(p)), p], fmt=["%d", "%.17g", "%.17g", "%.17g"])


def write_smesh(path, P, T, holes):
    """TetGen PLC: every input point, every triangle a facet, hole points (the cavity)."""
    with open(path, "w") as f:
        f.write("%d 3 0 0\n" % len(P))
        fmt_points(f, P, 0)
        f.write("%d 0\n" % len(T))
        np.savetxt(f, np.c_[np.full(len(T), 3), T], fmt="%d")
        f.write("%d\n" % len(holes))
        for i, x in enumerate(holes):
            f.write("%d %.17g %.17g %.17g\n" % (i, x[0], x[1], x[2]))
        f.write("0\n")


def write_gmsh_inputs(d, P, surfaces):
    """surfaces: list of triangle arrays (over P), each a discrete surface of its own (tags 1..n).
    Writes surf.msh (MSH 2.2, nodes in full precision) and mesh.geo: one volume bounded by the
    surface loops, the first the outer one."""
    with open(os.path.join(d, "surf.msh"), "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % len(P))
        fmt_points(f, P, 1)
        n = sum(len(t) for t in surfaces)
        f.write("$EndNodes\n$Elements\n%d\n" % n)
        k = 1
        for tag, t in enumerate(surfaces, start=1):
            np.savetxt(f, np.c_[np.arange(k, k + len(t)), np.full((len(t), 4), [2, 2, tag, tag]), t + 1], fmt="%d")
            k += len(t)
        f.write("$EndElements\n")
    with open(os.path.join(d, "mesh.geo"), "w") as f:
        f.write('Merge "surf.msh";\n')
        for tag in range(1, len(surfaces) + 1):
            f.write("Surface Loop(%d) = {%d};\n" % (tag, tag))
        f.write("Volume(1) = {%s};\nPhysical Volume(1) = {1};\n" % ", ".join(str(i) for i in range(1, len(surfaces) + 1)))


def read_tetgen(base):
    def table(path):
        with open(path) as f:
            lines = [ln.split("#", 1)[0] for ln in f]
        lines = [ln for ln in lines if ln.strip()]
        head = [int(x) for x in lines[0].split()]
        return head, np.array(" ".join(lines[1:]).split(), float).reshape(head[0], -1)
    _, nodes = table(base + ".node")
    _, ele = table(base + ".ele")
    first = int(nodes[0, 0])
    return nodes[:, 1:4], ele[:, 1:5].astype(np.int64) - first


def read_gmsh(path):
    with open(path) as f:
        txt = f.read()
    nodes = txt.split("$Nodes\n", 1)[1].split("$EndNodes", 1)[0].split("\n", 1)[1]
    nodes = np.array(nodes.split(), float).reshape(-1, 4)
    tags = nodes[:, 0].astype(np.int64)
    index = np.full(tags.max() + 1, -1, np.int64)
    index[tags] = np.arange(len(tags))
    body = txt.split("$Elements\n", 1)[1].split("$EndElements", 1)[0].split("\n", 1)[1]
    words = np.array(body.split(), np.int64)
    if len(words) % 9 == 0 and np.all(words.reshape(-1, 9)[:, 1:3] == [4, 2]):
        tets = words.reshape(-1, 9)[:, 5:]  # only tetrahedra with two tags (the usual msh2 output)
    else:
        tets = [ln.split()[-4:] for ln in body.splitlines() if len(ln.split()) > 2 and ln.split()[1] == "4"]
    t = index[np.array(tets, np.int64)] if len(tets) else np.zeros((0, 4), np.int64)
    return nodes[:, 1:4], t


def read_vtu(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    ug = r.GetOutput()
    p = vtk_to_numpy(ug.GetPoints().GetData()).astype(float)
    types = vtk_to_numpy(ug.GetCellTypesArray())
    off = vtk_to_numpy(ug.GetCells().GetOffsetsArray())
    conn = vtk_to_numpy(ug.GetCells().GetConnectivityArray())
    if np.any(types != 10):
        raise RuntimeError("%d cells are not tetrahedra" % np.sum(types != 10))
    return p, conn[off[:-1, None] + np.arange(4)].astype(np.int64)


# ------------------------------------------------------------------------------------ scoring
def quality(p, t):
    """Signed volume, radius ratio 3 r_in / R_circ (1 for the regular tet) and the smallest
    dihedral angle (degrees) of every tet."""
    a = p[t[:, 0]]
    u, v, w = p[t[:, 1]] - a, p[t[:, 2]] - a, p[t[:, 3]] - a
    vw, wu, uv = np.cross(v, w), np.cross(w, u), np.cross(u, v)
    det = np.einsum("ij,ij->i", u, vw)  # 6 V
    # outward face normals (area vectors x2) of the faces opposite vertices 0..3, for det > 0
    n1, n2, n3 = -vw, -wu, -uv        # faces opposite vertices 1, 2, 3 (through vertex 0)
    n0 = -(n1 + n2 + n3)              # the four area vectors of a closed polyhedron sum to zero
    s = np.sign(det)[:, None]
    normals = [n0 * s, n1 * s, n2 * s, n3 * s]
    norms = [np.linalg.norm(n, axis=1) for n in normals]
    area2 = norms[0] + norms[1] + norms[2] + norms[3]  # 2 x total surface area
    num = np.linalg.norm((u * u).sum(1)[:, None] * vw + (v * v).sum(1)[:, None] * wu
                         + (w * w).sum(1)[:, None] * uv, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        r_in = np.abs(det) / area2                     # 3 V / A; four collinear points: 0 / 0
        R = num / (2 * np.abs(det))
        rr = np.where(det != 0, 3 * r_in / R, 0.0)
        dmin = np.full(len(t), 180.0)
        for i in range(4):
            for j in range(i + 1, 4):
                c = -np.einsum("ij,ij->i", normals[i], normals[j]) / (norms[i] * norms[j])
                dmin = np.minimum(dmin, np.degrees(np.arccos(np.clip(np.nan_to_num(c, nan=1.0), -1, 1))))
    return det / 6, np.nan_to_num(rr), dmin


def face_keys(f, n):
    """One sortable key per (sorted) face: an int64 when n^3 fits, else the 24 raw bytes."""
    f = np.ascontiguousarray(np.sort(f, axis=1), np.int64)
    if n ** 3 < 2 ** 62:
        return (f[:, 0] * n + f[:, 1]) * n + f[:, 2]
    return f.view(np.dtype((np.void, 24))).ravel()


def score(case, p, t):
    ip, it = case["endo"]
    ep, et = case["epi"]
    P = np.vstack([ip, ep])
    T = np.vstack([it, et + len(ip)])
    out = dict(points=len(p), tets=len(t))
    if len(t) == 0:
        out.update(valid=False, why="no tetrahedra")
        return out
    vol, rr, dmin = quality(p, t)
    pos, neg = int(np.sum(vol > 0)), int(np.sum(vol < 0))
    out.update(rr_mean=float(rr.mean()), rr_p01=float(np.percentile(rr, 1)), rr_min=float(rr.min()),
               dihedral_min=float(dmin.min()), dihedral_below_10=int(np.sum(dmin < 10)),
               inverted_or_flat=min(pos, neg) + int(np.sum(vol == 0)))
    # mesh points -> input points by coordinates; the others are Steiner points
    from scipy.spatial import cKDTree
    tol = 1e-9 * np.ptp(P, axis=0).max()
    dist, idx = cKDTree(P).query(p)
    on = dist <= tol
    gid = np.where(on, idx, len(P) + np.arange(len(p)))  # global ids: input point, else own
    coords = np.vstack([P, p])
    out["steiner_points"] = int(np.sum(~on))
    out["input_points_missing"] = int(len(P) - len(np.unique(idx[on])))
    n = len(P) + len(p)
    faces = gid[np.vstack([t[:, [1, 2, 3]], t[:, [0, 2, 3]], t[:, [0, 1, 3]], t[:, [0, 1, 2]]])]
    _, first, cnt = np.unique(face_keys(faces, n), return_index=True, return_counts=True)
    out["nonmanifold_faces"] = int(np.sum(cnt > 2))
    bfaces = faces[first[cnt == 1]]
    bkeys, ikeys = face_keys(bfaces, n), face_keys(T, n)
    out["input_faces_missing"] = int(np.sum(~np.isin(ikeys, bkeys)))
    extra = bfaces[~np.isin(bkeys, ikeys)]
    out["extra_boundary_faces"] = int(len(extra))
    bad_extra = len(extra)
    if case["open"] and len(extra):
        # the base: the extra boundary faces must tile the annulus between the two base loops
        A, B, C = coords[extra[:, 0]], coords[extra[:, 1]], coords[extra[:, 2]]
        ring = P[annulus(case)]
        zb = ring[:, :, 2].mean()
        if np.all(np.abs(ring[:, :, 2] - zb) <= 10 * tol):
            on_plane = np.all(np.abs(np.c_[A[:, 2], B[:, 2], C[:, 2]] - zb) <= 10 * tol, axis=1)
            area = 0.5 * np.abs(np.cross(B - A, C - A)[:, 2]).sum()
            ring_area = 0.5 * np.abs(np.cross(ring[:, 1] - ring[:, 0], ring[:, 2] - ring[:, 0])[:, 2]).sum()
            out["base_area_err"] = float(abs(area - ring_area) / ring_area)
            bad_extra = int(np.sum(~on_plane)) + (0 if out["base_area_err"] < 1e-6 else 1)
        else:
            # Base loops out of one plane (a tilted or curved cut, or each wall cut at its own
            # height): no area to compare, so the extra faces must join the two loops' own points
            # only and close the input surfaces into one surface, every edge in two faces.
            ip, it = case["endo"]
            ep, et = case["epi"]
            loops = np.concatenate([base_loop(ip, it), base_loop(ep, et) + len(ip)])
            off_loops = ~np.all(np.isin(extra, loops), axis=1)
            surface = np.vstack([T, extra])
            e = np.sort(np.vstack([surface[:, [0, 1]], surface[:, [1, 2]], surface[:, [2, 0]]]), axis=1)
            _, uses = np.unique(e[:, 0] * n + e[:, 1], return_counts=True)
            bad_extra = int(np.sum(off_loops)) + (0 if np.all(uses == 2) else 1)
    why = []
    if min(pos, neg) or np.any(vol == 0):
        why.append("%d inverted/flat" % out["inverted_or_flat"])
    if out["nonmanifold_faces"]:
        why.append("%d faces in >2 tets" % out["nonmanifold_faces"])
    if out["input_faces_missing"]:
        why.append("%d input faces missing" % out["input_faces_missing"])
    if bad_extra:
        why.append("%d boundary faces neither input nor base" % bad_extra if case["open"]
                   else "%d extra boundary faces" % bad_extra)
    if out["input_points_missing"]:
        why.append("%d input points missing" % out["input_points_missing"])
    out["valid"] = not why
    out["why"] = ", ".join(why)
    return out


# ------------------------------------------------------------------------------------ running
def run_tool(cmd, cwd, timeout):
    """Runs cmd under GNU time (its peak resident set size: rusage taken by this process would
    count the Python parent the child was forked from). Returns (status, wall seconds, peak RSS in
    MB, first stderr line, stdout)."""
    rss_file = os.path.join(cwd, "rss.txt")
    with open(os.path.join(cwd, "stdout.txt"), "w") as so, open(os.path.join(cwd, "stderr.txt"), "w") as se:
        t0 = time.monotonic()
        proc = subprocess.Popen(["/usr/bin/time", "-f", "%M", "-o", rss_file] + cmd, cwd=cwd, stdout=so,
                                stderr=se, start_new_session=True)
        try:
            proc.wait(timeout=timeout)
            status = None
        except subprocess.TimeoutExpired:
            # kill the tool, not GNU time, so that time still reports the peak memory so far
            try:
                with open("/proc/%d/task/%d/children" % (proc.pid, proc.pid)) as f:
                    for child in f.read().split():
                        os.kill(int(child), signal.SIGKILL)
                proc.wait(timeout=10)
            except (OSError, subprocess.TimeoutExpired):
                pass
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
            status = "TIMEOUT (%g s)" % timeout
        wall = time.monotonic() - t0
    with open(os.path.join(cwd, "stderr.txt"), errors="replace") as f:
        err = [ln.strip() for ln in f if ln.strip()]
    with open(os.path.join(cwd, "stdout.txt"), errors="replace") as f:
        out = f.read()
    mem, sig = float("nan"), None
    if os.path.exists(rss_file):
        for ln in open(rss_file):
            if ln.strip().isdigit():
                mem = int(ln) / 1024.0
            elif "terminated by signal" in ln:
                sig = int(ln.split()[-1])
    if status is None:
        if sig is not None:
            status = "CRASH (signal %d)" % sig
        elif proc.returncode != 0:
            status = "FAIL (exit %d)" % proc.returncode
        else:
            status = "ok"
    if status != "ok" and not err:  # tetgen and gmsh report errors on stdout
        err = [ln.strip() for ln in out.splitlines() if "rror" in ln or "xception" in ln][:1]
    return status, wall, mem, (err[0] if err else ""), out


def run_case(name, case, tools, args, work):
    d = os.path.join(work, name)
    os.makedirs(d, exist_ok=True)
    ip, it = case["endo"]
    ep, et = case["epi"]
    write_vtp(os.path.join(d, "endo.vtp"), ip, it)
    write_vtp(os.path.join(d, "epi.vtp"), ep, et)
    P = np.vstack([ip, ep])
    if case["open"]:
        T = np.vstack([it, et + len(ip), annulus(case)])
        write_smesh(os.path.join(d, "plc.smesh"), P, T, [])
        write_gmsh_inputs(d, P, [T])
    else:
        write_smesh(os.path.join(d, "plc.smesh"), P, np.vstack([it, et + len(ip)]), [ip.mean(axis=0)])
        write_gmsh_inputs(d, P, [et + len(ip), it])
    rows = []
    for tool in tools:
        td = os.path.join(d, tool)
        os.makedirs(td, exist_ok=True)
        for f in ("plc.smesh", "surf.msh", "mesh.geo"):
            if not os.path.exists(os.path.join(td, f)):
                os.link(os.path.join(d, f), os.path.join(td, f))
        if tool.startswith("myomesh"):
            endo_file, epi_file = case.get("files", ("../endo.vtp", "../epi.vtp"))
            cmd = [args.myomesh, "--endo", endo_file, "--epi", epi_file, "-o", "out.vtu", "--json"]
            if tool == "myomesh-delaunay":
                cmd += ["--method", "delaunay"]
            elif tool == "myomesh-quality":
                # Quality mode: interior points where a dihedral angle is under 18 degrees (the
                # Delaunay refinement; with interior edges bisected down to 1.5 x the mean surface
                # edge as well, ico-3 ended at 13.3 instead of 15.0 degrees, with more tets; one round of points).
                cmd += ["--method", "delaunay", "--target-dihedral-angle", "18"]
        elif tool == "tetgen-pY":
            cmd = ["tetgen", "-pY", "plc.smesh"]
        elif tool == "tetgen-pq":
            cmd = ["tetgen", "-pq1.4/15Y", "plc.smesh"]
        else:
            cmd = ["gmsh", "mesh.geo", "-3", "-algo", tool.split("-")[1], "-nt", str(args.gmsh_threads),
                   "-format", "msh2", "-o", "out.msh"]
        status, wall, mem, err, out = run_tool(cmd, td, args.timeouts[tool])
        row = dict(case=name, tool=tool, status=status, seconds=wall, peak_mb=mem, command=" ".join(cmd),
                   timeout=args.timeouts[tool])
        if status == "ok":
            try:
                if tool.startswith("myomesh"):
                    p, t = read_vtu(os.path.join(td, "out.vtu"))
                    row["myomesh_json"] = json.loads(out)
                elif tool.startswith("tetgen"):
                    p, t = read_tetgen(os.path.join(td, "plc.1"))
                else:
                    p, t = read_gmsh(os.path.join(td, "out.msh"))
                row.update(score(case, p, t))
                if not row["valid"] and row["tets"] == 0:
                    row["status"] = "FAIL (no tets)"
            except Exception as e:  # noqa: BLE001 -- a row, not a crash
                row["status"] = "FAIL (reading the mesh)"
                err = "%s: %s" % (type(e).__name__, e)
        row["error"] = err if row["status"] != "ok" else ""
        rows.append(row)
        print("  %-10s %-18s %8.2f s  %s" % (tool, row["status"], wall, row.get("tets", "") or row["error"][:80]),
              file=sys.stderr, flush=True)
        if not args.keep:
            shutil.rmtree(td, ignore_errors=True)
    return rows


# ------------------------------------------------------------------------------------ report
def g(x, f="%.3g"):
    return "-" if x is None else (f % x)


def ratios(by, mine):
    """The goal ratios of one MyoMesh row against TetGen -pY and the quality-mode peers."""
    lines = []
    label = {"myomesh": "MyoMesh", "myomesh-delaunay": "MyoMesh --method delaunay",
             "myomesh-quality": "MyoMesh quality mode"}[mine]
    m, t = by.get(mine), by.get("tetgen-pY")
    if m and t and m["status"] == "ok" and t["status"] == "ok" and m.get("tets") and t.get("tets"):
        ratio = lambda a, b: a / b if b else float("inf")  # noqa: E731
        lines.append("")
        # A radius ratio is at most 1 (the regular tet), so where TetGen's p01 is above 0.2 no
        # mesh of any kind reaches 5x it; the line says so rather than leave it as a miss.
        p01_goal = "goal >= 5x" if 5 * t["rr_p01"] <= 1 else "goal >= 5x: unattainable, 5 x %.3f > 1" % t["rr_p01"]
        lines.append(label + " / TetGen -pY: RR p01 %.3gx (%s), RR mean %.3f vs %.3f (%s), tets/s %.3gx "
                     "(goal >= 3x), peak memory %.2fx (goal <= 1)" % (
                         ratio(m["rr_p01"], t["rr_p01"]), p01_goal, m["rr_mean"], t["rr_mean"],
                         "above" if m["rr_mean"] > t["rr_mean"] else "NOT above",
                         ratio(m["tets"] / m["seconds"], t["tets"] / t["seconds"]), ratio(m["peak_mb"], t["peak_mb"])))
        if "seconds" in m.get("myomesh_json", {}):
            lines.append(label + " meshing alone (its --json \"seconds\", no start-up or I/O): %.2f s, %.0f tets/s" % (
                m["myomesh_json"]["seconds"], m["tets"] / max(m["myomesh_json"]["seconds"], 1e-9)))
        others = [by[k] for k in ("tetgen-pq", "gmsh-del3d", "gmsh-hxt") if k in by and by[k]["status"] == "ok"
                  and by[k].get("tets")]
        if others:
            best_d = max(o["dihedral_min"] for o in others)
            best_n = min(o["dihedral_below_10"] for o in others)
            lines.append(label + " vs best of TetGen -pq / gmsh: min dihedral %.2f° vs %.2f° (goal >=), tets < 10° %d vs "
                         "%d (goal <= half)" % (m["dihedral_min"], best_d, m["dihedral_below_10"], best_n))
    elif m and t:
        lines.append("")
        lines.append(label + " / TetGen -pY: no ratio (MyoMesh %s, TetGen -pY %s)" % (m["status"], t["status"]))
    return lines


def table(name, case, rows):
    ni, ne = len(case["endo"][1]), len(case["epi"][1])
    lines = ["### %s: %d endo + %d epi faces (%s%s)" % (name, ni, ne, case["note"], ", open base" if case["open"] else ""),
             "",
             "| tool | status | tets | Steiner | RR mean | RR p01 | RR min | min dihedral ° | tets < 10° | "
             "wall s | tets/s | peak MB | valid |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        ok = r["status"] == "ok"
        status = r["status"] if ok or not r["error"] else "%s: %s" % (r["status"], r["error"][:70].replace("|", "/"))
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %.2f | %s | %s | %s |" % (
            r["tool"], status, r.get("tets", "-") if ok else "-", r.get("steiner_points", "-") if ok else "-",
            g(r.get("rr_mean"), "%.3f"), g(r.get("rr_p01"), "%.3f"), g(r.get("rr_min"), "%.2g"),
            g(r.get("dihedral_min"), "%.2f"), r.get("dihedral_below_10", "-") if ok else "-", r["seconds"],
            g(r["tets"] / r["seconds"], "%.0f") if ok and r.get("tets") else "-",
            "-" if math.isnan(r["peak_mb"]) else "%.0f" % r["peak_mb"],
            ("yes" if r["valid"] else "NO: " + r["why"]) if ok and "valid" in r else "-"))
    by = {r["tool"]: r for r in rows}
    for mine in ("myomesh", "myomesh-delaunay", "myomesh-quality"):
        lines += ratios(by, mine)
    return "\n".join(lines) + "\n"


def write_plot(rows, path):
    """The scaling plot: to `path` when given, else to the README's plot when the rows hold every
    case of the scaling series."""
    cases = {r["case"] for r in rows if r["case"] in SCALING}
    if path is None:
        if cases != set(SCALING):
            print("scaling plot not written (not the whole series %s; --plot PATH writes it anyway)"
                  % " ".join(SCALING))
            return
        path = os.path.join(ROOT, "docs", "benchmark-scaling.png")
    if path and len(cases) >= 2:
        plot(rows, path)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for tool, marker in zip(TOOLS, "o*xsD^v"):
        pts = sorted((r["tets"], r["seconds"] / r["tets"] * 1e6) for r in rows
                     if r["tool"] == tool and r["case"] in SCALING and r["status"] == "ok" and r.get("tets"))
        failed = [r["case"] for r in rows if r["tool"] == tool and r["case"] in SCALING and r["status"] != "ok"]
        label = tool + (" (no mesh: %s)" % ", ".join(failed) if failed else "")
        if pts:
            ax.loglog(*zip(*pts), marker=marker, label=label)
        elif failed:
            ax.plot([], [], marker=marker, label=label)
    ax.set_xlabel("tetrahedra")
    ax.set_ylabel("wall time per tetrahedron (µs)")
    ax.set_title("Scaling on icosphere ellipsoid pairs (%s)" % ", ".join(c for c in SCALING))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("wrote " + path, file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="+", default=["all"],
                    help="case names, groups (all, main, scaling, quick; default all) or directories holding "
                         "endo.* and epi.* surfaces. Known: " + " ".join(ALL))
    ap.add_argument("--quick", action="store_true", help="the small cases only (%s)" % " ".join(QUICK))
    ap.add_argument("--tools", nargs="+", default=TOOLS, choices=TOOLS)
    ap.add_argument("--timeout", type=float, default=600, help="seconds per tool run (default 600)")
    ap.add_argument("--tool-timeout", action="append", default=[], metavar="TOOL=SECONDS",
                    help="another timeout for one tool, e.g. myomesh=120 (repeatable)")
    ap.add_argument("--myomesh", default=os.path.join(ROOT, "build", "bin", "myomesh"))
    ap.add_argument("--gmsh-threads", type=int, default=1)
    ap.add_argument("--work", help="directory for inputs and meshes (default: a temporary one)")
    ap.add_argument("--keep", action="store_true", help="keep the meshes in --work")
    ap.add_argument("--json", help="write every row to this JSON file")
    ap.add_argument("--csv", help="write every row to this CSV file")
    ap.add_argument("--plot", default=None,
                    help="scaling plot PNG (default: docs/benchmark-scaling.png, and only when the rows hold the "
                         "whole scaling series, so that a partial run does not replace the README's plot; '' for none)")
    ap.add_argument("--report", nargs="+", metavar="JSON",
                    help="run nothing: print the tables and write the plot from rows saved by --json (several "
                         "files are merged, the later one winning for the same case and tool)")
    args = ap.parse_args()
    if args.report:
        merged = {}
        for path in args.report:
            for r in json.load(open(path)):
                merged[(r["case"], r["tool"])] = r
        rows = list(merged.values())
        work = tempfile.mkdtemp(prefix="myomesh-bench-")
        try:
            for name in dict.fromkeys(r["case"] for r in rows):
                source = next((r["source"] for r in rows if r["case"] == name and r.get("source")), name)
                case = make_case(source, os.path.abspath(args.myomesh), work)
                print(table(name, case, [r for r in rows if r["case"] == name]))
        finally:
            shutil.rmtree(work, ignore_errors=True)
        write_plot(rows, args.plot)
        return
    args.timeouts = {t: args.timeout for t in TOOLS}
    for spec in args.tool_timeout:
        tool, _, sec = spec.partition("=")
        if tool not in TOOLS:
            sys.exit("--tool-timeout: unknown tool %s" % tool)
        args.timeouts[tool] = float(sec)
    groups = {"all": ALL, "main": MAIN, "scaling": SCALING, "quick": QUICK}
    names = []
    for c in (["quick"] if args.quick else args.cases):
        for n in groups.get(c, [c]):
            if n not in names:
                names.append(n)
    for exe in {"myomesh": args.myomesh, "tetgen-pY": "tetgen", "tetgen-pq": "tetgen", "gmsh-del3d": "gmsh",
                "gmsh-hxt": "gmsh"}.items():
        if exe[0] in args.tools and not shutil.which(exe[1]):
            sys.exit("%s not found (scripts/setup.sh installs tetgen and gmsh; --myomesh sets the mesher)" % exe[1])
    args.myomesh = os.path.abspath(args.myomesh)
    work = args.work or tempfile.mkdtemp(prefix="myomesh-bench-")
    os.makedirs(work, exist_ok=True)
    all_rows = []
    print("# MyoMesh benchmark: %s; timeouts %s; gmsh threads %d\n" % (
        time.strftime("%Y-%m-%d %H:%M"), ", ".join("%s %g s" % kv for kv in args.timeouts.items() if kv[0] in args.tools),
        args.gmsh_threads), flush=True)
    if "myomesh" in args.tools:
        print("myomesh: %s (modified %s)\n" % (args.myomesh, time.strftime(
            "%Y-%m-%d %H:%M", time.localtime(os.path.getmtime(args.myomesh)))), flush=True)
    try:
        for spec in names:
            name = case_name(spec)
            print("%s ..." % name, file=sys.stderr, flush=True)
            case = make_case(spec, args.myomesh, work)
            rows = run_case(name, case, args.tools, args, work)
            for r in rows:
                if case.get("source"):
                    r["source"] = case["source"]
            all_rows += rows
            print(table(name, case, rows), flush=True)
            if args.json:
                with open(args.json, "w") as f:
                    json.dump(all_rows, f, indent=1)
    finally:
        if not args.work:
            shutil.rmtree(work, ignore_errors=True)
    if args.csv:
        keys = ["case", "tool", "status", "tets", "points", "steiner_points", "rr_mean", "rr_p01", "rr_min",
                "dihedral_min", "dihedral_below_10", "seconds", "peak_mb", "valid", "why", "error", "command"]
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, keys, extrasaction="ignore")
            w.writeheader()
            w.writerows(all_rows)
    write_plot(all_rows, args.plot)


if __name__ == "__main__":
    main()
