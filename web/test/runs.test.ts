// The run view (runs.ts) folded from real traces: `optio run --virtual-time --trace`
// of the shipped examples, kept under test/fixtures/runs/ with the videocall's
// compiled manifest (edge bindings).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parse } from 'yaml';
import type { UseCase } from '../src/model';
import {
  checkValue, countAtSeq, edgeFor, edgeIndex, mergeEvents, parseTrace, parseVariables, runRoute, runView, type RunContext, type TraceEvent,
} from '../src/runs';

const fixture = (name: string) => readFileSync(new URL(`fixtures/runs/${name}`, import.meta.url), 'utf8');
const example = (name: string) => parse(readFileSync(new URL(`../../examples/${name}`, import.meta.url), 'utf8'));
const videocall = example('usecases/videocall.yaml') as UseCase;
const context: RunContext = { edges: edgeIndex(fixture('videocall-manifest.json')), model: videocall, problem: 'call' };
const cancelled = parseTrace(fixture('videocall-call-cancelled.jsonl'));
const seqIndex = (events: TraceEvent[], event: string) => events.findIndex((e) => e.event === event);

describe('edges of plan steps', () => {
  it('finds the arrow whose binding equals the arguments, else the first of the action', () => {
    expect(edgeFor(context.edges, '(move hall_announce hall_call)')?.edge).toBe('go_to_call_room');
    expect(edgeFor(context.edges, '(MOVE HALL_CALL CHARGING_BASE)')?.edge).toBe('go_back');
    expect(edgeFor(context.edges, '(move hall_tv hall_call)')?.edge).toBe('go_to_hall');
    expect(edgeFor(context.edges, '(recover_in_call_room_after_person_left patient01)')).toBeNull();
    expect(edgeFor(context.edges, 'not an action')).toBeNull();
  });
  it('an unreadable manifest gives no arrows rather than an error', () => {
    expect(edgeIndex('{').size).toBe(0);
    expect(edgeIndex(null).size).toBe(0);
  });
});

describe('the call cancelled during identification', () => {
  it('before any event: the start, no plan', () => {
    const v = runView(cancelled, 0, context);
    expect(v.plan).toEqual([]);
    expect(v.status).toBe('running');
    expect(v.currentState).toBe('at_base');
    expect(v.timeline).toEqual([]);
  });

  it('the first plan is drawn on the canvas with its step numbers', () => {
    const v = runView(cancelled, seqIndex(cancelled, 'plan') + 1, context);
    expect(v.plans).toBe(1);
    expect(v.planSteps.get('go_to_hall')).toEqual([0]);
    expect(v.planSteps.get('go_back')).toEqual([8]);
    expect(v.planSteps.has('cancel')).toBe(false);
    expect(v.currentEdge).toBeNull();
  });

  it('during identification: the identify arrow is current and the belief is at "patient detected"', () => {
    const at = countAtSeq(cancelled, 49);  // identify_person accepted
    const v = runView(cancelled, at, context);
    expect(v.action).toBe('(identify_patient patient01)');
    expect(v.step).toBe(4);
    expect(v.currentEdge).toBe('identify');
    expect(v.currentState).toBe('patient_detected');
    const command = v.timeline[v.timeline.length - 1];
    expect(command).toMatchObject({ kind: 'command', text: 'identify_person("patient01")', status: 'running' });
  });

  it('the divergence names its facts, the replan replaces the plan on the canvas', () => {
    const divergence = countAtSeq(cancelled, 53);
    const before = runView(cancelled, divergence, context);
    expect(before.divergences).toBe(1);
    const entry = before.timeline.find((e) => e.kind === 'divergence')!;
    expect(entry.added).toEqual(['(call_cancelled patient01)']);
    expect(entry.reason).toContain('(not (call_cancelled patient01)) does not hold');
    expect(before.variables.call_cancelled).toBe('true');
    expect(before.timeline.find((e) => e.command_id === 'run-11')?.status).toBe('cancelled');

    const replanned = runView(cancelled, countAtSeq(cancelled, 54), context);
    expect(replanned.replans).toBe(1);
    expect(replanned.plan).toEqual(['(cancel_call patient01)', '(move hall_call charging_base)']);
    expect([...replanned.planSteps]).toEqual([['cancel', [0]], ['go_back', [1]]]);
    expect(replanned.currentState).toBe('call_cancelled');
  });

  it('the end: back at the charging base, goals reached', () => {
    const v = runView(cancelled, cancelled.length, context);
    expect(v.finished).toBe(true);
    expect(v.status).toBe('goals-reached');
    expect(v.currentState).toBe('at_base');
    expect(v.belief).toContain('(robot_at charging_base)');
    expect(v.belief).not.toContain('(robot_at hall_call)');
    const kinds = v.timeline.map((e) => e.kind);
    expect(kinds[0]).toBe('run');
    expect(kinds.filter((k) => k === 'command')).toHaveLength(17);
    expect(kinds.slice(-2)).toEqual(['goal', 'finished']);
    expect(v.timeline.filter((e) => e.kind === 'command').every((e) => e.status === 'done' || e.status === 'cancelled')).toBe(true);
  });

  it('is a fold: every prefix is the view of that prefix alone, whatever came after', () => {
    for (let n = 0; n <= cancelled.length; n += 7) {
      expect(runView(cancelled.slice(0, n), n, context)).toEqual(runView(cancelled, n, context));
    }
  });
});

describe('failures, fallback and checkpoint recovery', () => {
  it('retries and giving up are alerts; no plan leads to the fallback', () => {
    const events = parseTrace(fixture('videocall-command-failures.jsonl'));
    const v = runView(events, events.length, context);
    expect(v.alerts).toBe(4);
    expect(v.status).toBe('failed');
    const kinds = v.timeline.map((e) => e.kind);
    expect(kinds).toContain('no-plan');
    expect(kinds).toContain('fallback');
    expect(v.timeline.find((e) => e.kind === 'action' && e.status === 'failed')?.reason).toContain('timed out');
    expect(v.timeline.filter((e) => e.kind === 'command' && e.status === 'failed').length).toBeGreaterThanOrEqual(2);
  });

  it('a checkpoint recovery is shown, and its generated action has no arrow', () => {
    const model = example('usecases/videocall-checkpoint.yaml') as UseCase;
    const events = parseTrace(fixture('videocall-checkpoint-person-left.jsonl'));
    const at = countAtSeq(events, 64);
    const v = runView(events, at + 1, { ...context, model });
    expect(v.timeline.some((e) => e.kind === 'checkpoint')).toBe(true);
    expect(v.action).toBe('(recover_in_call_room_after_person_left patient01)');
    expect(v.currentEdge).toBeNull();
    expect(runView(events, events.length, { ...context, model }).status).toBe('goals-reached');
  });
});

describe('events over SSE', () => {
  it('merging keeps each seq once, in order (a reconnect may repeat some)', () => {
    const a = cancelled.slice(0, 10);
    const b = cancelled.slice(5, 20);
    const merged = mergeEvents(a, b);
    expect(merged.map((e) => e.seq)).toEqual(cancelled.slice(0, 20).map((e) => e.seq));
    expect(mergeEvents(a, cancelled.slice(10, 12))).toHaveLength(12);
    expect(mergeEvents(a, [])).toBe(a);
  });
  it('countAtSeq is the number of events up to and including a seq', () => {
    expect(countAtSeq(cancelled, 0)).toBe(0);
    expect(countAtSeq(cancelled, 2)).toBe(2);
    expect(countAtSeq(cancelled, 3)).toBe(2);  // seq 3 is not in the trace
    expect(countAtSeq(cancelled, 4)).toBe(3);
    expect(countAtSeq(cancelled, 1e9)).toBe(cancelled.length);
  });
  it('a torn last line (a killed run) is skipped', () => {
    expect(parseTrace('{"seq":1,"t_ms":0,"event":"run_started"}\n{"seq":2,"t_')).toHaveLength(1);
  });
});

describe('injection controls from Variables.csv', () => {
  const variables = parseVariables(readFileSync(new URL('../../examples/robots/clarc/Variables.csv', import.meta.url), 'utf8'));
  it('reads each variable with its type', () => {
    const byName = Object.fromEntries(variables.map((v) => [v.name, v]));
    expect(byName.call_cancelled.type).toEqual({ kind: 'bool' });
    expect(byName.battery_level.type).toEqual({ kind: 'int' });
    expect(byName.current_location.type).toEqual({ kind: 'string' });
    expect(byName.robot_state.type).toEqual({ kind: 'enum', values: ['idle', 'moving', 'speaking', 'calling', 'charging'] });
    expect(byName.person_detected.report).toBe('event');
    expect(byName.call_cancelled.report).toBe('level');
  });
  it('checks a value against the type', () => {
    expect(checkValue({ kind: 'int' }, '42')).toBeNull();
    expect(checkValue({ kind: 'int' }, '4.2')).toBe('expected a whole number, e.g. 42');
    expect(checkValue({ kind: 'float' }, '1e3')).toBeNull();
    expect(checkValue({ kind: 'float' }, 'x')).not.toBeNull();
    expect(checkValue({ kind: 'bool' }, 'TRUE')).toBeNull();
    expect(checkValue({ kind: 'enum', values: ['a', 'b'] }, 'c')).toBe('expected one of a, b');
    expect(checkValue({ kind: 'string' }, '')).toBeNull();
  });
});

describe('routes', () => {
  it('tells the runs page, simulating a use case and a run on its canvas apart', () => {
    expect(runRoute('#/runs')).toEqual({ page: 'runs', run: null });
    expect(runRoute('#/runs/7')).toEqual({ page: 'runs', run: '7' });
    expect(runRoute('#/usecase/videocall')).toEqual({ page: 'usecase', running: false, run: null });
    expect(runRoute('#/usecase/videocall/run')).toEqual({ page: 'usecase', running: true, run: null });
    expect(runRoute('#/usecase/videocall/run/12')).toEqual({ page: 'usecase', running: true, run: '12' });
    expect(runRoute('#/usecase/run')).toEqual({ page: 'usecase', running: false, run: null });
    expect(runRoute('')).toEqual({ page: 'other' });
  });
});
