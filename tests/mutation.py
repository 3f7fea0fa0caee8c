"""Mutation check: does the test suite catch small deliberate bugs?

A fixed list of small mutations (each a 1 % change of a coefficient or a flipped sign) across
derive/, generated/ and runtime/. Each one is applied in a scratch copy of the tree under
/tmp (the worktree is never touched; ``.venv`` is symlinked), regenerated where the mutation
is in derive/ (``python -m derive --model X --force``), and the tests relevant to it run
there. A generated file's content hash is rewritten after the edit (:func:`rehash`), so the
mutant meets the physics tests rather than the tamper check; each line of the report names
the test that caught the mutant. A mutation *survives* when those tests still pass: the
suite did not notice the bug.

    python tests/mutation.py                 # all mutations (~20-40 min on 2 cores)
    python tests/mutation.py --only rk4_weight,factor_min_x100
    python tests/mutation.py --list
    make mutation

Exit status 1 if any mutation survived or could not be applied (the target text moved: edit
the list). Results go to stdout and ``out/mutation.json``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# Test groups (paths relative to the tree root); each mutation runs the groups that cover it.
PHYSICS = ["tests/physics"]
SYMBOLIC = ["tests/symbolic"]
# (fast, independent references first: pytest -x stops at the first failure)
WMR_KERNELS = ["tests/numeric/test_wmr_kernels_vs_geometry.py",
               "tests/numeric/test_wmr_kernels.py",
               # the one-state bodies hoist parameter-only terms: a mutant of a batched body
               # alone meets the one-state-equals-batch check
               "tests/numeric/test_numpy_kernels.py"]
CONTROL = ["tests/scenarios/test_initial_state.py", "tests/scenarios/test_singular_events.py",
           "tests/numeric/test_path_following_numeric.py",
           "tests/numeric/test_path_following_law.py", "tests/golden/test_golden.py",
           "tests/scenarios/test_paper000.py"]
SWEEP = ["tests/sweep"]
MM = ["tests/manipulators/test_mm_wheel_rates.py", "tests/manipulators"]
WEAK = ["tests/robustness/test_mutant_weaknesses.py"]  # issue 22's audit: what had survived
C = ["tests/ckernels/test_c_vs_numpy.py"]


@dataclass(frozen=True)
class Mutation:
    """Replace ``old`` by ``new`` in ``path`` (a regex if ``regex``), only inside the bodies of
    the generated kernel ``within`` (its ``_<name>_single``, ``_<name>_constants``,
    ``_<name>_rows`` and ``<name>`` functions) if given;
    every occurrence there. ``regen``: model to regenerate after a derive/ mutation."""

    id: str
    path: str
    old: str
    new: str
    tests: tuple[str, ...]
    within: str | None = None
    regex: bool = False
    regen: str | None = None
    note: str = ""


def M(id, path, old, new, *groups, **kw):  # noqa: A002, N802
    return Mutation(id, path, old, new, tuple(t for g in groups for t in g), **kw)


WMR_PY = "generated/wmr/kernels.py"
DDMM_PY = "generated/ddmm/kernels.py"
CLMM_PY = "generated/clmm/kernels.py"

MUTATIONS: tuple[Mutation, ...] = (
    # ---- derive/: the engine (regenerated, so the kernel tests see the mutation too)
    M("kinetic_energy_x1.01", "derive/derivation.py",
      "T = sp.factor_terms(sp.Add(*(M_red[j, k] * (sp.S.Half",
      "T = sp.factor_terms(sp.Rational(101, 100) * sp.Add(*(M_red[j, k] * (sp.S.Half",
      PHYSICS, SYMBOLIC, regen="wmr", note="issue 14: T x 1.01 in the derivation"),
    M("mass_matrix_rotation_x1.01", "derive/mechanics/lagrangian.py",
      "M += weight * (row_x.T * row_x)\n        if row_y is not None:",
      "M += weight * (row_x.T * row_x) * (sp.Rational(101, 100) if row_y is None else 1)\n"
      "        if row_y is not None:", PHYSICS, SYMBOLIC, regen="wmr"),
    M("christoffel_sign", "derive/mechanics/lagrangian.py",
      "(dM[k][i, j] + dM[j][i, k] - dM[i][j, k])", "(dM[k][i, j] + dM[j][i, k] + dM[i][j, k])",
      PHYSICS, SYMBOLIC, MM, regen="ddmm"),
    M("reduced_frame_rate_sign", "derive/mechanics/reduced.py",
      "a = a + rates[l_] * sp.Matrix([-G[1, j], G[0, j]])",
      "a = a - rates[l_] * sp.Matrix([-G[1, j], G[0, j]])", PHYSICS, SYMBOLIC, regen="wmr"),
    # ---- generated/: every kernel family of the three models (edited directly)
    M("wmr_plant_wheel_inertia", WMR_PY, "_tmp10 = I_w + ", "_tmp10 = 1.01*I_w + ",
      PHYSICS, WMR_KERNELS, within="forward_dynamics"),
    M("wmr_plant_vprime", WMR_PY, "1 / 4 * _tmp6 * d * m_c", "1.01 / 4 * _tmp6 * d * m_c",
      PHYSICS, WMR_KERNELS, within="forward_dynamics", note="V' of the plant, wmr (M' constant)"),
    M("wmr_plant_qdot", WMR_PY, r"_qdot_0_0 = _tmp15\*", "_qdot_0_0 = 1.01*_tmp15*", CONTROL,
      within="forward_dynamics", regex=True, note="x0' of the plant: constraint on the states"),
    M("c_wmr_plant_vprime", "generated/wmr/kernels.c",
      "const double _tmp16 = (1.0/4.0)*_tmp12*_tmp6*d*m_c*(r*r*r);",
      "const double _tmp16 = (1.01/4.0)*_tmp12*_tmp6*d*m_c*(r*r*r);", C,
      note="C kernel (rebuilt)"),
    M("wmr_mass_matrix", WMR_PY, r"\bm_w\b(?!,)", "1.01*m_w", PHYSICS, WMR_KERNELS,
      within="mass_matrix", regex=True),
    M("wmr_kinetic_energy", WMR_PY, "_tmp6 = (1/2)*I_w", "_tmp6 = (1.01/2)*I_w", PHYSICS,
      WMR_KERNELS, within="kinetic_energy"),
    M("wmr_linearizing_torque_vprime", WMR_PY, "1 / 4 * _tmp3 * d * m_c",
      "1.01 / 4 * _tmp3 * d * m_c", PHYSICS, CONTROL, within="linearizing_torque"),
    M("wmr_circle_output_radius", WMR_PY, ") - R\n", ") - 1.01*R\n", WMR_KERNELS,
      within="circle_output"),
    M("wmr_circle_law", WMR_PY, "(1/2)*r", "(1.01/2)*r", CONTROL, WMR_KERNELS,
      within="circle_law"),
    M("wmr_line_law", WMR_PY, "(1/2)*r", "(1.01/2)*r", CONTROL, WMR_KERNELS,
      within="line_law"),
    M("wmr_circle_modified_law", WMR_PY, "(1/2)*r", "(1.01/2)*r", CONTROL, WMR_KERNELS,
      within="circle_modified_law"),
    M("wmr_circle_decoupling", WMR_PY, "(1/2)*r", "(1.01/2)*r", PHYSICS, WMR_KERNELS,
      within="circle_decoupling"),
    M("wmr_line_drift", WMR_PY, "(1/2)*r", "(1.01/2)*r", PHYSICS, WMR_KERNELS,
      within="line_drift"),
    M("wmr_circle_det_factors", WMR_PY, "1 / 2 * r", "1.01 / 2 * r", WMR_KERNELS,
      within="circle_det_factors"),
    M("wmr_lookahead_output", WMR_PY, r"\bL\*", "1.01*L*", PHYSICS, WMR_KERNELS,
      within="lookahead_output", regex=True),
    M("wmr_null_space", WMR_PY, "(1/2)*r", "(1.01/2)*r", PHYSICS, WMR_KERNELS, within="null_space"),
    M("ddmm_forward_dynamics_m1", DDMM_PY, r"\bm1\b(?!,)", "1.01*m1", PHYSICS, MM,
      within="forward_dynamics", regex=True),
    M("ddmm_task_output_l1", DDMM_PY, r"\bl1\b(?!,)", "1.01*l1", MM, within="task_output",
      regex=True),
    M("ddmm_task_operational_bias", DDMM_PY, r"\bm2\b(?!,)", "1.01*m2", MM,
      within="task_operational_bias", regex=True),
    M("ddmm_task_linearizing_torque", DDMM_PY, r"\bm2\b(?!,)", "1.01*m2", MM,
      within="task_linearizing_torque", regex=True),
    M("clmm_forward_dynamics_m0", CLMM_PY, r"\bm0\b(?!,)", "1.01*m0", PHYSICS, MM,
      within="forward_dynamics", regex=True),
    M("clmm_task_decoupling_l2", CLMM_PY, r"\bl2\b(?!,)", "1.01*l2", MM, within="task_decoupling",
      regex=True),
    # ---- runtime/: integrators, controllers, paths, planners, monitor, sweep
    M("rk4_weight", "runtime/integrate.py", "(k1 + 2.0 * k2 + 2.0 * k3 + k4)",
      "(k1 + 2.02 * k2 + 2.0 * k3 + k4)", CONTROL),
    M("gain_k1", WMR_PY, r"\bk1\b(?!,)", "1.01*k1", CONTROL, within="circle_modified_law",
      regex=True, note="issue 20: the gains are in the generated law"),
    M("gain_k2", WMR_PY, r"\bk2\b(?!,)", "1.01*k2", CONTROL, within="circle_law", regex=True),
    M("gain_k3", WMR_PY, r"\bk3\b(?!,)", "1.01*k3", CONTROL, within="circle_law", regex=True),
    M("a1_weight", "runtime/controllers/path_following.py",
      "a1 = np.maximum(0.5 * (1.0 + x0x * ux + x0y * uy)",
      "a1 = np.maximum(0.505 * (1.0 + x0x * ux + x0y * uy)", CONTROL),
    M("a2_sign", "runtime/controllers/path_following.py",
      "a2 = np.where(ux * xiy - uy * xix >= 0.0, 1.0, -1.0)",
      "a2 = np.where(ux * xiy - uy * xix >= 0.0, -1.0, 1.0)", CONTROL),
    M("circle_projection_radius", "runtime/paths.py", "dist, tx, ty = rho - c,",
      "dist, tx, ty = rho - 1.01 * c,", CONTROL),
    M("line_constant_C", "runtime/paths.py", "np.where(line, d * a - c * b, c)",
      "np.where(line, d * a - 1.01 * c * b, c)", CONTROL),
    M("temporary_radius_case1", "runtime/temporary_path.py", "Rt = y1 + opts.margin",
      "Rt = 1.01 * y1 + opts.margin", CONTROL),
    M("temporary_radius_case2", "runtime/temporary_path.py", "Rt = 0.5 * (R + rho)",
      "Rt = 0.505 * (R + rho)", CONTROL),
    M("temporary_radius_case3", "runtime/temporary_path.py",
      "Rt = max(opts.line_gain * e + opts.line_offset", "Rt = max(1.01 * opts.line_gain * e + "
      "opts.line_offset", CONTROL),
    M("factor_min_x100", "runtime/singularity.py", "factor_min: float = 1e-3",
      "factor_min: float = 1e-1", CONTROL, note="issue 14: monitor threshold 100x"),
    M("cond_x1.01", "runtime/singularity.py", "cond = (f2 + np.sqrt(",
      "cond = (1.01 * f2 + np.sqrt(", CONTROL, WMR_KERNELS),
    M("monitor_sign_change_ignored", "runtime/singularity.py",
      "code = np.where(crossed, SIGN_CHANGE, 0)", "code = np.where(crossed, 0, 0)", CONTROL,
      note="issue 12: the monitor's test, once over rows"),
    M("initial_heading_from_pose", WMR_PY, "_tmp2 = _tmp1*pose_heading",
      "_tmp2 = 1.01*_tmp1*pose_heading", CONTROL, within="state_from_pose",
      note="issue 12: the model's pose map (was typed into runtime/)"),
    M("mass_scale_only_first_mass", "runtime/sweep/spec.py",
      'return list(kernels.manifest(sc.get("plant", {}).get("model", "wmr"))["mass_params"])',
      'return list(kernels.manifest(sc.get("plant", {}).get("model", "wmr"))["mass_params"])[:1]',
      SWEEP, note="issue 14: model-error sweep scales only m_c"),
    M("outcome_direction_sign", "runtime/batch.py",
      'return "converged" if direction != "against" else "wrong_direction"',
      'return "converged" if direction != "along" else "wrong_direction"', SWEEP),
    M("crack_wheel_rate_x1.01", "runtime/crack_sealing/planner.py",
      "omega = np.asarray(rate, float)", "omega = 1.01 * np.asarray(rate, float)", MM,
      note="issue 14: planner's wheel rate omega off by 1 %"),
    # ---- issue 22's audit: the four survivors, each now met by tests/robustness
    M("record_every_floor", "runtime/estimate.py", "int(math.ceil(estimate.memory / budget))",
      "int(math.floor(estimate.memory / budget))", WEAK, note="issue 22: floor, not ceiling"),
    M("pose_map_length_gt", "derive/mechanics/checks.py", "if got != n:", "if got > n:", WEAK,
      note="issue 22: only a too-long pose map was refused"),
    M("ddmm_forward_speed_x1.01", DDMM_PY, "(1/2)*r*(theta_l_dot + theta_r_dot)",
      "(1.01/2)*r*(theta_l_dot + theta_r_dot)", WEAK, ["tests/numeric/test_numpy_kernels.py"],
      within="observables",
      note="issue 22: a declared observable of a model other than wmr"),
    M("content_hash_8_digits", "runtime/package/integrity.py",
      "hexdigest() != m.group(1).decode():", "hexdigest()[:8] != m.group(1).decode()[:8]:",
      WEAK, note="issue 22: a changed tail of a content hash"),
    M("mm_control_kv", "runtime/crack_sealing/control.py",
      "accel = xd_ddot + self.kv * (xd_dot - x_dot)", "accel = xd_ddot + 1.01 * self.kv * "
      "(xd_dot - x_dot)", MM),
)


def _copy_tree(dst: Path) -> None:
    skip = {".venv", ".git", "out", ".pytest_cache", ".hypothesis", "build", ".ruff_cache"}

    def ignore(folder, names):
        return [n for n in names if n in skip or n == "__pycache__" or n.endswith(".egg-info")]

    shutil.copytree(ROOT, dst, ignore=ignore, symlinks=True)
    os.symlink(os.path.realpath(ROOT / ".venv"), dst / ".venv")


def _kernel_spans(text: str, name: str) -> list[tuple[int, int]]:
    spans = []
    heads = rf"^def (_{name}_single|_{name}_constants|_{name}_rows|{name})\("
    for m in re.finditer(heads, text, flags=re.M):
        end = text.find("\ndef ", m.end())
        spans.append((m.start(), len(text) if end < 0 else end))
    return spans


def apply(mut: Mutation, tree: Path) -> int:
    """Apply ``mut`` in ``tree``; returns the number of replacements (0: not applicable)."""
    f = tree / mut.path
    text = f.read_text()
    pattern = mut.old if mut.regex else re.escape(mut.old)
    spans = _kernel_spans(text, mut.within) if mut.within else [(0, len(text))]
    count, out, pos = 0, [], 0
    for a, b in spans:
        body, k = re.subn(pattern, lambda _m: mut.new, text[a:b])
        out += [text[pos:a], body]
        pos, count = b, count + k
    out.append(text[pos:])
    f.write_text("".join(out))
    return count


_CONTENT = re.compile(r"^([#/%]+ content:  sha256:)[0-9a-f]{64}$", re.M)
_HEADER_LINES = 6


def rehash(path: Path) -> bool:
    """Rewrite the content hash in the generated header of ``path`` to match its edited body
    (as ``make derive`` would have written it), so that a generated-code mutant meets the
    physics tests, not the tamper check (runtime/package/integrity.py). False if it has no
    header."""
    text = path.read_text()
    lines = text.split("\n", _HEADER_LINES)
    if len(lines) <= _HEADER_LINES or not _CONTENT.search("\n".join(lines[:_HEADER_LINES])):
        return False
    digest = hashlib.sha256(lines[_HEADER_LINES].encode()).hexdigest()
    head = _CONTENT.sub(lambda m: m.group(1) + digest, "\n".join(lines[:_HEADER_LINES]))
    path.write_text(head + "\n" + lines[_HEADER_LINES])
    return True


def run_one(mut: Mutation, keep: bool = False) -> dict:
    t0 = time.perf_counter()
    tree = Path(tempfile.mkdtemp(prefix=f"nhgen-mut-{mut.id}-"))
    shutil.rmtree(tree)
    res = {"id": mut.id, "path": mut.path, "note": mut.note, "tests": list(mut.tests)}
    try:
        _copy_tree(tree)
        n = apply(mut, tree)
        res["replacements"] = n
        if n == 0:
            res["status"] = "not applicable"
            return res
        if mut.path.startswith("generated/"):
            res["rehashed"] = rehash(tree / mut.path)
        env = dict(os.environ, PYTHONHASHSEED="0", MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
        py = str(tree / ".venv" / "bin" / "python")
        if mut.regen:
            r = subprocess.run([py, "-m", "derive", "--model", mut.regen, "--force"], cwd=tree,
                               env=env, capture_output=True, text=True)
            if r.returncode != 0:  # the engine itself refused the mutated model: caught
                res["status"] = "caught"
                res["by"] = "derive: " + (r.stderr.strip().splitlines() or ["?"])[-1][:200]
                return res
        cmd = [py, "-m", "pytest", "-x", "-q", "-m", "not slow", "-p", "no:cacheprovider",
               *mut.tests]
        r = subprocess.run(cmd, cwd=tree, env=env, capture_output=True, text=True)
        if r.returncode == 0:
            res["status"] = "SURVIVED"
        elif r.returncode == 1:
            res["status"] = "caught"
            failed = [ln for ln in r.stdout.splitlines() if ln.startswith(("FAILED", "ERROR"))]
            res["by"] = failed[0][:200] if failed else r.stdout.strip().splitlines()[-1][:200]
        else:
            res["status"] = f"error (pytest exit {r.returncode})"
            res["by"] = r.stdout[-400:] + r.stderr[-400:]
        return res
    finally:
        res["seconds"] = round(time.perf_counter() - t0, 1)
        if not keep:
            shutil.rmtree(tree, ignore_errors=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", help="comma-separated mutation ids")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--keep", action="store_true", help="keep the scratch trees")
    ap.add_argument("--json", default=str(ROOT / "out" / "mutation.json"))
    a = ap.parse_args(argv)
    muts = MUTATIONS
    if a.only:
        want = a.only.split(",")
        unknown = set(want) - {m.id for m in MUTATIONS}
        if unknown:
            print(f"--only: unknown mutation ids {sorted(unknown)}", file=sys.stderr)
            return 2
        muts = tuple(m for m in MUTATIONS if m.id in want)
    if a.list:
        for m in muts:
            print(f"{m.id:40s} {m.path}")
        return 0
    results = []
    for i, m in enumerate(muts, 1):
        r = run_one(m, a.keep)
        results.append(r)
        print(f"[{i:2d}/{len(muts)}] {r['status']:15s} {m.id:38s} {r['seconds']:6.1f} s  "
              f"{r.get('by', '')}", flush=True)
    bad = [r for r in results if r["status"] != "caught"]
    print(f"\n{len(results) - len(bad)} of {len(results)} mutations caught; "
          f"{len(bad)} not: {', '.join(r['id'] + ' (' + r['status'] + ')' for r in bad) or '-'}")
    Path(a.json).parent.mkdir(parents=True, exist_ok=True)
    Path(a.json).write_text(json.dumps(results, indent=1) + "\n")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
