#!/bin/sh
# Stops the processes started by start.sh, by the PIDs it recorded (team/.pids.TEAMNAME).
# kill.sh [-t TEAMNAME]: one team only; default: every team started from this directory.
DIR=$(cd "$(dirname "$0")" && pwd)
FILES="$DIR"/.pids.*
while getopts "t:" opt; do
  case $opt in
    t) FILES="$DIR/.pids.$OPTARG" ;;
    *) echo "usage: $0 [-t TEAMNAME]" >&2; exit 2 ;;
  esac
done
for f in $FILES; do
  [ -f "$f" ] || continue
  while read -r pid; do [ -n "$pid" ] && kill "$pid" 2>/dev/null; done < "$f"
done
sleep 1
for f in $FILES; do
  [ -f "$f" ] || continue
  while read -r pid; do [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; done < "$f"
  rm -f "$f"
done
exit 0
