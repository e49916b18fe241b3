// Shared pieces of the studio's browser end-to-end suites (run.mjs and every
// e2e/*.e2e.mjs): a free port, polling without sleeps-as-synchronisation,
// steps that keep going after a failure, screenshots, and the studio and
// Debian's Chromium started the same way in every suite.
import { spawn, spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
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

// Waits until the studio has answered at least one refresh after the current edit.
export async function refreshed(page) {
  await waitFor('the studio to check the use case', async () => {
    const status = await page.getAttribute(tid('refresh-status'), 'data-refreshes');
    const text = await page.textContent(tid('refresh-status'));
    return Number(status) > 0 && !text.includes('checking');
  });
}

// Opens a use case by its address and waits for its drawing and first check.
export async function openUseCase(page, base, id) {
  await page.goto(`${base}#/usecase/${id}`);
  await page.waitForSelector(tid('canvas'));
  await refreshed(page);
}

// Refuses to start a suite without the optio binary and the built web app.
export function checkBuilt(optio, webDir) {
  if (!existsSync(optio)) throw new Error(`no optio binary at ${optio}: build it first (cmake --build build --target optio)`);
  if (!existsSync(join(webDir, 'dist', 'index.html'))) throw new Error('web/dist is missing: run `npm run build` first');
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

// --- counting UI actions (issue 14, "Measure and report") ---
// A click, a typed entry (with the Enter that confirms it), a drag or a
// shortcut is one action; a drop-down is two (open it, pick). Everything a
// counted build does goes through these, so the count is what a person does.
export function actionCounter(page) {
  const count = { actions: 0, typed: [] };
  const ui = {
    click: async (id) => { count.actions += 1; await page.click(tid(id)); },
    clickAt: async (selector) => { count.actions += 1; await page.click(selector); },
    select: async (id, value) => { count.actions += 2; await page.selectOption(tid(id), value); },
    // A typed entry confirmed with Enter.
    type: async (id, text) => { count.actions += 1; count.typed.push(text); await page.fill(tid(id), text); await page.press(tid(id), 'Enter'); },
    // A typed entry left for the next field (no Enter).
    fill: async (id, text) => { count.actions += 1; count.typed.push(text); await page.fill(tid(id), text); },
    // Typed into whatever has the focus (a title opened in place), then Enter.
    keys: async (text) => {
      count.actions += 1;
      count.typed.push(text);
      await waitFor('a text field focused', () => page.evaluate(() => document.activeElement instanceof HTMLInputElement));
      await page.keyboard.type(text);
      await page.keyboard.press('Enter');
    },
    shortcut: async (keys) => { count.actions += 1; await page.keyboard.press(keys); },
    // A drag with the mouse from the middle of one locator to a point (page coordinates).
    drag: async (from, to) => {
      count.actions += 1;
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      await page.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 8 });
      await page.mouse.move(to.x, to.y, { steps: 8 });
      await page.mouse.up();
    },
  };
  return { count, ui };
}

// High-to-low rules as the server's rules library reads them, each head's
// parameters named by their place (#0, #1), so two blocks that differ only in
// parameter names (point vs point1) compare equal. `post` posts JSON to the studio.
export async function rulesByPlace(post, text) {
  const read = await post('api/rules/read', { text });
  assert(read.ok, `rules read: ${JSON.stringify(read.diagnostics)}`);
  return read.rules.high_to_low.map(({ start: _s, end: _e, text: _t, ...rule }) => {
    const place = (name) => { const i = rule.parameters.indexOf(name); return i >= 0 ? `#${i}` : name; };
    return JSON.stringify({
      ...rule,
      parameters: rule.parameters.map(place),
      conditions: rule.conditions.map((c) => ({ ...c, parameter: { ...c.parameter, name: place(c.parameter.name) } })),
      lows: rule.lows.map((l) => ({ ...l, args: l.args.map((a) => a.map((t) => (t.kind === 'parameter' ? { ...t, name: place(t.name) } : t))) })),
    });
  });
}

// The commands `optio run FILE --robot sim` sends, in order (run in the project folder).
export function commandsSent(optio, project, file, extra = []) {
  const run = spawnSync(optio, ['run', file, '--robot', 'sim', '--virtual-time', '--no-history', ...extra], { cwd: project, encoding: 'utf8' });
  assert(run.status === 0, `optio run ${file} failed: ${run.stdout}${run.stderr}`);
  return `${run.stdout}${run.stderr}`.split('\n').filter((l) => l.includes('    -> ')).map((l) => l.replace(/^.*-> /, ''));
}

// A page of Debian's Chromium that records its errors, and a JSON poster for the studio at `base`.
export async function studioPage(browser, base) {
  const page = browser.context.pages()[0] ?? (await browser.context.newPage());
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  const post = async (path, body) => (await fetch(`${base}${path}`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) })).json();
  return { page, pageErrors, post };
}

// The paper's cancellation scenario on a videocall use case FILE of the project:
// the event is observed, the executor replans, the last action goes back to the base.
export function assertCancellationEndsAtBase(optio, repo, project, file) {
  const run = spawnSync(optio, ['run', file, '--scenario', join(repo, 'examples', 'scenarios', 'videocall-call-cancelled.yaml'),
    '--virtual-time', '--no-history'], { cwd: project, encoding: 'utf8' });
  const out = `${run.stdout}${run.stderr}`;
  assert(run.status === 0, `optio run failed: ${out}`);
  assert(out.includes('observed +(call_cancelled patient01)'), `the event is observed:\n${out}`);
  assert(/replan for the goals/.test(out), 'it replans');
  const actions = out.split('\n').filter((l) => / action \d+: /.test(l));
  assert(actions[actions.length - 1].includes('(move hall_call charging_base)'), `the last action goes to the base: ${actions.slice(-2).join(' | ')}`);
  assert(out.includes('run goals-reached'), 'the run reaches its goals');
}

// Low-to-high rules as the rules library reads them, without their places in the text.
export async function lowToHighRules(post, text) {
  return (await post('api/rules/read', { text })).rules.low_to_high.map(({ start: _s, end: _e, text: _t, ...r }) => JSON.stringify(r));
}

// A suite's usual frame: a scratch project (the example robots and the named
// example use cases), a studio on it, Debian's Chromium with one page whose
// errors fail the suite; `body({ base, project, browser, page, pageErrors })`
// runs the steps. Everything is stopped and removed afterwards (the project
// kept with `keep`).
export async function withStudioPage({ repo, webDir, optio, keep, prefix, useCases = [] }, body) {
  const { scratch, project } = scratchProject(repo, prefix, useCases);
  let studio;
  let browser;
  try {
    studio = await startStudio(optio, project, join(webDir, 'dist'));
    browser = await launchChromium();
    const page = browser.context.pages()[0] ?? (await browser.context.newPage());
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await body({ base: studio.base, project, browser, page, pageErrors });
    assert(pageErrors.length === 0, `page errors: ${pageErrors.join('; ')}`);
  } finally {
    await browser?.close();
    await studio?.stop();
    if (!keep) rmSync(scratch, { recursive: true, force: true });
  }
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
