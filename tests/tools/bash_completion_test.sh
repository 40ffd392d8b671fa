#!/usr/bin/env bash
# ctest tools.bash_completion: tools/completion/foresight.bash completes the
# commands of `foresight --help`, the options of `foresight <command> --help`
# and file names, with the built binary.
#   bash_completion_test.sh <foresight binary> <completion script> <a data folder>
set -euo pipefail
binary=$1
source "$2"
complete_line() {  # words... -> COMPREPLY, one per line
  COMP_WORDS=("$binary" "$@")
  COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))
  _foresight
  printf '%s\n' "${COMPREPLY[@]}"
}
fail() { echo "bash completion: $*" >&2; exit 1; }

commands=$(complete_line "")
for c in compile info export render route find-bench follow-train known-bench; do
  grep -qx "$c" <<< "$commands" || fail "'foresight <TAB>' lacks $c: $commands"
done
[ "$(complete_line comp)" = compile ] || fail "'foresight comp<TAB>' gives '$(complete_line comp)'"
options=$(complete_line compile --)
for o in --output --depfile --json --quiet --version --help; do
  grep -qx -- "$o" <<< "$options" || fail "'foresight compile --<TAB>' lacks $o"
done
grep -qx -- --policy <<< "$(complete_line follow-bench --po)" || fail "'follow-bench --po<TAB>' lacks --policy"
grep -q "scenario.yaml" <<< "$(complete_line compile "$3/scen")" || fail "no file names: $(complete_line compile "$3/scen")"
echo "bash completion: commands, options and files complete"
