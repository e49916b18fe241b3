// @vitest-environment jsdom
// The selected arrow, on the announcer and reminder examples, against a real
// optio studio that compiles every edit (as App.tsx does): what the arrow shows
// is what compiled, its parameters reorder and the PDDL follows, its changes
// can be set by hand and numbers added, and a shared-name conflict is fixed by
// the offered button.
import { render, screen, within } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { useEffect, useState } from 'react';
import { describe, expect, it, vi } from 'vitest';
import type { Diagnostic } from '../../src/api';
import { EdgeInspector } from '../../src/EdgeInspector';
import type { CompiledEdges, UseCase } from '../../src/model';
import { compile, example, withStudio } from './studio';

withStudio();

// App's part: the model, recompiled by the studio after each change.
function renderInspector(initial: UseCase, edgeId: string, first: { compiled: CompiledEdges; diagnostics: Diagnostic[] }) {
  const changes: UseCase[] = [];
  const onSelect = vi.fn();
  function Parent() {
    const [model, setModel] = useState(initial);
    const [result, setResult] = useState(first);
    const [failure, setFailure] = useState<unknown>(null);
    useEffect(() => {
      if (model === initial) return;
      let live = true;
      // A compile still under way when the test has ended is dropped; one that fails during it fails the test.
      compile(model.name, model).then((r) => { if (live) setResult(r); }, (e) => { if (live) setFailure(e); });
      return () => { live = false; };
    }, [model]);
    if (failure) throw failure;
    const edge = (model.actions ?? []).find((a) => a.id === edgeId);
    if (!edge) return <p>no arrow</p>;
    return <EdgeInspector model={model} edge={edge} compiled={result.compiled} diagnostics={result.diagnostics}
      onChange={(next) => { changes.push(next); setModel(next); }} onSelect={onSelect} />;
  }
  render(<Parent />);
  return { changes, onSelect, latest: () => changes[changes.length - 1] };
}

async function inspect(model: UseCase, edgeId: string) {
  const first = await compile(model.name, model);
  return { ...renderInspector(model, edgeId, first), first };
}

const items = (list: HTMLElement) => within(list).getAllByRole('listitem').map((li) => li.textContent);

describe('edge inspector', () => {
  it('shows the compiled changes and parameters of the announcer\'s first move', async () => {
    const { first } = await inspect(example('announcer'), 'go_to_hall');
    const panel = screen.getByRole('region', { name: 'Action move' });
    expect(within(panel).getByRole('textbox', { name: 'Action name' })).toHaveProperty('value', 'move');
    expect(within(panel).getByText(/^From/).textContent).toBe('From At the charging base to In the hall.');
    const compiled = first.compiled.get('go_to_hall')!;
    // What the arrow lists is what the compiler answered, nothing computed here.
    expect(items(within(panel).getByRole('list', { name: 'What move changes' })))
      .toEqual([...compiled.add.map((f) => `+ ${f}`), ...compiled.delete.map((f) => `− ${f}`)]);
    expect(compiled.add).toEqual(['(robot_at hall_announce)']);
    const parameters = within(panel).getByRole('list', { name: 'Parameters of move, in order' });
    expect(items(parameters).map((t) => t?.replace(/[↑↓]/g, ''))).toEqual(['point1 a point, here charging_base', 'point2 a point, here hall_announce']);
    expect(within(panel).getByRole('button', { name: 'Move point1 earlier' })).toHaveProperty('disabled', true);
    // The announcer has no functions: the number form says where to declare one.
    expect(within(panel).getByText(/Declare a number under/)).toBeTruthy();
  });

  it('reordering the parameters reorders them on every arrow of the action and renames its rules; the PDDL follows', async () => {
    const user = userEvent.setup();
    const { latest } = await inspect(example('announcer'), 'go_to_hall');
    await user.click(screen.getByRole('button', { name: 'Move point1 later' }));
    await expect.poll(() => latest()?.actions?.find((a) => a.id === 'go_back')?.parameters).toEqual(['charging_base', 'hall_announce']);
    expect(latest()!.actions!.find((a) => a.id === 'go_to_hall')!.parameters).toEqual(['hall_announce', 'charging_base']);
    const rules = latest()!.rules!.high_to_low!;
    expect(rules).toContain('High: move(point1, point2), $point1 is charging_base');
    expect(rules).toContain('move($point1)');
    // The studio compiles the reordered model: the old destination is now first.
    const recompiled = await compile('announcer', latest()!);
    expect(recompiled.compiled.get('go_to_hall')!.parameters.map((p) => p.object)).toEqual(['hall_announce', 'charging_base']);
    expect(await screen.findByText('here hall_announce', { exact: false })).toBeTruthy();
  });

  it('"Set the changes myself" writes down exactly the compiled changes; a fact is then added from the list', async () => {
    const user = userEvent.setup();
    const { latest, first } = await inspect(example('announcer'), 'go_to_hall');
    await user.click(screen.getByRole('checkbox', { name: /Set the changes myself/ }));
    const compiled = first.compiled.get('go_to_hall')!;
    const edge = latest()!.actions!.find((a) => a.id === 'go_to_hall')!;
    expect({ add: edge.add, delete: edge.delete }).toEqual({ add: compiled.add, delete: compiled.delete });
    // Ticking changes nothing that compiles.
    const recompiled = (await compile('announcer', latest()!)).compiled.get('go_to_hall')!;
    expect({ add: recompiled.add, delete: recompiled.delete }).toEqual({ add: compiled.add, delete: compiled.delete });
    const becomes = screen.getByRole('group', { name: 'Pick a fact that becomes true' });
    await user.selectOptions(within(becomes).getByRole('combobox', { name: 'predicate' }), 'sound_played');
    await user.selectOptions(within(becomes).getByRole('combobox', { name: 'the point' }), 'hall_announce');
    await user.click(within(becomes).getByRole('button', { name: 'Add' }));
    expect(latest()!.actions!.find((a) => a.id === 'go_to_hall')!.add).toEqual(['(robot_at hall_announce)', '(sound_played hall_announce)']);
    expect(items(screen.getByRole('list', { name: 'Becomes true' }))).toEqual(['(robot_at hall_announce)×', '(sound_played hall_announce)×']);
    expect(screen.getByRole('combobox', { name: 'A fact that stops being true' })).toBeTruthy();
    await user.click(screen.getByRole('button', { name: 'Remove (sound_played hall_announce)' }));
    expect(latest()!.actions!.find((a) => a.id === 'go_to_hall')!.add).toEqual(['(robot_at hall_announce)']);
  });

  it('× on a compiled change writes the others down without it, in one click', async () => {
    const user = userEvent.setup();
    const { latest, first } = await inspect(example('announcer'), 'go_to_hall');
    const compiled = first.compiled.get('go_to_hall')!;
    expect(compiled.delete).toEqual(['(robot_at charging_base)']);
    const shown = screen.getByRole('list', { name: 'What move changes' });
    await user.click(within(shown).getByRole('button', { name: 'Not − (robot_at charging_base)' }));
    const edge = latest()!.actions!.find((a) => a.id === 'go_to_hall')!;
    expect({ add: edge.add, delete: edge.delete, numeric: edge.numeric }).toEqual({ add: compiled.add, delete: [], numeric: undefined });
    // What the arrow now compiles to: the change taken out is gone, the rest as before.
    const recompiled = (await compile('announcer', latest()!)).compiled.get('go_to_hall')!;
    expect({ add: recompiled.add, delete: recompiled.delete }).toEqual({ add: compiled.add, delete: [] });
    expect(items(await screen.findByRole('list', { name: 'Becomes true' }))).toEqual(['(robot_at hall_announce)×']);
  });

  it('a numeric change on the reminder writes the shown facts down with it', async () => {
    const user = userEvent.setup();
    const base = example('reminder');
    // Its first move with the changes left to the compiler (what differs between the boxes).
    const edgeId = 'go_to_room';
    const model: UseCase = { ...base, actions: base.actions!.map((a) => (a.id === edgeId ? { ...a, add: undefined, delete: undefined, numeric: undefined } : a)) };
    const { latest, first } = await inspect(model, edgeId);
    const form = screen.getByRole('group', { name: 'A numeric change' });
    await user.selectOptions(within(form).getByRole('combobox', { name: 'comparison' }), 'increases by');
    await user.type(within(form).getByRole('textbox', { name: 'value' }), '1{Enter}');
    const edge = latest()!.actions!.find((a) => a.id === edgeId)!;
    const compiled = first.compiled.get(edgeId)!;
    expect(edge).toMatchObject({ add: compiled.add, delete: compiled.delete, numeric: [...compiled.numeric, '(increase (refusals resident01) 1)'] });
    expect(items(await screen.findByRole('list', { name: 'Numbers' }))[compiled.numeric.length]).toMatch(/^refusals of resident01 increases by 1/);
  });

  it('a shared-name conflict is said with the boxes\' labels and fixed by the offered button', async () => {
    const user = userEvent.setup();
    const base = example('announcer');
    // The first move also plays the sound: the two moves now differ.
    const model: UseCase = { ...base, actions: base.actions!.map((a) => (a.id === 'go_to_hall' ? { ...a, add: ['(robot_at hall_announce)', '(sound_played hall_announce)'] } : a)) };
    const { latest } = await inspect(model, 'go_back');
    const alert = await screen.findByRole('alert');
    expect(alert.textContent).toContain('“move (At the charging base → In the hall)”');
    expect(alert.textContent).not.toContain('go_to_hall');
    await user.click(within(alert).getByRole('button', { name: /Make this arrow’s changes match/ }));
    const fixed = latest()!;
    expect(fixed.actions!.find((a) => a.id === 'go_back')!.add).toEqual(['(robot_at charging_base)', '(sound_played charging_base)']);
    const after = await compile('announcer', fixed);
    expect(after.diagnostics.filter((d) => d.code === 'compiler.conflicting-schema')).toEqual([]);
    await expect.poll(() => screen.queryByRole('alert')).toBeNull();
  });

  it('renames the action as typed, to a name the compiler takes (regression: the field could not hold a space or be emptied)', async () => {
    const user = userEvent.setup();
    const { latest } = await inspect(example('announcer'), 'notify_arrival');
    const name = screen.getByRole('textbox', { name: 'Action name' });
    await user.clear(name);
    // An empty field names nothing yet: the action keeps its name (it used to become "item").
    expect(name).toHaveProperty('value', '');
    expect(screen.getByRole('heading', { name: 'Action play_sound' })).toBeTruthy();
    await user.type(name, 'Ring Bell');
    expect(name).toHaveProperty('value', 'Ring Bell');
    expect(latest()!.actions!.find((a) => a.id === 'notify_arrival')!.name).toBe('ring_bell');
    expect(screen.getByRole('heading', { name: 'Action ring_bell' })).toBeTruthy();
    await user.tab();
    expect(name).toHaveProperty('value', 'ring_bell');
  });

  it('bookkeeping hides the rule editor; deleting the action deselects it', async () => {
    const user = userEvent.setup();
    const { latest, onSelect } = await inspect(example('announcer'), 'notify_arrival');
    expect(await screen.findByRole('group', { name: 'Rule 1: always' })).toBeTruthy();
    await user.click(screen.getByRole('checkbox', { name: /Nothing to send to the robot/ }));
    expect(latest()!.actions!.find((a) => a.id === 'notify_arrival')!.bookkeeping).toBe(true);
    expect(screen.queryByRole('group', { name: 'Rule 1: always' })).toBeNull();
    await user.click(screen.getByRole('button', { name: 'Delete this action' }));
    expect(latest()!.actions!.map((a) => a.id)).not.toContain('notify_arrival');
    expect(onSelect).toHaveBeenCalledWith(null);
  });
});
