// The runs page (#/runs): the robots and their status, the runs going on now
// (from this studio, another tab or studio, or `optio run` on any robot link),
// and the history of past runs. Opening one shows it on its use case's canvas:
// live, or replayed with the scrubber.
import { useCallback, useEffect, useMemo, useRef, useState, type KeyboardEvent } from 'react';
import { api, ApiError } from './api';
import './runs.css';
import { edgeIndex, formatDuration } from './runs';
import { runsApi, type RobotStatus, type RunInfo } from './runsApi';
import { RunPanel, STATUS_TEXT } from './RunPanel';
import { useRunSession } from './runSession';
import { Timeline } from './Timeline';

// The list is read again this often while the page is open, so runs started
// elsewhere appear; each run's own events come over SSE once it is opened.
const LIST_REFRESH_MS = 1000;

// On its use case's canvas when the project has that use case, else on its own.
export const runHash = (run: { id: number | string; usecase: string }, usecases: ReadonlySet<string>) =>
  (usecases.has(run.usecase) ? `#/usecase/${encodeURIComponent(run.usecase)}/run/${run.id}` : `#/runs/${run.id}`);

// A run whose use case is not in the project: its panel and timeline, no canvas.
function RunAlone({ id }: { id: string }) {
  const context = useMemo(() => ({ edges: edgeIndex(null), model: null, problem: '' }), []);
  const session = useRunSession(id, context);
  return (
    <div className="workspace run-alone" data-testid="run-alone">
      <div className="center"><p className="empty canvas">The use case “{session.info?.usecase}” is not in this project: its events only.</p><Timeline session={session} /></div>
      <RunPanel usecase={session.info?.usecase ?? ''} problem={session.info?.problem ?? ''} robot="" dirty={false} session={session}
        onOpenRun={() => { window.location.hash = '#/runs'; }} onClose={() => { window.location.hash = '#/runs'; }} />
    </div>
  );
}

function when(iso: string): string {
  const d = new Date(iso);
  return Number.isNaN(d.getTime()) ? iso : d.toLocaleString();
}

function RunTable({ runs, usecases, testid, label, onStop }: { runs: RunInfo[]; usecases: ReadonlySet<string>; testid: string; label: string; onStop?: (run: RunInfo) => void }) {
  const body = useRef<HTMLTableSectionElement>(null);
  // ↑/↓ between rows, Enter opens (rows are focusable), like a list.
  const onKey = (event: KeyboardEvent<HTMLTableSectionElement>) => {
    const rows = [...(body.current?.querySelectorAll<HTMLTableRowElement>('tr') ?? [])];
    const index = rows.indexOf(document.activeElement as HTMLTableRowElement);
    if (event.key === 'ArrowDown' || event.key === 'ArrowUp') {
      event.preventDefault();
      const next = rows[Math.max(0, Math.min(rows.length - 1, index + (event.key === 'ArrowDown' ? 1 : -1)))];
      next?.focus();
    } else if (event.key === 'Enter' && index >= 0) {
      window.location.hash = rows[index].dataset.href ?? '';
    }
  };
  return (
    <table className="runs" data-testid={testid} aria-label={label}>
      <thead>
        <tr><th>#</th><th>Use case</th><th>Problem</th><th>Robot</th><th>Started</th><th>Duration</th><th>Outcome</th><th>Replans</th><th>Alerts</th><th>From</th>{onStop && <th />}</tr>
      </thead>
      <tbody ref={body} onKeyDown={onKey}>
        {runs.map((r) => (
          <tr key={r.id} tabIndex={0} data-testid={`run-row-${r.id}`} data-href={runHash(r, usecases)} data-status={r.status}
            onClick={() => { window.location.hash = runHash(r, usecases); }} aria-label={`Run ${r.id}: ${r.usecase} / ${r.problem}, ${STATUS_TEXT[r.status] ?? r.status}`}>
            <td><a href={runHash(r, usecases)} tabIndex={-1}>{r.id}</a></td>
            <td>{r.usecase}</td><td>{r.problem}</td><td>{r.robot}</td><td>{when(r.started)}</td><td>{formatDuration(r.duration_s)}</td>
            <td className={`outcome ${r.status}`}>{STATUS_TEXT[r.status] ?? r.status}</td><td>{r.replans}</td><td>{r.alerts}</td><td>{r.origin ?? ''}</td>
            {onStop && <td><button data-testid={`run-row-stop-${r.id}`} aria-label={`Stop run ${r.id}`} onClick={(e) => { e.stopPropagation(); onStop(r); }}>■ Stop</button></td>}
          </tr>
        ))}
      </tbody>
    </table>
  );
}

export function RunHistory({ run }: { run: string | null }) {
  return run ? <RunAlone id={run} /> : <RunLists />;
}

export function robotsOfLiveRuns(runs: RunInfo[]): RobotStatus[] {
  const byRobot = new Map<string, (number | string)[]>();
  for (const r of runs) if (r.live) byRobot.set(r.robot, [...(byRobot.get(r.robot) ?? []), r.id]);
  return [...byRobot].map(([robot, ids]) => ({ robot, state: 'online', detail: 'in a live run', runs: ids }));
}

function RunLists() {
  // Known before any row shows, so a row opens on its canvas when it can.
  const [usecases, setUsecases] = useState<ReadonlySet<string> | null>(null);
  useEffect(() => { api.listUseCases().then((list) => setUsecases(new Set(list.map((u) => u.id))), () => setUsecases(new Set())); }, []);
  const [runs, setRuns] = useState<RunInfo[] | null>(null);
  const [robots, setRobots] = useState<RobotStatus[] | null>(null);
  const [error, setError] = useState<string | null>(null);

  const load = useCallback(() => {
    runsApi.list().then((r) => { setRuns(r); setError(null); }, (e) => setError(e instanceof ApiError ? e.message : 'The studio does not answer.'));
    // Without the status route (an older studio), the robots of the live runs are shown.
    runsApi.robotsStatus().then(setRobots, () => setRobots(null));
  }, []);
  const shownRobots = robots ?? robotsOfLiveRuns(runs ?? []);
  useEffect(() => {
    load();
    const timer = window.setInterval(load, LIST_REFRESH_MS);
    return () => window.clearInterval(timer);
  }, [load]);

  const stop = async (run: RunInfo) => {
    try { await runsApi.control(run.id, 'stop'); load(); } catch (e) { setError(e instanceof ApiError ? e.message : 'The run was not stopped.'); }
  };
  const live = (runs ?? []).filter((r) => r.live);
  const past = (runs ?? []).filter((r) => !r.live);
  return (
    <main className="runs-page" data-testid="runs-page">
      <h1>Runs</h1>
      {error && <p className="problem" role="alert" data-testid="runs-error">{error}</p>}
      <section aria-labelledby="robots-heading">
        <h2 id="robots-heading">Robots</h2>
        {shownRobots.length === 0 ? <p className="empty" data-testid="robots-empty">No robot seen: none is on a broker of the project's profiles, and no run is live.</p> : (
          <ul className="robots" data-testid="robots-status">
            {shownRobots.map((r) => (
              <li key={`${r.robot}-${r.link ?? ''}`} data-testid={`robot-${r.robot}`} data-state={r.state} className={`robot ${r.state}`}>
                <b>{r.robot}</b> <span className="state">{r.state}</span>
                {r.current && <span> · {r.current}</span>}
                {r.link && <small> · {r.link}</small>}
                {(r.runs ?? []).length > 0 && <span> · run {(r.runs ?? []).join(', ')}</span>}
              </li>
            ))}
          </ul>
        )}
      </section>
      <section aria-labelledby="live-heading">
        <h2 id="live-heading">Running now</h2>
        {runs === null || usecases === null ? <p>Loading…</p> : live.length === 0 ? <p className="empty" data-testid="live-empty">No run is going on.</p>
          : <RunTable runs={live} usecases={usecases} testid="live-runs" label="Runs going on now" onStop={(r) => void stop(r)} />}
      </section>
      <section aria-labelledby="history-heading">
        <h2 id="history-heading">History</h2>
        {runs === null || usecases === null ? null : past.length === 0 ? <p className="empty" data-testid="history-empty">No run has finished in this project yet.</p>
          : <RunTable runs={past} usecases={usecases} testid="history-runs" label="Past runs" />}
      </section>
    </main>
  );
}
