// @vitest-environment jsdom
// The high-to-low editor on the shipped examples' rules, against a real optio
// studio (which reads and writes the rules): commands from the robot's
// catalogue update the rule's text, a wrong argument shows why, the commands
// reorder by keyboard and by drag, hand-written text around an edited rule is
// kept byte for byte, and text that does not read stays text.
import { fireEvent, screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { describe, expect, it } from 'vitest';
import { HighToLowEditor } from '../../src/HighToLowEditor';
import type { CompiledParameter, UseCase } from '../../src/model';
import { renderControlled } from './harness';
import { compile, example, withStudio } from './studio';

withStudio();

// The editor of one arrow's action, with the parameters the studio compiled for
// it (from `compiledFrom` when the model's own rules do not compile).
async function editAction(model: UseCase, edgeId: string, compiledFrom: UseCase = model) {
  const { compiled } = await compile(model.name, compiledFrom);
  const edge = (model.actions ?? []).find((a) => a.id === edgeId)!;
  const parameters: CompiledParameter[] = compiled.get(edgeId)!.parameters;
  const view = renderControlled(model, (m, onChange) => <HighToLowEditor model={m} action={edge.name} parameters={parameters} onChange={onChange} />);
  const rule = async (name: RegExp | string) => screen.findByRole('group', { name });
  return { ...view, rule, block: () => view.latest()?.rules?.high_to_low ?? '' };
}

// Waits until the rule's preview (the server's text of it) shows `text`.
const previewShows = (card: HTMLElement, text: string) =>
  expect.poll(() => within(card).getByRole('figure', { name: 'The rule as text' }).textContent).toContain(text);

describe('high-to-low editor', () => {
  it('shows each rule of the action with its commands and arguments, as the announcer writes them', async () => {
    const { rule } = await editAction(example('announcer'), 'go_to_hall');
    const plain = await rule('Rule 1: always');
    const commands = within(plain).getByRole('list', { name: 'Commands sent to the robot, in order' });
    expect(within(commands).getAllByRole('listitem').map((li) => li.querySelector('code')?.textContent)).toEqual(['print', 'move']);
    expect(within(plain).getByRole('combobox', { name: 'argument 1 of print: a text' })).toHaveProperty('value', 'MOVE TO $point2');
    expect(within(plain).getByRole('combobox', { name: 'argument 1 of move: a point' })).toHaveProperty('value', '$point2');
    const variant = await rule('Rule 2: when point2 is charging_base');
    expect(within(variant).getByRole('combobox', { name: 'value' })).toHaveProperty('value', 'charging_base');
  });

  it('adding a command from the catalogue updates the rule preview, and only that rule\'s bytes change', async () => {
    const user = userEvent.setup();
    const model = example('announcer');
    const before = model.rules!.high_to_low!;
    const { rule, block } = await editAction(model, 'notify_arrival');
    const card = await rule('Rule 1: always');
    const palette = within(card).getByRole('combobox', { name: 'Add a command' });
    // The palette offers the robot's LowActions.csv, each with its parameters and description.
    expect(within(palette).getByRole('option', { name: /^say\(speech\) — Say a text aloud/ })).toBeTruthy();
    await user.selectOptions(palette, 'play_animation');
    await previewShows(card, 'play_animation("wave")');
    const old = 'High: play_sound(point1)\nLows: print("PLAY_SOUND")\n        playSound()\n';
    const at = before.indexOf(old);
    expect(at).toBeGreaterThan(0);
    // Everything before and after the edited rule is as the file had it.
    expect(block().slice(0, at)).toBe(before.slice(0, at));
    expect(block().slice(at)).toMatch(/^High: play_sound\(point1\)\nLows: print\("PLAY_SOUND"\)\n\s+playSound\(\)\n\s+play_animation\("wave"\)\n$/);
    expect(within(card).getAllByRole('listitem').map((li) => li.querySelector('code')?.textContent)).toEqual(['print', 'playSound', 'play_animation']);
  });

  it('a wrong-type argument shows the reason, tied to the input', async () => {
    const user = userEvent.setup();
    const { rule, block } = await editAction(example('videocall'), 'identify');
    const card = await rule('Rule 1: always');
    const argument = within(card).getByRole('combobox', { name: 'argument 1 of identify_person: a patient' });
    expect(argument.getAttribute('aria-invalid')).toBe('false');
    await user.clear(argument);
    await user.type(argument, 'charging_base{Enter}');
    await previewShows(card, 'identify_person("charging_base")');
    const wrong = within(card).getByRole('combobox', { name: 'argument 1 of identify_person: a patient' });
    expect(wrong.getAttribute('aria-invalid')).toBe('true');
    expect(within(card).getByRole('combobox', { description: 'charging_base is a point, and this command wants a patient' })).toBe(wrong);
    expect(block()).toContain('identify_person("charging_base")');
  });

  it('an unknown speech is refused with the catalogue it was looked up in', async () => {
    const user = userEvent.setup();
    const { rule } = await editAction(example('announcer'), 'announce_menu');
    const card = await rule('Rule 1: always');
    const speech = within(card).getByRole('combobox', { name: 'argument 1 of say: a speech' });
    await user.clear(speech);
    await user.type(speech, 'lunch{Enter}');
    expect(await within(card).findByText("'lunch' is neither a speech type nor a speech id of Speech.csv")).toBeTruthy();
    // A speech type of Speech.csv is accepted.
    await user.clear(within(card).getByRole('combobox', { name: 'argument 1 of say: a speech' }));
    await user.type(within(card).getByRole('combobox', { name: 'argument 1 of say: a speech' }), 'rest{Enter}');
    await previewShows(card, 'say("rest")');
    expect(within(card).queryByText(/neither a speech type/)).toBeNull();
  });

  it('Escape drops a typed argument, and nothing is written', async () => {
    const user = userEvent.setup();
    const { rule, changes } = await editAction(example('announcer'), 'go_to_hall');
    const card = await rule('Rule 1: always');
    const argument = within(card).getByRole('combobox', { name: 'argument 1 of move: a point' });
    await user.clear(argument);
    await user.type(argument, 'nowhere{Escape}');
    expect(argument).toHaveProperty('value', '$point2');
    expect(changes).toEqual([]);
  });

  it('the commands reorder with the keyboard (the move buttons) and by drag', async () => {
    const user = userEvent.setup();
    const { rule, block } = await editAction(example('announcer'), 'go_to_hall');
    const card = await rule('Rule 2: when point2 is charging_base');
    const order = () => within(card).getAllByRole('listitem').map((li) => li.querySelector('code')?.textContent);
    expect(order()).toEqual(['print', 'say', 'move']);
    within(card).getByRole('button', { name: 'Move say down' }).focus();
    await user.keyboard('{Enter}');
    await expect.poll(order).toEqual(['print', 'move', 'say']);
    expect(block()).toMatch(/\$point2 is charging_base\nLows: print\("MOVE TO " \+ \$point2\)\n\s+move\(\$point2\)\n\s+say\("rest"\)/);
    // The first command cannot move up, the last not down.
    expect(within(card).getByRole('button', { name: 'Move print up' })).toHaveProperty('disabled', true);
    expect(within(card).getByRole('button', { name: 'Move say down' })).toHaveProperty('disabled', true);
    const items = within(card).getAllByRole('listitem');
    fireEvent.dragStart(items[2]);
    fireEvent.dragOver(items[0]);
    fireEvent.drop(items[0]);
    await expect.poll(order).toEqual(['say', 'print', 'move']);
  });

  it('a variant\'s condition is picked from the objects, negated or removed; a command is removed by name', async () => {
    const user = userEvent.setup();
    const { rule, block } = await editAction(example('announcer'), 'go_to_hall');
    let card = await rule('Rule 2: when point2 is charging_base');
    const value = within(card).getByRole('combobox', { name: 'value' });
    expect(within(value).getAllByRole('option').map((o) => o.textContent)).toEqual(['charging_base', 'hall_announce']);
    await user.selectOptions(value, 'hall_announce');
    card = await rule('Rule 2: when point2 is hall_announce');
    expect(block()).toContain('High: move(point1, point2), $point2 is hall_announce\n');
    await user.selectOptions(within(card).getByRole('combobox', { name: 'is or is not' }), 'is not');
    card = await rule('Rule 2: when point2 is not hall_announce');
    await user.click(within(card).getByRole('button', { name: 'Remove say' }));
    await expect.poll(() => within(card).getAllByRole('listitem').map((li) => li.querySelector('code')?.textContent)).toEqual(['print', 'move']);
    await user.click(within(card).getByRole('button', { name: 'Remove this condition' }));
    expect(await rule('Rule 2: always')).toBeTruthy();
    expect(block()).not.toContain('hall_announce');
  });

  it('an action without a rule says so; "Add a rule" starts one as Figure 11 does', async () => {
    const user = userEvent.setup();
    const model = example('announcer');
    const { rule, block } = await editAction({ ...model, rules: { high_to_low: '' } }, 'notify_arrival');
    expect(await screen.findByText('No rule yet: the robot would be sent nothing for play_sound.')).toBeTruthy();
    await user.click(screen.getByRole('button', { name: 'Add a rule' }));
    const card = await rule('Rule 1: always');
    await previewShows(card, 'High: play_sound(point1)');
    expect(within(card).getAllByRole('listitem').map((li) => li.querySelector('code')?.textContent)).toEqual(['print', 'play_sound']);
    expect(block()).toMatch(/^High: play_sound\(point1\)\nLows: print\("PLAY_SOUND " \+ \$point1\)\n\s+play_sound\(\)\n$/);
    // With a rule there, the button adds a variant with a condition on the last parameter.
    await user.click(screen.getByRole('button', { name: 'Add a variant' }));
    expect(await rule('Rule 2: when point1 is charging_base')).toBeTruthy();
  });

  it('a variant goes right after the rule it varies, before the next action\'s rules', async () => {
    const user = userEvent.setup();
    const { rule, block } = await editAction(example('announcer'), 'announce_menu');
    await rule('Rule 1: always');
    await user.click(screen.getByRole('button', { name: 'Add a variant' }));
    expect(await rule('Rule 2: when point is charging_base')).toBeTruthy();
    const text = block();
    expect(text.indexOf('High: say_menu(point), $point is charging_base')).toBeGreaterThan(text.indexOf('High: say_menu(point)\n'));
    expect(text.indexOf('High: say_menu(point), $point is charging_base')).toBeLessThan(text.indexOf('High: play_sound(point1)'));
  });

  it('a command is added by typing its name, or the only one its start names, and Enter', async () => {
    const user = userEvent.setup();
    const { rule } = await editAction(example('announcer'), 'notify_arrival');
    const card = await rule('Rule 1: always');
    const byName = within(card).getByRole('combobox', { name: 'Add a command by name' });
    await user.type(byName, 'play');  // playSound and play_sound: not yet one
    expect(byName.getAttribute('aria-invalid')).toBe('true');
    await user.type(byName, 's{Enter}');
    await previewShows(await rule('Rule 1: always'), 'playSound()\n        playSound()');
    expect(byName).toHaveProperty('value', '');
    // Its first argument typed after it, as in its field; a command without arguments takes none.
    await user.type(byName, 'playSound now');
    expect(byName.getAttribute('aria-invalid')).toBe('true');
    await user.clear(byName);
    await user.type(byName, 'say rest{Enter}');
    await previewShows(await rule('Rule 1: always'), 'playSound()\n        say("rest")');
  });

  it('rules that do not read are shown and edited as text, byte for byte', async () => {
    const broken = 'High: move(point1, point2\nLows: print("MOVE")\n';
    const model = { ...example('announcer'), rules: { high_to_low: broken } };
    await editAction(model, 'go_to_hall', example('announcer'));
    const text = await screen.findByRole('textbox', { name: 'High-to-low rules as text' });
    expect(text).toHaveProperty('value', broken);
    expect(screen.getByText(/The rules do not read as they are/)).toBeTruthy();
    expect(screen.queryByRole('button', { name: 'Back to the editor' })).toBeNull();
  });

  it('"Edit as text" shows the whole block, and "Back to the editor" returns', async () => {
    const user = userEvent.setup();
    const model = example('announcer');
    const { rule } = await editAction(model, 'go_to_hall');
    await rule('Rule 1: always');
    await user.click(screen.getByRole('button', { name: 'Edit as text' }));
    expect(screen.getByRole('textbox', { name: 'High-to-low rules as text' })).toHaveProperty('value', model.rules!.high_to_low);
    await user.click(screen.getByRole('button', { name: 'Back to the editor' }));
    expect(await rule('Rule 1: always')).toBeTruthy();
  });
});
