#!/usr/bin/env bash
# Install what is missing, build Release into build/, and run the main job.
# Until the throw planner lands this shows the robot model and the forward kinematics of its home pose;
# extra arguments are passed to the last command.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install_deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
./build/throwkit robot info
./build/throwkit fk --link right_palm --link ball --link left_sole --link right_sole "$@"
