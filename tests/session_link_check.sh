#!/usr/bin/env bash
# replan-cli and the session layer link no GL, OSMesa, GLFW or ImGui: ldd of
# replan-cli and of the session tests (linked against replan_session alone),
# and the tests' link lines as CMake wrote them.
set -euo pipefail
build=$1 cli=$2
bad='libGL|libOSMesa|libglfw|imgui'
status=0
for exe in "$cli" "$build"/tests/session_*_test; do
  if ldd "$exe" | grep -E "$bad"; then echo "$exe links a GL/ImGui library" >&2; status=1; fi
done
links=("$build"/tests/CMakeFiles/session_*_test.dir/link.txt)
[ -f "${links[0]}" ] || { echo "no session test link lines under $build/tests" >&2; exit 1; }
if grep -HoE "[^ ]*($bad)[^ ]*" "${links[@]}"; then echo "a session test's link line names GL/ImGui" >&2; status=1; fi
[ $status -ne 0 ] || echo "replan-cli and the session layer link no GL, OSMesa, GLFW or ImGui"
exit $status
