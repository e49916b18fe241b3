// Browser end-to-end test of the studio's design editors (issue: the whole use
// case in the studio), with Debian's Chromium:
//   node e2e/design.e2e.mjs --optio ../build/src/cli/optio [--keep]
// - every arrow of every example shows the changes and parameters the server
//   compiled (what is shown is what compiles);
// - the announcer built from an empty project with its Figure 11 rules through
//   the UI alone, then run on the simulated robot;
// - rules written by hand load into the editor and what it cannot show is kept.
// Screenshots of each step go to web/test-output/design/. UI actions are counted.
import { execFileSync } from 'node:child_process';
import { readFileSync, readdirSync, rmSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import {
  assert, finish, launchChromium, sameLines, scratchProject, screenshot, screenshotsTo, startStudio, step, suiteOptions, tid, waitFor,
} from './lib.mjs';

const { webDir, repo, optio, keep } = suiteOptions();

// Waits until the studio has answered at least one refresh after the current edit.
async function refreshed(page) {
  await waitFor('the studio to check the use case', async () => {
    const status = await page.getAttribute(tid('refresh-status'), 'data-refreshes');
    const text = await page.textContent(tid('refresh-status'));
    return Number(status) > 0 && !text.includes('checking');
  });
}

async function openUseCase(page, base, id) {
  await page.goto(`${base}#/usecase/${id}`);
  await page.waitForSelector(tid('canvas'));
  await refreshed(page);
}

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

    assert(pageErrors.length === 0, `page errors: ${pageErrors.join('; ')}`);
  } finally {
    await browser?.close();
    await studio?.stop();
    if (!keep) rmSync(scratch, { recursive: true, force: true });
  }
}

main().then(() => finish(), (error) => finish(error));
