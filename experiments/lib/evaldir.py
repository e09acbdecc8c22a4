"""The command line the result scripts share (move-efficiency.py, co2-by-duty.py): a
`star eval --out` folder and, optionally, one fleet size of it."""
import sys
from pathlib import Path


def folder_and_fleets(doc):
    """(EVAL_DIR, [fleet, ...]) from `SCRIPT EVAL_DIR [FLEET]`; exits with `doc` or a clear
    message when there is nothing to read."""
    if len(sys.argv) < 2:
        sys.exit(doc)
    root = Path(sys.argv[1])
    fleets = [sys.argv[2]] if len(sys.argv) > 2 else sorted(
        p.name.split("-")[1] for p in root.glob("fleet-*"))
    if not fleets:
        sys.exit(f"{root}: no fleet-*/ folders (a `star eval --out` folder?)")
    return root, fleets
