#!/usr/bin/env node
// Browser test of the formation editor: starts `$GLIDERS_BIN view` on a temporary directory
// holding copies of a helios-base formation (JSON) and of team/formations (CSV, as --formations)
// on a free port, drives Debian's chromium with playwright-core and checks:
//   1. a helios-base formation opens; dragging the ball moves the players to C++'s
//      interpolation (GET /api/formation/positions, i.e. Formation::positions) and they are
//      drawn there (the pixel at each player's position has its role's colour);
//   2. on the team's normal.conf: drag the ball to a free spot, drag a player, add the sample
//      (key A), save (Ctrl+S), reload, and find the sample in the file (read by `gliders
//      formation`, our team's reader), with the previous file kept as normal.conf.bak;
//   3. from the log player's frame: /formation?...&ball=..&actual=.. shows the game's players
//      and "take the frame's players" + add makes them a sample.
// Writes a screenshot to $GLIDERS_E2E_FORMATION_SCREENSHOT (default web/test-results/formation.png).
// Prints `N passed, M failed` and exits non-zero on any failure.
import { execFileSync, spawn } from 'node:child_process';
import { copyFileSync, cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const webDir = resolve(here, '..', '..');
const repo = resolve(webDir, '..');
const BIN = process.env.GLIDERS_BIN || join(repo, 'build', 'release', 'gliders');
const FIXTURES = resolve(process.env.GLIDERS_FIXTURES || join(repo, '..', 'shared', 'fixtures'));
const HELIOS = join(dirname(FIXTURES), 'reference', 'helios-base', 'formations-dt');
const SHOT = process.env.GLIDERS_E2E_FORMATION_SCREENSHOT || join(webDir, 'test-results', 'formation.png');
const TOTAL_MS = 4 * 60 * 1000;
const TYPE_RGB = { G: [0xf0, 0xc4, 0x19], DF: [0x3b, 0x82, 0xf6], MF: [0x22, 0xc5, 0x5e], FW: [0xef, 0x44, 0x44] };

let serverProc = null;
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

function startServer(root, formations, cache) {
  return new Promise((resolveStart, rejectStart) => {
    const proc = spawn(BIN, ['view', root, '--host', '127.0.0.1', '--port', '0', '--cache', cache, '--formations', formations],
      { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    const timer = setTimeout(() => rejectStart(new Error(`server did not start within 20 s: ${out} ${err}`)), 20000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) { clearTimeout(timer); resolveStart({ proc, base: `http://127.0.0.1:${m[1]}/` }); }
    });
    proc.stderr.on('data', (d) => { err += d; });
    proc.on('error', (e) => { clearTimeout(timer); rejectStart(e); });
    proc.on('exit', (code) => { clearTimeout(timer); rejectStart(new Error(`server exited with ${code}: ${err}`)); });
  });
}

async function stopServer(proc) {
  if (!proc || proc.exitCode !== null) return;
  const gone = new Promise((r) => proc.once('exit', r));
  proc.kill('SIGTERM');
  const t = setTimeout(() => { if (proc.exitCode === null) proc.kill('SIGKILL'); }, 3000);
  await Promise.race([gone, new Promise((r) => setTimeout(r, 5000))]);
  clearTimeout(t);
}

// Independent of the page's code: the field (105 x 68) plus 7 m each side, centred, at the
// largest scale that fits the canvas.
function screenOf(p, w, h) {
  const s = Math.min(w / 119, h / 82);
  return { x: w / 2 + p.x * s, y: h / 2 + p.y * s, s };
}

async function openEditor(page, base, query) {
  await page.goto(`${base}formation?${query}`);
  await page.waitForFunction(() => window.formationEditor && window.formationEditor.ready && window.formationEditor.state, null, { timeout: 30000 });
  return page.evaluate(() => { const r = document.getElementById('field').getBoundingClientRect(); return { left: r.left, top: r.top, w: r.width, h: r.height }; });
}

const editorState = (page) => page.evaluate(() => {
  const s = window.formationEditor.state;
  return { ball: s.ball, current: s.current, selected: s.selected, samples: s.samples.length, types: s.roles.map((r) => r.type), dirty: s.dirty };
});

async function pixelsAt(page, points) {
  return page.evaluate((pts) => {
    const c = document.getElementById('field');
    const r = c.getBoundingClientRect();
    const dpr = c.width / r.width;
    const ctx = c.getContext('2d');
    return pts.map((p) => Array.from(ctx.getImageData(Math.round(p.x * dpr), Math.round(p.y * dpr), 1, 1).data.slice(0, 3)));
  }, points);
}

async function drag(page, box, from, to) {
  const a = screenOf(from, box.w, box.h);
  const b = screenOf(to, box.w, box.h);
  await page.mouse.move(box.left + a.x, box.top + a.y);
  await page.mouse.down();
  for (let k = 1; k <= 8; k += 1) await page.mouse.move(box.left + a.x + ((b.x - a.x) * k) / 8, box.top + a.y + ((b.y - a.y) * k) / 8);
  await page.mouse.up();
}

// A point near `p` that no player covers (a ball drag must not start on a player).
function freeSpot(state, p) {
  for (let r = 0; r < 20; r += 1) {
    for (let k = 0; k < 8; k += 1) {
      const q = { x: p.x + r * Math.cos((k * Math.PI) / 4), y: p.y + r * Math.sin((k * Math.PI) / 4) };
      if (state.current.every((c) => Math.hypot(c.x - q.x, c.y - q.y) > 2) && Math.hypot(state.ball.x - q.x, state.ball.y - q.y) > 2) return q;
      if (r === 0) break;
    }
  }
  return p;
}

// A field player no other player is near (dragging it cannot pick another one).
function lonePlayer(state) {
  for (let u = 2; u <= 11; u += 1) {
    const p = state.current[u - 1];
    if (state.current.every((q, v) => v === u - 1 || Math.hypot(q.x - p.x, q.y - p.y) > 4)) return u;
  }
  return 7;
}

async function main() {
  if (!existsSync(BIN)) throw new Error(`${BIN} not found (build first)`);
  const work = mkdtempSync(join(tmpdir(), 'gliders-fedit-e2e-'));
  const served = join(work, 'served');
  const team = join(work, 'team');
  mkdirSync(join(served, 'helios'), { recursive: true });
  cpSync(join(repo, 'team', 'formations'), team, { recursive: true });
  const haveHelios = existsSync(join(HELIOS, 'normal-formation.conf'));
  if (haveHelios) copyFileSync(join(HELIOS, 'normal-formation.conf'), join(served, 'helios', 'normal-formation.conf'));
  else console.log('  skip helios-base part: ../shared/reference absent');
  let server = null;
  let context = null;
  try {
    server = await startServer(served, team, join(work, 'cache'));
    serverProc = server.proc;
    context = await chromium.launchPersistentContext(join(work, 'profile'), {
      executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1280, height: 760 },
      args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    });
    const page = context.pages()[0] || (await context.newPage());
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });

    const list = await (await fetch(`${server.base}api/formations`)).json();
    check('the list has the team files', list.files.some((f) => f.root === 'team' && f.path === 'normal.conf'));

    // 1. helios-base: drag the ball, compare with C++.
    if (haveHelios) {
      const path = 'helios/normal-formation.conf';
      check('the list has the served helios-base file', list.files.some((f) => f.root === 'served' && f.path === path && f.format === 'json'));
      const box = await openEditor(page, server.base, `root=served&path=${encodeURIComponent(path)}`);
      for (const target of [{ x: 13.37, y: -7.71 }, { x: -31.3, y: 20.9 }, { x: 49.1, y: 30.3 }]) {
        const s0 = await editorState(page);
        await drag(page, box, freeSpot(s0, target), target);
        const s = await editorState(page);
        const ballOk = Math.abs(s.ball.x - target.x) < 0.3 && Math.abs(s.ball.y - target.y) < 0.3;
        check(`ball dragged to ${target.x},${target.y}`, ballOk && s.selected === -1, `ball at ${s.ball.x},${s.ball.y}, selected ${s.selected}`);
        const cpp = await (await fetch(`${server.base}api/formation/positions?root=served&path=${encodeURIComponent(path)}&ball=${s.ball.x},${s.ball.y}`)).json();
        let worst = 0;
        for (let u = 0; u < 11; u += 1) worst = Math.max(worst, Math.abs(cpp[0].players[u][0] - s.current[u].x), Math.abs(cpp[0].players[u][1] - s.current[u].y));
        check(`positions at ${s.ball.x},${s.ball.y} are C++'s`, worst < 1e-9, `largest difference ${worst}`);
        // Drawn there: the pixel a little off each player's centre (the number sits on it) has
        // its role's colour, for the players no other player covers.
        const pts = s.current.map((p) => { const q = screenOf(p, box.w, box.h); return { x: q.x, y: q.y - 0.85 * q.s }; });
        const px = await pixelsAt(page, pts);
        let right = 0;
        let alone = 0;
        for (let u = 0; u < 11; u += 1) {
          const covered = s.current.some((q, v) => v !== u && Math.hypot(q.x - s.current[u].x, q.y - s.current[u].y) < 3);
          if (covered) continue;
          alone += 1;
          const want = TYPE_RGB[s.types[u]];
          if (want && px[u].every((c, i) => Math.abs(c - want[i]) < 40)) right += 1;
        }
        check(`players drawn at C++'s positions (${right}/${alone})`, alone > 0 && right === alone, JSON.stringify(px));
      }
      await page.screenshot({ path: SHOT }).catch(() => {});
    }

    // 2. the team's normal.conf: drag the ball and a player, add, save, reload, read the file.
    const box = await openEditor(page, server.base, 'root=team&path=normal.conf');
    const before = await editorState(page);
    const ball = { x: 27.4, y: -8.6 }; // inside a grid cell, far from every sample
    await drag(page, box, freeSpot(before, ball), ball);
    let s = await editorState(page);
    check('the ball is on a free spot', s.selected === -1 && Math.abs(s.ball.x - ball.x) < 0.3, JSON.stringify(s.ball));
    const unum = lonePlayer(s);
    const from = s.current[unum - 1];
    const to = { x: from.x + 2.2, y: from.y + 1.7 };
    await drag(page, box, from, to);
    s = await editorState(page);
    const moved = s.current[unum - 1];
    check(`player ${unum} dragged`, Math.abs(moved.x - to.x) < 0.3 && Math.abs(moved.y - to.y) < 0.3, JSON.stringify(moved));
    await page.keyboard.press('a');
    s = await editorState(page);
    check('key A adds the sample', s.samples === before.samples + 1 && s.selected === before.samples, `${s.samples} samples, selected ${s.selected}`);
    await page.keyboard.press('Control+s');
    await page.waitForFunction(() => /saved/.test(document.getElementById('status').textContent), null, { timeout: 10000 });
    if (!haveHelios) await page.screenshot({ path: SHOT }).catch(() => {});
    await page.reload();
    await page.waitForFunction(() => window.formationEditor && window.formationEditor.ready && window.formationEditor.state, null, { timeout: 30000 });
    const after = await editorState(page);
    check('after a reload the page has the new sample', after.samples === before.samples + 1, `${after.samples}`);
    const file = JSON.parse(execFileSync(BIN, ['formation', join(team, 'normal.conf')]).toString());
    const found = file.samples.find((smp) => smp.ball[0] === s.ball.x && smp.ball[1] === s.ball.y);
    check('the team reads the saved file with the sample in it', found && found.players[unum - 1][0] === moved.x && found.players[unum - 1][1] === moved.y,
      found ? JSON.stringify(found.players[unum - 1]) : 'no sample at that ball');
    check('the saved file is still the team\'s CSV', file.format === 'csv' && readFileSync(join(team, 'normal.conf'), 'utf8').startsWith('Method,DelaunayTriangulation'));
    check('the previous file is kept as normal.conf.bak', readFileSync(join(team, 'normal.conf.bak'), 'utf8') === readFileSync(join(repo, 'team', 'formations', 'normal.conf'), 'utf8'));

    // 3. from a game's frame: the players where they stood, taken as a new sample.
    const actual = Array.from({ length: 11 }, (_, u) => `${-40 + 7 * u},${(u % 3) * 5 - 5}`).join(';');
    await openEditor(page, server.base, `root=team&path=normal.conf&ball=-5.55,3.33&actual=${encodeURIComponent(actual)}`);
    s = await editorState(page);
    check('opened at the frame\'s ball', s.ball.x === -5.55 && s.ball.y === 3.33, JSON.stringify(s.ball));
    check('the take-the-frame button is shown', await page.evaluate(() => !document.getElementById('from-frame').hidden));
    await page.click('#from-frame');
    await page.click('#add');
    s = await editorState(page);
    check('the frame became a sample', s.samples === before.samples + 2 && s.current[3].x === -19 && s.current[3].y === -5, JSON.stringify(s.current[3]));
    check('no errors in the page', pageErrors.length === 0, pageErrors.slice(0, 3).join(' | '));
  } finally {
    if (context) await context.close().catch(() => {});
    await stopServer(server && server.proc);
    rmSync(work, { recursive: true, force: true });
  }
}

const deadline = setTimeout(() => {
  console.log('FAIL the formation editor test ran out of time');
  if (serverProc && serverProc.exitCode === null) serverProc.kill('SIGKILL');
  console.log(`${passed} passed, ${failed + 1} failed`);
  process.exit(1);
}, TOTAL_MS);

main()
  .catch((e) => { failed += 1; failures.push(`aborted: ${e.message}`); console.log(`  FAIL aborted: ${e.stack || e.message}`); })
  .finally(() => {
    clearTimeout(deadline);
    if (failures.length) console.log(`failures:\n  ${failures.join('\n  ')}`);
    console.log(`${passed} passed, ${failed} failed`);
    process.exit(failed ? 1 : 0);
  });
