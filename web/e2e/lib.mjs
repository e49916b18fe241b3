// Shared pieces of the studio's browser end-to-end suites (run.mjs and every
// e2e/*.e2e.mjs): a free port, polling without sleeps-as-synchronisation,
// steps that keep going after a failure, screenshots, and the studio and
// Debian's Chromium started the same way in every suite.
import { spawn } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

process.env.PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD = '1';

export function freePort() {
  return new Promise((ok, fail) => {
    const server = createServer();
    server.on('error', fail);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => ok(port));
    });
  });
}

export async function waitFor(what, predicate, timeoutMs = 15000) {
  const deadline = Date.now() + timeoutMs;
  let last;
  while (Date.now() < deadline) {
    try {
      if (await predicate()) return;
    } catch (error) {
      last = error;
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`timed out waiting for ${what}${last ? `: ${last.message}` : ''}`);
}

// A locator's bounding box once two reads 100 ms apart agree.
export async function settledBox(locator) {
  let last = null;
  let box = null;
  await waitFor('a box that stays put', async () => {
    box = await locator.boundingBox();
    const same = last !== null && box !== null && ['x', 'y', 'width', 'height'].every((k) => Math.abs(box[k] - last[k]) < 0.5);
    last = box;
    return same;
  });
  return box;
}

export function assert(condition, message) {
  if (!condition) throw new Error(message);
}

export function sameLines(actual, expected, what) {
  const a = JSON.stringify(actual, null, 1);
  const e = JSON.stringify(expected, null, 1);
  assert(a === e, `${what}: expected\n${e}\ngot\n${a}`);
}

export const results = [];
let shot = 0;
let outDir = null;
// Screenshots of a suite go to DIR, numbered in order; call once per suite.
export function screenshotsTo(dir) {
  outDir = dir;
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
}
export async function screenshot(page, name) {
  shot += 1;
  if (outDir === null) throw new Error('screenshotsTo() was not called');
  const file = join(outDir, `${String(shot).padStart(2, '0')}-${name}.png`);
  await page.screenshot({ path: file });
  return file;
}

export async function step(name, body) {
  const started = Date.now();
  try {
    await body();
    results.push({ name, ok: true });
    console.log(`ok   ${name} (${Date.now() - started} ms)`);
  } catch (error) {
    results.push({ name, ok: false, error });
    console.log(`FAIL ${name}: ${error.message}`);
    // Later steps stand on their own (each opens what it needs), so keep going.
  }
}

export const tid = (id) => `[data-testid="${id}"]`;

export async function addFact(page, inputId, text) {
  await page.fill(tid(inputId), text);
  await page.press(tid(inputId), 'Enter');
}

export async function planLines(page) {
  await page.click(tid('plan-button'));
  await page.waitForSelector(`${tid('plan-status')}`, { timeout: 15000 });
  await waitFor('a solved plan', async () => (await page.textContent(tid('plan-status'))).startsWith('Plan found'));
  return (await page.$$eval(`${tid('plan-list')} li code`, (items) => items.map((i) => i.textContent.trim())));
}

// Debian's Chromium with a fresh profile; never a downloaded browser.
// `contextOptions` go to Playwright's context (e.g. { timezoneId }).
export async function launchChromium(contextOptions = {}) {
  const userDataDir = mkdtempSync(join(tmpdir(), 'optio-e2e-chromium-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
    viewport: { width: 1500, height: 950 },
    ...contextOptions,
  });
  const close = async () => {
    await context.close().catch(() => {});
    rmSync(userDataDir, { recursive: true, force: true });
  };
  return { context, close };
}

// `optio studio PROJECT` on a free port; resolves once /api/info answers.
export async function startStudio(optio, project, webDist, extraArgs = []) {
  const port = await freePort();
  const server = spawn(optio, ['studio', project, '--port', String(port), '--web-dir', webDist, ...extraArgs],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  const studio = { server, port, base: `http://127.0.0.1:${port}/`, log: '' };
  server.stdout.on('data', (d) => { studio.log += d; });
  server.stderr.on('data', (d) => { studio.log += d; });
  await waitFor('optio studio to answer', async () => (await fetch(`${studio.base}api/info`)).ok, 20000);
  studio.stop = async () => {
    server.kill('SIGTERM');
    await new Promise((r) => { if (server.exitCode !== null) r(); else server.once('exit', r); setTimeout(r, 3000); });
  };
  return studio;
}

// Prints the tally and exits: 0 when every step passed.
export function finish(error) {
  if (error && !results.some((r) => !r.ok)) console.log(`FAIL setup: ${error.message}`);
  const failed = results.filter((r) => !r.ok).length + (error && !results.some((r) => !r.ok) ? 1 : 0);
  console.log(`${results.filter((r) => r.ok).length} passed, ${failed} failed`);
  process.exit(failed === 0 ? 0 : 1);
}

// The folders and flags every suite takes: `--optio PATH` (default: the
// build's binary) and `--keep` (leave the scratch project behind).
export function suiteOptions(argv = process.argv.slice(2)) {
  const webDir = resolve(dirname(fileURLToPath(import.meta.url)), '..');
  const repo = resolve(webDir, '..');
  const optioArg = argv.indexOf('--optio');
  const optio = resolve(optioArg >= 0 ? argv[optioArg + 1] : join(repo, 'build/src/cli/optio'));
  return { webDir, repo, optio, keep: argv.includes('--keep') };
}

// A scratch project folder holding the example robots (and, when asked, the
// example use cases); returns { scratch, project }.
export function scratchProject(repo, prefix, useCases = []) {
  const scratch = mkdtempSync(join(tmpdir(), prefix));
  const project = join(scratch, 'project');
  mkdirSync(join(project, 'usecases'), { recursive: true });
  cpSync(join(repo, 'examples', 'robots'), join(project, 'robots'), { recursive: true });
  for (const f of useCases) cpSync(join(repo, 'examples', 'usecases', f), join(project, 'usecases', f));
  return { scratch, project };
}

// A child process whose output is kept (child.log) and whose end can be awaited (child.exited).
export function spawnLogged(command, argv, options = {}) {
  const child = spawn(command, argv, { stdio: ['ignore', 'pipe', 'pipe'], ...options });
  child.log = '';
  child.stdout.on('data', (d) => { child.log += d; });
  child.stderr.on('data', (d) => { child.log += d; });
  child.exited = new Promise((r) => child.once('exit', (code, signal) => r({ code, signal })));
  return child;
}

// A JSON call to the API at `base`; a non-2xx answer throws with its text.
export async function apiJson(base, method, path, body) {
  const response = await fetch(`${base}${path.replace(/^\//, '')}`, {
    method, headers: body ? { 'Content-Type': 'application/json' } : {}, body: body ? JSON.stringify(body) : undefined,
  });
  const text = await response.text();
  if (!response.ok) throw new Error(`${method} ${path}: ${response.status} ${text}`);
  return text ? JSON.parse(text) : null;
}
