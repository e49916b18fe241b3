// Diagnostics in the user's words: element ids become the boxes' labels, and
// two arrows sharing an action name with different changes
// (compiler.conflicting-schema) get an explanation and fixes. Pure: conflicts.test.ts.
import type { Diagnostic } from './api';
import { edgeChanges, slug, uniqueId, updateEdge, type CompiledEdges, type UseCase } from './model';

// "At the base → In the hall" for an arrow, the label for a box, else the id.
export function elementWords(model: UseCase, id: string): string {
  const label = (s: string) => (model.states ?? []).find((x) => x.id === s)?.label || s;
  const edge = (model.actions ?? []).find((e) => e.id === id);
  if (edge) return `${edge.name} (${label(edge.source)} → ${label(edge.target)})`;
  if ((model.states ?? []).some((s) => s.id === id)) return label(id);
  return id;
}

// A message or note with every quoted element id replaced by its words.
export function inWords(model: UseCase, text: string): string {
  const ids = new Set([...(model.states ?? []).map((s) => s.id), ...(model.actions ?? []).map((e) => e.id)]);
  return text.slice(0, 2000).replace(/'([A-Za-z0-9_-]{1,64})'/g, (whole, id: string) => (ids.has(id) ? `“${elementWords(model, id)}”` : whole));
}

export interface SharedNameConflict { name: string; first: string; second: string; differences: string[] }

export function sharedNameConflicts(diagnostics: readonly Diagnostic[]): SharedNameConflict[] {
  const out: SharedNameConflict[] = [];
  for (const d of diagnostics) {
    if (d.code !== 'compiler.conflicting-schema') continue;
    const m = /^actions '([^']{1,64})' and '([^']{1,64})' are both named '([^']{1,64})'/.exec(d.message.slice(0, 300));
    if (!m) continue;
    out.push({ first: m[1], second: m[2], name: m[3], differences: d.notes.filter((n) => n.startsWith('only ')) });
  }
  return out;
}

// "only 'go_to_hall' changes (decrease (battery_level) 5)" -> "only “move (At the base → In the hall)” changes battery_level …".
export function differenceWords(model: UseCase, note: string): string {
  return inWords(model, note).replace(/\?([a-z]+)\d+/g, 'the $1');
}

// The fix "make the changes match": `to` gets `from`'s changes, each object of
// `from` replaced by the object `to` binds to the same parameter.
export function matchChanges(model: UseCase, from: string, to: string, compiled: CompiledEdges): UseCase {
  const a = (model.actions ?? []).find((e) => e.id === from);
  const b = (model.actions ?? []).find((e) => e.id === to);
  if (!a || !b) return model;
  const pa = compiled.get(from)?.parameters ?? [];
  const pb = compiled.get(to)?.parameters ?? [];
  const map = new Map<string, string>();
  for (const p of pa) {
    const other = pb.find((q) => q.name === p.name);
    if (other) map.set(p.object, other.object);
  }
  // Arguments only: a word after a space (predicates and functions follow a parenthesis).
  const translate = (text: string) => text.replace(/(?<=\s)[A-Za-z_][A-Za-z0-9_-]*/g, (w) => map.get(w) ?? w);
  const changes = edgeChanges(a, compiled);
  return updateEdge(model, to, {
    add: changes.add.map(translate),
    delete: changes.del.map(translate),
    numeric: changes.numeric.length ? changes.numeric.map(translate) : undefined,
  });
}

// The fix "rename one arrow": the action name followed by where it goes.
export function renameApart(model: UseCase, id: string): { model: UseCase; name: string } {
  const edge = (model.actions ?? []).find((e) => e.id === id);
  if (!edge) return { model, name: '' };
  const target = (model.states ?? []).find((s) => s.id === edge.target);
  const taken = (model.actions ?? []).map((e) => e.name);
  const name = uniqueId(slug(`${edge.name}_to_${target?.label || edge.target}`).slice(0, 48), taken);
  return { model: updateEdge(model, id, { name }), name };
}
