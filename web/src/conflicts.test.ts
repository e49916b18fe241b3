import { describe, expect, it } from 'vitest';
import { differenceWords, inWords, matchChanges, renameApart, sharedNameConflicts } from './conflicts';
import { compiledEdges, type CompiledEdge, type UseCase } from './model';

const model: UseCase = {
  name: 'm',
  states: [{ id: 'a', label: 'At the base' }, { id: 'b', label: 'In the hall' }],
  actions: [
    { id: 'go', name: 'move', source: 'a', target: 'b', add: ['(robot_at hall)'], delete: ['(robot_at base)'], numeric: ['(decrease (battery) 5)'] },
    { id: 'back', name: 'move', source: 'b', target: 'a' },
  ],
};
const edge = (id: string, from: string, to: string, extra: Partial<CompiledEdge> = {}): CompiledEdge => ({
  id, action: 'move', given: false, add: [`(robot_at ${to})`], delete: [`(robot_at ${from})`], numeric: [], kind: 'nominal', compiled: false,
  rules: 0, needs_rule: true,
  parameters: [{ name: '?point1', type: 'point', object: from }, { name: '?point2', type: 'point', object: to }], ...extra,
});
const compiled = compiledEdges([edge('go', 'base', 'hall'), edge('back', 'hall', 'base')]);
const diagnostic = {
  code: 'compiler.conflicting-schema', severity: 'error' as const, element: 'back', file: '', line: 0, column: 0,
  message: "actions 'go' and 'back' are both named 'move' but derive different PDDL actions",
  notes: ["'go' is at x:1:1", "only 'go' changes (decrease (battery) 5)", 'give the edges different names, or make their states and changes match'],
};

describe('shared action names in words', () => {
  it('names arrows by their boxes, not their ids', () => {
    expect(inWords(model, diagnostic.message)).toBe('actions “move (At the base → In the hall)” and “move (In the hall → At the base)” are both named \'move\' but derive different PDDL actions');
    expect(differenceWords(model, "only 'go' requires (robot_at ?point1)")).toBe('only “move (At the base → In the hall)” requires (robot_at the point)');
  });
  it('finds the conflict and its differences', () => {
    expect(sharedNameConflicts([diagnostic])).toEqual([{ first: 'go', second: 'back', name: 'move', differences: ["only 'go' changes (decrease (battery) 5)"] }]);
  });
  it('makes the changes match, each object taken to the other arrow\'s', () => {
    const fixed = matchChanges(model, 'go', 'back', compiled).actions![1];
    expect(fixed).toEqual({ id: 'back', name: 'move', source: 'b', target: 'a', add: ['(robot_at base)'], delete: ['(robot_at hall)'], numeric: ['(decrease (battery) 5)'] });
  });
  it('renames one arrow apart', () => {
    const { model: renamed, name } = renameApart(model, 'back');
    expect(name).toBe('move_to_at_the_base');
    expect(renamed.actions![1].name).toBe('move_to_at_the_base');
  });
});
