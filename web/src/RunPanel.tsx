// Right of the canvas while running: start a simulation of the saved use case
// (scenario, speed, paused), control it (pause, step one command, stop, speed),
// change its world (InjectControls), record it as a scenario, export its trace.
import { useEffect, useState } from 'react';
import { api, ApiError } from './api';
import { InjectControls } from './InjectControls';
import './runs.css';
import { formatClock, formatDuration, parseVariables, type Variable } from './runs';
import { runsApi, type ScenarioEntry, type Speed } from './runsApi';
import type { RunSession } from './runSession';

interface Props {
  usecase: string;
  problem: string;
  robot: string;
  dirty: boolean;
  session: RunSession;
  onOpenRun: (id: string | null) => void;
  onClose: () => void;
}

const SPEEDS: { speed: Speed; label: string; title: string }[] = [
  { speed: 1, label: '×1', title: 'Real time' },
  { speed: 10, label: '×10', title: 'Ten times faster' },
  { speed: 0, label: 'max', title: 'As fast as possible' },
];

export const STATUS_TEXT: Record<string, string> = {
  running: 'running', 'goals-reached': 'goals reached', 'fallback-reached': 'fallback reached', failed: 'failed',
  stopped: 'stopped', interrupted: 'interrupted',
};

function SpeedChoice({ value, onChange, disabled, testid }: { value: Speed; onChange: (s: Speed) => void; disabled?: boolean; testid: string }) {
  return (
    // A radio group as ARIA has it: one stop for Tab (the chosen speed), the arrow keys choose another.
    <span className="speed" role="radiogroup" aria-label="Speed of the simulated clock"
      onKeyDown={(e) => {
        const step = e.key === 'ArrowRight' || e.key === 'ArrowDown' ? 1 : e.key === 'ArrowLeft' || e.key === 'ArrowUp' ? -1 : 0;
        if (step === 0 || disabled) return;
        e.preventDefault();
        const next = (Math.max(0, SPEEDS.findIndex((s) => s.speed === value)) + step + SPEEDS.length) % SPEEDS.length;
        onChange(SPEEDS[next].speed);
        (e.currentTarget.children[next] as HTMLElement | undefined)?.focus();
      }}>
      {SPEEDS.map((s) => (
        <button key={s.speed} role="radio" aria-checked={value === s.speed} className={value === s.speed ? 'active' : ''} title={s.title}
          tabIndex={value === s.speed ? 0 : -1} data-testid={`${testid}-${s.speed}`} disabled={disabled} onClick={() => onChange(s.speed)}>{s.label}</button>
      ))}
    </span>
  );
}

export function RunPanel({ usecase, problem, robot, dirty, session, onOpenRun, onClose }: Props) {
  const [scenarios, setScenarios] = useState<ScenarioEntry[]>([]);
  const [scenario, setScenario] = useState('');
  const [speed, setSpeed] = useState<Speed>(10);
  const [paused, setPaused] = useState(false);
  const [variables, setVariables] = useState<Variable[]>([]);
  const [problemText, setProblemText] = useState<string | null>(null);
  const [recordName, setRecordName] = useState('');
  const [recorded, setRecorded] = useState<string | null>(null);
  const [starting, setStarting] = useState(false);

  useEffect(() => { runsApi.scenarios().then(setScenarios, () => setScenarios([])); }, [recorded]);
  useEffect(() => {
    if (!robot) { setVariables([]); return; }
    api.readRobot(robot).then((doc) => setVariables(parseVariables(doc.files.find((f) => f.name === 'Variables.csv')?.text ?? '')),
      () => setVariables([]));
  }, [robot]);
  useEffect(() => { setRecorded(null); setProblemText(null); }, [session.id]);

  const start = async () => {
    setStarting(true);
    setProblemText(null);
    try {
      const r = await runsApi.start({ usecase, problem: problem || undefined, scenario: scenario || null, speed, paused });
      onOpenRun(String(r.id));
    } catch (error) {
      setProblemText(error instanceof ApiError ? error.message : 'The simulation did not start.');
    } finally { setStarting(false); }
  };

  const record = async () => {
    if (!session.id || !recordName.trim()) return;
    try {
      const r = await runsApi.recordScenario(session.id, recordName.trim());
      setRecorded(r.file);
      setProblemText(null);
    } catch (error) {
      setProblemText(error instanceof ApiError ? error.message : 'The scenario was not saved.');
    }
  };

  const { info, view, sim } = session;
  const live = !!info?.live && !view.finished;
  const controllable = live && !!info?.controllable;
  const status = view.finished ? view.status : info?.status ?? 'running';

  return (
    <aside className="inspector run-panel" data-testid="run-panel" aria-label="Run">
      <section>
        <div className="row">
          <h3>{session.id ? `Run ${session.id}` : 'Simulate'}</h3>
          <button className="link push-right" data-testid="run-close" onClick={onClose}>Back to editing</button>
        </div>
        {!session.id ? (
          <>
            <p className="help">Runs the saved use case on the simulated robot{problem ? ` (problem “${problem}”)` : ''}.</p>
            <label>Scenario
              <select data-testid="run-scenario" value={scenario} onChange={(e) => setScenario(e.target.value)}>
                <option value="">none (an empty world)</option>
                {scenarios.map((s) => <option key={s.id} value={s.id}>{s.id}</option>)}
              </select>
            </label>
            <div className="row">Speed <SpeedChoice value={speed} onChange={setSpeed} testid="run-speed" /></div>
            <label className="check"><input type="checkbox" data-testid="run-paused" checked={paused} onChange={(e) => setPaused(e.target.checked)} /> start paused (then step one command at a time)</label>
            {dirty && <p className="problem" data-testid="run-unsaved">Save your changes first: the simulation runs the saved use case.</p>}
            <button className="primary" data-testid="run-start" disabled={dirty || starting} onClick={() => void start()}>▶ Start the simulation</button>
          </>
        ) : (
          <>
            <dl className="run-facts">
              <dt>Status</dt><dd data-testid="run-status" data-status={status}>{STATUS_TEXT[status] ?? status}{info?.reason ? `: ${info.reason}` : ''}</dd>
              <dt>Clock</dt><dd data-testid="run-clock">{formatClock(view.t_ms)}{sim && live ? ` · ${sim.paused ? 'paused' : 'running'}` : ''}</dd>
              <dt>Plans</dt><dd data-testid="run-counts">{view.plans} ({view.replans} replan{view.replans === 1 ? '' : 's'}), {view.alerts} alert{view.alerts === 1 ? '' : 's'}</dd>
              <dt>From</dt><dd>{info?.origin ?? '—'} · {info?.robot ?? robot}{info && !live ? ` · ${formatDuration(info.duration_s)}` : ''}</dd>
              {view.action && <><dt>Doing</dt><dd data-testid="run-action">{view.step !== null ? `${view.step}: ` : ''}{view.action}</dd></>}
            </dl>
            {live && (
              <div className="row run-controls" role="toolbar" aria-label="Run controls">
                {controllable && (sim?.paused
                  ? <button data-testid="run-resume" onClick={() => void session.control('resume')}>▶ Resume</button>
                  : <button data-testid="run-pause" onClick={() => void session.control('pause')}>❚❚ Pause</button>)}
                {controllable && <button data-testid="run-step" title="Let the next command finish, then pause" onClick={() => void session.control('step')}>› Step</button>}
                <button data-testid="run-stop" className="danger-inline" onClick={() => void session.control('stop')}>■ Stop</button>
              </div>
            )}
            {controllable && (
              <div className="row">Speed <SpeedChoice value={sim?.speed ?? 1} onChange={(s) => void session.control('speed', s)} testid="run-set-speed" /></div>
            )}
            {session.error && <p className="problem" role="alert" data-testid="run-error" onClick={session.clearError}>{session.error}</p>}
            <div className="row">
              <a className="download" data-testid="run-export" href={runsApi.traceUrl(session.id)} download={`run-${session.id}.jsonl`}>Export the trace (JSON lines)</a>
            </div>
            {info?.origin === 'studio' && (
              <div className="record">
                <label htmlFor="record-name">Record this as a scenario</label>
                <div className="row">
                  <input id="record-name" data-testid="record-name" placeholder="scenario name" value={recordName}
                    onChange={(e) => setRecordName(e.target.value)} onKeyDown={(e) => { if (e.key === 'Enter') void record(); }} />
                  <button data-testid="record-scenario" disabled={!recordName.trim()} onClick={() => void record()}>Record</button>
                </div>
                {recorded && <p className="help" data-testid="record-done" role="status">Saved as {recorded}.</p>}
              </div>
            )}
            <button data-testid="run-new" onClick={() => onOpenRun(null)}>New simulation</button>
          </>
        )}
        {problemText && <p className="problem" role="alert" data-testid="run-problem">{problemText}</p>}
      </section>
      {controllable && (
        <InjectControls variables={variables} values={view.variables} disabled={!live}
          commandRunning={view.timeline.some((e) => e.kind === 'command' && (e.status === 'running' || e.status === 'sent'))}
          onInject={session.inject} />
      )}
    </aside>
  );
}
