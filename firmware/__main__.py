"""``python -m firmware`` (``make firmware-test``): every vessel's generated C test program on a Cortex-M4F under QEMU.

For each vessel in generated/ (or --vessel), cross-compiles the double and the float library and the
generated test program test_<v>.c (which checks both libraries against the vectors and every error
path) at -Os, links them with firmware/startup.S and firmware/mps2_an386.ld, runs the ELF on
qemu-system-arm -M mps2-an386 with semihosting, prints one line per build and the closing line
``N passed, M failed``. Exit status 0 when all pass, 1 otherwise. A run that would check nothing (no
such folder, no vessel with a C test program in it, a --vessel without one) fails with one line and
exit status 1. Missing tools: one line, exit status 1 under CI=true, 0 (skipped) otherwise.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from firmware import m4f


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m firmware", description=__doc__.splitlines()[0])
    parser.add_argument("--generated", type=Path, default=m4f.GENERATED, help="folder of generated vessels (default generated/)")
    parser.add_argument("--vessel", action="append", help="only this vessel (repeatable)")
    parser.add_argument("--work", type=Path, help="build folder to keep (default: a temporary folder)")
    parser.add_argument("-j", "--jobs", type=int, default=m4f.default_jobs(), help="parallel builds (default 2)")
    parser.add_argument("-v", "--verbose", action="store_true", help="print each test program's output")
    args = parser.parse_args(argv)

    if not args.generated.is_dir():
        print(f"firmware-test: FAILED: {args.generated} is not a folder")
        return 1
    available = m4f.vessels(args.generated)
    unknown = sorted(set(args.vessel or ()) - set(available))
    if unknown:
        print(f"firmware-test: FAILED: no C test program for {', '.join(unknown)} in {args.generated}")
        return 1
    names = args.vessel or available
    if not names:
        print(f"firmware-test: FAILED: no vessel with a C test program in {args.generated}")
        return 1

    missing = m4f.missing_tools()
    if missing:
        ci = os.environ.get("CI") == "true"
        verdict = "FAILED (required under CI=true)" if ci else "SKIPPED"
        print(f"firmware-test: {verdict}: {', '.join(missing)} not installed (Debian: apt-get install {m4f.PACKAGES})")
        return 1 if ci else 0
    with tempfile.TemporaryDirectory(prefix="firmware-") as tmp:
        work = args.work or Path(tmp)
        results = m4f.check_all(names, args.generated, work, args.jobs)
        for r in results:
            print(r.line())
            if args.verbose or not r.passed:
                text = r.output if r.output else r.error
                lines = text.splitlines()
                for line in lines[:40]:
                    print(f"    {line}")
                if len(lines) > 40:
                    print(f"    ... ({len(lines) - 40} more lines)")
    passed = sum(r.passed for r in results)
    print(f"{passed} passed, {len(results) - passed} failed")
    return 0 if results and passed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
