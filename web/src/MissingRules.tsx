// The actions no translation rule decomposes yet, and one button that writes a
// rule for each: the rules another use case of the same robot in the project
// has for an action of that name (a `move` is sent the same way everywhere),
// else the suggested commands (rules.ts suggestedLows). Each rule then shows,
// and is edited, in its arrow's rule editor.
import { useRef, useState } from 'react';
import { api, ApiError } from './api';
import { isSubtype, type CompiledEdges, type CompiledParameter, type UseCase } from './model';
import { newRule, parametersChanged, reusedRules, sameAction, splice, suggestedLows, type HighRule } from './rules';
import { useCatalogues } from './useRules';

interface Props {
  model: UseCase;
  compiled: CompiledEdges;
  onChange: (model: UseCase) => void;
}

export interface MissingAction { action: string; parameters: readonly CompiledParameter[]; added: readonly string[] }

// The actions of the arrows that need a rule, each once, with the parameters and additions of its first arrow.
export function actionsWithoutRule(model: UseCase, compiled: CompiledEdges): MissingAction[] {
  const out: MissingAction[] = [];
  for (const edge of model.actions ?? []) {
    const info = compiled.get(edge.id);
    if (!info?.needs_rule || edge.bookkeeping || out.some((m) => sameAction(m.action, edge.name))) continue;
    out.push({ action: edge.name, parameters: info.parameters, added: info.add });
  }
  return out;
}

// The high-to-low rules of the project's other use cases for the same robot, by use case.
async function rulesElsewhere(model: UseCase, self: string): Promise<{ from: string; rules: HighRule[] }[]> {
  const out: { from: string; rules: HighRule[] }[] = [];
  for (const entry of await api.listUseCases()) {
    if (entry.id === self) continue;
    const other = (await api.readUseCase(entry.id)).model;
    const text = other?.rules?.high_to_low;
    if (!other || other.robot !== model.robot || !text) continue;
    const read = await api.readRules(text);
    if (read.ok) out.push({ from: entry.id, rules: read.rules.high_to_low });
  }
  return out;
}

export function MissingRules({ model, compiled, onChange }: Props) {
  const cats = useCatalogues(model.robot);
  const [busy, setBusy] = useState(false);
  const [note, setNote] = useState<{ error: boolean; text: string } | null>(null);
  // The model as it is when the answers come back: an edit made meanwhile is kept.
  const latest = useRef(model);
  latest.current = model;
  const missing = actionsWithoutRule(model, compiled);
  if (missing.length === 0) return note && !note.error ? <p className="help" data-testid="missing-rules-note">{note.text}</p> : null;

  const write = async () => {
    setBusy(true);
    try {
      const elsewhere = await rulesElsewhere(model, model.name);
      const rules: HighRule[] = [];
      const reused: string[] = [];
      for (const m of missing) {
        const found = reusedRules(m.action, m.parameters.length, elsewhere);
        if (found) { rules.push(...found.rules); reused.push(`${m.action} (from ${found.from})`); continue; }
        const context = { catalogues: cats, parameters: m.parameters, objects: model.objects ?? [], isSubtype: (t: string, a: string) => isSubtype(model, t, a), changed: parametersChanged(m.parameters, m.added) };
        rules.push(newRule(m.action, m.parameters, suggestedLows(m.action, context)));
      }
      const written = await api.writeRules({ high_to_low: rules });
      const now = latest.current;
      const block = written.high_to_low.reduce((text, rule) => splice(text, null, rule), now.rules?.high_to_low ?? '');
      onChange({ ...now, rules: { ...now.rules, high_to_low: block } });
      setNote({ error: false, text: reused.length ? `Rules written; reused: ${reused.join(', ')}.` : 'Rules written.' });
    } catch (e) {
      setNote({ error: true, text: e instanceof ApiError ? e.message : 'the rules could not be written' });
    } finally {
      setBusy(false);
    }
  };
  const names = missing.map((m) => m.action).join(', ');
  return (
    <section data-testid="missing-rules" aria-label="Actions without a rule">
      <h3>Translation rules</h3>
      <p className="help">No rule tells the robot what to do for <b>{names}</b> yet.</p>
      <button data-testid="missing-rules-write" disabled={busy || cats.lowActions.length === 0} onClick={() => void write()}>
        Write the suggested rules ({missing.length})
      </button>
      {note?.error && <p className="hint error" role="alert">{note.text}</p>}
    </section>
  );
}
