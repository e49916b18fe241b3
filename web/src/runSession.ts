// The run shown in the editor: its summary, its events (the first GET, then
// SSE while it is live), and the moment shown (live: the latest; replay: any
// event, chosen with the scrubber). The view itself is runView() of runs.ts.
import { useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { ApiError } from './api';
import { mergeEvents, runView, type RunContext, type RunView, type TraceEvent } from './runs';
import { runsApi, type ControlAction, type Injection, type RunInfo, type SimState, type Speed } from './runsApi';

export interface RunSession {
  id: string | null;
  info: RunInfo | null;
  events: TraceEvent[];
  cursor: number | null;       // null: follow the latest event
  view: RunView;
  sim: SimState | null;
  connected: boolean;
  error: string | null;
  seek: (count: number | null) => void;
  control: (action: ControlAction, speed?: Speed) => Promise<void>;
  inject: (injection: Injection) => Promise<string | null>;
  clearError: () => void;
}

const describe = (error: unknown) => (error instanceof ApiError ? error.message : 'The studio did not answer; try again.');

export function useRunSession(id: string | null, context: RunContext): RunSession {
  const [info, setInfo] = useState<RunInfo | null>(null);
  const [events, setEvents] = useState<TraceEvent[]>([]);
  const [cursor, setCursor] = useState<number | null>(null);
  const [sim, setSim] = useState<SimState | null>(null);
  const [connected, setConnected] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const current = useRef<string | null>(null);
  const connectedRef = useRef(false);
  useEffect(() => { connectedRef.current = connected; }, [connected]);

  useEffect(() => {
    current.current = id;
    setInfo(null);
    setEvents([]);
    setCursor(null);
    setSim(null);
    setError(null);
    if (!id) return;
    let stop: (() => void) | null = null;
    let cancelled = false;
    const refreshInfo = () => runsApi.read(id).then((r) => { if (!cancelled) { setInfo(r.run); if (r.run.sim) setSim(r.run.sim); } }, () => {});
    runsApi.read(id).then((r) => {
      if (cancelled) return;
      setInfo(r.run);
      if (r.run.sim) setSim(r.run.sim);
      setEvents(r.events);
      if (!r.run.live) return;
      const last = r.events.length ? r.events[r.events.length - 1].seq : 0;
      stop = runsApi.follow(id, last, {
        onEvents: (batch) => { if (!cancelled) setEvents((have) => mergeEvents(have, batch)); },
        onControl: (state) => { if (!cancelled) setSim((s) => ({ ...(s ?? { paused: false, speed: 1, t_ms: 0 }), ...state })); },
        onEnd: () => { void refreshInfo(); },
        onConnection: (open) => { if (!cancelled) setConnected(open); },
      });
    }, (e) => { if (!cancelled) setError(describe(e)); });
    return () => { cancelled = true; stop?.(); setConnected(false); };
  }, [id]);

  const folded = useMemo(() => runView(events, cursor ?? events.length, context), [events, cursor, context]);
  // The plan on the canvas keeps its identity while it stays the same, so the drawing
  // (edge labels placed around 500 boxes) is not laid out again on every event.
  const planKey = JSON.stringify([...folded.planSteps]);
  const statesKey = [...folded.plannedStates].join(' ');
  // eslint-disable-next-line react-hooks/exhaustive-deps
  const planSteps = useMemo(() => folded.planSteps, [planKey]);
  // eslint-disable-next-line react-hooks/exhaustive-deps
  const plannedStates = useMemo(() => folded.plannedStates, [statesKey]);
  const view = useMemo(() => ({ ...folded, planSteps, plannedStates }), [folded, planSteps, plannedStates]);

  const control = useCallback(async (action: ControlAction, speed?: Speed) => {
    if (!id) return;
    try {
      const r = await runsApi.control(id, action, speed);
      // The pause state comes from the stream's `control` events: the answer to a step
      // was made when the step began, and may arrive after the event of its end.
      if (current.current !== id) return;
      setInfo(r.run);
      if (!connectedRef.current) {
        const now = await runsApi.read(id);
        if (current.current === id && now.run.sim) setSim(now.run.sim);
      }
    } catch (e) { setError(describe(e)); }
  }, [id]);

  const inject = useCallback(async (injection: Injection) => {
    if (!id) return 'no run';
    try {
      await runsApi.inject(id, injection);
      return null;
    } catch (e) {
      const text = describe(e);
      setError(text);
      return text;
    }
  }, [id]);

  const seek = useCallback((count: number | null) => setCursor(count), []);
  const clearError = useCallback(() => setError(null), []);
  return { id, info, events, cursor, view, sim, connected, error, seek, control, inject, clearError };
}
