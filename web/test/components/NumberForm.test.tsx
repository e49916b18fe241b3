// @vitest-environment jsdom
// Numbers through a form, on the reminder example's function refusals(resident)
// and a battery level added to it: the form refuses a non-number with the
// reason, offers only objects of the function's type, adds on Enter or click
// in the file's syntax, and each kind (condition, change, value, metric)
// offers its own comparisons.
import { cleanup, render, screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { afterEach, describe, expect, it, vi } from 'vitest';
import type { UseCase } from '../../src/model';
import { NumberForm, NumberList } from '../../src/NumberForm';
import type { NumericKind } from '../../src/numbers';
import { example } from './studio';

afterEach(() => cleanup());

const reminder = example('reminder');
const withBattery: UseCase = { ...reminder, functions: [...(reminder.functions ?? []), { name: 'battery_level', parameters: [] }] };

function renderForm(kind: NumericKind, model: UseCase = withBattery) {
  const onAdd = vi.fn();
  render(<NumberForm model={model} kind={kind} testId="n" onAdd={onAdd} />);
  return onAdd;
}

describe('number form', () => {
  it('refuses a non-number, with the reason tied to the field, and adds a number on Enter', async () => {
    const user = userEvent.setup();
    const onAdd = renderForm('condition');
    const form = screen.getByRole('group', { name: 'A numeric condition' });
    const value = within(form).getByRole('textbox', { name: 'value' });
    const add = within(form).getByRole('button', { name: 'Add' });
    expect(add).toHaveProperty('disabled', true);
    await user.type(value, 'ten{Enter}');
    expect(onAdd).not.toHaveBeenCalled();
    expect(value.getAttribute('aria-invalid')).toBe('true');
    expect(within(form).getByRole('textbox', { description: "'ten' is not a number" })).toBe(value);
    expect(add).toHaveProperty('disabled', true);
    await user.clear(value);
    await user.type(value, '2.5{Enter}');
    expect(onAdd).toHaveBeenCalledWith('(>= (refusals resident01) 2.5)');
    // Added: the value field is empty again and not in error.
    expect(value).toHaveProperty('value', '');
    expect(value.getAttribute('aria-invalid')).toBe('false');
  });

  it('offers the function\'s objects of the right type only, and the comparisons in words', async () => {
    const user = userEvent.setup();
    const onAdd = renderForm('condition');
    const form = screen.getByRole('group', { name: 'A numeric condition' });
    expect(within(within(form).getByRole('combobox', { name: 'number' })).getAllByRole('option').map((o) => o.textContent)).toEqual(['refusals', 'battery_level']);
    expect(within(within(form).getByRole('combobox', { name: 'the resident' })).getAllByRole('option').map((o) => o.textContent)).toEqual(['resident01']);
    const comparison = within(form).getByRole('combobox', { name: 'comparison' });
    expect(within(comparison).getAllByRole('option').map((o) => o.textContent)).toEqual(['at least', 'more than', 'exactly', 'at most', 'less than']);
    await user.selectOptions(within(form).getByRole('combobox', { name: 'number' }), 'battery_level');
    expect(within(form).queryByRole('combobox', { name: 'the resident' })).toBeNull();
    await user.selectOptions(comparison, 'less than');
    await user.type(within(form).getByRole('textbox', { name: 'value' }), '20');
    await user.click(within(form).getByRole('button', { name: 'Add' }));
    expect(onAdd).toHaveBeenCalledWith('(< (battery_level) 20)');
  });

  it('a change is by or to a number; an initial value is exactly one', async () => {
    const user = userEvent.setup();
    const onChange = renderForm('change');
    const change = screen.getByRole('group', { name: 'A numeric change' });
    expect(within(within(change).getByRole('combobox', { name: 'comparison' })).getAllByRole('option').map((o) => o.textContent))
      .toEqual(['decreases by', 'increases by', 'becomes']);
    await user.selectOptions(within(change).getByRole('combobox', { name: 'comparison' }), 'increases by');
    await user.type(within(change).getByRole('textbox', { name: 'value' }), '1{Enter}');
    expect(onChange).toHaveBeenCalledWith('(increase (refusals resident01) 1)');
    cleanup();
    const onValue = renderForm('value');
    const value = screen.getByRole('group', { name: 'An initial value' });
    expect(within(value).queryByRole('combobox', { name: 'comparison' })).toBeNull();
    await user.type(within(value).getByRole('textbox', { name: 'value' }), '-1e2{Enter}');
    expect(onValue).toHaveBeenCalledWith('(= (refusals resident01) -100)');
  });

  it('a metric needs no value', async () => {
    const user = userEvent.setup();
    const onAdd = renderForm('metric');
    const metric = screen.getByRole('group', { name: 'The metric' });
    expect(within(metric).queryByRole('textbox')).toBeNull();
    await user.selectOptions(within(metric).getByRole('combobox', { name: 'comparison' }), 'as large as possible');
    await user.click(within(metric).getByRole('button', { name: 'Add' }));
    expect(onAdd).toHaveBeenCalledWith('(maximize (refusals resident01))');
  });

  it('without functions it says where to declare one', () => {
    renderForm('condition', example('announcer'));
    expect(screen.queryByRole('group')).toBeNull();
    expect(screen.getByText(/Declare a number under/).textContent).toBe('Declare a number under Functions first (e.g. battery_level).');
  });
});

describe('number list', () => {
  it('reads each entry in words and names its remove button', async () => {
    const user = userEvent.setup();
    const onRemove = vi.fn();
    render(<NumberList items={['(>= (refusals resident01) 2)', '(minimize (battery_level))']} testId="list" onRemove={onRemove} />);
    const items = within(screen.getByRole('list', { name: 'Numbers' })).getAllByRole('listitem');
    expect(items.map((li) => li.querySelector('span')?.textContent)).toEqual(['refusals of resident01 at least 2', 'battery_level as small as possible']);
    await user.click(screen.getByRole('button', { name: 'Remove (minimize (battery_level))' }));
    expect(onRemove).toHaveBeenCalledWith(1);
  });
});
