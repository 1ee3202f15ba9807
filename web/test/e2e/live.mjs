#!/usr/bin/env node
// Browser test of the live mode. Two runs, each: a synch-mode server with two Gliders teams
// (team/start.sh, built-in players over UDP), the player page in Debian's chromium (via
// playwright-core) watching it live, and an independent UDP monitor here in node that sees
// what the server does. Checked: the page's cycle advances; the drawn ball is where the
// server's show of that cycle puts it; a drop ball sent from the page's referee panel makes
// the server call drop_ball (its board message, server::send_comms) and put the ball there.
// On our server an online coach (here in node) sends a team-graphic tile before the kick-off:
// the live page draws it, and so does the replay of the server's game log.
//   1. `gliders server server::ws_port=W`, the page on ?live=127.0.0.1:W (WebSocket, JSON);
//   2. the real rcssserver 19 (../shared/reference), `gliders view --live`, the page on ?live=
//      (server-sent events); skipped, with a message, where ../shared/reference is absent.
// Prints `N passed, M failed`; exits non-zero on a failure. Environment: GLIDERS_BIN,
// GLIDERS_REFERENCE (default ../shared/reference).
import { spawn } from 'node:child_process';
import dgram from 'node:dgram';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, symlinkSync } from 'node:fs';
import net from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const webDir = resolve(here, '..', '..');
const repo = resolve(webDir, '..');
const BIN = process.env.GLIDERS_BIN || join(repo, 'build', 'release', 'gliders');
const REFERENCE = resolve(process.env.GLIDERS_REFERENCE || join(repo, '..', 'shared', 'reference'));
const TOTAL_MS = 6 * 60 * 1000;

let passed = 0;
let failed = 0;
const failures = [];
function check(name, ok, detail = '') {
  if (ok) { passed += 1; console.log(`  ok   ${name}`); } else {
    failed += 1;
    failures.push(`${name}${detail ? `: ${detail}` : ''}`);
    console.log(`  FAIL ${name}${detail ? `: ${detail}` : ''}`);
  }
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const groups = []; // process groups to kill on every way out

function freeTcpPort() {
  return new Promise((res, rej) => {
    const s = net.createServer();
    s.once('error', rej);
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => res(port)); });
  });
}
function freeUdpPort() {
  return new Promise((res, rej) => {
    const s = dgram.createSocket('udp4');
    s.once('error', rej);
    s.bind(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => res(port)); });
  });
}

/// Starts `cmd args` in its own process group; resolves once `ready` matches its output.
function start(cmd, args, ready, { env = process.env } = {}) {
  return new Promise((res, rej) => {
    const proc = spawn(cmd, args, { stdio: ['ignore', 'pipe', 'pipe'], detached: true, env });
    groups.push(proc.pid);
    let out = '';
    const timer = setTimeout(() => rej(new Error(`${cmd} did not get ready in 20 s: ${out.slice(-400)}`)), 20000);
    const take = (d) => {
      out += d;
      const m = ready && out.match(ready);
      if (m) { clearTimeout(timer); res({ proc, match: m, output: () => out }); }
    };
    proc.stdout.on('data', take);
    proc.stderr.on('data', take);
    proc.on('error', (e) => { clearTimeout(timer); rej(e); });
    if (!ready) { clearTimeout(timer); res({ proc, match: null, output: () => out }); }
  });
}

function killAll() {
  for (const pgid of groups.splice(0)) {
    try { process.kill(-pgid, 'SIGTERM'); } catch { /* gone */ }
  }
}

/// An rcssserver monitor (protocol 5) over UDP: the shows' cycle, mode and ball, and the
/// board messages, as the server sends them.
function udpMonitor(port) {
  const sock = dgram.createSocket('udp4');
  const shows = new Map(); // cycle → { mode, ball } of its first show
  const balls = new Map(); // cycle → the ball of every show of that cycle (a stoppage repeats it)
  const msgs = [];
  let last = null;
  sock.on('message', (buf) => {
    const t = buf.toString('latin1').replace(/\0+$/, '');
    const m = t.match(/^\(show (\d+) \(pm (\d+)\) \(tm [^)]*\) \(\(b\) (\S+) (\S+)/);
    if (m) {
      const s = { cycle: Number(m[1]), mode: Number(m[2]), ball: { x: Number(m[3]), y: Number(m[4]) } };
      if (!shows.has(s.cycle)) shows.set(s.cycle, s);
      if (!balls.has(s.cycle)) balls.set(s.cycle, []);
      balls.get(s.cycle).push(s.ball);
      last = s;
      return;
    }
    const b = t.match(/^\(msg (\d+) \d+ "(.*)"\)$/s);
    if (b) msgs.push({ cycle: Number(b[1]), text: b[2] });
  });
  sock.bind(0, '127.0.0.1', () => sock.send(Buffer.from('(dispinit version 5)\0'), port, '127.0.0.1'));
  return { shows, balls, msgs, last: () => last, close: () => sock.close() };
}

async function waitFor(what, fn, ms) {
  const end = Date.now() + ms;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await sleep(100);
  }
}

// The camera at zoom 1 (model.js): the outer field plus 1 m of air, centred, at the largest scale.
function expectedScreen(ball, cssW, cssH) {
  const s = Math.min(cssW / 117, cssH / 80);
  return { x: cssW / 2 + ball.x * s, y: cssH / 2 + ball.y * s };
}

/// An online coach of `team` over UDP that sends one 8x8 team-graphic tile at (0, 0); resolves
/// with the server's reply to it.
function sendTeamGraphic(olcoachPort, team) {
  return new Promise((res, rej) => {
    const sock = dgram.createSocket('udp4');
    const timer = setTimeout(() => { sock.close(); rej(new Error('no reply to the team_graphic in 10 s')); }, 10000);
    const rows = Array.from({ length: 8 }, (_, y) => `"${'ab'.repeat(4).slice(y % 2)}${y % 2 ? 'a' : ''}"`).join(' ');
    const tile = `(team_graphic (0 0 "8 8 2 1" "a c #ffd700" "b c #1e90ff" ${rows}))`;
    const init = () => sock.send(Buffer.from(`(init ${team} (version 19))\0`), olcoachPort, '127.0.0.1');
    sock.on('message', (buf, from) => {
      const t = buf.toString('latin1').replace(/\0+$/, '');
      if (t.startsWith('(init ')) sock.send(Buffer.from(`${tile}\0`), from.port, '127.0.0.1');
      else if (t === '(error no_such_team)') setTimeout(init, 300); // its players are still connecting
      else if (/team_graphic|error|warning/.test(t)) { clearTimeout(timer); sock.close(); res(t); }
    });
    sock.bind(0, '127.0.0.1', init);
  });
}

async function startTeams(port, debugDir = '', afterFirstTeam = async () => {}) {
  for (const team of ['LiveL', 'LiveR']) {
    // start.sh backgrounds 11 players and returns; they stay in its process group. With a debug
    // directory, the right team's last three players write their decision streams there.
    const n = debugDir && team === 'LiveR' ? 8 : 11;
    await start('/bin/sh', [join(repo, 'team', 'start.sh'), '-h', '127.0.0.1', '-p', String(port), '-t', team, '-C', '-n', String(n), '-b', BIN], null);
    await sleep(n === 11 ? 300 : 1500);
    for (let i = n; i < 11; ++i) {
      await start(BIN, ['player', '--team', team, '--host', '127.0.0.1', '--port', String(port), '--debug', debugDir], null);
      await sleep(100);
    }
    // Before the other team connects the game cannot kick off (team graphics: before_kick_off only).
    if (team === 'LiveL') await afterFirstTeam();
  }
}

/// The checks on one live page against the UDP monitor's view of the same server.
async function checkLivePage(page, url, mon, label, withDecisions = false, tiles = '') {
  await page.goto(url);
  await waitFor(`${label}: the page live`, () => page.evaluate(() => document.body.dataset.live === 'open'), 20000);
  await waitFor(`${label}: the kick-off`, () => page.evaluate(() => Number(document.getElementById('field').dataset.cycle) > 5), 60000);
  const c1 = await page.evaluate(() => Number(document.getElementById('field').dataset.cycle));
  await sleep(1500);
  const c2 = await page.evaluate(() => Number(document.getElementById('field').dataset.cycle));
  check(`${label}: the cycle advances`, c2 > c1, `${c1} then ${c2}`);
  if (tiles) {
    // The coach's tile, drawn (app.js: data-team-graphics = tiles drawn left,right).
    let drawn = '';
    try {
      drawn = await waitFor(`${label}: the team graphic`, async () => {
        const d = await page.evaluate(() => document.getElementById('field').dataset.teamGraphics);
        return d === tiles && d;
      }, 15000);
    } catch { drawn = await page.evaluate(() => document.getElementById('field').dataset.teamGraphics); }
    check(`${label}: the live page draws the coach's team graphic`, drawn === tiles, `drawn ${drawn}, want ${tiles}`);
  }
  if (withDecisions) {
    // Our players' decision streams (gliders view --live-debug): the overlay draws them live.
    let seen = { arrows: 0, cycle: 0, text: '' };
    const end = Date.now() + 30000;
    while (Date.now() < end && !(seen.arrows > 0)) {
      seen = await page.evaluate(() => {
        const c = document.getElementById('field');
        return { arrows: Number(c.dataset.decisions), cycle: Number(c.dataset.cycle), text: c.dataset.decisionText };
      });
      if (!(seen.arrows > 0)) await sleep(200);
    }
    check(`${label}: the live decision overlay draws our players' decisions`, seen.arrows > 0 && seen.arrows <= 3,
      `${seen.arrows} arrows at cycle ${seen.cycle}`);
  }
  // The drawn ball against the server's show of the cycle drawn (several samples).
  let good = 0;
  let compared = 0;
  let worst = '';
  for (let k = 0; k < 12 && compared < 5; ++k) {
    const s = await page.evaluate(() => {
      const c = document.getElementById('field');
      const r = c.getBoundingClientRect();
      return { cycle: Number(c.dataset.cycle), x: Number(c.dataset.ballX), y: Number(c.dataset.ballY), w: r.width, h: r.height, stoppage: document.getElementById('cycle').textContent.includes('+') };
    });
    // The text protocol has no stoppage counter: the page keeps the last show of a cycle, so
    // the drawn ball is one of the server's shows of that cycle.
    const srv = mon.balls.get(s.cycle);
    if (srv && !s.stoppage) {
      compared += 1;
      const wants = srv.map((b) => expectedScreen(b, s.w, s.h));
      const d = Math.min(...wants.map((w) => Math.hypot(w.x - s.x, w.y - s.y)));
      if (d < 2) good += 1;
      else worst = `cycle ${s.cycle}: drawn (${s.x}, ${s.y}), server ${wants.map((w) => `(${w.x.toFixed(2)}, ${w.y.toFixed(2)})`).join(' ')}`;
    }
    await sleep(300);
  }
  check(`${label}: the drawn ball is where the server put it`, compared >= 3 && good === compared, `${good}/${compared} samples; ${worst}`);
  // Drop ball at (10, -5) from the referee panel: button, then a click on the field there.
  try {
    await waitFor(`${label}: play_on`, async () => (mon.last() && mon.last().mode === 3), 30000);
  } catch (e) {
    throw new Error(`${e.message}; the server's last show: ${JSON.stringify(mon.last())}`);
  }
  const before = mon.msgs.length;
  // DOM clicks (as a user's would reach the handlers): playwright's input clicks wait for the
  // compositor, which a loaded 2-core machine can hold up past any time-out.
  await page.evaluate(() => {
    document.getElementById('ref-drop').click();
    const c = document.getElementById('field');
    const r = c.getBoundingClientRect();
    const s = Math.min(r.width / 117, r.height / 80);
    c.dispatchEvent(new MouseEvent('click', { bubbles: true, clientX: r.left + r.width / 2 + 10 * s, clientY: r.top + r.height / 2 - 5 * s }));
  });
  const sent = await page.evaluate(() => document.getElementById('referee-result').textContent);
  const foul = /dispfoul (-?\d+) (-?\d+) 0\)/.exec(sent); // 1/16 m, as near (10, -5) as the pixel grid allows
  check(`${label}: the page sent a drop ball`, !!foul && Math.abs(foul[1] / 16 - 10) < 0.5 && Math.abs(foul[2] / 16 + 5) < 0.5, sent);
  let called = null;
  try {
    called = await waitFor(`${label}: drop_ball`, () => mon.msgs.slice(before).find((m) => m.text === '(referee drop_ball)'), 10000);
  } catch { /* reported below */ }
  check(`${label}: the server called drop_ball`, !!called, mon.msgs.slice(before).map((m) => m.text).join(' | ').slice(0, 300));
  // Every show from the call on (the ball may be dropped and kicked within one cycle's shows).
  const placed = called && [...mon.balls.entries()].some(([cycle, list]) => cycle >= called.cycle - 1 && list.some((b) => Math.abs(b.x - 10) < 0.5 && Math.abs(b.y + 5) < 0.5));
  check(`${label}: the ball was dropped at (10, -5)`, !!placed);
}

/// The reference's shared-library links may have been copied as small text files naming their
/// target (the folder is read-only): rebuild the links in `dir` and return the library path.
function referenceLibraryPath(dir) {
  const lib = join(REFERENCE, 'lib');
  mkdirSync(dir, { recursive: true });
  let fixed = 0;
  for (const f of readdirSync(lib)) {
    const p = join(lib, f);
    const st = statSync(p);
    if (st.size < 200 && !(st.mode & 0o111)) {
      const target = readFileSync(p, 'utf8').trim();
      if (/^[\w.+-]+$/.test(target) && existsSync(join(lib, target))) { symlinkSync(join(lib, target), join(dir, f)); fixed += 1; }
    }
  }
  return fixed ? `${dir}:${lib}` : lib;
}

async function main() {
  if (!existsSync(BIN)) throw new Error(`GLIDERS_BIN ${BIN} does not exist`);
  const work = mkdtempSync(join(tmpdir(), 'gliders-live-e2e-'));
  let context = null;
  try {
    context = await chromium.launchPersistentContext(join(work, 'profile'), {
      executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1280, height: 860 },
      args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
        '--disable-component-update', '--disable-sync'],
    });
    const page = context.pages()[0] || (await context.newPage());
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    // 1. Our server, WebSocket; the page from a plain `gliders view`.
    {
      const debugDir = join(work, 'debug');
      const view = await start(BIN, ['view', work, '--host', '127.0.0.1', '--port', '0', '--cache', join(work, 'cache'),
        '--live-debug', debugDir], /http:\/\/127\.0\.0\.1:(\d+)\//);
      const viewBase = `http://127.0.0.1:${view.match[1]}/`;
      const [port, coach, olcoach, ws] = [await freeUdpPort(), await freeUdpPort(), await freeUdpPort(), await freeTcpPort()];
      const server = await start(BIN, ['server', '--seed', '3', 'server::synch_mode=true', 'server::auto_mode=true', 'server::half_time=300',
        'server::send_comms=true', 'server::nr_extra_halfs=0', 'server::penalty_shoot_outs=false', `server::port=${port}`,
        `server::coach_port=${coach}`, `server::olcoach_port=${olcoach}`, `server::ws_port=${ws}`,
        `server::game_log_dir=${work}`, `server::text_log_dir=${work}`], /WebSocket monitors at ws:\/\//);
      const mon = udpMonitor(port);
      let tileReply = '';
      await startTeams(port, debugDir, async () => { tileReply = await sendTeamGraphic(olcoach, 'LiveL'); });
      check('gliders server: the coach\'s team_graphic is accepted', tileReply === '(ok team_graphic 0 0)', tileReply);
      await checkLivePage(page, `${viewBase}?live=127.0.0.1:${ws}`, mon, 'gliders server (WebSocket)', true, '1,0');
      check('gliders server: the UDP monitor got the tile as a board message',
        mon.msgs.some((m) => m.text.startsWith('(team_graphic_l (0 0 "8 8 2 1" "a c #ffd700"')));
      mon.close();
      process.kill(-server.proc.pid, 'SIGTERM'); // it closes and renames its game log
      let log = '';
      try {
        log = await waitFor('the server\'s game log', () => readdirSync(work).find((f) => /^\d{14}-LiveL.*\.rcg$/.test(f)), 10000);
      } catch { /* reported below */ }
      check('gliders server: its game log is there', !!log, readdirSync(work).join(' '));
      // The game log as a replay: the tile is in it.
      await page.goto(`${viewBase}?replay=${encodeURIComponent(log)}`);
      let replayed = '';
      try {
        replayed = await waitFor('the replay of our server\'s log draws the team graphic', async () => {
          const d = await page.evaluate(() => document.getElementById('field').dataset.teamGraphics);
          return d === '1,0' && d;
        }, 30000);
      } catch { replayed = await page.evaluate(() => document.getElementById('field').dataset.teamGraphics); }
      check('gliders server: the replay of its game log draws the team graphic', replayed === '1,0', `drawn ${replayed}`);
      killAll();
      await sleep(500);
    }

    // 2. The real rcssserver through gliders view --live.
    const real = join(REFERENCE, 'rcssserver');
    if (!existsSync(real)) {
      console.log(`  SKIP the real rcssserver through gliders view --live: ${real} not found (../shared/reference is absent)`);
    } else {
      const [port, coach, olcoach] = [await freeUdpPort(), await freeUdpPort(), await freeUdpPort()];
      // bin/rcssserver.bin as the wrapper script starts it, with the library links repaired.
      const env = { ...process.env, RCSS_CONF_DIR: join(work, 'rcss-conf'), LD_LIBRARY_PATH: referenceLibraryPath(join(work, 'rcss-lib')) };
      mkdirSync(env.RCSS_CONF_DIR, { recursive: true });
      await start(join(REFERENCE, 'bin', 'rcssserver.bin'), ['server::synch_mode=true', 'server::auto_mode=true', 'server::half_time=300', 'server::send_comms=true',
        'server::nr_extra_halfs=0', 'server::penalty_shoot_outs=false', `server::port=${port}`, `server::coach_port=${coach}`,
        `server::olcoach_port=${olcoach}`, `server::game_log_dir=${work}`, `server::text_log_dir=${work}`], null, { env });
      await sleep(1000);
      const relay = await start(BIN, ['view', work, '--host', '127.0.0.1', '--port', '0', '--cache', join(work, 'cache2'),
        '--live', `127.0.0.1:${port}`], /live from .* at http:\/\/127\.0\.0\.1:(\d+)\//);
      const mon = udpMonitor(port);
      await startTeams(port);
      await checkLivePage(page, `http://127.0.0.1:${relay.match[1]}/?live=`, mon, 'rcssserver 19 (gliders view --live)');
      mon.close();
    }
    check('no page errors', errors.length === 0, errors.join(' | '));
  } finally {
    if (context) await context.close().catch(() => {});
    killAll();
    // A server killed by SIGTERM may still write its logs while the folder is removed.
    await sleep(300);
    rmSync(work, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 });
  }
}

const timer = setTimeout(() => { console.log('FAIL the live test took over 6 minutes'); killAll(); process.exit(1); }, TOTAL_MS);
main()
  .catch((e) => { failed += 1; failures.push(e.message); console.log(`  FAIL ${e.message}`); })
  .finally(() => {
    clearTimeout(timer);
    killAll();
    console.log(`${passed} passed, ${failed} failed`);
    for (const f of failures) console.log(`  - ${f}`);
    process.exit(failed ? 1 : 0);
  });
