#!/usr/bin/env bash
# Install what is missing, build Release into build/, and run the main job: build (or reuse from the cache) the
# default Hubo right_arm_waist SRM and plan the first pitch towards home plate, writing results/first_pitch/.
# Extra arguments are passed to `throwkit throw plan`. Then plans the key-frame overhand throw into
# results/keyframe_overhand/ and writes results/table1.md (scripts/table1.py, 100 seeded SRM plans per row).
#
# The first pitch needs about 9.5 m/s at 45 degrees. When the model cannot reach the plate within its limits
# (today it cannot), the job says so, asks `throw max-speed` for the fastest whole-body throw with the step at
# 45 degrees and its binding limit, and plans that throw instead (every check true). The last lines printed say
# the release speed reached without the wrist boost and the binding limit.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install_deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
tk=build/throwkit
$tk robot info
out=results/first_pitch
mkdir -p "$out"
# Home plate: half of 60.5 ft ahead (9.22 m), strike-zone height 0.8 m; release elevation 45 degrees.
first_pitch() {
  if $tk throw plan --target 9.22,0,0.8 --elevation-deg 45 -o "$out" "$@"; then
    return 0
  else
    rc=$?
    if [[ $rc -ne 1 ]]; then return $rc; fi
  fi
  echo
  echo "The first pitch (home plate at 9.22 m, 45 degrees) is beyond the Hubo's published joint limits (the reason"
  echo "is above). Searching the fastest whole-body throw with the step at 45 degrees (throw max-speed) ..."
  local best speed rise limit failed
  best=$($tk throw max-speed --elevation-deg 45 --mode whole_body --json)
  speed=$(/usr/bin/python3 -c 'import json,sys; m=json.load(sys.stdin)["modes"]["whole_body"]; print(m["speed"])' <<<"$best")
  rise=$(/usr/bin/python3 -c 'import json,sys; m=json.load(sys.stdin)["modes"]["whole_body"]; print(m.get("rise", 0.08))' <<<"$best")
  limit=$(/usr/bin/python3 -c 'import json,sys; m=json.load(sys.stdin)["modes"]["whole_body"]; print(m["binding_limit"])' <<<"$best")
  failed=$(/usr/bin/python3 -c 'import json,sys; m=json.load(sys.stdin)["modes"]["whole_body"]; f=m.get("failed_speed"); print("?" if f is None else "%.2f" % f)' <<<"$best")
  echo "Fastest whole-body throw with the step: ${speed} m/s (binding limit: ${limit}). Planning it instead."
  # max-speed reports the highest speed it planned with some seed; step down until the default seed plans too.
  local s
  for s in $(/usr/bin/python3 -c "v=float('$speed'); print(' '.join('%.3f' % (v - 0.05 * i) for i in range(8)))"); do
    if $tk throw plan --speed "$s" --elevation-deg 45 --step --rise "$rise" -o "$out" "$@"; then
      echo "results/first_pitch/: a ${s} m/s whole-body throw with the step, not the first pitch (needs about 9.5 m/s)."
      FIRST_PITCH_LIMIT="$limit, what stopped throw max-speed at ${failed} m/s (it reached ${speed} m/s)"
      return 0
    fi
  done
  return 1
}
FIRST_PITCH_LIMIT="none (the plate was reached)"
first_pitch "$@"
# The key-frame baseline (seed 002 §III-D: the shipped overhand key frames), alone and with the step, and Table I
# from runs of our planners.
$tk throw keyframe robots/hubo_khr4/overhand_keyframes.json -o results/keyframe_overhand
$tk throw keyframe robots/hubo_khr4/overhand_keyframes.json --step -o results/keyframe_step
/usr/bin/python3 scripts/table1.py --throwkit "$tk" -o results/table1.md
# What the first pitch reached, from the plan.json files just written (joints and base only, no wrist boost).
/usr/bin/python3 - "$out/plan.json" results/keyframe_step/plan.json "$FIRST_PITCH_LIMIT" <<'PY'
import json, sys
p, k = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
r, c = p["release"], p["checks"]
print()
print("== first pitch (results/first_pitch/) ==")
print("release speed without the wrist boost: %.2f m/s at %.1f deg elevation (the plate needs about 9.5 m/s)"
      % (r["speed"], r["elevation_deg"]))
print("every check true: %s; binding limit: %s" % ("yes" if c["all_passed"] else "NO", sys.argv[3]))
print("ball lands %.2f m ahead; crosses the plate: %s" % (p["ball"]["landing"][0], "yes" if p["ball"]["crosses_plate"] else "no"))
kr = k["release"]
print("key-frame throw with the step (results/keyframe_step/): %.2f m/s without the wrist boost at %.1f deg, every "
      "check true: %s" % (kr["speed"], kr["elevation_deg"], "yes" if k["checks"]["all_passed"] else "NO"))
PY
