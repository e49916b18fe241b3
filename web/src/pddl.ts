// PDDL (and rule file) highlighting for the read-only CodeMirror views.
import { StreamLanguage, type StreamParser } from '@codemirror/language';

const KEYWORDS = new Set(['define', 'domain', 'problem', 'and', 'or', 'not', 'imply', 'exists', 'forall', 'when',
  'increase', 'decrease', 'assign', 'scale-up', 'scale-down', 'either', 'minimize', 'maximize', 'at', 'over', 'start', 'end']);

interface PddlState { depth: number }

export const pddlParser: StreamParser<PddlState> = {
  name: 'pddl',
  startState: () => ({ depth: 0 }),
  token(stream, state) {
    if (stream.eatSpace()) return null;
    if (stream.match(';')) { stream.skipToEnd(); return 'comment'; }
    if (stream.match('"')) {
      while (!stream.eol()) { const c = stream.next(); if (c === '"') break; if (c === '\\') stream.next(); }
      return 'string';
    }
    const c = stream.peek();
    if (c === '(') { stream.next(); state.depth++; return 'bracket'; }
    if (c === ')') { stream.next(); state.depth = Math.max(0, state.depth - 1); return 'bracket'; }
    if (stream.match(/^:[\w-]+/)) return 'keyword';
    if (stream.match(/^\?[\w-]+/)) return 'variableName';
    if (stream.match(/^\$[\w-]+/)) return 'variableName';
    if (stream.match(/^-?\d+(\.\d+)?/)) return 'number';
    if (stream.match(/^(High|Lows|If|Then):/)) return 'keyword';
    if (stream.match(/^[<>=]=?|^[-+*/]/)) return 'operator';
    const word = stream.match(/^[\w-]+/);
    if (word) {
      const text = (word as RegExpMatchArray)[0].toLowerCase();
      return KEYWORDS.has(text) ? 'keyword' : 'atom';
    }
    stream.next();
    return null;
  },
};

export const pddlLanguage = StreamLanguage.define(pddlParser);
