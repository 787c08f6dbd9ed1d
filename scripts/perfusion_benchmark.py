#!/usr/bin/env python3
"""Adaptive subdivision against uniform refinement of the same mesh: tetrahedra needed to reach a
given L2 error of the mesh-interpolated perfusion against the image (PerfusionL2Error, RMS in
percentage points of the reference, by quadrature in the filter), with either subdivision
criterion (vertex variance, the paper's; interpolation error at edge midpoints, cutting the
longest edge or the edge missed most; both also with the interior points relocated,
--relocate-points, at the default quality floor and the first at 0.2; and uniform refinement
relocated as well, for the relocation's own gain and the subdivision's share when both
relocate), the quality of every mesh, and the defect
extent against the thresholds. Runs the built myomesh CLI on the phantom with its synthetic SPECT.

    /usr/bin/python3 scripts/perfusion_benchmark.py [--myomesh build/bin/myomesh]

Prints markdown tables (used in README.md)."""
import argparse
import json
import math
import os
import subprocess
import tempfile


def run(myomesh, args):
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run([myomesh, "--phantom", "--json", "--perfusion-error", "-o",
                              os.path.join(tmp, "m.vtu")] + args,
                             capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def quality(j):
    """Mean radius ratio, smallest dihedral angle and tets under 10 degrees of a run."""
    return (j["RadiusRatioMean"], j["MinDihedralAngleMinimum"], j["TetrahedraWithDihedralBelow10"])


def tets_for(curve, target):
    """Tetrahedra needed to reach `target` error, interpolated log-log along a (tets, error)
    curve sorted by tets; None when the curve never gets there."""
    curve = sorted(curve)
    for (n0, e0), (n1, e1) in zip(curve, curve[1:]):
        if e0 <= target:
            return n0
        if e1 <= target < e0:
            t = (math.log(e0) - math.log(target)) / (math.log(e0) - math.log(e1))
            return math.exp(math.log(n0) + t * (math.log(n1) - math.log(n0)))
    return curve[-1][0] if curve and curve[-1][1] <= target else None


def ratio_row(target, base, curves, extra=()):
    """A table row: the target, the tets `base` needs, `extra` cells, then each curve's tets and
    base's tets over them."""
    u = tets_for(base, target)
    cells = ["%.3f" % target, "%.0f" % u if u else "not reached"] + list(extra)
    for curve in curves:
        a = tets_for(curve, target)
        cells += ["%.0f" % a if a else "not reached", "%.1f" % (u / a) if u and a else "-"]
    return "| " + " | ".join(cells) + " |"


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--myomesh", default=os.path.join(os.path.dirname(__file__), "..", "build", "bin", "myomesh"))
    parser.add_argument("--max-level", type=int, default=6, help="deepest uniform level")
    args = parser.parse_args()

    images = [("clinical blur (FWHM 12 mm at human size)", []),
              ("ideal (no blur, no noise)", ["--phantom-fwhm", "0"])]
    for title, image in images:
        uniform, relocated = [], []
        for level in range(0, args.max_level + 1):
            j = run(args.myomesh, image + ["--variance-threshold", "-1", "--max-subdivision-level", str(level)])
            uniform.append((j["NumberOfTetrahedra"], j["PerfusionL2Error"], j["DefectExtent"], quality(j)))
            # The same uniform meshes with their interior points moved: how much of the gain is
            # the relocation's alone.
            j = run(args.myomesh, image + ["--variance-threshold", "-1", "--max-subdivision-level", str(level),
                                           "--relocate-points"])
            relocated.append((j["NumberOfTetrahedra"], j["PerfusionL2Error"], j["DefectExtent"], quality(j)))
        def by_error(label, extra):
            return ("interpolation error%s > %%g" % label, "interpolation-error",
                    "--interpolation-error-threshold", (20, 10, 5, 2.5, 1.25, 0.6, 0.3), extra)
        largest, relocate = ["--subdivision-edge", "largest-error"], ["--relocate-points"]
        criteria = [("variance > %g", "variance", "--variance-threshold", (400, 100, 25, 5, 1, 0.2), []),
                    by_error("", []),
                    by_error(", largest-error edge", largest),
                    by_error(", relocated", relocate),
                    by_error(", largest-error edge, relocated", largest + relocate),
                    by_error(", relocated, floor 0.2", relocate + ["--relocation-quality-floor", "0.2"])]
        adaptive = {}
        for label, criterion, option, thresholds, extra in criteria:
            adaptive[label] = []
            for threshold in thresholds:
                j = run(args.myomesh, image + extra + ["--subdivision-criterion", criterion, option, str(threshold),
                                                        "--max-subdivision-level", str(args.max_level + 4)])
                adaptive[label].append((threshold, j["NumberOfTetrahedra"], j["PerfusionL2Error"],
                                        j["DefectExtent"], j["TrueDefectExtent"], quality(j)))
        truth = adaptive[criteria[0][0]][0][4]
        print("### %s; true defect extent %.3f %%\n" % (title, truth))
        print("| refinement | tets | L2 error (% points) | defect extent % | error (pp) "
              "| mean radius ratio | min dihedral ° | tets under 10° |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        row = "| %s | %d | %.3f | %.3f | %+.3f | %.3f | %.2f | %d |"
        for level, (n, e, x, q) in enumerate(uniform):
            print(row % (("uniform, level %d" % level, n, e, x, x - truth) + q))
        for level, (n, e, x, q) in enumerate(relocated):
            print(row % (("uniform, level %d, relocated" % level, n, e, x, x - truth) + q))
        for label, series in adaptive.items():
            for threshold, n, e, x, _, q in series:
                print(row % (("adaptive, " + label % threshold, n, e, x, x - truth) + q))
        print()
        ucurve = [(n, e) for n, e, _, _ in uniform]
        # Each series starts from the unrefined mesh, relocated where the series relocates.
        acurves = {label: [(n, e) for _, n, e, _, _, _ in series] +
                   [(relocated[0][0], relocated[0][1]) if "relocated" in label else (uniform[0][0], uniform[0][1])]
                   for label, series in adaptive.items()}
        names = [label.split(" >")[0] for label in acurves]
        print("| target L2 error | uniform tets | " + " | ".join("%s tets | ratio" % n for n in names) + " |")
        print("|---:|---:|" + "---:|---:|" * len(names))
        lo = max(min(e for _, e in ucurve), max(min(e for _, e in c) for c in acurves.values()))
        hi = uniform[0][1]
        targets = [hi * (lo / hi) ** (k / 4.0) for k in range(1, 5)]
        for target in targets:
            print(ratio_row(target, ucurve, acurves.values()))
        print()
        # Uniform refinement relocated (default floor) against plain uniform refinement: the
        # relocation's own gain; and the relocated series at the default floor against it: the
        # subdivision's own share when both relocate.
        rcurve = [(n, e) for n, e, _, _ in relocated]
        moved = [label for label in acurves if "relocated" in label and "floor" not in label]
        print("| target L2 error | uniform, relocated tets | ratio to uniform | " +
              " | ".join("%s tets | ratio" % label.split(" >")[0] for label in moved) + " |")
        print("|---:|---:|---:|" + "---:|---:|" * len(moved))
        for target in targets:
            u, plain = tets_for(rcurve, target), tets_for(ucurve, target)
            gain = "%.1f" % (plain / u) if u and plain else "-"
            print(ratio_row(target, rcurve, [acurves[label] for label in moved], [gain]))
        print()

if __name__ == "__main__":
    main()
