// Studio benchmark: frame time of the canvas with 500 boxes while a run is
// shown live (each event re-renders the timeline, the plan on the canvas, the
// running arrow and the box the belief matches).
//   node bench/studio/run_frames.mjs --optio build/src/cli/optio [--speed 1|10] [--runs 3]
// The videocall use case plus 489 more boxes (500 in all) in a fresh project;
// a simulation with the call-cancelled scenario is started through the UI and
// followed over SSE. Frame times are the intervals between requestAnimationFrame
// callbacks in Chromium (Debian's, headless) from the start of the run to its
// end, with the long tasks (> 50 ms, PerformanceObserver) in that span.
// Prints figures; asserts nothing (speed targets are not test asserts).
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..', '..');
const { launchChromium, startStudio, tid, waitFor } = await import(join(repo, 'web', 'e2e', 'lib.mjs'));
const require = createRequire(join(repo, 'web', 'package.json'));
const { parse, stringify } = require('yaml');
const args = process.argv.slice(2);
const opt = (name, fallback) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const optio = resolve(opt('--optio', join(repo, 'build/src/cli/optio')));
const speed = opt('--speed', '1');
const runs = Number(opt('--runs', '3'));
const BOXES = 500;

const quantile = (sorted, p) => sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
function summary(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return `median ${quantile(s, 0.5).toFixed(1)} ms, p95 ${quantile(s, 0.95).toFixed(1)} ms, p99 ${quantile(s, 0.99).toFixed(1)} ms, max ${s[s.length - 1].toFixed(1)} ms (n=${s.length})`;
}

async function main() {
  if (!existsSync(optio)) throw new Error(`no optio at ${optio}`);
  if (!existsSync(join(repo, 'web', 'dist', 'index.html'))) throw new Error('web/dist is missing: npm run build in web/');
  const scratch = mkdtempSync(join(tmpdir(), 'optio-bench-frames-'));
  const project = join(scratch, 'project');
  mkdirSync(join(project, 'usecases'), { recursive: true });
  cpSync(join(repo, 'examples', 'robots'), join(project, 'robots'), { recursive: true });
  cpSync(join(repo, 'examples', 'scenarios'), join(project, 'scenarios'), { recursive: true });
  const model = parse(readFileSync(join(repo, 'examples', 'usecases', 'videocall.yaml'), 'utf8'));
  const points = ['charging_base', 'hall_announce', 'hall_tv', 'hall_call'];
  for (let i = 0; model.states.length < BOXES; i++) {
    model.states.push({ id: `extra_${i}`, label: `Extra situation ${i}`, position: { x: (i % 25) * 240, y: 600 + Math.floor(i / 25) * 140 },
      facts: [`(robot_at ${points[i % 4]})`, '(robot_free)'] });
  }
  model.name = 'big';
  writeFileSync(join(project, 'usecases', 'big.yaml'), stringify(model));
  const studio = await startStudio(optio, project, join(repo, 'web', 'dist'));
  const browser = await launchChromium();
  try {
    const page = browser.context.pages()[0] ?? (await browser.context.newPage());
    const all = [];
    for (let r = 0; r < runs; r++) {
      await page.goto(`${studio.base}#/usecase/big/run`);
      await page.waitForSelector('.state-box');
      await waitFor('500 boxes drawn', async () => (await page.$$('.react-flow__node')).length === BOXES, 30000);
      await waitFor('the scenario list', async () => (await page.$$(`${tid('run-scenario')} option[value="videocall-call-cancelled"]`)).length === 1);
      await page.selectOption(tid('run-scenario'), 'videocall-call-cancelled');
      await page.click(tid(`run-speed-${speed}`));
      await page.evaluate(() => {
        const w = window;
        w.__frames = [];
        w.__long = [];
        w.__measuring = true;
        let last = performance.now();
        const tick = (now) => { w.__frames.push(now - last); last = now; if (w.__measuring) requestAnimationFrame(tick); };
        requestAnimationFrame(tick);
        new PerformanceObserver((list) => { for (const e of list.getEntries()) w.__long.push(e.duration); }).observe({ type: 'longtask' });
      });
      const t0 = Date.now();
      await page.click(tid('run-start'));
      await waitFor('the run to end', async () => ['goals-reached', 'failed', 'fallback-reached', 'stopped']
        .includes(await page.getAttribute(tid('run-status'), 'data-status').catch(() => '')), 120000);
      const { frames, long } = await page.evaluate(() => { window.__measuring = false; return { frames: window.__frames.slice(1), long: window.__long }; });
      const events = Number(await page.getAttribute(tid('scrubber'), 'max'));
      console.log(`run ${r + 1}: ${events} events in ${((Date.now() - t0) / 1000).toFixed(1)} s at speed x${speed}; frames: ${summary(frames)}; `
        + `long tasks: ${long.length}${long.length ? ` (max ${Math.max(...long).toFixed(0)} ms)` : ''}`);
      all.push(...frames);
    }
    console.log(`canvas with ${BOXES} boxes during a run, all runs: ${summary(all)}; `
      + `frames over 33 ms: ${(100 * all.filter((f) => f > 33.4).length / all.length).toFixed(1)}%`);
  } finally {
    await browser.close();
    await studio.stop();
    rmSync(scratch, { recursive: true, force: true });
  }
}

main().catch((error) => { console.error(error.message); process.exit(1); });
