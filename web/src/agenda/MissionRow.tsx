// One mission in a queue or on a robot: what it is, when, its state, and the
// controls that apply to it (pause or resume, cancel, a new priority).
import { useState } from 'react';
import { isFinal, STATE_TEXT, type Mission } from './agenda';

export interface MissionActions {
  cancel: (m: Mission) => void;
  pause: (m: Mission) => void;
  resume: (m: Mission) => void;
  priority: (m: Mission, priority: number) => void;
}

const clock = (iso: string | null | undefined) => {
  if (!iso) return '';
  const d = new Date(iso);
  return Number.isNaN(d.getTime()) ? iso : d.toLocaleTimeString([], { hour: '2-digit', minute: '2-digit' });
};

export function MissionRow({ mission, actions }: { mission: Mission; actions: MissionActions }) {
  // What is typed in the priority box; null shows the mission's own (also after it changed).
  const [typed, setTyped] = useState<string | null>(null);
  const priority = typed ?? String(mission.priority);
  const final = isFinal(mission.state);
  const when = mission.state === 'running' ? `since ${clock(mission.started_at)}`
    : final ? clock(mission.finished_at) : mission.request.earliest_start ? `at ${clock(mission.request.earliest_start)}` : 'as soon as possible';
  const changed = priority.trim() !== String(mission.priority) && /^-?\d+$/.test(priority.trim());
  return (
    <li className={`mission ${mission.state}`} data-testid={`mission-${mission.id}`} data-state={mission.state} data-label={mission.label}>
      <span className="label">{mission.label}</span>
      <span className="when">{when}</span>
      <span className={`state ${mission.state}`} data-testid={`mission-state-${mission.id}`}>
        {STATE_TEXT[mission.state] ?? mission.state}{mission.pause_requested && mission.state === 'running' ? ' (pausing)' : ''}
      </span>
      {mission.outcome && (final || mission.state === 'suspended') && <span className="outcome">{mission.outcome}</span>}
      {!final && (
        <span className="controls" role="group" aria-label={`Change ${mission.label}`}>
          {mission.state === 'paused'
            ? <button data-testid={`resume-${mission.id}`} onClick={() => actions.resume(mission)}>Resume</button>
            : mission.state === 'running' && <button data-testid={`pause-${mission.id}`} onClick={() => actions.pause(mission)}>Pause</button>}
          <button data-testid={`cancel-${mission.id}`} onClick={() => actions.cancel(mission)}>Cancel</button>
          <form className="priority" onSubmit={(e) => { e.preventDefault(); if (changed) { actions.priority(mission, Number(priority.trim())); setTyped(null); } }}>
            <label>
              Priority
              <input type="number" min={-1000} max={1000} step={1} data-testid={`priority-${mission.id}`} value={priority}
                aria-label={`Priority of ${mission.label}`} onChange={(e) => setTyped(e.target.value)} />
            </label>
            <button type="submit" data-testid={`priority-set-${mission.id}`} disabled={!changed}>Set</button>
          </form>
        </span>
      )}
    </li>
  );
}
