# Sourced by the bench scripts: ROOT (the repository), AL (the aerial_lift binary: $AERIAL_LIFT or
# the build's) and the scripts' shared option parsing.
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
AL="${AERIAL_LIFT:-$ROOT/build/src/cli/aerial_lift}"
RUN_PIPELINE=1

# parse_options "USAGE" "OUT SEEDS ..." "$@": each `--name VALUE` whose NAME (upper case, - as _) is
# in the list sets that variable; `--table-only` sets RUN_PIPELINE=0; anything else prints the
# usage and exits 2. Then OUT is created and made absolute.
parse_options() {
  local usage=$1 names=" $2 "
  shift 2
  while [ $# -gt 0 ]; do
    if [ "$1" = --table-only ]; then
      RUN_PIPELINE=0
      shift
      continue
    fi
    local name
    name=$(printf '%s' "${1#--}" | tr 'a-z-' 'A-Z_')
    if [ "${1#--}" = "$1" ] || [ "${names/ $name /}" = "$names" ] || [ $# -lt 2 ]; then
      echo "usage: $usage" >&2
      exit 2
    fi
    printf -v "$name" '%s' "$2"
    shift 2
  done
  mkdir -p "$OUT"
  OUT="$(cd "$OUT" && pwd)"
}
