import { describe, expect, it } from 'vitest';
import { compiledEdges, type CompiledEdge, type UseCase } from './model';
import { renameRule, reorderParameters } from './paramOrder';

const model: UseCase = {
  name: 'm',
  actions: [
    { id: 'go', name: 'move', source: 'a', target: 'b' },
    { id: 'back', name: 'move', source: 'b', target: 'a' },
    { id: 'call', name: 'call', source: 'b', target: 'b' },
  ],
};
const edge = (id: string, objects: [string, string][]): CompiledEdge => ({
  id, action: 'move', given: false, add: [], delete: [], numeric: [], kind: 'nominal', compiled: true, rules: 1, needs_rule: false,
  parameters: objects.map(([type, object], i) => ({ name: `?${type}${objects.slice(0, i + 1).filter(([t]) => t === type).length}`, type, object })),
});
const compiled = compiledEdges([edge('go', [['point', 'base'], ['point', 'hall']]), edge('back', [['point', 'hall'], ['point', 'base']])]);

describe('parameter order', () => {
  it('puts the objects of every arrow of the action in the new order', () => {
    const r = reorderParameters(model, model.actions![0], compiled, 1, 0)!;
    expect(r.model.actions!.map((e) => e.parameters)).toEqual([['hall', 'base'], ['base', 'hall'], undefined]);
    expect(r.names).toEqual(['point1', 'point2']);
    expect([...r.rename]).toEqual([['point2', 'point1'], ['point1', 'point2']]);
  });
  it('renames the rules so each $name keeps its object', () => {
    const r = reorderParameters(model, model.actions![0], compiled, 1, 0)!;
    const rule = renameRule({
      action: 'move', parameters: ['point1', 'point2'],
      conditions: [{ parameter: { name: 'point2', sigil: '$' }, negated: false, value: { text: 'base', quoted: false } }],
      lows: [{ name: 'move', args: [[{ kind: 'parameter', name: 'point2', sigil: '$' }]] }],
    }, r);
    expect(rule.conditions[0].parameter.name).toBe('point1');
    expect(rule.lows[0].args[0][0]).toEqual({ kind: 'parameter', name: 'point1', sigil: '$' });
  });
  it('does nothing outside the list', () => {
    expect(reorderParameters(model, model.actions![0], compiled, 0, 2)).toBeNull();
  });
});
