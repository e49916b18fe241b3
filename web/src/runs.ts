// What a run looks like at one moment: a pure fold of its trace events
// (docs/executor.md, "The trace") into the timeline, the plan drawn on the
// canvas, the current action's arrow and the box the belief matches. Live
// runs, replays and seeking all go through runView(events, count, context):
// the view at event `count` is the fold of the first `count` events. No React,
// no fetch: tested by Vitest (runs.test.ts) against real traces.
import { parseCsv } from './api';
import { normaliseFact, type UseCase } from './model';

export interface TraceEvent {
  seq: number;
  t_ms: number;
  event: string;
  message?: string;
  action?: string;
  step?: number;
  command_id?: string;
  command?: string;
  plan?: string[];
  added?: string[];
  deleted?: string[];
  values?: Record<string, unknown> | string[];
  overruled?: string[];
  variable?: string;
  value?: string;
  reason?: string;
  source?: string;
}

export interface RunSummary {
  id: number | string;
  usecase: string;
  problem: string;
  robot: string;
  started: string;
  duration_s: number | null;
  status: string;
  replans: number;
  alerts: number;
  live: boolean;
  origin?: string;
}

// ---------------------------------------------------------------------------
// Plan steps -> arrows of the drawing, from the compiled manifest (manifest.json,
// docs/compiler.md): the edge whose binding equals the step's arguments, else the
// action's first edge (the same rule as the server's plan route); generated
// actions (checkpoint recovery, handlers without an arrow) have none.
export interface EdgeBinding { edge: string; source: string; target: string; arguments: string[] }
export type EdgeIndex = ReadonlyMap<string, EdgeBinding[]>;

export function edgeIndex(manifestText: string | null | undefined): EdgeIndex {
  const index = new Map<string, EdgeBinding[]>();
  if (!manifestText) return index;
  let manifest: { actions?: { action?: string; edges?: EdgeBinding[] }[] };
  try {
    manifest = JSON.parse(manifestText);
  } catch {
    return index;  // no manifest, no arrows: the timeline still shows everything
  }
  for (const a of manifest.actions ?? []) {
    if (typeof a.action !== 'string' || !Array.isArray(a.edges)) continue;
    index.set(a.action.toLowerCase(), a.edges.filter((e) => typeof e?.edge === 'string')
      .map((e) => ({ edge: e.edge, source: e.source, target: e.target, arguments: (e.arguments ?? []).map((x) => String(x).toLowerCase()) })));
  }
  return index;
}

// "(move hall_call charging_base)" -> {name: "move", args: [...]}; null if not an action.
export function groundAction(text: string): { name: string; args: string[] } | null {
  const m = /^\s*\(\s*([^()\s]+)((?:\s+[^()\s]+)*)\s*\)\s*$/.exec(text);
  if (!m) return null;
  return { name: m[1].toLowerCase(), args: m[2].trim() ? m[2].trim().split(/\s+/).map((a) => a.toLowerCase()) : [] };
}

export function edgeFor(index: EdgeIndex, action: string): EdgeBinding | null {
  const ground = groundAction(action);
  if (!ground) return null;
  const edges = index.get(ground.name);
  if (!edges || edges.length === 0) return null;
  return edges.find((e) => e.arguments.length === ground.args.length && e.arguments.every((a, i) => a === ground.args[i])) ?? edges[0];
}

// ---------------------------------------------------------------------------
// The timeline.
export type EntryKind =
  | 'run' | 'plan' | 'replan' | 'no-plan' | 'fallback' | 'action' | 'command' | 'variable' | 'facts' | 'divergence'
  | 'checkpoint' | 'alert' | 'robot' | 'warning' | 'stop' | 'goal' | 'finished';

export type CommandStatus = 'sent' | 'running' | 'done' | 'failed' | 'timeout' | 'cancelled';

export interface TimelineEntry {
  seq: number;
  t_ms: number;
  kind: EntryKind;
  text: string;
  status?: CommandStatus | 'started' | 'failed';
  command_id?: string;
  plan?: string[];
  added?: string[];
  deleted?: string[];
  overruled?: string[];
  reason?: string;
}

export interface RunContext {
  edges: EdgeIndex;
  model: UseCase | null;
  problem: string;
}

export interface RunView {
  count: number;          // events folded
  seq: number;            // seq of the last one (0 before any)
  t_ms: number;
  status: string;         // 'running' until run_finished says otherwise
  finished: boolean;
  plan: string[];         // the plan being followed (each new one replaces the old)
  plans: number;          // plans so far (1 + replans, fallback plans included)
  replans: number;
  alerts: number;
  divergences: number;
  step: number | null;    // index in `plan` of the running action
  action: string | null;  // the running action
  lastDone: string | null;
  belief: string[];       // sorted facts
  variables: Record<string, string>;
  timeline: TimelineEntry[];
  // For the canvas:
  planSteps: Map<string, number[]>;  // edge -> step numbers of the current plan
  plannedStates: Set<string>;
  currentEdge: string | null;
  currentState: string | null;
}

const NOTABLE: ReadonlySet<EntryKind> = new Set(['divergence', 'replan', 'checkpoint', 'fallback', 'no-plan', 'alert']);
export const isNotable = (entry: TimelineEntry) => NOTABLE.has(entry.kind);

function initialBelief(context: RunContext): Set<string> {
  const problem = context.model?.problems?.find((p) => p.name === context.problem) ?? context.model?.problems?.[0];
  const belief = new Set<string>();
  for (const f of problem?.initial ?? []) {
    const n = normaliseFact(f);
    if (n && !n.startsWith('(not ')) belief.add(n);
  }
  return belief;
}

function holds(belief: ReadonlySet<string>, fact: string): boolean {
  const n = normaliseFact(fact);
  if (!n) return false;
  const not = /^\(not (\(.*\))\)$/.exec(n);
  return not ? !belief.has(not[1]) : belief.has(n);
}

// The box the belief is in: the first of `preferred` (the running action's source,
// the next step's source, the last action's target) whose facts hold; else the most specific box whose facts
// all hold (a box with no facts matches nothing).
export function matchingState(model: UseCase | null, belief: ReadonlySet<string>, preferred: (string | null)[]): string | null {
  const states = model?.states ?? [];
  const matches = (id: string | null) => {
    const s = id ? states.find((x) => x.id === id) : undefined;
    return !!s && (s.facts ?? []).length > 0 && (s.facts ?? []).every((f) => holds(belief, f));
  };
  for (const id of preferred) if (matches(id)) return id;
  let best: string | null = null;
  let bestSize = 0;
  for (const s of states) {
    const size = (s.facts ?? []).length;
    if (size > bestSize && matches(s.id)) { best = s.id; bestSize = size; }
  }
  return best;
}

function normalisedAll(facts: string[] | undefined): string[] {
  return (facts ?? []).map((f) => normaliseFact(f) ?? f);
}

export function runView(events: readonly TraceEvent[], count: number, context: RunContext): RunView {
  const n = Math.max(0, Math.min(count, events.length));
  const belief = initialBelief(context);
  const variables: Record<string, string> = {};
  const timeline: TimelineEntry[] = [];
  const commands = new Map<string, TimelineEntry>();
  let plan: string[] = [];
  let plans = 0;
  let replans = 0;
  let alerts = 0;
  let divergences = 0;
  let step: number | null = null;
  let next = 0;  // the plan step to run next
  let action: string | null = null;
  let lastDone: string | null = null;
  let status = 'running';
  let finished = false;
  const add = (e: TraceEvent, kind: EntryKind, extra: Partial<TimelineEntry> = {}) => {
    const entry: TimelineEntry = { seq: e.seq, t_ms: e.t_ms, kind, text: e.message ?? e.event, ...extra };
    timeline.push(entry);
    return entry;
  };
  const commandResult = (e: TraceEvent, result: CommandStatus) => {
    const entry = e.command_id ? commands.get(e.command_id) : undefined;
    if (!entry) { add(e, 'command', { status: result, command_id: e.command_id, reason: e.reason }); return; }
    // A cancelled command's confirmation ("failed: stopped") keeps it shown as cancelled.
    if (!(entry.status === 'cancelled' && result === 'failed')) entry.status = result;
    if (e.reason) entry.reason = e.reason;
    else if (result !== 'done' && e.message && e.message !== entry.text) entry.reason = e.message;
  };
  for (let i = 0; i < n; i++) {
    const e = events[i];
    switch (e.event) {
      case 'run_started': add(e, 'run'); break;
      case 'plan': case 'replan':
        plan = [...(e.plan ?? [])];
        plans += 1;
        if (e.event === 'replan') replans += 1;
        step = null;
        next = 0;
        action = null;
        add(e, e.event, { plan });
        break;
      case 'no_plan': add(e, 'no-plan', { reason: e.reason }); break;
      case 'fallback': add(e, 'fallback', { reason: e.reason }); break;
      case 'checkpoint_recovery': add(e, 'checkpoint'); break;
      case 'action_started':
        step = e.step ?? null;
        action = e.action ?? null;
        add(e, 'action', { status: 'started' });
        break;
      case 'action_done':
        lastDone = e.action ?? action;
        next = (e.step ?? step ?? next) + 1;
        action = null;
        step = null;
        add(e, 'action', { status: 'done' as CommandStatus });
        break;
      case 'action_failed':
        action = null;
        step = null;
        add(e, 'action', { status: 'failed', reason: e.reason });
        break;
      case 'command_sent': {
        const entry = add(e, 'command', { text: e.command ?? e.message ?? '', status: 'sent', command_id: e.command_id });
        if (e.command_id) commands.set(e.command_id, entry);
        break;
      }
      case 'command_accepted': {
        const entry = e.command_id ? commands.get(e.command_id) : undefined;
        if (entry && entry.status === 'sent') entry.status = 'running';
        break;
      }
      case 'command_done': commandResult(e, 'done'); break;
      case 'command_failed': commandResult(e, 'failed'); break;
      case 'command_timeout': commandResult(e, 'timeout'); break;
      case 'command_cancelled': commandResult(e, 'cancelled'); break;
      case 'variable_update':
        if (e.variable !== undefined) variables[e.variable] = e.value ?? '';
        add(e, 'variable');
        break;
      case 'facts_changed': {
        const added = normalisedAll(e.added);
        const deleted = normalisedAll(e.deleted);
        for (const f of deleted) belief.delete(f);
        for (const f of added) belief.add(f);
        // The facts show by themselves (coloured); the text says where they came from.
        const text = e.source === 'observation' ? `observed${e.variable ? ` (${e.variable})` : ''}` : e.source === 'action' ? 'effects' : e.message ?? 'facts';
        add(e, 'facts', { text, added, deleted, overruled: e.overruled });
        break;
      }
      case 'divergence':
        divergences += 1;
        add(e, 'divergence', { added: normalisedAll(e.added), deleted: normalisedAll(e.deleted), reason: e.reason });
        break;
      case 'alert': alerts += 1; add(e, 'alert', { reason: e.reason }); break;
      case 'robot_status': add(e, 'robot'); break;
      case 'warning': case 'malformed_message': add(e, 'warning'); break;
      case 'stop_requested': add(e, 'stop'); break;
      case 'goal_reached': add(e, 'goal'); break;
      case 'run_finished':
        status = e.value ?? 'finished';
        finished = true;
        action = null;
        step = null;
        add(e, 'finished', { reason: e.reason });
        break;
      default: add(e, 'warning');  // an event this studio does not know yet is still shown
    }
  }
  const planSteps = new Map<string, number[]>();
  const plannedStates = new Set<string>();
  plan.forEach((a, index) => {
    const b = edgeFor(context.edges, a);
    if (!b) return;
    planSteps.set(b.edge, [...(planSteps.get(b.edge) ?? []), index]);
    plannedStates.add(b.source);
    plannedStates.add(b.target);
  });
  const running = action ? edgeFor(context.edges, action) : null;
  const done = lastDone ? edgeFor(context.edges, lastDone) : null;
  const upcoming = !finished && next < plan.length ? edgeFor(context.edges, plan[next]) : null;
  const last = n > 0 ? events[n - 1] : null;
  return {
    count: n, seq: last?.seq ?? 0, t_ms: last?.t_ms ?? 0, status, finished, plan, plans, replans, alerts, divergences, step, action,
    lastDone, belief: [...belief].sort(), variables, timeline, planSteps, plannedStates,
    currentEdge: running?.edge ?? null,
    currentState: matchingState(context.model, belief, running ? [running.source] : [upcoming?.source ?? null, done?.target ?? null]),
  };
}

// The event count at which an entry is shown (for seeking to a timeline entry).
export function countAtSeq(events: readonly TraceEvent[], seq: number): number {
  let lo = 0;
  let hi = events.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (events[mid].seq <= seq) lo = mid + 1; else hi = mid;
  }
  return lo;
}

// Events arrive over SSE and in the first GET; a reconnect may repeat some. Keeps
// them ordered by seq, each once.
export function mergeEvents(have: readonly TraceEvent[], incoming: readonly TraceEvent[]): TraceEvent[] {
  if (incoming.length === 0) return have as TraceEvent[];
  const lastSeq = have.length ? have[have.length - 1].seq : -Infinity;
  if (incoming.every((e, i) => e.seq > lastSeq && (i === 0 || e.seq > incoming[i - 1].seq))) return [...have, ...incoming];
  const bySeq = new Map<number, TraceEvent>();
  for (const e of have) bySeq.set(e.seq, e);
  for (const e of incoming) if (!bySeq.has(e.seq)) bySeq.set(e.seq, e);
  return [...bySeq.values()].sort((a, b) => a.seq - b.seq);
}

// A JSON-lines trace (the CLI's --trace file, the export) -> events; bad lines are skipped.
export function parseTrace(text: string): TraceEvent[] {
  const out: TraceEvent[] = [];
  for (const line of text.split('\n')) {
    if (!line.trim()) continue;
    try {
      const e = JSON.parse(line);
      if (e && typeof e.seq === 'number' && typeof e.event === 'string') out.push(e);
    } catch {
      /* a torn last line of a killed run: skipped */
    }
  }
  return out;
}

// ---------------------------------------------------------------------------
// Variables.csv -> injection controls.
export type VariableType =
  | { kind: 'bool' } | { kind: 'int' } | { kind: 'float' } | { kind: 'string' } | { kind: 'enum'; values: string[] };
export interface Variable { name: string; type: VariableType; description: string; report: 'level' | 'event' }

export function variableType(text: string): VariableType {
  const t = text.trim();
  const e = /^enum\s*\((.*)\)$/i.exec(t);
  if (e) return { kind: 'enum', values: e[1].split('|').map((v) => v.trim()).filter((v) => v.length > 0) };
  const lower = t.toLowerCase();
  if (lower === 'bool' || lower === 'boolean') return { kind: 'bool' };
  if (lower === 'int' || lower === 'integer') return { kind: 'int' };
  if (['float', 'real', 'double', 'number'].includes(lower)) return { kind: 'float' };
  return { kind: 'string' };
}

export function parseVariables(csv: string): Variable[] {
  const rows = parseCsv(csv);
  if (rows.length === 0) return [];
  const header = rows[0].map((h) => h.trim().toLowerCase());
  const col = (name: string) => header.indexOf(name);
  const [nameCol, typeCol, descCol, reportCol] = [col('name'), col('type'), col('description'), col('report')];
  if (nameCol < 0 || typeCol < 0) return [];
  return rows.slice(1).filter((r) => (r[nameCol] ?? '').trim()).map((r) => ({
    name: r[nameCol].trim(),
    type: variableType(r[typeCol] ?? ''),
    description: descCol >= 0 ? (r[descCol] ?? '').trim() : '',
    report: reportCol >= 0 && (r[reportCol] ?? '').trim().toLowerCase() === 'event' ? 'event' : 'level',
  }));
}

// Whether a typed value fits the variable's type, as the server checks it; the
// message says what was expected.
export function checkValue(type: VariableType, value: string): string | null {
  switch (type.kind) {
    case 'bool': return /^(true|false)$/i.test(value) ? null : 'expected true or false';
    case 'int': return /^[+-]?\d+$/.test(value.trim()) ? null : 'expected a whole number, e.g. 42';
    case 'float': return value.trim() !== '' && Number.isFinite(Number(value)) ? null : 'expected a number, e.g. 0.5';
    case 'enum': return type.values.includes(value) ? null : `expected one of ${type.values.join(', ')}`;
    default: return null;
  }
}

export function formatClock(ms: number): string {
  const s = Math.max(0, ms) / 1000;
  const m = Math.floor(s / 60);
  return `${m > 0 ? `${m}:` : ''}${(s - m * 60).toFixed(1).padStart(m > 0 ? 4 : 1, '0')}s`;
}

export function formatDuration(seconds: number | null | undefined): string {
  if (seconds === null || seconds === undefined || !Number.isFinite(seconds)) return '—';
  if (seconds < 60) return `${seconds.toFixed(1)} s`;
  const m = Math.floor(seconds / 60);
  return `${m} min ${Math.round(seconds - m * 60)} s`;
}

// Where the studio is, as far as runs go: `#/runs` (the runs page),
// `#/usecase/ID/run` (simulate it), `#/usecase/ID/run/RUN` (a run on its canvas);
// `#/runs/RUN` shows a run whose use case is not in the project (a bundle run by the CLI) without a canvas.
export type RunRoute = { page: 'runs'; run: string | null } | { page: 'usecase'; running: boolean; run: string | null } | { page: 'other' };
export function runRoute(hash: string): RunRoute {
  const runs = /^#\/runs(?:\/([A-Za-z0-9_-]+))?\/?$/.exec(hash);
  if (runs) return { page: 'runs', run: runs[1] ?? null };
  const m = /^#\/usecase\/[A-Za-z0-9_-]+(\/run(?:\/([A-Za-z0-9_-]+))?)?\/?$/.exec(hash);
  if (!m) return { page: 'other' };
  return { page: 'usecase', running: m[1] !== undefined, run: m[2] ?? null };
}
