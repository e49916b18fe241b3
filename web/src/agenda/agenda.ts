// The agenda's pure part (no React, no fetch; tested by agenda.test.ts): the
// service's answers and events (docs/api.md, "Service") folded into what the
// page shows per robot, the booking form's fields from a problem's declared
// parameters (docs/usecase-format.md), the request a booking sends, the day's
// schedule, and the run of the history that shows a mission live.
import type { UseCase } from '../model';

export type MissionState =
  | 'queued' | 'running' | 'suspended' | 'paused' | 'done' | 'fallback' | 'failed' | 'cancelled' | 'missed' | 'abandoned'
  | 'interrupted';

export interface MissionRequest {
  usecase: string;
  problem?: string;
  parameters?: Record<string, string>;
  objects?: string[];
  init?: string[];
  goals?: string[];
  priority?: number | null;
  earliest_start?: string | null;
  deadline?: string | null;
  requester?: string;
  robot?: string;
  label?: string;
}

export interface Mission {
  id: number;
  request: MissionRequest;
  priority: number;
  state: MissionState;
  robot: string;
  label: string;
  accepted_at: string;
  started_at: string | null;
  finished_at: string | null;
  estimate_s: number;
  runs: number;
  outcome: string;
  pause_requested?: boolean;
  schedule_entry?: string;
  idle?: boolean;
}

export interface RobotStatusJson {
  name: string;
  link: string;
  online: boolean;
  running: number | null;
  queue: number[];
  variables?: Record<string, string>;
}
export interface ServiceStatus { now: string; robots: RobotStatusJson[]; missions: Record<string, number> }
export interface ServiceEvent { seq: number; at: string; event: string; message: string; mission?: number; robot?: string }

export const FINAL_STATES: ReadonlySet<MissionState> = new Set(['done', 'fallback', 'failed', 'cancelled', 'missed', 'abandoned']);
export const isFinal = (state: MissionState) => FINAL_STATES.has(state);
export const WAITING_STATES: ReadonlySet<MissionState> = new Set(['queued', 'suspended', 'paused', 'interrupted']);

export const STATE_TEXT: Record<MissionState, string> = {
  queued: 'queued', running: 'running', suspended: 'waits to go on', paused: 'paused', done: 'done', fallback: 'ended in its fallback',
  failed: 'failed', cancelled: 'cancelled', missed: 'missed its deadline', abandoned: 'abandoned', interrupted: 'interrupted',
};

// ---------------------------------------------------------------------------
// Per robot: what runs, what waits (in the service's order), and missions any robot may take.
export interface RobotBoard {
  name: string;
  link: string;
  online: boolean;
  running: Mission | null;
  queue: Mission[];
}
export interface Boards { robots: RobotBoard[]; unassigned: Mission[]; finished: Mission[] }

const byStart = (a: Mission, b: Mission) =>
  b.priority - a.priority || (a.request.earliest_start ?? a.accepted_at).localeCompare(b.request.earliest_start ?? b.accepted_at) || a.id - b.id;

export function boards(status: ServiceStatus | null, missions: readonly Mission[]): Boards {
  const byId = new Map(missions.map((m) => [m.id, m]));
  const placed = new Set<number>();
  const robots: RobotBoard[] = (status?.robots ?? []).map((r) => {
    const running = r.running !== null ? byId.get(r.running) ?? null : null;
    if (running) placed.add(running.id);
    // The service's queue order first; missions it has not listed yet (just accepted) after, by priority.
    const queue: Mission[] = [];
    for (const id of r.queue) {
      const m = byId.get(id);
      if (m && !isFinal(m.state) && m.id !== running?.id && !placed.has(m.id)) { queue.push(m); placed.add(m.id); }
    }
    const extra = missions.filter((m) => m.robot === r.name && WAITING_STATES.has(m.state) && !placed.has(m.id)).sort(byStart);
    for (const m of extra) placed.add(m.id);
    return { name: r.name, link: r.link, online: r.online, running, queue: [...queue, ...extra] };
  });
  const unassigned = missions.filter((m) => !placed.has(m.id) && !isFinal(m.state) && m.state !== 'running').sort(byStart);
  const finished = missions.filter((m) => isFinal(m.state))
    .sort((a, b) => (b.finished_at ?? '').localeCompare(a.finished_at ?? '') || b.id - a.id);
  return { robots, unassigned, finished };
}

// What an event says about its mission's state at once (the page reads the
// mission again to be exact); null when it does not change it.
export function stateAfter(event: ServiceEvent): MissionState | null {
  switch (event.event) {
    case 'accepted': return 'queued';
    case 'started': case 'resumed': return 'running';
    case 'preempted': return 'suspended';
    case 'paused': return 'paused';
    case 'cancelled': return 'cancelled';
    case 'missed': return 'missed';
    case 'interrupted': return 'interrupted';
    default: return null;
  }
}

export function applyEvent(missions: readonly Mission[], event: ServiceEvent): Mission[] {
  const state = stateAfter(event);
  if (state === null || event.mission === undefined) return missions as Mission[];
  return missions.map((m) => (m.id === event.mission ? { ...m, state, robot: event.robot ?? m.robot } : m));
}

// The missions whose record an event may have changed (the page reads them again).
export function touched(events: readonly ServiceEvent[]): number[] {
  return [...new Set(events.filter((e) => e.mission !== undefined && e.mission > 0).map((e) => e.mission as number))];
}

// The event log: ordered by seq, each once, the newest `keep`.
export function mergeServiceEvents(have: readonly ServiceEvent[], incoming: readonly ServiceEvent[], keep = 200): ServiceEvent[] {
  const bySeq = new Map<number, ServiceEvent>();
  for (const e of have) bySeq.set(e.seq, e);
  for (const e of incoming) bySeq.set(e.seq, e);
  return [...bySeq.values()].sort((a, b) => a.seq - b.seq).slice(-keep);
}

// ---------------------------------------------------------------------------
// Booking: one typed field per declared parameter of the problem.
export interface ParameterField {
  name: string;
  type: string;          // the declared object's type
  value: string;         // the default, else ''
  required: boolean;     // no default: the service refuses the mission without it
  description: string;
  choices: string[];     // the use case's objects of that type (suggestions; a new name is fine)
}

export function parameterFields(model: UseCase | null, problem?: string): ParameterField[] {
  const p = model?.problems?.find((x) => x.name === problem) ?? model?.problems?.[0];
  const declared = p?.parameters ?? [];
  const objects = model?.objects ?? [];
  return declared.filter((d) => d.name && d.object).map((d) => {
    const type = objects.find((o) => o.name === d.object)?.type ?? 'object';
    return {
      name: String(d.name), type, value: d.default ? String(d.default) : '', required: !d.default,
      description: d.description ?? '', choices: objects.filter((o) => o.type === type).map((o) => o.name),
    };
  });
}

// "YYYY-MM-DD" of a Date in its local time.
export function localDate(at: Date): string {
  const pad = (n: number) => String(n).padStart(2, '0');
  return `${at.getFullYear()}-${pad(at.getMonth() + 1)}-${pad(at.getDate())}`;
}

// "2026-12-17" + "16:00" at a zone `offsetMinutes` east of UTC -> "2026-12-17T16:00:00+01:00"; null if unreadable.
export function isoAt(date: string, time: string, offsetMinutes: number): string | null {
  if (!/^\d{4}-\d{2}-\d{2}$/.test(date)) return null;
  const t = /^(\d{1,2}):(\d{2})$/.exec(time.trim());
  if (!t || Number(t[1]) > 23 || Number(t[2]) > 59) return null;
  const sign = offsetMinutes < 0 ? '-' : '+';
  const abs = Math.abs(offsetMinutes);
  const pad = (n: number) => String(n).padStart(2, '0');
  return `${date}T${pad(Number(t[1]))}:${t[2]}:00${sign}${pad(Math.floor(abs / 60))}:${pad(abs % 60)}`;
}

// The browser's offset east of UTC at that local date and time (daylight saving included).
export function localOffsetMinutes(date: string, time: string): number {
  const [y, m, d] = date.split('-').map(Number);
  const [hh, mm] = time.split(':').map(Number);
  return -new Date(y, (m || 1) - 1, d || 1, hh || 0, mm || 0).getTimezoneOffset();
}

export interface Booking {
  usecase: string;
  problem: string;
  values: Record<string, string>;
  date: string;
  time: string;          // '' = as soon as possible
  offsetMinutes: number;
  requester?: string;
  priority?: number | null;
  robot?: string;
}

export type BookingCheck = { ok: true; request: MissionRequest } | { ok: false; field: string; message: string };

export function bookingRequest(booking: Booking, fields: readonly ParameterField[]): BookingCheck {
  const parameters: Record<string, string> = {};
  for (const f of fields) {
    const value = (booking.values[f.name] ?? f.value).trim();
    if (!value) {
      if (f.required) return { ok: false, field: f.name, message: `Who or which ${f.type} is it for? "${f.name}" is needed.` };
      continue;
    }
    if (!/^[A-Za-z][A-Za-z0-9_-]*$/.test(value)) {
      return { ok: false, field: f.name, message: `"${value}" is not a name: a letter, then letters, digits, _ or -.` };
    }
    parameters[f.name] = value.toLowerCase();
  }
  const request: MissionRequest = { usecase: booking.usecase };
  if (booking.problem) request.problem = booking.problem;
  if (Object.keys(parameters).length) request.parameters = parameters;
  if (booking.time.trim()) {
    const at = isoAt(booking.date, booking.time, booking.offsetMinutes);
    if (!at) return { ok: false, field: 'time', message: 'A time such as 16:00.' };
    request.earliest_start = at;
  }
  if (booking.requester?.trim()) request.requester = booking.requester.trim();
  if (booking.priority !== undefined && booking.priority !== null) request.priority = booking.priority;
  if (booking.robot) request.robot = booking.robot;
  // "videocall for ana": the first parameter that differs from its default names who it is for.
  const who = fields.find((f) => parameters[f.name] && parameters[f.name] !== f.value.toLowerCase()) ?? fields[0];
  request.label = who && parameters[who.name] ? `${booking.usecase} for ${parameters[who.name]}` : booking.usecase;
  return { ok: true, request };
}

// ---------------------------------------------------------------------------
// The day's schedule (GET /api/service/schedule?from=&to=).
export interface ScheduleOccurrence {
  entry: string;
  at: string;
  usecase: string;
  label: string;
  robot?: string | null;
  mission?: number | null;
  state: 'upcoming' | 'created' | 'skipped' | 'excepted';
}
export interface ScheduleAnswer { timezone: string; entries: unknown[]; occurrences: ScheduleOccurrence[] }

export interface ScheduleRow extends ScheduleOccurrence { time: string }

// Occurrences in time order, each with its local "HH:MM" (formatted by `clock`).
export function scheduleRows(answer: ScheduleAnswer | null, clock: (iso: string) => string): ScheduleRow[] {
  return [...(answer?.occurrences ?? [])]
    .filter((o) => typeof o?.at === 'string')
    .sort((a, b) => Date.parse(a.at) - Date.parse(b.at) || a.entry.localeCompare(b.entry))
    .map((o) => ({ ...o, label: o.label || o.usecase, time: clock(o.at) }));
}

// The local day [from, to) around `now`, as ISO times for the schedule's query
// (whole seconds: the service reads no fractions).
export function dayRange(now: Date): { from: string; to: string } {
  const iso = (d: Date) => d.toISOString().replace(/\.\d+Z$/, 'Z');
  const start = new Date(now.getFullYear(), now.getMonth(), now.getDate());
  const end = new Date(now.getFullYear(), now.getMonth(), now.getDate() + 1);
  return { from: iso(start), to: iso(end) };
}

// The mission each robot's live view shows, given missions that started on
// robots (from events, or running in the status): the latest started, except
// that the idle use case (charging when nothing is left) does not replace a
// booked or scheduled mission there, whose end stays in view. A start whose
// mission is not read yet waits for it.
export function shownMissions(shown: Readonly<Record<string, number>>, starts: readonly { robot: string; mission: number }[],
  missions: readonly Mission[]): Record<string, number> {
  const byId = new Map(missions.map((m) => [m.id, m]));
  const next = { ...shown };
  for (const { robot, mission } of starts) {
    const m = byId.get(mission);
    if (!m) continue;
    const current = next[robot] !== undefined ? byId.get(next[robot]) : undefined;
    if (m.idle && current && !current.idle) continue;
    next[robot] = mission;
  }
  return next;
}

// ---------------------------------------------------------------------------
// The mission's run in the run history: the service records each run on its
// robot ("clarc1 (sim)"), one at a time per robot, so the live run of the
// mission's robot and use case is the mission's; else its latest run since it started.
export interface HistoryRun { id: number | string; usecase: string; robot: string; started: string; live: boolean; status: string }

export function runOfMission(runs: readonly HistoryRun[], mission: Mission | null): HistoryRun | null {
  if (!mission || !mission.robot || !mission.started_at) return null;
  const mine = runs.filter((r) => r.usecase === mission.request.usecase && (r.robot === mission.robot || r.robot.startsWith(`${mission.robot} (`)));
  const live = mine.find((r) => r.live);
  if (live && mission.state === 'running') return live;
  const since = Date.parse(mission.started_at) - 2000;  // history times have second precision
  const after = mine.filter((r) => Date.parse(r.started) >= since).sort((a, b) => Date.parse(b.started) - Date.parse(a.started));
  return after[0] ?? live ?? null;
}
