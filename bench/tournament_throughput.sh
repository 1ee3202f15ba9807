#!/bin/bash
# Tournament throughput and peak memory, fast mode and network synch mode side by side
# (issue #7's done-when; figures go to docs/benchmarks.md, "Tournament throughput").
#
#   bench/tournament_throughput.sh [-b GLIDERS] [-g GAMES] [-j JOBS] [-n NET_GAMES] [-N NET_TOURNAMENT_GAMES] [-o OUT]
#
# 1. one fast-mode match (`gliders match`, the tournament's worker) under /usr/bin/time -v:
#    wall, CPU and the peak RSS of that process (all 22 agents are inside it);
# 2. `gliders tournament --games GAMES --jobs JOBS` (fast mode): games per hour;
# 3. NET_GAMES full matches over UDP in synch mode, one after the other: `gliders server
#    server::synch_mode=true server::auto_mode=true ...` and two `team/start.sh` teams on a free
#    port; wall per game, the server's peak RSS (/usr/bin/time -v) and the agents' peak RSS
#    (VmHWM of each of the 24 processes, sampled every 0.5 s, summed) and CPU time;
# 4. with -N GAMES: `gliders tournament --left team --right team --games GAMES --jobs JOBS`,
#    the network path of the tournament runner itself (team/ is a start.sh team directory).
# The load average is printed before and after: on a shared machine compare the two modes from
# one run. Every child is started here and stopped by PID.
set -u
HERE=$(cd "$(dirname "$0")/.." && pwd)
BIN="$HERE/build/release/gliders"
GAMES=4
JOBS=2
NET_GAMES=1
NET_TOURNAMENT=0
OUT=""
while getopts "b:g:j:n:N:o:" opt; do
  case $opt in
    b) BIN=$OPTARG ;;
    g) GAMES=$OPTARG ;;
    j) JOBS=$OPTARG ;;
    n) NET_GAMES=$OPTARG ;;
    N) NET_TOURNAMENT=$OPTARG ;;
    o) OUT=$OPTARG ;;
    *) sed -n 2,19p "$0" >&2; exit 2 ;;
  esac
done
[ -x "$BIN" ] || { echo "tournament_throughput.sh: $BIN is not executable (-b)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "tournament_throughput.sh: needs /usr/bin/time (Debian package time)" >&2; exit 1; }
[ -n "$OUT" ] || OUT=$(mktemp -d /tmp/gliders-tp-XXXXXX)
mkdir -p "$OUT"
BIN=$(readlink -f "$BIN")

now() { date +%s.%N; }
elapsed() { echo "$2 - $1" | bc -l; }
# "Maximum resident set size (kbytes): N" of a /usr/bin/time -v report → MB
maxrss_mb() { awk -F': ' '/Maximum resident set size/ {printf "%.1f", $2 / 1024}' "$1"; }
field() { awk -F': ' -v k="$2" '$1 ~ k {print $2}' "$1"; }
loadavg() { cut -d' ' -f1-3 /proc/loadavg; }

echo "gliders: $BIN"
echo "commit: $(git -C "$HERE" rev-parse --short HEAD 2>/dev/null || echo '?')   cores: $(nproc)"
echo "load average before: $(loadavg)"

# --- 1. one fast-mode match ---
/usr/bin/time -v -o "$OUT/match.time" "$BIN" match --left gliders --right base --seed 1 --out "$OUT/match" \
  > "$OUT/match.out" 2> "$OUT/match.err"
echo "fast match: $(head -1 "$OUT/match.out")  wall $(field "$OUT/match.time" 'Elapsed') " \
  "user $(field "$OUT/match.time" 'User time') s  sys $(field "$OUT/match.time" 'System time') s" \
  " peak RSS $(maxrss_mb "$OUT/match.time") MB"

# --- 2. a fast-mode tournament ---
rm -rf "$OUT/fast"
t0=$(now)
/usr/bin/time -v -o "$OUT/tournament.time" "$BIN" tournament --left gliders --right base --games "$GAMES" \
  --jobs "$JOBS" --seed 1 --out "$OUT/fast" --json > "$OUT/tournament.json" 2> "$OUT/tournament.err"
t1=$(now)
wall=$(elapsed "$t0" "$t1")
echo "fast tournament: $GAMES games, --jobs $JOBS: wall $(printf %.1f "$wall") s" \
  " → $(echo "$GAMES * 3600 / $wall" | bc -l | xargs printf %.0f) games/hour;" \
  " largest worker peak RSS $(maxrss_mb "$OUT/tournament.time") MB;" \
  " CPU user $(field "$OUT/tournament.time" 'User time') s sys $(field "$OUT/tournament.time" 'System time') s"
echo "  summary: $(cat "$OUT/tournament.json")"

# --- 3. network synch-mode games ---
free_port() {  # a UDP port with it and +1, +2 unused (players, offline coach, online coach)
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 20000))
    if ! ss -uln | awk '{print $4}' | grep -qE ":($p|$((p + 1))|$((p + 2)))\$"; then echo $p; return; fi
  done
  echo 0
}
net_total=0
for g in $(seq 1 "$NET_GAMES"); do
  port=$(free_port)
  dir="$OUT/net$g"
  mkdir -p "$dir"
  ta="TpA$$g$g"; tb="TpB$$g$g"
  ta=${ta:0:15}; tb=${tb:0:15}
  t0=$(now)
  /usr/bin/time -v -o "$dir/server.time" "$BIN" server --quiet --seed "$g" server::synch_mode=true \
    server::auto_mode=true server::nr_extra_halfs=0 server::penalty_shoot_outs=false \
    server::port=$port server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
    server::game_log_dir="$dir" server::text_log_dir="$dir" > "$dir/server.out" 2> "$dir/server.err" &
  server_pid=$!
  sleep 1
  export GLIDERS_RUN_DIR="$dir/run"  # start.sh keeps its PID files there (NAME@PORT.pids)
  GLIDERS_BIN="$BIN" "$HERE/team/start.sh" -p "$port" -t "$ta" --policy base > "$dir/a.log" 2>&1
  GLIDERS_BIN="$BIN" "$HERE/team/start.sh" -p "$port" -t "$tb" --policy base > "$dir/b.log" 2>&1
  pids=$(grep -hv '^#' "$GLIDERS_RUN_DIR/$ta@$port.pids" "$GLIDERS_RUN_DIR/$tb@$port.pids")
  declare -A hwm=() cpu=()
  while kill -0 "$server_pid" 2>/dev/null; do
    for p in $pids; do
      v=$(awk '/VmHWM/ {print $2}' "/proc/$p/status" 2>/dev/null)
      [ -n "$v" ] && [ "$v" -gt "${hwm[$p]:-0}" ] && hwm[$p]=$v
      c=$(awk '{print $14 + $15}' "/proc/$p/stat" 2>/dev/null)  # utime + stime, clock ticks
      [ -n "$c" ] && cpu[$p]=$c
    done
    t_now=$(now)
    if [ "$(echo "$t_now - $t0 > 900" | bc)" = 1 ]; then echo "network game $g: timeout, stopping" >&2; kill "$server_pid"; fi
    sleep 0.5
  done
  wait "$server_pid"
  t1=$(now)
  for p in $pids; do kill "$p" 2>/dev/null; done
  "$HERE/team/kill.sh" -t "$ta" -p "$port"
  "$HERE/team/kill.sh" -t "$tb" -p "$port"
  agents_kb=0; agent_max_kb=0; agents_ticks=0
  for p in "${!cpu[@]}"; do agents_ticks=$((agents_ticks + cpu[$p])); done
  for p in "${!hwm[@]}"; do
    agents_kb=$((agents_kb + hwm[$p]))
    [ "${hwm[$p]}" -gt "$agent_max_kb" ] && agent_max_kb=${hwm[$p]}
  done
  unset hwm cpu
  wall=$(elapsed "$t0" "$t1")
  net_total=$(echo "$net_total + $wall" | bc -l)
  echo "network synch game $g: $(grep -m1 -E ' - ' "$dir/server.out" || ls "$dir" | grep rcg)  wall $(printf %.1f "$wall") s" \
    " server user $(field "$dir/server.time" 'User time') s, peak RSS $(maxrss_mb "$dir/server.time") MB;" \
    " agents: sum of peaks $(echo "$agents_kb / 1024" | bc -l | xargs printf %.1f) MB" \
    " (largest $(echo "$agent_max_kb / 1024" | bc -l | xargs printf %.1f) MB, $(echo $pids | wc -w) processes)," \
    " agents CPU $(echo "$agents_ticks / $(getconf CLK_TCK)" | bc -l | xargs printf %.1f) s"
done
if [ "$NET_GAMES" -gt 0 ]; then
  echo "network synch mode: $(echo "$NET_GAMES * 3600 / $net_total" | bc -l | xargs printf %.0f) games/hour (one game at a time)"
fi

# --- 4. the tournament runner's network path ---
if [ "$NET_TOURNAMENT" -gt 0 ]; then
  rm -rf "$OUT/net_t"
  t0=$(now)
  GLIDERS_BIN="$BIN" "$BIN" tournament --left "$HERE/team" --right "$HERE/team" --games "$NET_TOURNAMENT" --jobs "$JOBS" --seed 1 \
    --out "$OUT/net_t" --json > "$OUT/net_t.json" 2> "$OUT/net_t.err"
  t1=$(now)
  wall=$(elapsed "$t0" "$t1")
  echo "network tournament: $NET_TOURNAMENT games, --jobs $JOBS: wall $(printf %.1f "$wall") s" \
    " → $(echo "$NET_TOURNAMENT * 3600 / $wall" | bc -l | xargs printf %.0f) games/hour"
  echo "  summary: $(cat "$OUT/net_t.json")"
fi
echo "load average after: $(loadavg)"
echo "outputs in $OUT"
