// Studio benchmark: time from an edit to refreshed diagnostics and plan on the
// videocall use case (target < 150 ms), and time to first render.
//   node bench/studio/run.mjs --optio build/src/cli/optio [--iterations 30]
// Prints figures; asserts nothing (speed targets are not test asserts).
import { spawn } from 'node:child_process';
import { cpSync, mkdtempSync, rmSync, existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..', '..');
const require = createRequire(join(repo, 'web', 'package.json'));
const { chromium } = require('playwright-core');
const args = process.argv.slice(2);
const opt = (name, fallback) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const optio = resolve(opt('--optio', join(repo, 'build/src/cli/optio')));
const iterations = Number(opt('--iterations', '30'));

const freePort = () => new Promise((ok) => { const s = createServer(); s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => ok(port)); }); });
const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  return `median ${q(0.5).toFixed(1)} ms, p95 ${q(0.95).toFixed(1)} ms, min ${s[0].toFixed(1)} ms, max ${s[s.length - 1].toFixed(1)} ms (n=${s.length})`;
};

async function main() {
  if (!existsSync(optio)) throw new Error(`no optio at ${optio}`);
  const scratch = mkdtempSync(join(tmpdir(), 'optio-bench-'));
  cpSync(join(repo, 'examples'), join(scratch, 'project'), { recursive: true });
  const port = await freePort();
  const server = spawn(optio, ['studio', join(scratch, 'project'), '--port', String(port), '--web-dir', join(repo, 'web', 'dist')], { stdio: 'ignore' });
  const base = `http://127.0.0.1:${port}/`;
  const userDataDir = mkdtempSync(join(tmpdir(), 'optio-bench-chromium-'));
  try {
    for (let i = 0; ; i++) {
      try { if ((await fetch(`${base}api/info`)).ok) break; } catch { /* not up yet */ }
      if (i > 200) throw new Error('optio studio did not start');
      await new Promise((r) => setTimeout(r, 100));
    }
    // 1. API round trip: an edited model -> diagnostics, files and plan.
    const doc = await (await fetch(`${base}api/usecases/videocall`)).json();
    const api = [];
    const server_ms = [];
    let steps = 0;
    for (let i = 0; i < iterations; i++) {
      const model = structuredClone(doc.model);
      model.states[0].label = `At the charging base ${i}`;
      const t0 = performance.now();
      const r = await (await fetch(`${base}api/refresh`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ id: 'videocall', model }) })).json();
      api.push(performance.now() - t0);
      server_ms.push(r.time_ms);
      steps = r.plan?.steps?.length ?? -1;
    }
    console.log(`api /api/refresh round trip (videocall, ${steps}-step plan): ${stats(api)}`);
    console.log(`  of which server work (read, compile, plan): ${stats(server_ms)}`);

    // 2. In the browser: first render, then edit -> refreshed diagnostics and plan on screen.
    const context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1500, height: 950 },
      args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    });
    const page = context.pages()[0] ?? (await context.newPage());
    // First render: the home page (list of use cases) and the videocall drawing,
    // each from a blank page with a cold cache, and the scripts and styles
    // the browser fetched to get there (code splitting shows here).
    const loaded = () => page.evaluate(() => {
      const files = performance.getEntriesByType('resource').filter((r) => /\.(js|css)$/.test(new URL(r.name).pathname));
      return { files: files.length, bytes: files.reduce((n, r) => n + (r.decodedBodySize || 0), 0) };
    });
    const kB = (b) => `${(b / 1024).toFixed(0)} kB`;
    for (const [what, hash, selector] of [['home page (use case list)', '#/', '[data-testid="usecase-list"]'],
      ['videocall drawing', '#/usecase/videocall', '.state-box']]) {
      const renders = [];
      let files = null;
      for (let i = 0; i < 7; i++) {
        const cdp = await context.newCDPSession(page);
        await cdp.send('Network.clearBrowserCache');
        await page.goto('about:blank');
        const t0 = Date.now();
        await page.goto(`${base}${hash}`);
        await page.waitForSelector(selector);
        renders.push(Date.now() - t0);
        files = await loaded();
        await cdp.detach();
      }
      console.log(`browser: first render of the ${what}, cold cache: ${stats(renders)}; ${files.files} scripts/styles, ${kB(files.bytes)} loaded`);
    }
    await page.goto(`${base}#/usecase/videocall`);
    await page.waitForSelector('.state-box');
    await page.click('[data-testid="plan-button"]');
    await page.waitForSelector('[data-testid="plan-list"] li');
    await page.click('[data-testid="state-box-at_base"]');
    await page.waitForSelector('[data-testid="state-edit-label"]');
    const edits = [];
    for (let i = 0; i < iterations; i++) {
      const ms = await page.evaluate((n) => new Promise((done) => {
        const status = document.querySelector('[data-testid="refresh-status"]');
        const before = Number(status.getAttribute('data-refreshes'));
        const input = document.querySelector('[data-testid="state-edit-label"]');
        const setter = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value').set;
        const t0 = performance.now();
        const observer = new MutationObserver(() => {
          if (Number(status.getAttribute('data-refreshes')) > before && document.querySelector('[data-testid="plan-list"] li')) {
            observer.disconnect();
            requestAnimationFrame(() => done(performance.now() - t0));
          }
        });
        observer.observe(status, { attributes: true });
        setter.call(input, `At the charging base ${n}`);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }), i);
      edits.push(ms);
    }
    console.log(`browser: edit -> diagnostics and plan refreshed on screen (incl. 50 ms debounce): ${stats(edits)}`);
    await context.close();
  } finally {
    server.kill('SIGTERM');
    rmSync(userDataDir, { recursive: true, force: true });
    rmSync(scratch, { recursive: true, force: true });
  }
}

main().catch((e) => { console.error(`bench failed: ${e.message}`); process.exit(1); });
