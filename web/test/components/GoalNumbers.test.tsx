// @vitest-environment jsdom
// Numeric goals in the problem editor, on the reminder example with a battery
// level added: the goal and the fallback goals each get the form of a box's
// numeric conditions (function, comparison, value); what it adds stands in the
// same goals list as the goal facts, in the file's syntax, is listed in words
// apart from the facts, and is removed without touching the facts.
import { cleanup, screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { isNumericGoal } from '../../src/GoalNumbers';
import { Inspector } from '../../src/Inspector';
import type { UseCase } from '../../src/model';
import { renderControlled } from './harness';
import { example } from './studio';

afterEach(() => cleanup());

const reminder = example('reminder');
const withBattery: UseCase = { ...reminder, functions: [...(reminder.functions ?? []), { name: 'battery_level', parameters: [] }] };

function renderInspector(model: UseCase = withBattery) {
  return renderControlled(model, (m, onChange) => (
    <Inspector model={m} compiled={new Map()} diagnostics={[]} selection={null} problem="morning"
      onChange={onChange} onSelect={vi.fn()} onProblem={vi.fn()} />
  ));
}

describe('numeric goals', () => {
  it('tells a comparison from a fact as the reader does', () => {
    expect(isNumericGoal('(>= (battery_level) 20)')).toBe(true);
    expect(isNumericGoal(' ( < 3 (refusals resident01))')).toBe(true);
    expect(isNumericGoal('(=(battery_level) 1)')).toBe(true);
    expect(isNumericGoal('(robot_at charging_base)')).toBe(false);
    expect(isNumericGoal('(not (robot_at charging_base))')).toBe(false);
  });

  it('adds a numeric goal to the problem\'s goals and lists it apart from the facts', async () => {
    const user = userEvent.setup();
    const { latest } = renderInspector();
    const form = screen.getByTestId('goal-numbers-form');
    await user.selectOptions(within(form).getByRole('combobox', { name: 'number' }), 'battery_level');
    await user.selectOptions(within(form).getByRole('combobox', { name: 'comparison' }), 'at least');
    await user.type(within(form).getByRole('textbox', { name: 'value' }), '20{Enter}');
    expect(latest().problems?.[0].goals).toEqual(['(attended resident01)', '(robot_at charging_base)', '(>= (battery_level) 20)']);
    expect(screen.getByTestId('goal-numbers-list').textContent).toContain('battery_level at least 20');
    expect(within(screen.getByTestId('goal-facts')).queryByText('(>= (battery_level) 20)')).toBeNull();
    expect(latest().fallback?.goals).toEqual(['(robot_at charging_base)']);

    await user.click(within(screen.getByTestId('goal-numbers-list')).getByRole('button', { name: 'Remove (>= (battery_level) 20)' }));
    expect(latest().problems?.[0].goals).toEqual(['(attended resident01)', '(robot_at charging_base)']);
    expect(screen.queryByTestId('goal-numbers-list')).toBeNull();
  });

  it('a numeric goal of a function with objects, in the fallback', async () => {
    const user = userEvent.setup();
    const { latest } = renderInspector();
    const form = screen.getByTestId('fallback-numbers-form');
    expect(within(within(form).getByRole('combobox', { name: 'the resident' })).getAllByRole('option').map((o) => o.textContent)).toEqual(['resident01']);
    await user.selectOptions(within(form).getByRole('combobox', { name: 'comparison' }), 'less than');
    await user.type(within(form).getByRole('textbox', { name: 'value' }), '3');
    await user.click(within(form).getByRole('button', { name: 'Add' }));
    expect(latest().fallback?.goals).toEqual(['(robot_at charging_base)', '(< (refusals resident01) 3)']);
    expect(latest().problems?.[0].goals).toEqual(['(attended resident01)', '(robot_at charging_base)']);
  });

  it('a numeric goal read from the file shows among the numbers; removing a fact keeps it', async () => {
    const user = userEvent.setup();
    const model: UseCase = { ...withBattery, problems: [{ ...withBattery.problems![0], goals: ['(> (battery_level) 50)', '(attended resident01)'] }] };
    const { latest } = renderInspector(model);
    expect(screen.getByTestId('goal-numbers-list').textContent).toContain('battery_level more than 50');
    const facts = screen.getByTestId('goal-facts');
    expect(within(facts).getAllByRole('listitem').map((li) => li.querySelector('code')?.textContent)).toEqual(['(attended resident01)']);
    await user.click(within(facts).getByRole('button', { name: 'Remove (attended resident01)' }));
    expect(latest().problems?.[0].goals).toEqual(['(> (battery_level) 50)']);
  });
});
