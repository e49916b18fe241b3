// Reordering an action's parameters (an arrow's `parameters:` key, docs/usecase-format.md):
// every arrow of the action gets its objects in the new order, and the rules
// of the action are renamed so that each `$name` still means the same object.
import { move } from './rules';
import type { HighRule } from './rules';
import { updateEdge, type CompiledEdges, type Edge, type UseCase } from './model';

export interface Reorder { model: UseCase; names: string[]; rename: Map<string, string> }

// Moves parameter `from` to place `to` for the action of `edge`.
export function reorderParameters(model: UseCase, edge: Edge, compiled: CompiledEdges, from: number, to: number): Reorder | null {
  const params = compiled.get(edge.id)?.parameters ?? [];
  if (from === to || from < 0 || to < 0 || from >= params.length || to >= params.length) return null;
  const order = move(params.map((_, i) => i), from, to);  // new place -> old place
  // The compiler names parameters by type, counting in order (?point1, ?point2, ?patient1).
  const counters = new Map<string, number>();
  const names = order.map((old) => {
    const type = params[old].type;
    counters.set(type, (counters.get(type) ?? 0) + 1);
    return `${type}${counters.get(type)}`;
  });
  const rename = new Map<string, string>();
  order.forEach((old, place) => rename.set(params[old].name.replace(/^\?/, ''), names[place]));
  let next = model;
  for (const other of model.actions ?? []) {
    if (other.name !== edge.name) continue;
    const own = compiled.get(other.id)?.parameters ?? [];
    if (own.length !== params.length) continue;
    next = updateEdge(next, other.id, { parameters: order.map((old) => own[old].object) });
  }
  return { model: next, names, rename };
}

// A rule of the action with its parameters renamed (head in the new order).
export function renameRule(rule: HighRule, reorder: Reorder): HighRule {
  const name = (n: string) => reorder.rename.get(n) ?? n;
  return {
    ...rule,
    parameters: reorder.names,
    conditions: rule.conditions.map((c) => ({ ...c, parameter: { ...c.parameter, name: name(c.parameter.name) } })),
    lows: rule.lows.map((l) => ({ ...l, args: l.args.map((a) => a.map((t) => (t.kind === 'parameter' ? { ...t, name: name(t.name) } : t))) })),
  };
}
