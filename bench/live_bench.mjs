#!/usr/bin/env node
// Live-mode figures for docs/benchmarks.md:
//  1. the speed of a synch-mode match (`gliders server`, two built-in teams over UDP) with 0 and
//     with N WebSocket watchers (JSON monitors that parse every message, as the page does),
//     measured by a UDP monitor: wall time from cycle 20 to the end of the first half;
//  2. show-to-screen latency: the page in Debian's chromium watching the same kind of match
//     with `--ws-stamp` (every show carries the server's send time); the page records when it
//     first draws each stamped frame (live_ui.js): median and 90th percentile.
// Usage: node --experimental-websocket bench/live_bench.mjs [--watchers 20] [--half-time 30] [--repeats 2]
//        [--no-parse] [--no-latency]
// Environment: GLIDERS_BIN (default build/release/gliders).
import { spawn } from 'node:child_process';
import dgram from 'node:dgram';
import { mkdtempSync, rmSync } from 'node:fs';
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
async function match(work, extra = []) {
  const [port, coach, olcoach, ws] = [await freePort(true), await freePort(true), await freePort(true), await freePort(false)];
  await start(BIN, ['server', '--quiet', '--seed', '1', ...extra, 'server::synch_mode=true', 'server::auto_mode=true',
    `server::half_time=${HALF}`, 'server::nr_extra_halfs=0', 'server::penalty_shoot_outs=false', `server::port=${port}`,
    `server::coach_port=${coach}`, `server::olcoach_port=${olcoach}`, `server::ws_port=${ws}`, 'server::game_logging=false',
    'server::text_logging=false', `server::game_log_dir=${work}`, `server::text_log_dir=${work}`], null);
  await sleep(500);
  const times = new Map();
  const sock = dgram.createSocket('udp4');
  sock.on('message', (b) => {
    const m = /^\(show (\d+) \(pm (\d+)\)/.exec(b.toString('latin1', 0, 40));
    if (m && !times.has(Number(m[1]))) times.set(Number(m[1]), performance.now());
  });
  await new Promise((r) => sock.bind(0, '127.0.0.1', r));
  sock.send(Buffer.from('(dispinit version 5)\0'), port, '127.0.0.1');
  return { ws, port, times, sock };
}

async function teams(port) {
  for (const t of ['BenchL', 'BenchR']) {
    await start('/bin/sh', [join(repo, 'team', 'start.sh'), '-h', '127.0.0.1', '-p', String(port), '-t', t, '-C', '-b', BIN], null);
    await sleep(300);
  }
}

function watchers(ws, n) {
  const list = [];
  for (let i = 0; i < n; ++i) {
    const w = new WebSocket(`ws://127.0.0.1:${ws}/monitor`);
    w.count = 0;
    w.onopen = () => w.send('(dispinit version -1)');
    w.onmessage = (ev) => { if (PARSE) JSON.parse(ev.data); w.count += 1; };
    list.push(w);
  }
  return list;
}

async function speedRun(work, n) {
  const m = await match(work);
  const ws = watchers(m.ws, n);
  await teams(m.port);
  const last = HALF * 10 - 10;
  const end = Date.now() + 180000;
  while (!m.times.has(last) && Date.now() < end) await sleep(100);
  const got = ws.reduce((a, w) => a + w.count, 0);
  for (const w of ws) w.close();
  m.sock.close();
  killAll();
  await sleep(800);
  if (!m.times.has(last) || !m.times.has(20)) throw new Error('the match did not reach the end of the first half');
  const ms = m.times.get(last) - m.times.get(20);
  return { cps: ((last - 20) * 1000) / ms, ms, messages: got };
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
    for (let r = 0; r < REPEATS; ++r) {
      for (const n of [0, WATCHERS]) {
        const s = await speedRun(work, n);
        rows.push({ n, ...s });
        console.log(`watchers ${String(n).padStart(2)}: ${s.cps.toFixed(1)} cycles/s (${s.ms.toFixed(0)} ms for cycles 20..${HALF * 10 - 10}; ${s.messages} messages parsed by the watchers)`);
      }
    }
    const med = (n) => { const v = rows.filter((x) => x.n === n).map((x) => x.cps).sort((a, b) => a - b); return v[Math.floor(v.length / 2)]; };
    console.log(`median: 0 watchers ${med(0).toFixed(1)} cycles/s, ${WATCHERS} watchers ${med(WATCHERS).toFixed(1)} cycles/s (${(100 * (med(WATCHERS) / med(0) - 1)).toFixed(1)}%)`);
    if (!LATENCY) return;
    const l = await latencyRun(work);
    console.log(`show-to-screen latency over ${l.frames} frames: median ${l.median.toFixed(2)} ms, p90 ${l.p90.toFixed(2)} ms`);
  } finally {
    killAll();
    rmSync(work, { recursive: true, force: true });
  }
}

main().catch((e) => { console.error(e); killAll(); process.exit(1); });
