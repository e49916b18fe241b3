// The drawing's edits behind the canvas gestures and the options editor:
// a drag to an empty place (a new box after the source, with its facts), and
// options created, renamed, recoloured and filled with boxes and arrows.
import { describe, expect, it } from 'vitest';
import { addOption, addStateAfter, optionColours, pickerDefaults, remapSelection, removeOption, renameEdge, renameState, reusableFacts, setInOption, updateOption, withArgument, type UseCase } from './model';

const base: UseCase = {
  name: 'u', types: [{ name: 'point' }], objects: [{ name: 'a', type: 'point' }, { name: 'b', type: 'point' }],
  predicates: [{ name: 'robot_at', parameters: ['point'] }],
  states: [{ id: 'at_a', label: 'At a', facts: ['(robot_at a)'], position: { x: 0, y: 0 } }],
  actions: [],
};

describe('a new box after another', () => {
  it('starts with the source box facts, at the place given, reached by a new arrow', () => {
    const made = addStateAfter(base, 'at_a', { x: 300, y: 40 });
    const state = made.model.states!.find((s) => s.id === made.id)!;
    expect(state.facts).toEqual(['(robot_at a)']);
    expect(state.position).toEqual({ x: 300, y: 40 });
    expect(made.model.actions).toEqual([{ id: made.edge, name: 'new_action', source: 'at_a', target: made.id }]);
    // The copy is the box's own: editing it leaves the source as it was.
    state.facts!.push('(robot_at b)');
    expect(base.states![0].facts).toEqual(['(robot_at a)']);
  });

  it('gives each new box and arrow an id of its own', () => {
    const one = addStateAfter(base, 'at_a', { x: 300, y: 0 });
    const two = addStateAfter(one.model, one.id, { x: 600, y: 0 });
    expect(two.id).not.toBe(one.id);
    expect(two.edge).not.toBe(one.edge);
    expect(two.model.states).toHaveLength(3);
  });
});

describe('options', () => {
  it('are created with the selected element and the next colour, uniquely named', () => {
    const first = addOption(base, 'visit', { kind: 'state', id: 'at_a' });
    expect(first.model.options).toEqual([{ name: 'visit', colour: '#1f77b4', states: ['at_a'], actions: [] }]);
    const second = addOption(first.model, 'visit');
    expect(second.name).toBe('visit 2');
    expect(second.model.options![1].colour).toBe('#ff7f0e');
    expect(optionColours(second.model).get('at_a')).toBe('#1f77b4');
  });

  it('are renamed (not to an empty or taken name) and recoloured', () => {
    const two = addOption(addOption(base, 'visit').model, 'cancel').model;
    expect(updateOption(two, 'visit', { name: 'cancel' })).toBe(two);
    expect(updateOption(two, 'visit', { name: '  ' })).toBe(two);
    const renamed = updateOption(two, 'visit', { name: 'the visit', colour: '#000000' });
    expect(renamed.options![0]).toMatchObject({ name: 'the visit', colour: '#000000' });
  });

  it('take boxes and arrows in and out, and are deleted without touching the drawing', () => {
    const made = addStateAfter(base, 'at_a', { x: 300, y: 0 });
    let model = addOption(made.model, 'visit').model;
    model = setInOption(model, 'visit', { kind: 'edge', id: made.edge }, true);
    model = setInOption(model, 'visit', { kind: 'edge', id: made.edge }, true);
    expect(model.options![0].actions).toEqual([made.edge]);
    model = setInOption(model, 'visit', { kind: 'edge', id: made.edge }, false);
    expect(model.options![0].actions).toEqual([]);
    const removed = removeOption(model, 'visit');
    expect(removed.options).toEqual([]);
    expect(removed.states).toHaveLength(2);
  });
});

describe('the fact picker starts with the objects around', () => {
  const model: UseCase = {
    ...base,
    types: [{ name: 'point' }, { name: 'patient' }],
    objects: [{ name: 'a', type: 'point' }, { name: 'b', type: 'point' }, { name: 'ana', type: 'patient' }],
    predicates: [{ name: 'robot_at', parameters: ['point'] }, { name: 'said', parameters: ['point'] }, { name: 'in_hall', parameters: ['patient', 'point'] }],
    actions: [{ id: 'e', name: 'say', source: 'at_a', target: 'at_a', add: ['(said b)'] }],
  };
  it('takes the last object of the type among the facts around', () => {
    expect(pickerDefaults(model, 'robot_at', ['(robot_at a)', '(robot_at b)'])).toEqual(['b']);
    expect(pickerDefaults(model, 'in_hall', ['(robot_at b)'])).toEqual(['ana', 'b']);
  });
  it('else the objects the predicate is used with elsewhere, else the first of the type', () => {
    expect(pickerDefaults(model, 'said')).toEqual(['b']);
    expect(pickerDefaults(model, 'robot_at')).toEqual(['a']);
    expect(pickerDefaults(model, 'nothing')).toEqual([]);
  });
  it('replaces one object of a fact', () => {
    expect(withArgument('(in_hall ana a)', 1, 'b')).toBe('(in_hall ana b)');
    expect(withArgument('(not (robot_at a))', 0, 'b')).toBe('(not (robot_at b))');
    expect(withArgument('(robot_at a)', 3, 'b')).toBe('(robot_at a)');
  });
});

describe('facts offered again', () => {
  const model: UseCase = {
    ...base,
    predicates: [{ name: 'robot_at', parameters: ['point'] }, { name: 'free', parameters: [] }],
    states: [
      { id: 's1', facts: ['(robot_at a)', '(free)'] },
      { id: 's2', facts: ['(robot_at b)', '(not (free))'] },
    ],
    problems: [{ name: 'p', initial: ['(robot_at a)'], goals: ['(robot_at b)'] }],
  };
  it('lists each fact written elsewhere once, without those present or negated; one without objects fits anywhere', () => {
    expect(reusableFacts(model, ['(robot_at b)'])).toEqual(['(free)', '(robot_at a)']);
  });
  it('puts first the facts whose objects stand among the facts around', () => {
    expect(reusableFacts(model, [], ['(robot_at b)'])).toEqual(['(robot_at b)', '(free)', '(robot_at a)']);
    // The most recently written first: the goal (robot_at b) before the start's (robot_at a).
    expect(reusableFacts(model, ['(free)'], [], 1)).toEqual(['(robot_at b)']);
  });
});

describe('a box and an arrow drawn on the canvas take ids from their names', () => {
  it('re-ids a placeholder box and its arrow, references following, and keeps every other id', () => {
    const made = addStateAfter(addOption(base, 'visit', { kind: 'state', id: 'at_a' }).model, 'at_a', { x: 300, y: 0 });
    const withOption = setInOption(setInOption(made.model, 'visit', { kind: 'state', id: made.id }, true), 'visit', { kind: 'edge', id: made.edge }, true);
    const box = renameState(withOption, made.id, 'In the hall');
    expect(box.id).toBe('in_the_hall');
    expect(box.model.states!.map((s) => s.id)).toEqual(['at_a', 'in_the_hall']);
    expect(box.model.actions![0].target).toBe('in_the_hall');
    const arrow = renameEdge(box.model, made.edge, 'move');
    expect(arrow.id).toBe('move_at_a');
    expect(arrow.model.actions![0]).toMatchObject({ id: 'move_at_a', name: 'move', source: 'at_a', target: 'in_the_hall' });
    expect(arrow.model.options![0]).toMatchObject({ states: ['at_a', 'in_the_hall'], actions: ['move_at_a'] });
    // Named ids stay: renaming again changes the label only.
    expect(renameState(arrow.model, 'in_the_hall', 'Hall').id).toBe('in_the_hall');
    expect(renameEdge(arrow.model, 'move_at_a', 'go').model.actions![0].id).toBe('move_at_a');
  });

  it('maps a selection and what follows it to the new ids', () => {
    interface Chain { id: string; then?: Chain }
    const renamed = new Map([['new_situation', 'hall'], ['new_action_a', 'move_a']]);
    const chain: Chain = { id: 'new_situation', then: { id: 'new_action_a', then: { id: 'new_situation' } } };
    expect(remapSelection(chain, renamed))
      .toEqual({ id: 'hall', then: { id: 'move_a', then: { id: 'hall' } } });
    expect(remapSelection(null, renamed)).toBeNull();
  });
});
