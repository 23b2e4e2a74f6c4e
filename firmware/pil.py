"""``python -m firmware.pil`` (``make pil-test``): the whole control step on a Cortex-M4F under QEMU, closed on a plant.

For each craft (default open_frame_uuv and rexrov, or --craft), builds firmware/pil_loop.c twice:
for the M4F (controller in float, <name>_f32; plant in double, <name>) with the firmware flags of
firmware/m4f.py, run on qemu-system-arm -M mps2-an386, and for the host with gcc (controller and
plant in double, <name>), run natively. Both print the same samples (exact double bits); per law
(tau_body, tau_inertial) the float-on-target trajectory must stay within TOLERANCE of the host
double one at every sample, and both must end within CONVERGED of the setpoint. One line per
craft and law, then ``N passed, M failed``; exit status 0 when all pass, 1 otherwise. A run that
checks nothing (no craft) fails. Missing tools: one line, exit status 1 under CI=true, 0 (skipped)
otherwise.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from firmware import m4f

PROGRAM = m4f.FIRMWARE / "pil_loop.c"
HOST_CC = "gcc"
#: The crafts of make pil-test: one 3-DOF (x, y, psi) and one 6-DOF (x, y, z, phi, theta, psi).
DEFAULT_CRAFTS = ("open_frame_uuv", "rexrov")
LAWS = ("body", "inertial")
#: Setpoint per number of DOF (from rest at eta = 0): the heading turns by 120 degrees, the position steps.
SETPOINTS = {
    3: (4.0, -3.0, math.radians(120.0)),
    6: (4.0, -3.0, 2.0, 0.0, 0.0, math.radians(120.0)),
}
#: Indices of the angles in eta (wrapped before a setpoint error is taken).
ANGLES = {3: (2,), 6: (3, 4, 5)}
#: Largest allowed deviation of the float-on-target trajectory from the host double one, at every sample:
#: 4 float ulps of the scenario's largest coordinate, position (|x| <= 4 m: ulp 2^-21 m) and angle
#: (|psi| <= 2.09 rad: ulp 2^-22 rad). Why this holds for float: docs/firmware.md ("Processor in the loop").
TOLERANCE = {"position": 4 * 2.0**-21, "angle": 4 * 2.0**-22}
#: Final distance to the setpoint that counts as converged: position (m), angle (rad).
CONVERGED = {"position": 1e-3, "angle": 1e-3}


@dataclass
class Trajectory:
    """The samples of one law's closed loop: step -> (eta, nu, tau); steps run, whether every call returned OK."""

    samples: dict[int, tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...]]] = field(default_factory=dict)
    steps: int = -1
    ok: bool = False


def _double(word: str) -> float:
    return struct.unpack("<d", int(word, 16).to_bytes(8, "little"))[0]


def parse(text: str, dof: int) -> dict[str, Trajectory]:
    """The sample lines ``S <law> <step> <eta> <nu> <tau>`` and closing lines ``E <law> <steps> ok|error``."""
    out: dict[str, Trajectory] = {}
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 3 + 3 * dof and parts[0] == "S":
            v = tuple(_double(w) for w in parts[3:])
            out.setdefault(parts[1], Trajectory()).samples[int(parts[2])] = (v[:dof], v[dof : 2 * dof], v[2 * dof :])
        elif len(parts) == 4 and parts[0] == "E":
            t = out.setdefault(parts[1], Trajectory())
            t.steps, t.ok = int(parts[2]), parts[3] == "ok"
    return out


def wrap(a: float) -> float:
    """An angle in [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _split(v: Sequence[float], dof: int) -> tuple[float, float]:
    """Largest |component| of the position part and of the angle part of an eta difference."""
    angles = ANGLES[dof]
    pos = max(abs(x) for i, x in enumerate(v) if i not in angles)
    ang = max(abs(wrap(v[i])) for i in angles)
    return pos, ang


@dataclass(frozen=True)
class Row:
    """One craft and law: deviation of the target trajectory from the host one and final errors of both."""

    craft: str
    law: str
    passed: bool
    detail: str

    def line(self) -> str:
        return f"{self.craft:<16} {self.law:<9} {'PASS' if self.passed else 'FAIL'}  {self.detail}"


def compare(craft: str, dof: int, law: str, host: Trajectory | None, target: Trajectory | None) -> Row:
    """The check of one law: both runs complete and OK, same samples, deviation within TOLERANCE, both converged."""
    if host is None or target is None:
        return Row(craft, law, False, f"no samples from the {'host' if host is None else 'target'} run")
    if not (host.ok and target.ok) or host.steps != target.steps or host.steps <= 0:
        return Row(craft, law, False, f"incomplete run: host {host.steps} steps ok={host.ok}, target {target.steps} steps ok={target.ok}")
    if set(host.samples) != set(target.samples) or len(host.samples) < 10:
        return Row(craft, law, False, f"sample steps differ or too few ({len(host.samples)} host, {len(target.samples)} target)")
    dev_pos = dev_ang = score = 0.0
    worst = 0
    for step, (eta_h, _nu_h, _tau_h) in sorted(host.samples.items()):
        p, a = _split([x - y for x, y in zip(target.samples[step][0], eta_h)], dof)
        if max(p / TOLERANCE["position"], a / TOLERANCE["angle"]) > score:
            score, worst = max(p / TOLERANCE["position"], a / TOLERANCE["angle"]), step
        dev_pos, dev_ang = max(dev_pos, p), max(dev_ang, a)
    setpoint = SETPOINTS[dof]
    final = {}
    for name, traj in (("host", host), ("target", target)):
        eta = traj.samples[traj.steps][0]
        final[name] = _split([x - s for x, s in zip(eta, setpoint)], dof)
    within = dev_pos <= TOLERANCE["position"] and dev_ang <= TOLERANCE["angle"]
    converged = all(p <= CONVERGED["position"] and a <= CONVERGED["angle"] for p, a in final.values())
    detail = (
        f"deviation target-host {dev_pos:.2e} m, {dev_ang:.2e} rad (tolerance {TOLERANCE['position']:.1e} m, {TOLERANCE['angle']:.1e} rad"
        f", largest at step {worst}); "
        f"final error host {final['host'][0]:.2e} m, {final['host'][1]:.2e} rad, target {final['target'][0]:.2e} m, {final['target'][1]:.2e} rad"
        f" (bound {CONVERGED['position']:.0e} m, {CONVERGED['angle']:.0e} rad); {host.steps} steps"
    )
    return Row(craft, law, within and converged, detail)


def _defines(craft: str, dof: int, f32: bool, host: bool) -> list[str]:
    setpoint = ",".join(repr(float(x)) for x in SETPOINTS[dof])
    return [
        f"-DPIL_CRAFT={craft}",
        f"-DPIL_CRAFT_UPPER={craft.upper()}",
        f"-DPIL_CTRL_F32={int(f32)}",
        f"-DPIL_HOST={int(host)}",
        f"-DPIL_SETPOINT={{{setpoint}}}",
    ]


def dof_of(craft: str, generated: Path) -> int:
    """The number of DOF from <craft>.h (#define <CRAFT>_DOF n)."""
    header = (generated / craft / "c" / f"{craft}.h").read_text()
    for line in header.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0] == "#define" and parts[1] == f"{craft.upper()}_DOF":
            return int(parts[2])
    raise ValueError(f"no {craft.upper()}_DOF in {craft}.h")


def build_target(craft: str, generated: Path, work: Path, program: Path = PROGRAM) -> Path:
    """pil_loop.c for the M4F: float controller (<craft>_f32.c), double plant (<craft>.c), firmware flags, -Os."""
    src = generated / craft / "c"
    dof = dof_of(craft, generated)
    work.mkdir(parents=True, exist_ok=True)
    objs = [m4f.compile_c(src / f"{stem}.c", work / f"{stem}.o", include=[src]) for stem in (craft, f"{craft}_f32")]
    objs.append(m4f.compile_c(program, work / "pil_loop.o", include=[src, m4f.FIRMWARE], extra=_defines(craft, dof, True, False)))
    return m4f.link(objs, work / f"pil_{craft}.elf")


def build_host(craft: str, generated: Path, work: Path, program: Path = PROGRAM) -> Path:
    """pil_loop.c for the host: double controller and double plant (<craft>.c), gcc -O2 with the firmware warning set."""
    src = generated / craft / "c"
    dof = dof_of(craft, generated)
    work.mkdir(parents=True, exist_ok=True)
    exe = work / f"pil_{craft}_host"
    cmd = [HOST_CC, *m4f.WARN_FLAGS, "-O2", *_defines(craft, dof, False, True), f"-I{src}", f"-I{m4f.FIRMWARE}"]
    m4f._run([*cmd, str(program), str(src / f"{craft}.c"), "-lm", "-o", str(exe)])
    return exe


def check_craft(craft: str, generated: Path, work: Path, program: Path = PROGRAM, host_program: Path = PROGRAM) -> list[Row]:
    """Build and run both programs of one craft and compare them per law."""
    dof = dof_of(craft, generated)
    try:
        elf = build_target(craft, generated, work / craft / "m4f", program)
        exe = build_host(craft, generated, work / craft / "host", host_program)
    except m4f.BuildError as exc:
        return [Row(craft, law, False, f"build failed: {str(exc).splitlines()[0]}") for law in LAWS]
    target_run = m4f.run_elf(elf)
    host_run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=m4f.RUN_TIMEOUT)
    host, target = parse(host_run.stdout, dof), parse(target_run.stdout, dof)
    rows = []
    for law in LAWS:
        row = compare(craft, dof, law, host.get(law), target.get(law))
        if row.passed and (target_run.returncode != 0 or host_run.returncode != 0):
            row = Row(craft, law, False, f"exit status target {target_run.returncode}, host {host_run.returncode}; {row.detail}")
        rows.append(row)
    return rows


def missing_tools() -> list[str]:
    """The M4F tools of firmware/m4f.py and the host C compiler that are not installed."""
    return m4f.missing_tools() + ([HOST_CC] if shutil.which(HOST_CC) is None else [])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m firmware.pil", description=__doc__.splitlines()[0])
    parser.add_argument("--generated", type=Path, default=m4f.GENERATED, help="folder of generated vessels (default generated/)")
    parser.add_argument("--craft", action="append", help=f"only this craft (repeatable; default {', '.join(DEFAULT_CRAFTS)})")
    parser.add_argument("--work", type=Path, help="build folder to keep (default: a temporary folder)")
    args = parser.parse_args(argv)

    names = DEFAULT_CRAFTS if args.craft is None else tuple(c for c in args.craft if c)
    unknown = [c for c in names if not (args.generated / c / "c" / f"{c}.h").is_file()]
    if not names or unknown:
        what = f"no generated C for {', '.join(unknown)} in {args.generated}" if unknown else "no craft to run"
        print(f"pil-test: FAILED: {what}")
        return 1
    missing = missing_tools()
    if missing:
        ci = os.environ.get("CI") == "true"
        verdict = "FAILED (required under CI=true)" if ci else "SKIPPED"
        print(f"pil-test: {verdict}: {', '.join(missing)} not installed (Debian: apt-get install {m4f.PACKAGES} gcc)")
        return 1 if ci else 0
    with tempfile.TemporaryDirectory(prefix="pil-") as tmp:
        work = args.work or Path(tmp)
        rows = [row for craft in names for row in check_craft(craft, args.generated, work)]
    for row in rows:
        print(row.line())
    passed = sum(r.passed for r in rows)
    print(f"{passed} passed, {len(rows) - passed} failed")
    return 0 if rows and passed == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
