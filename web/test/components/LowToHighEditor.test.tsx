// @vitest-environment jsdom
// The low-to-high editor and the event link on the videocall example, against
// a real optio studio (which reads and writes the rules): the rule reads as the
// file has it, the comparisons follow the variable's type from Variables.csv,
// a value is committed by Enter, and an interruption is linked to the variable
// that raises it in one click.
import { screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { describe, expect, it } from 'vitest';
import { EventLink, LowToHighEditor } from '../../src/LowToHighEditor';
import type { UseCase } from '../../src/model';
import { renderControlled } from './harness';
import { example, withStudio } from './studio';

withStudio();

const videocall = example('videocall');
const RAISE = 'If: $call_cancelled is true\n    add(call_cancelled $patient, state_pddl)\n';

function renderEditor(model: UseCase = videocall) {
  const view = renderControlled(model, (m, onChange) => <LowToHighEditor model={m} onChange={onChange} />);
  return { ...view, block: () => view.latest()?.rules?.low_to_high ?? '' };
}

const options = (select: HTMLElement) => within(select).getAllByRole('option').map((o) => o.textContent);

describe('low-to-high editor', () => {
  it('shows the videocall rule: if $call_cancelled is true, add the event', async () => {
    renderEditor();
    const rule = await screen.findByRole('group', { name: 'Rule 1' });
    // The robot's variables come from Variables.csv (read through the studio).
    await expect.poll(() => options(within(rule).getByRole('combobox', { name: 'variable' })).length).toBe(10);
    expect(within(rule).getByRole('combobox', { name: 'variable' })).toHaveProperty('value', 'call_cancelled');
    expect(options(within(rule).getByRole('combobox', { name: 'comparison' }))).toEqual(['is', 'is not']);
    expect(within(rule).getByRole('textbox', { name: 'value' })).toHaveProperty('value', 'true');
    const effects = within(rule).getByRole('list', { name: 'What it does' });
    expect(within(effects).getByRole('combobox', { name: 'what it does' })).toHaveProperty('value', 'add');
    expect(within(effects).getByRole('combobox', { name: 'predicate or function' })).toHaveProperty('value', 'call_cancelled');
    expect(within(rule).getByRole('figure', { name: 'The rule as text' }).textContent).toBe(RAISE.trimEnd());
  });

  it('a number variable offers number comparisons, and Enter commits the value', async () => {
    const user = userEvent.setup();
    const { block } = renderEditor();
    let rule = await screen.findByRole('group', { name: 'Rule 1' });
    await expect.poll(() => options(within(rule).getByRole('combobox', { name: 'variable' })).length).toBe(10);
    await user.selectOptions(within(rule).getByRole('combobox', { name: 'variable' }), '$battery_level');
    await expect.poll(block).toContain('$battery_level is true');
    rule = await screen.findByRole('group', { name: 'Rule 1' });
    await expect.poll(() => options(within(rule).getByRole('combobox', { name: 'comparison' }))).toEqual(['is', 'is not', '<', '<=', '>', '>=', '==', '!=']);
    await user.selectOptions(within(rule).getByRole('combobox', { name: 'comparison' }), '<');
    await expect.poll(block).toContain('$battery_level < true');
    rule = await screen.findByRole('group', { name: 'Rule 1' });
    const value = within(rule).getByRole('textbox', { name: 'value' });
    await user.clear(value);
    await user.type(value, '20{Enter}');
    await expect.poll(block).toMatch(/^If: \$battery_level < 20\n\s+add\(call_cancelled \$patient, state_pddl\)\n$/);
  });

  it('an effect turned into a number change asks by how much', async () => {
    const user = userEvent.setup();
    const { block } = renderEditor();
    const rule = await screen.findByRole('group', { name: 'Rule 1' });
    expect(within(rule).queryByRole('textbox', { name: 'by or to' })).toBeNull();
    await user.selectOptions(within(rule).getByRole('combobox', { name: 'what it does' }), 'increase the number');
    await expect.poll(block).toMatch(/increase\(call_cancelled \$patient, 1/);
    expect(await within(await screen.findByRole('group', { name: 'Rule 1' })).findByRole('textbox', { name: 'by or to' })).toHaveProperty('value', '1');
  });

  it('deleting the rule leaves an empty block and says what that means', async () => {
    const user = userEvent.setup();
    const { block } = renderEditor();
    const rule = await screen.findByRole('group', { name: 'Rule 1' });
    await user.click(within(rule).getByRole('button', { name: 'Delete this rule' }));
    expect(await screen.findByText(/No rule yet: the robot's variables change nothing in the plan/)).toBeTruthy();
    expect(block()).toBe('');
  });

  it('rules that do not read are shown as text, as written', async () => {
    const broken = 'If: $call_cancelled is\n    add(call_cancelled\n';
    renderEditor({ ...videocall, rules: { ...videocall.rules, low_to_high: broken } });
    expect(await screen.findByRole('textbox', { name: 'Low-to-high rules as text' })).toHaveProperty('value', broken);
    expect(screen.getByText(/The rules do not read as they are/)).toBeTruthy();
  });
});

describe('event link', () => {
  it('links the call_cancelled interruption to its variable in one click', async () => {
    const user = userEvent.setup();
    const model: UseCase = { ...videocall, rules: { ...videocall.rules, low_to_high: '' } };
    const view = renderControlled(model, (m, onChange) => <EventLink model={m} predicate="call_cancelled" onChange={onChange} />);
    const link = await screen.findByRole('group', { name: 'What raises call_cancelled' });
    expect(within(link).getByText('Not raised by the robot yet.')).toBeTruthy();
    const variable = within(link).getByRole('combobox', { name: 'The variable that raises it' });
    // The variable of the same name is proposed first.
    await expect.poll(() => (variable as HTMLSelectElement).value).toBe('call_cancelled');
    await user.click(within(link).getByRole('button', { name: 'Raise it when this is true' }));
    await expect.poll(() => view.latest()?.rules?.low_to_high).toMatch(/^If: \$call_cancelled is true\n\s+add\(call_cancelled \$patient, state_pddl\)\n$/);
    expect(await screen.findByText('$call_cancelled is true')).toBeTruthy();
    expect(view.latest()?.rules?.high_to_low).toBe(videocall.rules?.high_to_low);
  });
});
