// Optio Studio: pick or create a use case, draw it, see its diagnostics, its
// PDDL and its plan update as you edit, and save it (with conflict detection).
import { lazy, memo, Suspense, useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { api, ApiError, CLIENT_ID, type Diagnostic, type PlanInfo, type RefreshResult, type RobotEntry, type UseCaseEntry } from './api';
import { BottomPanel, type Tab } from './BottomPanel';
import type { Selection } from './Canvas';
import { inWords } from './conflicts';
import { Inspector } from './Inspector';
import { diagnosticTarget, targetWords } from './diagnosticTarget';
import { robotChanged, useRobotRevision } from './robotRevision';
import { Sidebar, type SidebarFocus } from './Sidebar';
import { addEdge, addStateAfter, compiledEdges, factWords, emptyUseCase, historyOf, push, redo, remapSelection, renameEdge, renameState, slug, undo, updateState, type History, type UseCase } from './model';
import { RunHistory } from './RunHistory';
import { RunPanel } from './RunPanel';
import { edgeIndex, runRoute } from './runs';
import { useRunSession } from './runSession';
import { Timeline } from './Timeline';
import { UseCaseActions } from './UseCaseActions';

// The heavy parts load on demand, so the first screen needs only React and the
// studio's own code: the drawing (React Flow) when a use case opens, dagre on Arrange.
const Canvas = lazy(() => import('./Canvas'));
const AgendaPage = lazy(() => import('./agenda/AgendaPage'));
const loadLayout = () => import('./layout');
// Re-rendered only when its props change (not on every event of a run shown beside it).
const SidebarPanel = memo(Sidebar);

interface Open { id: string; revision: string; saved: string }
interface Conflict { yours: string; current: string }

// Short enough that an edit shows its diagnostics and plan within the 150 ms target,
// long enough to coalesce a burst of keystrokes into one request.
const REFRESH_DELAY_MS = 50;

// The use case a page address opens ('' for none): #/usecase/ID, also its run view #/usecase/ID/run/...
function hashIdOf(hash: string): string {
  const m = /^#\/usecase\/([A-Za-z0-9_-]+)/.exec(hash);
  return m ? m[1] : '';
}

function currentHashId(): string {
  return hashIdOf(window.location.hash);
}

export function App() {
  const [entries, setEntries] = useState<UseCaseEntry[] | null>(null);
  const [robots, setRobots] = useState<RobotEntry[]>([]);
  const [open, setOpen] = useState<Open | null>(null);
  const [history, setHistory] = useState<History<UseCase> | null>(null);
  const [selection, setSelection] = useState<Selection | null>(null);
  const [problem, setProblem] = useState('');
  const [result, setResult] = useState<RefreshResult | null>(null);
  const [plan, setPlan] = useState<PlanInfo | null>(null);
  const [showPlan, setShowPlan] = useState(false);
  const [tab, setTab] = useState<Tab>('diagnostics');
  const [busy, setBusy] = useState(false);
  const [refreshes, setRefreshes] = useState(0);
  const [layoutSerial, setLayoutSerial] = useState(0);
  const [focus, setFocus] = useState<{ id: string; serial: number } | null>(null);
  const [message, setMessage] = useState<{ kind: 'error' | 'info'; text: string } | null>(null);
  const [conflict, setConflict] = useState<Conflict | null>(null);
  const [staleNotice, setStaleNotice] = useState(false);
  const [newName, setNewName] = useState('');
  const [newRobot, setNewRobot] = useState('');
  const [hashId, setHashId] = useState(currentHashId());
  const [hash, setHash] = useState(window.location.hash);
  const [plainWords, setPlainWords] = useState(false);
  const [sidebarFocus, setSidebarFocus] = useState<SidebarFocus | null>(null);
  const model = history?.present ?? null;
  const dirty = !!open && !!model && JSON.stringify(model) !== open.saved;
  const refreshSeq = useRef(0);

  const reportError = (error: unknown) => {
    const text = error instanceof ApiError ? error.message : 'Something went wrong in the studio. Try again, or reload the page.';
    setMessage({ kind: 'error', text });
  };

  const loadList = useCallback(() => {
    api.listUseCases().then(setEntries, reportError);
    api.listRobots().then(setRobots, reportError);
  }, []);
  useEffect(loadList, [loadList]);

  // Back, Forward or a link to another use case with unsaved edits: ask first, and stay if told to.
  const dirtyRef = useRef(false);
  const hashRef = useRef(window.location.hash);
  useEffect(() => { dirtyRef.current = dirty; }, [dirty]);
  useEffect(() => {
    const onHash = () => {
      // Unsaved edits: leaving the use case (not its run view) asks first.
      if (dirtyRef.current && currentHashId() !== hashIdOf(hashRef.current) &&
          !window.confirm('Leave without saving your changes?')) {
        window.history.pushState(null, '', hashRef.current || '#/');
        return;
      }
      hashRef.current = window.location.hash;
      setHashId(currentHashId());
      setHash(window.location.hash);
    };
    window.addEventListener('hashchange', onHash);
    return () => window.removeEventListener('hashchange', onHash);
  }, []);

  // Open the use case named in the URL.
  useEffect(() => {
    if (!hashId) { setOpen(null); setHistory(null); return; }
    api.readUseCase(hashId).then((doc) => {
      if (!doc.model) {
        setMessage({ kind: 'error', text: `This use case file cannot be read: line ${doc.parse_error?.line}, column ${doc.parse_error?.column}: ${doc.parse_error?.message}. Fix it in a text editor.` });
        return;
      }
      setOpen({ id: doc.id, revision: doc.revision, saved: JSON.stringify(doc.model) });
      setHistory(historyOf(doc.model));
      setSelection(null);
      setPlan(null);
      setShowPlan(false);
      setResult(null);
      setConflict(null);
      setStaleNotice(false);
      setProblem(doc.model.problems?.[0]?.name ?? '');
      setMessage(null);
      loadList();  // the file may have appeared outside the studio (copied in, git pull)
    }, (error) => { reportError(error); window.location.hash = ''; });
  }, [hashId, loadList]);

  // Other tabs' saves: warn that this copy is stale before the save is refused.
  useEffect(() => api.events((type, data) => {
    if (data.kind === 'usecase') loadList();
    if (data.kind === 'robot' && typeof data.id === 'string') robotChanged(data.id);
    if (type === 'saved' && data.client !== CLIENT_ID && open && data.id === open.id && data.revision !== open.revision) setStaleNotice(true);
  }), [open, loadList]);

  const change = useCallback((next: UseCase) => {
    setHistory((h) => (h ? push(h, next) : h));
    // "Saved." goes once there are changes again, so it never stands beside "unsaved changes".
    setMessage((m) => (m?.kind === 'info' ? null : m));
  }, []);

  // Diagnostics, generated files and plan, refreshed shortly after each edit
  // and after a save of the robot's catalogues.
  const robotRevision = useRobotRevision(model?.robot);
  useEffect(() => {
    if (!model || !open) return;
    const seq = ++refreshSeq.current;
    setBusy(true);
    const timer = window.setTimeout(() => {
      api.refresh(open.id, model, problem).then((r) => {
        if (seq !== refreshSeq.current) return;
        setResult(r);
        setBusy(false);
        setRefreshes((n) => n + 1);
        if (showPlan) setPlan(r.plan);
      }, (error) => { if (seq === refreshSeq.current) { setBusy(false); reportError(error); } });
    }, REFRESH_DELAY_MS);
    return () => window.clearTimeout(timer);
  }, [model, open, problem, showPlan, robotRevision]);

  const save = useCallback(async (overwriteRevision?: string) => {
    if (!open || !model) return;
    try {
      const saved = await api.saveUseCase(open.id, overwriteRevision ?? open.revision, model);
      setOpen({ id: open.id, revision: saved.revision, saved: JSON.stringify(model) });
      setConflict(null);
      setStaleNotice(false);
      setMessage({ kind: 'info', text: 'Saved.' });
    } catch (error) {
      if (error instanceof ApiError && error.status === 409) {
        setConflict({ yours: String(error.details.your_revision ?? ''), current: String(error.details.current_revision ?? '') });
      } else reportError(error);
    }
  }, [open, model]);

  const runPlan = useCallback(async () => {
    if (!open || !model) return;
    setShowPlan(true);
    setTab('plan');
    try {
      const r = await api.plan(open.id, model, problem);
      setPlan(r.plan);
    } catch (error) { reportError(error); }
  }, [open, model, problem]);

  // Shortcuts: Ctrl+S save, Ctrl+Z / Ctrl+Shift+Z (or Ctrl+Y) undo/redo, Ctrl+Enter plan.
  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      if (!(event.ctrlKey || event.metaKey)) return;
      const key = event.key.toLowerCase();
      const inText = event.target instanceof HTMLInputElement || event.target instanceof HTMLTextAreaElement;
      if (key === 's') { event.preventDefault(); void save(); }
      else if (key === 'enter') { event.preventDefault(); void runPlan(); }
      else if (!inText && key === 'z' && !event.shiftKey) { event.preventDefault(); setHistory((h) => (h ? undo(h) : h)); }
      else if (!inText && (key === 'y' || (key === 'z' && event.shiftKey))) { event.preventDefault(); setHistory((h) => (h ? redo(h) : h)); }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [save, runPlan]);

  // A warning before leaving with unsaved changes.
  useEffect(() => {
    const onLeave = (event: BeforeUnloadEvent) => { if (dirty) { event.preventDefault(); event.returnValue = ''; } };
    window.addEventListener('beforeunload', onLeave);
    return () => window.removeEventListener('beforeunload', onLeave);
  }, [dirty]);

  // What the server compiled each arrow to: the arrows show this, never a guess.
  const compiled = useMemo(() => compiledEdges(result?.edges), [result]);
  const factText = useMemo(() => (plainWords && model ? (f: string) => factWords(model, f) : undefined), [plainWords, model]);
  const errorElements = useMemo(() => new Set((result?.diagnostics ?? []).filter((d) => d.severity === 'error' && d.element).map((d) => d.element)), [result]);
  const planSteps = useMemo(() => {
    const map = new Map<string, number[]>();
    if (showPlan && plan) for (const s of plan.steps) if (s.edge) map.set(s.edge, [...(map.get(s.edge) ?? []), s.index]);
    return map;
  }, [plan, showPlan]);
  const plannedStates = useMemo(() => {
    const set = new Set<string>();
    if (showPlan && plan) for (const s of plan.steps) { if (s.source) set.add(s.source); if (s.target) set.add(s.target); }
    return set;
  }, [plan, showPlan]);

  // Running (RunPanel, Timeline, RunHistory): the run shown replaces the plan on the canvas.
  const route = runRoute(hash);
  const running = route.page === 'usecase' && route.running && !!open;
  const manifest = result?.files.find((f) => f.kind === 'manifest')?.text;
  const edges = useMemo(() => edgeIndex(manifest), [manifest]);
  const runId = running && route.page === 'usecase' ? route.run : null;
  const [runProblem, setRunProblem] = useState('');
  const runContext = useMemo(() => ({ edges, model, problem: runProblem || problem }), [edges, model, runProblem, problem]);
  const session = useRunSession(runId, runContext);
  useEffect(() => setRunProblem(session.info?.problem ?? ''), [session.info?.problem]);
  const showRun = running && !!runId;
  const runHashOf = (id: string | null) => (open ? `#/usecase/${open.id}/run${id ? `/${id}` : ''}` : '#/');

  const onDiagnostic = (d: Diagnostic) => {
    if (!model) return;
    const target = diagnosticTarget(model, d);
    if (target?.kind === 'state' || target?.kind === 'edge') setSelection({ kind: target.kind, id: target.id });
    if (target?.kind === 'state') setFocus((f) => ({ id: target.id, serial: (f?.serial ?? 0) + 1 }));
    if (target?.kind === 'problem') setProblem(target.name);
    if (target?.kind === 'sidebar' || target?.kind === 'catalogue') setSidebarFocus((f) => ({ target, serial: (f?.serial ?? 0) + 1 }));
  };
  // A box or arrow named in place may take an id from its name (model.ts renameState):
  // what the canvas selects next, with the old id, is mapped to the new one.
  const modelRef = useRef(model);
  useEffect(() => { modelRef.current = model; }, [model]);
  const renamedIds = useRef(new Map<string, string>());
  const onRenameState = useCallback((id: string, label: string) => {
    if (modelRef.current) { const made = renameState(modelRef.current, id, label); if (made.id !== id) renamedIds.current.set(id, made.id); }
    setHistory((h) => (h ? push(h, renameState(h.present, id, label).model) : h));
  }, []);
  // Each rename is followed by the selection it leads to: the ids are mapped once, then forgotten.
  const onCanvasSelect = useCallback((next: Selection | null) => {
    const mapped = remapSelection(next, renamedIds.current);
    renamedIds.current = new Map();
    setSelection(mapped);
  }, []);
  const onMove = useCallback((moves: { id: string; x: number; y: number }[]) => {
    setHistory((h) => {
      if (!h) return h;
      let next = h.present;
      for (const m of moves) next = updateState(next, m.id, { position: { x: m.x, y: m.y } });
      return push(h, next);
    });
  }, []);
  const onConnect = useCallback((source: string, target: string) => {
    setHistory((h) => {
      if (!h) return h;
      // A placeholder name and id: the name is typed in place, and the id follows it (model.ts renameEdge).
      const made = addEdge(h.present, source, target, 'new_action');
      setSelection({ kind: 'edge', id: made.id, rename: true });
      return push(h, made.model);
    });
  }, []);
  // A drag to an empty place: a new box with the source's facts; type its name, then its arrow's.
  const onConnectNew = useCallback((source: string, position: { x: number; y: number }) => {
    setHistory((h) => {
      if (!h) return h;
      const made = addStateAfter(h.present, source, position);
      setSelection({ kind: 'state', id: made.id, rename: true, then: { kind: 'edge', id: made.edge, rename: true, then: { kind: 'state', id: made.id } } });
      return push(h, made.model);
    });
  }, []);
  const onRenameEdge = useCallback((id: string, name: string) => {
    if (modelRef.current) { const made = renameEdge(modelRef.current, id, name); if (made.id !== id) renamedIds.current.set(id, made.id); }
    setHistory((h) => (h ? push(h, renameEdge(h.present, id, name).model) : h));
  }, []);

  const createUseCase = async () => {
    const id = slug(newName);
    if (!newName.trim()) return;
    try {
      await api.createUseCase(id, emptyUseCase(id, newRobot || robots[0]?.name || ''));
      setNewName('');
      window.location.hash = `#/usecase/${id}`;
      loadList();
    } catch (error) { reportError(error); }
  };

  const reloadTheirs = () => {
    if (!open) return;
    setConflict(null);
    setHashId('');
    setTimeout(() => setHashId(open.id), 0);
  };

  return (
    <div className="app">
      <header>
        <a className="brand" href="#/">Optio Studio</a>
        <select data-testid="usecase-select" value={open?.id ?? ''} onChange={(e) => { window.location.hash = e.target.value ? `#/usecase/${e.target.value}` : '#/'; }}>
          <option value="">Use cases…</option>
          {(entries ?? []).map((u) => <option key={u.id} value={u.id}>{u.id}</option>)}
        </select>
        {open && model && (
          <>
            <button data-testid="undo" title="Undo (Ctrl+Z)" disabled={!history?.past.length} onClick={() => setHistory((h) => (h ? undo(h) : h))}>↶ Undo</button>
            <button data-testid="redo" title="Redo (Ctrl+Shift+Z)" disabled={!history?.future.length} onClick={() => setHistory((h) => (h ? redo(h) : h))}>↷ Redo</button>
            <button data-testid="layout" title="Arrange the boxes automatically" onClick={() => { void loadLayout().then(({ autoLayout }) => { change(autoLayout(model, compiled)); setLayoutSerial((n) => n + 1); }); }}>Arrange</button>
            <button data-testid="save" title="Save (Ctrl+S)" className={dirty ? 'primary' : ''} onClick={() => void save()}>{dirty ? 'Save' : 'Saved'}</button>
            <button data-testid="plan-button" className="plan-button" title="Plan (Ctrl+Enter)" onClick={() => void runPlan()}>▶ Plan</button>
            <a className={`simulate ${running ? 'active' : ''}`} data-testid="simulate" href={running ? `#/usecase/${open.id}` : runHashOf(null)}
              title="Run the saved use case on the simulated robot">{running ? '✎ Edit' : '▷ Simulate'}</a>
            <a className="download" data-testid="download-bundle" href={api.bundleUrl(open.id)} title="Download the compiled files (saved version)">Download bundle</a>
            <button data-testid="words-toggle" aria-pressed={plainWords} title="Show facts in plain words or as PDDL" onClick={() => setPlainWords((w) => !w)}>{plainWords ? 'PDDL' : 'Plain words'}</button>
            <UseCaseActions id={open.id} revision={open.revision} model={model} dirty={dirty}
              onOpen={(next) => { dirtyRef.current = false; setOpen(null); loadList(); window.location.hash = next ? `#/usecase/${next}` : '#/'; }}
              onError={(text) => setMessage({ kind: 'error', text })} />
            <span className="status" data-testid="save-status">{dirty ? 'unsaved changes' : 'all changes saved'}</span>
          </>
        )}
        <a className="runs-link" data-testid="runs-link" href="#/runs">Runs</a>
        <a className="runs-link" data-testid="agenda-link" href="#/agenda">Agenda</a>
      </header>
      {message && (
        <div className={`message ${message.kind}`} data-testid={`message-${message.kind}`} onClick={() => setMessage(null)}>{message.text}</div>
      )}
      {conflict && (
        <div className="message conflict" data-testid="conflict-banner">
          <b>This use case was saved from another tab or window</b> since you opened it (your version {conflict.yours.slice(0, 8)}, saved version {conflict.current.slice(0, 8)}). Nothing was overwritten.
          <button data-testid="conflict-reload" onClick={reloadTheirs}>Load the saved version (drop my changes)</button>
          <button data-testid="conflict-overwrite" onClick={() => void save(conflict.current)}>Keep my version (overwrite)</button>
        </div>
      )}
      {staleNotice && !conflict && (
        <div className="message info" data-testid="stale-notice">Someone saved this use case in another tab. Saving now will ask you which version to keep.</div>
      )}
      {/^#\/agenda\/?$/.test(hash) ? <Suspense fallback={<p>Loading the agenda…</p>}><AgendaPage /></Suspense>
        : route.page === 'runs' ? <RunHistory run={route.run} /> : !open || !model ? (
        <main className="home" data-testid="home">
          <h1>Design what your robot does</h1>
          {entries === null ? <p>Loading…</p> : entries.length === 0 ? (
            <p data-testid="home-empty">This project has no use cases yet. Give your first one a name to start.</p>
          ) : (
            <ul className="usecases" data-testid="usecase-list">
              {entries.map((u) => <li key={u.id}><a data-testid={`open-${u.id}`} href={`#/usecase/${u.id}`}>{u.id}</a></li>)}
            </ul>
          )}
          <p><a href="#/runs" data-testid="home-runs">Runs: what the robots do now, and the history</a></p>
          <div className="row new-usecase">
            <input data-testid="new-usecase-name" placeholder="Name of a new use case, e.g. announcer" value={newName} onChange={(e) => setNewName(e.target.value)} onKeyDown={(e) => e.key === 'Enter' && void createUseCase()} />
            <select data-testid="new-usecase-robot" value={newRobot || robots[0]?.name || ""} onChange={(e) => setNewRobot(e.target.value)}>
              {robots.length === 0 && <option value="">no robot</option>}
              {robots.map((r) => <option key={r.name} value={r.name}>robot: {r.name}</option>)}
            </select>
            <button data-testid="new-usecase-create" onClick={() => void createUseCase()}>Create</button>
          </div>
        </main>
      ) : (
        <div className="workspace">
          <SidebarPanel model={model} robots={robots} onChange={change} focus={sidebarFocus} />
          <div className="center">
            <Suspense fallback={<div className="canvas loading" data-testid="canvas-loading">Loading the drawing…</div>}>
              <Canvas model={model} selection={selection} errorElements={errorElements} compiled={compiled} factText={factText}
                planSteps={showRun ? session.view.planSteps : planSteps} plannedStates={showRun ? session.view.plannedStates : plannedStates}
                currentEdge={showRun ? session.view.currentEdge : null} currentState={showRun ? session.view.currentState : null}
                onSelect={onCanvasSelect} onMove={onMove} onConnect={onConnect} onConnectNew={onConnectNew} onRenameState={onRenameState} onRenameEdge={onRenameEdge} focus={focus} layoutSerial={layoutSerial} />
            </Suspense>
            {showRun ? <Timeline session={session} /> : <BottomPanel words={(text) => inWords(model, text)} about={(d) => targetWords(model, d)} refreshes={refreshes} tab={tab} onTab={setTab} result={result} plan={plan} problem={problem} busy={busy} onDiagnostic={onDiagnostic}
              onStep={(edge) => edge && setSelection({ kind: 'edge', id: edge })} />}
          </div>
          {running ? (
            <RunPanel usecase={open.id} problem={problem} robot={model.robot ?? ''} dirty={dirty} session={session}
              onOpenRun={(id) => { window.location.hash = runHashOf(id); }} onClose={() => { window.location.hash = `#/usecase/${open.id}`; }} />
          ) : <Inspector model={model} compiled={compiled} diagnostics={result?.diagnostics ?? []} selection={selection} problem={problem} onChange={change} onSelect={setSelection} onProblem={setProblem} />}
        </div>
      )}
    </div>
  );
}
