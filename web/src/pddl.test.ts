import { describe, expect, it } from 'vitest';
import { StringStream } from '@codemirror/language';
import { pddlParser } from './pddl';

function tokens(line: string): [string, string | null][] {
  const stream = new StringStream(line, 4, 2);
  const state = pddlParser.startState!(2);
  const out: [string, string | null][] = [];
  while (!stream.eol()) {
    const style = pddlParser.token(stream, state);
    const text = stream.current();
    if (text.trim()) out.push([text, style]);
    stream.start = stream.pos;
  }
  return out;
}

describe('PDDL highlighting', () => {
  it('tells keywords, variables, names and comments apart', () => {
    expect(tokens('(:action move :parameters (?from - point) ; go')).toEqual([
      ['(', 'bracket'], [':action', 'keyword'], ['move', 'atom'], [':parameters', 'keyword'], ['(', 'bracket'],
      ['?from', 'variableName'], ['-', 'operator'], ['point', 'atom'], [')', 'bracket'], ['; go', 'comment'],
    ]);
  });
  it('knows the logical words', () => {
    expect(tokens('(and (not (robot_at ?p)))').filter(([, s]) => s === 'keyword').map(([t]) => t)).toEqual(['and', 'not']);
  });
});
