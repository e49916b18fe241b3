// Under the canvas while a run is shown: the scrubber (any event of the run,
// or follow the latest) and the timeline of what happened up to that moment.
import { useEffect, useRef, useState, type KeyboardEvent } from 'react';
import { countAtSeq, formatClock, isNotable, type EntryKind, type TimelineEntry, type TraceEvent } from './runs';
import type { RunSession } from './runSession';

const ICON: Record<EntryKind, string> = {
  run: '▶', plan: '☰', replan: '⟲', 'no-plan': '∅', fallback: '⤺', action: '◆', command: '→', variable: '≔', facts: '±',
  divergence: '⚠', checkpoint: '⚑', alert: '‼', robot: '⚙', warning: '!', stop: '■', goal: '✓', finished: '■',
};

// Which kinds each filter shows; the notable ones are always shown.
const FILTERS: { id: string; label: string; kinds: EntryKind[] }[] = [
  { id: 'commands', label: 'Commands', kinds: ['command'] },
  { id: 'variables', label: 'Variables', kinds: ['variable'] },
  { id: 'facts', label: 'Facts', kinds: ['facts'] },
  { id: 'actions', label: 'Actions', kinds: ['action'] },
];

function EntryHead({ entry }: { entry: TimelineEntry }) {
  return (
    <>
      <span className="t">{formatClock(entry.t_ms)}</span>
      <span className="icon" aria-hidden="true">{ICON[entry.kind]}</span>
      <span className="text">{entry.text}</span>
      {entry.kind === 'command' && entry.status && <span className={`cmd-status ${entry.status}`} data-testid="command-status">{entry.status}</span>}
      {entry.reason && entry.kind === 'command' && <span className="reason"> — {entry.reason}</span>}
      {entry.kind === 'facts' && (
        <span className="facts" data-testid="facts-changed">
          {entry.added?.map((f) => <span key={`a${f}`} className="add"> +{f}</span>)}
          {entry.deleted?.map((f) => <span key={`d${f}`} className="del"> −{f}</span>)}
          {entry.overruled?.length ? <span className="reason"> (sensed, overruling {entry.overruled.join(' ')})</span> : null}
        </span>
      )}
    </>
  );
}

// What does not fit on the entry's line (outside its button: lists are no button content).
function EntryDetails({ entry }: { entry: TimelineEntry }) {
  return (
    <>
      {entry.kind === 'divergence' && (entry.added?.length || entry.deleted?.length) ? (
        <div className="facts" data-testid="divergence-facts">
          caused by {[...(entry.added ?? []).map((f) => `+${f}`), ...(entry.deleted ?? []).map((f) => `−${f}`)].join(' ')}
        </div>
      ) : null}
      {(entry.kind === 'plan' || entry.kind === 'replan') && entry.plan && (
        <ol className="mini-plan" start={0}>{entry.plan.map((a, i) => <li key={i}><code>{a}</code></li>)}</ol>
      )}
    </>
  );
}

interface Props { session: RunSession }

export function Timeline({ session }: Props) {
  const { events, cursor, view, seek } = session;
  const [hidden, setHidden] = useState<Set<string>>(new Set());
  const list = useRef<HTMLOListElement>(null);
  const following = cursor === null;
  const hiddenKinds = new Set(FILTERS.filter((f) => hidden.has(f.id)).flatMap((f) => f.kinds));
  const entries = view.timeline.filter((e) => !hiddenKinds.has(e.kind));

  // While following, keep the newest entry in view.
  useEffect(() => {
    if (following && list.current) list.current.scrollTop = list.current.scrollHeight;
  }, [following, view.timeline.length]);

  const seekTo = (seq: number) => seek(countAtSeq(events, seq));
  const notable = (direction: 1 | -1) => {
    const at = cursor ?? events.length;
    const seqs = events.map((e, i) => ({ e, i })).filter(({ e }) => ['divergence', 'replan', 'checkpoint_recovery', 'fallback', 'alert', 'no_plan'].includes(e.event));
    const target = direction > 0 ? seqs.find(({ i }) => i + 1 > at) : [...seqs].reverse().find(({ i }) => i + 1 < at);
    if (target) seek(target.i + 1);
  };

  // ↑/↓ move between entries, Home/End to the first/last, Enter seeks (a focused
  // entry is a button).
  const onKey = (event: KeyboardEvent<HTMLOListElement>) => {
    const buttons = [...(list.current?.querySelectorAll<HTMLButtonElement>('button.entry') ?? [])];
    const index = buttons.indexOf(document.activeElement as HTMLButtonElement);
    let next = -1;
    if (event.key === 'ArrowDown') next = Math.min(buttons.length - 1, index + 1);
    else if (event.key === 'ArrowUp') next = Math.max(0, index - 1);
    else if (event.key === 'Home') next = 0;
    else if (event.key === 'End') next = buttons.length - 1;
    if (next >= 0 && buttons[next]) { event.preventDefault(); buttons[next].focus(); }
  };

  const at = cursor ?? events.length;
  const atEvent: TraceEvent | undefined = events[at - 1];
  return (
    <section className="bottom timeline-panel" data-testid="timeline-panel" aria-label="Run timeline">
      <div className="scrubber">
        <button data-testid="seek-prev-notable" title="Back to the previous divergence, replan or alert" aria-label="Previous divergence, replan or alert" onClick={() => notable(-1)}>«</button>
        <input type="range" data-testid="scrubber" aria-label="Moment of the run shown" min={0} max={events.length} value={at}
          aria-valuetext={atEvent ? `event ${at} of ${events.length}, ${formatClock(atEvent.t_ms)}: ${atEvent.event}` : 'the start'}
          onChange={(e) => { const n = Number(e.target.value); seek(n >= events.length && session.info?.live ? null : n); }} />
        <button data-testid="seek-next-notable" title="On to the next divergence, replan or alert" aria-label="Next divergence, replan or alert" onClick={() => notable(1)}>»</button>
        <span className="where" data-testid="scrubber-position" data-count={at}>
          {at}/{events.length} · {formatClock(atEvent?.t_ms ?? 0)}{atEvent ? ` · ${atEvent.event}` : ''}
        </span>
        <button data-testid="follow-live" className={following ? 'active' : ''} aria-pressed={following} onClick={() => seek(null)}
          title="Show the latest event as it comes">{session.info?.live ? 'Live' : 'End'}</button>
        <span className="filters" role="group" aria-label="Show in the timeline">
          {FILTERS.map((f) => (
            <label key={f.id} className="check inline">
              <input type="checkbox" data-testid={`timeline-filter-${f.id}`} checked={!hidden.has(f.id)}
                onChange={() => setHidden((h) => { const n = new Set(h); if (n.has(f.id)) n.delete(f.id); else n.add(f.id); return n; })} />
              {f.label}
            </label>
          ))}
        </span>
      </div>
      {entries.length === 0 ? <p className="empty" data-testid="timeline-empty">{events.length ? 'Nothing yet at this moment.' : 'Waiting for the first event…'}</p> : (
        <ol className="timeline" data-testid="timeline" ref={list} onKeyDown={onKey} aria-label="Events up to the moment shown">
          {entries.map((entry) => (
            <li key={entry.seq} className={`${entry.kind} ${isNotable(entry) ? 'notable' : ''}`} data-testid={`timeline-${entry.kind}`} data-seq={entry.seq}>
              <button className="entry" onClick={() => seekTo(entry.seq)} title="Show the run at this moment"><EntryHead entry={entry} /></button>
              <EntryDetails entry={entry} />
            </li>
          ))}
        </ol>
      )}
    </section>
  );
}
