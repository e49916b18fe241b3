import { describe, expect, it } from 'vitest';
import { parseCsv } from './api';

describe('catalogue CSV', () => {
  it('reads rows with quoted fields, doubled quotes and CRLF', () => {
    expect(parseCsv('name,parameters,description\r\nsay,speech,"Say a text, aloud"\r\nshow,"a ""b""",x\n')).toEqual([
      ['name', 'parameters', 'description'],
      ['say', 'speech', 'Say a text, aloud'],
      ['show', 'a "b"', 'x'],
    ]);
  });
  it('skips blank lines and keeps a last line without newline', () => {
    expect(parseCsv('a,b\n\n1,2')).toEqual([['a', 'b'], ['1', '2']]);
  });
});
