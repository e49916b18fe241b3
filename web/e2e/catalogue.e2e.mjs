// Browser end-to-end test of the robot's catalogues and of where a diagnostic
// leads, with Debian's Chromium:
//   node e2e/catalogue.e2e.mjs --optio ../build/src/cli/optio [--keep]
// - a Speech row added in the catalogue editor, checked cell by cell, saved,
//   and then offered (and accepted) in the rules editor of the open use case;
// - a second tab that saves the same catalogue gets the conflict, nothing is
//   overwritten, and it loads the saved version;
// - a diagnostic about a predicate, an interruption or a catalogue entry
//   selects it in the sidebar (or opens the catalogue at its row);
// - a fallback goal entered through the fact picker is saved.
// Screenshots of each step go to web/test-output/catalogue/.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  assert, checkBuilt, finish, openUseCase, screenshot, screenshotsTo, step, suiteOptions, tid, waitFor, withStudioPage,
} from './lib.mjs';

const { webDir, repo, optio, keep } = suiteOptions();

async function openCatalogue(page, name) {
  await page.click(tid(`catalogue-${name}.csv`));
  await page.waitForSelector(`${tid('catalogue-editor')} ${tid(`catalogue-table-${name}.csv`)}`);
}

// Each step starts from a freshly loaded studio, whatever an earlier one left open.
async function fresh(page, base, id) {
  await page.goto('about:blank');
  await openUseCase(page, base, id);
}

const rowCount = async (page) => (await page.$$(`${tid('catalogue-editor')} tbody tr`)).length;
const speechChoices = (page) => page.$$eval(`#h2l-rule-0-low-1-arg-0-choices option`, (os) => os.map((o) => o.value));

async function main() {
  checkBuilt(optio, webDir);
  screenshotsTo(join(webDir, 'test-output', 'catalogue'));
  await withStudioPage({ repo, webDir, optio, keep, prefix: 'optio-e2e-catalogue-', useCases: ['announcer.yaml'] }, async ({ base, project, browser, page, pageErrors }) => {
    const speechFile = join(project, 'robots', 'clarc', 'Speech.csv');
    // Leaving with unsaved edits asks (beforeunload, confirm): this suite always says yes.
    page.on('dialog', (dialog) => void dialog.accept());

    await step('a Speech row is added, checked cell by cell, saved, and offered in the rules editor', async () => {
      await fresh(page, base, 'announcer');
      await page.click(tid('edge-label-announce_menu'));
      await page.waitForSelector(tid('h2l-rule-0-low-1-arg-0'));
      assert(!(await speechChoices(page)).includes('lunch_call'), 'no lunch_call speech type before the save');
      await openCatalogue(page, 'Speech');
      await screenshot(page, 'speech-opened');
      const n = await rowCount(page);
      await page.click(tid('cat-add-row'));
      await page.fill(tid(`cat-cell-${n}-0`), 'lunch_call_1');
      await page.fill(tid(`cat-cell-${n}-1`), 'lunch call');
      // Checked by the server's profile reader as you type: a type must be a name, a text not empty.
      await waitFor('the type refused', async () => (await page.$(tid(`cat-problem-${n}-1`))) !== null);
      assert((await page.textContent(tid(`cat-problem-${n}-1`))).includes("speech type 'lunch call' must be a name"), 'the reason is given');
      await screenshot(page, 'speech-type-checked');
      await page.fill(tid(`cat-cell-${n}-1`), 'lunch_call');
      await waitFor('the empty text refused', async () => (await page.$(tid(`cat-problem-${n}-2`))) !== null);
      assert((await page.$(tid(`cat-problem-${n}-1`))) === null, 'the type accepted');
      await screenshot(page, 'speech-text-checked');
      await page.fill(tid(`cat-cell-${n}-2`), 'Lunch is served, come to the dining room.');
      await waitFor('the problems gone', async () => (await page.$$('[data-testid^="cat-problem-"]')).length === 0);
      await page.click(tid('cat-save'));
      await page.waitForSelector(tid('cat-message-info'));
      assert(/\nlunch_call_1,lunch_call,"Lunch is served, come to the dining room."\r?\n$/.test(readFileSync(speechFile, 'utf8')), 'the row is in Speech.csv');
      await screenshot(page, 'speech-saved');
      await page.click(tid('cat-close'));
      await waitFor('the new type offered', async () => (await speechChoices(page)).includes('lunch_call'));
      await page.fill(tid('h2l-rule-0-low-1-arg-0'), 'lunch_call');
      await page.press(tid('h2l-rule-0-low-1-arg-0'), 'Enter');
      await waitFor('say("lunch_call") in the rule', async () => (await page.textContent(tid('h2l-rule-0-preview'))).includes('say("lunch_call")'));
      assert((await page.$(tid('h2l-rule-0-low-1-arg-0-problem'))) === null, 'the type check accepts the new speech type');
      await screenshot(page, 'speech-offered-in-rules');
    });

    await step('a second tab saving the same catalogue gets the conflict and overwrites nothing', async () => {
      await fresh(page, base, 'announcer');
      const second = await browser.context.newPage();
      second.on('pageerror', (e) => pageErrors.push(e.message));
      await openUseCase(second, base, 'announcer');
      await openCatalogue(second, 'Speech');
      await openCatalogue(page, 'Speech');
      await page.fill(tid('cat-cell-0-2'), 'Lunch today: lentil soup.');
      await page.click(tid('cat-save'));
      await page.waitForSelector(tid('cat-message-info'));
      await second.fill(tid('cat-cell-1-2'), 'Lunch again, from the second tab.');
      await second.click(tid('cat-save'));
      await second.waitForSelector(tid('cat-conflict'));
      const text = readFileSync(speechFile, 'utf8');
      assert(text.includes('Lunch today: lentil soup.') && !text.includes('from the second tab'), 'the first save kept, the second not written');
      await screenshot(second, 'conflict-second-tab');
      await second.click(tid('cat-conflict-reload'));
      await waitFor('the saved version loaded', async () => (await second.inputValue(tid('cat-cell-0-2'))) === 'Lunch today: lentil soup.');
      assert((await second.textContent(tid('cat-status'))).includes('saved'), 'nothing unsaved after the reload');
      await screenshot(second, 'conflict-reloaded');
      await second.close();
      await page.click(tid('cat-close'));
    });

    await step('a diagnostic selects its predicate, interruption or catalogue entry in the sidebar', async () => {
      await fresh(page, base, 'announcer');
      // A speech type no rule uses (a note): the catalogue opens at its row.
      await page.click(tid('toggle-notes'));
      const note = `${tid('diagnostics')} li[data-code="profile.unused-speech-type"]`;
      await page.waitForSelector(note);
      const element = await page.getAttribute(note, 'data-element');
      await page.click(note);
      await page.waitForSelector(`${tid('catalogue-editor')} tr.highlighted`);
      const row = await page.getAttribute(`${tid('catalogue-editor')} tr.highlighted`, 'data-testid');
      const cells = await page.$$eval(`${tid(row)} input`, (inputs) => inputs.map((i) => i.value));
      assert(cells[1] === element || cells[0] === element, `the marked row is ${element}'s, got ${JSON.stringify(cells)}`);
      await screenshot(page, 'diagnostic-opens-catalogue-row');
      await page.click(tid('cat-close'));
      // A predicate named with a PDDL keyword: the error names the predicate.
      await page.fill(tid('predicate-name'), 'not');
      await page.press(tid('predicate-name'), 'Enter');
      const byElement = (element, code) => `${tid('diagnostics')} li[data-element="${element}"]${code ? `[data-code="${code}"]` : ''}`;
      await page.waitForSelector(byElement('not', 'usecase.reserved-name'));
      await page.click(byElement('not', 'usecase.reserved-name'));
      await page.waitForSelector('[data-sidebar-key="predicate:not"].highlighted');
      await screenshot(page, 'diagnostic-selects-predicate');
      // An interruption that recovers at a checkpoint, in a use case without one.
      await page.click(`${tid('section-events')} > summary`);  // folded while there is none
      await page.selectOption(tid('event-predicate'), 'menu_said');
      await page.click(tid('event-add'));
      await page.selectOption('[data-sidebar-key="event:menu_said"] select', 'checkpoint');
      await page.waitForSelector(byElement('menu_said', 'usecase.no-checkpoint'));
      await page.click(byElement('menu_said', 'usecase.no-checkpoint'));
      await page.waitForSelector('[data-sidebar-key="event:menu_said"].highlighted');
      assert((await page.$('[data-sidebar-key="predicate:not"].highlighted')) === null, 'one entry marked at a time');
      await screenshot(page, 'diagnostic-selects-event');
    });

    await step('a fallback goal is entered with the fact picker and saved', async () => {
      await fresh(page, base, 'announcer');
      await page.click(tid('fallback-facts-remove-0'));
      await page.selectOption(tid('fallback-input-pick-predicate'), 'robot_at');
      await page.selectOption(tid('fallback-input-pick-arg-0'), 'hall_announce');
      assert((await page.textContent(tid('fallback-input-pick-reading'))).includes('hall announce'), 'the fact reads in words');
      await page.click(tid('fallback-input-pick-add'));
      await waitFor('the fallback goal listed', async () => (await page.textContent(tid('fallback-facts'))).includes('hall'));
      await page.keyboard.press('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      const saved = readFileSync(join(project, 'usecases', 'announcer.yaml'), 'utf8');
      assert(/fallback:\s+goals:\s+- \(robot_at hall_announce\)/.test(saved), `the fallback goal saved, got ${saved.slice(saved.indexOf('fallback'))}`);
      await screenshot(page, 'fallback-goal-picked');
    });
  });
}

main().then(() => finish(), (error) => finish(error));
