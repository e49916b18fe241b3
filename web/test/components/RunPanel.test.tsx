// @vitest-environment jsdom
// The simulation panel before a run, against a real optio studio over the
// example robots, use cases and scenarios: the speed is a radio group chosen
// with the arrow keys, unsaved edits block the start, a start launches a real
// run on the simulated robot with what was chosen, and a refusal is shown.
import { render, screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { cpSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it, vi } from 'vitest';
import { RunPanel } from '../../src/RunPanel';
import { edgeIndex } from '../../src/runs';
import { runsApi } from '../../src/runsApi';
import { useRunSession } from '../../src/runSession';
import { example, examplePath, withStudio } from './studio';

const studio = withStudio(['announcer']);
beforeAll(() => { cpSync(examplePath('scenarios'), join(studio.project, 'scenarios'), { recursive: true }); });

function renderPanel(props: { usecase?: string; dirty?: boolean } = {}) {
  const onOpenRun = vi.fn();
  const model = example('announcer');
  function Panel() {
    // No run open yet: the session the editor holds before a start.
    const session = useRunSession(null, { edges: edgeIndex(model), model, problem: 'lunch' });
    return <RunPanel usecase={props.usecase ?? 'announcer'} problem="lunch" robot="clarc" dirty={!!props.dirty} session={session} onOpenRun={onOpenRun} onClose={() => {}} />;
  }
  render(<Panel />);
  return { onOpenRun, panel: screen.getByRole('complementary', { name: 'Run' }), user: userEvent.setup() };
}

describe('run panel', () => {
  it('the speed is one Tab stop, chosen with the arrow keys', async () => {
    const { panel, user } = renderPanel();
    const speeds = within(panel).getByRole('radiogroup', { name: 'Speed of the simulated clock' });
    const radio = (name: string) => within(speeds).getByRole('radio', { name });
    const checked = () => within(speeds).getAllByRole('radio').filter((r) => r.getAttribute('aria-checked') === 'true').map((r) => r.textContent);
    expect(checked()).toEqual(['×10']);
    expect(within(speeds).getAllByRole('radio').map((r) => r.tabIndex)).toEqual([-1, 0, -1]);
    radio('×10').focus();
    await user.keyboard('{ArrowRight}');
    expect(checked()).toEqual(['max']);
    expect(document.activeElement).toBe(radio('max'));
    await user.keyboard('{ArrowRight}');  // wraps around
    expect(checked()).toEqual(['×1']);
    await user.keyboard('{ArrowUp}');
    expect(checked()).toEqual(['max']);
    expect(within(speeds).getAllByRole('radio').map((r) => r.tabIndex)).toEqual([-1, -1, 0]);
  });

  it('unsaved edits block the start, saying why', () => {
    const { panel } = renderPanel({ dirty: true });
    expect(within(panel).getByText('Save your changes first: the simulation runs the saved use case.')).toBeTruthy();
    expect(within(panel).getByRole('button', { name: '▶ Start the simulation' })).toHaveProperty('disabled', true);
  });

  it('starts a real simulation with the chosen scenario, speed and pause', async () => {
    const { panel, user, onOpenRun } = renderPanel();
    const scenario = within(panel).getByRole('combobox', { name: 'Scenario' });
    await expect.poll(() => within(scenario).getAllByRole('option').map((o) => o.textContent)).toContain('announcer-low-battery');
    await user.selectOptions(scenario, 'announcer-low-battery');
    await user.click(within(panel).getByRole('radio', { name: 'max' }));
    await user.click(within(panel).getByRole('checkbox', { name: /start paused/ }));
    await user.click(within(panel).getByRole('button', { name: '▶ Start the simulation' }));
    await expect.poll(() => onOpenRun.mock.calls.length).toBe(1);
    const { run } = await runsApi.read(onOpenRun.mock.calls[0][0]);
    expect(run).toMatchObject({ usecase: 'announcer', live: true, controllable: true, sim: { paused: true, speed: 0 } });
    await runsApi.control(run.id, 'stop');
  });

  it('a use case the studio cannot run is refused with its reason', async () => {
    const { panel, user, onOpenRun } = renderPanel({ usecase: 'nowhere' });
    await user.click(within(panel).getByRole('button', { name: '▶ Start the simulation' }));
    const alert = await within(panel).findByRole('alert');
    expect(alert.textContent).toMatch(/nowhere/);
    expect(onOpenRun).not.toHaveBeenCalled();
  });
});
