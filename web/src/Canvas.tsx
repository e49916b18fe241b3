// The drawing: partial states as boxes listing their facts, actions as edges
// labelled with their name and changes. Drag from a box's right handle to
// another box (its handle or anywhere on it) to add an action, or to an empty
// place to add a new box after it; drag boxes to move them. Double-click a
// box's or an arrow's title to rename it in place.
import { memo, useCallback, useEffect, useMemo, useRef, useState } from 'react';
import {
  Background, BaseEdge, Controls, EdgeLabelRenderer, getBezierPath, Handle, MiniMap, Position, ReactFlow,
  applyNodeChanges, type Connection, type EdgeProps, type FinalConnectionState, type Node, type NodeChange, type NodeProps, type Edge as FlowEdge,
  type ReactFlowInstance, ReactFlowProvider,
} from '@xyflow/react';
import '@xyflow/react/dist/style.css';
import { stateBoxSize, placeLabels, type Rect } from './geometry';
import { edgeArguments, edgeChanges, edgeNeedsRule, labelRequests, optionColours, slug, type CompiledEdges, type UseCase } from './model';

// What is selected. `rename` opens its title for typing in place (a box or an
// arrow just drawn); `then` is selected (and renamed, if it says so) once that
// title is confirmed with Enter: a new box, then its arrow, then the box again.
export interface Selection { kind: 'state' | 'edge'; id: string; rename?: boolean; then?: Selection }

// How a title edit ended: Enter confirms and moves on, a click elsewhere only confirms, Escape drops it.
type TitleEnd = 'enter' | 'blur' | 'escape';

// A title typed in place: starts with the current text selected, so typing replaces it.
function TitleInput({ value, testId, list, onEnd }: { value: string; testId: string; list?: string; onEnd: (text: string, how: TitleEnd) => void }) {
  const [text, setText] = useState(value);
  const done = useRef(false);
  const input = useRef<HTMLInputElement>(null);
  // Focused once it can be: React Flow keeps a new box hidden until it has measured
  // it, and a hidden field takes no focus. Tried on each frame, for at most a second.
  useEffect(() => {
    let frame = 0;
    let tries = 0;
    const attempt = () => {
      const field = input.current;
      if (!field) return;
      field.focus();
      if (document.activeElement === field) { field.select(); return; }
      if (++tries < 60) frame = window.requestAnimationFrame(attempt);
    };
    frame = window.requestAnimationFrame(attempt);
    return () => window.cancelAnimationFrame(frame);
  }, []);
  const end = (how: TitleEnd) => { if (done.current) return; done.current = true; onEnd(text, how); };
  return (
    <input
      ref={input}
      className="nodrag nopan title-input"
      data-testid={testId}
      aria-label="New name"
      list={list}
      value={text}
      onChange={(e) => setText(e.target.value)}
      onBlur={() => end('blur')}
      onKeyDown={(e) => { e.stopPropagation(); if (e.key === 'Enter') end('enter'); if (e.key === 'Escape') end('escape'); }}
    />
  );
}

interface StateData extends Record<string, unknown> {
  label: string;
  facts: string[];
  checkpoint: boolean;
  colour?: string;
  error: boolean;
  planned: boolean;
  focused: boolean;
  current: boolean;  // a run's belief matches this box
  renaming: boolean;  // the title is open for typing (a box just drawn)
  onRename: (label: string, how: TitleEnd) => void;
  onStartRename: () => void;
}

function StateBox({ id, data, selected }: NodeProps<Node<StateData>>) {
  const classes = ['state-box', selected ? 'selected' : '', data.error ? 'has-error' : '', data.planned ? 'in-plan' : '',
    data.focused ? 'focused' : '', data.current ? 'run-current' : ''].join(' ');
  return (
    <div className={classes} data-testid={`state-box-${id}`} data-current={data.current ? 'true' : undefined}
      style={{ ...stateBoxSize(data.facts), ...(data.colour ? { borderTopColor: data.colour } : {}) }}>
      <Handle type="target" position={Position.Left} />
      <div className="state-title" onDoubleClick={(e) => { e.stopPropagation(); data.onStartRename(); }}>
        {data.renaming ? (
          <TitleInput value={data.label} testId={`state-label-edit-${id}`} onEnd={data.onRename} />
        ) : (
          <span>{data.label}</span>
        )}
        {data.checkpoint && <span className="badge" title="Checkpoint: the plan restarts here after an interruption">⚑ checkpoint</span>}
      </div>
      {data.facts.length === 0 ? <div className="state-empty">no facts yet</div> : (
        <ul>{data.facts.map((f, i) => <li key={i} title={f}>{f}</li>)}</ul>
      )}
      <Handle type="source" position={Position.Right} />
    </div>
  );
}

interface EdgeData extends Record<string, unknown> {
  name: string;
  args: string;  // the compiled parameters' objects, "(charging_base, hall_announce)"
  // The compiled changes (model.ts edgeChanges): what the server says this arrow does.
  add: string[];
  del: string[];
  numeric: string[];
  pending: boolean;
  needsRule: boolean;
  onPick: () => void;  // a click on the label selects the arrow, as one on its line does
  colour?: string;
  error: boolean;
  steps: number[];
  focused: boolean;
  current: boolean;  // a run's running action
  renaming: boolean;  // the action name is open for typing (an arrow just drawn)
  onRename: (name: string, how: TitleEnd) => void;
  onStartRename: () => void;
  // Where the label goes (flow coordinates, top-left), from placeLabels.
  label?: Rect;
}

function ActionEdge(props: EdgeProps<FlowEdge<EdgeData>>) {
  const { id, sourceX, sourceY, targetX, targetY, sourcePosition, targetPosition, data, selected, markerEnd } = props;
  const label = data?.label;
  // The edge runs through its label: into its left side, out of its right side.
  let path: string;
  let box: { x: number; y: number; width?: number; height?: number };
  if (label) {
    const midY = label.y + label.height / 2;
    const [into] = getBezierPath({ sourceX, sourceY, sourcePosition, targetX: label.x, targetY: midY, targetPosition: Position.Left });
    const [out] = getBezierPath({ sourceX: label.x + label.width, sourceY: midY, sourcePosition: Position.Right, targetX, targetY, targetPosition });
    path = `${into} ${out}`;
    box = label;
  } else {
    const [whole, labelX, labelY] = getBezierPath({ sourceX, sourceY, targetX, targetY, sourcePosition, targetPosition });
    path = whole;
    box = { x: labelX, y: labelY };
  }
  const planned = (data?.steps.length ?? 0) > 0;
  const current = !!data?.current;
  const stroke = data?.error ? '#d62728' : current ? '#1a7f37' : planned ? '#f5a400' : selected || data?.focused ? '#0b5cad' : data?.colour ?? '#777';
  return (
    <>
      <BaseEdge id={id} path={path} markerEnd={markerEnd} style={{ stroke, strokeWidth: current ? 4.5 : planned || selected ? 3 : 1.6 }} />
      <EdgeLabelRenderer>
        <div
          className={`edge-label ${planned ? 'in-plan' : ''} ${current ? 'run-current' : ''} ${data?.error ? 'has-error' : ''} ${selected || data?.focused ? 'selected' : ''}`}
          data-testid={`edge-label-${id}`} data-current={current ? 'true' : undefined}
          onClick={(event) => { event.stopPropagation(); data?.onPick(); }}
          style={label
            ? { width: label.width, height: label.height, transform: `translate(${box.x}px, ${box.y}px)` }
            : { transform: `translate(-50%, -50%) translate(${box.x}px, ${box.y}px)` }}
        >
          <div className="edge-name">
            {planned && <span className="step-numbers" data-testid={`edge-steps-${id}`}>{data!.steps.join(', ')}</span>}
            {data?.renaming
              ? <TitleInput value={data.name} testId={`edge-name-edit-${id}`} list="canvas-action-names" onEnd={data.onRename} />
              : <b data-testid={`edge-heading-${id}`} onDoubleClick={(e) => { e.stopPropagation(); data?.onStartRename(); }}>{data?.name}</b>}
            {data?.needsRule && <span className="no-rule" data-testid={`edge-no-rule-${id}`} title="No translation rule decomposes this action: the robot would be sent nothing. Write its rule under Translation rules."> ⚠</span>}
          </div>
          {data?.args && <div className="args" title={data.args} data-testid={`edge-args-${id}`}>{data.args}</div>}
          {data?.add.map((f) => <div key={`a${f}`} className="add" title={f} data-testid={`edge-change-${id}`}>+ {f}</div>)}
          {data?.del.map((f) => <div key={`d${f}`} className="del" title={f} data-testid={`edge-change-${id}`}>− {f}</div>)}
          {data?.numeric.map((f) => <div key={`n${f}`} className="num" title={f} data-testid={`edge-change-${id}`}>{f}</div>)}
          {data?.pending && <div className="pending" title="being checked">…</div>}
        </div>
      </EdgeLabelRenderer>
    </>
  );
}

// Whether a box shows the same (its rename callback aside).
function sameBox(a: StateData, b: StateData): boolean {
  return a.label === b.label && a.checkpoint === b.checkpoint && a.colour === b.colour && a.error === b.error && a.planned === b.planned
    && a.focused === b.focused && a.current === b.current && a.renaming === b.renaming && a.facts.length === b.facts.length && a.facts.every((f, i) => f === b.facts[i]);
}

const same = (fact: string) => fact;
const nodeTypes = { state: StateBox };
const edgeTypes = { action: ActionEdge };

interface Props {
  model: UseCase;
  selection: Selection | null;
  errorElements: Set<string>;
  planSteps: Map<string, number[]>;
  // The server's compiled arrows (check/refresh answer): what each label shows.
  compiled: CompiledEdges;
  // How a fact is shown: PDDL as it is, or in plain words (model.ts factWords).
  factText?: (fact: string) => string;
  plannedStates: Set<string>;
  // While a run is shown: its running action's arrow and the box its belief matches.
  currentEdge?: string | null;
  currentState?: string | null;
  onSelect: (selection: Selection | null) => void;
  onMove: (moves: { id: string; x: number; y: number }[]) => void;
  onConnect: (source: string, target: string) => void;
  // A drag from a box that ends on no box: a new box there, after the source.
  onConnectNew: (source: string, position: { x: number; y: number }) => void;
  onRenameState: (id: string, label: string) => void;
  onRenameEdge: (id: string, name: string) => void;
  // Set when a diagnostic is clicked: the canvas brings that box into view.
  focus: { id: string; serial: number } | null;
  layoutSerial: number;
}

// The studio loads this module (React Flow and all) lazily: App.tsx imports it with React.lazy.
// Memoised: a run's event that changes nothing drawn does not re-render 500 boxes.
function Canvas(props: Props) {
  return <ReactFlowProvider><FlowCanvas {...props} /></ReactFlowProvider>;
}
export default memo(Canvas);

function FlowCanvas({ model, selection, errorElements, planSteps, compiled, factText = same, plannedStates, currentEdge = null, currentState = null, onSelect, onMove, onConnect, onConnectNew, onRenameState, onRenameEdge, focus, layoutSerial }: Props) {
  const colours = useMemo(() => optionColours(model), [model]);
  const [flow, setFlow] = useState<ReactFlowInstance<Node<StateData>, FlowEdge<EdgeData>> | null>(null);
  const renaming = (kind: Selection['kind'], id: string) => !!selection?.rename && selection.kind === kind && selection.id === id;
  // The end of a title edit: Enter goes on to what the selection says comes next.
  const titleDone = useCallback((kind: Selection['kind'], id: string, how: TitleEnd) => {
    const next = how === 'enter' ? selection?.then : undefined;
    onSelect(next ?? { kind, id });
  }, [selection, onSelect]);
  const derivedNodes = useMemo<Node<StateData>[]>(
    () => (model.states ?? []).map((s, i) => ({
      id: s.id,
      type: 'state',
      position: s.position ?? { x: (i % 4) * 260, y: Math.floor(i / 4) * 200 },
      selected: selection?.kind === 'state' && selection.id === s.id,
      data: {
        label: s.label || s.id, facts: (s.facts ?? []).map(factText), checkpoint: !!s.checkpoint, colour: colours.get(s.id),
        error: errorElements.has(s.id), planned: plannedStates.has(s.id),
        focused: selection?.kind === 'state' && selection.id === s.id, current: currentState === s.id,
        renaming: renaming('state', s.id),
        onRename: (label: string, how: TitleEnd) => {
          if (how !== 'escape' && label.trim() && label !== (s.label || s.id)) onRenameState(s.id, label.trim());
          titleDone('state', s.id, how);
        },
        onStartRename: () => onSelect({ kind: 'state', id: s.id, rename: true }),
      },
    })),
    // eslint-disable-next-line react-hooks/exhaustive-deps
    [model, colours, errorElements, plannedStates, selection, onRenameState, currentState, factText, titleDone, onSelect],
  );
  const [nodes, setNodes] = useState(derivedNodes);
  // A box whose content did not change keeps its node object (and React Flow its
  // measured size): a run's event that moves the highlight re-renders two boxes, not all.
  useEffect(() => setNodes((current) => {
    const byId = new Map(current.map((n) => [n.id, n]));
    return derivedNodes.map((d) => {
      const c = byId.get(d.id);
      if (!c) return d;
      if (c.selected === d.selected && c.position.x === d.position.x && c.position.y === d.position.y && sameBox(c.data, d.data)) return c;
      return { ...c, position: d.position, selected: d.selected, data: d.data };
    });
  }), [derivedNodes]);

  // Labels follow the boxes as they are dragged: placed from the current node positions.
  const positions = nodes.map((n) => `${n.id}:${n.position.x},${n.position.y}`).join(' ');
  const labels = useMemo(() => {
    const facts = new Map((model.states ?? []).map((s) => [s.id, s.facts ?? []]));
    const boxes = new Map<string, Rect>(nodes.map((n) => [n.id, { ...n.position, ...stateBoxSize(facts.get(n.id) ?? []) }]));
    return placeLabels(boxes, labelRequests(model, planSteps, compiled));
    // Positions, not the node objects: a highlight changes no label's place.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [model, positions, planSteps, compiled]);

  const edges = useMemo<FlowEdge<EdgeData>[]>(
    () => (model.actions ?? []).map((e) => {
      const changes = edgeChanges(e, compiled);
      return {
        id: e.id, source: e.source, target: e.target, type: 'action',
        selected: selection?.kind === 'edge' && selection.id === e.id,
        markerEnd: { type: 'arrowclosed' as never },
        data: { name: e.name, args: edgeArguments(e, compiled), add: changes.add.map(factText), del: changes.del.map(factText), numeric: changes.numeric, pending: changes.pending,
          needsRule: edgeNeedsRule(e, compiled), onPick: () => onSelect({ kind: 'edge', id: e.id }), colour: colours.get(e.id), error: errorElements.has(e.id),
          steps: planSteps.get(e.id) ?? [], focused: selection?.kind === 'edge' && selection.id === e.id, label: labels.get(e.id),
          current: currentEdge === e.id, renaming: renaming('edge', e.id),
          onRename: (name: string, how: TitleEnd) => {
            if (how !== 'escape' && name.trim() && slug(name) !== e.name) onRenameEdge(e.id, slug(name));
            titleDone('edge', e.id, how);
          },
          onStartRename: () => onSelect({ kind: 'edge', id: e.id, rename: true }) },
      };
    }),
    // eslint-disable-next-line react-hooks/exhaustive-deps
    [model, colours, errorElements, planSteps, selection, labels, compiled, onSelect, factText, currentEdge, titleDone, onRenameEdge],
  );

  // Bring the element a diagnostic points at into view.
  useEffect(() => {
    if (!flow || !focus) return;
    const node = flow.getNode(focus.id);
    if (node) flow.fitView({ nodes: [node], maxZoom: 1.2, duration: 200, padding: 1.5 });
  }, [flow, focus]);

  // Refit when boxes are added or removed, or the layout is rearranged, so all stay in view.
  const stateCount = (model.states ?? []).length;
  useEffect(() => {
    if (flow) window.requestAnimationFrame(() => flow.fitView({ maxZoom: 1, padding: 0.15 }));
  }, [flow, stateCount, layoutSerial]);

  // Stable handlers: React Flow hands them to every box, so new ones would re-render all of them.
  const handlers = useMemo(() => ({
    onNodeDragStop: (_: unknown, __: unknown, dragged: Node<StateData>[]) =>
      onMove(dragged.map((n) => ({ id: n.id, x: Math.round(n.position.x), y: Math.round(n.position.y) }))),
    onNodeClick: (_: unknown, node: Node<StateData>) => onSelect({ kind: 'state', id: node.id }),
    onEdgeClick: (_: unknown, edge: FlowEdge<EdgeData>) => onSelect({ kind: 'edge', id: edge.id }),
    onPaneClick: () => onSelect(null),
    onConnect: (c: Connection) => { if (c.source && c.target) onConnect(c.source, c.target); },
    // A drag that ends elsewhere than on a handle: on a box's body it connects to that box,
    // on the empty canvas it makes a new box there.
    onConnectEnd: (event: MouseEvent | TouchEvent, state: FinalConnectionState) => {
      if (state.isValid || !state.fromNode || !flow) return;
      const point = 'changedTouches' in event ? event.changedTouches[0] : event;
      if (!point) return;
      const from = state.fromNode.id;
      const reversed = state.fromHandle?.type === 'target';
      const under = document.elementFromPoint(point.clientX, point.clientY);
      const box = under?.closest('.react-flow__node')?.getAttribute('data-id');
      if (box) {
        if (box !== from) { if (reversed) onConnect(box, from); else onConnect(from, box); }
        return;
      }
      if (reversed || !under?.closest('.react-flow__pane')) return;
      const at = flow.screenToFlowPosition({ x: point.clientX, y: point.clientY });
      onConnectNew(from, { x: Math.round(at.x), y: Math.round(at.y - 20) });
    },
  }), [onMove, onSelect, onConnect, onConnectNew, flow]);

  const onNodesChange = useCallback((changes: NodeChange<Node<StateData>>[]) => {
    setNodes((current) => applyNodeChanges(changes, current));
  }, []);

  if ((model.states ?? []).length === 0) {
    return (
      <div className="canvas empty-state" data-testid="canvas-empty">
        <h2>Draw what the robot does</h2>
        <p>Each <b>box</b> is a situation the robot can be in, described by a few facts, like <code>(robot_at charging_base)</code>.</p>
        <p>Each <b>arrow</b> is an action that takes the robot from one situation to the next.</p>
        <p>Start with <b>Add a situation</b> on the right. Then drag from the dot on the right of a box to another box to add an action, or to an empty place to add the next situation, starting with the same facts.</p>
      </div>
    );
  }

  return (
    <div className="canvas" data-testid="canvas">
      <ReactFlow<Node<StateData>, FlowEdge<EdgeData>>
        nodes={nodes}
        edges={edges}
        nodeTypes={nodeTypes}
        edgeTypes={edgeTypes}
        onInit={setFlow}
        onNodesChange={onNodesChange}
        onNodeDragStop={handlers.onNodeDragStop}
        onNodeClick={handlers.onNodeClick}
        onEdgeClick={handlers.onEdgeClick}
        onPaneClick={handlers.onPaneClick}
        onConnect={handlers.onConnect}
        onConnectEnd={handlers.onConnectEnd}
        deleteKeyCode={null}
        zoomOnDoubleClick={false}
        fitView
        fitViewOptions={{ maxZoom: 1, padding: 0.15 }}
        minZoom={0.2}
      >
        <Background />
        <MiniMap pannable zoomable />
        <Controls />
      </ReactFlow>
      <datalist id="canvas-action-names">
        {[...new Set((model.actions ?? []).map((a) => a.name))].map((n) => <option key={n} value={n} />)}
      </datalist>
      {(model.options ?? []).length > 0 && (
        <div className="legend" data-testid="options-legend">
          {(model.options ?? []).map((o) => (
            <div key={o.name}><span className="swatch" style={{ background: colours.get(o.states?.[0] ?? '') ?? o.colour }} /> {o.name}</div>
          ))}
        </div>
      )}
    </div>
  );
}
