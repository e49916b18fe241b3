// The agenda (#/agenda), for `optio serve`: the day's schedule, each robot
// with the mission it runs (live, with the run view) and its queue, missions
// any robot may take, what ended today, the service's explanations as they
// come, and booking a mission from a use case's declared parameters. Under a
// plain `optio studio` there is no service: the page says how to start one.
import { useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { api, ApiError, type UseCaseEntry } from '../api';
import type { UseCase } from '../model';
import { runHash } from '../RunHistory';
import {
  applyEvent, boards, dayRange, mergeServiceEvents, parameterFields, scheduleRows, shownMissions, touched,
  type Mission, type MissionRequest, type ScheduleAnswer, type ServiceEvent, type ServiceStatus,
} from './agenda';
import './agenda.css';
import { agendaApi } from './agendaApi';
import { BookForm } from './BookForm';
import { LiveRun } from './LiveRun';
import { MissionRow, type MissionActions } from './MissionRow';

type Availability = 'checking' | 'served' | 'absent';
const clock = (iso: string) => {
  const d = new Date(iso);
  return Number.isNaN(d.getTime()) ? iso : d.toLocaleTimeString([], { hour: '2-digit', minute: '2-digit' });
};
const describe = (error: unknown) => (error instanceof ApiError ? error.message : 'The service did not answer; try again.');

export default function AgendaPage() {
  const [available, setAvailable] = useState<Availability>('checking');
  const [status, setStatus] = useState<ServiceStatus | null>(null);
  const [missions, setMissions] = useState<Mission[]>([]);
  const [events, setEvents] = useState<ServiceEvent[]>([]);
  const [schedule, setSchedule] = useState<ScheduleAnswer | null | 'none'>(null);
  const [usecases, setUsecases] = useState<UseCaseEntry[]>([]);
  const [booking, setBooking] = useState<{ id: string; model: UseCase } | null>(null);
  const [message, setMessage] = useState<{ kind: 'info' | 'error'; text: string } | null>(null);
  const [connected, setConnected] = useState(false);
  const [serial, setSerial] = useState(0);
  // The mission each robot's live view shows (shownMissions): its latest, the idle use case aside.
  const [shown, setShown] = useState<Record<string, number>>({});
  const [starts, setStarts] = useState<{ robot: string; mission: number }[]>([]);

  // Status and missions read together; a burst of events needs one read, not one per event.
  const reading = useRef<Promise<void> | null>(null);
  const again = useRef(false);
  const reload = useCallback(() => {
    if (reading.current) { again.current = true; return; }
    reading.current = Promise.all([agendaApi.status(), agendaApi.missions()]).then(([s, m]) => {
      setStatus(s);
      setMissions(m);
      setAvailable('served');
    }, (error) => {
      if (error instanceof ApiError && error.status === 404) setAvailable('absent');
      else setMessage({ kind: 'error', text: describe(error) });
    }).finally(() => {
      reading.current = null;
      if (again.current) { again.current = false; reload(); }
    });
  }, []);
  const loadSchedule = useCallback(() => {
    const { from, to } = dayRange(new Date());
    agendaApi.schedule(from, to).then(setSchedule, (error) => setSchedule(error instanceof ApiError && error.status === 404 ? 'none' : null));
  }, []);

  useEffect(() => {
    reload();
    loadSchedule();
    api.listUseCases().then(setUsecases, () => setUsecases([]));
  }, [reload, loadSchedule]);

  useEffect(() => {
    if (available !== 'served') return;
    return agendaApi.follow((batch) => {
      setEvents((have) => mergeServiceEvents(have, batch));
      setMissions((have) => batch.reduce(applyEvent, have));
      if (batch.some((e) => ['started', 'resumed', 'finished', 'progress'].includes(e.event))) setSerial((n) => n + 1);
      // A short mission may end before the status is read again: its start still opens its live view.
      const started = batch.filter((e) => (e.event === 'started' || e.event === 'resumed') && e.robot && e.mission)
        .map((e) => ({ robot: e.robot as string, mission: e.mission as number }));
      if (started.length) setStarts((have) => [...have, ...started]);
      if (touched(batch).length || batch.some((e) => e.event.startsWith('robot_'))) reload();
      if (batch.some((e) => e.event === 'accepted' && e.message.includes('schedule'))) loadSchedule();
    }, setConnected);
  }, [available, reload, loadSchedule]);

  const view = useMemo(() => boards(status, missions), [status, missions]);
  useEffect(() => {
    const running = view.robots.filter((r) => r.running).map((r) => ({ robot: r.name, mission: (r.running as Mission).id }));
    const known = new Set(missions.map((m) => m.id));
    setShown((have) => {
      const next = shownMissions(have, [...starts, ...running], missions);
      return JSON.stringify(next) === JSON.stringify(have) ? have : next;
    });
    // Starts are kept until their mission has been read.
    if (starts.length && starts.every((x) => known.has(x.mission))) setStarts([]);
  }, [view, missions, starts]);

  const act = (what: string, call: () => Promise<Mission>) => {
    call().then((m) => { setMessage({ kind: 'info', text: `${m.label}: ${what}.` }); reload(); },
      (error) => setMessage({ kind: 'error', text: describe(error) }));
  };
  const actions: MissionActions = {
    cancel: (m) => act('cancelled', () => agendaApi.cancel(m.id)),
    pause: (m) => act('pauses at its next safe point', () => agendaApi.pause(m.id)),
    resume: (m) => act('resumed', () => agendaApi.resume(m.id)),
    priority: (m, p) => act(`priority ${p}`, () => agendaApi.priority(m.id, p)),
  };

  const openBooking = (id: string) => {
    api.readUseCase(id).then((doc) => {
      if (doc.model) setBooking({ id, model: doc.model });
      else setMessage({ kind: 'error', text: `The use case ${id} cannot be read: fix it in the editor first.` });
    }, (error) => setMessage({ kind: 'error', text: describe(error) }));
  };
  const booked = (m: Mission) => {
    setBooking(null);
    const at = m.request.earliest_start ? ` at ${clock(m.request.earliest_start)}` : '';
    setMessage({ kind: 'info', text: `Booked: ${m.label}${at} (mission ${m.id}).` });
    reload();
  };

  const projectUseCases = useMemo(() => new Set(usecases.map((u) => u.id)), [usecases]);
  const canvasHref = (run: string, usecase: string) => runHash({ id: run, usecase }, projectUseCases);

  if (available === 'absent') {
    return (
      <main className="agenda absent" data-testid="agenda-no-service">
        <h1>Agenda</h1>
        <p>This studio runs without the robot service, so there is no agenda to show.</p>
        <p>Start the service on this project instead of <code>optio studio</code>; it serves the studio too:</p>
        <pre>optio serve PROJECT --robot clarc1=sim</pre>
        <p>(one <code>--robot NAME=LINK</code> per robot: <code>sim</code>, <code>mqtt://host:port/name</code>, … — docs/service.md).</p>
      </main>
    );
  }
  const rows = scheduleRows(schedule === 'none' ? null : schedule, clock);
  const today = new Date().toLocaleDateString([], { weekday: 'long', day: 'numeric', month: 'long' });
  const robots = view.robots.map((r) => r.name);
  return (
    <main className="agenda" data-testid="agenda" data-connected={connected}>
      <header className="agenda-head">
        <h1>Agenda <small>{today}</small></h1>
        <span className={`live ${connected ? 'on' : ''}`} data-testid="agenda-live">{connected ? 'live' : 'connecting…'}</span>
      </header>
      {message && <div className={`message ${message.kind}`} role={message.kind === 'error' ? 'alert' : 'status'} data-testid={`agenda-message-${message.kind}`}
        onClick={() => setMessage(null)}>{message.text}</div>}
      <div className="agenda-grid">
        <section className="book" aria-labelledby="book-title">
          <h2 id="book-title">Book</h2>
          <ul className="book-list">
            {usecases.map((u) => (
              <li key={u.id}>
                <button data-testid={`book-${u.id}`} aria-expanded={booking?.id === u.id} onClick={() => (booking?.id === u.id ? setBooking(null) : openBooking(u.id))}>
                  Book {u.id}
                </button>
                {booking?.id === u.id && (
                  <BookForm usecase={u.id} problem={booking.model.problems?.[0]?.name ?? ''} fields={parameterFields(booking.model)} robots={robots}
                    onBook={(request: MissionRequest) => agendaApi.request(request)} onDone={booked} onClose={() => setBooking(null)} />
                )}
              </li>
            ))}
          </ul>
        </section>

        <section className="schedule" aria-labelledby="schedule-title">
          <h2 id="schedule-title">Today's schedule</h2>
          {schedule === 'none' ? <p className="empty" data-testid="schedule-none">This service keeps no schedule (schedule.yaml).</p>
            : rows.length === 0 ? <p className="empty" data-testid="schedule-empty">Nothing scheduled today.</p> : (
              <table data-testid="schedule" aria-label="Today's schedule">
                <thead><tr><th>At</th><th>What</th><th>Robot</th><th>State</th></tr></thead>
                <tbody>
                  {rows.map((r) => (
                    <tr key={`${r.entry}-${r.at}`} data-testid={`occurrence-${r.entry}`} data-state={r.state}>
                      <td>{r.time}</td><td>{r.label}</td><td>{r.robot || 'any'}</td><td>{r.state}{r.mission ? ` (mission ${r.mission})` : ''}</td>
                    </tr>
                  ))}
                </tbody>
              </table>
            )}
        </section>

        <section className="robots" aria-label="Robots">
          {view.robots.map((r) => {
            const showing = missions.find((m) => m.id === shown[r.name]) ?? null;
            return (
              <article key={r.name} className={`robot-card ${r.online ? '' : 'offline'}`} data-testid={`robot-${r.name}`} aria-labelledby={`robot-title-${r.name}`}>
                <h2 id={`robot-title-${r.name}`}>{r.name} <small>{r.online ? r.link : 'offline'}</small></h2>
                <h3>Now</h3>
                {r.running ? (
                  <ul className="missions" data-testid={`running-${r.name}`}><MissionRow key={r.running.id} mission={r.running} actions={actions} /></ul>
                ) : <p className="empty" data-testid={`idle-${r.name}`}>Nothing running.</p>}
                {showing && <LiveRun mission={showing} serial={serial} canvasHref={canvasHref} />}
                <h3>Next</h3>
                {r.queue.length === 0 ? <p className="empty">Nothing queued.</p> : (
                  <ol className="missions" data-testid={`queue-${r.name}`} aria-label={`Queue of ${r.name}`}>
                    {r.queue.map((m) => <MissionRow key={m.id} mission={m} actions={actions} />)}
                  </ol>
                )}
              </article>
            );
          })}
        </section>

        {view.unassigned.length > 0 && (
          <section className="unassigned" aria-labelledby="unassigned-title">
            <h2 id="unassigned-title">Waiting for a robot</h2>
            <ol className="missions" data-testid="queue-any">{view.unassigned.map((m) => <MissionRow key={m.id} mission={m} actions={actions} />)}</ol>
          </section>
        )}

        <section className="finished" aria-labelledby="finished-title">
          <h2 id="finished-title">Ended</h2>
          {view.finished.length === 0 ? <p className="empty">Nothing yet.</p> : (
            <ul className="missions" data-testid="finished">{view.finished.slice(0, 30).map((m) => <MissionRow key={m.id} mission={m} actions={actions} />)}</ul>
          )}
        </section>

        <section className="service-log" aria-labelledby="log-title">
          <h2 id="log-title">What the service says</h2>
          <ol role="log" aria-live="polite" data-testid="service-log">
            {[...events].reverse().slice(0, 40).map((e) => (
              <li key={e.seq} data-event={e.event}><span className="t">{clock(e.at)}</span> <span className="kind">{e.event}</span> {e.message}</li>
            ))}
          </ol>
        </section>
      </div>
    </main>
  );
}
