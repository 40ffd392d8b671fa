# bash completion for foresight, installed as
# share/bash-completion/completions/foresight. Commands and options come from
# the binary itself (`foresight --help`, `foresight <command> --help`), so
# they are always those of the installed version.
_foresight() {
  local cur=${COMP_WORDS[COMP_CWORD]}
  local program=${COMP_WORDS[0]}
  COMPREPLY=()
  if [[ $COMP_CWORD -eq 1 ]]; then
    local commands
    commands=$("$program" --help 2>/dev/null | sed -n 's/^  \([a-z][a-z-]*\)  .*/\1/p')
    mapfile -t COMPREPLY < <(compgen -W "$commands --help --version" -- "$cur")
    return 0
  fi
  local command=${COMP_WORDS[1]}
  if [[ $cur == -* ]]; then
    local options
    options=$("$program" "$command" --help 2>/dev/null | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u)
    mapfile -t COMPREPLY < <(compgen -W "$options --version" -- "$cur")
    return 0
  fi
  # Arguments are files: maps, scenarios, artifacts, outputs.
  mapfile -t COMPREPLY < <(compgen -f -- "$cur")
  compopt -o filenames 2>/dev/null
  return 0
}
complete -F _foresight foresight
