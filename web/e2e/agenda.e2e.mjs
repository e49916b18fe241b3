// Browser end to end of the studio's agenda (issue 18, item 7), with Debian's Chromium:
//   node e2e/agenda.e2e.mjs --optio ../build/src/cli/optio [--keep]
// - the real `optio serve` on a copy of examples/ with a simulated robot clarc1;
// - book "video call for Ana at 16:00" in the agenda, counting the UI actions
//   (click = 1, typed entry = 1, drop-down = 2): at most 5. The browser runs in a
//   time zone where it is now between 16:00 and 17:00, so the call is due and
//   the service starts it at once; watch it run to its end in the live view;
// - pause a running call at its next safe point and resume it; a schedule entry added
//   through the API listed in the day's schedule;
// - cancel another mission (a call for Bob at 23:59) and reprioritise a third;
// - the plain `optio studio` says how to start the service instead.
// Screenshots in web/test-output/agenda/. Exits non-zero on failure.
import { cpSync, existsSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import {
  apiJson, assert, finish, freePort, launchChromium, screenshot, screenshotsTo, spawnLogged, startStudio, step, suiteOptions, tid, waitFor,
} from './lib.mjs';

const { webDir, repo, optio, keep } = suiteOptions();

// A zone (Etc/GMT-N is UTC+N) where the local time now is 16:xx.
function zoneAtFourPm(now = new Date()) {
  let offset = 16 - now.getUTCHours();
  if (offset > 14) offset -= 24;
  if (offset < -12) offset += 24;
  return offset === 0 ? 'Etc/GMT' : `Etc/GMT${offset > 0 ? '-' : '+'}${Math.abs(offset)}`;
}

async function startServe(project, scenario) {
  const port = await freePort();
  const child = spawnLogged(optio, ['serve', project, '--robot', 'clarc1=sim', '--scenario', `clarc1=${scenario}`, '--port', String(port),
    '--web-dir', join(webDir, 'dist')]);
  const serve = { child, base: `http://127.0.0.1:${port}/` };
  await waitFor('optio serve to answer', async () => {
    if (child.exitCode !== null) throw new Error(`optio serve exited ${child.exitCode}:\n${child.log}`);
    return (await fetch(`${serve.base}api/service/status`)).ok;
  }, 30000);
  serve.stop = async () => { child.kill('SIGTERM'); await child.exited; };
  return serve;
}

const api = apiJson;
// The booking form of the videocall: its patient typed over the selected default, then a time (or none).
async function bookCall(page, patient, time) {
  await page.click(tid('book-videocall'));
  await page.waitForSelector(tid('book-param-patient'));
  await page.keyboard.type(patient);
  if (time) await page.fill(tid('book-time'), time);
  await page.click(tid('book-submit'));
}

const missionsOf = async (base) => (await api(base, 'GET', '/api/service/missions')).missions;
const missionLabelled = async (base, label) => (await missionsOf(base)).find((m) => m.label === label);

async function main() {
  if (!existsSync(optio)) throw new Error(`no optio binary at ${optio}: build it first (cmake --build build --target optio)`);
  if (!existsSync(join(webDir, 'dist', 'index.html'))) throw new Error('web/dist is missing: run `npm run build` first');
  screenshotsTo(join(webDir, 'test-output', 'agenda'));
  const scratch = mkdtempSync(join(tmpdir(), 'optio-e2e-agenda-'));
  const project = join(scratch, 'project');
  mkdirSync(project, { recursive: true });
  for (const part of ['usecases', 'robots']) cpSync(join(repo, 'examples', part), join(project, part), { recursive: true });
  cpSync(join(repo, 'examples', 'service.yaml'), join(project, 'service.yaml'));
  // Slow enough that the call is seen running, short enough for a test.
  const scenario = join(scratch, 'steady.yaml');
  writeFileSync(scenario, 'name: steady\ndurations:\n  default: 400ms\n');
  let serve;
  let browser;
  try {
    serve = await startServe(project, scenario);
    const timezoneId = zoneAtFourPm();
    browser = await launchChromium({ timezoneId });
    const page = browser.context.pages()[0] ?? (await browser.context.newPage());
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    const open = async () => {
      await page.goto(`${serve.base}#/agenda`);
      await page.waitForSelector(tid('agenda'));
      await waitFor('the agenda to follow the service live', async () => (await page.getAttribute(tid('agenda'), 'data-connected')) === 'true');
      await page.waitForSelector(tid('book-videocall'));
    };

    await step(`book "video call for Ana at 16:00" in at most 5 UI actions (browser in ${timezoneId}), and watch it run to its end`, async () => {
      await open();
      await page.click(tid('agenda-link'));  // the top bar's link leads here (not counted: the page is open)
      await screenshot(page, 'agenda-before-booking');
      const actions = [];
      await page.click(tid('book-videocall')); actions.push('click "Book videocall"');
      await page.waitForSelector(tid('book-param-patient'));
      assert(await page.evaluate(() => document.activeElement?.getAttribute('data-testid') === 'book-param-patient'), 'the patient field has the focus');
      assert((await page.inputValue(tid('book-param-patient'))) === 'patient01', 'the form is prefilled from the declared default');
      await page.keyboard.type('ana'); actions.push('type "ana" (the prefilled default is selected)');
      await page.fill(tid('book-time'), '16:00'); actions.push('type "16:00" in the time field');
      await screenshot(page, 'booking-form-filled');
      await page.click(tid('book-submit')); actions.push('click "Book"');
      console.log(`     booking took ${actions.length} UI actions: ${actions.join(', ')}`);
      assert(actions.length <= 5, `at most 5 actions, took ${actions.length}`);
      await page.waitForSelector(tid('agenda-message-info'));
      const mission = await missionLabelled(serve.base, 'videocall for ana');
      assert(mission, 'the service holds a mission "videocall for ana"');
      assert(mission.request.parameters.patient === 'ana' && mission.request.parameters.hall === 'hall_announce', `its parameters: ${JSON.stringify(mission.request.parameters)}`);
      const start = Date.parse(mission.request.earliest_start ?? '');
      const local = new Date(start).toLocaleTimeString('en-GB', { timeZone: timezoneId, hour: '2-digit', minute: '2-digit' });
      assert(local === '16:00', `it starts at 16:00 in the browser's zone, not ${local} (${mission.request.earliest_start})`);
      assert(start <= Date.now() && Date.now() - start < 3600e3, 'which has just passed there: the call is due');
      await waitFor('the live view of the call', async () => (await page.getAttribute(tid('live-run'), 'data-mission')) === String(mission.id), 20000);
      await waitFor('a command of the call in the live timeline', async () => (await page.locator(`${tid('live-run')} li.command`).count()) > 0, 20000);
      await screenshot(page, 'call-running-live');
      // Read in one go: once the call is over the idle use case (charge) starts and the view moves on to it.
      const liveView = () => page.evaluate(() => {
        const view = document.querySelector('[data-testid="live-run"]');
        return view && {
          mission: view.getAttribute('data-mission'),
          status: view.querySelector('[data-testid="live-run-status"]')?.getAttribute('data-status'),
          commands: [...view.querySelectorAll('li.command .text')].map((e) => e.textContent),
          finished: view.querySelectorAll('li.finished').length,
        };
      });
      let ended = null;
      await waitFor('the call to reach its goals in the live view', async () => {
        const v = await liveView();
        if (v?.mission === String(mission.id) && v.status === 'goals-reached') ended = v;
        return ended !== null;
      }, 60000);
      await screenshot(page, 'call-finished-live');
      assert(ended.finished === 1, 'the timeline shows the end of the run');
      assert(ended.commands.some((c) => c.includes('start_videocall') && c.includes('ana')), `the robot started a call with Ana: ${ended.commands.join(' | ')}`);
      assert(!ended.commands.some((c) => c.includes('patient01')), `no command for patient01: ${ended.commands.join(' | ')}`);
      await waitFor('the mission to be done on the page', async () => (await page.getAttribute(tid(`mission-${mission.id}`), 'data-state')) === 'done');
      assert((await missionLabelled(serve.base, 'videocall for ana')).state === 'done', 'the service says done');
      await waitFor('the service log to say it finished', async () => (await page.locator(`${tid('service-log')} li[data-event="finished"]`).count()) > 0);
      await screenshot(page, 'call-done-in-the-agenda');
    });

    await step('pause a running call at its next safe point, then resume it', async () => {
      await open();
      await bookCall(page, 'carla', '');  // no time: as soon as possible
      await waitFor('the call for Carla', async () => !!(await missionLabelled(serve.base, 'videocall for carla')));
      const carla = await missionLabelled(serve.base, 'videocall for carla');
      await page.waitForSelector(`${tid('running-clarc1')} ${tid(`pause-${carla.id}`)}`, { timeout: 20000 });
      await page.click(tid(`pause-${carla.id}`));
      await waitFor('Carla\'s call paused', async () => (await page.getAttribute(tid(`mission-${carla.id}`), 'data-state')) === 'paused', 20000);
      await screenshot(page, 'carla-paused');
      await page.click(tid(`resume-${carla.id}`));
      await waitFor('the service log to say it goes on', async () => (await page.locator(`${tid('service-log')} li[data-event="resumed"]`).count()) > 0, 20000);
      await waitFor('Carla\'s call done', async () => (await missionLabelled(serve.base, 'videocall for carla')).state === 'done', 60000);
      await waitFor('and done on the page', async () => (await page.getAttribute(tid(`mission-${carla.id}`), 'data-state')) === 'done');
    });

    await step('the day\'s schedule: an entry added through the API shows in the agenda', async () => {
      const once = new Date(Date.now() + 2 * 3600e3).toISOString().replace(/\.\d+Z$/, 'Z');  // later today, in the browser's zone
      const added = await fetch(`${serve.base}api/service/schedule/entries`, {
        method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ usecase: 'announcer', once, label: 'menu announcement, once' }),
      });
      if (added.status === 404) {  // a service without schedules
        await open();
        await page.waitForSelector(tid('schedule-none'));
        return;
      }
      assert(added.ok, `the entry is added: ${added.status} ${await added.text()}`);
      await open();
      await page.reload();
      await page.waitForSelector(tid('schedule'));
      const rows = await page.$$eval(`${tid('schedule')} tbody tr`, (trs) => trs.map((tr) => ({ text: tr.textContent, state: tr.getAttribute('data-state') })));
      const row = rows.find((r) => r.text.includes('menu announcement, once'));
      assert(row && row.state === 'upcoming', `the occurrence is listed as upcoming: ${JSON.stringify(rows)}`);
      await screenshot(page, 'schedule');
    });

    await step('cancel another mission: a call for Bob at 23:59', async () => {
      await open();
      await bookCall(page, 'bob', '23:59');
      await waitFor('the call for Bob', async () => !!(await missionLabelled(serve.base, 'videocall for bob')));
      const bob = await missionLabelled(serve.base, 'videocall for bob');
      await page.waitForSelector(`${tid('queue-clarc1')} ${tid(`mission-${bob.id}`)}, ${tid('queue-any')} ${tid(`mission-${bob.id}`)}`);
      await screenshot(page, 'bob-queued');
      await page.click(tid(`cancel-${bob.id}`));
      await waitFor('Bob\'s call cancelled on the page', async () => (await page.getAttribute(tid(`mission-${bob.id}`), 'data-state')) === 'cancelled');
      assert((await missionLabelled(serve.base, 'videocall for bob')).state === 'cancelled', 'the service says cancelled');
      await waitFor('the service log to say so', async () => (await page.locator(`${tid('service-log')} li[data-event="cancelled"]`).count()) > 0);
      await screenshot(page, 'bob-cancelled');
    });

    await step('reprioritise a queued mission', async () => {
      await open();
      const later = new Date(Date.now() + 6 * 3600e3).toISOString().replace(/\.\d+Z$/, 'Z');
      const { mission } = await api(serve.base, 'POST', '/api/service/missions', { usecase: 'announcer', earliest_start: later, label: 'menu announcement' });
      await page.waitForSelector(tid(`priority-${mission.id}`));
      await page.fill(tid(`priority-${mission.id}`), '9');
      await page.click(tid(`priority-set-${mission.id}`));
      await waitFor('priority 9 at the service', async () => (await api(serve.base, 'GET', `/api/service/missions/${mission.id}`)).mission.priority === 9);
      await waitFor('the service log to explain it', async () => (await page.locator(`${tid('service-log')} li[data-event="reprioritised"]`).count()) > 0);
      await screenshot(page, 'reprioritised');
    });

    await step('a wrong parameter is refused at its field, with the service\'s words', async () => {
      await open();
      await bookCall(page, 'hall_tv', '');  // a point, not a patient
      await page.waitForSelector(tid('book-error'));
      const text = await page.textContent(tid('book-error'));
      assert(text.includes('takes a patient'), `the error says what was expected: ${text}`);
      assert((await page.getAttribute(tid('book-param-patient'), 'aria-invalid')) === 'true', 'the patient field is marked');
      await screenshot(page, 'booking-refused');
    });

    await step('the plain studio has no service: the agenda says how to start it', async () => {
      const studio = await startStudio(optio, project, join(webDir, 'dist'));
      try {
        await page.goto(`${studio.base}#/agenda`);
        await page.waitForSelector(tid('agenda-no-service'));
        assert((await page.textContent(tid('agenda-no-service'))).includes('optio serve PROJECT --robot clarc1=sim'), 'it names the command');
        await screenshot(page, 'no-service');
      } finally { await studio.stop(); }
    });

    await step('no page errors', async () => { assert(pageErrors.length === 0, `page errors: ${pageErrors.join('; ')}`); });
  } finally {
    await browser?.close();
    if (serve) await serve.stop();
    if (!keep) rmSync(scratch, { recursive: true, force: true });
    else console.log(`kept ${scratch}`);
  }
}

main().then(() => finish(), (error) => finish(error));
