// The use case as the editor holds it: the JSON form of the YAML use case file
// (docs/usecase-format.md), plus pure functions over it. No React, no fetch:
// everything here is tested by Vitest (model.test.ts).
import { edgeLabelSize, placeLabels, stateBoxSize, type LabelRequest, type Rect } from './geometry';

export interface TypeDecl { name: string; parent?: string }
export interface ObjectDecl { name: string; type: string; fixed?: boolean; description?: string }
export interface Signature { name: string; parameters: string[]; description?: string }
export interface Position { x: number; y: number }
export interface State {
  id: string;
  label?: string;
  checkpoint?: boolean;
  checkpoint_recovery?: 'keep' | 'reachieve';
  position?: Position;
  facts?: string[];
  conditions?: string[];
}
export interface Edge {
  id: string;
  name: string;
  source: string;
  target: string;
  add?: string[];
  delete?: string[];
  numeric?: string[];
  bookkeeping?: boolean;
  parameters?: string[];  // objects in the order of the action's parameters (the reorder)
}
export interface OptionGroup { name: string; colour?: string; description?: string; states?: string[]; actions?: string[] }
export interface ExogenousEvent { predicate: string; recovery?: 'handlers' | 'checkpoint'; description?: string }
// A problem object a mission may replace (docs/usecase-format.md, `parameters:` of a problem).
export interface ProblemParameter { name: string; object: string; default?: string | null; description?: string }
export interface Problem { name: string; description?: string; parameters?: ProblemParameter[]; initial?: string[]; goals?: string[]; metric?: string }
export interface UseCase {
  name: string;
  robot?: string;
  description?: string;
  types?: TypeDecl[];
  objects?: ObjectDecl[];
  predicates?: Signature[];
  functions?: Signature[];
  states?: State[];
  actions?: Edge[];
  options?: OptionGroup[];
  events?: ExogenousEvent[];
  problems?: Problem[];
  rules?: { high_to_low?: string; low_to_high?: string };
  fallback?: { goals?: string[] };
}

export interface Fact { predicate: string; args: string[]; negated: boolean }

export function emptyUseCase(name: string, robot: string): UseCase {
  return { name, robot, types: [], objects: [], predicates: [], states: [], actions: [], problems: [{ name: 'main', initial: [], goals: [] }] };
}

// "(robot_at hall)", "robot_at hall", "(not (robot_at hall))" -> Fact; null if malformed.
export function parseFact(text: string): Fact | null {
  let t = text.trim().toLowerCase();
  let negated = false;
  const not = /^\(\s*not\s+(\(.*\))\s*\)$/.exec(t);
  if (not) { negated = true; t = not[1]; }
  if (t.startsWith('(')) {
    // Autocompletion leaves the closing parenthesis to the person: accept it missing.
    if (!t.endsWith(')')) t = `${t})`;
    t = t.slice(1, -1).trim();
  }
  if (t.includes('(') || t.includes(')')) return null;
  const words = t.split(/\s+/).filter((w) => w.length > 0);
  if (words.length === 0) return null;
  const name = /^[a-z][a-z0-9_-]*$/;
  if (!words.every((w) => name.test(w))) return null;
  return { predicate: words[0], args: words.slice(1), negated };
}

export function formatFact(fact: Fact): string {
  const atom = `(${[fact.predicate, ...fact.args].join(' ')})`;
  return fact.negated ? `(not ${atom})` : atom;
}

// Normalises what a person typed: "robot_at  hall" -> "(robot_at hall)".
export function normaliseFact(text: string): string | null {
  const fact = parseFact(text);
  return fact ? formatFact(fact) : null;
}

export type FactProblem =
  | { kind: 'syntax' }
  | { kind: 'unknown-object'; object: string }
  | { kind: 'unknown-predicate'; predicate: string; inferred: Signature | null }
  | { kind: 'arity'; predicate: string; expected: number; got: number }
  | { kind: 'wrong-type'; predicate: string; object: string; type: string; expected: string };

// What is wrong with a fact in this use case, or null if it is fine.
export function factProblem(model: UseCase, text: string): FactProblem | null {
  const fact = parseFact(text);
  if (!fact) return { kind: 'syntax' };
  for (const arg of fact.args) {
    if (!(model.objects ?? []).some((o) => o.name === arg)) return { kind: 'unknown-object', object: arg };
  }
  const predicate = (model.predicates ?? []).find((p) => p.name === fact.predicate);
  if (!predicate) return { kind: 'unknown-predicate', predicate: fact.predicate, inferred: inferSignature(model, fact) };
  if (predicate.parameters.length !== fact.args.length) {
    return { kind: 'arity', predicate: fact.predicate, expected: predicate.parameters.length, got: fact.args.length };
  }
  for (let i = 0; i < fact.args.length; i++) {
    const object = (model.objects ?? []).find((o) => o.name === fact.args[i])!;
    const expected = predicate.parameters[i];
    if (!isSubtype(model, object.type, expected)) return { kind: 'wrong-type', predicate: fact.predicate, object: object.name, type: object.type, expected };
  }
  return null;
}

// The predicate a fact would need, its argument types taken from the objects used.
export function inferSignature(model: UseCase, fact: Fact): Signature | null {
  const parameters: string[] = [];
  for (const arg of fact.args) {
    const object = (model.objects ?? []).find((o) => o.name === arg);
    if (!object) return null;
    parameters.push(object.type);
  }
  return { name: fact.predicate, parameters };
}

export interface Suggestion { label: string; insert: string; detail: string }

// Autocompletion for a fact being typed: predicates for the first word, then
// objects whose type fits the predicate's parameter at that position.
export function factSuggestions(model: UseCase, input: string): Suggestion[] {
  const text = input.replace(/^\s*\(?\s*(not\s+\(\s*)?/i, '');
  const prefix = input.slice(0, input.length - text.length);
  const words = text.split(/\s+/);
  const current = (words[words.length - 1] ?? '').toLowerCase();
  const done = words.slice(0, -1);
  if (done.length === 0) {
    return (model.predicates ?? [])
      .filter((p) => p.name.startsWith(current))
      .map((p) => ({
        label: p.name,
        insert: `${prefix}${p.name}${p.parameters.length ? ' ' : ''}`,
        detail: p.parameters.length ? p.parameters.join(', ') : 'no arguments',
      }));
  }
  const predicate = (model.predicates ?? []).find((p) => p.name === done[0].toLowerCase());
  const position = done.length - 1;
  const wanted = predicate?.parameters[position];
  if (predicate && wanted === undefined) return [];
  return (model.objects ?? [])
    .filter((o) => o.name.startsWith(current))
    .filter((o) => !wanted || isSubtype(model, o.type, wanted))
    .map((o) => {
      const last = predicate ? position === predicate.parameters.length - 1 : false;
      return { label: o.name, insert: `${prefix}${[...done, o.name].join(' ')}${last ? '' : ' '}`, detail: o.type };
    });
}

// The objects a fact picker starts with for `predicate`: for each argument, the
// last object of the right type among the facts around (the box being edited),
// else the one the predicate is used with elsewhere in the use case, else the
// first object of the type. '' where no object fits.
export function pickerDefaults(model: UseCase, predicate: string, around: readonly string[] = []): string[] {
  const signature = (model.predicates ?? []).find((p) => p.name === predicate);
  if (!signature) return [];
  const typeOf = new Map((model.objects ?? []).map((o) => [o.name, o.type]));
  const fits = (object: string | undefined, type: string) => !!object && typeOf.has(object) && isSubtype(model, typeOf.get(object)!, type);
  const near = around.flatMap((f) => parseFact(f)?.args ?? []);
  const everywhere = [
    ...(model.states ?? []).flatMap((s) => s.facts ?? []),
    ...(model.actions ?? []).flatMap((e) => [...(e.add ?? []), ...(e.delete ?? [])]),
    ...(model.problems ?? []).flatMap((p) => [...(p.initial ?? []), ...(p.goals ?? [])]),
  ].map(parseFact).find((f) => f?.predicate === predicate && f.args.length === signature.parameters.length);
  return signature.parameters.map((type, i) => {
    const local = [...near].reverse().find((o) => fits(o, type));
    if (local) return local;
    if (fits(everywhere?.args[i], type)) return everywhere!.args[i];
    return (model.objects ?? []).find((o) => isSubtype(model, o.type, type))?.name ?? '';
  });
}

// Facts already written somewhere in the use case (boxes, arrows, problems,
// fallback) that `present` lacks, offered to add again with one click: first
// those whose objects all stand among the facts `around`, then the most recently
// written. At most `limit`.
export function reusableFacts(model: UseCase, present: readonly string[], around: readonly string[] = [], limit = 16): string[] {
  const written = [
    ...(model.states ?? []).flatMap((s) => s.facts ?? []),
    ...(model.actions ?? []).flatMap((e) => [...(e.add ?? []), ...(e.delete ?? [])]),
    ...(model.problems ?? []).flatMap((p) => [...(p.initial ?? []), ...(p.goals ?? [])]),
    ...(model.fallback?.goals ?? []),
  ].map(normaliseFact).filter((f): f is string => f !== null && !f.startsWith('(not '));
  const have = new Set(present.map((f) => normaliseFact(f) ?? f));
  const recent = [...new Set([...written].reverse())].filter((f) => !have.has(f));
  const near = new Set(around.flatMap((f) => parseFact(f)?.args ?? []));
  const local = (f: string) => (parseFact(f)?.args ?? []).every((a) => near.has(a));
  return [...recent.filter(local), ...recent.filter((f) => !local(f))].slice(0, limit);
}

// A fact with its argument at `index` replaced (the box's fact list edits objects in place).
export function withArgument(fact: string, index: number, object: string): string {
  const parsed = parseFact(fact);
  if (!parsed || index < 0 || index >= parsed.args.length) return fact;
  return formatFact({ ...parsed, args: parsed.args.map((a, i) => (i === index ? object : a)) });
}

export function isSubtype(model: UseCase, type: string, ancestor: string): boolean {
  if (ancestor === 'object' || type === ancestor) return true;
  const seen = new Set<string>();
  let current: string | undefined = type;
  while (current && !seen.has(current)) {
    seen.add(current);
    if (current === ancestor) return true;
    current = (model.types ?? []).find((t) => t.name === current)?.parent;
  }
  return false;
}

// Types as a tree: [{type, depth}] in display order.
export function typeTree(model: UseCase): { name: string; depth: number }[] {
  const out: { name: string; depth: number }[] = [];
  const types = model.types ?? [];
  const visit = (parent: string | undefined, depth: number) => {
    for (const t of types) {
      const p = t.parent && t.parent !== 'object' ? t.parent : undefined;
      if (p === parent && !out.some((o) => o.name === t.name)) {
        out.push({ name: t.name, depth });
        visit(t.name, depth + 1);
      }
    }
  };
  visit(undefined, 0);
  for (const t of types) if (!out.some((o) => o.name === t.name)) out.push({ name: t.name, depth: 0 });
  return out;
}

export function slug(text: string): string {
  const s = text.toLowerCase().replace(/[^a-z0-9]+/g, '_').replace(/^_+|_+$/g, '');
  return s.length === 0 ? 'item' : /^[a-z]/.test(s) ? s : `s_${s}`;
}

export function uniqueId(base: string, taken: Iterable<string>): string {
  const set = new Set(taken);
  if (!set.has(base)) return base;
  for (let i = 2; ; i++) if (!set.has(`${base}_${i}`)) return `${base}_${i}`;
}

export function allIds(model: UseCase): string[] {
  return [...(model.states ?? []).map((s) => s.id), ...(model.actions ?? []).map((e) => e.id)];
}

// What the server compiled an arrow to (the `edges` of the check/compile/refresh
// answer, docs/api.md): the one source of truth for what an arrow shows.
export interface CompiledParameter { name: string; type: string; object: string }
export interface CompiledEdge {
  id: string;
  action: string;
  given: boolean;
  add: string[];
  delete: string[];
  numeric: string[];
  parameters: CompiledParameter[];
  kind: 'nominal' | 'handler' | 'recovery';
  compiled: boolean;
  rules: number;
  needs_rule: boolean;
}
export type CompiledEdges = ReadonlyMap<string, CompiledEdge>;

export interface EdgeChanges { add: string[]; del: string[]; numeric: string[]; pending: boolean }

export function hasExplicitChanges(edge: Edge): boolean {
  return edge.add !== undefined || edge.delete !== undefined || edge.numeric !== undefined;
}

// Changes of an edge: the explicit ones as written, else what the server
// compiled them to. The studio never guesses the default changes itself: until
// the first answer for a new arrow arrives they are `pending` (shown as "…").
export function edgeChanges(edge: Edge, compiled?: CompiledEdges): EdgeChanges {
  if (hasExplicitChanges(edge)) return { add: edge.add ?? [], del: edge.delete ?? [], numeric: edge.numeric ?? [], pending: false };
  const c = compiled?.get(edge.id);
  if (!c) return { add: [], del: [], numeric: [], pending: true };
  return { add: c.add, del: c.delete, numeric: c.numeric, pending: false };
}

// The objects an arrow's compiled parameters stand for, in the compiled order:
// "(charging_base, hall_announce)" under the action's name on the label.
export function edgeArguments(edge: Edge, compiled?: CompiledEdges): string {
  const c = compiled?.get(edge.id);
  return c && c.parameters.length > 0 ? `(${c.parameters.map((p) => p.object).join(', ')})` : '';
}

export function edgeNeedsRule(edge: Edge, compiled?: CompiledEdges): boolean {
  return compiled?.get(edge.id)?.needs_rule ?? false;
}

// The lines of an arrow's label after its heading.
export function changeLines(changes: EdgeChanges, args = ''): string[] {
  return [...(args ? [args] : []), ...changes.add.map((f) => `+ ${f}`), ...changes.del.map((f) => `− ${f}`), ...changes.numeric, ...(changes.pending ? ['…'] : [])];
}

export function compiledEdges(list: readonly CompiledEdge[] | undefined): Map<string, CompiledEdge> {
  return new Map((list ?? []).map((e) => [e.id, e]));
}

// --- edits: each returns a new model, the old one is left untouched (undo keeps it) ---

export function addState(model: UseCase, label: string, position?: Position): { model: UseCase; id: string } {
  const id = uniqueId(slug(label), allIds(model));
  const state: State = { id, label, facts: [], position: position ?? nextPosition(model) };
  return { model: { ...model, states: [...(model.states ?? []), state] }, id };
}

// A new box goes right of the last one drawn, on its row, or starts a row below
// all boxes once the row is four boxes wide, so it does not land on the boxes drawn.
function nextPosition(model: UseCase): Position {
  const placed = (model.states ?? []).filter((s) => s.position);
  const last = placed[placed.length - 1]?.position;
  if (!last) return { x: (model.states ?? []).length * 300, y: 0 };
  const left = Math.min(...placed.map((s) => s.position!.x));
  if (last.x + 300 - left < 4 * 300) return { x: last.x + 300, y: last.y };
  const bottom = Math.max(...placed.map((s) => s.position!.y + stateBoxSize(s.facts ?? []).height));
  return { x: left, y: bottom + 120 };
}

// A new box after `source`, reached by a new arrow: it starts with the source's
// facts (the next situation usually differs in one or two), so the person edits
// the differences. Returns the ids of the box and of the arrow.
export function addStateAfter(model: UseCase, source: string, position: Position, label = 'New situation'):
    { model: UseCase; id: string; edge: string } {
  const from = (model.states ?? []).find((s) => s.id === source);
  const made = addState(model, label, position);
  const withFacts = from?.facts?.length ? updateState(made.model, made.id, { facts: [...from.facts] }) : made.model;
  const edge = addEdge(withFacts, source, made.id, 'new_action');
  return { model: edge.model, id: made.id, edge: edge.id };
}

// A box or an arrow drawn on the canvas first carries an id made from its
// placeholder name (new_situation_2, new_action_at_base). Named, it takes an id
// made from its name, the arrows and options that refer to it following; any
// other id stays as it is (files and rules refer to it).
const PLACEHOLDER_STATE = /^new_situation(_\d+)?$/;
const PLACEHOLDER_EDGE = /^new_action_/;

export function renameState(model: UseCase, id: string, label: string): { model: UseCase; id: string } {
  const named = updateState(model, id, { label });
  if (!PLACEHOLDER_STATE.test(id) || !label.trim()) return { model: named, id };
  const fresh = uniqueId(slug(label), allIds(model).filter((x) => x !== id));
  return {
    id: fresh,
    model: {
      ...named,
      states: (named.states ?? []).map((s) => (s.id === id ? { ...s, id: fresh } : s)),
      actions: (named.actions ?? []).map((e) => ({ ...e, source: e.source === id ? fresh : e.source, target: e.target === id ? fresh : e.target })),
      options: named.options?.map((o) => ({ ...o, states: o.states?.map((s) => (s === id ? fresh : s)) })),
    },
  };
}

export function renameEdge(model: UseCase, id: string, name: string): { model: UseCase; id: string } {
  const named = updateEdge(model, id, { name });
  const edge = (model.actions ?? []).find((e) => e.id === id);
  if (!edge || !PLACEHOLDER_EDGE.test(id) || !name) return { model: named, id };
  const fresh = uniqueId(`${name}_${edge.source}`.slice(0, 60), allIds(model).filter((x) => x !== id));
  return {
    id: fresh,
    model: {
      ...named,
      actions: (named.actions ?? []).map((e) => (e.id === id ? { ...e, id: fresh } : e)),
      options: named.options?.map((o) => ({ ...o, actions: o.actions?.map((a) => (a === id ? fresh : a)) })),
    },
  };
}

// A selection (and what it goes on to) with the ids that were renamed replaced.
export function remapSelection<T extends { id: string; then?: T }>(selection: T | null, renamed: ReadonlyMap<string, string>): T | null {
  if (!selection) return selection;
  let depth = 0;
  const map = (s: T): T => {
    depth += 1;
    const then = s.then && depth < 8 ? map(s.then) : undefined;
    return { ...s, id: renamed.get(s.id) ?? s.id, ...(then ? { then } : {}) };
  };
  return map(selection);
}

export function updateState(model: UseCase, id: string, change: Partial<State>): UseCase {
  return { ...model, states: (model.states ?? []).map((s) => (s.id === id ? { ...s, ...change } : s)) };
}

export function removeState(model: UseCase, id: string): UseCase {
  return {
    ...model,
    states: (model.states ?? []).filter((s) => s.id !== id),
    actions: (model.actions ?? []).filter((e) => e.source !== id && e.target !== id),
    options: (model.options ?? []).map((o) => ({ ...o, states: (o.states ?? []).filter((s) => s !== id) })),
  };
}

export function addEdge(model: UseCase, source: string, target: string, name: string): { model: UseCase; id: string } {
  const action = slug(name);
  const id = uniqueId(`${action}_${source}`.slice(0, 60), allIds(model));
  const edge: Edge = { id, name: action, source, target };
  return { model: { ...model, actions: [...(model.actions ?? []), edge] }, id };
}

export function updateEdge(model: UseCase, id: string, change: Partial<Edge>): UseCase {
  return { ...model, actions: (model.actions ?? []).map((e) => (e.id === id ? { ...e, ...change } : e)) };
}

export function removeEdge(model: UseCase, id: string): UseCase {
  return {
    ...model,
    actions: (model.actions ?? []).filter((e) => e.id !== id),
    options: (model.options ?? []).map((o) => ({ ...o, actions: (o.actions ?? []).filter((a) => a !== id) })),
  };
}

export function declarePredicate(model: UseCase, signature: Signature): UseCase {
  if ((model.predicates ?? []).some((p) => p.name === signature.name)) return model;
  return { ...model, predicates: [...(model.predicates ?? []), signature] };
}

export function updateProblem(model: UseCase, name: string, change: Partial<Problem>): UseCase {
  return { ...model, problems: (model.problems ?? []).map((p) => (p.name === name ? { ...p, ...change } : p)) };
}

// Where the canvas draws each box, from the model's positions (a box without
// one gets the default grid place the canvas also uses).
export function stateRects(model: UseCase): Map<string, Rect> {
  const rects = new Map<string, Rect>();
  (model.states ?? []).forEach((s, i) => {
    const position = s.position ?? { x: (i % 4) * 260, y: Math.floor(i / 4) * 200 };
    rects.set(s.id, { ...position, ...stateBoxSize(s.facts ?? []) });
  });
  return rects;
}

// The label of each edge with its size, in model order (the placement order).
export function labelRequests(model: UseCase, planSteps: ReadonlyMap<string, number[]> = new Map(), compiled?: CompiledEdges): LabelRequest[] {
  return (model.actions ?? []).map((e) => ({ id: e.id, source: e.source, target: e.target, size: labelSize(e, compiled, planSteps.get(e.id) ?? []) }));
}

export function labelSize(edge: Edge, compiled?: CompiledEdges, steps: readonly number[] = []) {
  const heading = edge.name + (edgeNeedsRule(edge, compiled) ? ' ⚠' : '');
  return edgeLabelSize(heading, changeLines(edgeChanges(edge, compiled), edgeArguments(edge, compiled)), [], steps);
}

// Boxes and labels as the canvas draws them for this model.
export function canvasRects(model: UseCase, planSteps?: ReadonlyMap<string, number[]>, compiled?: CompiledEdges): { boxes: Map<string, Rect>; labels: Map<string, Rect> } {
  const boxes = stateRects(model);
  return { boxes, labels: placeLabels(boxes, labelRequests(model, planSteps, compiled)) };
}

// --- undo / redo ---

export interface History<T> { past: T[]; present: T; future: T[] }

export function historyOf<T>(present: T): History<T> {
  return { past: [], present, future: [] };
}

export function push<T>(history: History<T>, next: T, limit = 200): History<T> {
  if (next === history.present) return history;
  return { past: [...history.past, history.present].slice(-limit), present: next, future: [] };
}

export function undo<T>(history: History<T>): History<T> {
  if (history.past.length === 0) return history;
  const previous = history.past[history.past.length - 1];
  return { past: history.past.slice(0, -1), present: previous, future: [history.present, ...history.future] };
}

export function redo<T>(history: History<T>): History<T> {
  if (history.future.length === 0) return history;
  const [next, ...rest] = history.future;
  return { past: [...history.past, history.present], present: next, future: rest };
}

// The element a diagnostic concerns: a state, an edge, or nothing on the canvas.
export function elementKind(model: UseCase, element: string): 'state' | 'edge' | null {
  if ((model.states ?? []).some((s) => s.id === element)) return 'state';
  if ((model.actions ?? []).some((e) => e.id === element)) return 'edge';
  return null;
}

// The option colour of each state and edge (the first option listing it wins).
export function optionColours(model: UseCase): Map<string, string> {
  const colours = new Map<string, string>();
  (model.options ?? []).forEach((o, i) => {
    const colour = o.colour ?? OPTION_PALETTE[i % OPTION_PALETTE.length];
    for (const s of o.states ?? []) if (!colours.has(s)) colours.set(s, colour);
    for (const a of o.actions ?? []) if (!colours.has(a)) colours.set(a, colour);
  });
  return colours;
}

// --- options (coloured groups of boxes and arrows) ---

export const OPTION_PALETTE = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b'];

// A new option, named uniquely, with the next colour of the palette, holding `element` if given.
export function addOption(model: UseCase, name: string, element?: { kind: 'state' | 'edge'; id: string }): { model: UseCase; name: string } {
  const options = model.options ?? [];
  const unique = uniqueOptionName(options, name.trim() || 'option');
  const option: OptionGroup = { name: unique, colour: OPTION_PALETTE[options.length % OPTION_PALETTE.length], states: [], actions: [] };
  const made = { model: { ...model, options: [...options, option] }, name: unique };
  return element ? { ...made, model: setInOption(made.model, unique, element, true) } : made;
}

function uniqueOptionName(options: readonly OptionGroup[], base: string): string {
  const taken = new Set(options.map((o) => o.name));
  if (!taken.has(base)) return base;
  for (let i = 2; ; i++) if (!taken.has(`${base} ${i}`)) return `${base} ${i}`;
}

// Renames (refused when the name is empty or taken: the model is returned unchanged) or recolours an option.
export function updateOption(model: UseCase, name: string, change: { name?: string; colour?: string; description?: string }): UseCase {
  const options = model.options ?? [];
  if (change.name !== undefined) {
    const next = change.name.trim();
    if (!next || (next !== name && options.some((o) => o.name === next))) return model;
    change = { ...change, name: next };
  }
  return { ...model, options: options.map((o) => (o.name === name ? { ...o, ...change } : o)) };
}

export function removeOption(model: UseCase, name: string): UseCase {
  return { ...model, options: (model.options ?? []).filter((o) => o.name !== name) };
}

// Puts a box or an arrow in an option, or takes it out.
export function setInOption(model: UseCase, name: string, element: { kind: 'state' | 'edge'; id: string }, member: boolean): UseCase {
  const key = element.kind === 'state' ? 'states' : 'actions';
  return {
    ...model,
    options: (model.options ?? []).map((o) => {
      if (o.name !== name) return o;
      const list = (o[key] ?? []).filter((x) => x !== element.id);
      return { ...o, [key]: member ? [...list, element.id] : list };
    }),
  };
}

// --- plain words ---

// A predicate's reading: its description when that holds placeholders such as
// "the robot is at {point}" ({1}, {2} by place work too), else its name in words.
export function readingTemplate(signature: Signature): string | null {
  return signature.description && /\{[a-z0-9_-]+\}/i.test(signature.description) ? signature.description : null;
}

// "(robot_at hall_announce)" -> "the robot is at hall announce"; the PDDL text when it does not read.
export function factWords(model: UseCase, text: string): string {
  const fact = parseFact(text);
  if (!fact) return text;
  const signature = (model.predicates ?? []).find((p) => p.name === fact.predicate);
  const words = (w: string) => w.replace(/_/g, ' ');
  let out: string;
  const template = signature ? readingTemplate(signature) : null;
  if (template && signature) {
    const used = new Map<string, number>();
    out = template.replace(/\{([a-z0-9_-]+)\}/gi, (whole, key: string) => {
      if (/^\d+$/.test(key)) return fact.args[Number(key) - 1] !== undefined ? words(fact.args[Number(key) - 1]) : whole;
      // The n-th {type} takes the n-th argument of that type.
      const n = used.get(key) ?? 0;
      used.set(key, n + 1);
      const positions = signature.parameters.map((p, i) => (p === key ? i : -1)).filter((i) => i >= 0);
      const at = positions[n];
      return at !== undefined && fact.args[at] !== undefined ? words(fact.args[at]) : whole;
    });
  } else {
    out = [words(fact.predicate), ...fact.args.map(words)].join(' ');
  }
  return fact.negated ? `not: ${out}` : out;
}

// --- facts typed in words ---

// The words of a name: robot_at -> robot, at.
function nameWords(name: string): string[] {
  return name.split(/[_\s-]+/).filter((w) => w.length > 0);
}

// What was typed, as words: "Robot at hall_c" -> robot, at, hall, c. Null when it is PDDL ("(robot_at …"):
// that keeps the completion of factSuggestions.
export function typedWords(text: string): string[] | null {
  if (/^\s*\(/.test(text)) return null;
  const words = text.toLowerCase().split(/[\s_,]+/).filter((w) => w.length > 0);
  return words.length > 0 && words.every((w) => /^[a-z0-9-]+$/.test(w)) ? words : null;
}

// Each typed word starts a word of the fact, in order, the first one a word of the predicate.
function wordsMatch(typed: readonly string[], predicate: string, args: readonly string[]): boolean {
  const own = nameWords(predicate);
  const words = [...own, ...args.flatMap(nameWords)];
  if (!typed[0] || !own.some((w) => w.startsWith(typed[0]))) return false;
  let at = 0;
  for (const t of typed) {
    while (at < words.length && !words[at].startsWith(t)) at++;
    if (at === words.length) return false;
    at++;
  }
  return true;
}

// Every fact of a predicate over the objects that fit, at most `limit`.
function groundFacts(model: UseCase, signature: Signature, limit: number): string[][] {
  const fitting = signature.parameters.map((t) => (model.objects ?? []).filter((o) => isSubtype(model, o.type, t)).map((o) => o.name));
  let out: string[][] = [[]];
  for (const choices of fitting) {
    out = out.flatMap((prefix) => choices.map((c) => [...prefix, c])).slice(0, limit);
  }
  return out;
}

// The facts that match words typed ("robot at hall" -> (robot_at hall_announce), (robot_at hall_call)),
// best first: the one a picker would start with (the objects around), then facts written elsewhere,
// then the rest; none that `present` holds already. At most `limit`.
export function factsMatching(model: UseCase, text: string, around: readonly string[] = [], present: readonly string[] = [], limit = 8): string[] {
  const typed = typedWords(text);
  if (!typed) return [];
  const have = new Set(present.map((f) => normaliseFact(f) ?? f));
  const first: string[] = [];
  const rest: string[] = [];
  for (const p of model.predicates ?? []) {
    const defaults = pickerDefaults(model, p.name, around).join(' ');
    for (const args of groundFacts(model, p, 500)) {
      if (!wordsMatch(typed, p.name, args)) continue;
      const fact = formatFact({ predicate: p.name, args, negated: false });
      if (have.has(fact)) continue;
      (args.join(' ') === defaults ? first : rest).push(fact);
    }
  }
  const written = new Set(reusableFacts(model, present, around, 1000));
  return [...first, ...rest.filter((f) => written.has(f)), ...rest.filter((f) => !written.has(f))].slice(0, limit);
}

// A fact typed in words over a predicate not declared yet: the objects are read
// from the end ("in hall patient01 hall announce" -> in_hall, patient01, hall_announce,
// the longest object name first), the words before them name the predicate.
// Null when the words hold no new predicate name.
export function newFactFromWords(model: UseCase, text: string): { fact: string; signature: Signature } | null {
  const typed = typedWords(text);
  if (!typed) return null;
  const objects = new Map((model.objects ?? []).map((o) => [o.name, o.type]));
  const args: string[] = [];
  let end = typed.length;
  while (end > 1) {
    let found = 0;
    for (let start = 1; start < end; start++) {
      if (objects.has(typed.slice(start, end).join('_'))) { found = start; break; }
    }
    if (!found) break;
    args.unshift(typed.slice(found, end).join('_'));
    end = found;
  }
  const name = typed.slice(0, end).join('_');
  if (!/^[a-z][a-z0-9_-]*$/.test(name) || (model.predicates ?? []).some((p) => p.name === name)) return null;
  return { fact: formatFact({ predicate: name, args, negated: false }), signature: { name, parameters: args.map((a) => objects.get(a)!) } };
}

// A declared predicate that `signature` looks like a typo of, or null: the same
// argument types and a name it starts or within two edits of it (in_call(patient)
// is not a typo of in_hall(patient, point)).
export function closePredicate(model: UseCase, signature: Signature): string | null {
  const name = signature.name;
  const same = (p: Signature) => p.parameters.length === signature.parameters.length && p.parameters.every((t, i) => t === signature.parameters[i]);
  const distance = (a: string, b: string) => {
    let row = Array.from({ length: b.length + 1 }, (_, i) => i);
    for (let i = 1; i <= a.length; i++) {
      const next = [i];
      for (let j = 1; j <= b.length; j++) next.push(Math.min(row[j] + 1, next[j - 1] + 1, row[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1)));
      row = next;
    }
    return row[b.length];
  };
  return (model.predicates ?? []).find((p) => same(p) && (p.name.startsWith(name) || distance(p.name, name) <= 2))?.name ?? null;
}

// --- declarations in one typed entry ---

const DECLARED_NAME = /^[a-z][a-z0-9_-]*$/;

// A predicate (or function) declared in one entry: "robot_at(point, point)", or in words,
// "robot at point": the last words that are types are its argument types, the words
// before them its name. Types written in parentheses that do not exist yet are new
// (`types`), to be declared with it. Null when no name can be read.
export function readSignature(text: string, types: readonly string[]): { signature: Signature; types: string[] } | null {
  const t = text.trim().toLowerCase();
  const call = /^([^()]+)\(([^()]*)\)$/.exec(t);
  if (call) {
    const name = call[1].trim().split(/\s+/).join('_');
    const parameters = call[2].split(/[\s,]+/).filter((p) => p.length > 0);
    if (!DECLARED_NAME.test(name) || !parameters.every((p) => DECLARED_NAME.test(p))) return null;
    return { signature: { name, parameters }, types: [...new Set(parameters.filter((p) => !types.includes(p) && p !== 'object'))] };
  }
  const words = t.split(/[\s,]+/).filter((w) => w.length > 0);
  let end = words.length;
  while (end > 1 && types.includes(words[end - 1])) end--;
  const name = words.slice(0, end).join('_');
  return DECLARED_NAME.test(name) ? { signature: { name, parameters: words.slice(end) }, types: [] } : null;
}

// An object declared in one entry: "patient01: patient" (a type that does not exist yet is new),
// or in words, "hall call" or "patient01 patient" (a last word that is a type is the object's
// type, else `fallback`). Null when no name or no type can be read.
export function readObject(text: string, types: readonly string[], fallback: string | undefined): { name: string; type: string; newType: boolean } | null {
  const t = text.trim().toLowerCase();
  const typed = /^(.+?)\s*:\s*([a-z][a-z0-9_-]*)$/.exec(t);
  const words = (typed ? typed[1] : t).split(/\s+/).filter((w) => w.length > 0);
  let type = typed?.[2];
  if (!type && words.length > 1 && types.includes(words[words.length - 1])) type = words.pop();
  type = type ?? fallback;
  const name = words.join('_');
  if (!type || !DECLARED_NAME.test(name)) return null;
  return { name, type, newType: !types.includes(type) };
}

// Predicates that something from outside must make true: held in a box that no
// arrow enters, and made true by no arrow (a target's fact or an explicit
// addition) nor by the start of a problem. The studio offers them as
// interruptions (a cancelled call); those that are events already are left out.
export function interruptionCandidates(model: UseCase): string[] {
  const states = model.states ?? [];
  const entered = new Set((model.actions ?? []).map((e) => e.target));
  const predicateOf = (f: string) => { const fact = parseFact(f); return fact && !fact.negated ? fact.predicate : null; };
  const made = new Set([
    ...(model.actions ?? []).flatMap((e) => [...(e.add ?? []), ...(states.find((s) => s.id === e.target)?.facts ?? [])]),
    ...(model.problems ?? []).flatMap((p) => p.initial ?? []),
  ].map(predicateOf));
  const events = new Set((model.events ?? []).map((e) => e.predicate));
  const out: string[] = [];
  for (const s of states) {
    if (entered.has(s.id)) continue;
    for (const p of (s.facts ?? []).map(predicateOf)) if (p && !made.has(p) && !events.has(p) && !out.includes(p)) out.push(p);
  }
  return out;
}
