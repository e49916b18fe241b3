// Numbers in forms: numeric conditions of a box, numeric changes of an arrow,
// initial values and the metric of a problem, written as the use case file
// holds them (docs/usecase-format.md, facts and expressions). Pure: numbers.test.ts.
import { isSubtype, type UseCase } from './model';

export type NumericKind = 'condition' | 'change' | 'value' | 'metric';
export const OPERATORS: Record<NumericKind, string[]> = {
  condition: ['>=', '>', '=', '<=', '<'],
  change: ['decrease', 'increase', 'assign'],
  value: ['='],
  metric: ['minimize', 'maximize'],
};
const WORDS: Record<string, string> = {
  '>=': 'at least', '>': 'more than', '=': 'exactly', '<=': 'at most', '<': 'less than',
  decrease: 'decreases by', increase: 'increases by', assign: 'becomes', minimize: 'as small as possible', maximize: 'as large as possible',
};
export const operatorWords = (op: string) => WORDS[op] ?? op;

export interface NumericEntry { op: string; fn: string; args: string[]; value: string }

export function term(fn: string, args: readonly string[]): string {
  return `(${[fn, ...args].join(' ')})`;
}

// A number as the reader takes it: decimal and finite ("15", "-0.5", "2e3").
export function isNumber(text: string): boolean {
  return /^-?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(text.trim()) && Number.isFinite(Number(text));
}

// What is wrong with the entry, or null; then `numericText` gives its text.
export function numericProblem(model: UseCase, kind: NumericKind, entry: NumericEntry): string | null {
  const fn = (model.functions ?? []).find((f) => f.name === entry.fn);
  if (!fn) return 'pick a number (function) first; declare it under Functions';
  if (!OPERATORS[kind].includes(entry.op)) return `'${entry.op}' is not a choice here`;
  if (entry.args.length !== fn.parameters.length) return `${fn.name} takes ${fn.parameters.length} object(s)`;
  for (let i = 0; i < fn.parameters.length; i++) {
    const object = (model.objects ?? []).find((o) => o.name === entry.args[i]);
    if (!object) return `pick the ${fn.parameters[i]} of ${fn.name}`;
    if (!isSubtype(model, object.type, fn.parameters[i])) return `${object.name} is a ${object.type}, and ${fn.name} wants a ${fn.parameters[i]}`;
  }
  if (kind !== 'metric' && !isNumber(entry.value)) return `'${entry.value}' is not a number`;
  return null;
}

export function numericText(kind: NumericKind, entry: NumericEntry): string {
  const t = term(entry.fn, entry.args);
  const value = String(Number(entry.value));
  if (kind === 'metric') return `(${entry.op} ${t})`;
  return `(${entry.op} ${t} ${value})`;
}

// "(>= (battery_level) 20)" -> its parts, for showing an entry in words; null when it is not that simple shape.
export function parseNumeric(text: string): NumericEntry | null {
  const m = /^\(\s*(>=|<=|=|<|>|assign|increase|decrease|minimize|maximize)\s+\(\s*([a-z][a-z0-9_-]*)((?:\s+[a-z][a-z0-9_-]*)*)\s*\)\s*([^()\s]*)\s*\)$/i.exec(text.trim().slice(0, 400));
  if (!m) return null;
  return { op: m[1].toLowerCase(), fn: m[2].toLowerCase(), args: m[3].trim() ? m[3].trim().split(/\s+/) : [], value: m[4] ?? '' };
}

export function numericWords(text: string): string {
  const e = parseNumeric(text);
  if (!e) return text;
  const what = e.args.length ? `${e.fn} of ${e.args.join(', ')}` : e.fn;
  if (e.op === 'minimize' || e.op === 'maximize') return `${what} ${operatorWords(e.op)}`;
  return `${what} ${operatorWords(e.op)} ${e.value}`;
}

export function isNumericValue(text: string): boolean {
  return /^\(\s*=\s/.test(text.trim());
}

// Two numeric entries about the same function term: a new initial value replaces the old one.
export function sameTerm(a: string, b: string): boolean {
  const x = parseNumeric(a);
  const y = parseNumeric(b);
  return !!x && !!y && x.op === y.op && x.fn === y.fn && x.args.join(' ') === y.args.join(' ');
}
