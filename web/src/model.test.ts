import { describe, expect, it } from 'vitest';
import {
  addEdge, addState, compiledEdges, declarePredicate, edgeArguments, edgeChanges, edgeNeedsRule, factWords, readingTemplate, emptyUseCase, factProblem, factSuggestions,
  formatFact, historyOf, isSubtype, normaliseFact, parseFact, push, redo, removeState, typeTree, undo, UseCase,
  uniqueId, elementKind, optionColours,
} from './model';
import { autoLayout } from './layout';

function announcer(): UseCase {
  return {
    ...emptyUseCase('announcer', 'clarc'),
    types: [{ name: 'point' }, { name: 'hall', parent: 'point' }],
    objects: [{ name: 'charging_base', type: 'point' }, { name: 'hall_announce', type: 'hall' }, { name: 'patient01', type: 'patient' }],
    predicates: [{ name: 'robot_at', parameters: ['point'] }, { name: 'menu_said', parameters: ['hall'] }],
  };
}

describe('facts', () => {
  it('parses the forms people type', () => {
    expect(parseFact('(robot_at hall)')).toEqual({ predicate: 'robot_at', args: ['hall'], negated: false });
    expect(parseFact('  Robot_At   hall ')).toEqual({ predicate: 'robot_at', args: ['hall'], negated: false });
    expect(parseFact('(not (robot_at hall))')).toEqual({ predicate: 'robot_at', args: ['hall'], negated: true });
    expect(parseFact('(robot_free)')).toEqual({ predicate: 'robot_free', args: [], negated: false });
    expect(parseFact('(robot_at hall')).toEqual({ predicate: 'robot_at', args: ['hall'], negated: false });
  });
  it('rejects malformed facts', () => {
    for (const bad of ['', '()', 'robot_at (hall)', '(1abc)', '(a b!)', '((a))']) expect(parseFact(bad)).toBeNull();
  });
  it('normalises to the stored form', () => {
    expect(normaliseFact('robot_at  hall')).toBe('(robot_at hall)');
    expect(formatFact({ predicate: 'p', args: [], negated: true })).toBe('(not (p))');
  });
});

describe('fact problems', () => {
  it('accepts a known fact', () => expect(factProblem(announcer(), '(robot_at charging_base)')).toBeNull());
  it('names an unknown object', () =>
    expect(factProblem(announcer(), '(robot_at kitchen)')).toEqual({ kind: 'unknown-object', object: 'kitchen' }));
  it('infers the argument types of an unknown predicate from the objects used', () =>
    expect(factProblem(announcer(), '(sound_played hall_announce)')).toEqual({
      kind: 'unknown-predicate', predicate: 'sound_played', inferred: { name: 'sound_played', parameters: ['hall'] },
    }));
  it('catches a wrong number of arguments', () =>
    expect(factProblem(announcer(), '(robot_at charging_base hall_announce)')).toEqual({
      kind: 'arity', predicate: 'robot_at', expected: 1, got: 2,
    }));
  it('declares a predicate once', () => {
    const m = declarePredicate(announcer(), { name: 'sound_played', parameters: ['hall'] });
    expect(m.predicates?.map((p) => p.name)).toEqual(['robot_at', 'menu_said', 'sound_played']);
    expect(declarePredicate(m, { name: 'sound_played', parameters: [] })).toBe(m);
  });
});

describe('autocompletion', () => {
  it('offers predicates for the first word', () => {
    expect(factSuggestions(announcer(), '(ro').map((s) => s.label)).toEqual(['robot_at']);
    expect(factSuggestions(announcer(), '(ro')[0].insert).toBe('(robot_at ');
  });
  it('offers only objects whose type fits the argument', () => {
    expect(factSuggestions(announcer(), '(robot_at ').map((s) => s.label)).toEqual(['charging_base', 'hall_announce']);
    expect(factSuggestions(announcer(), '(menu_said ').map((s) => s.label)).toEqual(['hall_announce']);
    expect(factSuggestions(announcer(), '(robot_at ch')[0].insert).toBe('(robot_at charging_base');
  });
  it('offers nothing past the last argument', () =>
    expect(factSuggestions(announcer(), '(robot_at charging_base ')).toEqual([]));
});

describe('types', () => {
  it('knows the hierarchy', () => {
    expect(isSubtype(announcer(), 'hall', 'point')).toBe(true);
    expect(isSubtype(announcer(), 'point', 'hall')).toBe(false);
    expect(isSubtype(announcer(), 'hall', 'object')).toBe(true);
    expect(typeTree(announcer())).toEqual([{ name: 'point', depth: 0 }, { name: 'hall', depth: 1 }]);
  });
});

describe('drawing edits', () => {
  it('gives states and edges unique ids from their labels', () => {
    let m = announcer();
    const a = addState(m, 'At the base');
    m = a.model;
    const b = addState(m, 'At the base');
    m = b.model;
    expect([a.id, b.id]).toEqual(['at_the_base', 'at_the_base_2']);
    const e = addEdge(m, a.id, b.id, 'Move');
    expect(e.model.actions?.[0]).toEqual({ id: 'move_at_the_base', name: 'move', source: 'at_the_base', target: 'at_the_base_2' });
    expect(uniqueId('x', ['x', 'x_2'])).toBe('x_3');
    expect(elementKind(e.model, e.id)).toBe('edge');
    expect(elementKind(e.model, a.id)).toBe('state');
    expect(elementKind(e.model, 'robot')).toBeNull();
  });
  it('removing a state removes its edges', () => {
    let m = announcer();
    const a = addState(m, 'a'); m = a.model;
    const b = addState(m, 'b'); m = b.model;
    m = addEdge(m, a.id, b.id, 'go').model;
    m = removeState(m, a.id);
    expect(m.states?.map((s) => s.id)).toEqual(['b']);
    expect(m.actions).toEqual([]);
  });
  it('shows an arrow\'s changes as the server compiled them, never a guess of its own', () => {
    const m: UseCase = {
      ...announcer(),
      states: [{ id: 'a', facts: ['(robot_at charging_base)', '(sound_played hall_announce)'] }, { id: 'b', facts: ['(robot_at hall_announce)'] }],
      actions: [{ id: 'go', name: 'move', source: 'a', target: 'b' }],
    };
    const edge = m.actions![0];
    // Before the first answer: pending, nothing invented (the old guess deleted (sound_played ...)).
    expect(edgeChanges(edge)).toEqual({ add: [], del: [], numeric: [], pending: true });
    const compiled = compiledEdges([{
      id: 'go', action: 'move', given: false, add: ['(robot_at hall_announce)'], delete: ['(robot_at charging_base)'], numeric: [],
      parameters: [{ name: '?point1', type: 'point', object: 'charging_base' }, { name: '?point2', type: 'point', object: 'hall_announce' }],
      kind: 'nominal', compiled: true, rules: 0, needs_rule: true,
    }]);
    expect(edgeChanges(edge, compiled)).toEqual({ add: ['(robot_at hall_announce)'], del: ['(robot_at charging_base)'], numeric: [], pending: false });
    expect(edgeArguments(edge, compiled)).toBe('(charging_base, hall_announce)');
    expect(edgeNeedsRule(edge, compiled)).toBe(true);
    // Explicit changes are shown as written.
    expect(edgeChanges({ ...edge, add: ['(menu_said hall_announce)'] }, compiled)).toEqual({ add: ['(menu_said hall_announce)'], del: [], numeric: [], pending: false });
  });
  it('lays out left to right along the edges', () => {
    let m = announcer();
    const a = addState(m, 'a'); m = a.model;
    const b = addState(m, 'b'); m = b.model;
    m = addEdge(m, a.id, b.id, 'go').model;
    const laid = autoLayout(m);
    expect(laid.states![1].position!.x).toBeGreaterThan(laid.states![0].position!.x);
  });
  it('colours states and edges by their option', () => {
    const m: UseCase = { ...announcer(), options: [{ name: 'o', colour: '#123456', states: ['a'], actions: ['e'] }] };
    expect(optionColours(m).get('a')).toBe('#123456');
    expect(optionColours(m).get('e')).toBe('#123456');
  });
});

describe('undo and redo', () => {
  it('walk back and forth through edits', () => {
    let h = historyOf(1);
    h = push(h, 2);
    h = push(h, 3);
    h = undo(h);
    expect(h.present).toBe(2);
    h = undo(h);
    expect(h.present).toBe(1);
    expect(undo(h)).toBe(h);
    h = redo(h);
    expect(h.present).toBe(2);
    h = push(h, 5);
    expect(h.future).toEqual([]);
    expect(redo(h)).toBe(h);
  });
  it('reads facts in plain words, from a reading template when the predicate has one', () => {
    const m: UseCase = { ...announcer(), predicates: [{ name: 'robot_at', parameters: ['point'], description: 'the robot is at {point}' }, { name: 'sound_played', parameters: ['point'] }] };
    expect(factWords(m, '(robot_at hall_announce)')).toBe('the robot is at hall announce');
    expect(factWords(m, '(not (sound_played hall_announce))')).toBe('not: sound played hall announce');
    expect(readingTemplate(m.predicates![1])).toBeNull();
  });
  it('refuses an object of the wrong type, with the reason', () => {
    const m: UseCase = { ...announcer(), types: [...(announcer().types ?? []), { name: 'patient' }], objects: [...(announcer().objects ?? []), { name: 'ana', type: 'patient' }] };
    expect(factProblem(m, '(robot_at ana)')).toEqual({ kind: 'wrong-type', predicate: 'robot_at', object: 'ana', type: 'patient', expected: 'point' });
    expect(factProblem(m, '(robot_at hall_announce)')).toBeNull();
  });
});
