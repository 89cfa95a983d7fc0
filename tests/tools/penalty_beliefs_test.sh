#!/usr/bin/env bash
# penalty_beliefs.py on two run folders of made-up controller logs: it finds every blue call,
# measures each belief error, ignores red's and other lines, and refuses a folder with no log.
set -euo pipefail
python=$1
script=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/run1" "$work/run2"
cat > "$work/run1/game_controller.log" <<'LOG'
2026-12-14 04:29:05.068 [game_controller] info: blue 4 (a field player) entered its own goal box at (150.0, 64.0), the ball at (139.2, 4.1) (its last team message: defender, believing itself at (150.0, 94.0))
2026-12-14 04:29:06.000 [game_controller] info: red 2 left the field at (-16.0, 100.0), the ball at (0.0, 0.0) (its last team message: attacker, believing itself at (0.0, 100.0))
2026-12-14 04:29:07.000 [game_controller] info: ball out over the left touch line, last touched by blue 4, placed at (40.0, 271.0)
LOG
cat > "$work/run2/game_controller.log" <<'LOG'
2026-12-14 04:30:00.000 [game_controller] info: blue 3 left the field at (378.0, 300.0), the ball at (300.0, 300.0) (its last team message: supporter, believing itself at (278.0, 300.0))
2026-12-14 04:30:01.000 [game_controller] info: blue 2 left the field at (-16.0, 100.0), the ball at (0.0, 0.0) (its last team message: attacker, believing itself at (-12.0, 97.0))
LOG
out=$("$python" "$script" "$work")
echo "$out"
grep -q "run1: illegal defender: blue 4 (defender) at (150.0, 64.0), believing (150.0, 94.0): 30 cm" <<<"$out"
grep -q "illegal defender: 1 calls, belief error median 30 cm, under 15 cm 0, over 30 cm 0" <<<"$out"
grep -q "leaving the field: 2 calls, belief error median 100 cm, under 15 cm 1, over 30 cm 1" <<<"$out"
if grep -q "red" <<<"$out"; then echo "red's call was counted for blue"; exit 1; fi
red=$("$python" "$script" --team red "$work")
grep -q "leaving the field: 1 calls, belief error median 16 cm" <<<"$red"
if "$python" "$script" "$work/none" 2>"$work/err"; then echo "a folder without logs passed"; exit 1; fi
grep -q "no game_controller.log under" "$work/err"
echo "penalty_beliefs: all checks passed"
