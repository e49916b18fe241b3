// @vitest-environment jsdom
// Entering a fact on the videocall example's predicates and objects: the typed
// field is a combobox whose suggestions move with the arrow keys and complete
// with Tab or Enter; a wrong-type object is refused with the reason; the
// picker offers only objects of the right type and adds on Enter.
import { cleanup, render, screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { FactInput, FactList } from '../../src/FactInput';
import { example } from './studio';

afterEach(() => cleanup());

const videocall = example('videocall');

function renderInput() {
  const onAdd = vi.fn();
  render(<FactInput model={videocall} testId="fact" label="A fact of the box" onAdd={onAdd} />);
  return { onAdd, input: screen.getByRole('combobox', { name: 'A fact of the box' }) };
}

const options = () => within(screen.getByRole('listbox', { name: 'Suggestions' })).getAllByRole('option');
const selected = () => options().find((o) => o.getAttribute('aria-selected') === 'true');

describe('typed fact', () => {
  it('suggests predicates, moves with the arrow keys, completes with Tab, then offers only objects of the type', async () => {
    const user = userEvent.setup();
    const { input, onAdd } = renderInput();
    expect(input.getAttribute('aria-expanded')).toBe('false');
    await user.type(input, '(p');
    expect(input.getAttribute('aria-expanded')).toBe('true');
    expect(options().map((o) => o.textContent)).toEqual(['patient_called patient', 'patient_detected patient', 'patient_identified patient']);
    expect(selected()?.textContent).toBe('patient_called patient');
    await user.keyboard('{ArrowDown}{ArrowDown}');
    expect(selected()?.textContent).toBe('patient_identified patient');
    expect(input.getAttribute('aria-activedescendant')).toBe(selected()?.id);
    await user.keyboard('{ArrowDown}');  // stays on the last
    expect(selected()?.textContent).toBe('patient_identified patient');
    await user.keyboard('{ArrowUp}{Tab}');
    expect(input).toHaveProperty('value', '(patient_detected ');
    // The argument is a patient: the points are not offered.
    expect(options().map((o) => o.textContent)).toEqual(['patient01 patient']);
    // Enter takes the suggestion while the fact is not complete, then adds it.
    await user.keyboard('{Enter}');
    expect(input).toHaveProperty('value', '(patient_detected patient01');
    expect(onAdd).not.toHaveBeenCalled();
    await user.keyboard('{Enter}');
    expect(onAdd).toHaveBeenCalledWith('(patient_detected patient01)', videocall);
    expect(input).toHaveProperty('value', '');
  });

  it('Tab leaves the field once the text is the completion (regression: Tab was trapped in the field)', async () => {
    const user = userEvent.setup();
    const { input } = renderInput();
    await user.type(input, '(robot_at hall_tv');
    // The list still offers hall_tv itself, which Tab used to insert again, forever.
    expect(options().map((o) => o.textContent)).toEqual(['hall_tv point']);
    await user.tab();
    expect(document.activeElement).toBe(screen.getAllByRole('button', { name: 'Add' })[0]);
  });

  it('a wrong-type object is refused at entry, with the reason as the field\'s description', async () => {
    const user = userEvent.setup();
    const { input, onAdd } = renderInput();
    await user.type(input, '(robot_at patient01)');
    expect(input.getAttribute('aria-invalid')).toBe('true');
    expect(screen.getByRole('combobox', { description: 'patient01 is a patient, and robot_at takes a point there.' })).toBe(input);
    expect(screen.getAllByRole('button', { name: 'Add' })[0]).toHaveProperty('disabled', true);
    await user.keyboard('{Enter}');
    expect(onAdd).not.toHaveBeenCalled();
  });

  it('an unknown predicate is offered for declaration only once its name is typed', async () => {
    const user = userEvent.setup();
    const { input, onAdd } = renderInput();
    await user.type(input, '(ro');
    expect(screen.queryByRole('button', { name: /^Declare/ })).toBeNull();
    expect(input.getAttribute('aria-invalid')).toBe('false');
    await user.clear(input);
    await user.type(input, '(tv_on hall_tv)');
    await user.click(screen.getByRole('button', { name: 'Declare tv_on(point) and add the fact' }));
    expect(onAdd).toHaveBeenCalledTimes(1);
    const [fact, model] = onAdd.mock.calls[0];
    expect(fact).toBe('(tv_on hall_tv)');
    expect(model.predicates.find((p: { name: string }) => p.name === 'tv_on')).toEqual({ name: 'tv_on', parameters: ['point'] });
  });

  it('Escape empties the field', async () => {
    const user = userEvent.setup();
    const { input } = renderInput();
    await user.type(input, '(robot_at{Escape}');
    expect(input).toHaveProperty('value', '');
  });
});

describe('fact typed in words', () => {
  it('lists the whole facts the words start, the objects of the box first, and Enter adds the first', async () => {
    const user = userEvent.setup();
    const onAdd = vi.fn();
    render(<FactInput model={videocall} testId="fact" label="A fact of the box" around={['(robot_at hall_call)']} onAdd={onAdd} />);
    const input = screen.getByRole('combobox', { name: 'A fact of the box' });
    await user.type(input, 'robot at');
    expect(options().map((o) => o.querySelector('span')?.textContent)).toEqual(
      ['(robot_at hall_call)', '(robot_at charging_base)', '(robot_at hall_announce)', '(robot_at hall_tv)']);
    expect(within(selected()!).getByText('robot at hall call')).toBeTruthy();
    await user.type(input, ' hall t');
    expect(options().map((o) => o.querySelector('span')?.textContent)).toEqual(['(robot_at hall_tv)']);
    await user.keyboard('{Enter}');
    expect(onAdd).toHaveBeenCalledWith('(robot_at hall_tv)', videocall);
    expect(input).toHaveProperty('value', '');
    // A click on a listed fact adds it too.
    await user.type(input, 'patient det');
    await user.click(screen.getByRole('option', { name: /patient_detected patient01/ }));
    expect(onAdd).toHaveBeenLastCalledWith('(patient_detected patient01)', videocall);
  });

  it('words naming a new predicate over known objects declare it on Enter, with the types of the objects', async () => {
    const user = userEvent.setup();
    const { input, onAdd } = renderInput();
    await user.type(input, 'tv on hall tv');
    expect(screen.getByText(/is new: Enter declares it/)).toBeTruthy();
    expect(screen.getByRole('button', { name: 'Declare tv_on(point) and add (tv_on hall_tv)' })).toBeTruthy();
    await user.keyboard('{Enter}');
    const [fact, model] = onAdd.mock.calls[0];
    expect(fact).toBe('(tv_on hall_tv)');
    expect(model.predicates.find((p: { name: string }) => p.name === 'tv_on')).toEqual({ name: 'tv_on', parameters: ['point'] });
  });

  it('a new name close to a declared predicate is a typo: Enter does not declare it, the button still can', async () => {
    const user = userEvent.setup();
    const { input, onAdd } = renderInput();
    await user.type(input, 'robot af hall tv{Enter}');
    expect(onAdd).not.toHaveBeenCalled();
    expect(screen.getByText(/did you mean/).textContent).toContain('robot_at');
    await user.click(screen.getByRole('button', { name: 'Declare robot_af(point) and add (robot_af hall_tv)' }));
    expect(onAdd).toHaveBeenCalledTimes(1);
  });
});

describe('fact picker', () => {
  it('offers only objects of the right type, reads the fact in words, and adds it on Enter', async () => {
    const user = userEvent.setup();
    const { onAdd } = renderInput();
    const picker = screen.getByRole('group', { name: 'Pick a fact of the box' });
    await user.selectOptions(within(picker).getByRole('combobox', { name: 'predicate' }), 'in_hall');
    const patient = within(picker).getByRole('combobox', { name: 'the patient' });
    const point = within(picker).getByRole('combobox', { name: 'the point' });
    expect(within(patient).getAllByRole('option').map((o) => o.textContent)).toEqual(['patient01']);
    expect(within(point).getAllByRole('option').map((o) => o.textContent)).toEqual(['charging_base', 'hall_announce', 'hall_tv', 'hall_call']);
    await user.selectOptions(point, 'hall_call');
    expect(within(picker).getByText('in hall patient01 hall call')).toBeTruthy();
    point.focus();
    await user.keyboard('{Enter}');
    expect(onAdd).toHaveBeenCalledWith('(in_hall patient01 hall_call)', videocall);
    // Added: the arguments start over, from the object the predicate is used with elsewhere (the problem's in_hall).
    expect(within(picker).getByRole('combobox', { name: 'the point' })).toHaveProperty('value', 'hall_announce');
  });

  it('"not" negates the picked fact', async () => {
    const user = userEvent.setup();
    const { onAdd } = renderInput();
    const picker = screen.getByRole('group', { name: 'Pick a fact of the box' });
    await user.selectOptions(within(picker).getByRole('combobox', { name: 'predicate' }), 'robot_free');
    await user.click(within(picker).getByRole('checkbox', { name: 'not' }));
    await user.click(within(picker).getByRole('button', { name: 'Add' }));
    expect(onAdd).toHaveBeenCalledWith('(not (robot_free))', videocall);
  });
});

describe('fact list', () => {
  it('names each remove button after its fact', async () => {
    const user = userEvent.setup();
    const onRemove = vi.fn();
    render(<FactList facts={['(robot_at charging_base)', '(robot_free)']} testId="facts" onRemove={onRemove} />);
    const list = screen.getByRole('list', { name: 'Facts' });
    expect(within(list).getAllByRole('listitem')).toHaveLength(2);
    await user.click(screen.getByRole('button', { name: 'Remove (robot_free)' }));
    expect(onRemove).toHaveBeenCalledWith(1);
  });
});
