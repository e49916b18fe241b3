// A robot catalogue (LowActions, Variables, Speech, Animations) as a table to
// edit: add, change and delete rows, each cell checked by the server's profile
// reader as you type, saved with the revision it was loaded at so that a save
// from another tab is never overwritten unasked (docs/studio.md#robots-and-catalogues).
import { useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { api, ApiError, type CatalogueDiagnostic, type CatalogueDocument, type CatalogueName, type CatalogueTable } from './api';
import { addColumn, addRow, cellKey, deleteRow, placeProblems, sameTable, setCell } from './catalogue';
import { catalogueRowOf } from './diagnosticTarget';
import { robotChanged } from './robotRevision';
import './CatalogueEditor.css';

interface Props {
  robot: string;
  catalogue: CatalogueName;
  highlight?: string;  // an entry's name: its row is marked and scrolled to
  onClose: () => void;
}

// Long enough to coalesce a burst of keystrokes into one check.
const CHECK_DELAY_MS = 200;

export function CatalogueEditor({ robot, catalogue, highlight, onClose }: Props) {
  const [doc, setDoc] = useState<CatalogueDocument | null>(null);
  const [table, setTable] = useState<CatalogueTable | null>(null);
  const [diagnostics, setDiagnostics] = useState<CatalogueDiagnostic[]>([]);
  const [conflict, setConflict] = useState<string | null>(null);
  const [message, setMessage] = useState<{ kind: 'error' | 'info'; text: string } | null>(null);
  const [saving, setSaving] = useState(false);
  const highlightRef = useRef<HTMLTableRowElement | null>(null);
  const dialogRef = useRef<HTMLDivElement | null>(null);
  // The dialog takes the keyboard when it opens: Esc closes it, Tab walks its cells.
  useEffect(() => { dialogRef.current?.focus(); }, []);

  const load = useCallback(() => {
    api.readCatalogue(robot, catalogue).then((d) => {
      setDoc(d);
      setTable({ columns: d.columns, rows: d.rows });
      setDiagnostics(d.diagnostics);
      setConflict(null);
      setMessage(null);
    }, (e) => setMessage({ kind: 'error', text: e instanceof ApiError ? e.message : 'the catalogue could not be read' }));
  }, [robot, catalogue]);
  useEffect(load, [load]);

  const dirty = !!doc && !!table && !sameTable(table, { columns: doc.columns, rows: doc.rows });

  // The server's reader checks the table shortly after each edit.
  useEffect(() => {
    if (!table || !dirty) return;
    let live = true;
    const timer = window.setTimeout(() => {
      api.checkCatalogue(robot, catalogue, table).then((r) => { if (live) setDiagnostics(r.diagnostics); }, () => { /* the save says it */ });
    }, CHECK_DELAY_MS);
    return () => { live = false; window.clearTimeout(timer); };
  }, [robot, catalogue, table, dirty]);

  const highlightRow = doc && table && highlight ? catalogueRowOf(table.columns, table.rows, highlight) : -1;
  useEffect(() => { highlightRef.current?.scrollIntoView({ block: 'nearest' }); }, [highlightRow, doc]);

  const save = async (revision?: string) => {
    if (!doc || !table) return;
    setSaving(true);
    try {
      const saved = await api.saveCatalogue(robot, catalogue, revision ?? doc.revision, table);
      setDoc(saved);
      setTable({ columns: saved.columns, rows: saved.rows });
      setDiagnostics(saved.diagnostics);
      setConflict(null);
      setMessage({ kind: 'info', text: 'Saved. Open use cases are checked against it again.' });
      robotChanged(robot);
    } catch (e) {
      if (e instanceof ApiError && e.status === 409) setConflict(String(e.details.current_revision ?? ''));
      else if (e instanceof ApiError && e.status === 422) {
        setDiagnostics((e.details.diagnostics as CatalogueDiagnostic[] | undefined) ?? []);
        setMessage({ kind: 'error', text: e.message });
      } else setMessage({ kind: 'error', text: e instanceof ApiError ? e.message : 'the catalogue could not be saved' });
    } finally {
      setSaving(false);
    }
  };

  const close = () => { if (!dirty || window.confirm('Close without saving your changes to the catalogue?')) onClose(); };
  const onKeyDown = (event: React.KeyboardEvent) => {
    if (event.key === 'Escape') { event.stopPropagation(); close(); }
    if ((event.ctrlKey || event.metaKey) && event.key.toLowerCase() === 's') {
      event.preventDefault();
      event.stopPropagation();  // the catalogue, not the use case
      void save();
    }
  };

  const placed = useMemo(() => placeProblems(diagnostics, doc?.file ?? ''), [diagnostics, doc]);
  const errors = diagnostics.filter((d) => d.severity === 'error').length;
  const missingOptional = doc && table ? doc.optional.filter((c) => !table.columns.includes(c)) : [];

  return (
    <div className="catalogue-backdrop" onClick={close}>
      <div className="catalogue-editor" role="dialog" aria-modal="true" aria-label={`${catalogue} of robot ${robot}`} ref={dialogRef} tabIndex={-1}
        data-testid="catalogue-editor" onClick={(e) => e.stopPropagation()} onKeyDown={onKeyDown}>
        <header>
          <h2>{catalogue} <small>of robot {robot}</small></h2>
          <code>{doc?.file}</code>
          <button className="icon" data-testid="cat-close" aria-label="Close" title="Close (Esc)" onClick={close}>×</button>
        </header>
        {conflict !== null && (
          <div className="message conflict" data-testid="cat-conflict">
            <b>This catalogue was saved from another tab or window</b> since you opened it. Nothing was overwritten.
            <button data-testid="cat-conflict-reload" onClick={load}>Load the saved version (drop my changes)</button>
            <button data-testid="cat-conflict-overwrite" onClick={() => void save(conflict)}>Keep my version (overwrite)</button>
          </div>
        )}
        {message && <div className={`message ${message.kind}`} data-testid={`cat-message-${message.kind}`}>{message.text}</div>}
        {doc && !doc.readable && (
          <div className="message error" data-testid="cat-unreadable">
            The file does not read as CSV; saving writes the table below in its place. Its text was:
            <pre>{doc.text}</pre>
          </div>
        )}
        {!table ? <p className="empty">Loading…</p> : (
          <div className="catalogue-scroll">
            <table className="catalogue-table" data-testid={`catalogue-table-${catalogue}.csv`}>
              <thead>
                <tr>
                  <th aria-label="row" />
                  {table.columns.map((c, j) => (
                    <th key={j} title={doc?.required.includes(c) ? 'required' : undefined}>
                      {c}{doc?.required.includes(c) ? ' *' : ''}
                      {placed.cells.get(cellKey(-1, j))?.map((t, k) => <div key={k} className="cell-problem">{t}</div>)}
                    </th>
                  ))}
                  <th />
                </tr>
              </thead>
              <tbody>
                {table.rows.map((row, i) => (
                  <tr key={i} ref={i === highlightRow ? highlightRef : undefined} className={i === highlightRow ? 'highlighted' : ''} data-testid={`cat-row-${i}`}>
                    <td className="row-number">{i + 1}</td>
                    {row.map((value, j) => {
                      const problems = placed.cells.get(cellKey(i, j));
                      const props = {
                        value,
                        'aria-label': `${table.columns[j]} of row ${i + 1}`,
                        'aria-invalid': problems ? true : undefined,
                        'data-testid': `cat-cell-${i}-${j}`,
                        className: problems ? 'invalid' : '',
                        title: problems?.join('\n'),
                      };
                      return (
                        <td key={j}>
                          {value.includes('\n')
                            ? <textarea {...props} rows={2} onChange={(e) => setTable(setCell(table, i, j, e.target.value))} />
                            : <input {...props} onChange={(e) => setTable(setCell(table, i, j, e.target.value))} />}
                          {problems?.map((t, k) => <div key={k} className="cell-problem" data-testid={`cat-problem-${i}-${j}`}>{t}</div>)}
                        </td>
                      );
                    })}
                    <td>
                      <button className="icon" data-testid={`cat-row-delete-${i}`} aria-label={`Delete row ${i + 1}`} title="Delete this row" onClick={() => setTable(deleteRow(table, i))}>×</button>
                      {placed.rows.get(i)?.map((t, k) => <div key={k} className="cell-problem">{t}</div>)}
                    </td>
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
        )}
        {placed.other.length > 0 && (
          <ul className="catalogue-other" data-testid="cat-other-problems">
            {placed.other.map((d, i) => <li key={i} className={d.severity}>{d.file}{d.line ? `:${d.line}:${d.column}` : ''}: {d.message}</li>)}
          </ul>
        )}
        <footer>
          {table && <button data-testid="cat-add-row" onClick={() => setTable(addRow(table))}>+ Add a row</button>}
          {table && missingOptional.map((c) => (
            <button key={c} data-testid={`cat-add-column-${c}`} onClick={() => setTable(addColumn(table, c))}>+ {c} column</button>
          ))}
          <span className="spacer" />
          <span className="status" data-testid="cat-status">
            {errors > 0 ? `${errors} problem${errors === 1 ? '' : 's'} · ` : ''}{dirty ? 'unsaved changes' : 'saved'}
          </span>
          <button data-testid="cat-save" className={dirty ? 'primary' : ''} disabled={!dirty || saving} title="Save (Ctrl+S)" onClick={() => void save()}>Save</button>
        </footer>
      </div>
    </div>
  );
}
