import { describe, expect, it } from 'vitest';
import { catalogueOfFile, catalogueRowOf, diagnosticTarget, targetWords } from './diagnosticTarget';
import type { UseCase } from './model';

const model: UseCase = {
  name: 'videocall',
  types: [{ name: 'point' }, { name: 'patient' }],
  objects: [{ name: 'charging_base', type: 'point' }, { name: 'ana', type: 'patient' }],
  predicates: [{ name: 'robot_at', parameters: ['point'] }, { name: 'call_cancelled', parameters: ['patient'] }],
  functions: [{ name: 'battery_level', parameters: [] }],
  events: [{ predicate: 'call_cancelled', recovery: 'handlers' }],
  states: [{ id: 's1', label: 'At the base', facts: ['(robot_at charging_base)'] }],
  actions: [{ id: 'e1', name: 'move', source: 's1', target: 's1' }],
  problems: [{ name: 'lunch', initial: [], goals: [] }],
};
const at = (code: string, element: string, file = 'usecases/videocall.yaml') => diagnosticTarget(model, { code, element, file });

describe('where a diagnostic leads', () => {
  it('selects boxes and arrows on the canvas', () => {
    expect(at('usecase.empty-state', 's1')).toEqual({ kind: 'state', id: 's1' });
    expect(at('usecase.no-change', 'e1')).toEqual({ kind: 'edge', id: 'e1' });
  });
  it('selects predicates, functions, objects and types in the sidebar', () => {
    expect(at('usecase.unused-predicate', 'robot_at')).toEqual({ kind: 'sidebar', section: 'predicate', name: 'robot_at' });
    expect(at('usecase.unused-function', 'battery_level')).toEqual({ kind: 'sidebar', section: 'function', name: 'battery_level' });
    expect(at('usecase.unused-object', 'ana')).toEqual({ kind: 'sidebar', section: 'object', name: 'ana' });
    expect(at('usecase.unused-type', 'patient')).toEqual({ kind: 'sidebar', section: 'type', name: 'patient' });
  });
  it('selects an interruption for an event diagnostic, its predicate otherwise', () => {
    expect(at('usecase.event-never-cleared', 'call_cancelled')).toEqual({ kind: 'sidebar', section: 'event', name: 'call_cancelled' });
    expect(at('usecase.no-checkpoint', 'call_cancelled')).toEqual({ kind: 'sidebar', section: 'event', name: 'call_cancelled' });
    expect(at('usecase.bad-fact', 'call_cancelled')).toEqual({ kind: 'sidebar', section: 'predicate', name: 'call_cancelled' });
  });
  it('selects the low-to-high rules, a rule by its arrow, and a problem', () => {
    expect(at('rules.unknown-variable', 'rules.low_to_high')).toEqual({ kind: 'sidebar', section: 'low-to-high', name: '' });
    expect(at('rules.shadowed-variant', 'move')).toEqual({ kind: 'edge', id: 'e1' });
    expect(at('compiler.unreachable-goal', 'lunch')).toEqual({ kind: 'problem', name: 'lunch' });
  });
  it('opens a catalogue at the entry a profile diagnostic names', () => {
    expect(at('profile.unused-speech-type', 'rest', '/p/robots/clarc/Speech.csv')).toEqual({ kind: 'catalogue', catalogue: 'Speech', name: 'rest' });
    expect(catalogueOfFile('robots/clarc/LowActions.csv')).toBe('LowActions');
    expect(catalogueOfFile('robots/clarc/robot.yaml')).toBeNull();
  });
  it('leads nowhere for an unknown element', () => {
    expect(at('x.y', 'nothing')).toBeNull();
    expect(at('x.y', '')).toBeNull();
  });
});

describe('the catalogue row of an entry', () => {
  const columns = ['id', 'type', 'text'];
  const rows = [['menu_1', 'menu', 'Lunch'], ['rest_1', 'rest', 'Bye'], ['rest_2', 'rest', 'Later']];
  it('is the row of that name or id, else the first of that type', () => {
    expect(catalogueRowOf(columns, rows, 'rest_2')).toBe(2);
    expect(catalogueRowOf(columns, rows, 'rest')).toBe(1);
    expect(catalogueRowOf(columns, rows, 'lunch')).toBe(-1);
  });
});

describe('what a diagnostic is about, in words', () => {
  const words = (code: string, element: string, file = 'usecases/videocall.yaml') => targetWords(model, { code, element, file });
  it('names boxes and arrows by their labels and the rest by what they are', () => {
    expect(words('usecase.empty-state', 's1')).toBe('At the base');
    expect(words('usecase.no-change', 'e1')).toBe('move (At the base → At the base)');
    expect(words('usecase.event-never-cleared', 'call_cancelled')).toBe('interruption call_cancelled');
    expect(words('rules.unknown-variable', 'rules.low_to_high')).toBe('the low-to-high rules');
    expect(words('x', 'lunch')).toBe('problem lunch');
    expect(words('profile.unused-animation', 'wave', 'robots/clarc/Animations.csv')).toBe('Animations.csv: wave');
    expect(words('x.y', 'elsewhere')).toBe('elsewhere');
  });
});
