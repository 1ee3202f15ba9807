#!/bin/sh
# Starts the Gliders team the way the league's scripts expect (helios-base's start.sh options):
#   start.sh [-h HOST] [-p PORT] [-P COACH_PORT] [-t TEAMNAME] [options]
# 11 players (the goalie first, so that it gets unum 1) and the online coach, each a `gliders`
# process in the background; the script returns at once. The processes quit when the server
# closes; kill.sh stops them sooner. Nothing is written next to this script (it may be a
# read-only copy): the PID file goes to the run directory (below), the logs where --log-dir says.
RUN_DIR="${GLIDERS_RUN_DIR:-${TMPDIR:-/tmp}/gliders-run-$(id -u)}"

usage() {
  cat >&2 <<EOF
Usage: $0 [options]
  -h, --host HOST          server host (default: 127.0.0.1)
  -p, --port PORT          server player port (default: 6000)
  -P, --coach-port PORT    online coach port (default: PORT + 2)
  -t, --teamname NAME      team name (default: gliders)
  -n, --number N           number of players, 0-11 (default: 11)
  -C, --without-coach      do not start the online coach
      --policy NAME        decision policy: gliders (default, the strongest), base, ...
  -v, --version V          protocol version, 18 or 19 (default: 19)
      --log-dir DIR        each process's output to DIR/NAME-UNUM.log and DIR/NAME-coach.log
                           (default: this script's stdout and stderr)
  -b, --bin FILE           the gliders binary (default: \$GLIDERS_BIN, ./gliders beside this
                           script, ../build/release/gliders, then gliders on PATH)
      --help               this text
PID file: $RUN_DIR/NAME@PORT.pids (GLIDERS_RUN_DIR sets the directory); kill.sh reads it.
EOF
}

HOST=127.0.0.1
PORT=6000
COACH_PORT=
TEAM=gliders
NUMBER=11
COACH=1
POLICY=gliders
VERSION=19
LOG_DIR=
BIN="${GLIDERS_BIN:-}"
DIR=$(cd "$(dirname "$0")" && pwd) || exit 1

need_value() {
  if [ "$2" -lt 2 ]; then
    echo "start.sh: option $1 needs a value" >&2
    usage
    exit 2
  fi
}
while [ $# -gt 0 ]; do
  case $1 in
    --help) usage; exit 0 ;;
    -h|--host) need_value "$1" $#; HOST=$2; shift ;;
    -p|--port) need_value "$1" $#; PORT=$2; shift ;;
    -P|--coach-port) need_value "$1" $#; COACH_PORT=$2; shift ;;
    -t|--teamname) need_value "$1" $#; TEAM=$2; shift ;;
    -n|--number) need_value "$1" $#; NUMBER=$2; shift ;;
    -C|--without-coach) COACH=0 ;;
    --policy) need_value "$1" $#; POLICY=$2; shift ;;
    -v|--version) need_value "$1" $#; VERSION=$2; shift ;;
    --log-dir) need_value "$1" $#; LOG_DIR=$2; shift ;;
    -b|--bin) need_value "$1" $#; BIN=$2; shift ;;
    *) echo "start.sh: unknown option '$1'" >&2; usage; exit 2 ;;
  esac
  shift
done

is_number() { case $1 in ''|*[!0-9]*) return 1 ;; *) return 0 ;; esac; }
is_number "$PORT" || { echo "start.sh: port '$PORT' is not a number" >&2; exit 2; }
[ -n "$COACH_PORT" ] || COACH_PORT=$((PORT + 2))
is_number "$COACH_PORT" || { echo "start.sh: coach port '$COACH_PORT' is not a number" >&2; exit 2; }
is_number "$NUMBER" && [ "$NUMBER" -le 11 ] || { echo "start.sh: number '$NUMBER' is not in 0-11" >&2; exit 2; }
case $TEAM in
  ''|*[!A-Za-z0-9_-]*) echo "start.sh: team name '$TEAM' must be letters, digits, '-' or '_'" >&2; exit 2 ;;
esac

if [ -z "$BIN" ]; then
  for c in "$DIR/gliders" "$DIR/../build/release/gliders" "$(command -v gliders 2>/dev/null)"; do
    if [ -n "$c" ] && [ -x "$c" ]; then BIN=$c; break; fi
  done
fi
if [ -z "$BIN" ] || [ ! -x "$BIN" ]; then
  echo "start.sh: gliders binary not found (use -b FILE or set GLIDERS_BIN)" >&2
  exit 1
fi
# The policy and version are checked before anything starts: a typo must not field no team.
if ! "$BIN" player --team "$TEAM" --policy "$POLICY" --version "$VERSION" --help >/dev/null 2>&1; then
  echo "start.sh: unknown policy '$POLICY' or protocol version '$VERSION'" >&2
  "$BIN" player --team "$TEAM" --policy "$POLICY" --version "$VERSION" --help 2>&1 >/dev/null | head -n 3 >&2
  exit 2
fi

mkdir -p "$RUN_DIR" || { echo "start.sh: cannot create the run directory $RUN_DIR" >&2; exit 1; }
if [ -n "$LOG_DIR" ]; then
  mkdir -p "$LOG_DIR" || { echo "start.sh: cannot create the log directory $LOG_DIR" >&2; exit 1; }
fi
PIDS="$RUN_DIR/$TEAM@$PORT.pids"
# The first line names the package, so that a bare kill.sh stops only the teams this copy started.
echo "# $DIR" > "$PIDS" || { echo "start.sh: cannot write $PIDS" >&2; exit 1; }

# run NAME COMMAND...: in the background, output to the log directory if one was given.
run() {
  name=$1
  shift
  if [ -n "$LOG_DIR" ]; then
    "$@" > "$LOG_DIR/$TEAM-$name.log" 2>&1 &
  else
    "$@" &
  fi
  echo $! >> "$PIDS"
}

i=1
while [ $i -le "$NUMBER" ]; do
  if [ $i = 1 ]; then
    run 1 "$BIN" player --team "$TEAM" --host "$HOST" --port "$PORT" --goalie --version "$VERSION" --policy "$POLICY"
    sleep 1  # the goalie must get unum 1
  else
    run $i "$BIN" player --team "$TEAM" --host "$HOST" --port "$PORT" --version "$VERSION" --policy "$POLICY"
    sleep 0.1
  fi
  i=$((i + 1))
done
if [ "$COACH" = 1 ]; then
  sleep 0.5
  run coach "$BIN" coach --team "$TEAM" --host "$HOST" --port "$COACH_PORT" --version "$VERSION"
fi
exit 0
