#!/bin/sh
# Stops teams started by start.sh, by the PIDs it recorded in the run directory
# ($GLIDERS_RUN_DIR, default ${TMPDIR:-/tmp}/gliders-run-UID), never by process name:
#   kill.sh -t NAME [-p PORT]   that team only (on that port only, with -p)
#   kill.sh                     every team started by this copy of the package
# A recorded PID is signalled only while it is still a gliders process of that team (a PID
# the system gave to another process since is left alone).
RUN_DIR="${GLIDERS_RUN_DIR:-${TMPDIR:-/tmp}/gliders-run-$(id -u)}"
DIR=$(cd "$(dirname "$0")" && pwd) || exit 1
TEAM=
PORT=
while [ $# -gt 0 ]; do
  case $1 in
    -t|--teamname) [ $# -ge 2 ] || { echo "kill.sh: $1 needs a value" >&2; exit 2; }; TEAM=$2; shift ;;
    -p|--port) [ $# -ge 2 ] || { echo "kill.sh: $1 needs a value" >&2; exit 2; }; PORT=$2; shift ;;
    --help) echo "usage: $0 [-t TEAMNAME [-p PORT]]" >&2; exit 0 ;;
    *) echo "kill.sh: unknown option '$1' (usage: $0 [-t TEAMNAME [-p PORT]])" >&2; exit 2 ;;
  esac
  shift
done
[ -d "$RUN_DIR" ] || exit 0

if [ -n "$TEAM" ]; then
  FILES="$RUN_DIR/$TEAM@${PORT:-*}.pids"
else
  FILES=
  for f in "$RUN_DIR"/*.pids; do
    [ -f "$f" ] && [ "$(head -n 1 "$f")" = "# $DIR" ] && FILES="$FILES $f"
  done
fi

# ours FILE PID: true while PID runs `gliders player|coach --team NAME` of FILE's team.
ours() {
  name=$(basename "$1")
  name=${name%@*}
  [ -r "/proc/$2/cmdline" ] || return 1
  tr '\0' ' ' < "/proc/$2/cmdline" | grep -q -- " --team $name " || return 1
}
signal_all() {
  for f in $FILES; do
    [ -f "$f" ] || continue
    for pid in $(grep -v '^#' "$f"); do
      ours "$f" "$pid" && kill "-$1" "$pid" 2>/dev/null
    done
  done
}
alive() {
  for f in $FILES; do
    [ -f "$f" ] || continue
    for pid in $(grep -v '^#' "$f"); do ours "$f" "$pid" && return 0; done
  done
  return 1
}

signal_all TERM
n=0
while alive && [ $n -lt 30 ]; do
  sleep 0.1
  n=$((n + 1))
done
signal_all KILL
for f in $FILES; do rm -f "$f"; done
exit 0
