// Browser end-to-end test of Optio Studio with Debian's Chromium.
//   node e2e/run.mjs --optio ../build/src/cli/optio [--keep]
// Copies the example robot into a fresh project folder, starts `optio studio`
// on a free port, builds the announcer through the UI alone, plans it
// (Figure 10), opens the videocall example (Figure 12 highlighted), introduces
// an error, reloads, and saves from two tabs (the second gets the conflict).
// A screenshot of each step goes to web/test-output/. Exits non-zero on failure.
// Other suites live beside it as <feature>.e2e.mjs (scripts/test.sh runs them
// all), built from lib.mjs, with screenshots in web/test-output/<feature>/.
import { cpSync, rmSync, existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { crossOriginWrites } from './cross_origin.mjs';
import {
  addFact, assert, finish, launchChromium, planLines, results, sameLines, scratchProject, screenshot, screenshotsTo, settledBox, startStudio,
  step, tid, waitFor,
} from './lib.mjs';
const here = dirname(fileURLToPath(import.meta.url));
const webDir = resolve(here, '..');
const repo = resolve(webDir, '..');
const outDir = join(webDir, 'test-output');
const args = process.argv.slice(2);
const optioArg = args.indexOf('--optio');
const optio = resolve(optioArg >= 0 ? args[optioArg + 1] : join(repo, 'build/src/cli/optio'));
const keep = args.includes('--keep');

const FIGURE_10 = [
  '0: (MOVE CHARGING_BASE HALL_ANNOUNCE)',
  '1: (PLAY_SOUND HALL_ANNOUNCE)',
  '2: (SAY_MENU HALL_ANNOUNCE)',
  '3: (MOVE HALL_ANNOUNCE CHARGING_BASE)',
];
const FIGURE_12 = [
  '0: (MOVE CHARGING_BASE HALL_ANNOUNCE)',
  '1: (CALL_PATIENT HALL_ANNOUNCE PATIENT01)',
  '2: (MOVE HALL_ANNOUNCE HALL_CALL)',
  '3: (DETECT_PATIENT PATIENT01 HALL_CALL)',
  '4: (IDENTIFY_PATIENT PATIENT01)',
  '5: (START_VIDEOCALL PATIENT01)',
  '6: (FINISH_VIDEOCALL PATIENT01)',
  '7: (SAY_BYE PATIENT01)',
  '8: (MOVE HALL_CALL CHARGING_BASE)',
];

async function main() {
  if (!existsSync(optio)) throw new Error(`no optio binary at ${optio}: build it first (cmake --build build --target optio)`);
  if (!existsSync(join(webDir, 'dist', 'index.html'))) throw new Error('web/dist is missing: run `npm run build` first');
  screenshotsTo(outDir);
  const { scratch, project } = scratchProject(repo, 'optio-e2e-');
  let studio;
  let browser;
  try {
    studio = await startStudio(optio, project, join(webDir, 'dist'));
    const { base } = studio;
    browser = await launchChromium();
    const { context } = browser;
    const page = context.pages()[0] ?? (await context.newPage());
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    // Steps open another use case with edits unsaved: the studio asks first
    // (design.e2e.mjs tests that guard); here the answer is always "leave".
    page.on('dialog', (dialog) => void dialog.accept());

    await step('an empty project explains what to do', async () => {
      await page.goto(base);
      await page.waitForSelector(tid('home-empty'));
      await screenshot(page, 'empty-project');
      // Code splitting: the first screen loads neither React Flow, CodeMirror nor dagre.
      const scripts = await page.evaluate(() => performance.getEntriesByType('resource').map((r) => new URL(r.name).pathname)
        .filter((p) => p.endsWith('.js')));
      assert(scripts.length > 0, 'no script loaded?');
      const heavy = scripts.filter((p) => /xyflow|codemirror|dagre|Canvas|CodeView/.test(p));
      assert(heavy.length === 0, `the first screen loaded ${heavy.join(', ')}`);
    });

    await step('create the announcer and pick the robot', async () => {
      await page.fill(tid('new-usecase-name'), 'announcer');
      await page.selectOption(tid('new-usecase-robot'), 'clarc');
      await page.click(tid('new-usecase-create'));
      await page.waitForSelector(tid('canvas-empty'));
      assert((await page.inputValue(tid('robot-select'))) === 'clarc', 'robot clarc is picked');
      await page.click(tid('catalogue-LowActions.csv'));
      await page.waitForSelector(tid('catalogue-table-LowActions.csv'));
      await screenshot(page, 'new-usecase-robot-catalogue');
      await page.click(tid('cat-close'));  // the catalogue editor is a dialog over the studio
    });

    await step('declare types, objects and a predicate', async () => {
      await page.fill(tid('type-name'), 'point');
      await page.click(tid('type-add'));
      for (const name of ['charging_base', 'hall_announce']) {
        await page.fill(tid('object-name'), name);
        await page.click(tid('object-add'));
      }
      await page.fill(tid('predicate-name'), 'robot_at');
      await page.fill(tid('predicate-params'), 'point');
      await page.click(tid('predicate-add'));
      const objects = await page.textContent(tid('object-list'));
      assert(objects.includes('charging_base') && objects.includes('hall_announce'), 'both objects listed');
      assert((await page.textContent(tid('predicate-list'))).includes('robot_at(point)'), 'robot_at(point) listed');
    });

    await step('draw the four situations, with autocompletion and a predicate declared on the spot', async () => {
      const states = [
        ['At the charging base', ['(robot_at charging_base)']],
        ['In the hall', ['(robot_at hall_announce)']],
        ['Arrival announced', ['(robot_at hall_announce)', '(sound_played hall_announce)']],
        ['Menu announced', ['(robot_at hall_announce)']],
      ];
      for (const [label, facts] of states) {
        await page.fill(tid('state-label'), label);
        await page.click(tid('state-add'));
        await page.waitForSelector(tid('state-inspector'));
        for (const fact of facts) {
          if (fact === '(robot_at charging_base)') {
            // Type a little, complete with Tab twice, then Enter.
            await page.fill(tid('fact-input'), '(rob');
            await page.waitForSelector(tid('fact-input-suggestion-robot_at'));
            await page.press(tid('fact-input'), 'Tab');
            await page.type(tid('fact-input'), 'ch');
            await page.waitForSelector(tid('fact-input-suggestion-charging_base'));
            await page.press(tid('fact-input'), 'Tab');
            assert((await page.inputValue(tid('fact-input'))) === '(robot_at charging_base', 'autocompleted fact');
            await page.press(tid('fact-input'), 'Enter');
          } else if (fact.startsWith('(sound_played')) {
            await page.fill(tid('fact-input'), fact);
            await page.waitForSelector(tid('declare-predicate'));
            await screenshot(page, 'declare-predicate-on-the-spot');
            await page.click(tid('declare-predicate'));
          } else {
            await addFact(page, 'fact-input', fact);
          }
        }
        await waitFor(`facts of ${label}`, async () => (await page.$$(`${tid('state-facts')} li`)).length === facts.length);
      }
      assert((await page.textContent(tid('predicate-list'))).includes('sound_played(point)'), 'sound_played(point) declared with its type inferred');
      await page.click(tid('layout'));
      await screenshot(page, 'situations');
    });

    await step('connect them with actions', async () => {
      const actions = [
        ['at_the_charging_base', 'in_the_hall', 'move'],
        ['in_the_hall', 'arrival_announced', 'play_sound'],
        ['arrival_announced', 'menu_announced', 'say_menu'],
      ];
      for (const [source, target, name] of actions) {
        await page.selectOption(tid('edge-source'), source);
        await page.selectOption(tid('edge-target'), target);
        await page.fill(tid('edge-name'), name);
        await page.click(tid('edge-add'));
        await page.waitForSelector(tid('edge-inspector'));
      }
      // say_menu sets what it does explicitly: the menu was said (and nothing is removed:
      // the compiled default changes, which the box copies, delete nothing here).
      await page.check(tid('edge-explicit'));
      assert((await page.$(tid('edge-del-facts'))) === null, 'say_menu deletes nothing');
      await page.fill(tid('edge-add-input'), '(menu_said hall_announce)');
      await page.click(tid('declare-predicate'));
      await waitFor('say_menu adds menu_said', async () => (await page.textContent(tid('edge-add-facts'))).includes('(menu_said hall_announce)'));
      // The way back is drawn by dragging from one box's handle to another box.
      await page.click(tid('layout'));
      await page.click('.react-flow__controls-fitview');
      // Layout and fit-view move the boxes (animated): take their places once they stay put,
      // or a loaded machine drags from where a box was a moment ago.
      const from = await settledBox(page.locator(`${tid('rf__node-menu_announced')} .react-flow__handle-right`));
      const to = await settledBox(page.locator(`${tid('rf__node-at_the_charging_base')}`));
      await page.mouse.move(from.x + from.width / 2, from.y + from.height / 2);
      await page.mouse.down();
      await page.mouse.move(to.x + to.width / 2, to.y + to.height / 2, { steps: 12 });
      await page.mouse.move(to.x + 4, to.y + to.height / 2, { steps: 4 });
      await page.mouse.up();
      await page.waitForSelector(tid('edge-inspector'));
      await page.fill(tid('edge-edit-name'), 'move');
      await waitFor('four actions drawn', async () => (await page.$$('.react-flow__edge')).length === 4);
      await page.click(tid('layout'));
      await screenshot(page, 'actions');
    });

    await step('set the start and the goal', async () => {
      await page.click('.react-flow__pane', { position: { x: 5, y: 5 } });
      await addFact(page, 'init-input', '(robot_at charging_base)');
      await addFact(page, 'goal-input', '(menu_said hall_announce)');
      await addFact(page, 'goal-input', '(robot_at charging_base)');
      await waitFor('two goals', async () => (await page.$$(`${tid('goal-facts')} li`)).length === 2);
    });

    await step("plan: exactly Figure 10's plan", async () => {
      const lines = await planLines(page);
      sameLines(lines, FIGURE_10, 'announcer plan');
      await waitFor('plan highlighted on the canvas', async () => (await page.$$('.edge-label.in-plan')).length === 4);
      await screenshot(page, 'announcer-plan-figure-10');
    });

    await step('the generated PDDL is shown and follows the model', async () => {
      await page.click(tid('tab-domain'));
      await waitFor('domain text', async () => (await page.textContent(tid('code-domain'))).includes('(:action say_menu'));
      await screenshot(page, 'generated-domain');
      const loaded = await page.evaluate(() => performance.getEntriesByType('resource').map((r) => r.name).join(' '));
      assert(/codemirror/.test(loaded) && /xyflow/.test(loaded), 'the viewer and the drawing were loaded on demand');
      await page.click(tid('tab-plan'));
    });

    await step('save with Ctrl+S, reload and find the work saved', async () => {
      await page.keyboard.press('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      await page.reload();
      await page.waitForSelector(tid('state-box-arrival_announced'));
      assert((await page.$$('.state-box')).length === 4, 'four situations after reload');
      assert((await page.$$('.react-flow__edge')).length === 4, 'four actions after reload');
      sameLines(await planLines(page), FIGURE_10, 'announcer plan after reload');
      await screenshot(page, 'reloaded');
    });

    await step('introduce an error: its diagnostic selects and highlights its box', async () => {
      // Remove the predicate sound_played: the box that uses it becomes wrong.
      const items = page.locator(`${tid('predicate-list')} li`, { hasText: 'sound_played' });
      await items.locator('button').click();
      await page.click(tid('tab-diagnostics'));
      const diagnostic = page.locator(`${tid('diagnostics')} li.error[data-element="arrival_announced"]`).first();
      await diagnostic.waitFor({ timeout: 10000 });
      await page.click('.react-flow__pane', { position: { x: 5, y: 5 } });
      await diagnostic.click();
      await waitFor('the box is highlighted', async () => {
        const classes = await page.getAttribute(tid('state-box-arrival_announced'), 'class');
        return classes.includes('has-error') && classes.includes('focused');
      });
      await page.waitForSelector(tid('state-inspector'));
      await screenshot(page, 'error-diagnostic-highlighted');
      // Undo brings the predicate back and the error goes away.
      await page.click(tid('undo'));
      await waitFor('error gone after undo', async () => !(await page.getAttribute(tid('state-box-arrival_announced'), 'class')).includes('has-error'));
      assert((await page.textContent(tid('save-status'))) === 'all changes saved', 'undo returns to the saved version');
    });

    await step("open the videocall example: Figure 12's plan highlighted on the canvas", async () => {
      const example = join(repo, 'examples', 'usecases', 'videocall.yaml');
      const fixture = join(repo, 'tests', 'server', 'fixtures', 'usecase_ok_videocall.yaml');
      cpSync(existsSync(example) ? example : fixture, join(project, 'usecases', 'videocall.yaml'));
      await page.goto(`${base}#/usecase/videocall`);
      await page.waitForSelector('.state-box');
      const lines = await planLines(page);
      sameLines(lines, FIGURE_12, 'videocall plan');
      const planned = await page.$$eval(`${tid('plan-list')} li`, (items) => items.map((i) => i.getAttribute('data-edge')));
      assert(planned.every((e) => e), 'every step maps to an edge');
      for (const edge of new Set(planned)) {
        await page.waitForSelector(tid(`edge-steps-${edge}`), { timeout: 5000 });
      }
      await screenshot(page, 'videocall-plan-figure-12');
    });

    for (const example of ['videocall', 'videocall-hospital']) {
      await step(`${example}: after Arrange no edge label overlaps another label or a box (DOM boxes)`, async () => {
        cpSync(join(repo, 'examples', 'usecases', `${example}.yaml`), join(project, 'usecases', `${example}.yaml`));
        await page.goto(`${base}#/usecase/${example}`);
        await page.waitForSelector('.state-box');
        await page.click(tid('layout'));
        // The canvas refits after arranging: measure once two reads in a row agree.
        const measure = () => page.$$eval('.react-flow__node, .edge-label', (elements) => elements.map((e) => {
          const r = e.getBoundingClientRect();
          return { id: e.getAttribute('data-testid') ?? e.getAttribute('data-id'), x: r.x, y: r.y, w: r.width, h: r.height,
            // The action name (first row) must show whole: the computed label width fits it.
            clipped: e.classList.contains('edge-label') && e.firstElementChild.scrollWidth > e.firstElementChild.clientWidth + 1 };
        }));
        let boxes = [];
        await waitFor('the canvas to settle', async () => {
          const previous = JSON.stringify(boxes);
          boxes = await measure();
          return boxes.length > 0 && JSON.stringify(boxes) === previous;
        });
        const labels = boxes.filter((b) => b.id?.startsWith('edge-label-'));
        const expected = (await (await fetch(`${base}api/usecases/${example}`)).json()).model.actions.length;
        assert(labels.length === expected, `${expected} edge labels drawn, found ${labels.length}`);
        const overlapping = [];
        for (let i = 0; i < boxes.length; i++) {
          for (let j = i + 1; j < boxes.length; j++) {
            const a = boxes[i];
            const b = boxes[j];
            if (a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h) overlapping.push(`${a.id} / ${b.id}`);
          }
        }
        await screenshot(page, `${example}-arranged`);
        assert(overlapping.length === 0, `overlapping rectangles: ${overlapping.join(', ')}`);
        const clipped = labels.filter((l) => l.clipped).map((l) => l.id);
        assert(clipped.length === 0, `action names cut off in: ${clipped.join(', ')}`);
      });
    }

    await step('two tabs save the same use case: the second gets the conflict', async () => {
      await page.goto(`${base}#/usecase/announcer`);
      await page.waitForSelector(tid('state-box-in_the_hall'));
      const second = await context.newPage();
      await second.goto(`${base}#/usecase/announcer`);
      await second.waitForSelector(tid('state-box-in_the_hall'));
      // Tab 1 edits and saves.
      await page.click(tid('state-box-in_the_hall'));
      await page.fill(tid('state-edit-label'), 'In the main hall');
      await page.click(tid('save'));
      await waitFor('tab 1 saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      // Tab 2 hears about it, edits and saves: refused with the conflict, nothing overwritten.
      await second.waitForSelector(tid('stale-notice'), { timeout: 10000 });
      await second.click(tid('state-box-in_the_hall'));
      await second.fill(tid('state-edit-label'), 'Hall (tab 2)');
      await second.click(tid('save'));
      await second.waitForSelector(tid('conflict-banner'));
      await screenshot(second, 'second-tab-conflict');
      const saved = await (await fetch(`${base}api/usecases/announcer`)).json();
      assert(saved.text.includes('In the main hall') && !saved.text.includes('tab 2'), 'the first save is kept');
      // The second tab chooses to load the saved version.
      await second.click(tid('conflict-reload'));
      await waitFor('tab 2 reloaded', async () => (await second.textContent(tid('state-box-in_the_hall'))).includes('In the main hall'));
      await second.close();
    });

    await step('a page of another origin can change nothing (every write route, every way)', async () => {
      const { attempts, refused } = await crossOriginWrites({ context, base, project, screenshot });
      console.log(`     ${attempts} attempts from the foreign page, ${refused} refused by the studio itself`);
    });

    assert(pageErrors.length === 0, `errors in the page: ${pageErrors.join('; ')}`);
  } finally {
    if (browser) await browser.close();
    if (studio) {
      await studio.stop();
      if (results.some((r) => !r.ok)) console.log(`--- optio studio output ---\n${studio.log}`);
    }
    if (!keep) rmSync(scratch, { recursive: true, force: true });
  }
}

main().then(() => finish(), (error) => finish(error));
