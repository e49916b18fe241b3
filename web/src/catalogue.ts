// The catalogue editor's logic: a robot catalogue as an editable table, and
// the server's diagnostics placed on its cells (docs/studio.md#robots-and-catalogues).
// Pure: catalogue.test.ts.
import type { CatalogueDiagnostic, CatalogueTable } from './api';

export const cellKey = (row: number, cell: number) => `${row}:${cell}`;

export interface PlacedProblems {
  cells: Map<string, string[]>;  // cellKey(row, column) -> messages
  rows: Map<number, string[]>;   // a whole row (-1: the header)
  other: CatalogueDiagnostic[];  // elsewhere: another file of the profile, or no position
}

// Errors and warnings of the check, each on its cell, its row or left over.
export function placeProblems(diagnostics: CatalogueDiagnostic[], file: string): PlacedProblems {
  const placed: PlacedProblems = { cells: new Map(), rows: new Map(), other: [] };
  const push = <K>(map: Map<K, string[]>, key: K, text: string) => map.set(key, [...(map.get(key) ?? []), text]);
  for (const d of diagnostics) {
    if (d.severity === 'info') continue;
    const text = [d.message, ...d.notes].join('; ');
    if (d.file === file && d.row !== undefined && d.cell !== undefined) push(placed.cells, cellKey(d.row, d.cell), text);
    else if (d.file === file && d.row !== undefined) push(placed.rows, d.row, text);
    else placed.other.push(d);
  }
  return placed;
}

export function setCell(table: CatalogueTable, row: number, cell: number, text: string): CatalogueTable {
  return { ...table, rows: table.rows.map((r, i) => (i === row ? r.map((c, j) => (j === cell ? text : c)) : r)) };
}

export function addRow(table: CatalogueTable): CatalogueTable {
  return { ...table, rows: [...table.rows, table.columns.map(() => '')] };
}

export function deleteRow(table: CatalogueTable, row: number): CatalogueTable {
  return { ...table, rows: table.rows.filter((_, i) => i !== row) };
}

// An optional column the file lacks, added to every row with empty cells.
export function addColumn(table: CatalogueTable, name: string): CatalogueTable {
  if (table.columns.includes(name)) return table;
  return { columns: [...table.columns, name], rows: table.rows.map((r) => [...r, '']) };
}

export function sameTable(a: CatalogueTable, b: CatalogueTable): boolean {
  return JSON.stringify([a.columns, a.rows]) === JSON.stringify([b.columns, b.rows]);
}
