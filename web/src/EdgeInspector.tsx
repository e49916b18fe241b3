// The selected arrow: its action name, what it changes and the parameters of
// the action it compiles to. Everything shown comes from the server's compiled
// answer (model.ts edgeChanges), so what is shown is what compiles.
import { useState } from 'react';
import { api, type Diagnostic } from './api';
import { renameRule, reorderParameters } from './paramOrder';
import { sameAction, splice } from './rules';
import { differenceWords, elementWords, matchChanges, renameApart, sharedNameConflicts } from './conflicts';
import { FactInput, FactList } from './FactInput';
import { HighToLowEditor } from './HighToLowEditor';
import { NumberForm, NumberList } from './NumberForm';
import { edgeChanges, hasExplicitChanges, removeEdge, slug, updateEdge, type CompiledEdges, type Edge, type UseCase } from './model';
import type { Selection } from './Canvas';

interface Props {
  model: UseCase;
  edge: Edge;
  compiled: CompiledEdges;
  diagnostics: readonly Diagnostic[];
  onChange: (model: UseCase) => void;
  onSelect: (selection: Selection | null) => void;
}

export function EdgeInspector({ model, edge, compiled, diagnostics, onChange, onSelect }: Props) {
  const states = model.states ?? [];
  const explicit = hasExplicitChanges(edge);
  const changes = edgeChanges(edge, compiled);
  const info = compiled.get(edge.id);
  // Reorders the action's parameters on all its arrows and renames its rules to match.
  const reorder = async (from: number, to: number) => {
    const plan = reorderParameters(model, edge, compiled, from, to);
    if (!plan) return;
    const block = model.rules?.high_to_low ?? '';
    let text = block;
    try {
      const read = block ? await api.readRules(block) : null;
      const rules = (read?.ok ? read.rules.high_to_low : []).filter((r) => sameAction(r.action, edge.name) && r.parameters.length === plan.names.length);
      if (rules.length) {
        const written = await api.writeRules({ high_to_low: rules.map((r) => renameRule(r, plan)) });
        // From the last rule to the first, so the earlier ranges stay valid.
        rules.map((r, i) => ({ r, t: written.high_to_low[i] })).sort((a, b) => (b.r.start ?? 0) - (a.r.start ?? 0))
          .forEach(({ r, t }) => { text = splice(text, r, t); });
      }
    } catch { /* the rules stay as they were; the check reports a head that no longer fits */ }
    onChange(block === text ? plan.model : { ...plan.model, rules: { ...plan.model.rules, high_to_low: text } });
  };
  // What is typed in the name field, shown as typed ("Ring b") while the action is already named by it (ring_b).
  const [nameDraft, setNameDraft] = useState<{ id: string; text: string } | null>(null);
  const shownName = nameDraft?.id === edge.id ? nameDraft.text : edge.name;
  // The changes shown, written down as the arrow's own with `change` applied: one click takes a compiled change out.
  const written = (change: Partial<Edge>): Partial<Edge> =>
    ({ add: changes.add, delete: changes.del, numeric: changes.numeric.length ? changes.numeric : undefined, ...change });
  const labelOf = (id: string) => states.find((s) => s.id === id)?.label || id;
  // The facts of the two boxes: what a fact picked for this arrow starts with.
  const around = [edge.source, edge.target].flatMap((id) => states.find((s) => s.id === id)?.facts ?? []);
  return (
    <section className="selected" data-testid="edge-inspector" aria-label={`Action ${edge.name}`}>
      <h3>Action <code>{edge.name}</code></h3>
      <label>Action name <input data-testid="edge-edit-name" value={shownName}
        onChange={(e) => {
          const text = e.target.value;
          setNameDraft({ id: edge.id, text });
          // The action takes the name as the compiler does (a slug) on each key; nothing while there is no letter or digit to name it by.
          if (/[a-z0-9]/i.test(text)) onChange(updateEdge(model, edge.id, { name: slug(text) }));
        }}
        onBlur={() => setNameDraft(null)} onKeyDown={(e) => { if (e.key === 'Enter') setNameDraft(null); }} /></label>
      <p className="help">From <b>{labelOf(edge.source)}</b> to <b>{labelOf(edge.target)}</b>.</p>
      {info && info.parameters.length > 0 && (
        <div data-testid="edge-parameters">
          <h4>Parameters of {edge.name}</h4>
          <ol className="parameters" aria-label={`Parameters of ${edge.name}, in order`}>
            {info.parameters.map((p, i) => (
              <li key={p.name} data-testid={`edge-parameter-${i}`}>
                <code>{p.name.replace(/^\?/, '')}</code> <small>a {p.type}, here {p.object}</small>
                <button className="icon" aria-label={`Move ${p.name.replace(/^\?/, '')} earlier`} title="Earlier" data-testid={`edge-parameter-${i}-up`} disabled={i === 0} onClick={() => void reorder(i, i - 1)}>↑</button>
                <button className="icon" aria-label={`Move ${p.name.replace(/^\?/, '')} later`} title="Later" data-testid={`edge-parameter-${i}-down`} disabled={i === info.parameters.length - 1} onClick={() => void reorder(i, i + 1)}>↓</button>
              </li>
            ))}
          </ol>
        </div>
      )}
      {info?.needs_rule && (
        <p className="hint" data-testid="edge-needs-rule">No translation rule decomposes <b>{edge.name}</b> yet: the robot would be sent nothing. Write one under <b>Translation rules</b>, or tick the box below if it has nothing to send.</p>
      )}
      {sharedNameConflicts(diagnostics).filter((c) => c.first === edge.id || c.second === edge.id).map((c) => {
        const other = c.first === edge.id ? c.second : c.first;
        const renamed = renameApart(model, edge.id);
        return (
          <div className="conflict-card" key={`${c.first}-${c.second}`} data-testid="shared-name-conflict" role="alert">
            <p>This arrow and <b>{elementWords(model, other)}</b> are both called <b>{c.name}</b>, so they must be the same action, but they do different things:</p>
            <ul>{c.differences.map((d, i) => <li key={i}>{differenceWords(model, d)}</li>)}</ul>
            <div className="row">
              <button data-testid="conflict-match" onClick={() => onChange(matchChanges(model, other, edge.id, compiled))}>Make this arrow’s changes match</button>
              <button data-testid="conflict-rename" onClick={() => onChange(renamed.model)}>Rename this arrow to {renamed.name}</button>
            </div>
          </div>
        );
      })}
      {info && !edge.bookkeeping && <HighToLowEditor model={model} action={edge.name} parameters={info.parameters} added={info.add} onChange={onChange} />}
      <label className="check"><input type="checkbox" data-testid="edge-bookkeeping" checked={!!edge.bookkeeping}
        onChange={(e) => onChange(updateEdge(model, edge.id, { bookkeeping: e.target.checked || undefined }))} /> Nothing to send to the robot (bookkeeping: needs no robot commands)</label>
      <label className="check"><input type="checkbox" data-testid="edge-explicit" checked={explicit} disabled={!explicit && changes.pending}
        onChange={(e) => onChange(updateEdge(model, edge.id, e.target.checked
          // The changes written down are exactly those shown (the compiled ones), so ticking changes nothing that compiles.
          ? { add: changes.add, delete: changes.del, numeric: changes.numeric.length ? changes.numeric : undefined }
          : { add: undefined, delete: undefined, numeric: undefined }))} /> Set the changes myself (otherwise: what differs between the two situations)</label>
      {explicit ? (
        <>
          <h4>Becomes true</h4>
          <FactList facts={edge.add ?? []} testId="edge-add-facts" label="Becomes true" onRemove={(i) => onChange(updateEdge(model, edge.id, { add: (edge.add ?? []).filter((_, j) => j !== i) }))} />
          <FactInput model={model} testId="edge-add-input" around={around} present={edge.add ?? []} label="A fact that becomes true" onAdd={(fact, m) => onChange(updateEdge(m, edge.id, { add: [...(edge.add ?? []), fact], delete: edge.delete ?? [] }))} />
          <h4>Stops being true</h4>
          <FactList facts={edge.delete ?? []} testId="edge-del-facts" label="Stops being true" onRemove={(i) => onChange(updateEdge(model, edge.id, { delete: (edge.delete ?? []).filter((_, j) => j !== i) }))} />
          <FactInput model={model} testId="edge-del-input" around={around} present={edge.delete ?? []} label="A fact that stops being true" onAdd={(fact, m) => onChange(updateEdge(m, edge.id, { delete: [...(edge.delete ?? []), fact], add: edge.add ?? [] }))} />
        </>
      ) : (
        <ul className="changes" data-testid="edge-derived-changes" aria-label={`What ${edge.name} changes`}>
          {changes.add.map((f, i) => <li key={`a${f}`} className="add">+ {f}<button className="icon drop" aria-label={`Not ${f}`} title="Not this: write the other changes down"
            data-testid={`edge-derived-add-drop-${i}`} onClick={() => onChange(updateEdge(model, edge.id, written({ add: changes.add.filter((x) => x !== f) })))} /></li>)}
          {changes.del.map((f, i) => <li key={`d${f}`} className="del">− {f}<button className="icon drop" aria-label={`Not − ${f}`} title="Not this: write the other changes down"
            data-testid={`edge-derived-del-drop-${i}`} onClick={() => onChange(updateEdge(model, edge.id, written({ delete: changes.del.filter((x) => x !== f) })))} /></li>)}
          {changes.numeric.map((f) => <li key={`n${f}`} className="num">{f}</li>)}
          {changes.pending && <li className="pending">being checked…</li>}
          {!changes.pending && changes.add.length + changes.del.length + changes.numeric.length === 0 && <li className="empty">changes nothing</li>}
        </ul>
      )}
      {!explicit && !changes.pending && (
        <>
          <h4>It also makes true</h4>
          {/* A fact added here writes the changes down: those shown, and this one. */}
          <FactInput model={model} testId="edge-add-input" around={around} present={changes.add} onAdd={(fact, m) => onChange(updateEdge(m, edge.id,
            { add: changes.add.includes(fact) ? changes.add : [...changes.add, fact], delete: changes.del, numeric: changes.numeric.length ? changes.numeric : undefined }))} />
          <h4>It also stops being true</h4>
          <FactInput model={model} testId="edge-del-input" around={around} present={changes.del} label="A fact that stops being true" onAdd={(fact, m) => onChange(updateEdge(m, edge.id,
            written({ delete: changes.del.includes(fact) ? changes.del : [...changes.del, fact] })))} />
        </>
      )}
      <h4>Numbers it changes</h4>
      <NumberList items={edge.numeric ?? []} testId="edge-numeric" onRemove={(i) => onChange(updateEdge(model, edge.id, { numeric: (edge.numeric ?? []).filter((_, j) => j !== i) }))} />
      <NumberForm model={model} kind="change" testId="edge-numeric-form" onAdd={(text) => onChange(updateEdge(model, edge.id, explicit
        ? { numeric: [...(edge.numeric ?? []), text] }
        // A numeric change makes the changes explicit (the file's rule): the facts shown are written down with it.
        : { add: changes.add, delete: changes.del, numeric: [...changes.numeric, text] }))} />
      <button className="danger" data-testid="edge-delete" onClick={() => { onChange(removeEdge(model, edge.id)); onSelect(null); }}>Delete this action</button>
    </section>
  );
}
