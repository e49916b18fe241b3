// Browser end-to-end test: the paper's use cases built from an empty project
// through the UI alone, as a newcomer would, with every UI action counted
// (issue 14, "Measure and report"), with Debian's Chromium:
//   node e2e/build.e2e.mjs --optio ../build/src/cli/optio [--keep]
// - the announcer, drawn with the canvas gestures (a drag to an empty place
//   makes the next box, a drag onto a box connects it, titles typed in place),
//   facts typed in words ("robot at charging base": the first one of a
//   predicate declares it) or offered again in one click, its Figure 11 rules
//   suggested for every action at once, then edited with the rule editor:
//   Figure 10's plan, rules equivalent to the example's, Figure 11's commands
//   sent by `optio run --robot sim`;
// - the videocall with its rules, the call-cancelled event linked to the
//   robot's variable and its handler: Figure 12's plan, rules equivalent to
//   the example's, and the paper's cancellation scenario replans and ends at the base.
// No PDDL is typed: names, words of facts and the rules' texts. The counts are
// printed; screenshots go to web/test-output/build/.
import { cpSync, existsSync, readFileSync, rmSync, unlinkSync } from 'node:fs';
import { join } from 'node:path';
import {
  actionCounter, assert, assertCancellationEndsAtBase, commandsSent, lowToHighRules, finish, launchChromium, refreshed, rulesByPlace, sameLines, scratchProject, screenshot, screenshotsTo,
  settledBox, startStudio, step, studioPage, suiteOptions, tid, waitFor,
} from './lib.mjs';

const { webDir, repo, optio, keep } = suiteOptions();

// The targets of issue 14.
const TARGETS = { announcer: 30, videocall: 90 };

const FIGURE_10 = ['(MOVE CHARGING_BASE HALL_ANNOUNCE)', '(PLAY_SOUND HALL_ANNOUNCE)', '(SAY_MENU HALL_ANNOUNCE)', '(MOVE HALL_ANNOUNCE CHARGING_BASE)'];
const FIGURE_12 = [
  '(MOVE CHARGING_BASE HALL_ANNOUNCE)', '(CALL_PATIENT HALL_ANNOUNCE PATIENT01)', '(MOVE HALL_ANNOUNCE HALL_CALL)', '(DETECT_PATIENT PATIENT01 HALL_CALL)',
  '(IDENTIFY_PATIENT PATIENT01)', '(START_VIDEOCALL PATIENT01)', '(FINISH_VIDEOCALL PATIENT01)', '(SAY_BYE PATIENT01)', '(MOVE HALL_CALL CHARGING_BASE)',
];

async function main() {
  if (!existsSync(optio)) throw new Error(`no optio binary at ${optio}: build it first (cmake --build build --target optio)`);
  if (!existsSync(join(webDir, 'dist', 'index.html'))) throw new Error('web/dist is missing: run `npm run build` first');
  screenshotsTo(join(webDir, 'test-output', 'build'));
  const { scratch, project } = scratchProject(repo, 'optio-e2e-build-');
  let studio;
  let browser;
  const counts = {};
  try {
    studio = await startStudio(optio, project, join(webDir, 'dist'));
    const { base } = studio;
    browser = await launchChromium();
    const { page, pageErrors, post } = await studioPage(browser, base);
    page.on('dialog', (dialog) => void dialog.accept());
    // High-to-low rules compared by place, grouped by action: an action's rules keep their order
    // (it breaks ties between equally specific rules, docs/rules.md), the order between actions means nothing.
    const rulesOf = async (text) => (await rulesByPlace(post, text)).map((r, i) => ({ r, i, action: JSON.parse(r).action.toLowerCase() }))
      .sort((x, y) => x.action.localeCompare(y.action) || x.i - y.i).map((x) => x.r);
    const saved = async (id) => (await (await fetch(`${base}api/usecases/${id}`)).json()).model;
    // The paper's example, beside the one built, to compare with: its rules block and the commands it sends.
    const paper = (id) => {
      cpSync(join(repo, 'examples', 'usecases', `${id}.yaml`), join(project, 'usecases', `paper_${id}.yaml`));
      const text = readFileSync(join(repo, 'examples', 'usecases', `${id}.yaml`), 'utf8');
      const block = (key) => (text.match(new RegExp(`\\n {2}${key}: \\|\\n((?: {4}.*\\n)*)`))?.[1] ?? '').replace(/^ {4}/gm, '');
      // Taken out again once compared: the use cases built next must not find the paper's rules in the project.
      return { file: `usecases/paper_${id}.yaml`, highToLow: block('high_to_low'), lowToHigh: block('low_to_high'), remove: () => unlinkSync(join(project, 'usecases', `paper_${id}.yaml`)) };
    };

    // Where a box is on the screen, once the canvas stops moving (it refits after each new box).
    const boxOf = (id) => settledBox(page.locator(tid(`rf__node-${id}`)));
    const handleOf = async (id) => {
      const h = await settledBox(page.locator(`${tid(`rf__node-${id}`)} .react-flow__handle-right`));
      return { x: h.x + h.width / 2, y: h.y + h.height / 2 };
    };
    const canvasBox = () => settledBox(page.locator(tid('canvas')));
    // The new box's id: the one box that was not there before.
    const boxIds = () => page.$$eval('.react-flow__node', (nodes) => nodes.map((n) => n.getAttribute('data-id')));
    // The facts a box shows on the canvas.
    const factsOf = (id) => page.$$eval(`${tid(`state-box-${id}`)} li`, (items) => items.map((i) => i.getAttribute('title')));
    const hasFact = (id, fact) => waitFor(`${fact} in ${id}`, async () => (await factsOf(id)).includes(fact));
    const edgeIds = () => page.$$eval('[data-testid^="edge-label-"]', (labels) => labels.map((l) => l.getAttribute('data-testid').replace('edge-label-', '')));

    // One counted build. Each helper below is a gesture a person makes.
    const build = (name) => {
      const { count, ui } = actionCounter(page);
      const helpers = {
        count, ui,
        // A drag from a box's dot to an empty place `dx`, `dy` (screen pixels) from the box: a new box,
        // its name typed in place, then its arrow's. Returns the new box's and arrow's ids.
        async next(from, dx, dy, label, action) {
          const before = new Set(await boxIds());
          const edgesBefore = new Set(await edgeIds());
          const start = await handleOf(from);
          const box = await boxOf(from);
          const area = await canvasBox();
          const to = { x: Math.min(area.x + area.width - 30, box.x + box.width + dx), y: Math.min(area.y + area.height - 30, box.y + dy) };
          await ui.drag(start, to);
          await page.waitForSelector('[data-testid^="state-label-edit-"]');
          await ui.keys(label);
          await page.waitForSelector('[data-testid^="edge-name-edit-"]');
          await ui.keys(action);
          const id = (await boxIds()).find((b) => !before.has(b));
          const edge = (await edgeIds()).find((e) => !edgesBefore.has(e));
          await waitFor(`the box ${label} selected`, async () => (await page.$(tid('state-inspector'))) !== null);
          return { id, edge };
        },
        // A drag from a box's dot onto another box's body, then the action's name typed in place.
        async connect(from, to, action) {
          const edgesBefore = new Set(await edgeIds());
          const start = await handleOf(from);
          const target = await boxOf(to);
          await ui.drag(start, { x: target.x + target.width / 2, y: target.y + target.height * 0.6 });
          await page.waitForSelector('[data-testid^="edge-name-edit-"]');
          await ui.keys(action);
          return (await edgeIds()).find((e) => !edgesBefore.has(e));
        },
        // A fact added through the fact input `input`: with one click when it is offered again
        // (written elsewhere already), else typed in words ("robot at charging base", no PDDL)
        // and Enter, once the input shows that Enter adds this fact (the first listed, or the
        // fact of a predicate it declares). One typed entry.
        async fact(input, text) {
          const [predicate, ...args] = text.replace(/[()]/g, '').trim().split(/\s+/);
          const again = tid(`${input}-reuse-${[predicate, ...args].join('-')}`);
          if (await page.$(again)) { count.actions += 1; await page.click(again); return; }
          const words = [predicate, ...args].join(' ').replace(/_/g, ' ');
          count.actions += 1;
          count.typed.push(words);
          await page.fill(tid(input), words);
          await waitFor(`"${words}" to add ${text}`, async () => {
            const first = await page.$(`${tid(`${input}-suggestions`)} li[aria-selected="true"] span`);
            if (first) return (await first.textContent()) === text;
            const declares = await page.$(tid(`${input}-new-predicate`));
            return declares !== null && (await declares.textContent()).includes(`Enter declares it. Declare ${predicate}(`) && (await declares.textContent()).endsWith(`add ${text}`);
          });
          await page.press(tid(input), 'Enter');
          await waitFor(`${input} emptied`, async () => (await page.inputValue(tid(input))) === '');
        },
        // The × of a change the arrow shows as compiled: the others are written down without it.
        async dropDerived(kind, fact) {
          const shown = () => page.$$eval(`${tid('edge-derived-changes')} li.${kind}`, (lis) => lis.map((li) => li.textContent.replace(/^[+−] /, '').trim()));
          // A new arrow's changes show once the studio has compiled it.
          await waitFor(`${fact} shown as a change`, async () => (await shown()).includes(fact));
          const i = (await shown()).indexOf(fact);
          await ui.click(`edge-derived-${kind}-drop-${i}`);
          await page.waitForSelector(tid('edge-add-facts'));
        },
        async selectBox(id) { count.actions += 1; await page.click(`${tid(`state-box-${id}`)} .state-title`); await page.waitForSelector(tid('state-inspector')); },
        async selectArrow(id) { await ui.click(`edge-label-${id}`); await page.waitForSelector(tid('edge-inspector')); },
        report(what) {
          counts[name] = { ...(counts[name] ?? {}), [what]: count.actions };
          console.log(`     ${name}: ${what}: ${count.actions} UI actions so far; typed: ${JSON.stringify(count.typed)}`);
        },
      };
      return helpers;
    };
    const preview = async (rule) => (await page.textContent(tid(`h2l-rule-${rule}-preview`))).trim();
    const waitPreview = (rule, includes) => waitFor(`rule ${rule} to read ${JSON.stringify(includes)}`, async () => (await preview(rule)).includes(includes));
    const planned = async () => {
      await page.waitForSelector(tid('plan-status'), { timeout: 15000 });
      await waitFor('a solved plan', async () => (await page.textContent(tid('plan-status'))).startsWith('Plan found'));
      return page.$$eval(`${tid('plan-list')} li code`, (items) => items.map((i) => i.textContent.trim()));
    };

    // Figure 11's move, from its suggested rule: the print retyped, and the variant for the way back to the base.
    const moveRules = async (b, edge) => {
      await b.selectArrow(edge);
      await waitPreview(0, 'move($point2)');
      await b.ui.type('h2l-rule-0-low-0-arg-0', 'MOVE TO $point2');
      await waitPreview(0, 'print("MOVE TO " + $point2)');
      await b.ui.click('h2l-add-rule');
      await waitPreview(1, '$point2 is charging_base');
      await b.ui.type('h2l-rule-1-add-low-name', 'say rest');
      await waitPreview(1, 'say("rest")');
      await b.ui.click('h2l-rule-1-low-2-up');
      await waitPreview(1, 'say("rest")\n        move($point2)');
    };

    // ------------------------------------------------------------------ announcer
    const a = build('announcer');
    const ids = {};
    await step('announcer: vocabulary from an empty project', async () => {
      await page.goto(base);
      await page.waitForSelector(tid('home-empty'));
      await a.ui.type('new-usecase-name', 'announcer');
      await page.waitForSelector(tid('canvas-empty'));
      assert((await page.inputValue(tid('robot-select'))) === 'clarc', 'the only robot is picked');
      // The type comes with the first object; each predicate comes with the first fact that uses it.
      await a.ui.type('object-name', 'charging_base: point');
      await a.ui.type('object-name', 'hall_announce');
      await waitFor('two objects', async () => (await page.$$(`${tid('object-list')} li`)).length === 2);
      assert((await page.textContent(tid('type-list'))).includes('point'), 'the type point declared with charging_base');
      await refreshed(page);
      await screenshot(page, 'announcer-vocabulary');
      a.report('vocabulary');
    });

    await step('announcer: the boxes and arrows drawn on the canvas', async () => {
      await a.ui.type('state-label', 'At the charging base');
      await page.waitForSelector(tid('state-inspector'));
      ids.base = (await boxIds())[0];
      await a.fact('fact-input', '(robot_at charging_base)');
      await hasFact(ids.base, '(robot_at charging_base)');
      ({ id: ids.hall, edge: ids.goHall } = await a.next(ids.base, 160, 0, 'In the hall', 'move'));
      await a.ui.select('state-facts-0-arg-0', 'hall_announce');
      await hasFact(ids.hall, '(robot_at hall_announce)');
      ({ id: ids.arrived, edge: ids.notify } = await a.next(ids.hall, 160, 0, 'Arrival announced', 'play_sound'));
      await a.fact('fact-input', '(sound_played hall_announce)');
      await hasFact(ids.arrived, '(sound_played hall_announce)');
      ({ id: ids.menu, edge: ids.sayMenu } = await a.next(ids.arrived, -120, 170, 'Menu announced, ready to leave', 'say_menu'));
      await a.ui.click('state-facts-remove-1');
      await waitFor('sound_played left out', async () => (await factsOf(ids.menu)).length === 1);
      await a.selectArrow(ids.sayMenu);
      await a.fact('edge-add-input', '(menu_said hall_announce)');
      await waitFor('say_menu adds menu_said', async () => (await page.textContent(tid('edge-add-facts'))).includes('(menu_said hall_announce)'));
      ids.goBack = await a.connect(ids.menu, ids.base, 'move');
      await waitFor('four arrows', async () => (await page.$$('.react-flow__edge')).length === 4);
      sameLines(await page.$$eval(`${tid('predicate-list')} li code`, (cs) => cs.map((c) => c.textContent)), ['robot_at(point)', 'sound_played(point)', 'menu_said(point)'], 'the predicates declared by the facts typed');
      // No start yet: no warning that the actions can never apply (they would, once a start is set).
      await refreshed(page);
      await page.waitForSelector(`${tid('diagnostics')} [data-code="compiler.missing-rule"]`);
      assert((await page.$('[data-code="compiler.action-never-applies"]')) === null, 'no action-never-applies before a start exists');
      await screenshot(page, 'announcer-drawn');
      a.report('drawing');
    });

    await step('announcer: start and goal from the boxes, then Figure 10', async () => {
      await a.selectBox(ids.base);
      await a.ui.click('state-start-here');
      await a.ui.click('state-goal-here');
      await a.fact('goal-input', '(menu_said hall_announce)');
      await waitFor('two goals', async () => (await page.$$(`${tid('goal-facts')} li`)).length === 2);
      await a.ui.shortcut('Control+Enter');
      sameLines((await planned()).map((l) => l.replace(/^\d+: /, '')), FIGURE_10, 'the announcer plan');
      await screenshot(page, 'announcer-figure-10');
      a.report('plan');
    });

    await step('announcer: Figure 11 with the rule editor', async () => {
      // One rule for each action, suggested; say_menu's is Figure 11's as it is.
      await a.ui.click('missing-rules-write');
      await waitFor('every arrow with a rule', async () => (await page.$$('[data-testid^="edge-no-rule-"]')).length === 0);
      await moveRules(a, ids.goHall);
      await a.selectArrow(ids.notify);
      await waitPreview(0, 'play_sound()');
      await a.ui.type('h2l-rule-0-low-0-arg-0', 'PLAY_SOUND');
      await waitPreview(0, 'print("PLAY_SOUND")');
      await a.ui.click('h2l-rule-0-low-1-remove');
      await waitFor('play_sound removed', async () => !(await preview(0)).includes('play_sound()'));
      await a.ui.type('h2l-rule-0-add-low-name', 'playSound');
      await waitPreview(0, 'playSound()');
      await waitFor('no arrow left without rule', async () => (await page.$$('[data-testid^="edge-no-rule-"]')).length === 0);
      await a.ui.shortcut('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      await screenshot(page, 'announcer-rules');
      a.report('rules and save');
    });

    await step('announcer: the saved rules are the example\'s, the robot is sent Figure 11\'s commands', async () => {
      const ours = await saved('announcer');
      const theirs = paper('announcer');
      // The boxes and arrows drawn on the canvas took ids from their names, not from their placeholders.
      const allIds = [...ours.states.map((x) => x.id), ...ours.actions.map((x) => x.id)];
      sameLines(allIds, ['at_the_charging_base', 'in_the_hall', 'arrival_announced', 'menu_announced_ready_to_leave',
        'move_at_the_charging_base', 'play_sound_in_the_hall', 'say_menu_arrival_announced', 'move_menu_announced_ready_to_leave'], 'the ids saved');
      sameLines(await rulesOf(ours.rules.high_to_low), await rulesOf(theirs.highToLow), 'the announcer rules, parameters by place');
      const sent = commandsSent(optio, project, 'usecases/announcer.yaml');
      assert(sent.length === 9, `Figure 11's nine commands, got ${JSON.stringify(sent)}`);
      sameLines(sent, commandsSent(optio, project, theirs.file), 'the commands of the paper\'s announcer');
      theirs.remove();
    });

    // ------------------------------------------------------------------ videocall
    const v = build('videocall');
    const vc = {};
    // A fact of an explicit list (`edge-add-facts`, `edge-del-facts`) taken out, by its text.
    const removeListed = async (list, fact) => {
      const items = await page.$$eval(`${tid(list)} li code`, (codes) => codes.map((c) => c.textContent.trim()));
      const i = items.indexOf(fact);
      assert(i >= 0, `${fact} listed in ${list}: ${JSON.stringify(items)}`);
      await v.ui.click(`${list}-remove-${i}`);
      await waitFor(`${fact} taken out`, async () => !(await page.$$eval(`${tid(list)} li code`, (codes) => codes.map((c) => c.textContent.trim()))).includes(fact));
    };
    const newBox = async (label, facts) => {
      const before = new Set(await boxIds());
      await v.ui.type('state-label', label);
      await page.waitForSelector(tid('state-inspector'));
      const id = (await boxIds()).find((b) => !before.has(b));
      for (const f of facts) await v.fact('fact-input', f);
      await waitFor(`the facts of ${label}`, async () => (await factsOf(id)).length === facts.length);
      return id;
    };
    const sameSet = (actual, expected) => actual.length === expected.length && expected.every((x) => actual.includes(x));
    const listed = (list) => page.$$eval(`${tid(list)} li code`, (codes) => codes.map((c) => c.textContent.trim()));

    await step('videocall: vocabulary', async () => {
      await v.ui.clickAt('a.brand');
      await page.waitForSelector(tid('home'));
      await v.ui.type('new-usecase-name', 'videocall');
      await page.waitForSelector(tid('canvas-empty'));
      // Each type comes with its first object, each predicate with its first fact.
      for (const o of ['charging_base: point', 'hall_announce', 'hall_call', 'patient01: patient']) await v.ui.type('object-name', o);
      await waitFor('four objects', async () => (await page.$$(`${tid('object-list')} li`)).length === 4);
      await screenshot(page, 'videocall-vocabulary');
      v.report('vocabulary');
    });

    await step('videocall: the call drawn', async () => {
      vc.base = await newBox('At the charging base', ['(robot_at charging_base)', '(robot_free)']);
      ({ id: vc.searching, edge: vc.goHall } = await v.next(vc.base, 160, 0, 'Looking for the patient', 'move'));
      await v.ui.select('state-facts-0-arg-0', 'hall_announce');
      await v.fact('fact-input', '(current_patient patient01)');
      await v.fact('fact-input', '(in_hall patient01 hall_announce)');
      await hasFact(vc.searching, '(in_hall patient01 hall_announce)');
      // The move changes where the robot is, nothing else: the patient's facts hold already.
      await v.selectArrow(vc.goHall);
      await v.dropDerived('add', '(current_patient patient01)');
      await removeListed('edge-add-facts', '(in_hall patient01 hall_announce)');
      vc.called = await newBox('Patient called, leaving the hall', ['(robot_at hall_announce)', '(robot_free)']);
      vc.call = await v.connect(vc.searching, vc.called, 'call_patient');
      await v.fact('edge-add-input', '(patient_called patient01)');
      await waitFor('call_patient adds patient_called', async () => (await listed('edge-add-facts')).includes('(patient_called patient01)'));
      vc.room = await newBox('In the call room with the patient', ['(patient_called patient01)', '(robot_at hall_call)', '(call_room hall_call)']);
      await hasFact(vc.room, '(call_room hall_call)');
      vc.goRoom = await v.connect(vc.called, vc.room, 'move');
      // Two moves that do different things: the offered fix makes this one change what the first does.
      await page.waitForSelector(tid('conflict-match'));
      await v.ui.click('conflict-match');
      await waitFor('the second move changes only where the robot is', async () => sameSet(await listed('edge-add-facts'), ['(robot_at hall_call)']));
      vc.detected = await newBox('Patient detected', ['(patient_detected patient01)']);
      vc.detect = await v.connect(vc.room, vc.detected, 'detect_patient');
      await v.fact('edge-del-input', '(robot_free)');
      vc.identified = await newBox('Patient identified', ['(patient_identified patient01)']);
      vc.identify = await v.connect(vc.detected, vc.identified, 'identify_patient');
      vc.inCall = await newBox('Video call in progress', ['(in_call patient01)']);
      vc.start = await v.connect(vc.identified, vc.inCall, 'start_videocall');
      vc.finished = await newBox('Call finished', ['(call_finished patient01)']);
      vc.finish = await v.connect(vc.inCall, vc.finished, 'finish_videocall');
      await v.fact('edge-del-input', '(in_call patient01)');
      vc.ready = await newBox('Ready to go back', ['(robot_at hall_call)', '(robot_free)']);
      vc.bye = await v.connect(vc.finished, vc.ready, 'say_bye');
      await v.dropDerived('add', '(robot_at hall_call)');
      await v.fact('edge-add-input', '(attended patient01)');
      vc.goBack = await v.connect(vc.ready, vc.base, 'move');
      await screenshot(page, 'videocall-call-drawn');
      v.report('the call drawn');
    });

    await step('videocall: the cancellation, its event linked to the robot\'s variable', async () => {
      vc.cancelled = await newBox('Call cancelled', ['(call_cancelled patient01)']);
      vc.abandoned = await newBox('Call abandoned, robot free', ['(attended patient01)', '(robot_free)']);
      vc.cancel = await v.connect(vc.cancelled, vc.abandoned, 'cancel_call');
      await v.fact('edge-del-input', '(call_cancelled patient01)');
      await v.fact('edge-del-input', '(in_call patient01)');
      await waitFor('cancel_call deletes both', async () => sameSet(await listed('edge-del-facts'), ['(call_cancelled patient01)', '(in_call patient01)']));
      // Nothing drawn makes call_cancelled true: the studio offers it as an interruption.
      await v.ui.clickAt(`${tid('section-events')} summary`);
      await v.ui.click('event-suggest-call_cancelled');
      await v.ui.click('event-link-add-call_cancelled');
      await waitFor('the link shown', async () => (await page.textContent(tid('event-link-call_cancelled'))).includes('$call_cancelled is true'));
      await waitFor('twelve predicates', async () => (await page.$$(`${tid('predicate-list')} li`)).length === 12);
      sameLines(await page.$$eval(`${tid('predicate-list')} li code`, (cs) => cs.map((c) => c.textContent)), [
        'robot_at(point)', 'robot_free()', 'current_patient(patient)', 'in_hall(patient, point)', 'patient_called(patient)', 'call_room(point)',
        'patient_detected(patient)', 'patient_identified(patient)', 'in_call(patient)', 'call_finished(patient)', 'attended(patient)', 'call_cancelled(patient)',
      ], 'the predicates declared by the facts typed');
      await screenshot(page, 'videocall-cancellation');
      v.report('cancellation and event');
    });

    await step('videocall: start and goal, then Figure 12', async () => {
      await v.selectBox(vc.base);
      await v.ui.click('state-start-here');
      for (const f of ['(current_patient patient01)', '(in_hall patient01 hall_announce)', '(call_room hall_call)']) await v.fact('init-input', f);
      for (const f of ['(attended patient01)', '(robot_at charging_base)']) await v.fact('goal-input', f);
      await waitFor('five facts at the start', async () => (await page.$$(`${tid('init-facts')} li`)).length === 5);
      await v.ui.shortcut('Control+Enter');
      sameLines((await planned()).map((l) => l.replace(/^\d+: /, '')), FIGURE_12, 'the videocall plan');
      await screenshot(page, 'videocall-figure-12');
      v.report('plan');
    });

    await step('videocall: its rules with the rule editor', async () => {
      // One rule for each action: move's are the announcer's (same robot, same action), the others suggested.
      await v.ui.click('missing-rules-write');
      await waitFor('every arrow with a rule', async () => (await page.$$('[data-testid^="edge-no-rule-"]')).length === 0);
      assert((await page.textContent(tid('missing-rules-note'))).includes('move (from announcer)'), 'move\'s rules taken from the announcer');
      await v.selectArrow(vc.call);
      await waitPreview(0, 'say("call_patient")');
      await v.ui.type('h2l-rule-0-low-0-arg-0', 'CALL_PATIENT $patient1 IN $point1');
      await waitPreview(0, '" IN " + $point1');
      await v.ui.type('h2l-rule-0-add-low-name', 'say follow_me');
      await waitPreview(0, 'say("follow_me")');
      // detect_patient, identify_patient, start_videocall, finish_videocall and say_bye: as suggested.
      await v.selectArrow(vc.cancel);
      await waitPreview(0, 'print(');
      await v.ui.type('h2l-rule-0-low-0-arg-0', 'CALL CANCELLED $patient1');
      await waitPreview(0, 'print("CALL CANCELLED " + $patient1)');
      await v.ui.type('h2l-rule-0-add-low-name', 'finish_videocall');
      await waitPreview(0, 'finish_videocall()');
      await v.ui.type('h2l-rule-0-add-low-name', 'say call_cancelled');
      await waitPreview(0, 'say("call_cancelled")');
      await waitFor('no arrow left without rule', async () => (await page.$$('[data-testid^="edge-no-rule-"]')).length === 0);
      await v.ui.shortcut('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      await screenshot(page, 'videocall-rules');
      v.report('rules and save');
    });

    await step('videocall: the saved rules are the example\'s; the cancellation replans and ends at the base', async () => {
      const ours = await saved('videocall');
      const theirs = paper('videocall');
      sameLines(await rulesOf(ours.rules.high_to_low), await rulesOf(theirs.highToLow), 'the videocall rules, parameters by place');
      sameLines(await lowToHighRules(post, ours.rules.low_to_high), await lowToHighRules(post, theirs.lowToHigh), 'the low-to-high rule is Figure 8');
      assertCancellationEndsAtBase(optio, repo, project, 'usecases/videocall.yaml');
      theirs.remove();
    });

    // Not counted: the rest of the canvas frictions of issue 14, on the videocall just built.
    await step('videocall: an option created, coloured, filled and renamed; titles renamed by double-click', async () => {
      await page.click(`${tid(`state-box-${vc.cancelled}`)} .state-title`);
      await page.fill(tid('option-new-name'), 'cancelled');
      await page.press(tid('option-new-name'), 'Enter');
      await page.waitForSelector(tid('option-0'));
      await page.click(`${tid(`state-box-${vc.abandoned}`)} .state-title`);
      await page.check(tid('option-0-member'));
      await page.click(tid(`edge-label-${vc.cancel}`));
      await page.check(tid('option-0-member'));
      await page.fill(tid('option-0-colour'), '#d62728');
      await page.fill(tid('option-0-name'), 'call cancelled');
      await page.press(tid('option-0-name'), 'Enter');
      await waitFor('the legend', async () => (await page.textContent(tid('options-legend'))).includes('call cancelled'));
      const border = await page.$eval(tid(`state-box-${vc.abandoned}`), (e) => getComputedStyle(e).borderTopColor);
      assert(border === 'rgb(214, 39, 40)', `the box takes the option's colour: ${border}`);
      // Double-click on a title renames in place; Escape leaves it as it was.
      await page.dblclick(`${tid(`state-box-${vc.ready}`)} .state-title span`);
      await page.waitForSelector(tid(`state-label-edit-${vc.ready}`));
      await waitFor('the title focused', () => page.evaluate(() => document.activeElement instanceof HTMLInputElement));
      await page.keyboard.type('Ready to go back to the base');
      await page.keyboard.press('Enter');
      await waitFor('the box renamed', async () => (await page.textContent(tid(`state-box-${vc.ready}`))).includes('Ready to go back to the base'));
      await page.dblclick(tid(`edge-heading-${vc.start}`));
      await page.waitForSelector(tid(`edge-name-edit-${vc.start}`));
      await waitFor('the name focused', () => page.evaluate(() => document.activeElement instanceof HTMLInputElement));
      await page.keyboard.type('begin_call');
      await page.keyboard.press('Escape');
      await waitFor('the name kept', async () => (await page.textContent(tid(`edge-heading-${vc.start}`))) === 'start_videocall');
      await screenshot(page, 'videocall-option-and-renames');
      await page.keyboard.press('Control+s');
      await waitFor('saved', async () => (await page.textContent(tid('save-status'))) === 'all changes saved');
      const model = await saved('videocall');
      const keysSorted = (o) => Object.fromEntries(Object.entries(o).sort(([a], [b]) => a.localeCompare(b)));
      sameLines(model.options.map(keysSorted), [keysSorted({ name: 'call cancelled', colour: '#d62728', states: [vc.cancelled, vc.abandoned], actions: [vc.cancel] })], 'the option saved');
      assert(model.states.find((x) => x.id === vc.ready).label === 'Ready to go back to the base', 'the new title saved');
    });

    assert(pageErrors.length === 0, `page errors: ${pageErrors.join('; ')}`);
  } finally {
    for (const [name, c] of Object.entries(counts)) {
      const total = Math.max(...Object.values(c));
      console.log(`     COUNT ${name}: ${total} UI actions (target ${TARGETS[name]}: ${total <= TARGETS[name] ? 'met' : 'not met'}); by part: ${JSON.stringify(c)}`);
    }
    await browser?.close();
    await studio?.stop();
    if (!keep) rmSync(scratch, { recursive: true, force: true });
  }
}

main().then(() => finish(), (error) => finish(error));
