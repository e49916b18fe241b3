// The runs part of the studio's HTTP API (docs/api.md, "Runs"): simulations,
// their control and injections, the history, live events over SSE.
import { authedUrl, call } from './api';
import { batchedEvents } from './sse';
import type { RunSummary, TraceEvent } from './runs';

export type Speed = 0 | 1 | 10;
export interface SimState { paused: boolean; speed: Speed; t_ms: number; scenario?: string | null }
export interface RunInfo extends RunSummary { sim?: SimState; controllable?: boolean; reason?: string; events?: number }
export interface ScenarioEntry { id: string; file: string }
export interface RobotStatus { robot: string; profile?: string; link?: string; state: string; current?: string; detail?: string; seen_ms?: number; runs?: (number | string)[] }
export type Injection = { variable: string; value: string | number | boolean } | { command: 'fail' | 'hang'; reason?: string };
export type ControlAction = 'pause' | 'resume' | 'step' | 'stop' | 'speed';

const runPath = (id: number | string) => `/api/runs/${encodeURIComponent(String(id))}`;

export const runsApi = {
  list: (limit = 100) => call<{ runs: RunInfo[] }>('GET', `/api/runs?limit=${limit}`).then((r) => r.runs),
  start: (body: { usecase: string; problem?: string; scenario?: string | null; speed?: Speed; paused?: boolean }) =>
    call<{ id: number | string; run?: RunInfo }>('POST', '/api/runs', body),
  read: (id: number | string) => call<{ run: RunInfo; events: TraceEvent[] }>('GET', runPath(id)),
  control: (id: number | string, action: ControlAction, speed?: Speed) =>
    call<{ run: RunInfo; requested?: boolean }>('POST', `${runPath(id)}/control`, speed === undefined ? { action } : { action, speed }),
  inject: (id: number | string, injection: Injection) => call<{ injected: Record<string, unknown> }>('POST', `${runPath(id)}/inject`, injection),
  recordScenario: (id: number | string, name: string, overwrite = false) =>
    call<{ id: string; file: string; text: string }>('POST', `${runPath(id)}/scenario`, { name, overwrite }),
  scenarios: () => call<{ scenarios: ScenarioEntry[] }>('GET', '/api/scenarios').then((r) => r.scenarios),
  robotsStatus: () => call<{ robots: RobotStatus[] }>('GET', '/api/robots/status').then((r) => r.robots),
  traceUrl: (id: number | string) => authedUrl(`${runPath(id)}/trace.jsonl`),

  // Follows a run's events from after `fromSeq`. EventSource reconnects by itself and
  // sends Last-Event-ID, so a dropped connection misses nothing; the stream's `end`
  // closes it for good.
  follow(id: number | string, fromSeq: number, handlers: {
    onEvents: (events: TraceEvent[]) => void;
    onControl?: (state: Partial<SimState>) => void;
    onEnd?: (status: string) => void;
    onConnection?: (open: boolean) => void;
  }): () => void {
    const source = new EventSource(authedUrl(`${runPath(id)}/events?from=${fromSeq}`));
    const flush = batchedEvents(source, 'run', (data) => data as TraceEvent, handlers.onEvents);
    source.addEventListener('control', (event) => {
      try { handlers.onControl?.(JSON.parse((event as MessageEvent).data)); } catch { /* ignored */ }
    });
    source.addEventListener('end', (event) => {
      flush();
      source.close();
      handlers.onConnection?.(false);
      let status = '';
      try { status = String(JSON.parse((event as MessageEvent).data).status ?? ''); } catch { /* ignored */ }
      handlers.onEnd?.(status);
    });
    source.onopen = () => handlers.onConnection?.(true);
    source.onerror = () => handlers.onConnection?.(source.readyState === EventSource.OPEN);
    return () => { flush(); source.close(); };
  },
};
