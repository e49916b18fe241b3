// The robot service's part of the HTTP API (docs/api.md, "Service"), mounted
// by `optio serve` on the studio's server, and its live events: `event:
// service` on GET /api/events.
import { authedUrl, call } from '../api';
import { batchedEvents } from '../sse';
import type { Mission, MissionRequest, ScheduleAnswer, ServiceEvent, ServiceStatus } from './agenda';

const missionPath = (id: number) => `/api/service/missions/${encodeURIComponent(String(id))}`;

export const agendaApi = {
  status: () => call<ServiceStatus>('GET', '/api/service/status'),
  missions: () => call<{ missions: Mission[] }>('GET', '/api/service/missions').then((r) => r.missions),
  mission: (id: number) => call<{ mission: Mission }>('GET', missionPath(id)).then((r) => r.mission),
  request: (request: MissionRequest) => call<{ mission: Mission }>('POST', '/api/service/missions', request).then((r) => r.mission),
  cancel: (id: number) => call<{ mission: Mission }>('POST', `${missionPath(id)}/cancel`).then((r) => r.mission),
  pause: (id: number) => call<{ mission: Mission }>('POST', `${missionPath(id)}/pause`).then((r) => r.mission),
  resume: (id: number) => call<{ mission: Mission }>('POST', `${missionPath(id)}/resume`).then((r) => r.mission),
  priority: (id: number, priority: number) =>
    call<{ mission: Mission }>('POST', `${missionPath(id)}/priority`, { priority }).then((r) => r.mission),
  schedule: (from: string, to: string) =>
    call<ScheduleAnswer>('GET', `/api/service/schedule?from=${encodeURIComponent(from)}&to=${encodeURIComponent(to)}`),

  // Service events as they happen, batched per frame (sse.ts). EventSource reconnects by itself.
  follow(onEvents: (events: ServiceEvent[]) => void, onConnection?: (open: boolean) => void): () => void {
    const source = new EventSource(authedUrl('/api/events'));
    const isEvent = (data: unknown) => {
      const e = data as ServiceEvent | null;
      return e && typeof e.seq === 'number' && typeof e.event === 'string' ? e : null;
    };
    const flush = batchedEvents(source, 'service', isEvent, onEvents);
    source.onopen = () => onConnection?.(true);
    source.onerror = () => onConnection?.(source.readyState === EventSource.OPEN);
    return () => { flush(); source.close(); };
  },
};
