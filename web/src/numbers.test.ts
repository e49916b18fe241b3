import { describe, expect, it } from 'vitest';
import { isNumber, numericProblem, numericText, numericWords, parseNumeric, sameTerm } from './numbers';
import type { UseCase } from './model';

const model: UseCase = {
  name: 'm', types: [{ name: 'point' }, { name: 'patient' }],
  objects: [{ name: 'hall', type: 'point' }, { name: 'ana', type: 'patient' }],
  functions: [{ name: 'battery_level', parameters: [] }, { name: 'distance', parameters: ['point'] }],
};

describe('numbers through forms', () => {
  it('writes the four kinds as the use case file holds them', () => {
    expect(numericText('condition', { op: '>=', fn: 'battery_level', args: [], value: '20' })).toBe('(>= (battery_level) 20)');
    expect(numericText('change', { op: 'decrease', fn: 'distance', args: ['hall'], value: '2.5' })).toBe('(decrease (distance hall) 2.5)');
    expect(numericText('value', { op: '=', fn: 'battery_level', args: [], value: '100' })).toBe('(= (battery_level) 100)');
    expect(numericText('metric', { op: 'minimize', fn: 'battery_level', args: [], value: '' })).toBe('(minimize (battery_level))');
  });
  it('refuses what would not read, with the reason', () => {
    expect(numericProblem(model, 'value', { op: '=', fn: 'battery_level', args: [], value: '1e999' })).toBe("'1e999' is not a number");
    expect(numericProblem(model, 'value', { op: '=', fn: 'distance', args: ['ana'], value: '1' })).toBe('ana is a patient, and distance wants a point');
    expect(numericProblem(model, 'condition', { op: 'increase', fn: 'battery_level', args: [], value: '1' })).toMatch(/not a choice/);
    expect(numericProblem(model, 'metric', { op: 'maximize', fn: 'battery_level', args: [], value: '' })).toBeNull();
    expect(isNumber('-0.5')).toBe(true);
    expect(isNumber('0x10')).toBe(false);
  });
  it('reads entries back in plain words', () => {
    expect(parseNumeric('(>= (battery_level) 20)')).toEqual({ op: '>=', fn: 'battery_level', args: [], value: '20' });
    expect(numericWords('(decrease (distance hall) 5)')).toBe('distance of hall decreases by 5');
    expect(numericWords('(minimize (battery_level))')).toBe('battery_level as small as possible');
    expect(sameTerm('(= (battery_level) 100)', '(= (battery_level) 50)')).toBe(true);
  });
});
