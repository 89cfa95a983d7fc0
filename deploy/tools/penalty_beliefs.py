#!/usr/bin/env python3
"""Where the penalised robots of a team believed they were.

Reads the game_controller.log of every run folder under the given folders (for example the
keep_dir of `build/bin/evaluation_bench 10 600 KEEP_DIR`) and prints, for each illegal-defender
and leaving-the-field call against the team, where the robot truly was, where its last team
message said it believed it was, and the distance between them; then the median per call.

    python3 deploy/tools/penalty_beliefs.py [--team blue|red] FOLDER...
"""
import argparse
import math
import pathlib
import re
import sys

CALL = re.compile(
    r"info: (?P<team>blue|red) (?P<player>\d) (?:\(a field player\) (?P<box>entered its own goal box)|left the field)"
    r" at \((?P<x>[-\d.]+), (?P<y>[-\d.]+)\), the ball at \([-\d.]+, [-\d.]+\)"
    r" \(its last team message: (?P<role>[\w ]+), believing itself at \((?P<bx>[-\d.]+), (?P<by>[-\d.]+)\)\)")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--team", choices=["blue", "red"], default="blue")
    parser.add_argument("folders", nargs="+", type=pathlib.Path)
    args = parser.parse_args()
    logs = sorted(log for folder in args.folders for log in folder.glob("**/game_controller.log"))
    if not logs:
        print("penalty_beliefs: no game_controller.log under " + ", ".join(map(str, args.folders)) +
              " (give the run folders, e.g. evaluation_bench's keep_dir)", file=sys.stderr)
        return 2
    errors = {"illegal defender": [], "leaving the field": []}
    for log in logs:
        for line in log.read_text(errors="replace").splitlines():
            call = CALL.search(line)
            if not call or call["team"] != args.team:
                continue
            kind = "illegal defender" if call["box"] else "leaving the field"
            true_x, true_y, believed_x, believed_y = (float(call[k]) for k in ("x", "y", "bx", "by"))
            error = math.hypot(true_x - believed_x, true_y - believed_y)
            errors[kind].append(error)
            print(f"{log.parent.name}: {kind}: {args.team} {call['player']} ({call['role']}) at "
                  f"({true_x:.1f}, {true_y:.1f}), believing ({believed_x:.1f}, {believed_y:.1f}): {error:.0f} cm")
    for kind, values in errors.items():
        values.sort()
        if values:
            print(f"{kind}: {len(values)} calls, belief error median {values[len(values) // 2]:.0f} cm, "
                  f"under 15 cm {sum(v < 15 for v in values)}, over 30 cm {sum(v > 30 for v in values)}")
        else:
            print(f"{kind}: no calls")
    return 0


if __name__ == "__main__":
    sys.exit(main())
