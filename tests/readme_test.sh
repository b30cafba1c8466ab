#!/usr/bin/env bash
# Runs every replan-cli command in README.md's code blocks as written, in a
# scratch folder that holds links to the repository's assets and the build's
# binaries (so build/app/replan-cli and assets/maps/... resolve and the files
# the commands write land in the scratch folder). Fails on the first command
# that exits non-zero, with its stderr.
#   tests/readme_test.sh REPO_DIR BUILD_DIR
set -euo pipefail
repo=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
ln -s "$repo/assets" "$scratch/assets"
mkdir -p "$scratch/build"
ln -s "$build/app" "$scratch/build/app"
cd "$scratch"
# Lines of ``` blocks, backslash continuations joined, trailing comments cut.
awk '/^```/ { inblock = !inblock; next } inblock' "$repo/README.md" |
  sed -e ':a' -e '/\\$/N; s/\\\n//; ta' |
  grep -E '^build/app/replan-cli ' | sed -E 's/[[:space:]]+#.*$//' >commands.txt
n=0
while IFS= read -r cmd; do
  n=$((n + 1))
  echo "== $cmd"
  if ! bash -c "$cmd" </dev/null >out.txt 2>err.txt; then
    echo "FAILED: $cmd" >&2
    cat err.txt >&2
    exit 1
  fi
done <commands.txt
# The lesson example (```toml blocks) must be a valid lesson.
awk '/^```toml/ { inblock = 1; next } /^```/ { inblock = 0 } inblock' "$repo/README.md" >example.lesson
if [ ! -s example.lesson ]; then
  echo "README.md has no \`\`\`toml lesson example" >&2
  exit 1
fi
if ! build/app/replan-cli lesson --check example.lesson >out.txt 2>err.txt; then
  echo "FAILED: the README's lesson example" >&2
  cat err.txt >&2
  exit 1
fi
echo "== the README's lesson example is a valid lesson"
if [ "$n" -lt 8 ]; then
  echo "found only $n replan-cli commands in README.md code blocks" >&2
  exit 1
fi
echo "all $n README commands exited 0"
