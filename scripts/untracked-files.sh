#!/usr/bin/env bash
# Lists the files in the checkout that git neither tracks nor ignores, so
# that a test run can be checked to have written nothing into the source
# tree. Outside a git checkout it lists nothing.
#   scripts/untracked-files.sh               list them
#   scripts/untracked-files.sh --since FILE  fail, naming them, if any is not in FILE
set -euo pipefail
cd "$(dirname "$0")/.."
list() {
  git rev-parse --is-inside-work-tree >/dev/null 2>&1 || return 0
  git ls-files --others --exclude-standard | LC_ALL=C sort
}
if [[ ${1:-} == --since ]]; then
  new=$(list | LC_ALL=C comm -13 "${2:?a file of an earlier listing}" -)
  if [[ -n $new ]]; then
    echo "error: the tests wrote into the source tree (use a temporary folder or the build folder):" >&2
    echo "$new" | sed 's/^/  /' >&2
    exit 1
  fi
else
  list
fi
