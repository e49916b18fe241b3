import { describe, expect, it } from 'vitest';
import type { CatalogueDiagnostic } from './api';
import { addColumn, addRow, cellKey, deleteRow, placeProblems, sameTable, setCell } from './catalogue';

const FILE = 'robots/clarc/Variables.csv';
const diagnostic = (over: Partial<CatalogueDiagnostic>): CatalogueDiagnostic => ({
  code: 'profile.unknown-type', severity: 'error', message: "unknown type 'bolean'", element: '', file: FILE, line: 3, column: 11, notes: [], ...over,
});

describe('catalogue problems on the table', () => {
  it('puts a diagnostic with a cell on that cell, with its notes', () => {
    const placed = placeProblems([diagnostic({ row: 1, cell: 1, notes: ["did you mean 'boolean'?"] })], FILE);
    expect(placed.cells.get(cellKey(1, 1))).toEqual(["unknown type 'bolean'; did you mean 'boolean'?"]);
    expect(placed.other).toEqual([]);
  });
  it('puts a whole-row diagnostic on the row, and one of another file aside', () => {
    const row = diagnostic({ code: 'csv.column-count', row: 0 });
    const yaml = diagnostic({ code: 'profile.unknown-command-timeout', file: 'robots/clarc/robot.yaml', row: undefined });
    const placed = placeProblems([row, yaml, diagnostic({ severity: 'info', row: 0, cell: 0 })], FILE);
    expect(placed.rows.get(0)).toHaveLength(1);
    expect(placed.other).toEqual([yaml]);
    expect(placed.cells.size).toBe(0);  // infos are not problems of the table
  });
});

describe('editing a catalogue table', () => {
  const table = { columns: ['name', 'type'], rows: [['a', 'bool'], ['b', 'int']] };
  it('adds, edits and deletes rows without touching the original', () => {
    const added = addRow(table);
    expect(added.rows).toEqual([['a', 'bool'], ['b', 'int'], ['', '']]);
    expect(setCell(added, 2, 0, 'c').rows[2]).toEqual(['c', '']);
    expect(deleteRow(table, 0).rows).toEqual([['b', 'int']]);
    expect(table.rows).toHaveLength(2);
    expect(sameTable(table, { columns: ['name', 'type'], rows: [['a', 'bool'], ['b', 'int']] })).toBe(true);
    expect(sameTable(table, setCell(table, 0, 1, 'int'))).toBe(false);
  });
  it('adds an optional column with empty cells, once', () => {
    const wider = addColumn(table, 'report');
    expect(wider.columns).toEqual(['name', 'type', 'report']);
    expect(wider.rows[1]).toEqual(['b', 'int', '']);
    expect(addColumn(wider, 'report')).toBe(wider);
  });
});
