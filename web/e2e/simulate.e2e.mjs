// Browser end to end of running in the studio (issue 15), with Debian's Chromium:
//   node e2e/simulate.e2e.mjs --optio ../build/src/cli/optio [--keep]
// - simulate the videocall, set call_cancelled during identification: the
//   divergence, the replan and the robot back at its base, on canvas and timeline;
// - record that as a scenario and re-run it with `optio run --scenario`: same outcome;
// - open the finished run from the history, seek to the replan: the canvas then;
// - two tabs watch one run and both see every event;
// - a CLI run on the project shows live in the studio and is stopped from it;
// - over MQTT (a mosquitto started here on a free loopback port, `optio robot
//   sim --mqtt`): the CLI run shows live and the studio stops it;
// - kill the studio during a run, restart it: the run is in the history up to the kill.
// Screenshots in web/test-output/simulate/. Exits non-zero on failure.
import { spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir, userInfo } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  apiJson, assert, finish, freePort, launchChromium, results, screenshot, screenshotsTo, spawnLogged, startStudio, step, tid, waitFor,
} from './lib.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const webDir = resolve(here, '..');
const repo = resolve(webDir, '..');
const args = process.argv.slice(2);
const optioArg = args.indexOf('--optio');
const optio = resolve(optioArg >= 0 ? args[optioArg + 1] : join(repo, 'build/src/cli/optio'));
const keep = args.includes('--keep');

const REPLAN = ['(cancel_call patient01)', '(move hall_call charging_base)'];

const api = (studio, method, path, body) => apiJson(studio.base, method, path, body);
const runOf = (studio, id) => api(studio, 'GET', `/api/runs/${id}`);
const attr = (page, id, name) => page.getAttribute(tid(id), name);
const runStatus = (page) => attr(page, 'run-status', 'data-status');
const timelineSeqs = (page) => page.$$eval(`${tid('timeline')} > li`, (items) => items.map((i) => Number(i.getAttribute('data-seq'))));
const eventCount = async (page) => Number(await attr(page, 'scrubber', 'max'));
const runIdOf = (page) => /\/run\/(\w+)/.exec(page.url())?.[1];
const isCurrent = async (page, testid) => (await page.getAttribute(tid(testid), 'data-current')) === 'true';

// The plans of a run: every plan and replan, in order.
const plansOf = (events) => events.filter((e) => e.event === 'plan' || e.event === 'replan').map((e) => e.plan);

async function startSimulation(page, base, { scenario = '', speed = '0', paused = false } = {}) {
  await page.goto(`${base}#/usecase/videocall/run`);
  await page.waitForSelector(tid('run-start'));
  // The scenario list loads by itself; pick once it is there.
  if (scenario) await waitFor(`scenario ${scenario} offered`, async () => (await page.$$(`${tid('run-scenario')} option[value="${scenario}"]`)).length === 1);
  await page.selectOption(tid('run-scenario'), scenario);
  await page.click(tid(`run-speed-${speed}`));
  if (paused) await page.check(tid('run-paused'));
  await page.click(tid('run-start'));
  await waitFor('the run opens', async () => !!runIdOf(page) && !!(await page.$(tid('run-status'))));
  return runIdOf(page);
}

async function main() {
  if (!existsSync(optio)) throw new Error(`no optio binary at ${optio}: build it first (cmake --build build --target optio)`);
  if (!existsSync(join(webDir, 'dist', 'index.html'))) throw new Error('web/dist is missing: run `npm run build` first');
  screenshotsTo(join(webDir, 'test-output', 'simulate'));
  const scratch = mkdtempSync(join(tmpdir(), 'optio-e2e-simulate-'));
  const project = join(scratch, 'project');
  mkdirSync(join(project, 'usecases'), { recursive: true });
  cpSync(join(repo, 'examples', 'robots'), join(project, 'robots'), { recursive: true });
  cpSync(join(repo, 'examples', 'scenarios'), join(project, 'scenarios'), { recursive: true });
  cpSync(join(repo, 'examples', 'usecases', 'videocall.yaml'), join(project, 'usecases', 'videocall.yaml'));
  const history = join(project, '.optio', 'runs.sqlite');
  // Slow enough to watch and stop a real-time run (outside the project's scenarios).
  const slow = join(scratch, 'slow.yaml');
  writeFileSync(slow, 'name: slow\ndurations:\n  default: 1s\n  move: 4s\n');
  const children = [];
  let studio;
  let browser;
  try {
    studio = await startStudio(optio, project, join(webDir, 'dist'));
    browser = await launchChromium();
    const { context } = browser;
    const page = context.pages()[0] ?? (await context.newPage());
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    let cancelledRun = null;
    let recordedFile = null;

    await step('simulate the videocall, set call_cancelled during identification: divergence, replan, back at the base', async () => {
      const id = await startSimulation(page, studio.base, { paused: true });
      cancelledRun = id;
      await page.waitForSelector(tid('inject-call_cancelled'));
      await screenshot(page, 'simulation-paused-at-start');
      // Step one command at a time until the robot identifies the patient.
      const identifying = () => page.$$eval(`${tid('timeline')} li.command`, (items) => items.some((li) =>
        li.textContent.includes('identify_person') && ['sent', 'running'].includes(li.querySelector('[data-testid="command-status"]')?.textContent)));
      // A step ends when a command has finished and the next one is sent (the executor
      // sends it at once), with the clock paused again.
      const commandWaiting = () => page.$$eval(`${tid('timeline')} li.command [data-testid="command-status"]`,
        (items) => items.some((i) => ['sent', 'running'].includes(i.textContent)));
      for (let i = 0; i < 30 && !(await identifying()); i++) {
        const before = await eventCount(page);
        await page.click(tid('run-step'));
        await waitFor('the step to finish a command', async () => (await eventCount(page)) > before && !!(await page.$(tid('run-resume')))
          && (await commandWaiting()));
      }
      assert(await identifying(), 'the robot is identifying the patient');
      await waitFor('the identify arrow is the current one', () => isCurrent(page, 'edge-label-identify'));
      await screenshot(page, 'identifying-the-patient');
      await page.click(tid('inject-call_cancelled'));
      await page.click(tid('run-resume'));
      await waitFor('the run ends', async () => (await runStatus(page)) === 'goals-reached', 30000);
      const divergence = page.locator(`${tid('timeline')} li.divergence`);
      assert((await divergence.count()) === 1, 'one divergence in the timeline');
      assert((await divergence.textContent()).includes('(call_cancelled patient01)'), 'the divergence names its fact');
      assert((await page.locator(`${tid('timeline')} li.replan`).count()) === 1, 'one replan in the timeline');
      assert(await isCurrent(page, 'state-box-at_base'), 'the robot is back at the charging base on the canvas');
      assert(!!(await page.$(tid('edge-steps-cancel'))) && !!(await page.$(tid('edge-steps-go_back'))), 'the new plan replaced the old one on the canvas');
      assert(!(await page.$(tid('edge-steps-start_call'))), 'the old plan is gone from the canvas');
      const { events } = await runOf(studio, id);
      assert(JSON.stringify(plansOf(events).at(-1)) === JSON.stringify(REPLAN), `the replan is ${REPLAN.join(', ')}`);
      assert(events.some((e) => e.event === 'variable_update' && e.variable === 'call_cancelled' && e.value === 'true'), 'the injection is in the trace');
      await screenshot(page, 'call-cancelled-back-at-base');
    });

    await step('record it as a scenario and re-run it with the CLI: the same outcome', async () => {
      assert(cancelledRun, 'the simulation ran');
      await page.fill(tid('record-name'), 'videocall-recorded-cancel');
      await page.click(tid('record-scenario'));
      await page.waitForSelector(tid('record-done'));
      recordedFile = join(project, 'scenarios', 'videocall-recorded-cancel.yaml');
      assert(existsSync(recordedFile), 'the scenario file is written');
      await screenshot(page, 'recorded-as-scenario');
      const trace = join(scratch, 'cli.jsonl');
      const cli = spawnSync(optio, ['run', join(project, 'usecases', 'videocall.yaml'), '--scenario', recordedFile, '--virtual-time',
        '--trace', trace, '--no-history', '-q'], { encoding: 'utf8', timeout: 60000 });
      assert(cli.status === 0, `optio run exits 0 (goals reached), got ${cli.status}: ${cli.stderr}`);
      const cliEvents = readFileSync(trace, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
      const { events } = await runOf(studio, cancelledRun);
      assert(JSON.stringify(plansOf(cliEvents)) === JSON.stringify(plansOf(events)), `the same plans: ${JSON.stringify(plansOf(cliEvents))}`);
      const divergences = (list) => list.filter((e) => e.event === 'divergence').map((e) => e.added);
      assert(JSON.stringify(divergences(cliEvents)) === JSON.stringify(divergences(events)), 'the same divergence');
      assert(cliEvents.at(-1).value === events.at(-1).value, 'the same final status');
    });

    await step('open the finished run from the history and seek to the replan: the canvas at that moment', async () => {
      assert(cancelledRun, 'the simulation ran');
      await page.goto(`${studio.base}#/runs`);
      await page.waitForSelector(tid(`run-row-${cancelledRun}`));
      const row = page.locator(tid(`run-row-${cancelledRun}`));
      assert((await row.getAttribute('data-status')) === 'goals-reached', 'the history shows its outcome');
      const cells = await row.locator('td').allTextContents();
      assert(cells[1] === 'videocall' && cells[7] === '1', `use case and replans shown: ${cells.join(' | ')}`);
      await screenshot(page, 'history');
      // Keyboard: focus the row, Enter opens it.
      await row.focus();
      await page.keyboard.press('Enter');
      await page.waitForSelector(tid('timeline'));
      await waitFor('the whole run loaded', async () => (await runStatus(page)) === 'goals-reached');
      await page.locator(`${tid('timeline')} li.replan button.entry`).click();
      await waitFor('the scrubber at the replan', async () => (await page.textContent(tid('scrubber-position'))).includes('replan'));
      assert((await page.locator(`${tid('timeline')} li.goal`).count()) === 0, 'the timeline stops at the replan');
      assert(await isCurrent(page, 'state-box-call_cancelled'), 'the belief is in "Call cancelled" at the replan');
      assert(!!(await page.$(tid('edge-steps-cancel'))), 'the new plan is on the canvas');
      await screenshot(page, 'replay-at-the-replan');
      // Back one event: the old plan, before the replan.
      await page.focus(tid('scrubber'));
      await page.keyboard.press('ArrowLeft');
      await waitFor('the plan before the replan', async () => !!(await page.$(tid('edge-steps-start_call'))));
      await screenshot(page, 'replay-just-before-the-replan');
    });

    await step('export the trace as JSON lines', async () => {
      const { events } = await runOf(studio, cancelledRun);
      const href = await page.getAttribute(tid('run-export'), 'href');
      const text = await (await fetch(new URL(href, studio.base))).text();
      const lines = text.trim().split('\n').map((l) => JSON.parse(l));
      assert(lines.length === events.length && lines.at(-1).event === 'run_finished', 'every event, one per line');
    });

    await step('make the running command fail: the command fails and the run plans around it', async () => {
      await startSimulation(page, studio.base, { paused: true });
      await page.waitForSelector(tid('inject-command-fail'));
      await waitFor('a command is running', async () => !(await page.isDisabled(tid('inject-command-fail'))));
      await page.click(tid('inject-command-fail'));
      await page.click(tid('run-resume'));
      await waitFor('the run ends', async () => ['goals-reached', 'fallback-reached', 'failed'].includes(await runStatus(page)), 30000);
      const statuses = await page.$$eval(`${tid('timeline')} li.command [data-testid="command-status"]`, (items) => items.map((i) => i.textContent));
      assert(statuses.includes('failed'), `a command failed: ${statuses.join(', ')}`);
      const kinds = await page.$$eval(`${tid('timeline')} > li`, (items) => items.map((i) => i.className.split(' ')[0]));
      assert(kinds.includes('alert') && (kinds.includes('replan') || kinds.includes('fallback') || kinds.includes('no-plan')),
        `the failure is an alert, then a replan or the fallback: ${[...new Set(kinds)].join(', ')}`);
      await screenshot(page, 'command-made-to-fail');
    });

    await step('two tabs watch one run: both see every event', async () => {
      const id = await startSimulation(page, studio.base, { scenario: 'videocall-call-cancelled', speed: '10', paused: true });
      const second = await context.newPage();
      await second.goto(page.url());
      await second.waitForSelector(tid('run-status'));
      await screenshot(second, 'second-tab-watching');
      await page.click(tid('run-resume'));
      await waitFor('both tabs see the end', async () => (await runStatus(page)) === 'goals-reached' && (await runStatus(second)) === 'goals-reached', 30000);
      const { events } = await runOf(studio, id);
      for (const [name, tab] of [['first', page], ['second', second]]) {
        assert((await eventCount(tab)) === events.length, `the ${name} tab has all ${events.length} events, got ${await eventCount(tab)}`);
      }
      const a = await timelineSeqs(page);
      const b = await timelineSeqs(second);
      assert(a.length > 40 && JSON.stringify(a) === JSON.stringify(b), 'the same timeline in both tabs');
      await screenshot(page, 'two-tabs-first');
      await second.close();
    });

    await step('a CLI run on the project shows live in the studio and is stopped from it', async () => {
      // Real time (no --virtual-time): the moves take seconds, long enough to watch.
      const before = new Set((await api(studio, 'GET', '/api/runs')).runs.map((r) => r.id));
      const cli = spawnLogged(optio, ['run', join(project, 'usecases', 'videocall.yaml'), '--scenario', slow, '--history', history, '-q']);
      children.push(cli);
      await page.goto(`${studio.base}#/runs`);
      let id = null;
      await waitFor('the CLI run is listed live', async () => {
        id = (await api(studio, 'GET', '/api/runs')).runs.find((r) => r.live && !before.has(r.id))?.id ?? null;
        return id !== null && !!(await page.$(`${tid('live-runs')} ${tid(`run-row-${id}`)}`));
      });
      await screenshot(page, 'cli-run-live');
      await page.click(tid(`run-row-${id}`));
      await page.waitForSelector(tid('timeline'));
      const seen = await eventCount(page);
      await waitFor('its events come live', async () => (await eventCount(page)) > seen);
      await page.click(tid('run-stop'));
      const { code } = await Promise.race([cli.exited, new Promise((r) => setTimeout(() => r({ code: 'still running' }), 15000))]);
      assert(code !== 0 && code !== 'still running', `the CLI run ended early (${code})`);
      await waitFor('the studio shows it stopped', async () => (await runStatus(page)) === 'stopped', 15000);
      const { run } = await runOf(studio, id);
      assert(run.status === 'stopped' && run.origin === 'cli', `status stopped, origin cli: ${run.status} ${run.origin}`);
      await screenshot(page, 'cli-run-stopped');
    });

    await step('over MQTT: a CLI run on a robot served by `optio robot sim --mqtt` shows live and is stopped from the studio', async () => {
      const brokerDir = mkdtempSync(join(scratch, 'mosquitto-'));
      const port = await freePort();
      writeFileSync(join(brokerDir, 'mosquitto.conf'), `user ${userInfo().username}\nlistener ${port} 127.0.0.1\nallow_anonymous true\npersistence false\n`);
      const broker = spawnLogged('/usr/sbin/mosquitto', ['-c', join(brokerDir, 'mosquitto.conf')]);
      children.push(broker);
      await waitFor('mosquitto to listen', () => new Promise((ok) => {
        import('node:net').then(({ connect }) => {
          const socket = connect(port, '127.0.0.1', () => { socket.destroy(); ok(true); });
          socket.on('error', () => ok(false));
        });
      }));
      const url = `mqtt://127.0.0.1:${port}/clarc`;
      const robot = spawnLogged(optio, ['robot', 'sim', '--mqtt', url, '--robot-profile', join(project, 'robots', 'clarc'), '--scenario', slow]);
      children.push(robot);
      const before = new Set((await api(studio, 'GET', '/api/runs')).runs.map((r) => r.id));
      const cli = spawnLogged(optio, ['run', join(project, 'usecases', 'videocall.yaml'), '--robot', url, '--history', history, '-q']);
      children.push(cli);
      await page.goto(`${studio.base}#/runs`);
      let id = null;
      await waitFor('the MQTT run is live', async () => {
        id = (await api(studio, 'GET', '/api/runs')).runs.find((r) => r.live && r.origin === 'cli' && !before.has(r.id))?.id ?? null;
        return id !== null;
      }, 20000);
      await page.waitForSelector(tid(`run-row-${id}`));
      // The robots list: the robot of the live run, with its status and the run.
      await waitFor('the robot listed with its status and run', async () => (await page.$$eval(`${tid('robots-status')} li`,
        (items, run) => items.some((li) => li.dataset.state && li.textContent.includes(`run ${run}`)), id)));
      await screenshot(page, 'mqtt-run-live');
      await page.click(tid(`run-row-${id}`));
      await page.waitForSelector(tid('timeline'));
      await waitFor('commands sent to the MQTT robot', async () => (await page.locator(`${tid('timeline')} li.command`).count()) > 0, 15000);
      await page.click(tid('run-stop'));
      const { code } = await Promise.race([cli.exited, new Promise((r) => setTimeout(() => r({ code: 'still running' }), 15000))]);
      assert(code !== 0 && code !== 'still running', `the CLI run ended early (${code})`);
      await waitFor('the studio shows it stopped', async () => (await runStatus(page)) === 'stopped', 15000);
      await screenshot(page, 'mqtt-run-stopped');
      robot.kill('SIGTERM');
      broker.kill('SIGTERM');
    });

    await step('kill the studio during a run, restart it: the run is in the history up to the kill', async () => {
      const id = await startSimulation(page, studio.base, { scenario: 'videocall-call-cancelled', speed: '1' });
      await waitFor('a few events', async () => (await eventCount(page)) >= 12, 20000);
      studio.server.kill('SIGKILL');
      await new Promise((r) => { if (studio.server.exitCode !== null || studio.server.signalCode) r(); else studio.server.once('exit', r); });
      const seenBeforeKill = await eventCount(page);
      await screenshot(page, 'studio-killed');
      studio = await startStudio(optio, project, join(webDir, 'dist'));
      await page.goto(`${studio.base}#/runs`);
      await page.waitForSelector(tid(`run-row-${id}`));
      const status = await page.getAttribute(tid(`run-row-${id}`), 'data-status');
      assert(status === 'interrupted', `the killed run shows as interrupted, got ${status}`);
      await screenshot(page, 'history-after-restart');
      await page.click(tid(`run-row-${id}`));
      await page.waitForSelector(tid('timeline'));
      const kept = await eventCount(page);
      assert(kept >= seenBeforeKill, `the history keeps every event the tab saw before the kill (${kept} >= ${seenBeforeKill})`);
      const { events } = await runOf(studio, id);
      assert(events.every((e, i) => i === 0 || e.seq > events[i - 1].seq) && events[0].event === 'run_started', 'the events are whole and in order');
      await screenshot(page, 'killed-run-replayed');
    });

    assert(pageErrors.length === 0, `errors in the page: ${pageErrors.join('; ')}`);
  } finally {
    for (const child of children) if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
    if (browser) await browser.close();
    if (studio) {
      await studio.stop();
      if (results.some((r) => !r.ok)) console.log(`--- optio studio output ---\n${studio.log}`);
    }
    if (results.some((r) => !r.ok)) for (const child of children) console.log(`--- ${child.spawnargs.slice(0, 3).join(' ')} ---\n${child.log}`);
    if (!keep) rmSync(scratch, { recursive: true, force: true });
  }
}

main().then(() => finish(), (error) => finish(error));
