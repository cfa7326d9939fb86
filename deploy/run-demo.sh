#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the paper's
# simulation B (or the scenario given as $1) through every filter, printing
# the summary and writing the report and the plot into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
bash deploy/build.sh
scenario=${1:-../shared/scenarios/paper_b.json}
mkdir -p out
name=$(basename "$scenario" .json)
./build/bin/wns-sim --scenario "$scenario" --report "out/$name.report.json" --plot "out/$name.png"
echo "report: out/$name.report.json  plot: out/$name.png"
