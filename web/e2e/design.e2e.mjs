// Browser end-to-end test of the studio's design editors (issue: the whole use
// case in the studio), with Debian's Chromium:
//   node e2e/design.e2e.mjs --optio ../build/src/cli/optio [--keep]
// - every arrow of every example shows the changes and parameters the server
//   compiled (what is shown is what compiles);
// - the announcer built from an empty project with its Figure 11 rules through
//   the UI alone, then run on the simulated robot;
// - rules written by hand load into the editor and what it cannot show is kept.
// Screenshots of each step go to web/test-output/design/. UI actions are counted.
import { spawnSync } from 'node:child_process';
import { readFileSync, readdirSync, rmSync, existsSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  actionCounter, assert, assertCancellationEndsAtBase, commandsSent, lowToHighRules, finish, launchChromium, openUseCase, rulesByPlace, sameLines, scratchProject, screenshot, screenshotsTo, startStudio, step,
  suiteOptions, tid, waitFor,
} from './lib.mjs';

const { webDir, repo, optio, keep } = suiteOptions();

async function main() {
  if (!existsSync(optio)) throw new Error(`no optio binary at ${optio}: build it first (cmake --build build --target optio)`);
  if (!existsSync(join(webDir, 'dist', 'index.html'))) throw new Error('web/dist is missing: run `npm run build` first');
  screenshotsTo(join(webDir, 'test-output', 'design'));
  const examples = readdirSync(join(repo, 'examples', 'usecases')).filter((f) => f.endsWith('.yaml'));
  const { scratch, project } = scratchProject(repo, 'optio-e2e-design-', examples);
  let studio;
  let browser;
  try {
    studio = await startStudio(optio, project, join(webDir, 'dist'));
    const { base } = studio;
    browser = await launchChromium();
    const page = browser.context.pages()[0] ?? (await browser.context.newPage());
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    const post = async (path, body) => (await fetch(`${base}${path}`, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) })).json();

    for (const file of examples) {
      const id = file.replace(/\.yaml$/, '');
      await step(`${id}: every arrow shows the changes and parameters the server compiled`, async () => {
        await openUseCase(page, base, id);
        const answer = await post('api/check', { id });
        assert(answer.edges.length > 0, 'the check answer lists the arrows');
        const compare = async () => {
          for (const edge of answer.edges) {
            const shown = await page.$$eval(tid(`edge-change-${edge.id}`), (els) => els.map((e) => e.textContent.trim()));
            const expected = [...edge.add.map((f) => `+ ${f}`), ...edge.delete.map((f) => `− ${f}`), ...edge.numeric];
            sameLines(shown, expected, `${id}/${edge.id} changes`);
            const heading = (await page.textContent(tid(`edge-heading-${edge.id}`))).trim();
            assert(heading === edge.action, `${id}/${edge.id}: heading ${heading}`);
            const params = edge.parameters.map((p) => p.object).join(', ');
            const argsShown = await page.$(tid(`edge-args-${edge.id}`));
            const argsText = argsShown ? (await argsShown.textContent()).trim() : '';
            assert(argsText === (params ? `(${params})` : ''), `${id}/${edge.id}: arguments ${argsText}, compiled ${params}`);
            const flagged = (await page.$(tid(`edge-no-rule-${edge.id}`))) !== null;
            assert(flagged === edge.needs_rule, `${id}/${edge.id}: flagged without rule ${flagged}, needs_rule ${edge.needs_rule}`);
          }
          return true;
        };
        // The labels follow the studio's own refresh of the opened use case.
        await waitFor('the arrows to show the compiled changes', compare);
        await screenshot(page, `compiled-arrows-${id}`);
      });
    }

    // The announcer without its rules: Figure 11 is then written with the rule editor alone.
    const example = readFileSync(join(repo, 'examples', 'usecases', 'announcer.yaml'), 'utf8');
    const withoutRules = example.replace(/\nrules:\n(?: {2}.*\n| *\n)*/, '\n');
    assert(!withoutRules.includes('High:'), 'the rules were taken out');
    writeFileSync(join(project, 'usecases', 'announcer_rules.yaml'), withoutRules.replace('name: announcer', 'name: announcer_rules'));
    const { count, ui } = actionCounter(page);
    const preview = async (rule) => (await page.textContent(tid(`h2l-rule-${rule}-preview`))).trim();
    const waitPreview = (rule, text) => waitFor(`rule ${rule} to read ${JSON.stringify(text)}`, async () => (await preview(rule)) === text);

    await step('announcer: Figure 11 written with the high-to-low editor alone', async () => {
      await openUseCase(page, base, 'announcer_rules');
      await waitFor('arrows flagged without rule', async () => (await page.$$('[data-testid^="edge-no-rule-"]')).length === 4);
      await screenshot(page, 'rules-none-flagged');
      // move: the plain rule starts as Figure 11's (print, then the robot's own move); only the text is retyped.
      await ui.click('edge-label-go_to_hall');
      await ui.click('h2l-add-rule');
      await waitPreview(0, 'High: move(point1, point2)\nLows: print("MOVE " + $point2)\n        move($point2)');
      await ui.type('h2l-rule-0-low-0-arg-0', 'MOVE TO $point2');
      await waitPreview(0, 'High: move(point1, point2)\nLows: print("MOVE TO " + $point2)\n        move($point2)');
      // The variant for the way back to the base starts as a copy, for the first point (the base).
      await ui.click('h2l-add-rule');
      await waitPreview(1, 'High: move(point1, point2), $point2 is charging_base\nLows: print("MOVE TO " + $point2)\n        move($point2)');
      await ui.select('h2l-rule-1-add-low', 'say');
      await waitFor('say added', async () => (await page.$(tid('h2l-rule-1-low-2-arg-0'))) !== null);
      await ui.type('h2l-rule-1-low-2-arg-0', 'rest');
      await waitFor('rest said', async () => (await preview(1)).includes('say("rest")'));
      await ui.click('h2l-rule-1-low-2-up');
      await waitPreview(1, 'High: move(point1, point2), $point2 is charging_base\nLows: print("MOVE TO " + $point2)\n        say("rest")\n        move($point2)');
      // A wrong-type argument is refused with the reason.
      await page.fill(tid('h2l-rule-1-low-2-arg-0'), 'patient');
      await page.press(tid('h2l-rule-1-low-2-arg-0'), 'Enter');
      await waitFor('the type check', async () => (await page.$(tid('h2l-rule-1-low-2-arg-0-problem'))) !== null);
      await screenshot(page, 'rules-move-type-check');
      await page.fill(tid('h2l-rule-1-low-2-arg-0'), '$point2');
      await page.press(tid('h2l-rule-1-low-2-arg-0'), 'Enter');
      await waitFor('the type check cleared', async () => (await page.$(tid('h2l-rule-1-low-2-arg-0-problem'))) === null);
      await screenshot(page, 'rules-move');
      // say_menu: the print is Figure 11's; say, of the same verb, takes the Speech.csv type its name holds.
      await ui.click('edge-label-announce_menu');
      await ui.click('h2l-add-rule');
      await waitPreview(0, 'High: say_menu(point1)\nLows: print("SAY_MENU " + $point1)\n        say("menu")');
      // play_sound: Figure 11 sends playSound(), not the catalogue's play_sound().
      await ui.click('edge-label-notify_arrival');
      await ui.click('h2l-add-rule');
      await waitPreview(0, 'High: play_sound(point1)\nLows: print("PLAY_SOUND " + $point1)\n        play_sound()');
      await ui.type('h2l-rule-0-low-0-arg-0', 'PLAY_SOUND');
      await waitFor('the print', async () => (await preview(0)).includes('print("PLAY_SOUND")'));
      await ui.click('h2l-rule-0-low-1-remove');
      await waitFor('play_sound removed', async () => !(await preview(0)).includes('play_sound()'));
      await ui.select('h2l-rule-0-add-low', 'playSound');
      await waitPreview(0, 'High: play_sound(point1)\nLows: print("PLAY_SOUND")\n        playSound()');
      await waitFor('no arrow left without rule', async () => (await page.$$('[data-testid^="edge-no-rule-"]')).length === 0);
      await screenshot(page, 'rules-all-written');
      count.actions += 1;  // Ctrl+S
      await page.keyboard.press('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      console.log(`     announcer rules: ${count.actions} UI actions, typed: ${JSON.stringify(count.typed)}`);
    });

    await step('announcer: the saved rules are Figure 11\'s, and the simulated robot is sent its commands', async () => {
      const saved = (await (await fetch(`${base}api/usecases/announcer_rules`)).json()).model.rules.high_to_low;
      const theirs = (await (await fetch(`${base}api/usecases/announcer`)).json()).model.rules.high_to_low;
      // Equivalent: the same rules once the head's parameters are named by their place.
      sameLines(await rulesByPlace(post, saved), await rulesByPlace(post, theirs), 'the saved rules, parameters by place');
      const sent = (file) => commandsSent(optio, project, file);
      const ours = sent('usecases/announcer_rules.yaml');
      assert(ours.length === 9, `Figure 11's nine commands sent, got ${JSON.stringify(ours)}`);
      sameLines(ours, sent('usecases/announcer.yaml'), 'commands sent to the simulated robot');
      assert(ours.some((c) => c.startsWith('say("I have finished')), 'the variant for the base says a rest speech');
    });

    // The videocall without its low-to-high rule: the event is linked to its variable in the sidebar.
    const videocall = readFileSync(join(repo, 'examples', 'usecases', 'videocall.yaml'), 'utf8');
    const unlinked = videocall.replace(/\n {2}low_to_high: \|\n(?: {4}.*\n)*/, '\n');
    assert(!unlinked.includes('If:'), 'the low-to-high rule was taken out');
    writeFileSync(join(project, 'usecases', 'videocall_event.yaml'), unlinked.replace('name: videocall', 'name: videocall_event'));

    await step('videocall: the call-cancelled event linked to its variable from the sidebar', async () => {
      count.actions = 0;
      count.typed = [];
      await openUseCase(page, base, 'videocall_event');
      await page.waitForSelector(tid('event-link-add-call_cancelled'));
      assert((await page.inputValue(tid('event-variable-call_cancelled'))) === 'call_cancelled', 'the variable of the same name is offered first');
      await screenshot(page, 'event-not-linked');
      await ui.click('event-link-add-call_cancelled');
      await waitFor('the link shown', async () => (await page.textContent(tid('event-link-call_cancelled'))).includes('$call_cancelled is true'));
      await waitFor('the rule in the low-to-high editor', async () => (await page.textContent(tid('l2h-rule-0'))).includes('add(call_cancelled $patient, state_pddl)'));
      await screenshot(page, 'event-linked');
      count.actions += 1;
      await page.keyboard.press('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      const saved = (await (await fetch(`${base}api/usecases/videocall_event`)).json()).model.rules.low_to_high;
      sameLines(await lowToHighRules(post, saved), await lowToHighRules(post, 'If: $call_cancelled is true\n add(call_cancelled $patient, state_pddl)\n'), 'the saved rule is Figure 8');
      console.log(`     videocall event link: ${count.actions} UI actions`);
    });

    await step('videocall: the simulated cancellation replans and ends at the base', async () => {
      assertCancellationEndsAtBase(optio, repo, project, 'usecases/videocall_event.yaml');
    });

    await step('numbers through forms: a condition, a change, an initial value, a goal and a metric reach the PDDL', async () => {
      await openUseCase(page, base, 'announcer_rules');
      await page.click(`${tid('section-functions')} summary`);
      await page.fill(tid('function-name'), 'battery_level');
      await page.press(tid('function-name'), 'Enter');
      await waitFor('the function declared', async () => (await page.textContent(tid('section-functions'))).includes('battery_level()'));
      await page.click(tid('rf__node-in_hall'));
      await page.selectOption(tid('state-condition-op'), '>=');
      await page.fill(tid('state-condition-value'), '20');
      await page.click(tid('state-condition-add'));
      await waitFor('the condition listed', async () => (await page.textContent(tid('state-conditions'))).includes('battery_level at least 20'));
      await page.click(tid('edge-label-notify_arrival'));
      await page.selectOption(tid('edge-numeric-form-op'), 'decrease');
      await page.fill(tid('edge-numeric-form-value'), '5');
      await page.click(tid('edge-numeric-form-add'));
      await waitFor('the change on the arrow', async () => (await page.$$eval(tid('edge-change-notify_arrival'), (els) => els.map((e) => e.textContent))).includes('(decrease (battery_level) 5)'));
      await page.fill(tid('init-value-value'), '100');
      await page.press(tid('init-value-value'), 'Enter');
      await page.selectOption(tid('metric-form-op'), 'maximize');
      await page.click(tid('metric-form-add'));
      await waitFor('the metric set', async () => (await page.textContent(tid('metric'))).includes('battery_level as large as possible'));
      await page.selectOption(tid('goal-numbers-form-op'), '>=');
      await page.fill(tid('goal-numbers-form-value'), '50');
      await page.click(tid('goal-numbers-form-add'));
      await waitFor('the numeric goal listed', async () => (await page.textContent(tid('goal-numbers-list'))).includes('battery_level at least 50'));
      // A value that is not a number is refused with the reason.
      await page.fill(tid('init-value-value'), '1e999');
      await waitFor('refused', async () => (await page.textContent(tid('init-value-problem'))).includes('is not a number'));
      await page.fill(tid('init-value-value'), '');
      await screenshot(page, 'numbers-entered');
      await page.keyboard.press('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      const compiled = await post('api/compile', { id: 'announcer_rules' });
      assert(compiled.ok, `compiles: ${JSON.stringify(compiled.diagnostics.filter((d) => d.severity === 'error'))}`);
      const domain = compiled.files.find((f) => f.kind === 'domain').text;
      const problem = compiled.files.find((f) => f.kind === 'problem').text;
      assert(domain.includes('(>= (battery_level) 20)'), `the condition in the domain:\n${domain}`);
      assert(domain.includes('(decrease (battery_level) 5)'), 'the change in the domain');
      assert(problem.includes('(= (battery_level) 100)'), `the initial value in the problem:\n${problem}`);
      assert(problem.includes('(:metric maximize (battery_level))'), 'the metric in the problem');
      assert(/\(:goal[\s\S]*\(>= \(battery_level\) 50\)/.test(problem), `the numeric goal in the problem's goal:\n${problem}`);
      await page.click(tid('tab-problem'));
      await waitFor('the problem shown', async () => (await page.textContent(tid('code-problem'))).includes('battery_level'));
      await screenshot(page, 'numbers-in-pddl');
      await page.click(tid('tab-diagnostics'));
    });

    await step('a shared action name explained in words and fixed with the offered button', async () => {
      await openUseCase(page, base, 'announcer_rules');
      await page.click(tid('edge-label-go_to_hall'));
      await page.selectOption(tid('edge-numeric-form-op'), 'decrease');
      await page.fill(tid('edge-numeric-form-value'), '5');
      await page.click(tid('edge-numeric-form-add'));
      const conflict = '[data-code="compiler.conflicting-schema"]';
      await page.waitForSelector(conflict);
      const said = await page.textContent(conflict);
      assert(said.includes('“move (Menu announced, ready to leave → At the charging base)”'), `the diagnostic names the arrows by their boxes: ${said}`);
      assert(!said.includes("'go_back'"), `no internal id in: ${said}`);
      await page.click(conflict);
      await page.waitForSelector(tid('shared-name-conflict'));
      await screenshot(page, 'shared-name-conflict');
      await page.click(tid('conflict-match'));
      await waitFor('the conflict gone', async () => (await page.$(conflict)) === null && (await page.$(tid('shared-name-conflict'))) === null);
      await waitFor('the way back changes the battery too', async () => (await page.$$eval(tid('edge-change-go_back'), (els) => els.map((e) => e.textContent))).includes('(decrease (battery_level) 5)'));
      await screenshot(page, 'shared-name-fixed');
      await page.keyboard.press('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      const compiled = await post('api/compile', { id: 'announcer_rules' });
      assert(compiled.ok, 'compiles after the fix');
      const domain = compiled.files.find((f) => f.kind === 'domain').text;
      assert((domain.match(/\(:action move\b/g) ?? []).length === 1, 'one move action');
    });

    await step('reorder an action\'s parameters: the PDDL, the plan and the rules follow', async () => {
      const before = spawnSync(optio, ['run', 'usecases/announcer.yaml', '--robot', 'sim', '--virtual-time', '--no-history'], { cwd: project, encoding: 'utf8' });
      const commands = (run) => `${run.stdout}${run.stderr}`.split('\n').filter((l) => l.includes('    -> ')).map((l) => l.replace(/^.*-> /, ''));
      await openUseCase(page, base, 'announcer');
      await page.click(tid('edge-label-go_to_hall'));
      await waitFor('the parameters listed', async () => (await page.textContent(tid('edge-parameter-0'))).includes('here charging_base'));
      await page.click(tid('edge-parameter-1-up'));
      await waitFor('the destination first', async () => (await page.textContent(tid('edge-parameter-0'))).includes('here hall_announce'));
      await waitFor('the arrow shows the new order', async () => (await page.textContent(tid('edge-args-go_to_hall'))) === '(hall_announce, charging_base)');
      await waitFor('the other move follows', async () => (await page.textContent(tid('edge-args-go_back'))) === '(charging_base, hall_announce)');
      await screenshot(page, 'parameters-reordered');
      await page.keyboard.press('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      const compiled = await post('api/plan', { id: 'announcer' });
      assert(compiled.plan.status === 'solved', 'still plans');
      sameLines(compiled.plan.steps.map((x) => x.text), ['(MOVE HALL_ANNOUNCE CHARGING_BASE)', '(PLAY_SOUND HALL_ANNOUNCE)', '(SAY_MENU HALL_ANNOUNCE)', '(MOVE CHARGING_BASE HALL_ANNOUNCE)'], 'the plan follows the order');
      const rules = (await (await fetch(`${base}api/usecases/announcer`)).json()).model.rules.high_to_low;
      assert(rules.includes('$point1 is charging_base') && rules.includes('move($point1)'), `the rules follow:\n${rules}`);
      // Same meaning: the robot is sent the same commands as before the reorder.
      const after = spawnSync(optio, ['run', 'usecases/announcer.yaml', '--robot', 'sim', '--virtual-time', '--no-history'], { cwd: project, encoding: 'utf8' });
      assert(after.status === 0, `optio run after the reorder: ${after.stderr}`);
      sameLines(commands(after), commands(before), 'commands before and after the reorder');
    });

    await step('facts picked from lists, a wrong type refused with the reason, plain words on the canvas', async () => {
      await openUseCase(page, base, 'videocall');
      await page.click(tid('rf__node-at_base'));
      // Typed: a patient where robot_at wants a point is refused, with why.
      await page.fill(tid('fact-input'), '(robot_at patient01)');
      await waitFor('the reason', async () => (await page.textContent(tid('fact-input-wrong-type'))).includes('patient01 is a patient, and robot_at takes a point there'));
      assert(await page.isDisabled(tid('fact-input-add')), 'the wrong fact cannot be added');
      await page.fill(tid('fact-input'), '');
      // Picked: the object list holds only points.
      await page.selectOption(tid('fact-input-pick-predicate'), 'robot_at');
      const offered = await page.$$eval(`${tid('fact-input-pick-arg-0')} option`, (os) => os.map((o) => o.value));
      assert(!offered.includes('patient01') && offered.includes('hall_tv'), `only points offered: ${offered}`);
      await page.selectOption(tid('fact-input-pick-arg-0'), 'hall_tv');
      assert((await page.textContent(tid('fact-input-pick-reading'))).includes('hall tv'), 'the fact reads in words before it is added');
      await page.click(tid('fact-input-pick-add'));
      await waitFor('the fact added', async () => (await page.$$eval(`${tid('state-box-at_base')} li`, (items) => items.map((i) => i.getAttribute('title')))).includes('(robot_at hall_tv)'));
      await page.click(tid('words-toggle'));
      await waitFor('boxes in words', async () => (await page.textContent(tid('rf__node-at_base'))).includes('robot at charging base'));
      await screenshot(page, 'plain-words');
      await page.click(tid('words-toggle'));
      await waitFor('boxes in PDDL', async () => (await page.textContent(tid('rf__node-at_base'))).includes('(robot_at charging_base)'));
      await page.click(tid('undo'));
    });

    await step('use cases: unsaved edits guarded on navigation, then duplicate, rename and delete', async () => {
      await openUseCase(page, base, 'search');
      await page.fill(tid('state-label'), 'A box not saved yet');
      await page.press(tid('state-label'), 'Enter');
      await waitFor('unsaved', async () => (await page.textContent(tid('save-status'))) === 'unsaved changes');
      let asked = 0;
      const stay = (dialog) => { asked += 1; void dialog.dismiss(); };
      page.on('dialog', stay);
      await page.evaluate(() => { window.location.hash = '#/usecase/announcer'; });
      await waitFor('asked', async () => asked === 1);
      assert((await page.textContent(tid('save-status'))) === 'unsaved changes', 'the edits are still there');
      assert((await page.evaluate(() => window.location.hash)) === '#/usecase/search', 'still on the use case');
      page.off('dialog', stay);
      await page.click(tid('usecase-actions'));
      await page.fill(tid('usecase-new-name'), 'search_copy');
      await page.click(tid('usecase-duplicate'));
      await waitFor('the copy open', async () => (await page.evaluate(() => window.location.hash)) === '#/usecase/search_copy');
      await page.waitForSelector(tid('canvas'));
      assert((await page.textContent(tid('canvas'))).includes('A box not saved yet'), 'the copy has the edits');
      await page.click(tid('usecase-actions'));
      await page.fill(tid('usecase-new-name'), 'search_two');
      await page.click(tid('usecase-rename'));
      await waitFor('renamed', async () => (await page.evaluate(() => window.location.hash)) === '#/usecase/search_two');
      await page.waitForSelector(tid('canvas'));
      const list = async () => (await (await fetch(`${base}api/usecases`)).json()).usecases.map((u) => u.id);
      assert((await list()).includes('search_two') && !(await list()).includes('search_copy'), 'the file renamed');
      await screenshot(page, 'usecase-renamed');
      const accept = (dialog) => void dialog.accept();
      page.on('dialog', accept);
      await page.click(tid('usecase-actions'));
      await page.click(tid('usecase-delete'));
      await waitFor('back home', async () => (await page.$(tid('home'))) !== null);
      page.off('dialog', accept);
      assert(!(await list()).includes('search_two'), 'the file deleted');
      assert((await list()).includes('search'), 'the original kept');
    });

    assert(pageErrors.length === 0, `page errors: ${pageErrors.join('; ')}`);
  } finally {
    await browser?.close();
    await studio?.stop();
    if (!keep) rmSync(scratch, { recursive: true, force: true });
  }
}

main().then(() => finish(), (error) => finish(error));
