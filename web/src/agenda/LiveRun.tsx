// The live view of a robot's mission: its run in the run history (the
// service records every run there), followed over SSE with the studio's
// timeline, as the runs page shows it.
import { useEffect, useMemo, useState } from 'react';
import { STATUS_TEXT } from '../RunPanel';
import { edgeIndex } from '../runs';
import { runsApi } from '../runsApi';
import { useRunSession } from '../runSession';
import { Timeline } from '../Timeline';
import { runOfMission, type Mission } from './agenda';

export function LiveRun({ mission, serial, canvasHref }: { mission: Mission; serial: number; canvasHref: (run: string, usecase: string) => string }) {
  const [run, setRun] = useState<string | null>(null);
  // Looked up again when the mission changes (a start, a resumption: a new run).
  useEffect(() => {
    let cancelled = false;
    runsApi.list(50).then((runs) => {
      if (cancelled) return;
      const found = runOfMission(runs, mission);
      if (found) setRun(String(found.id));
    }, () => {});
    return () => { cancelled = true; };
  }, [mission, serial]);
  const context = useMemo(() => ({ edges: edgeIndex(null), model: null, problem: '' }), []);
  const session = useRunSession(run, context);
  const status = session.view.finished ? session.view.status : session.info?.live === false ? session.info.status : 'running';
  return (
    <section className="live-run" data-testid="live-run" data-mission={mission.id} aria-label={`Live view of ${mission.label}`}>
      <header>
        <b>{mission.label}</b>
        {run ? (
          <>
            <span className="run-status" data-testid="live-run-status" data-status={status}>{STATUS_TEXT[status] ?? status}</span>
            <a href={canvasHref(run, mission.request.usecase)} data-testid="live-run-open">Open on its drawing</a>
          </>
        ) : <span className="run-status" data-testid="live-run-status" data-status="waiting">waiting for its run…</span>}
      </header>
      {run && <Timeline session={session} />}
    </section>
  );
}
