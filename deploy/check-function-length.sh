#!/usr/bin/env bash
# Checks that no function of common/ and services/ is longer than 80 lines,
# measured by Universal Ctags (a function's first to last line, lambdas
# inside it included). The functions longer than that today are listed,
# with their length, in deploy/config/long-functions.txt: the check fails on
# a function over 80 lines that is not listed, on a listed one that grew, and
# on a listed one that is now within 80 lines or gone (take its line out), so
# that the list only shrinks.
# usage: deploy/check-function-length.sh   (installs universal-ctags when missing,
#        with `sudo apt-get` when not root)
# exit status: 0 as listed, 1 a function too long or the list out of date, 2 cannot check.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
limit=80
allowed=$root/deploy/config/long-functions.txt

if ! ctags --version 2>/dev/null | grep -q 'Universal Ctags'; then
  echo "check-function-length: installing universal-ctags"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends universal-ctags
  ctags --version 2>/dev/null | grep -q 'Universal Ctags' || { echo "check-function-length: no Universal Ctags" >&2; exit 2; }
fi
[ -f "$allowed" ] || { echo "check-function-length: no $allowed" >&2; exit 2; }

cd "$root"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  files=$(git ls-files -- 'common/*.cpp' 'common/*.hpp' 'services/*.cpp' 'services/*.hpp')
else
  files=$(find common services -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort)
fi
[ -n "$files" ] || { echo "check-function-length: no C++ files" >&2; exit 2; }

# shellcheck disable=SC2086  # one file a word
ctags --output-format=json --fields=+ne --kinds-C++=f -o - $files | python3 -c '
import json, sys
limit, allowed_path = int(sys.argv[1]), sys.argv[2]
allowed = {}
for n, raw in enumerate(open(allowed_path), 1):
    line = raw.split("#", 1)[0].split()
    if not line:
        continue
    if len(line) != 3 or not line[2].isdigit():
        print(f"check-function-length: {allowed_path}:{n}: expected PATH FUNCTION LINES", file=sys.stderr)
        sys.exit(2)
    allowed[(line[0], line[1])] = int(line[2])
long = {}
count = 0
for text in sys.stdin:
    tag = json.loads(text)
    if tag.get("_type") != "tag" or "end" not in tag:
        continue
    count += 1
    name = tag["name"]
    # Functions of anonymous namespaces keep their class, not the generated namespace name.
    scope = "::".join(p for p in tag.get("scope", "").split("::") if p and not p.startswith("__anon"))
    full = f"{scope}::{name}" if scope else name
    lines = tag["end"] - tag["line"] + 1
    if lines > limit:
        key = (tag["path"], full)
        long[key] = max(lines, long.get(key, 0))
bad = []
for key, lines in sorted(long.items()):
    if key not in allowed:
        bad.append(f"{key[0]}: {key[1]} has {lines} lines (at most {limit})")
    elif lines > allowed[key]:
        bad.append(f"{key[0]}: {key[1]} grew to {lines} lines (listed at {allowed[key]}; at most {limit})")
for key, lines in sorted(allowed.items()):
    if key not in long:
        bad.append(f"{key[0]}: {key[1]} is listed but is now within {limit} lines or gone: take it out of the list")
if bad:
    print(f"check-function-length: {len(bad)} problem(s):", file=sys.stderr)
    for b in bad:
        print("  " + b, file=sys.stderr)
    sys.exit(1)
print(f"check-function-length: {count} functions, {len(long)} over {limit} lines, each as listed in {allowed_path}")
' "$limit" "$allowed"
