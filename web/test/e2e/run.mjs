#!/usr/bin/env node
// Browser test of the log player: starts `$GLIDERS_BIN view <fixtures>` on a free port, drives
// Debian's chromium with playwright-core, loads every fixture log (converted by the server)
// and checks what is drawn against the replay decoded here in node: the score board text, the
// number of frames, and the ball's position on the canvas (its computed screen position and
// the colour of the pixel there). One log (the full match) is also played, paused, seeked and
// jumped. Prints `N passed, M failed` and exits non-zero on any failure.
//
// Environment: GLIDERS_BIN (the gliders executable), GLIDERS_FIXTURES (../shared/fixtures),
// GLIDERS_E2E_SCREENSHOT (where to write a screenshot; default web/test-results/player.png),
// GLIDERS_E2E_ONLY (a substring: test only the logs whose path contains it).
import { spawn } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { decodeReplay } from '../../src/decoder.js';

const here = dirname(fileURLToPath(import.meta.url));
const webDir = resolve(here, '..', '..');
const repo = resolve(webDir, '..');
const BIN = process.env.GLIDERS_BIN || join(repo, 'build', 'release', 'gliders');
const FIXTURES = resolve(process.env.GLIDERS_FIXTURES || join(repo, '..', 'shared', 'fixtures'));
const SHOT = process.env.GLIDERS_E2E_SCREENSHOT || join(webDir, 'test-results', 'player.png');
const ONLY = process.env.GLIDERS_E2E_ONLY || '';
const FULL_MATCH = 'rcg/full-v6-match.rcg.gz';
const TOTAL_MS = 10 * 60 * 1000; // the whole run is bounded
const LOAD_MS = 180 * 1000; // one log: conversion (cold cache) + transfer + decode

let serverProc = null; // killed on every way out, the time-out included
let passed = 0;
let failed = 0;
const failures = [];
function check(name, ok, detail = '') {
  if (ok) {
    passed += 1;
    console.log(`  ok   ${name}`);
  } else {
    failed += 1;
    failures.push(`${name}${detail ? `: ${detail}` : ''}`);
    console.log(`  FAIL ${name}${detail ? `: ${detail}` : ''}`);
  }
}

function fixtureLogs() {
  const out = [];
  for (const sub of ['rcg', 'physics', 'transcripts']) {
    const dir = join(FIXTURES, sub);
    if (!existsSync(dir)) continue;
    for (const f of readdirSync(dir).sort()) if (/\.(rcg|rcg\.gz|glr)$/.test(f)) out.push(relative(FIXTURES, join(dir, f)).split('\\').join('/'));
  }
  return out;
}

/// Starts the view server; resolves with {proc, base} once it printed its address.
function startServer(cacheDir, root = FIXTURES) {
  return new Promise((resolveStart, rejectStart) => {
    const proc = spawn(BIN, ['view', root, '--host', '127.0.0.1', '--port', '0', '--cache', cacheDir], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    const timer = setTimeout(() => rejectStart(new Error(`server did not start within 20 s; stdout: ${out} stderr: ${err}`)), 20000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) {
        clearTimeout(timer);
        resolveStart({ proc, base: `http://127.0.0.1:${m[1]}/` });
      }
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

// Independent of the page's code: the camera at zoom 1 shows the outer field (pitch 105 × 68
// plus 5 m margins, plus 1 m of air each side) centred, at the largest scale that fits.
function expectedScreen(ball, cssW, cssH) {
  const s = Math.min(cssW / 117, cssH / 80);
  return { x: cssW / 2 + ball.x * s, y: cssH / 2 + ball.y * s };
}

const modeText = (m) => m.replace(/_/g, ' ');

async function waitReady(page, path) {
  await page.waitForFunction(
    (p) => {
      const c = document.getElementById('field');
      return (c.dataset.ready === '1' && c.dataset.replay === p) || (c.dataset.error && c.dataset.error.length > 0);
    },
    path,
    { timeout: LOAD_MS, polling: 50 },
  );
  return page.evaluate(() => document.getElementById('field').dataset.error || null);
}

/// What the page shows now: score board texts, the canvas data set and the pixel at (x, y).
async function shown(page, at) {
  return page.evaluate((pt) => {
    const t = (id) => document.getElementById(id).textContent;
    const c = document.getElementById('field');
    const r = c.getBoundingClientRect();
    let pixel = null;
    if (pt) {
      const dpr = c.width / r.width;
      const d = c.getContext('2d').getImageData(Math.round(pt.x * dpr), Math.round(pt.y * dpr), 1, 1).data;
      pixel = [d[0], d[1], d[2]];
    }
    return {
      teamL: t('team-l'), teamR: t('team-r'), score: t('score'), mode: t('mode'), cycle: t('cycle'),
      frame: Number(c.dataset.frame), frames: Number(c.dataset.frames), ballX: Number(c.dataset.ballX), ballY: Number(c.dataset.ballY),
      cssW: r.width, cssH: r.height, pixel, playing: c.dataset.playing,
    };
  }, at || null);
}

/// Checks the drawn frame `index` against the decoded replay.
async function checkFrame(page, name, replay, index) {
  const f = replay.frames[index];
  const s0 = await shown(page);
  const want = expectedScreen(f.ball, s0.cssW, s0.cssH);
  const s = await shown(page, want);
  check(`${name}: frame index ${index}`, s.frame === index, `page shows ${s.frame}`);
  check(`${name}: score board`, s.teamL === replay.teams.l && s.teamR === replay.teams.r && s.score === `${f.score[0]} : ${f.score[1]}` && s.mode === modeText(f.mode)
    && s.cycle === (f.stoppage ? `${f.cycle} +${f.stoppage}` : String(f.cycle)),
  `shows "${s.teamL}" ${s.score} "${s.teamR}" ${s.mode} ${s.cycle}; replay: "${replay.teams.l}" ${f.score.join(' : ')} "${replay.teams.r}" ${f.mode} ${f.cycle}+${f.stoppage}`);
  const dx = Math.abs(s.ballX - want.x);
  const dy = Math.abs(s.ballY - want.y);
  check(`${name}: ball drawn at the replay's position`, dx < 0.6 && dy < 0.6, `page ${s.ballX},${s.ballY} vs expected ${want.x.toFixed(2)},${want.y.toFixed(2)}`);
  const [r, g, b] = s.pixel || [0, 0, 0];
  check(`${name}: ball pixel is white`, r > 200 && g > 200 && b > 200, `rgb(${r},${g},${b}) at ${want.x.toFixed(1)},${want.y.toFixed(1)}`);
}

async function fetchReplay(base, path) {
  const res = await fetch(`${base}api/replay?path=${encodeURIComponent(path)}`);
  if (!res.ok) throw new Error(`GET replay ${path}: ${res.status} ${await res.text()}`);
  return decodeReplay(new Uint8Array(await res.arrayBuffer()));
}

// 5. The decision overlay (docs/debug-format.md): a short fixture game with a hand-written
//    debug stream next to it, in a directory of its own served by a second server. The server
//    converts the rcg and attaches the stream; the page must draw the chosen state's marker
//    (orange, #ff9f1c) where the record puts it, and 'd' must hide it.
const DEBUG_GAME = 'rcg/v2-binary-short.rcg.gz';
async function checkDecisionOverlay(page, work) {
  const src = join(FIXTURES, DEBUG_GAME);
  if (!existsSync(src)) return;
  const root = join(work, 'debug-root');
  mkdirSync(root, { recursive: true });
  copyFileSync(src, join(root, 'game.rcg.gz'));
  const state = { tactic: 'open_space', x: 30, y: 20, value: 0.5 };
  const lines = [];
  for (let t = 1; t <= 3000; ++t) {
    const chosen = { kind: 'pass', x: 25, y: 15, rating: 1.25, receiver: 9, state };
    lines.push(JSON.stringify({ t, side: 'l', unum: 7, team: 'x', role: 'holder', nodes: 12, chosen,
      top: [chosen, { kind: 'dribble', x: 10, y: -10, rating: 3, state: { tactic: 'goal', x: 52.5, y: 0, value: 0 } }],
      states: [state, { tactic: 'goal', x: 52.5, y: 0, value: 0 }] }));
  }
  lines.push('{"t": broken');
  writeFileSync(join(root, 'game.debug.jsonl'), `${lines.join('\n')}\n`);
  const server = await startServer(join(work, 'cache-debug'), root);
  try {
    const replay = await fetchReplay(server.base, 'game.rcg.gz');
    const index = replay.frames.findIndex((f) => f.decisions && f.decisions.length && f.mode === 'play_on');
    check('debug stream: the converter attached the decisions', replay.hasDecisions && index >= 0, `first frame with one: ${index}`);
    if (index < 0) return;
    await page.goto(`${server.base}?replay=${encodeURIComponent('game.rcg.gz')}`);
    const error = await waitReady(page, 'game.rcg.gz');
    check('debug stream: the game loads', !error, error || '');
    await page.$eval('#seek', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', { bubbles: true })); }, index);
    await page.waitForFunction((v) => Number(document.getElementById('field').dataset.frame) === v, index, { timeout: 5000 });
    const s0 = await shown(page);
    const at = expectedScreen(state, s0.cssW, s0.cssH);
    const on = await page.evaluate((pt) => {
      const c = document.getElementById('field');
      const dpr = c.width / c.getBoundingClientRect().width;
      const d = c.getContext('2d').getImageData(Math.round(pt.x * dpr), Math.round(pt.y * dpr), 1, 1).data;
      return { n: Number(c.dataset.decisions), text: c.dataset.decisionText, pixel: [d[0], d[1], d[2]] };
    }, at);
    const orange = (p) => p[0] > 220 && p[1] > 130 && p[1] < 185 && p[2] < 70;
    check('decision overlay: one traced decision drawn, with its text', on.n === 1 && on.text.startsWith('l7 holder: pass→9 open_space'), `${on.n} "${on.text}"`);
    check('decision overlay: the state marker is drawn at its place', orange(on.pixel), `rgb(${on.pixel}) at ${at.x.toFixed(1)},${at.y.toFixed(1)}`);
    await page.screenshot({ path: SHOT.replace(/\.png$/, '-decisions.png') });
    await page.focus('#field');
    await page.keyboard.press('d');
    await page.waitForFunction(() => document.getElementById('field').dataset.decisions === '0', null, { timeout: 5000 }).catch(() => {});
    const off = await page.evaluate((pt) => {
      const c = document.getElementById('field');
      const dpr = c.width / c.getBoundingClientRect().width;
      const d = c.getContext('2d').getImageData(Math.round(pt.x * dpr), Math.round(pt.y * dpr), 1, 1).data;
      return { n: Number(c.dataset.decisions), checked: document.getElementById('opt-decision').checked, pixel: [d[0], d[1], d[2]] };
    }, at);
    check("decision overlay: 'd' hides it and unticks the box", off.n === 0 && !off.checked && !orange(off.pixel), `${off.n}, checked ${off.checked}, rgb(${off.pixel})`);
  } finally {
    await stopServer(server.proc);
  }
}

/// The statistics panel (src/stats.js) against the figures the server computed (api/stats).
async function checkStatsPanel(page, base, path, cycle) {
  const res = await fetch(`${base}api/stats?path=${encodeURIComponent(path)}`);
  check(`${path}: api/stats answers`, res.ok, `status ${res.status}`);
  if (!res.ok) return;
  const stats = await res.json();
  await page.waitForFunction((c) => {
    const p = document.getElementById('stats-panel');
    return p && p.dataset.ready === '1' && p.dataset.cycle === String(c);
  }, cycle, { timeout: 10000 }).catch(() => {});
  const p = await page.evaluate(() => {
    const el = document.getElementById('stats-panel');
    const r = el.getBoundingClientRect();
    return { hidden: el.hidden, w: r.width, h: r.height, rows: el.querySelectorAll('tbody tr').length, ...el.dataset,
      curve: el.querySelector('polyline.l') ? el.querySelector('polyline.l').getAttribute('points').split(' ').length : 0 };
  });
  check('stats panel is shown', !p.hidden && p.w > 100 && p.h > 100 && p.rows === 6, `hidden ${p.hidden}, ${p.w}x${p.h}, ${p.rows} rows`);
  check('stats panel follows the cycle', p.cycle === String(cycle), `panel ${p.cycle}, page ${cycle}`);
  const passesL = stats.passes.filter((e) => e.side === 'l' && e.cycle <= cycle).length;
  const shotsL = stats.shots.filter((e) => e.side === 'l' && e.cycle <= cycle).length;
  check('stats panel: passes and shots up to the cycle', p.passesL === String(passesL) && p.shotsL === String(shotsL),
    `panel ${p.passesL} passes ${p.shotsL} shots, server ${passesL} / ${shotsL}`);
  check('stats panel: shots at the end are the server\'s', p.endShotsL === String(stats.sides.l.shots) && p.endShotsR === String(stats.sides.r.shots),
    `panel ${p.endShotsL}:${p.endShotsR}, server ${stats.sides.l.shots}:${stats.sides.r.shots}`);
  const poss = Number(p.possessionL);
  check('stats panel: plausible numbers (possession share, helios shoots, stamina curve)',
    poss > 0.1 && poss < 0.9 && stats.sides.l.shots + stats.sides.r.shots > 0 && p.curve > 10,
    `possession ${p.possessionL}, shots ${stats.sides.l.shots}+${stats.sides.r.shots}, ${p.curve} curve points`);
}

async function main() {
  const logs = fixtureLogs().filter((p) => p.includes(ONLY));
  if (!existsSync(BIN)) throw new Error(`GLIDERS_BIN ${BIN} does not exist`);
  if (logs.length === 0) throw new Error(`no fixture logs under ${FIXTURES}`);
  const work = mkdtempSync(join(tmpdir(), 'gliders-e2e-'));
  const cache = join(work, 'cache');
  let server = null;
  let context = null;
  try {
    server = await startServer(cache);
    serverProc = server.proc;
    console.log(`server: ${server.base} (pid ${server.proc.pid}), ${logs.length} fixture logs`);

    // The server API refuses paths outside the directory.
    for (const bad of ['../README.md', '/etc/passwd', '%2e%2e/fixtures/README.md', 'rcg/../../shared/fixtures/README.md']) {
      const res = await fetch(`${server.base}api/replay?path=${encodeURIComponent(bad)}`);
      check(`server refuses ${bad}`, res.status === 403 || res.status === 404, `status ${res.status}`);
    }

    context = await chromium.launchPersistentContext(join(work, 'profile'), {
      executablePath: '/usr/bin/chromium',
      headless: true,
      viewport: { width: 1280, height: 860 },
      args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
        '--disable-component-update', '--disable-sync'],
    });
    const page = context.pages()[0] || (await context.newPage());
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });

    // 1. Page load to first frame of the full match: cold (the server converts the rcg) and
    //    warm (cached replay). Printed, not asserted.
    const full = logs.includes(FULL_MATCH) ? FULL_MATCH : logs[0];
    for (const label of ['cold cache (includes conversion)', 'warm cache']) {
      const t0 = Date.now();
      await page.goto(`${server.base}?replay=${encodeURIComponent(full)}`);
      const error = await waitReady(page, full);
      const wall = Date.now() - t0;
      const inPage = await page.evaluate(() => ({ first: window.gliders.firstFrameMs, boot: window.gliders.bootMs, ...window.gliders.loadTimings }));
      check(`page opens ${full} from the URL (${label})`, !error, error || '');
      console.log(`TIMING page load to first frame, ${full}, ${label}: ${wall} ms (in the page: navigation start to first draw ${Math.round(inPage.first)} ms, of which page and modules ${Math.round(inPage.boot)} ms, replay request ${Math.round(inPage.fetch)} ms for ${inPage.bytes} bytes, decoding ${Math.round(inPage.decode)} ms)`);
    }

    // 2. The drop-down lists every fixture log.
    const options = await page.$$eval('#replay-select option', (os) => os.map((o) => o.value).filter(Boolean));
    const missing = logs.filter((p) => !options.includes(p));
    check('drop-down lists every fixture log', missing.length === 0, `missing ${missing.join(', ')}`);

    // 3. Every log converts, loads and shows its first frame correctly.
    const decoded = new Map();
    for (const path of logs) {
      const t0 = Date.now();
      await page.selectOption('#replay-select', path);
      const error = await waitReady(page, path);
      check(`${path}: loads`, !error, error || '');
      if (error) continue;
      const replay = await fetchReplay(server.base, path);
      decoded.set(path, replay);
      const s = await shown(page);
      check(`${path}: all ${replay.frames.length} frames`, s.frames === replay.frames.length && replay.frames.length > 0, `page ${s.frames}`);
      await checkFrame(page, path, replay, 0);
      console.log(`       (${path}: ${replay.frames.length} frames, ${Date.now() - t0} ms)`);
    }

    // 4. Full play / pause / seek / jump on the full match.
    const replay = decoded.get(full);
    if (replay) {
      await page.selectOption('#replay-select', full);
      await waitReady(page, full);
      await page.focus('#field');
      await page.keyboard.press('Space');
      await page.waitForFunction(() => Number(document.getElementById('field').dataset.frame) >= 15, null, { timeout: 20000 });
      await page.keyboard.press('Space');
      await page.waitForFunction(() => document.getElementById('field').dataset.playing === '0', null, { timeout: 5000 });
      const afterPlay = await shown(page);
      check('play advances the clock, space pauses it', afterPlay.frame >= 15 && afterPlay.playing === '0', `frame ${afterPlay.frame}`);
      await page.waitForTimeout(300);
      const still = await shown(page);
      check('paused stays put', still.frame === afterPlay.frame, `${afterPlay.frame} → ${still.frame}`);
      await checkFrame(page, 'after play', replay, still.frame);

      // Seek with the slider to the middle of the stoppage after the first goal.
      const firstGoal = replay.frames.findIndex((f) => f.mode === 'goal_l' || f.mode === 'goal_r');
      check('full match has a goal', firstGoal > 0);
      if (firstGoal > 0) {
        const target = firstGoal + 20;
        await page.$eval('#seek', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', { bubbles: true })); }, target);
        await page.waitForFunction((v) => Number(document.getElementById('field').dataset.frame) === v, target, { timeout: 5000 });
        await checkFrame(page, 'seek to a goal stoppage', replay, target);
        // Jump back to kick-off, then step forward with the arrow key.
        await page.focus('#field');
        await page.keyboard.press('Home');
        await page.keyboard.press('ArrowRight');
        await page.keyboard.press('ArrowRight');
        await page.waitForFunction(() => Number(document.getElementById('field').dataset.frame) === 2, null, { timeout: 5000 });
        await checkFrame(page, 'Home then two steps', replay, 2);
        // "g": next goal (five seconds before it).
        await page.keyboard.press('g');
        const want = Math.max(0, firstGoal - 50);
        await page.waitForFunction((v) => Number(document.getElementById('field').dataset.frame) === v, want, { timeout: 5000 }).catch(() => {});
        await checkFrame(page, 'g jumps to the first goal', replay, want);
      }
      // Seek late in the game and look at it: the screenshot.
      const late = replay.frames.length - 400;
      await page.$eval('#seek', (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', { bubbles: true })); }, late);
      await page.waitForFunction((v) => Number(document.getElementById('field').dataset.frame) === v, late, { timeout: 5000 });
      await checkFrame(page, 'seek late', replay, late);
      await checkStatsPanel(page, server.base, full, replay.frames[late].cycle);
      mkdirSync(dirname(SHOT), { recursive: true });
      await page.screenshot({ path: SHOT });
      console.log(`screenshot: ${SHOT}`);
      // Two more views for a person to look at (not checked): zoomed and following the ball,
      // and the help overlay.
      await page.focus('#field');
      await page.keyboard.press('f');
      await page.waitForTimeout(100);
      await page.screenshot({ path: SHOT.replace(/\.png$/, '-follow.png') });
      const z = await page.evaluate(() => {
        const c = document.getElementById('field');
        const r = c.getBoundingClientRect();
        const x = Number(c.dataset.ballX), y = Number(c.dataset.ballY);
        const dpr = c.width / r.width;
        const d = c.getContext('2d').getImageData(Math.round(x * dpr), Math.round(y * dpr), 1, 1).data;
        return { x, y, w: r.width, h: r.height, scale: Number(c.dataset.scale), pixel: [d[0], d[1], d[2]] };
      });
      const zoomed = z.scale >= 2 * (Math.min(z.w / 117, z.h / 80) - 1e-3);
      const inView = z.x > 0 && z.x < z.w && z.y > 0 && z.y < z.h;
      check('follow mode zooms in and keeps the (white) ball in view', zoomed && inView && z.pixel.every((v) => v > 200),
        `scale ${z.scale}, ball ${z.x},${z.y} in ${z.w}x${z.h}, rgb ${z.pixel}`);
      await page.keyboard.press('0');
      await page.keyboard.press('?');
      await page.waitForTimeout(100);
      check('? opens the help overlay', await page.$eval('#help', (h) => !h.hidden));
      await page.screenshot({ path: SHOT.replace(/\.png$/, '-help.png') });
      await page.keyboard.press('Escape');
      check('Esc closes it', await page.$eval('#help', (h) => h.hidden));
    }
    await checkDecisionOverlay(page, work);
    check('no errors in the page', pageErrors.length === 0, pageErrors.slice(0, 3).join(' | '));
  } finally {
    if (context) await context.close().catch(() => {});
    await stopServer(server && server.proc);
    rmSync(work, { recursive: true, force: true });
  }
}

const deadline = setTimeout(() => {
  console.log('FAIL the browser test ran out of time');
  if (serverProc && serverProc.exitCode === null) serverProc.kill('SIGKILL');
  console.log(`${passed} passed, ${failed + 1} failed`);
  process.exit(1);
}, TOTAL_MS);

main()
  .catch((e) => {
    failed += 1;
    failures.push(`aborted: ${e.message}`);
    console.log(`  FAIL aborted: ${e.stack || e.message}`);
  })
  .finally(() => {
    clearTimeout(deadline);
    if (failures.length) console.log(`failures:\n  ${failures.join('\n  ')}`);
    console.log(`${passed} passed, ${failed} failed`);
    process.exit(failed ? 1 : 0);
  });
