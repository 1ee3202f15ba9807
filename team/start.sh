#!/bin/sh
# Starts the Gliders team as competitions expect: start.sh [-h HOST] [-p PORT] [-t TEAMNAME]
# 11 players (the goalie first) and the online coach (on PORT+2), each a `gliders` process in
# the background; their PIDs go to team/.pids.TEAMNAME for kill.sh. Extra options:
#   -P POLICY (default base)  -v VERSION (default 19)  -C (no coach)  -b GLIDERS_BINARY
HOST=127.0.0.1
PORT=6000
TEAM=gliders
POLICY=base
VERSION=19
COACH=1
DIR=$(cd "$(dirname "$0")" && pwd)
BIN="${GLIDERS_BIN:-}"
while getopts "h:p:t:P:v:Cb:" opt; do
  case $opt in
    h) HOST=$OPTARG ;;
    p) PORT=$OPTARG ;;
    t) TEAM=$OPTARG ;;
    P) POLICY=$OPTARG ;;
    v) VERSION=$OPTARG ;;
    C) COACH=0 ;;
    b) BIN=$OPTARG ;;
    *) echo "usage: $0 [-h HOST] [-p PORT] [-t TEAMNAME] [-P POLICY] [-v VERSION] [-C] [-b BIN]" >&2; exit 2 ;;
  esac
done
if [ -z "$BIN" ]; then
  for c in "$DIR/gliders" "$DIR/../build/release/gliders" "$(command -v gliders 2>/dev/null)"; do
    if [ -n "$c" ] && [ -x "$c" ]; then BIN=$c; break; fi
  done
fi
if [ -z "$BIN" ] || [ ! -x "$BIN" ]; then
  echo "start.sh: gliders binary not found (set -b or GLIDERS_BIN)" >&2
  exit 1
fi
PIDS="$DIR/.pids.$TEAM"
: > "$PIDS"
"$BIN" player --team "$TEAM" --host "$HOST" --port "$PORT" --goalie --version "$VERSION" --policy "$POLICY" &
echo $! >> "$PIDS"
sleep 1  # the goalie must get unum 1
i=2
while [ $i -le 11 ]; do
  "$BIN" player --team "$TEAM" --host "$HOST" --port "$PORT" --version "$VERSION" --policy "$POLICY" &
  echo $! >> "$PIDS"
  sleep 0.1
  i=$((i + 1))
done
if [ "$COACH" = 1 ]; then
  sleep 0.5
  "$BIN" coach --team "$TEAM" --host "$HOST" --port $((PORT + 2)) --version "$VERSION" &
  echo $! >> "$PIDS"
fi
