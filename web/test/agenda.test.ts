// The agenda's pure part: boards per robot from the service's answers, events
// folded into mission states, the booking form's fields from the videocall's
// declared parameters (the real examples/usecases/videocall.yaml), the request
// a booking sends, the day's schedule and the run that shows a mission.
// Runs in Node (fs), so it lives outside src/ and the browser type check.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parse } from 'yaml';
import type { UseCase } from '../src/model';
import {
  applyEvent, boards, bookingRequest, dayRange, isoAt, mergeServiceEvents, parameterFields, runOfMission, scheduleRows, shownMissions, stateAfter, touched,
  type Mission, type ServiceEvent, type ServiceStatus,
} from '../src/agenda/agenda';

const videocall = parse(readFileSync(new URL('../../examples/usecases/videocall.yaml', import.meta.url), 'utf8')) as UseCase;

let nextId = 1;
function mission(change: Partial<Mission> = {}): Mission {
  const id = change.id ?? nextId++;
  return {
    id, request: { usecase: 'videocall' }, priority: 3, state: 'queued', robot: '', label: `mission ${id}`,
    accepted_at: '2026-12-17T10:00:00Z', started_at: null, finished_at: null, estimate_s: 900, runs: 0, outcome: '', ...change,
  };
}
const event = (seq: number, kind: string, m?: number, robot?: string): ServiceEvent =>
  ({ seq, at: '2026-12-17T10:00:00Z', event: kind, message: kind, mission: m, robot });

describe('boards', () => {
  it('puts each robot\'s running mission and queue in the service\'s order, the rest waits for any robot', () => {
    const running = mission({ id: 1, state: 'running', robot: 'clarc1' });
    const second = mission({ id: 2, robot: 'clarc1', priority: 1 });
    const first = mission({ id: 3, robot: 'clarc1', priority: 9 });
    const any = mission({ id: 4 });
    const done = mission({ id: 5, state: 'done', robot: 'clarc1', finished_at: '2026-12-17T09:00:00Z' });
    const status: ServiceStatus = { now: '', missions: {}, robots: [{ name: 'clarc1', link: 'sim', online: true, running: 1, queue: [2, 3] }] };
    const b = boards(status, [running, second, first, any, done]);
    expect(b.robots[0].running?.id).toBe(1);
    expect(b.robots[0].queue.map((m) => m.id)).toEqual([2, 3]);
    expect(b.unassigned.map((m) => m.id)).toEqual([4]);
    expect(b.finished.map((m) => m.id)).toEqual([5]);
  });

  it('shows a mission the status does not list yet in its robot\'s queue, by priority', () => {
    const status: ServiceStatus = { now: '', missions: {}, robots: [{ name: 'clarc1', link: 'sim', online: true, running: null, queue: [] }] };
    const low = mission({ id: 10, robot: 'clarc1', priority: 1 });
    const high = mission({ id: 11, robot: 'clarc1', priority: 5 });
    expect(boards(status, [low, high]).robots[0].queue.map((m) => m.id)).toEqual([11, 10]);
  });
});

describe('service events', () => {
  it('say at once what becomes of a mission', () => {
    expect(stateAfter(event(1, 'started', 7))).toBe('running');
    expect(stateAfter(event(1, 'preempted', 7))).toBe('suspended');
    expect(stateAfter(event(1, 'waits', 7))).toBeNull();
    const after = applyEvent([mission({ id: 7 })], event(2, 'started', 7, 'clarc1'));
    expect(after[0].state).toBe('running');
    expect(after[0].robot).toBe('clarc1');
  });

  it('name the missions to read again, and are kept once each in order', () => {
    expect(touched([event(1, 'waits', 3), event(2, 'progress', 3), event(3, 'robot_online'), event(4, 'finished', 4)])).toEqual([3, 4]);
    const log = mergeServiceEvents([event(2, 'b'), event(1, 'a')], [event(2, 'b'), event(3, 'c')]);
    expect(log.map((e) => e.seq)).toEqual([1, 2, 3]);
    expect(mergeServiceEvents([], [event(1, 'a'), event(2, 'b'), event(3, 'c')], 2).map((e) => e.seq)).toEqual([2, 3]);
  });
});

describe('booking', () => {
  const fields = parameterFields(videocall);

  it('offers the videocall\'s declared parameters with their types, defaults and objects', () => {
    expect(fields.map((f) => [f.name, f.type, f.value, f.required])).toEqual([['patient', 'patient', 'patient01', false], ['hall', 'point', 'hall_announce', false]]);
    expect(fields[1].choices).toContain('hall_tv');
    expect(fields[0].description).toBe('Who the call is for');
  });

  it('sends "video call for Ana at 16:00" as the service\'s request', () => {
    const checked = bookingRequest({ usecase: 'videocall', problem: 'call', values: { patient: 'Ana' }, date: '2026-12-17', time: '16:00', offsetMinutes: 60 }, fields);
    expect(checked).toEqual({
      ok: true,
      request: { usecase: 'videocall', problem: 'call', parameters: { patient: 'ana', hall: 'hall_announce' }, earliest_start: '2026-12-17T16:00:00+01:00', label: 'videocall for ana' },
    });
  });

  it('refuses what the service would refuse, naming the field', () => {
    const required = fields.map((f) => (f.name === 'patient' ? { ...f, value: '', required: true } : f));
    expect(bookingRequest({ usecase: 'videocall', problem: 'call', values: {}, date: '2026-12-17', time: '', offsetMinutes: 0 }, required))
      .toMatchObject({ ok: false, field: 'patient' });
    expect(bookingRequest({ usecase: 'videocall', problem: 'call', values: { patient: 'Ana María' }, date: '2026-12-17', time: '', offsetMinutes: 0 }, fields))
      .toMatchObject({ ok: false, field: 'patient' });
    expect(bookingRequest({ usecase: 'videocall', problem: 'call', values: {}, date: '2026-12-17', time: '25:00', offsetMinutes: 0 }, fields))
      .toMatchObject({ ok: false, field: 'time' });
  });

  it('writes local times with their zone', () => {
    expect(isoAt('2026-12-17', '9:05', -300)).toBe('2026-12-17T09:05:00-05:00');
    expect(isoAt('2026-12-17', '16:00', 330)).toBe('2026-12-17T16:00:00+05:30');
    expect(isoAt('17/12/2026', '16:00', 0)).toBeNull();
  });

  it('has no fields for a use case without declared parameters', () => {
    const announcer = parse(readFileSync(new URL('../../examples/usecases/announcer.yaml', import.meta.url), 'utf8')) as UseCase;
    expect(parameterFields(announcer)).toEqual([]);
    expect(bookingRequest({ usecase: 'announcer', problem: '', values: {}, date: '2026-12-17', time: '', offsetMinutes: 0 }, []))
      .toEqual({ ok: true, request: { usecase: 'announcer', label: 'announcer' } });
  });
});

describe('schedule', () => {
  it('lists the day\'s occurrences in time order with their local time', () => {
    const rows = scheduleRows({
      timezone: 'Europe/Madrid', entries: [],
      occurrences: [
        { entry: 'meds-evening', at: '2026-12-17T20:00:00Z', usecase: 'reminder', label: 'medication round', state: 'upcoming' },
        { entry: 'lunch', at: '2026-12-17T11:45:00Z', usecase: 'announcer', label: '', state: 'created', mission: 4 },
      ],
    }, (iso) => iso.slice(11, 16));
    expect(rows.map((r) => [r.time, r.label, r.state])).toEqual([['11:45', 'announcer', 'created'], ['20:00', 'medication round', 'upcoming']]);
    expect(scheduleRows(null, (x) => x)).toEqual([]);
  });
  it('asks for the local day in whole seconds', () => {
    const { from, to } = dayRange(new Date(2026, 11, 17, 16, 30, 12, 345));
    expect(from).toMatch(/^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}Z$/);
    expect(Date.parse(to) - Date.parse(from)).toBe(24 * 3600e3);
    expect(Date.parse(from)).toBe(new Date(2026, 11, 17).getTime());
  });
});

describe('the live view of a robot', () => {
  const call = mission({ id: 20, robot: 'clarc1' });
  const charge = mission({ id: 21, robot: 'clarc1', idle: true });
  const next = mission({ id: 22, robot: 'clarc1' });
  it('shows the latest mission started, but charging does not replace a call', () => {
    expect(shownMissions({}, [{ robot: 'clarc1', mission: 21 }], [charge])).toEqual({ clarc1: 21 });
    const afterCall = shownMissions({ clarc1: 21 }, [{ robot: 'clarc1', mission: 20 }], [call, charge]);
    expect(afterCall).toEqual({ clarc1: 20 });
    expect(shownMissions(afterCall, [{ robot: 'clarc1', mission: 21 }], [call, charge])).toEqual({ clarc1: 20 });
    expect(shownMissions(afterCall, [{ robot: 'clarc1', mission: 22 }], [call, charge, next])).toEqual({ clarc1: 22 });
  });
  it('waits for a mission it has not read yet', () => {
    expect(shownMissions({ clarc1: 20 }, [{ robot: 'clarc1', mission: 99 }], [call])).toEqual({ clarc1: 20 });
  });
});

describe('the run of a mission', () => {
  const runs = [
    { id: 8, usecase: 'videocall', robot: 'clarc1 (sim)', started: '2026-12-17T10:00:00Z', live: false, status: 'goals-reached' },
    { id: 9, usecase: 'videocall', robot: 'clarc1 (sim)', started: '2026-12-17T10:05:00Z', live: true, status: 'running' },
    { id: 10, usecase: 'videocall', robot: 'clarc2 (sim)', started: '2026-12-17T10:05:00Z', live: true, status: 'running' },
  ];
  it('is the live run of its robot and use case while it runs', () => {
    expect(runOfMission(runs, mission({ state: 'running', robot: 'clarc1', started_at: '2026-12-17T10:05:00.300Z' }))?.id).toBe(9);
    expect(runOfMission(runs, mission({ state: 'running', robot: 'clarc2', started_at: '2026-12-17T10:05:00Z' }))?.id).toBe(10);
  });
  it('is its latest run once it ended, and none before it started', () => {
    const ended = { ...runs[1], live: false, status: 'goals-reached' };
    expect(runOfMission([runs[0], ended], mission({ state: 'done', robot: 'clarc1', started_at: '2026-12-17T10:04:59.500Z' }))?.id).toBe(9);
    expect(runOfMission(runs, mission({ state: 'queued' }))).toBeNull();
  });
});
