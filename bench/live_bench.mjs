#!/usr/bin/env node
// Live-mode figures for docs/benchmarks.md:
//  1. the speed of a synch-mode match (`gliders server`, two built-in teams over UDP) with 0 and
//     with N WebSocket watchers (JSON monitors that parse every message, as the page does),
//     measured by a UDP monitor: wall time from cycle 20 to the end of the first half;
//  2. show-to-screen latency: the page in Debian's chromium watching the same kind of match
//     with `--ws-stamp` (every show carries the server's send time); the page records when it
//     first draws each stamped frame (live_ui.js): median and 90th percentile.
//  Each speed run also reports where the CPU went over the timed cycles (utime + stime from
//  /proc, ms per cycle): the server process (all its threads), the 22 players and 2 coaches,
//  and the watchers (one child node process), so that the server's own share of the watchers'
//  cost can be told apart from the watchers' decoding on the same 2 cores.
// Usage: node --experimental-websocket bench/live_bench.mjs [--watchers 20] [--half-time 30] [--repeats 2]
//        [--no-parse] [--no-latency] [--watcher-nice N] [--batched | --batched-b]
// Environment: GLIDERS_BIN (default build/release/gliders); GLIDERS_BIN_B: a second server binary,
// run alternately with the first in the same repeats (a before/after comparison in one run).
import { spawn } from 'node:child_process';
import dgram from 'node:dgram';
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import net from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const BIN = process.env.GLIDERS_BIN || join(repo, 'build', 'release', 'gliders');
const arg = (name, def) => { const i = process.argv.indexOf(`--${name}`); return i > 0 ? Number(process.argv[i + 1]) : def; };
const WATCHERS = arg('watchers', 20);
const HALF = arg('half-time', 30);
const REPEATS = arg('repeats', 2);
// --no-parse: watchers count messages without parsing them (the server's share of the cost
// apart from the watchers' own CPU on the same machine); --no-latency: skip run 2.
const PARSE = !process.argv.includes('--no-parse');
const LATENCY = !process.argv.includes('--no-latency');
// --watcher-nice N: the watchers' process runs at nice N (browsers that yield the CPU to the match).
const WATCHER_NICE = arg('watcher-nice', 0);
const BIN_B = process.env.GLIDERS_BIN_B || '';
// --batched: the watchers ask for our framing (subprotocol gliders.batch.v1: the messages of 20 ms
// in one WebSocket message); --batched-b: only with GLIDERS_BIN_B (a server before the framing).
const BATCHED = process.argv.includes('--batched');
const BATCHED_B = process.argv.includes('--batched-b');
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const groups = [];
const killAll = () => { for (const g of groups.splice(0)) { try { process.kill(-g, 'SIGTERM'); } catch { /* gone */ } } };

const freePort = (udp) => new Promise((res) => {
  if (udp) { const s = dgram.createSocket('udp4'); s.bind(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => res(p)); }); return; }
  const s = net.createServer(); s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => res(p)); });
});

function start(cmd, args, ready) {
  return new Promise((res, rej) => {
    const proc = spawn(cmd, args, { stdio: ['ignore', 'pipe', 'pipe'], detached: true });
    groups.push(proc.pid);
    let out = '';
    const t = setTimeout(() => rej(new Error(`${cmd}: not ready: ${out.slice(-300)}`)), 20000);
    const take = (d) => { out += d; const m = ready && ready.exec(out); if (m) { clearTimeout(t); res({ proc, m }); } };
    proc.stdout.on('data', take);
    proc.stderr.on('data', take);
    if (!ready) { clearTimeout(t); res({ proc, m: null }); }
  });
}

/// A synch-mode match with two teams; resolves with { ws, udpPort, cycleTimes (cycle → ms) }.
async function match(work, extra = [], bin = BIN) {
  const [port, coach, olcoach, ws] = [await freePort(true), await freePort(true), await freePort(true), await freePort(false)];
  const server = await start(bin, ['server', '--quiet', '--seed', '1', ...extra, 'server::synch_mode=true', 'server::auto_mode=true',
    `server::half_time=${HALF}`, 'server::nr_extra_halfs=0', 'server::penalty_shoot_outs=false', `server::port=${port}`,
    `server::coach_port=${coach}`, `server::olcoach_port=${olcoach}`, `server::ws_port=${ws}`, 'server::game_logging=false',
    'server::text_logging=false', `server::game_log_dir=${work}`, `server::text_log_dir=${work}`], null);
  await sleep(500);
  const times = new Map();
  const cpuAt = new Map(); // cycle → CPU snapshot (20 and the last timed cycle)
  const sock = dgram.createSocket('udp4');
  sock.on('message', (b) => {
    const m = /^\(show (\d+) \(pm (\d+)\)/.exec(b.toString('latin1', 0, 40));
    if (m && !times.has(Number(m[1]))) {
      times.set(Number(m[1]), performance.now());
      if (sock.snapAt && sock.snapAt.includes(Number(m[1]))) cpuAt.set(Number(m[1]), sock.snap());
    }
  });
  await new Promise((r) => sock.bind(0, '127.0.0.1', r));
  sock.send(Buffer.from('(dispinit version 5)\0'), port, '127.0.0.1');
  return { ws, port, times, sock, cpuAt, serverPid: server.proc.pid };
}

// CPU time (ms, utime + stime of all threads) of a process, or of every process in a group.
const TICK_MS = 10; // USER_HZ = 100 on Linux
function statOf(pid) {
  try {
    const s = readFileSync(`/proc/${pid}/stat`, 'latin1');
    const f = s.slice(s.lastIndexOf(')') + 2).split(' '); // fields from 3 (state) on
    return { pgrp: Number(f[2]), ms: (Number(f[11]) + Number(f[12])) * TICK_MS };
  } catch { return null; }
}
// The WebSocket gateway's own I/O thread (ws_gateway.cpp: the server's second thread): the CPU
// of sending to the watchers, apart from the simulation thread (whose CPU per cycle grows with
// the wall time per cycle, as it polls while it waits for the players).
function gatewayCpu(pid) {
  try {
    const tids = readdirSync(`/proc/${pid}/task`).map(Number).sort((a, b) => a - b);
    if (tids.length < 2) return 0;
    const s = readFileSync(`/proc/${pid}/task/${tids[1]}/stat`, 'latin1');
    const f = s.slice(s.lastIndexOf(')') + 2).split(' ');
    return (Number(f[11]) + Number(f[12])) * TICK_MS;
  } catch { return 0; }
}
function groupCpu(pgrps) {
  let ms = 0;
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    const st = statOf(d);
    if (st && pgrps.includes(st.pgrp)) ms += st.ms;
  }
  return ms;
}

async function teams(port) {
  const pgrps = [];
  for (const t of ['BenchL', 'BenchR']) {
    const { proc } = await start('/bin/sh', [join(repo, 'team', 'start.sh'), '-h', '127.0.0.1', '-p', String(port), '-t', t, '-C', '-b', BIN], null);
    pgrps.push(proc.pid);
    await sleep(300);
  }
  return pgrps;
}

// The watchers: one child node process (its CPU is measured apart) holding n WebSockets; it
// prints "open" once all are open and the message count when told to stop (stdin closes).
async function watchers(ws, n, batched) {
  if (!n) return { pid: 0, stop: async () => 0 };
  const args = ['--experimental-websocket', fileURLToPath(import.meta.url), '--child-watchers', String(n), String(ws),
    PARSE ? 'parse' : 'count', batched ? 'batched' : 'plain'];
  const cmd = WATCHER_NICE ? 'nice' : process.execPath;
  const proc = spawn(cmd, WATCHER_NICE ? ['-n', String(WATCHER_NICE), process.execPath, ...args] : args, { stdio: ['pipe', 'pipe', 'inherit'], detached: true });
  groups.push(proc.pid);
  let out = '';
  proc.stdout.on('data', (d) => { out += d; });
  const until = async (re) => { const end = Date.now() + 20000; while (!re.test(out) && Date.now() < end) await sleep(20); return re.exec(out); };
  if (!(await until(/open\n/))) throw new Error('watchers did not connect');
  return {
    pid: proc.pid,
    stop: async () => { proc.stdin.end(); const m = await until(/count (\d+)\n/); return m ? Number(m[1]) : 0; },
  };
}

async function childWatchers(n, port, mode, framing) {
  const list = [];
  let open = 0;
  for (let i = 0; i < n; ++i) {
    const w = framing === 'batched' ? new WebSocket(`ws://127.0.0.1:${port}/monitor`, ['gliders.batch.v1']) : new WebSocket(`ws://127.0.0.1:${port}/monitor`);
    w.count = 0;
    w.onopen = () => { w.send('(dispinit version -1)'); if (++open === n) process.stdout.write('open\n'); };
    w.onmessage = (ev) => {
      const parts = w.protocol === 'gliders.batch.v1' ? ev.data.split('\n') : [ev.data];
      for (const p of parts) { if (mode === 'parse') JSON.parse(p); w.count += 1; }
    };
    list.push(w);
  }
  process.stdin.resume();
  process.stdin.on('end', () => {
    process.stdout.write(`count ${list.reduce((a, w) => a + w.count, 0)}\n`);
    for (const w of list) w.close();
    setTimeout(() => process.exit(0), 100);
  });
}

async function speedRun(work, n, bin = BIN, batched = BATCHED) {
  const m = await match(work, [], bin);
  const w = await watchers(m.ws, n, batched);
  const last = HALF * 10 - 10;
  let pgrps = [];
  m.sock.snapAt = [20, last];
  m.sock.snap = () => ({ server: statOf(m.serverPid)?.ms ?? 0, gateway: gatewayCpu(m.serverPid), watchers: w.pid ? statOf(w.pid)?.ms ?? 0 : 0, players: groupCpu(pgrps) });
  pgrps = await teams(m.port);
  const end = Date.now() + 180000;
  while (!m.times.has(last) && Date.now() < end) await sleep(100);
  const got = await w.stop();
  m.sock.close();
  killAll();
  await sleep(800);
  if (!m.times.has(last) || !m.times.has(20)) throw new Error('the match did not reach the end of the first half');
  const ms = m.times.get(last) - m.times.get(20);
  const a = m.cpuAt.get(20), b = m.cpuAt.get(last);
  const per = (k) => (a && b ? (b[k] - a[k]) / (last - 20) : NaN);
  return { cps: ((last - 20) * 1000) / ms, ms, messages: got, cpu: { server: per('server'), gateway: per('gateway'), players: per('players'), watchers: per('watchers') } };
}

async function latencyRun(work) {
  const { chromium } = await import(join(repo, 'web', 'node_modules', 'playwright-core', 'index.mjs'));
  const view = await start(BIN, ['view', work, '--host', '127.0.0.1', '--port', '0', '--cache', join(work, 'cache')], /http:\/\/127\.0\.0\.1:(\d+)\//);
  const base = view.m[1];
  const m = await match(work, ['--ws-stamp']);
  const ctx = await chromium.launchPersistentContext(join(work, 'profile'), {
    executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1280, height: 860 },
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'],
  });
  try {
    const page = ctx.pages()[0] || (await ctx.newPage());
    await page.goto(`http://127.0.0.1:${base}/?live=127.0.0.1:${m.ws}`);
    await teams(m.port);
    const end = Date.now() + 180000;
    let lat = [];
    while (Date.now() < end) {
      lat = await page.evaluate(() => window.glidersLive.latencies.slice());
      if (lat.length >= 400) break;
      await sleep(500);
    }
    lat = lat.slice(50).sort((a, b) => a - b); // after the page settled
    const q = (p) => lat[Math.min(lat.length - 1, Math.floor(p * lat.length))];
    return { frames: lat.length, median: q(0.5), p90: q(0.9) };
  } finally {
    await ctx.close();
    m.sock.close();
    killAll();
    await sleep(800);
  }
}

async function main() {
  const work = mkdtempSync(join(tmpdir(), 'gliders-live-bench-'));
  try {
    const rows = [];
    const bins = BIN_B ? [['A', BIN], ['B', BIN_B]] : [['', BIN]];
    if (BIN_B) console.log(`A = ${BIN}\nB = ${BIN_B}`);
    for (let r = 0; r < REPEATS; ++r) {
      for (const [tag, bin] of bins) {
        for (const n of [0, WATCHERS]) {
          const s = await speedRun(work, n, bin, BATCHED || (BATCHED_B && tag === 'B'));
          rows.push({ n, tag, ...s });
          const c = s.cpu;
          console.log(`${tag ? `${tag} ` : ''}watchers ${String(n).padStart(2)}: ${s.cps.toFixed(1)} cycles/s (${s.ms.toFixed(0)} ms for cycles 20..${HALF * 10 - 10}; ${s.messages} messages to the watchers); ` +
            `CPU ms/cycle: server ${c.server.toFixed(2)} (its gateway thread ${c.gateway.toFixed(3)}), players+coaches ${c.players.toFixed(2)}, watchers ${c.watchers.toFixed(2)}`);
        }
      }
    }
    const med = (n, tag, f = (x) => x.cps) => { const v = rows.filter((x) => x.n === n && x.tag === tag).map(f).sort((a, b) => a - b); return v[Math.floor(v.length / 2)]; };
    for (const [tag] of REPEATS > 0 ? bins : []) { // --repeats 0: the latency run only
      const p = tag ? `${tag}: ` : '';
      console.log(`${p}median: 0 watchers ${med(0, tag).toFixed(1)} cycles/s, ${WATCHERS} watchers ${med(WATCHERS, tag).toFixed(1)} cycles/s (${(100 * (med(WATCHERS, tag) / med(0, tag) - 1)).toFixed(1)}%)`);
      const s0 = med(0, tag, (x) => x.cpu.server), s1 = med(WATCHERS, tag, (x) => x.cpu.server);
      const total0 = med(0, tag, (x) => x.cpu.server + x.cpu.players);
      console.log(`${p}server CPU per cycle (median): ${s0.toFixed(2)} ms -> ${s1.toFixed(2)} ms with ${WATCHERS} watchers: +${(s1 - s0).toFixed(2)} ms = ` +
        `${(100 * (s1 - s0) / total0).toFixed(1)}% of the match's CPU per cycle without watchers (${total0.toFixed(2)} ms); ` +
        `watchers ${med(WATCHERS, tag, (x) => x.cpu.watchers).toFixed(2)} ms/cycle`);
      const g1 = med(WATCHERS, tag, (x) => x.cpu.gateway);
      console.log(`${p}gateway thread CPU per cycle with ${WATCHERS} watchers (median): ${g1.toFixed(3)} ms = ` +
        `${(100 * g1 / total0).toFixed(1)}% of the match's CPU per cycle without watchers`);
    }
    if (!LATENCY) return;
    const l = await latencyRun(work);
    console.log(`show-to-screen latency over ${l.frames} frames: median ${l.median.toFixed(2)} ms, p90 ${l.p90.toFixed(2)} ms`);
  } finally {
    killAll();
    rmSync(work, { recursive: true, force: true });
  }
}

const child = process.argv.indexOf('--child-watchers');
if (child > 0) childWatchers(Number(process.argv[child + 1]), Number(process.argv[child + 2]), process.argv[child + 3], process.argv[child + 4]);
else main().catch((e) => { console.error(e); killAll(); process.exit(1); });
